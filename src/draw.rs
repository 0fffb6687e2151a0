//! Pictures of a grasp as SVG (the `svg` crate): hand links, the object's shape, contact
//! frames, contact forces coloured by validity, the translational compliance ellipse
//! (planar) or three orthographic views with the ellipsoid's projections (spatial), a
//! scale bar and a legend. The view helpers ([`View`], [`Svg`]) are reusable by other
//! plots.

use graspc_codegen::Model;
use graspc_codegen::kinematics::Pose;
use graspc_codegen::model::Kind;
use graspc_codegen::shape::Shape;
use nalgebra::DMatrix;
use svg::Document;
use svg::node::element::{Circle, Group, Line, Polygon, Polyline, Rectangle, Text};

use graspc::errors::Error;
use graspc::fk::Fk;

/// Colours of the pictures.
pub mod colour {
    /// Hand links.
    pub const HAND: &str = "#303030";
    /// Object fill.
    pub const OBJECT: &str = "#9ec9f0";
    /// Object outline.
    pub const OBJECT_EDGE: &str = "#2a6fb0";
    /// A valid contact force (pushing, inside its cone).
    pub const FORCE_VALID: &str = "#1a9641";
    /// An invalid contact force (pulling or outside its cone).
    pub const FORCE_INVALID: &str = "#d7191c";
    /// The compliance ellipse.
    pub const ELLIPSE: &str = "#7b3294";
    /// The URDF's visual geometry (fill).
    pub const VISUAL: &str = "#e0b070";
    /// The URDF's visual geometry (outline).
    pub const VISUAL_EDGE: &str = "#8a5a14";
    /// A friction cone (fill, drawn at [`super::CONE_OPACITY`]).
    pub const CONE: &str = "#808080";
    /// A friction cone's outline (dashed).
    pub const CONE_EDGE: &str = "#404040";
    /// The controllable internal-force directions b_1, b_2, …: these first, then
    /// [`super::direction_colour`]'s hues.
    pub const DIRECTIONS: [&str; 8] = [
        "#ff7f00", "#e7298a", "#17becf", "#a6761d", "#bcbd22", "#f781bf", "#1f3b99", "#8c564b",
    ];
}

/// Fill opacity of a friction cone.
pub const CONE_OPACITY: f64 = 0.25;

/// The colour of controllable internal-force direction `j` (0-based): the palette
/// [`colour::DIRECTIONS`], then hues spaced by the golden angle (137.5°) at saturation
/// 70 %, lightness 40 %, so that every direction has its own.
pub fn direction_colour(j: usize) -> String {
    if let Some(c) = colour::DIRECTIONS.get(j) {
        return (*c).to_string();
    }
    let h = ((j - colour::DIRECTIONS.len()) as f64 * 137.5).rem_euclid(360.0) / 60.0;
    let (s, l) = (0.7, 0.4);
    let c = (1.0 - (2.0 * l - 1.0_f64).abs()) * s;
    let x = c * (1.0 - (h.rem_euclid(2.0) - 1.0).abs());
    let (r, g, b) = match h as usize {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = l - 0.5 * c;
    let byte = |v: f64| ((v + m) * 255.0).round().clamp(0.0, 255.0) as u8;
    format!("#{:02x}{:02x}{:02x}", byte(r), byte(g), byte(b))
}

/// What `graspc draw` adds to the picture on request (`--cones`, `--internal-forces`),
/// and where the URDF's meshes are (`--package-path`).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Extras {
    /// The friction cone of every closed frictional contact.
    pub cones: bool,
    /// The controllable internal-force directions of [`graspc::analysis::analyze`].
    pub internal_forces: bool,
    /// The `--package-path` folders the URDF's `package://` mesh names resolve in.
    pub package_path: Vec<std::path::PathBuf>,
}

/// The drawn length of a friction cone's axis and of a unit force of an internal-force
/// direction, in units of the model's length scale L: 0.8 L (the length of the largest
/// contact force's arrow).
pub const OVERLAY_LENGTH: f64 = 0.8;

/// A friction cone to draw: apex at the contact point, axis along the inward normal.
#[derive(Debug, Clone, PartialEq)]
pub struct Cone {
    /// The contact's name.
    pub contact: String,
    /// The apex (the contact point of {O}) in {A}, mm.
    pub apex: [f64; 3],
    /// The inward unit normal in {A}.
    pub axis: [f64; 3],
    /// The friction coefficient μ: the half-angle is atan μ.
    pub mu: f64,
}

/// The controllable internal-force directions to draw.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InternalArrows {
    /// Per direction b_j, per contact (model order): its force on the object in {A}, N
    /// (moment components are not drawn).
    pub directions: Vec<Vec<[f64; 3]>>,
    /// The inputs varied (`kq,sigma`, …), for the legend.
    pub varied: String,
}

/// An orthographic view: which axes of {A} are drawn, the visible region (mm) and where on
/// the page it goes (px).
#[derive(Debug, Clone, Copy)]
pub struct View {
    /// Indices of the horizontal and vertical axes of {A} (0 x, 1 y, 2 z).
    pub axes: (usize, usize),
    /// Visible region in mm: (min horizontal, min vertical, max horizontal, max vertical).
    pub bounds: (f64, f64, f64, f64),
    /// Page origin of the view's top-left corner, px.
    pub origin: (f64, f64),
    /// px per mm.
    pub scale: f64,
}

impl View {
    /// A view of `axes` fitting `bounds` (grown by 10 %) into a `size` px square at
    /// `origin`.
    pub fn fit(
        axes: (usize, usize),
        bounds: (f64, f64, f64, f64),
        origin: (f64, f64),
        size: f64,
    ) -> View {
        let (x0, y0, x1, y1) = bounds;
        let span = (x1 - x0).max(y1 - y0).max(1e-6) * 1.2;
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        View {
            axes,
            bounds: (
                cx - 0.5 * span,
                cy - 0.5 * span,
                cx + 0.5 * span,
                cy + 0.5 * span,
            ),
            origin,
            scale: size / span,
        }
    }
    /// Page coordinates of a point of {A} (mm).
    pub fn px(&self, p: [f64; 3]) -> (f64, f64) {
        let (h, v) = (p[self.axes.0], p[self.axes.1]);
        (
            self.origin.0 + (h - self.bounds.0) * self.scale,
            self.origin.1 + (self.bounds.3 - v) * self.scale,
        )
    }
    /// The view's side, px.
    pub fn size(&self) -> f64 {
        (self.bounds.2 - self.bounds.0) * self.scale
    }
}

