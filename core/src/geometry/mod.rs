//! The hand's geometry: each link's `<collision>` shapes (its `<visual>` shapes where it
//! has no `<collision>`), or its `<visual>` shapes for pictures — boxes, cylinders,
//! spheres, capsules and meshes — in mm, posed in {A} by the same kinematics as the
//! contacts ([`crate::fk::Chains`]).
//!
//! Mesh names are resolved inside the package roots ([`resolve`]); a mesh that is not
//! there is a warning naming it and what is no longer checked (for the pictures, also a
//! `package://` name whose package is in no root), a name that leaves the roots or a file
//! that cannot be parsed is an [`Error::Mesh`].

pub mod collide;
pub mod mesh;
pub mod resolve;

use std::path::PathBuf;
use std::sync::Arc;

use graspc_codegen::Model;
use graspc_codegen::kinematics::Pose;
use graspc_codegen::model::ChainJoint;

pub use mesh::TriMesh;
pub use resolve::{PackageRoots, ResolveError, Resolved};

use crate::errors::Error;

/// A shape in its geometry frame, mm (URDF conventions: a box centred on the origin, a
/// cylinder and a capsule along z centred on the origin, a sphere about the origin).
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    /// Edge lengths along x, y, z.
    Box([f64; 3]),
    /// Radius and length along z.
    Cylinder {
        /// Radius, mm.
        radius: f64,
        /// Length along z, mm.
        length: f64,
    },
    /// Radius, mm.
    Sphere(f64),
    /// Radius and the length of its axis segment along z (the caps extend beyond it).
    Capsule {
        /// Radius, mm.
        radius: f64,
        /// Axis length along z, mm.
        length: f64,
    },
    /// A triangle mesh (its file, for messages).
    Mesh {
        /// The mesh file.
        file: PathBuf,
        /// Its triangles.
        mesh: Arc<TriMesh>,
    },
}

/// Which of a link's elements to read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Elements {
    /// `<collision>`, or `<visual>` for a link without `<collision>` (what the collision
    /// checks use).
    Collision,
    /// `<visual>` only (what the pictures draw).
    Visual,
}

/// One shape of a link.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkShape {
    /// The URDF link.
    pub link: String,
    /// The shape.
    pub geometry: Geometry,
    /// The element's origin in the link frame, mm.
    pub origin: Pose,
    /// The joints from {A}'s link to the link, root first.
    pub chain: Vec<ChainJoint>,
    /// Whether it came from a `<visual>` element.
    pub from_visual: bool,
    /// The URDF material's colour (RGBA, 0–1), when the element has one.
    pub rgba: Option<[f64; 4]>,
}

impl LinkShape {
    /// The shape's frame in {A} at joint displacements `q` (relative to q0).
    pub fn pose(&self, model: &Model, q: &[f64]) -> Pose {
        crate::fk::link_pose(model, &self.chain, q).compose(&self.origin)
    }
}

/// The shapes of a model's hand.
#[derive(Debug, Clone, Default)]
pub struct HandGeometry {
    /// The shapes, in URDF order.
    pub shapes: Vec<LinkShape>,
    /// What could not be read, each naming the element and what is no longer checked
    /// or drawn.
    pub warnings: Vec<String>,
    /// The URDF's joints as (parent link, child link, fixed): what the collision checks
    /// need to tell adjacent links.
    pub joints: Vec<(String, String, bool)>,
    /// The link pairs the model's SRDF (`srdf`) disables collision checks for, in its
    /// order (empty without one).
    pub disabled: Vec<(String, String)>,
}

