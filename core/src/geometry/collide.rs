//! Link–object and link–link distances and penetration depths with the parry collision
//! library (`parry3d-f64`), on the hand's collision shapes posed by the solvers'
//! kinematics.
//!
//! Shapes: primitives as the URDF gives them; a mesh by its convex hull, so that the
//! penetration depth is defined for open meshes too (a concave link is checked as its
//! hull: conservative, it may report a collision the mesh itself would not have).
//!
//! Which link pairs are checked: not two links of one rigid body (joined by fixed
//! joints), not two bodies joined by a movable joint (adjacent in the chain), and not two
//! bodies whose shapes already touch or overlap at the URDF's zero posture (every joint at
//! 0: the pairs the URDF's author built to touch, as a knuckle's housing around its
//! neighbour), nor a pair the model's SRDF lists in `<disable_collisions>` (`srdf` in
//! model.toml). Every other pair is checked.
//!
//! The queries are parry's and need graspc's `collision` feature (the command line and
//! the Python package have it); without it, [`colliders`] is
//! [`Error::FeatureDisabled`] and [`Colliders`] has no value.

use graspc_codegen::Model;
#[cfg(not(feature = "collision"))]
use graspc_codegen::kinematics::Pose;
#[cfg(not(feature = "collision"))]
use graspc_codegen::shape::Shape;

use super::HandGeometry;
use crate::errors::Error;

#[cfg(feature = "collision")]
mod parry;
#[cfg(feature = "collision")]
pub use parry::{Colliders, object_shape};

/// The clearance between two shapes: their distance, negative when they overlap (the
/// penetration depth), with the closest (or deepest) points, mm, in {A}.
#[derive(Debug, Clone, PartialEq)]
pub struct Clearance {
    /// The first link.
    pub a: String,
    /// The second link, or `object`.
    pub b: String,
    /// Distance, mm (negative: penetration depth).
    pub distance: f64,
    /// The point of `a`, mm, in {A}.
    pub point_a: [f64; 3],
    /// The point of `b`, mm, in {A}.
    pub point_b: [f64; 3],
}

/// The colliders of `geometry` (read with [`crate::geometry::Elements::Collision`]),
/// with the pairs to check decided at the zero posture.
pub fn colliders(model: &Model, geometry: &HandGeometry) -> Result<Colliders, Error> {
    #[cfg(feature = "collision")]
    return Ok(Colliders::new(model, geometry));
    #[cfg(not(feature = "collision"))]
    {
        let _ = (model, geometry);
        Err(Error::FeatureDisabled {
            feature: "collision",
            what: "checking a hand's collision geometry",
        })
    }
}

#[cfg(all(test, not(feature = "collision")))]
mod tests {
    /// A build without parry refuses a hand's collision geometry by name.
    #[test]
    fn without_the_collision_feature_geometry_is_the_named_error() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/rrr2d");
        let model = graspc_codegen::model::load(&dir).expect("rrr2d loads");
        let geometry = super::HandGeometry {
            shapes: Vec::new(),
            warnings: Vec::new(),
            joints: Vec::new(),
            disabled: Vec::new(),
        };
        // `Colliders` has no value without the feature: the result can only be an error
        let Err(e) = super::colliders(&model, &geometry);
        assert_eq!(e.kind(), "feature_disabled", "{e}");
        assert!(e.to_string().contains("`collision` feature"), "{e}");
    }
}

/// Without the `collision` feature no colliders exist (the type has no value).
#[cfg(not(feature = "collision"))]
pub enum Colliders {}

#[cfg(not(feature = "collision"))]
impl Colliders {
    /// What could not be made a shape.
    pub fn warnings(&self) -> &[String] {
        match *self {}
    }

    /// Whether links `a` and `b` are one rigid body.
    pub fn rigidly_joined(&self, _a: &str, _b: &str) -> bool {
        match *self {}
    }

    /// The pairs of links checked against each other, by name.
    pub fn checked_pairs(&self) -> Vec<(String, String)> {
        match *self {}
    }

    /// The clearance of every checked link pair at joint displacements `q`.
    pub fn links(&self, _geometry: &HandGeometry, _model: &Model, _q: &[f64]) -> Vec<Clearance> {
        match *self {}
    }

    /// The clearance of every link with shapes from the object.
    pub fn object(
        &self,
        _geometry: &HandGeometry,
        _model: &Model,
        _q: &[f64],
        _shape: &Shape,
        _t_ab: &Pose,
    ) -> Vec<Clearance> {
        match *self {}
    }
}
