//! The URDF's `<visual>` geometry for the pictures: boxes, cylinders, spheres and
//! triangle meshes (with their origins, in the link frame, and their materials' colours),
//! read by [`crate::geometry::read`] and posed in {A} by the same forward kinematics as
//! the rest of the picture ([`graspc_codegen::grasp::chain_pose_numeric`], joint values
//! q0 + q; mimic joints follow their leader; a movable joint that is not actuated stands
//! at 0). Capsules, missing meshes and links off the tree are not drawn; each is named in
//! [`Visuals::warnings`].

use std::sync::Arc;

use graspc_codegen::Model;
use graspc_codegen::kinematics::Pose;
use graspc_codegen::model::ChainJoint;

use crate::errors::Error;
use crate::geometry::{Elements, Geometry, PackageRoots, TriMesh};

/// A visual shape, mm, in its visual frame (URDF conventions: a box centred on the
/// origin, a cylinder along z centred on the origin, a sphere about the origin).
#[derive(Debug, Clone, PartialEq)]
pub enum VisualShape {
    /// Edge lengths along x, y, z.
    Box([f64; 3]),
    /// Radius and length (along z).
    Cylinder {
        /// Radius, mm.
        radius: f64,
        /// Length along z, mm.
        length: f64,
    },
    /// Radius, mm.
    Sphere(f64),
    /// A triangle mesh (the URDF's scale and length unit applied).
    Mesh(Arc<TriMesh>),
}

/// One drawable visual: its link, its shape and its frame in the link frame (mm).
#[derive(Debug, Clone, PartialEq)]
pub struct Visual {
    /// The URDF link.
    pub link: String,
    /// The shape.
    pub shape: VisualShape,
    /// The visual's origin in the link frame.
    pub origin: Pose,
    /// The joints from {A}'s link to the visual's link, root first.
    pub chain: Vec<ChainJoint>,
    /// The URDF material's colour (RGBA, 0–1), when the visual has one.
    pub rgba: Option<[f64; 4]>,
}

/// The visuals of a model's URDF.
#[derive(Debug, Clone, Default)]
pub struct Visuals {
    /// The drawable ones.
    pub items: Vec<Visual>,
    /// Visuals not drawn: capsules, meshes whose file (or package) is not found, shapes
    /// with a dimension that is not positive and finite, and links not connected to {A}'s
    /// link (one per warning).
    pub skipped: usize,
    /// Drawable visuals beyond the drawing budget [`MAX_DRAWN_VISUALS`], not drawn.
    pub over_budget: usize,
    /// What is not drawn and why, one line each (naming the link and the mesh file).
    pub warnings: Vec<String>,
}

/// Most visuals a picture draws (the first ones in URDF order; the rest are counted in
/// [`Visuals::over_budget`] and named in a warning). Each drawn primitive is one polygon
/// per view of at most 144 points of ≈ 16 bytes (a cylinder's hull; a box's has at most
/// 8), ≈ 2.5 kB: at most ≈ 7.5 MB over three views, and a picture's time stays about a
/// second. The triangles of the meshes have their own budget (the picture's). The shipped
/// models draw at most 40.
pub const MAX_DRAWN_VISUALS: usize = 1000;

/// Read the `<visual>` elements of the model's URDF (lengths converted by the model's
/// `urdf_length_unit`), meshes resolved in the package roots of the URDF and the
/// `GRASPC_PACKAGE_PATH` folders.
pub fn read(model: &Model) -> Result<Visuals, Error> {
    read_in(model, &PackageRoots::new(&model.urdf_file, &[]))
}

/// [`read`] with meshes resolved in `roots`.
pub fn read_in(model: &Model, roots: &PackageRoots) -> Result<Visuals, Error> {
    let hand = crate::geometry::read(model, roots, Elements::Visual)?;
    let mut v = Visuals {
        skipped: hand.warnings.len(),
        warnings: hand.warnings,
        ..Visuals::default()
    };
    for s in hand.shapes {
        let shape = match s.geometry {
            Geometry::Box(e) => VisualShape::Box(e),
            Geometry::Cylinder { radius, length } => VisualShape::Cylinder { radius, length },
            Geometry::Sphere(r) => VisualShape::Sphere(r),
            Geometry::Mesh { mesh, .. } => VisualShape::Mesh(mesh),
            Geometry::Capsule { .. } => {
                v.skipped += 1;
                v.warnings.push(format!(
                    "link `{}`'s <visual>: a capsule is not drawn",
                    s.link
                ));
                continue;
            }
        };
        if v.items.len() >= MAX_DRAWN_VISUALS {
            v.over_budget += 1;
            continue;
        }
        v.items.push(Visual {
            link: s.link,
            shape,
            origin: s.origin,
            chain: s.chain,
            rgba: s.rgba,
        });
    }
    Ok(v)
}

impl Visual {
    /// The visual's frame in {A} at joint displacements `q` (relative to q0).
    pub fn pose(&self, model: &Model, q: &[f64]) -> Pose {
        crate::fk::link_pose(model, &self.chain, q).compose(&self.origin)
    }