/// Small SVG builders.
pub struct Svg;

impl Svg {
    /// A line segment between page points.
    pub fn line(a: (f64, f64), b: (f64, f64), colour: &str, width: f64) -> Line {
        Line::new()
            .set("x1", a.0)
            .set("y1", a.1)
            .set("x2", b.0)
            .set("y2", b.1)
            .set("stroke", colour)
            .set("stroke-width", width)
            .set("stroke-linecap", "round")
    }
    /// An arrow from `a` to `b` (page points) with a filled head.
    pub fn arrow(a: (f64, f64), b: (f64, f64), colour: &str, width: f64) -> Group {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy).max(1e-9);
        let (ux, uy) = (dx / len, dy / len);
        let head = (4.0 * width).min(0.5 * len);
        let base = (b.0 - ux * head, b.1 - uy * head);
        let pts = format!(
            "{},{} {},{} {},{}",
            b.0,
            b.1,
            base.0 - uy * head * 0.5,
            base.1 + ux * head * 0.5,
            base.0 + uy * head * 0.5,
            base.1 - ux * head * 0.5
        );
        Group::new()
            .add(Self::line(a, base, colour, width))
            .add(Polygon::new().set("points", pts).set("fill", colour))
    }
    /// Text at a page point.
    pub fn text(at: (f64, f64), s: &str, size: f64) -> Text {
        Text::new(s)
            .set("x", at.0)
            .set("y", at.1)
            .set("font-family", "sans-serif")
            .set("font-size", size)
            .set("fill", "#000000")
    }
    /// A closed polygon through page points.
    pub fn polygon(pts: &[(f64, f64)], fill: &str, stroke: &str) -> Polygon {
        let s: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.3},{y:.3}")).collect();
        Polygon::new()
            .set("points", s.join(" "))
            .set("fill", fill)
            .set("stroke", stroke)
            .set("stroke-width", 1.5)
    }
    /// An open polyline through page points.
    pub fn polyline(pts: &[(f64, f64)], stroke: &str, width: f64) -> Polyline {
        let s: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.3},{y:.3}")).collect();
        Polyline::new()
            .set("points", s.join(" "))
            .set("fill", "none")
            .set("stroke", stroke)
            .set("stroke-width", width)
    }
}

/// What a picture shows besides the kinematics.
#[derive(Debug, Clone, Default)]
pub struct Overlay {
    /// Title line.
    pub title: String,
    /// Per contact: the force on the object in {A} (N) and whether the contact is valid
    /// (pushing and inside its cone).
    pub forces: Vec<([f64; 3], bool)>,
    /// The translational block of C_g (mm/N), 2×2 (planar) or 3×3 (spatial).
    pub compliance: Option<Vec<Vec<f64>>>,
    /// The URDF's box, cylinder and sphere visuals (and how many were not drawn).
    pub visuals: graspc::visuals::Visuals,
    /// Friction cones (`--cones`): none when not asked for.
    pub cones: Option<ConeSet>,
    /// Controllable internal-force directions (`--internal-forces`).
    pub internal: Option<InternalArrows>,
}

/// The cones of `--cones` and the contacts that have none.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ConeSet {
    /// The cones drawn.
    pub cones: Vec<Cone>,
    /// The contacts without a drawn cone, with the reason.
    pub without: Vec<(String, &'static str)>,
}

/// The hand's link segments (joint to joint, the last to each fingertip), in {A}.
pub fn link_segments(model: &Model, q: &[f64]) -> Vec<([f64; 3], [f64; 3])> {
    let mut segs: Vec<([f64; 3], [f64; 3])> = Vec::new();
    for c in &model.contacts {
        let mut prev = [0.0; 3];
        for k in 1..=c.chain.len() {
            let p = graspc::fk::link_pose(model, &c.chain[..k], q).p;
            if !segs.contains(&(prev, p)) {
                segs.push((prev, p));
            }
            prev = p;
        }
        let h = graspc::fk::link_pose(model, &c.chain, q)
            .compose(&Pose::from_xyz_rpy(c.xyz, c.rpy))
            .p;
        segs.push((prev, h));
    }
    segs
}

/// The object's outline in one view: closed polygons of page points.
fn object_outline(model: &Model, t_ab: &Pose, shape: &Shape, view: &View) -> Vec<Vec<(f64, f64)>> {
    let at = |p: [f64; 3]| view.px(t_ab.compose(&Pose::from_xyz_rpy(p, [0.0; 3])).p);
    let circle = |r: f64, z: f64| -> Vec<(f64, f64)> {
        (0..72)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 72.0;
                at([r * a.cos(), r * a.sin(), z])
            })
            .collect()
    };
    let planar = model.kind == Kind::Planar;
    match *shape {
        Shape::Sphere { radius } => {
            // an orthographic view of a ball is a disc of its radius about its centre
            let c = view.px(t_ab.p);
            let r = radius * view.scale;
            vec![
                (0..72)
                    .map(|i| {
                        let a = i as f64 * std::f64::consts::TAU / 72.0;
                        (c.0 + r * a.cos(), c.1 + r * a.sin())
                    })
                    .collect(),
            ]
        }
        Shape::Cylinder { radius, length } if planar || !length.is_finite() => {
            vec![circle(radius, 0.0)]
        }
        Shape::Cylinder { radius, length } => {
            let h = 0.5 * length;
            let mut v = vec![circle(radius, -h), circle(radius, h)];
            for k in 0..4 {
                let a = k as f64 * std::f64::consts::FRAC_PI_2;
                let (x, y) = (radius * a.cos(), radius * a.sin());
                v.push(vec![at([x, y, -h]), at([x, y, h])]);
            }
            v
        }
        Shape::Box { size } => {
            let h = size.map(|s| if s.is_finite() { 0.5 * s } else { 0.0 });
            if planar {
                return vec![vec![
                    at([-h[0], -h[1], 0.0]),
                    at([h[0], -h[1], 0.0]),
                    at([h[0], h[1], 0.0]),
                    at([-h[0], h[1], 0.0]),
                ]];
            }
            // the six faces, corner i = (±hx, ±hy, ±hz) by the bits of i
            let corner = |i: usize| {
                let sgn = |bit: usize| if (i >> bit) & 1 == 1 { 1.0 } else { -1.0 };
                at([sgn(0) * h[0], sgn(1) * h[1], sgn(2) * h[2]])
            };
            [
                [0, 1, 3, 2],
                [4, 5, 7, 6],
                [0, 1, 5, 4],
                [2, 3, 7, 6],
                [0, 2, 6, 4],
                [1, 3, 7, 5],
            ]
            .iter()
            .map(|f| f.iter().map(|&i| corner(i)).collect())
            .collect()
        }
    }
}

