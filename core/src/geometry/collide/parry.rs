//! The collision queries on parry's shapes (the `collision` feature).

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use graspc_codegen::Model;
use graspc_codegen::kinematics::Pose;
use graspc_codegen::shape::Shape;
use parry3d_f64::math::{Pose as PPose, Vector};
use parry3d_f64::shape::SharedShape;

use super::super::{Geometry, HandGeometry, TriMesh};
use super::Clearance;

/// The closest shapes of two bodies: their clearance and the colliders' indices.
struct PairHit {
    distance: f64,
    point_a: [f64; 3],
    point_b: [f64; 3],
    i: usize,
    j: usize,
}

/// One collision shape: its link's body, its link, its parry shape and its frame in the
/// link frame.
struct Collider {
    body: usize,
    link: String,
    shape: SharedShape,
    shape_in_link: PPose,
    index: usize,
}

/// The hand's collision shapes and the pairs that are checked.
pub struct Colliders {
    items: Vec<Collider>,
    /// Each link's body (links joined by fixed joints share one).
    bodies: HashMap<String, usize>,
    /// Body pairs (lower index first) checked against each other.
    pairs: Vec<(usize, usize)>,
    /// What could not be made a shape (a flat mesh has no convex hull).
    pub warnings: Vec<String>,
}

/// A pose of graspc's kinematics as parry's.
fn ppose(t: &Pose) -> PPose {
    let r = &t.r.0;
    let m = parry3d_f64::math::Matrix::from_cols(
        Vector::new(r[0][0], r[1][0], r[2][0]),
        Vector::new(r[0][1], r[1][1], r[2][1]),
        Vector::new(r[0][2], r[1][2], r[2][2]),
    );
    PPose::from_parts(
        Vector::new(t.p[0], t.p[1], t.p[2]),
        parry3d_f64::math::Rotation::from_mat3(&m),
    )
}

fn arr(v: Vector) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// The parry shape of a geometry, and its frame in the geometry's frame (a parry
/// cylinder's axis is y, the URDF's z).
fn parry_shape(
    g: &Geometry,
    hulls: &mut HashMap<*const TriMesh, Option<SharedShape>>,
) -> Option<(SharedShape, PPose)> {
    let id = PPose::identity();
    match g {
        Geometry::Box(e) => Some((SharedShape::cuboid(0.5 * e[0], 0.5 * e[1], 0.5 * e[2]), id)),
        Geometry::Sphere(r) => Some((SharedShape::ball(*r), id)),
        Geometry::Cylinder { radius, length } => Some((
            SharedShape::cylinder(0.5 * length, *radius),
            PPose::rotation(Vector::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0)),
        )),
        Geometry::Capsule { radius, length } => {
            Some((SharedShape::capsule_z(0.5 * length, *radius), id))
        }
        Geometry::Mesh { mesh, .. } => hulls
            .entry(Arc::as_ptr(mesh))
            .or_insert_with(|| {
                let pts: Vec<Vector> = mesh
                    .vertices
                    .iter()
                    .map(|v| Vector::new(v[0], v[1], v[2]))
                    .collect();
                SharedShape::convex_hull(&pts)
            })
            .clone()
            .map(|s| (s, id)),
    }
}

/// The parry shape of an object, in {B}.
pub fn object_shape(shape: &Shape) -> (SharedShape, PPose) {
    match *shape {
        Shape::Sphere { radius } => (SharedShape::ball(radius), PPose::identity()),
        Shape::Box { size } => (
            SharedShape::cuboid(0.5 * size[0], 0.5 * size[1], 0.5 * size[2]),
            PPose::identity(),
        ),
        Shape::Cylinder { radius, length } => (
            SharedShape::cylinder(0.5 * length, radius),
            PPose::rotation(Vector::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0)),
        ),
    }
}

/// The clearance of two posed shapes.
fn clearance(
    p1: &PPose,
    s1: &SharedShape,
    p2: &PPose,
    s2: &SharedShape,
) -> Option<(f64, [f64; 3], [f64; 3])> {
    // parry's contact query gives the signed distance with the witness points; a
    // prediction distance of +∞ makes it answer for separated shapes too
    let c = parry3d_f64::query::contact(p1, s1.as_ref(), p2, s2.as_ref(), f64::INFINITY)
        .ok()
        .flatten()?;
    c.dist
        .is_finite()
        .then(|| (c.dist, arr(c.point1), arr(c.point2)))
}

