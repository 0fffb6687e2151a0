//! The URDF's `<visual>` geometry for the pictures: boxes, cylinders and spheres (with
//! their origins, in the link frame), posed in {A} by the same forward kinematics as the
//! rest of the picture ([`graspc_codegen::grasp::chain_pose_numeric`], joint values
//! q0 + q; mimic joints follow their leader; a movable joint that is not actuated stands
//! at 0). Meshes (and capsules) are counted, not drawn.

use std::collections::HashMap;

use graspc_codegen::Model;
use graspc_codegen::kinematics::Pose;
use graspc_codegen::model::{ChainJoint, JointMotion, JointValue};

use crate::errors::Error;

/// A primitive visual shape, mm, in its visual frame (URDF conventions: a box centred on
/// the origin, a cylinder along z centred on the origin, a sphere about the origin).
#[derive(Debug, Clone, Copy, PartialEq)]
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
}

/// The visuals of a model's URDF.
#[derive(Debug, Clone, Default)]
pub struct Visuals {
    /// The drawable ones.
    pub items: Vec<Visual>,
    /// Visuals not drawn: meshes and capsules (and shapes with a negative or non-finite
    /// dimension), and visuals of links not connected to {A}'s link.
    pub skipped: usize,
    /// Drawable visuals beyond the drawing budget [`MAX_DRAWN_VISUALS`], not drawn.
    pub over_budget: usize,
}

/// Most visuals a picture draws (the first ones in URDF order; the rest are counted in
/// [`Visuals::over_budget`] and named in a warning). Each drawn visual is one polygon per
/// view of at most 144 points of ≈ 16 bytes (a cylinder's hull; a box's has at most 8),
/// ≈ 2.5 kB: at most ≈ 7.5 MB over three views, and a picture's time stays about a second.
/// The shipped models draw at most 40.
pub const MAX_DRAWN_VISUALS: usize = 1000;

/// Read the `<visual>` elements of the model's URDF (lengths converted by the model's
/// `urdf_length_unit`).
pub fn read(model: &Model) -> Result<Visuals, Error> {
    // the same bounded reader as the model's load (limits on the file and its markup)
    let robot = graspc_codegen::model::read_urdf(&model.urdf_file)?;
    let unit = model.urdf_unit;
    let index: HashMap<&str, usize> = model
        .joints
        .iter()
        .enumerate()
        .map(|(k, n)| (n.as_str(), k))
        .collect();
    let parent: HashMap<&str, &urdf_rs::Joint> = robot
        .joints
        .iter()
        .map(|j| (j.child.link.as_str(), j))
        .collect();
    let chain_to = |link: &str| -> Option<Vec<ChainJoint>> {
        let mut out = Vec::new();
        let mut cur = link;
        while cur != model.root_link {
            let j = parent.get(cur)?;
            let axis = *j.axis.xyz;
            let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
            let unit_axis = if n > 1e-9 {
                axis.map(|a| a / n)
            } else {
                [1.0, 0.0, 0.0]
            };
            use urdf_rs::JointType as T;
            let motion = match j.joint_type {
                T::Revolute | T::Continuous => JointMotion::Revolute(unit_axis),
                T::Prismatic => JointMotion::Prismatic(unit_axis),
                _ => JointMotion::Fixed,
            };
            let value = match (&j.mimic, motion) {
                (_, JointMotion::Fixed) => JointValue::None,
                (Some(m), _) => match index.get(m.joint.as_str()) {
                    Some(&leader) => JointValue::Mimic {
                        leader,
                        multiplier: m.multiplier.unwrap_or(1.0),
                        offset: m.offset.unwrap_or(0.0)
                            * if matches!(motion, JointMotion::Prismatic(_)) {
                                unit
                            } else {
                                1.0
                            },
                    },
                    None => JointValue::None,
                },
                (None, _) => index
                    .get(j.name.as_str())
                    .map_or(JointValue::None, |&k| JointValue::Actuated(k)),
            };
            out.push(ChainJoint {
                name: j.name.clone(),
                xyz: j.origin.xyz.map(|x| x * unit),
                rpy: *j.origin.rpy,
                motion,
                value,
                child: j.child.link.clone(),
            });
            cur = j.parent.link.as_str();
            if out.len() > robot.joints.len() {
                return None;
            }
        }
        out.reverse();
        Some(out)
    };
    let mut v = Visuals::default();
    for link in &robot.links {
        for vis in &link.visual {
            let shape = match &vis.geometry {
                urdf_rs::Geometry::Box { size } => Some(VisualShape::Box(size.map(|s| s * unit))),
                urdf_rs::Geometry::Cylinder { radius, length } => Some(VisualShape::Cylinder {
                    radius: radius * unit,
                    length: length * unit,
                }),
                urdf_rs::Geometry::Sphere { radius } => Some(VisualShape::Sphere(radius * unit)),
                _ => None,
            };
            let finite = |s: &VisualShape| match *s {
                VisualShape::Box(e) => e.iter().all(|x| x.is_finite() && *x >= 0.0),
                VisualShape::Cylinder { radius, length } => {
                    radius.is_finite() && length.is_finite() && radius >= 0.0 && length >= 0.0
                }
                VisualShape::Sphere(r) => r.is_finite() && r >= 0.0,
            };
            let Some(shape) = shape.filter(finite) else {
                v.skipped += 1;
                continue;
            };
            if v.items.len() >= MAX_DRAWN_VISUALS {
                v.over_budget += 1;
                continue;
            }
            match chain_to(&link.name) {
                Some(chain) => v.items.push(Visual {
                    link: link.name.clone(),
                    shape,
                    origin: Pose::from_xyz_rpy(vis.origin.xyz.map(|x| x * unit), *vis.origin.rpy),
                    chain,
                }),
                None => v.skipped += 1,
            }
        }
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
    /// a sphere's centre alone (its projection is the disc of its radius).
    pub fn outline_points(&self, model: &Model, q: &[f64]) -> Vec<[f64; 3]> {
        let t = self.pose(model, q);
        let at = |p: [f64; 3]| t.compose(&Pose::from_xyz_rpy(p, [0.0; 3])).p;
        match self.shape {
            VisualShape::Box(e) => (0..8)
                .map(|i| {
                    let s = |b: usize| if (i >> b) & 1 == 1 { 0.5 } else { -0.5 };
                    at([s(0) * e[0], s(1) * e[1], s(2) * e[2]])
                })
                .collect(),
            VisualShape::Cylinder { radius, length } => (0..144)
                .map(|i| {
                    let a = (i % 72) as f64 * std::f64::consts::TAU / 72.0;
                    let z = if i < 72 { -0.5 * length } else { 0.5 * length };
                    at([radius * a.cos(), radius * a.sin(), z])
                })
                .collect(),
            VisualShape::Sphere(_) => vec![t.p],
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