/// Semi-axes (page px per the given mm-per-N factor) of the projection onto a view of the
/// compliance ellipsoid {C f : |f| = 1}: M = P C Cᵀ Pᵀ, axes √eig(M) along its
/// eigenvectors.
fn ellipse_points(
    c: &[Vec<f64>],
    view: &View,
    centre: (f64, f64),
    mm_per_n: f64,
) -> Vec<(f64, f64)> {
    let n = c.len();
    let (a, b) = view.axes;
    let pick = |i: usize| if i < n { Some(i) } else { None };
    (0..73)
        .map(|k| {
            let t = k as f64 * std::f64::consts::TAU / 72.0;
            // the projection P C S² of the ellipsoid is the image of the unit circle
            // under M^{1/2}, M = P C Cᵀ Pᵀ (2×2; P picks the view's axes)
            let m = |i: usize, j: usize| -> f64 {
                match (pick(i), pick(j)) {
                    (Some(i), Some(j)) => (0..n).map(|l| c[i][l] * c[j][l]).sum(),
                    _ => 0.0,
                }
            };
            let (maa, mab, mbb) = (m(a, a), m(a, b), m(b, b));
            // M^{1/2} = (M + √det M · I) / √(tr M + 2 √det M), applied to (cos t, sin t)
            let tr = maa + mbb;
            let det = (maa * mbb - mab * mab).max(0.0);
            let s = det.sqrt();
            let tt = (tr + 2.0 * s).max(0.0).sqrt();
            let (r11, r12, r22) = if tt > 0.0 {
                ((maa + s) / tt, mab / tt, (mbb + s) / tt)
            } else {
                (0.0, 0.0, 0.0)
            };
            let (x, y) = (t.cos(), t.sin());
            let (h, v) = (r11 * x + r12 * y, r12 * x + r22 * y);
            (
                centre.0 + h * mm_per_n * view.scale,
                centre.1 - v * mm_per_n * view.scale,
            )
        })
        .collect()
}

/// The page outline of a friction cone in one view: the convex hull of its apex and its
/// base circle (radius μ h at the height h = `length` mm along the axis), projected.
/// The base circle projects to an ellipse, sampled at 72 points from its principal axes
/// (so its ends along them are exact), with the two points where the silhouette lines
/// from the apex touch it added exactly when the apex is outside it; when the axis lies
/// in the view plane the ellipse is a segment and the hull the triangle whose sides make
/// the angle atan μ with the projected axis.
pub fn cone_outline(model: &Model, cone: &Cone, view: &View, length: f64) -> Vec<(f64, f64)> {
    let n = cone.axis;
    // an orthonormal pair perpendicular to the axis; planar: the in-plane perpendicular
    // and z, which every planar view projects away
    let (t1, t2) = if model.kind == Kind::Planar {
        let t = [-n[1], n[0], 0.0];
        let k = norm(t).max(1e-300);
        ([t[0] / k, t[1] / k, 0.0], [0.0, 0.0, 1.0])
    } else {
        let helper = if n[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let a = cross(n, helper);
        let k = norm(a).max(1e-300);
        let a = a.map(|x| x / k);
        (a, cross(n, a))
    };
    let r = cone.mu * length;
    let at = |d: [f64; 3], s: f64| [0, 1, 2].map(|i| cone.apex[i] + length * n[i] + s * d[i]);
    let apex = view.px(cone.apex);
    let c = view.px(at(n, 0.0));
    let generator = |d: [f64; 3]| {
        let p = view.px(at(d, r));
        (p.0 - c.0, p.1 - c.1)
    };
    let (a1, a2) = (generator(t1), generator(t2));
    // M = A Aᵀ, A = [a1 a2]: the ellipse is c + e1 cos θ + e2 sin θ with e_k = √λ_k v_k
    let (ma, mb, md) = (
        a1.0 * a1.0 + a2.0 * a2.0,
        a1.0 * a1.1 + a2.0 * a2.1,
        a1.1 * a1.1 + a2.1 * a2.1,
    );
    let th: f64 = 0.5 * (2.0 * mb).atan2(ma - md);
    let (cs, sn) = (th.cos(), th.sin());
    let l1 = (ma * cs * cs + 2.0 * mb * sn * cs + md * sn * sn)
        .max(0.0)
        .sqrt();
    let l2 = (ma * sn * sn - 2.0 * mb * sn * cs + md * cs * cs)
        .max(0.0)
        .sqrt();
    let (v1, v2) = ((cs, sn), (-sn, cs));
    let point = |t: f64| {
        (
            c.0 + l1 * v1.0 * t.cos() + l2 * v2.0 * t.sin(),
            c.1 + l1 * v1.1 * t.cos() + l2 * v2.1 * t.sin(),
        )
    };
    let mut pts: Vec<(f64, f64)> = vec![apex];
    pts.extend((0..72).map(|k| point(k as f64 * std::f64::consts::TAU / 72.0)));
    if l2 > 1e-12 * l1 && l2 > 0.0 {
        // the apex in the ellipse's unit-circle coordinates; outside, the tangents touch
        // at φ ± acos(1/|p|)
        let d = (apex.0 - c.0, apex.1 - c.1);
        let p = (
            (d.0 * v1.0 + d.1 * v1.1) / l1,
            (d.0 * v2.0 + d.1 * v2.1) / l2,
        );
        let rho = p.0.hypot(p.1);
        if rho > 1.0 {
            let (phi, delta) = (p.1.atan2(p.0), (1.0 / rho).acos());
            pts.push(point(phi + delta));
            pts.push(point(phi - delta));
        }
    }
    graspc::visuals::convex_hull(&pts)
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// A view's name: `x-y`, `x-z` or `y-z`.
pub fn view_name(view: &View) -> String {
    let names = ["x", "y", "z"];
    format!("{}-{}", names[view.axes.0], names[view.axes.1])
}

/// Side of one view, px.
pub const SIZE: f64 = 420.0;
/// Margin around the views, px.
pub const MARGIN: f64 = 20.0;

/// The views of [`grasp`]'s picture: x-y (planar), or x-y, x-z, y-z (spatial), each
/// fitting the hand's links and the object.
pub fn views(model: &Model, fk: &Fk, q: &[f64]) -> Vec<View> {
    views_with(model, fk, q, &[])
}

/// [`views`] fitting also the points `extra` of {A} (mm), e.g. the URDF visuals'
/// outlines ([`visual_points`]).
pub fn views_with(model: &Model, fk: &Fk, q: &[f64], extra: &[[f64; 3]]) -> Vec<View> {
    let t_ab = graspc::fk::object_pose(model, &fk.u, &fk.chart);
    let segs = link_segments(model, q);
    let mut pts: Vec<[f64; 3]> = segs.iter().flat_map(|(a, b)| [*a, *b]).collect();
    pts.extend_from_slice(extra);
    if let Some(s) = &model.shape {
        let e = s.extent(model.kind).min(1e4);
        for d in [[e, e, e], [-e, -e, -e]] {
            pts.push([0, 1, 2].map(|k| t_ab.p[k] + d[k]));
        }
    }
    let axes: Vec<(usize, usize)> = match model.kind {
        Kind::Planar => vec![(0, 1)],
        Kind::Spatial => vec![(0, 1), (0, 2), (1, 2)],
    };
    axes.iter()
        .enumerate()
        .map(|(i, axes)| {
            let b = pts.iter().fold(
                (
                    f64::INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                ),
                |(a, b, c, d), p| {
                    (
                        a.min(p[axes.0]),
                        b.min(p[axes.1]),
                        c.max(p[axes.0]),
                        d.max(p[axes.1]),
                    )
                },
            );
            View::fit(
                *axes,
                b,
                (MARGIN + i as f64 * (SIZE + MARGIN), MARGIN + 30.0),
                SIZE,
            )
        })
        .collect()
}

/// Points of {A} (mm) that bound the visuals' projections: each visual's outline points,
/// and a sphere's centre ± its radius along every axis.
pub fn visual_points(
    model: &Model,
    q: &[f64],
    visuals: &graspc::visuals::Visuals,
) -> Vec<[f64; 3]> {
    let mut pts = Vec::new();
    for v in &visuals.items {
        let o = v.outline_points(model, q);
        if let graspc::visuals::VisualShape::Sphere(r) = v.shape {
            for p in &o {
                for k in 0..3 {
                    for s in [-r, r] {
                        let mut x = *p;
                        x[k] += s;
                        pts.push(x);
                    }
                }
            }
        } else {
            pts.extend(o);
        }
    }
    pts
}

/// The page outline of one visual in a view: the convex hull of its projected outline
/// points (a sphere: the disc of its radius).
pub fn visual_outline(
    model: &Model,
    q: &[f64],
    v: &graspc::visuals::Visual,
    view: &View,
) -> Vec<(f64, f64)> {
    let pts = v.outline_points(model, q);
    if let graspc::visuals::VisualShape::Sphere(r) = v.shape {
        let c = view.px(pts[0]);
        let r = r * view.scale;
        return (0..72)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 72.0;
                (c.0 + r * a.cos(), c.1 + r * a.sin())
            })
            .collect();
    }
    let page: Vec<(f64, f64)> = pts.iter().map(|p| view.px(*p)).collect();
    graspc::visuals::convex_hull(&page)
}