impl Colliders {
    /// The colliders of `geometry` (read with [`crate::geometry::Elements::Collision`]), with the
    /// pairs to check decided at the zero posture.
    pub fn new(model: &Model, geometry: &HandGeometry) -> Self {
        // bodies: links joined by fixed joints
        let mut body_of: HashMap<String, usize> = HashMap::new();
        let mut parent: Vec<usize> = Vec::new();
        let id = |l: &str, body_of: &mut HashMap<String, usize>, parent: &mut Vec<usize>| {
            *body_of.entry(l.to_string()).or_insert_with(|| {
                parent.push(parent.len());
                parent.len() - 1
            })
        };
        fn find(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        let mut movable = Vec::new();
        for (p, c, fixed) in &geometry.joints {
            let a = id(p, &mut body_of, &mut parent);
            let b = id(c, &mut body_of, &mut parent);
            if *fixed {
                let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
                parent[rb] = ra;
            } else {
                movable.push((a, b));
            }
        }
        let mut warnings = Vec::new();
        let mut hulls = HashMap::new();
        let mut items = Vec::new();
        for (index, s) in geometry.shapes.iter().enumerate() {
            let b = id(&s.link, &mut body_of, &mut parent);
            let body = find(&mut parent, b);
            match parry_shape(&s.geometry, &mut hulls) {
                Some((shape, local)) => items.push(Collider {
                    body,
                    link: s.link.clone(),
                    shape,
                    shape_in_link: ppose(&s.origin) * local,
                    index,
                }),
                None => warnings.push(format!(
                    "link `{}`: a mesh without volume (no convex hull) is not checked for collisions",
                    s.link
                )),
            }
        }
        let mut adjacent = HashSet::new();
        for (a, b) in movable {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            adjacent.insert((ra.min(rb), ra.max(rb)));
        }
        let names: Vec<String> = body_of.keys().cloned().collect();
        let bodies = names
            .into_iter()
            .map(|n| {
                let b = body_of[&n];
                (n, find(&mut parent, b))
            })
            .collect();
        let mut c = Colliders {
            items,
            bodies,
            pairs: Vec::new(),
            warnings,
        };
        // every other body pair with shapes, minus those touching at the zero posture
        let bodies: Vec<usize> = {
            let mut b: Vec<usize> = c.items.iter().map(|i| i.body).collect();
            b.sort_unstable();
            b.dedup();
            b
        };
        // the pairs the SRDF disables, as bodies
        let disabled: HashSet<(usize, usize)> = geometry
            .disabled
            .iter()
            .filter_map(|(a, b)| {
                let (a, b) = (*c.bodies.get(a)?, *c.bodies.get(b)?);
                Some((a.min(b), a.max(b)))
            })
            .collect();
        let zero: Vec<f64> = model.q0.iter().map(|q| -q).collect();
        let posed = c.posed(geometry, model, &zero);
        for (i, &a) in bodies.iter().enumerate() {
            for &b in &bodies[i + 1..] {
                if adjacent.contains(&(a, b)) || disabled.contains(&(a, b)) {
                    continue;
                }
                let touching = c.pair_min(&posed, a, b).is_some_and(|h| h.distance <= 0.0);
                if !touching {
                    c.pairs.push((a, b));
                }
            }
        }
        c
    }

    /// Each collider's pose in {A} at joint displacements `q`.
    fn posed(&self, geometry: &HandGeometry, model: &Model, q: &[f64]) -> Vec<PPose> {
        self.items
            .iter()
            .map(|it| {
                let s = &geometry.shapes[it.index];
                ppose(&crate::fk::link_pose(model, &s.chain, q)) * it.shape_in_link
            })
            .collect()
    }

    /// The smallest clearance between the shapes of bodies `a` and `b`.
    fn pair_min(&self, posed: &[PPose], a: usize, b: usize) -> Option<PairHit> {
        let mut best: Option<PairHit> = None;
        for (i, x) in self.items.iter().enumerate().filter(|(_, x)| x.body == a) {
            for (j, y) in self.items.iter().enumerate().filter(|(_, y)| y.body == b) {
                let Some((d, pa, pb)) = clearance(&posed[i], &x.shape, &posed[j], &y.shape) else {
                    continue;
                };
                if best.as_ref().is_none_or(|b| d < b.distance) {
                    best = Some(PairHit {
                        distance: d,
                        point_a: pa,
                        point_b: pb,
                        i,
                        j,
                    });
                }
            }
        }
        best
    }

    /// What could not be made a shape (a flat mesh has no convex hull).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Whether links `a` and `b` are one rigid body (the same link, or joined by fixed
    /// joints).
    pub fn rigidly_joined(&self, a: &str, b: &str) -> bool {
        a == b || matches!((self.bodies.get(a), self.bodies.get(b)), (Some(x), Some(y)) if x == y)
    }

    /// The pairs of links checked against each other, by name.
    pub fn checked_pairs(&self) -> Vec<(String, String)> {
        let name = |b: usize| {
            self.items
                .iter()
                .find(|i| i.body == b)
                .map(|i| i.link.clone())
                .unwrap_or_default()
        };
        self.pairs
            .iter()
            .map(|&(a, b)| (name(a), name(b)))
            .collect()
    }

    /// The clearance of every checked link pair at joint displacements `q` (one per body
    /// pair: its closest shapes).
    pub fn links(&self, geometry: &HandGeometry, model: &Model, q: &[f64]) -> Vec<Clearance> {
        let posed = self.posed(geometry, model, q);
        self.pairs
            .iter()
            .filter_map(|&(a, b)| {
                self.pair_min(&posed, a, b).map(|h| Clearance {
                    a: self.items[h.i].link.clone(),
                    b: self.items[h.j].link.clone(),
                    distance: h.distance,
                    point_a: h.point_a,
                    point_b: h.point_b,
                })
            })
            .collect()
    }

    /// The clearance of every link with shapes from the object `shape` at `t_ab` (its
    /// frame {B} in {A}), at joint displacements `q`: one per link, its closest shape.
    pub fn object(
        &self,
        geometry: &HandGeometry,
        model: &Model,
        q: &[f64],
        shape: &Shape,
        t_ab: &Pose,
    ) -> Vec<Clearance> {
        let posed = self.posed(geometry, model, q);
        let (os, local) = object_shape(shape);
        let op = ppose(t_ab) * local;
        let mut per_link: Vec<Clearance> = Vec::new();
        for (i, it) in self.items.iter().enumerate() {
            let Some((d, pa, pb)) = clearance(&posed[i], &it.shape, &op, &os) else {
                continue;
            };
            match per_link.iter_mut().find(|c| c.a == it.link) {
                Some(c) if c.distance <= d => {}
                Some(c) => {
                    c.distance = d;
                    c.point_a = pa;
                    c.point_b = pb;
                }
                None => per_link.push(Clearance {
                    a: it.link.clone(),
                    b: "object".into(),
                    distance: d,
                    point_a: pa,
                    point_b: pb,
                }),
            }
        }
        per_link
    }
}