/// Read the hand geometry of `model`'s URDF, resolving mesh names inside `roots`.
pub fn read(model: &Model, roots: &PackageRoots, which: Elements) -> Result<HandGeometry, Error> {
    let robot = graspc_codegen::model::read_urdf(&model.urdf_file)?;
    let unit = model.urdf_unit;
    let chains = crate::fk::Chains::new(model, &robot);
    let materials: std::collections::HashMap<&str, [f64; 4]> = robot
        .materials
        .iter()
        .filter_map(|m| m.color.as_ref().map(|c| (m.name.as_str(), *c.rgba)))
        .collect();
    let mut out = HandGeometry {
        joints: robot
            .joints
            .iter()
            .map(|j| {
                (
                    j.parent.link.clone(),
                    j.child.link.clone(),
                    matches!(j.joint_type, urdf_rs::JointType::Fixed),
                )
            })
            .collect(),
        ..HandGeometry::default()
    };
    let mut loaded: std::collections::HashMap<(PathBuf, [u64; 3]), Arc<TriMesh>> =
        std::collections::HashMap::new();
    for link in &robot.links {
        let elements: Vec<(&urdf_rs::Geometry, &urdf_rs::Pose, Option<[f64; 4]>, bool)> =
            if which == Elements::Collision && !link.collision.is_empty() {
                link.collision
                    .iter()
                    .map(|c| (&c.geometry, &c.origin, None, false))
                    .collect()
            } else {
                link.visual
                    .iter()
                    .map(|v| {
                        let rgba = v.material.as_ref().and_then(|m| {
                            m.color
                                .as_ref()
                                .map(|c| *c.rgba)
                                .or_else(|| materials.get(m.name.as_str()).copied())
                        });
                        (&v.geometry, &v.origin, rgba, true)
                    })
                    .collect()
            };
        if elements.is_empty() {
            continue;
        }
        let Some(chain) = chains.to(&link.name) else {
            out.warnings.push(format!(
                "link `{}` is not below {{A}}'s link `{}`: its geometry is not used",
                link.name, model.root_link
            ));
            continue;
        };
        let element = if which == Elements::Collision && !link.collision.is_empty() {
            "collision"
        } else {
            "visual"
        };
        for (geometry, origin, rgba, from_visual) in elements {
            let what = |w: &str| format!("link `{}`'s <{element}>: {w}", link.name);
            let g = match geometry {
                urdf_rs::Geometry::Box { size } => Geometry::Box(size.map(|s| s * unit)),
                urdf_rs::Geometry::Cylinder { radius, length } => Geometry::Cylinder {
                    radius: radius * unit,
                    length: length * unit,
                },
                urdf_rs::Geometry::Capsule { radius, length } => Geometry::Capsule {
                    radius: radius * unit,
                    length: length * unit,
                },
                urdf_rs::Geometry::Sphere { radius } => Geometry::Sphere(radius * unit),
                urdf_rs::Geometry::Mesh { filename, scale } => {
                    let scale = scale.map_or([1.0; 3], |s| *s);
                    if scale.iter().any(|s| !s.is_finite() || *s == 0.0) {
                        return Err(mesh_error(
                            model,
                            &link.name,
                            filename,
                            "its scale must be finite and non-zero".into(),
                        ));
                    }
                    let file = match roots.resolve(filename) {
                        Ok(Resolved::Found(f)) => f,
                        Ok(Resolved::Missing(f)) => {
                            out.warnings.push(what(&format!(
                                "mesh `{filename}` not found ({}): the link's shape is not {} there",
                                f.display(),
                                if which == Elements::Collision {
                                    "checked for collisions"
                                } else {
                                    "drawn"
                                }
                            )));
                            continue;
                        }
                        // a picture draws without a package it cannot find (named in
                        // the warning); the collision checks refuse to go on without it
                        Err(e @ ResolveError::UnknownPackage { .. })
                            if which == Elements::Visual =>
                        {
                            out.warnings.push(what(&format!(
                                "mesh not found: {e}: the link's shape is not drawn there"
                            )));
                            continue;
                        }
                        Err(e) => {
                            return Err(mesh_error(model, &link.name, filename, e.to_string()));
                        }
                    };
                    let key = (file.clone(), scale.map(f64::to_bits));
                    let mesh = match loaded.get(&key) {
                        Some(m) => m.clone(),
                        None => {
                            let m =
                                Arc::new(mesh::load(&file, roots, scale, unit).map_err(|e| {
                                    mesh_error(
                                        model,
                                        &link.name,
                                        filename,
                                        format!("{}: {e}", file.display()),
                                    )
                                })?);
                            loaded.insert(key, m.clone());
                            m
                        }
                    };
                    Geometry::Mesh { file, mesh }
                }
            };
            let finite = match &g {
                Geometry::Box(e) => e.iter().all(|x| x.is_finite() && *x > 0.0),
                Geometry::Cylinder { radius, length } | Geometry::Capsule { radius, length } => {
                    radius.is_finite() && length.is_finite() && *radius > 0.0 && *length >= 0.0
                }
                Geometry::Sphere(r) => r.is_finite() && *r > 0.0,
                Geometry::Mesh { .. } => true,
            };
            if !finite {
                out.warnings.push(what(
                    "a dimension is not positive and finite: the shape is not used",
                ));
                continue;
            }
            out.shapes.push(LinkShape {
                link: link.name.clone(),
                geometry: g,
                origin: Pose::from_xyz_rpy(origin.xyz.map(|x| x * unit), *origin.rpy),
                chain: chain.clone(),
                from_visual,
                rgba,
            });
        }
    }
    if let Some(srdf) = &model.srdf_file {
        out.disabled = graspc_codegen::model::srdf::disabled_collisions(srdf)?;
        for (a, b) in &out.disabled {
            for l in [a, b] {
                if !robot.links.iter().any(|k| &k.name == l) {
                    out.warnings.push(format!(
                        "{}: `<disable_collisions>` names link `{l}`, which the URDF does not have (the pair is ignored)",
                        srdf.display()
                    ));
                }
            }
        }
    }
    Ok(out)
}

fn mesh_error(model: &Model, link: &str, mesh: &str, message: String) -> Error {
    Error::Mesh {
        file: model.urdf_file.clone(),
        link: link.to_string(),
        mesh: mesh.to_string(),
        message,
    }
}
