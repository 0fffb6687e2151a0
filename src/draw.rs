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

/// Draw the grasp at forward kinematics `fk` (of `model` at joint displacements `q`).
pub fn grasp(model: &Model, fk: &Fk, q: &[f64], overlay: &Overlay) -> Document {
    let t_ab = graspc::fk::object_pose(model, &fk.u, &fk.chart);
    let segs = link_segments(model, q);
    let views = views_with(model, fk, q, &visual_points(model, q, &overlay.visuals));
    let (size, margin, legend_h) = (SIZE, MARGIN, 130.0);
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
        if let Some(shape) = &model.shape {
            for poly in object_outline(model, &t_ab, shape, &view) {
                if poly.len() > 2 {
                    g = g.add(
                        Svg::polygon(&poly, colour::OBJECT, colour::OBJECT_EDGE)
                            .set("fill-opacity", 0.6),
                    );
                } else {
                    g = g.add(Svg::polyline(&poly, colour::OBJECT_EDGE, 1.5));
                }
            }
        }
        // the URDF's visuals, under the link segments
        for v in &overlay.visuals.items {
            let poly = visual_outline(model, q, v, &view);
            if poly.len() > 2 {
                g = g.add(
                    Svg::polygon(&poly, colour::VISUAL, colour::VISUAL_EDGE)
                        .set("fill-opacity", 0.8)
                        .set("stroke-width", 1.0),
                );
            } else if poly.len() == 2 {
                g = g.add(Svg::polyline(&poly, colour::VISUAL_EDGE, 1.5));
            }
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
        let (n_vis, n_skip) = (
            overlay.visuals.items.len(),
            overlay.visuals.skipped + overlay.visuals.over_budget,
        );
        if n_vis > 0 || n_skip > 0 {
            items.push((
                colour::VISUAL_EDGE,
                format!(
                    "URDF visuals: {n_vis} box/cylinder/sphere drawn{}",
                    if n_skip > 0 {
                        format!(
                            ", {n_skip} not drawn (meshes, capsules, links off the tree, over the budget of {})",
                            graspc::visuals::MAX_DRAWN_VISUALS
                        )
                    } else {
                        String::new()
                    }
                ),
            ));
        }
        if let Some(k) = mm_per_n {
            items.push((
                colour::ELLIPSE,
                format!("translational compliance {{C f : |f| = 1 N}}: 1 mm/N drawn as {k:.3} mm"),
            ));
        }
        for (i, (col, label)) in items.iter().enumerate() {
            let yy = ly + i as f64 * 16.0;
            doc = doc
                .add(Svg::line((x, yy - 4.0), (x + 24.0, yy - 4.0), col, 4.0))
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
    let mut forces = Vec::new();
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
        let fa = [0, 1, 2].map(|i| (0..3).map(|j| r[i][j] * v[j]).sum::<f64>());
        forces.push((fa, valid.get(forces.len()).copied().unwrap_or(true)));
    }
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
    match state {
        Some(file) => {
            let st = graspc::api::read_state(file)?;
            draw_state_checked(arg, st, &format!("state {}", file.display()))
        }
        None => draw_solved_checked(
            arg,
            graspc::api::Inputs {
                kq: None,
                sigma: None,
                w: None,
            },
            "start equilibrium",
        ),
    }
}

/// Solve the equilibrium of `arg` at `inputs` from its start and draw it.
pub fn draw_solved(arg: &str, inputs: graspc::api::Inputs, what: &str) -> Result<Document, Error> {
    draw_solved_checked(arg, inputs, what).map(|(doc, _)| doc)
}

fn draw_solved_checked(
    arg: &str,
    inputs: graspc::api::Inputs,
    what: &str,
) -> Result<(Document, graspc::api::Physics), Error> {
    let model = crate::models::load_model(arg)?;
    let (out, _) = crate::models::with_model(arg, graspc::api::ComplianceJob(inputs))??;
    let doc = draw_with(&model, &out.state, &out.physics, &out.compliance, what)?;
    Ok((doc, out.physics))
}

/// Evaluate (no solve) the state `st` of `arg` and draw it.
pub fn draw_state(arg: &str, st: graspc::api::State, what: &str) -> Result<Document, Error> {
    draw_state_checked(arg, st, what).map(|(doc, _)| doc)
}

fn draw_state_checked(
    arg: &str,
    st: graspc::api::State,
    what: &str,
) -> Result<(Document, graspc::api::Physics), Error> {
    let model = crate::models::load_model(arg)?;
    let out = crate::models::with_model(
        arg,
        graspc::api::EvalJob(st.clone(), std::path::PathBuf::from(what)),
    )??;
    let doc = draw_with(&model, &st, &out.physics, &out.compliance, what)?;
    Ok((doc, out.physics))
}

fn draw_with(
    model: &Model,
    st: &graspc::api::State,
    physics: &graspc::api::Physics,
    compliance: &DMatrix<f64>,
    what: &str,
) -> Result<Document, Error> {
    let visuals = graspc::visuals::read(model)?;
    if visuals.skipped > 0 {
        note!(
            "graspc: warning: {} of the URDF's visuals are not drawn: only boxes, cylinders and spheres are (meshes and capsules are skipped, as are visuals of links not connected to the root link)",
            visuals.skipped
        );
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
    Ok(grasp(model, &fk, &st.q, &overlay))
}

/// Write a document to a file, atomically ([`crate::output::write_atomic`]: the old file
/// stays intact on any failure); a failure is an `output` error (exit status 2).
pub fn save(doc: &Document, file: &std::path::Path) -> Result<(), Error> {
    crate::output::write_atomic(file, doc.to_string().as_bytes())
        .map_err(crate::output::write_error)
}