/// Most mesh triangles a picture draws in each view, summed over the URDF's meshes: a
/// larger mesh set is decimated ([`decimate`]) to it, each mesh to its share in
/// proportion to its triangles. A triangle is one `<polygon>` of about 60 bytes, so the
/// meshes take at most ≈ 0.9 MB a view, ≈ 2.7 MB for the three views of a spatial model.
pub const MESH_TRIANGLE_BUDGET: usize = 15_000;

/// A triangle whose projection in a view covers less than this (px²) is left out of that
/// view (edge-on: nothing to fill).
pub const MIN_TRIANGLE_AREA: f64 = 1e-3;

/// The colours of a hand's meshes without a URDF material: per finger (the chain of a
/// contact, in the model's contact order), the Okabe–Ito palette (colour-blind safe);
/// the links of no finger (the palm) [`MESH_PALM`].
pub const MESH_FINGERS: [&str; 7] = graspc::scene::FINGER_COLOURS;

/// The colour of a mesh without a URDF material on a link of no finger (the palm).
pub const MESH_PALM: &str = graspc::scene::PALM_COLOUR;

/// The unit vector of {A} pointing from a view's page toward its viewer: horizontal ×
/// vertical (x-y is seen from +z, x-z from −y, y-z from +x).
pub fn toward_viewer(view: &View) -> [f64; 3] {
    let e = |i: usize| {
        let mut v = [0.0; 3];
        v[i] = 1.0;
        v
    };
    cross(e(view.axes.0), e(view.axes.1))
}

/// `#rrggbb` of an RGB(A) colour with channels in 0–1 (clamped).
pub fn hex(c: &[f64]) -> String {
    let b = |x: f64| (x.clamp(0.0, 1.0) * 255.0).round() as u8;
    format!("#{:02x}{:02x}{:02x}", b(c[0]), b(c[1]), b(c[2]))
}

fn parse_hex(h: &str) -> [f64; 4] {
    let ch = |i: usize| f64::from(u8::from_str_radix(&h[i..i + 2], 16).unwrap_or(0)) / 255.0;
    [ch(1), ch(3), ch(5), 1.0]
}

pub use graspc::visuals::decimate;

/// One mesh triangle of a picture, in {A}.
#[derive(Debug, Clone, Copy)]
struct MeshTriangle {
    corners: [[f64; 3]; 3],
    /// Unit normal (zero for a degenerate triangle).
    normal: [f64; 3],
    rgba: [f64; 4],
}

/// The meshes' triangles drawn, and how many the meshes have before decimation.
struct MeshLayer {
    triangles: Vec<MeshTriangle>,
    source: usize,
}

/// The colour of a visual: its URDF material, else its finger's ([`MESH_FINGERS`], the
/// finger whose contact chain starts with the visual's first joint) or the palm's.
fn visual_colour(model: &Model, v: &graspc::visuals::Visual) -> [f64; 4] {
    if let Some(c) = v.rgba {
        return c;
    }
    let mut fingers: Vec<&str> = Vec::new();
    for c in &model.contacts {
        if let Some(j) = c.chain.first()
            && !fingers.contains(&j.name.as_str())
        {
            fingers.push(j.name.as_str());
        }
    }
    let hexc = v
        .chain
        .first()
        .and_then(|j| fingers.iter().position(|f| *f == j.name))
        .map_or(MESH_PALM, |k| MESH_FINGERS[k % MESH_FINGERS.len()]);
    parse_hex(hexc)
}

