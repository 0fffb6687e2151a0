//! Object shapes declared in `[object]` (sphere, box, cylinder), in the object frame {B},
//! mm: signed distance to the surface, outward surface normal and closest surface point.
//! Planar models use the shapes' sections by the x-y plane of {B} (a sphere or a
//! cylinder is a disc, a box a rectangle); the z coordinate is ignored.

use crate::model::Kind;

/// An object's shape in {B}, centred on the origin of {B}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// A ball of this radius, mm.
    Sphere {
        /// Radius, mm.
        radius: f64,
    },
    /// A box with these full edge lengths along x, y, z of {B}, mm.
    Box {
        /// Edge lengths, mm (planar: z is ignored).
        size: [f64; 3],
    },
    /// A cylinder about the z axis of {B}: radius and full length, mm.
    Cylinder {
        /// Radius, mm.
        radius: f64,
        /// Full length along z of {B}, mm (planar: ignored).
        length: f64,
    },
}

impl Shape {
    /// Short name (`sphere`, `box`, `cylinder`).
    pub fn kind_name(&self) -> &'static str {
        match self {
            Shape::Sphere { .. } => "sphere",
            Shape::Box { .. } => "box",
            Shape::Cylinder { .. } => "cylinder",
        }
    }

    /// The largest distance of a surface point from the origin of {B}, mm.
    pub fn extent(&self, kind: Kind) -> f64 {
        match (self, kind) {
            (Shape::Sphere { radius }, _) => *radius,
            (Shape::Box { size }, Kind::Planar) => 0.5 * size[0].hypot(size[1]),
            (Shape::Box { size }, Kind::Spatial) => {
                0.5 * (size[0] * size[0] + size[1] * size[1] + size[2] * size[2]).sqrt()
            }
            (Shape::Cylinder { radius, .. }, Kind::Planar) => *radius,
            (Shape::Cylinder { radius, length }, Kind::Spatial) => radius.hypot(0.5 * length),
        }
    }

    /// Signed distance of `p` (in {B}, mm) from the surface: positive outside, negative
    /// inside; and the outward unit normal of the surface at the closest point (the
    /// gradient of the distance; at the exact centre of a sphere or disc, +x).
    pub fn distance_and_normal(&self, kind: Kind, p: [f64; 3]) -> (f64, [f64; 3]) {
        let planar = kind == Kind::Planar;
        let p = if planar { [p[0], p[1], 0.0] } else { p };
        match *self {
            Shape::Sphere { radius } => {
                let r = norm(p);
                let n = if r > 0.0 {
                    p.map(|x| x / r)
                } else {
                    [1.0, 0.0, 0.0]
                };
                (r - radius, n)
            }
            Shape::Cylinder { radius, length } => {
                let rho = p[0].hypot(p[1]);
                let radial = if rho > 0.0 {
                    [p[0] / rho, p[1] / rho, 0.0]
                } else {
                    [1.0, 0.0, 0.0]
                };
                let dr = rho - radius;
                if planar {
                    return (dr, radial);
                }
                let dz = p[2].abs() - 0.5 * length;
                let axial = [0.0, 0.0, if p[2] >= 0.0 { 1.0 } else { -1.0 }];
                box_like(&[(dr, radial), (dz, axial)])
            }
            Shape::Box { size } => {
                let axes = if planar { 2 } else { 3 };
                let faces: Vec<(f64, [f64; 3])> = (0..axes)
                    .map(|i| {
                        let mut n = [0.0; 3];
                        n[i] = if p[i] >= 0.0 { 1.0 } else { -1.0 };
                        (p[i].abs() - 0.5 * size[i], n)
                    })
                    .collect();
                box_like(&faces)
            }
        }
    }

    /// The surface point closest to `p` (in {B}, mm).
    pub fn closest_point(&self, kind: Kind, p: [f64; 3]) -> [f64; 3] {
        let (d, n) = self.distance_and_normal(kind, p);
        let mut c = [p[0] - d * n[0], p[1] - d * n[1], p[2] - d * n[2]];
        if kind == Kind::Planar {
            c[2] = p[2];
        }
        c
    }
}

/// The signed distance of an intersection of slabs (a box, or a cylinder as a disc slab
/// and a z slab), each given by its signed distance and outward direction: inside, the
/// largest; outside, the length of the positive parts.
fn box_like(faces: &[(f64, [f64; 3])]) -> (f64, [f64; 3]) {
    let outside: Vec<&(f64, [f64; 3])> = faces.iter().filter(|(d, _)| *d > 0.0).collect();
    if outside.is_empty() {
        let (d, n) = faces
            .iter()
            .copied()
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap_or((0.0, [1.0, 0.0, 0.0]));
        return (d, n);
    }
    let mut v = [0.0; 3];
    for (d, n) in &outside {
        for k in 0..3 {
            v[k] += d * n[k];
        }
    }
    let d = norm(v);
    (d, v.map(|x| x / d))
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_by_hand() {
        let s = Shape::Sphere { radius: 25.0 };
        let (d, n) = s.distance_and_normal(Kind::Spatial, [0.0, 30.0, 40.0]);
        assert!((d - 25.0).abs() < 1e-12 && (n[1] - 0.6).abs() < 1e-12);
        let b = Shape::Box {
            size: [20.0, 40.0, 60.0],
        };
        // inside, nearest face +y at 20
        let (d, n) = b.distance_and_normal(Kind::Spatial, [1.0, 15.0, 0.0]);
        assert!((d + 5.0).abs() < 1e-12 && n == [0.0, 1.0, 0.0]);
        // outside past an edge: (13, 24) beyond the corner (10, 20) in x-y: 3-4-5
        let (d, _) = b.distance_and_normal(Kind::Spatial, [13.0, 24.0, 0.0]);
        assert!((d - 5.0).abs() < 1e-12);
        let c = Shape::Cylinder {
            radius: 10.0,
            length: 40.0,
        };
        let (d, n) = c.distance_and_normal(Kind::Spatial, [0.0, 5.0, 21.0]);
        assert!((d - 1.0).abs() < 1e-12 && n == [0.0, 0.0, 1.0]);
        let p = c.closest_point(Kind::Spatial, [0.0, 12.0, 0.0]);
        assert!((p[1] - 10.0).abs() < 1e-12);
    }
}
