//! The raw `model.toml` as serde reads it: every field with its span, nothing validated
//! (validation is `validate.rs`'s).

use serde::Deserialize;
use toml::Spanned;

use super::{ContactType, Kind};

/// One value for every entry, or one value per entry.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub(super) enum OneOrMany {
    One(f64),
    Many(Vec<f64>),
}

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawModel {
    pub(super) description: Option<String>,
    pub(super) kind: Spanned<Kind>,
    pub(super) urdf: Spanned<String>,
    pub(super) urdf_length_unit: Option<Spanned<String>>,
    pub(super) srdf: Option<Spanned<String>>,
    pub(super) root_link: Option<Spanned<String>>,
    pub(super) length_scale: Option<Spanned<f64>>,
    pub(super) hand: RawHand,
    pub(super) object: RawObject,
    pub(super) stiffness: RawStiffness,
    pub(super) synergy: RawSynergy,
    pub(super) operating: Option<RawOperating>,
    #[serde(default)]
    pub(super) contact: Vec<RawContact>,
}

/// `[operating]`: the state the hand is operated at, reached from the unloaded start.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawOperating {
    pub(super) sigma: Spanned<Vec<f64>>,
}

/// `[hand]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawHand {
    pub(super) joints: Spanned<Vec<Spanned<String>>>,
    pub(super) q0: Spanned<Vec<f64>>,
    pub(super) locked: Option<Spanned<Vec<Spanned<String>>>>,
}

/// `[object]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawObject {
    pub(super) u0: Spanned<Vec<f64>>,
    pub(super) shape: Option<Spanned<String>>,
    pub(super) radius: Option<Spanned<f64>>,
    pub(super) size: Option<Spanned<Vec<f64>>>,
    pub(super) length: Option<Spanned<f64>>,
}

/// `[stiffness]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawStiffness {
    pub(super) kq: Spanned<OneOrMany>,
    pub(super) kq_min: Spanned<OneOrMany>,
    pub(super) kq_max: Spanned<OneOrMany>,
}

/// `[synergy]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSynergy {
    pub(super) names: Spanned<Vec<String>>,
    pub(super) matrix: Spanned<Vec<Vec<f64>>>,
    pub(super) sigma_min: Option<Spanned<Vec<f64>>>,
    pub(super) sigma_max: Option<Spanned<Vec<f64>>>,
    pub(super) stiffness: Option<Spanned<OneOrMany>>,
}

/// One `[[contact]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawContact {
    pub(super) name: Spanned<String>,
    pub(super) link: Spanned<String>,
    #[serde(rename = "type")]
    pub(super) ctype: Spanned<ContactType>,
    pub(super) stiffness: Spanned<OneOrMany>,
    pub(super) rotational_stiffness: Option<Spanned<f64>>,
    #[serde(default)]
    pub(super) xyz: Option<Spanned<[f64; 3]>>,
    #[serde(default)]
    pub(super) rpy: Option<Spanned<[f64; 3]>>,
    pub(super) object_xyz: Option<Spanned<[f64; 3]>>,
    pub(super) object_rpy: Option<Spanned<[f64; 3]>>,
    pub(super) normal: Option<Spanned<Vec<f64>>>,
    pub(super) pad_axis: Option<Spanned<Vec<f64>>>,
    pub(super) friction: Option<Spanned<f64>>,
    pub(super) torsional_friction: Option<Spanned<f64>>,
    pub(super) min_normal_force: Option<Spanned<f64>>,
    pub(super) gap: Option<Spanned<f64>>,
    pub(super) unilateral: Option<Spanned<bool>>,
}