fn mesh_layer(model: &Model, q: &[f64], visuals: &graspc::visuals::Visuals) -> MeshLayer {
    use graspc::visuals::VisualShape;
    let source: usize = visuals
        .items
        .iter()
        .map(|v| match &v.shape {
            VisualShape::Mesh(m) => m.triangles.len(),
            _ => 0,
        })
        .sum();
    let mut triangles = Vec::new();
    for v in &visuals.items {
        let VisualShape::Mesh(m) = &v.shape else {
            continue;
        };
        let target = if source > MESH_TRIANGLE_BUDGET {
            // this mesh's share of the budget (the shares sum to at most the budget)
            (MESH_TRIANGLE_BUDGET as f64 * m.triangles.len() as f64 / source as f64) as usize
        } else {
            m.triangles.len()
        };
        let d = decimate(m, target);
        let t = v.pose(model, q);
        let at = |p: [f64; 3]| {
            let r = t.r.apply(p);
            [0, 1, 2].map(|i| r[i] + t.p[i])
        };
        let rgba = visual_colour(model, v);
        for tri in &d.triangles {
            let corners = tri.map(|i| at(d.vertices[i as usize]));
            let n = cross(
                [0, 1, 2].map(|k| corners[1][k] - corners[0][k]),
                [0, 1, 2].map(|k| corners[2][k] - corners[0][k]),
            );
            let l = norm(n);
            let normal = if l > 0.0 { n.map(|x| x / l) } else { [0.0; 3] };
            triangles.push(MeshTriangle {
                corners,
                normal,
                rgba,
            });
        }
    }
    MeshLayer { triangles, source }
}