    /// Points of the surface (in {A}) whose orthographic projections' convex hull is the
    /// projection of the shape: a box's 8 corners, a cylinder's two rims (72 points each);
    /// a sphere's centre alone (its projection is the disc of its radius); a mesh's
    /// vertices.
    pub fn outline_points(&self, model: &Model, q: &[f64]) -> Vec<[f64; 3]> {
        let t = self.pose(model, q);
        let at = |p: [f64; 3]| {
            let r = t.r.apply(p);
            [0, 1, 2].map(|i| r[i] + t.p[i])
        };
        match &self.shape {
            VisualShape::Box(e) => (0..8)
                .map(|i| {
                    let s = |b: usize| if (i >> b) & 1 == 1 { 0.5 } else { -0.5 };
                    at([s(0) * e[0], s(1) * e[1], s(2) * e[2]])
                })
                .collect(),
            &VisualShape::Cylinder { radius, length } => (0..144)
                .map(|i| {
                    let a = (i % 72) as f64 * std::f64::consts::TAU / 72.0;
                    let z = if i < 72 { -0.5 * length } else { 0.5 * length };
                    at([radius * a.cos(), radius * a.sin(), z])
                })
                .collect(),
            VisualShape::Sphere(_) => vec![t.p],
            VisualShape::Mesh(m) => m.vertices.iter().map(|p| at(*p)).collect(),
        }
    }
}

/// The convex hull of page points, counter-clockwise (Andrew's monotone chain).
pub fn convex_hull(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut p: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let half = |pts: &mut dyn Iterator<Item = (f64, f64)>| {
        let mut h: Vec<(f64, f64)> = Vec::new();
        for pt in pts {
            while h.len() >= 2 && cross(h[h.len() - 2], h[h.len() - 1], pt) <= 0.0 {
                h.pop();
            }
            h.push(pt);
        }
        h.pop();
        h
    };
    let mut hull = half(&mut p.iter().copied());
    hull.extend(half(&mut p.iter().rev().copied()));
    hull
}

/// Decimate `mesh` to at most `target` triangles by vertex clustering: the vertices are
/// binned in a cubic grid, each cell's vertices merged into their mean, and the triangles
/// that collapse (two corners in one cell) or repeat dropped. The cell starts at
/// √(2 A / target) (A the surface area: a closed surface of cells of side s has about
/// 2 A / s² triangles) and grows by 25 % until the count is within the target. A mesh
/// within the target is returned as it is.
pub fn decimate(mesh: &TriMesh, target: usize) -> TriMesh {
    let n = mesh.triangles.len();
    if n <= target {
        return mesh.clone();
    }
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for v in &mesh.vertices {
        for k in 0..3 {
            lo[k] = lo[k].min(v[k]);
            hi[k] = hi[k].max(v[k]);
        }
    }
    let diag = norm([0, 1, 2].map(|k| hi[k] - lo[k])).max(1e-9);
    let corner = |t: &[u32; 3], j: usize| mesh.vertices[t[j] as usize];
    let area: f64 = mesh
        .triangles
        .iter()
        .map(|t| {
            let (a, b, c) = (corner(t, 0), corner(t, 1), corner(t, 2));
            0.5 * norm(cross(
                [0, 1, 2].map(|k| b[k] - a[k]),
                [0, 1, 2].map(|k| c[k] - a[k]),
            ))
        })
        .sum();
    let mut cell = (2.0 * area / target.max(1) as f64).sqrt().max(diag * 1e-6);
    loop {
        let out = cluster(mesh, lo, cell);
        if out.triangles.len() <= target || cell > 2.0 * diag {
            return out;
        }
        cell *= 1.25;
    }
}

fn cluster(mesh: &TriMesh, lo: [f64; 3], cell: f64) -> TriMesh {
    use std::collections::{HashMap, HashSet};
    let mut cells: HashMap<[i64; 3], u32> = HashMap::new();
    let mut sums: Vec<([f64; 3], f64)> = Vec::new();
    let index: Vec<u32> = mesh
        .vertices
        .iter()
        .map(|v| {
            let key = [0, 1, 2].map(|k| ((v[k] - lo[k]) / cell).floor() as i64);
            let id = *cells.entry(key).or_insert_with(|| {
                sums.push(([0.0; 3], 0.0));
                (sums.len() - 1) as u32
            });
            let s = &mut sums[id as usize];
            for (a, x) in s.0.iter_mut().zip(v) {
                *a += x;
            }
            s.1 += 1.0;
            id
        })
        .collect();
    let mut seen: HashSet<[u32; 3]> = HashSet::new();
    let mut triangles = Vec::new();
    for t in &mesh.triangles {
        let m = t.map(|i| index[i as usize]);
        if m[0] == m[1] || m[1] == m[2] || m[0] == m[2] {
            continue;
        }
        let mut key = m;
        key.sort_unstable();
        if seen.insert(key) {
            triangles.push(m);
        }
    }
    TriMesh {
        vertices: sums
            .iter()
            .map(|(s, c)| s.map(|x| x / c.max(1.0)))
            .collect(),
        triangles,
    }
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