/// Draw the grasp at forward kinematics `fk` (of `model` at joint displacements `q`).
pub fn grasp(model: &Model, fk: &Fk, q: &[f64], overlay: &Overlay) -> Document {
    let t_ab = graspc::fk::object_pose(model, &fk.u, &fk.chart);
    let segs = link_segments(model, q);
    let views = views_with(model, fk, q, &visual_points(model, q, &overlay.visuals));
    let meshes = mesh_layer(model, q, &overlay.visuals);
    let triangles = &meshes.triangles;
    let n_dirs = overlay
        .internal
        .as_ref()
        .map_or(0, |i| i.directions.len().max(1));
    let has_mesh = overlay
        .visuals
        .items
        .iter()
        .any(|v| matches!(v.shape, graspc::visuals::VisualShape::Mesh(_)));
    let extra_items = usize::from(overlay.cones.is_some())
        + usize::from(has_mesh)
        + overlay.internal.as_ref().map_or(0, |_| n_dirs + 1);
    // 8 legend lines fit the 130 px; each added one takes 16 px more
    let legend_h = 130.0 + 16.0 * extra_items.saturating_sub(1) as f64;
    let (size, margin) = (SIZE, MARGIN);
    // wide enough for the legend's lines
    let width = (views.len() as f64 * (size + margin) + margin).max(640.0);
    let height = size + 2.0 * margin + 30.0 + legend_h;
    let mut doc = Document::new()
        .set("width", width)
        .set("height", height)
        .set("viewBox", (0, 0, width, height))
        .add(
            Rectangle::new()
                .set("width", width)
                .set("height", height)
                .set("fill", "#ffffff"),
        );
    doc = doc.add(Svg::text((margin, 22.0), &overlay.title, 15.0));
    let lscale = fk_length_scale(model);
    // the compliance ellipse: its largest semi-axis is drawn as 0.3 × the scene size
    let scene = |v: &View| v.bounds.2 - v.bounds.0;
    let mut mm_per_n = None;
    let mut first_view = None;
    for view in views.iter().copied() {
        let axes = &view.axes;
        first_view.get_or_insert(view);
        let mut g = Group::new();
        g = g.add(
            Rectangle::new()
                .set("x", view.origin.0)
                .set("y", view.origin.1)
                .set("width", size)
                .set("height", size)
                .set("fill", "none")
                .set("stroke", "#bbbbbb"),
        );
        let names = ["x", "y", "z"];
        g = g.add(Svg::text(
            (view.origin.0 + 6.0, view.origin.1 + size - 6.0),
            &format!("{} → , {} ↑ (mm, {{A}})", names[axes.0], names[axes.1]),
            11.0,
        ));
        // the object and the URDF's visuals, far to near along the view direction
        // (painter's algorithm; a stable sort keeps the object's polygons in order)
        let w = toward_viewer(&view);
        let depth = |p: [f64; 3]| p[0] * w[0] + p[1] * w[1] + p[2] * w[2];
        let mut layer: Vec<(f64, Box<dyn svg::Node>)> = Vec::new();
        if let Some(shape) = &model.shape {
            let d = depth(t_ab.p);
            for poly in object_outline(model, &t_ab, shape, &view) {
                let node: Box<dyn svg::Node> = if poly.len() > 2 {
                    Box::new(
                        Svg::polygon(&poly, colour::OBJECT, colour::OBJECT_EDGE)
                            .set("fill-opacity", 0.6),
                    )
                } else {
                    Box::new(Svg::polyline(&poly, colour::OBJECT_EDGE, 1.5))
                };
                layer.push((d, node));
            }
        }
        for v in &overlay.visuals.items {
            if matches!(v.shape, graspc::visuals::VisualShape::Mesh(_)) {
                continue;
            }
            let fill = v
                .rgba
                .map_or_else(|| colour::VISUAL.to_string(), |c| hex(&c));
            let poly = visual_outline(model, q, v, &view);
            let node: Box<dyn svg::Node> = if poly.len() > 2 {
                Box::new(
                    Svg::polygon(&poly, &fill, colour::VISUAL_EDGE)
                        .set("fill-opacity", 0.8)
                        .set("stroke-width", 1.0),
                )
            } else if poly.len() == 2 {
                Box::new(Svg::polyline(&poly, colour::VISUAL_EDGE, 1.5))
            } else {
                continue;
            };
            layer.push((depth(v.pose(model, q).p), node));
        }
        for t in triangles {
            let n = t.normal;
            let page = t.corners.map(|p| view.px(p));
            // edge-on in this view: nothing to fill
            let area = 0.5
                * ((page[1].0 - page[0].0) * (page[2].1 - page[0].1)
                    - (page[2].0 - page[0].0) * (page[1].1 - page[0].1))
                    .abs();
            if area < MIN_TRIANGLE_AREA {
                continue;
            }
            let shade = 0.35 + 0.65 * (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]).abs();
            let c = [
                t.rgba[0] * shade,
                t.rgba[1] * shade,
                t.rgba[2] * shade,
                t.rgba[3],
            ];
            let pts = format!(
                "{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}",
                page[0].0, page[0].1, page[1].0, page[1].1, page[2].0, page[2].1
            );
            let mut poly = Polygon::new().set("points", pts).set("fill", hex(&c));
            if c[3] < 1.0 {
                poly = poly.set("fill-opacity", c[3]);
            }
            let centroid =
                [0, 1, 2].map(|k| (t.corners[0][k] + t.corners[1][k] + t.corners[2][k]) / 3.0);
            layer.push((depth(centroid), Box::new(poly)));
        }
        layer.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (_, node) in layer {
            g = g.add(node);
        }
        for (a, b) in &segs {
            g = g.add(Svg::line(view.px(*a), view.px(*b), colour::HAND, 5.0));
            g = g.add(
                Circle::new()
                    .set("cx", view.px(*a).0)
                    .set("cy", view.px(*a).1)
                    .set("r", 3.5)
                    .set("fill", "#808080"),
            );
        }
        // contact frames {O}: x red, y green, z blue, 0.25 × the length scale
        for c in &fk.contacts {
            let o = view.px(c.object_position);
            for (k, col) in ["#e41a1c", "#4daf4a", "#377eb8"].iter().enumerate() {
                if model.kind == Kind::Planar && k == 2 {
                    continue;
                }
                let tip = [0, 1, 2]
                    .map(|i| c.object_position[i] + 0.25 * lscale * c.object_rotation[i][k]);
                g = g.add(Svg::line(o, view.px(tip), col, 1.5));
            }
        }
        // friction cones (under the forces): axis 0.8 L along the inward normal
        if let Some(set) = &overlay.cones {
            for cone in &set.cones {
                let poly = cone_outline(model, cone, &view, OVERLAY_LENGTH * lscale);
                let shape = if poly.len() > 2 {
                    Svg::polygon(&poly, colour::CONE, colour::CONE_EDGE)
                        .set("fill-opacity", CONE_OPACITY)
                        .set("stroke-width", 1.0)
                } else {
                    // μ = 0: the cone is its axis
                    Svg::polygon(&poly, "none", colour::CONE_EDGE).set("stroke-width", 1.0)
                };
                g = g.add(
                    shape
                        .set("stroke-dasharray", "5,3")
                        .set("class", "friction-cone")
                        .set("data-contact", cone.contact.as_str())
                        .set("data-view", view_name(&view)),
                );
            }
        }
        // forces on the object: 1 N drawn as 0.5 × the length scale
        let fmax = overlay
            .forces
            .iter()
            .map(|(f, _)| norm(*f))
            .fold(0.0, f64::max);
        let n_scale = if fmax > 0.0 { 0.8 * lscale / fmax } else { 0.0 };
        for (c, (f, ok)) in fk.contacts.iter().zip(&overlay.forces) {
            if norm(*f) == 0.0 {
                continue;
            }
            let tip = [0, 1, 2].map(|i| c.object_position[i] + n_scale * f[i]);
            let col = if *ok {
                colour::FORCE_VALID
            } else {
                colour::FORCE_INVALID
            };
            g = g.add(Svg::arrow(
                view.px(c.object_position),
                view.px(tip),
                col,
                2.5,
            ));
        }
        // controllable internal-force directions: 1 N drawn as 0.8 L; an arrow shorter
        // than a pixel in a view (a force along the view's depth) is left out of it
        if let Some(int) = &overlay.internal {
            let k = OVERLAY_LENGTH * lscale;
            for (j, dir) in int.directions.iter().enumerate() {
                let col = direction_colour(j);
                for (c, v) in fk.contacts.iter().zip(dir) {
                    let a = view.px(c.object_position);
                    let b = view.px([0, 1, 2].map(|i| c.object_position[i] + k * v[i]));
                    if (b.0 - a.0).hypot(b.1 - a.1) < 1.0 {
                        continue;
                    }
                    g = g.add(
                        Svg::arrow(a, b, &col, 2.0)
                            .set("class", "internal-force")
                            .set("data-direction", format!("b{}", j + 1))
                            .set("data-contact", c.name.as_str())
                            .set("data-view", view_name(&view)),
                    );
                }
            }
        }
        if let Some(cm) = &overlay.compliance {
            let largest =
                cm.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs())) * (cm.len() as f64).sqrt();
            let k = *mm_per_n.get_or_insert(if largest > 0.0 {
                0.3 * scene(&view) / largest
            } else {
                0.0
            });
            let pts = ellipse_points(cm, &view, view.px(t_ab.p), k);
            g = g.add(Svg::polyline(&pts, colour::ELLIPSE, 2.0));
        }
        // with the URDF's visuals drawn, each finger's contact named beside its
        // fingertip, 10 px beyond it away from the object's centre
        if !overlay.visuals.items.is_empty() {
            let centre = view.px(t_ab.p);
            for c in &model.contacts {
                let tip = view.px(graspc::fk::link_pose(model, &c.chain, q)
                    .compose(&Pose::from_xyz_rpy(c.xyz, c.rpy))
                    .p);
                let (dx, dy) = (tip.0 - centre.0, tip.1 - centre.1);
                let l = dx.hypot(dy);
                let (ux, uy) = if l > 1e-9 {
                    (dx / l, dy / l)
                } else {
                    (0.0, -1.0)
                };
                let at = (tip.0 + 10.0 * ux, tip.1 + 10.0 * uy + 4.0);
                let anchor = if ux < -0.3 { "end" } else { "start" };
                g = g.add(
                    Svg::text(at, &c.name, 11.0)
                        .set("text-anchor", anchor)
                        .set("class", "finger-label")
                        .set("data-contact", c.name.as_str()),
                );
            }
        }
        doc = doc.add(g);
    }
    // scale bar: the largest power of ten (1, 2, 5 ×) below a quarter of the view
    if let Some(view) = first_view {
        let target = 0.25 * (view.bounds.2 - view.bounds.0);
        let p = 10f64.powf(target.log10().floor());
        let bar = [5.0, 2.0, 1.0]
            .iter()
            .map(|m| m * p)
            .find(|b| *b <= target)
            .unwrap_or(p);
        let y = view.origin.1 + size + 16.0;
        let x = view.origin.0;
        doc = doc
            .add(Svg::line((x, y), (x + bar * view.scale, y), "#000000", 3.0))
            .add(Svg::text(
                (x + bar * view.scale + 8.0, y + 4.0),
                &format!("{bar} mm"),
                12.0,
            ));
        // legend
        let ly = y + 24.0;
        let mut items: Vec<(&str, String)> = vec![
            (
                colour::HAND,
                "hand links (joint to joint, to the fingertip)".into(),
            ),
            (colour::OBJECT_EDGE, "object".into()),
            (
                "#e41a1c",
                "contact frames {O}: x red, y green, z blue".into(),
            ),
            (
                colour::FORCE_VALID,
                "force on the object: valid contact (pushing, in its cone)".into(),
            ),
            (
                colour::FORCE_INVALID,
                "force on the object: invalid contact (pulling or slipping)".into(),
            ),
        ];
        let n_mesh = overlay
            .visuals
            .items
            .iter()
            .filter(|v| matches!(v.shape, graspc::visuals::VisualShape::Mesh(_)))
            .count();
        let (n_prim, n_skip) = (
            overlay.visuals.items.len() - n_mesh,
            overlay.visuals.skipped + overlay.visuals.over_budget,
        );
        if !overlay.visuals.items.is_empty() || n_skip > 0 {
            items.push((
                colour::VISUAL_EDGE,
                format!(
                    "URDF visuals: {n_prim} box/cylinder/sphere and {n_mesh} mesh drawn{}",
                    if n_skip > 0 {
                        format!(
                            ", {n_skip} not drawn (named on stderr: missing meshes, capsules, links off the tree, over the budget of {})",
                            graspc::visuals::MAX_DRAWN_VISUALS
                        )
                    } else {
                        String::new()
                    }
                ),
            ));
        }
        if n_mesh > 0 {
            items.push((
                MESH_FINGERS[0],
                format!(
                    "meshes: flat-shaded triangles, colour × (0.35 + 0.65 |n·v|), depth-sorted with the object; {} of {} triangles (vertex clustering to at most {MESH_TRIANGLE_BUDGET})",
                    meshes.triangles.len(),
                    meshes.source
                ),
            ));
        }
        if let Some(k) = mm_per_n {
            items.push((
                colour::ELLIPSE,
                format!("translational compliance {{C f : |f| = 1 N}}: 1 mm/N drawn as {k:.3} mm"),
            ));
        }
        let mut items: Vec<(String, String)> =
            items.into_iter().map(|(c, l)| (c.to_string(), l)).collect();
        let shown = |x: f64| graspc::num::Num((x * 1e3).round() / 1e3).to_string();
        if let Some(set) = &overlay.cones {
            let without = if set.without.is_empty() {
                String::new()
            } else {
                let names: Vec<&str> = set.without.iter().map(|(n, _)| n.as_str()).collect();
                format!("; none at {}", names.join(", "))
            };
            items.push((
                colour::CONE_EDGE.to_string(),
                format!(
                    "friction cone |f_t| ≤ μ f_n (half-angle atan μ), axis {} mm (0.8 L) along the inward normal{without}",
                    shown(OVERLAY_LENGTH * lscale)
                ),
            ));
        }
        if let Some(int) = &overlay.internal {
            items.push((
                "#ffffff".to_string(),
                if int.directions.is_empty() {
                    format!(
                        "no controllable internal forces (varying {})",
                        int.varied
                    )
                } else {
                    format!(
                        "controllable internal forces b_j (varying {}; unit basis, sign arbitrary): 1 N drawn as {} mm (0.8 L)",
                        int.varied,
                        shown(OVERLAY_LENGTH * lscale)
                    )
                },
            ));
            for j in 0..int.directions.len() {
                items.push((
                    direction_colour(j),
                    format!("b{}: its force at each contact", j + 1),
                ));
            }
        }
        for (i, (col, label)) in items.iter().enumerate() {
            let yy = ly + i as f64 * 16.0;
            doc = doc
                .add(Svg::line(
                    (x, yy - 4.0),
                    (x + 24.0, yy - 4.0),
                    col.as_str(),
                    4.0,
                ))
                .add(Svg::text((x + 32.0, yy), label, 12.0));
        }
    }
    doc
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn fk_length_scale(model: &Model) -> f64 {
    let frames = graspc_codegen::grasp::start_object_frames(model);
    graspc_codegen::grasp::default_length_scale(model, &frames)
}

/// The overlay of a solved or evaluated state: forces on the object in {A}, validity,
/// C_g's translational block.
pub fn overlay_of(
    model: &Model,
    fk: &Fk,
    f: &[f64],
    valid: &[bool],
    compliance: &DMatrix<f64>,
    title: String,
) -> Overlay {
    let forces: Vec<([f64; 3], bool)> = forces_in_a(model, fk, f)
        .into_iter()
        .enumerate()
        .map(|(i, fa)| (fa, valid.get(i).copied().unwrap_or(true)))
        .collect();
    let nt = if model.kind == Kind::Planar { 2 } else { 3 };
    let ct = (compliance.nrows() >= nt && compliance.ncols() >= nt).then(|| {
        (0..nt)
            .map(|i| (0..nt).map(|j| compliance[(i, j)]).collect())
            .collect()
    });
    Overlay {
        title,
        forces,
        compliance: ct,
        visuals: graspc::visuals::Visuals::default(),
        cones: None,
        internal: None,
    }
}

/// Per contact (model order), the force part of a contact-force vector `f` (n_c
/// components in the contacts' frames {O}) as a force on the object in {A}, N.
fn forces_in_a(model: &Model, fk: &Fk, f: &[f64]) -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    let mut off = 0;
    for (c, cf) in model.contacts.iter().zip(&fk.contacts) {
        let mut v = [0.0; 3];
        for (k, &s) in c.selection.iter().enumerate() {
            if s < 3 {
                v[s] = f.get(off + k).copied().unwrap_or(0.0);
            }
        }
        off += c.selection.len();
        let r = cf.object_rotation;
        out.push([0, 1, 2].map(|i| (0..3).map(|j| r[i][j] * v[j]).sum::<f64>()));
    }
    out
}

/// The friction cones of `--cones`: one at every closed contact that declares μ and is
/// not complete (bonded), apex at {O}'s origin, axis the inward normal.
pub fn cones_of(model: &Model, fk: &Fk, physics: &graspc::api::Physics) -> ConeSet {
    let mut set = ConeSet::default();
    for (i, (c, cf)) in model.contacts.iter().zip(&fk.contacts).enumerate() {
        let open = physics.contacts.get(i).and_then(|r| r.closed) == Some(false);
        let why = if c.ctype == graspc_codegen::model::ContactType::Complete {
            Some("complete (bonded)")
        } else if open {
            Some("open")
        } else if c.friction.is_none() {
            Some("no μ declared")
        } else {
            None
        };
        match (why, c.friction) {
            (None, Some(mu)) => set.cones.push(Cone {
                contact: c.name.clone(),
                apex: cf.object_position,
                axis: cf.normal,
                mu,
            }),
            (why, _) => set
                .without
                .push((c.name.clone(), why.unwrap_or("no μ declared"))),
        }
    }
    set
}

/// The arrows of `--internal-forces`: the controllable basis of an analysis, per contact
/// in {A}.
pub fn internal_arrows_of(
    model: &Model,
    fk: &Fk,
    forces: &graspc::analysis::InternalForces,
) -> InternalArrows {
    InternalArrows {
        directions: forces
            .controllable_basis
            .iter()
            .map(|b| forces_in_a(model, fk, b))
            .collect(),
        varied: forces.varied.clone(),
    }
}

/// `graspc draw`: solve the model's start (or evaluate a state file) and draw it.
pub fn draw_model(arg: &str, state: Option<&std::path::Path>) -> Result<Document, Error> {
    draw_model_checked(arg, state).map(|(doc, _)| doc)
}

/// [`draw_model`] with the physical checks of the state drawn (validity, and for a
/// state file whether it is an equilibrium), for `--strict` and the warnings.
pub fn draw_model_checked(
    arg: &str,
    state: Option<&std::path::Path>,
) -> Result<(Document, graspc::api::Physics), Error> {
    draw_model_with(arg, state, Extras::default())
}

/// [`draw_model_checked`] with the overlays `extras` asks for.
pub fn draw_model_with(
    arg: &str,
    state: Option<&std::path::Path>,
    extras: Extras,
) -> Result<(Document, graspc::api::Physics), Error> {
    match state {
        Some(file) => {
            let st = graspc::api::read_state(file)?;
            draw_state_checked(arg, st, &format!("state {}", file.display()), extras)
        }
        None => draw_solved_checked(
            arg,
            graspc::api::Inputs {
                kq: None,
                sigma: None,
                w: None,
            },
            "start equilibrium",
            extras,
        ),
    }
}

/// Solve the equilibrium of `arg` at `inputs` from its start and draw it.
pub fn draw_solved(arg: &str, inputs: graspc::api::Inputs, what: &str) -> Result<Document, Error> {
    draw_solved_checked(arg, inputs, what, Extras::default()).map(|(doc, _)| doc)
}

fn draw_solved_checked(
    arg: &str,
    inputs: graspc::api::Inputs,
    what: &str,
    extras: Extras,
) -> Result<(Document, graspc::api::Physics), Error> {
    let model = crate::models::load_model(arg)?;
    let (out, _) = crate::models::with_model(arg, graspc::api::ComplianceJob(inputs))??;
    let doc = draw_with(
        arg,
        &model,
        &out.state,
        &out.physics,
        &out.compliance,
        what,
        extras,
    )?;
    Ok((doc, out.physics))
}

/// Evaluate (no solve) the state `st` of `arg` and draw it.
pub fn draw_state(arg: &str, st: graspc::api::State, what: &str) -> Result<Document, Error> {
    draw_state_checked(arg, st, what, Extras::default()).map(|(doc, _)| doc)
}

fn draw_state_checked(
    arg: &str,
    st: graspc::api::State,
    what: &str,
    extras: Extras,
) -> Result<(Document, graspc::api::Physics), Error> {
    let model = crate::models::load_model(arg)?;
    let out = crate::models::with_model(
        arg,
        graspc::api::EvalJob(st.clone(), std::path::PathBuf::from(what)),
    )??;
    let doc = draw_with(
        arg,
        &model,
        &st,
        &out.physics,
        &out.compliance,
        what,
        extras,
    )?;
    Ok((doc, out.physics))
}

fn draw_with(
    arg: &str,
    model: &Model,
    st: &graspc::api::State,
    physics: &graspc::api::Physics,
    compliance: &DMatrix<f64>,
    what: &str,
    extras: Extras,
) -> Result<Document, Error> {
    let roots = graspc::geometry::PackageRoots::new(&model.urdf_file, &extras.package_path);
    let visuals = graspc::visuals::read_in(model, &roots)?;
    for w in &visuals.warnings {
        note!("graspc: warning: {w}");
    }
    if visuals.over_budget > 0 {
        note!(
            "graspc: warning: {} of the URDF's visuals are not drawn: a picture draws at most {} (the first in the URDF)",
            visuals.over_budget,
            graspc::visuals::MAX_DRAWN_VISUALS
        );
    }
    let (u, chart) = graspc::fk::state_pose(model, st);
    let fk = graspc::fk::forward(model, &st.q, &u, &chart);
    let valid: Vec<bool> = physics
        .contacts
        .iter()
        .map(|c| c.pushing && c.in_cone)
        .collect();
    let mut overlay = overlay_of(
        model,
        &fk,
        &st.f,
        &valid,
        compliance,
        format!(
            "{}: {what}{}",
            model.name,
            if !physics.equilibrium {
                " (not an equilibrium: not a valid grasp)"
            } else if physics.valid {
                ""
            } else {
                " (not a valid grasp)"
            }
        ),
    );
    overlay.visuals = visuals;
    if extras.cones {
        overlay.cones = Some(cones_of(model, &fk, physics));
    }
    if extras.internal_forces {
        // the analysis of `graspc analyze` at the state drawn, with its default options
        let a = crate::models::with_model(
            arg,
            graspc::analysis::AnalyzeJob(
                graspc::analysis::Source::State(st.clone(), std::path::PathBuf::from(what)),
                graspc::analysis::AnalyzeOptions::default(),
            ),
        )??;
        overlay.internal = Some(internal_arrows_of(model, &fk, &a.internal_forces));
    }
    Ok(grasp(model, &fk, &st.q, &overlay))
}

/// Write a document to a file, atomically ([`crate::output::write_atomic`]: the old file
/// stays intact on any failure); a failure is an `output` error (exit status 2).
pub fn save(doc: &Document, file: &std::path::Path) -> Result<(), Error> {
    crate::output::write_atomic(file, doc.to_string().as_bytes())
        .map_err(crate::output::write_error)
}
