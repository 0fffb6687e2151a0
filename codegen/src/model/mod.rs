//! Loading and validating a model directory: `model.toml` (format in
//! `docs/model-format.md`) and the URDF it names.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::errors::{Location, ModelError};
use crate::shape::Shape;

mod raw;
pub mod srdf;
mod urdf;
mod validate;

use raw::RawModel;
use validate::{Ctx, check_size_limits};

/// Planar (n_u = 3) or spatial (n_u = 6) grasp. The single switch between the two.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// Motion in the x-y plane of {A}: u = (x, y, θ).
    Planar,
    /// Full 3-D motion: u = (x, y, z, α, β, γ).
    Spatial,
}

impl Kind {
    /// Number of virtual-chain coordinates.
    pub fn n_u(self) -> usize {
        match self {
            Kind::Planar => 3,
            Kind::Spatial => 6,
        }
    }

    /// Whether virtual-chain coordinate `i` is an angle.
    pub fn u_is_angle(self, i: usize) -> bool {
        match self {
            Kind::Planar => i == 2,
            Kind::Spatial => i >= 3,
        }
    }

    /// Components of the full strain [x, y, z, rx, ry, rz] a contact type selects (B_i).
    pub fn selection(self, t: ContactType) -> Option<&'static [usize]> {
        match (self, t) {
            (Kind::Planar, ContactType::Hard) => Some(&[0, 1]),
            (Kind::Planar, ContactType::Complete) => Some(&[0, 1, 5]),
            (Kind::Planar, ContactType::Soft) => None,
            (Kind::Spatial, ContactType::Hard) => Some(&[0, 1, 2]),
            (Kind::Spatial, ContactType::Soft) => Some(&[0, 1, 2, 5]),
            (Kind::Spatial, ContactType::Complete) => Some(&[0, 1, 2, 3, 4, 5]),
        }
    }
}

/// Contact type (paper Sec. II): the runtime's [`graspc_runtime::ContactKind`], read
/// from a model file by its name (`hard`, `soft`, `complete`).
pub use graspc_runtime::ContactKind as ContactType;

/// How a URDF joint moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointMotion {
    /// Rotation about the unit axis (revolute and continuous joints).
    Revolute([f64; 3]),
    /// Translation along the unit axis, in mm.
    Prismatic([f64; 3]),
    /// No motion.
    Fixed,
}

/// How a joint's value is obtained.
#[derive(Debug, Clone, PartialEq)]
pub enum JointValue {
    /// q0[k] + q[k] for actuated joint number k.
    Actuated(usize),
    /// multiplier · (q0 + q)[k] + offset, following actuated joint k.
    Mimic {
        /// The leader's index in q.
        leader: usize,
        /// URDF mimic multiplier.
        multiplier: f64,
        /// URDF mimic offset.
        offset: f64,
    },
    /// Fixed joints have no value.
    None,
}

/// A URDF joint on a kinematic chain, in graspc units.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainJoint {
    /// URDF name.
    pub name: String,
    /// Origin translation in the parent link's frame, mm.
    pub xyz: [f64; 3],
    /// Origin orientation (URDF roll, pitch, yaw), rad.
    pub rpy: [f64; 3],
    /// Motion type and axis.
    pub motion: JointMotion,
    /// Where its value comes from.
    pub value: JointValue,
    /// The joint's child link (its frame is the chain's pose after this joint).
    pub child: String,
}

/// A validated contact.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    /// Unique name.
    pub name: String,
    /// Hand link carrying {H}.
    pub link: String,
    /// Contact type.
    pub ctype: ContactType,
    /// Selected components of the full strain [x, y, z, rx, ry, rz].
    pub selection: Vec<usize>,
    /// Stiffness per selected component (N/mm or N·mm/rad).
    pub stiffness: Vec<f64>,
    /// {H} in the link frame: translation (mm) and rpy (rad).
    pub xyz: [f64; 3],
    /// See `xyz`.
    pub rpy: [f64; 3],
    /// {O} in the object frame {B}, when given; otherwise {O} = {H} at the start.
    pub object_pose: Option<([f64; 3], [f64; 3])>,
    /// The inward unit normal (into the object) in {O}, when the model gives it (soft
    /// contacts: always ±z of {O}). Without it the normal is derived when the system is
    /// built (see [`crate::grasp::GraspSystem::normals`]).
    pub normal: Option<[f64; 3]>,
    /// The direction the contact's pad faces (into the object), a unit vector in {O},
    /// for a hard or complete contact without `normal`: what `place` turns along the
    /// inward surface normal. Not used by the physics (the normal is derived from the
    /// shape when the system is built).
    pub pad_axis: Option<[f64; 3]>,
    /// Coulomb friction coefficient μ (|f_t| ≤ μ f_n), when given.
    pub friction: Option<f64>,
    /// Soft contacts: torsional friction coefficient μ_t, mm (|m_n| ≤ μ_t f_n), when given.
    pub torsional_friction: Option<f64>,
    /// Smallest admissible normal force, N (default 0).
    pub min_normal_force: f64,
    /// Declared distance of the contact point from the object's surface at the start, mm
    /// (positive: outside), when the model gives `gap`; checked against the shape when
    /// the object declares one. For a unilateral contact it is the initial gap g ≥ 0
    /// along the normal that the contact must close before it carries force.
    pub gap: Option<f64>,
    /// Whether the contact is unilateral (`unilateral = true`): it carries force only
    /// while closed, f = a K_c (p_oh − g n̂) with a ∈ {0, 1} its state (docs/design.md,
    /// "Unilateral contacts"; `docs/model-format.md`).
    pub unilateral: bool,
    /// Joints from {A} to the link, root first.
    pub chain: Vec<ChainJoint>,
}

/// A validated model, in graspc units (mm, N, rad).
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// Model name (the directory name).
    pub name: String,
    /// The model directory.
    pub dir: PathBuf,
    /// Free text.
    pub description: String,
    /// Planar or spatial.
    pub kind: Kind,
    /// Actuated joints, q order.
    pub joints: Vec<String>,
    /// Whether each actuated joint is prismatic (its q is in mm, its k_q in N/mm).
    pub prismatic: Vec<bool>,
    /// Initial configuration.
    pub q0: Vec<f64>,
    /// Initial object pose.
    pub u0: Vec<f64>,
    /// Initial joint stiffness.
    pub kq0: Vec<f64>,
    /// Lower stiffness bounds.
    pub kq_min: Vec<f64>,
    /// Upper stiffness bounds.
    pub kq_max: Vec<f64>,
    /// Synergy names.
    pub synergies: Vec<String>,
    /// S, #q rows of #σ values.
    pub s: Vec<Vec<f64>>,
    /// Optional σ bounds.
    pub sigma_bounds: Option<(Vec<f64>, Vec<f64>)>,
    /// The synergy compliance c_σ = 1/k_σ of every synergy, rad/(N·mm) (`[synergy]
    /// stiffness`, the soft synergies of docs/design.md); empty for rigid synergies
    /// (k_σ = ∞, the default).
    pub synergy_compliance: Vec<f64>,
    /// Whether each actuated joint is locked (`[hand] locked`, or `--lock`): infinite
    /// joint stiffness, its q equal to its reference (docs/design.md, "Locked joints");
    /// all `false` when none is.
    pub locked: Vec<bool>,
    /// Contacts in file order.
    pub contacts: Vec<Contact>,
    /// Length scale given in the file, mm.
    pub length_scale: Option<f64>,
    /// The object's shape in {B}, when `[object]` declares one.
    pub shape: Option<Shape>,
    /// The link whose frame is {A}.
    pub root_link: String,
    /// URDF position limits of the actuated joints (q order; absolute, rad or mm), when
    /// the URDF gives them (revolute and prismatic joints; continuous joints have none).
    pub joint_limits: Vec<Option<(f64, f64)>>,
    /// URDF `<limit effort>` of the actuated joints (q order; N·mm for revolute, N for
    /// prismatic joints), when the URDF gives a positive one.
    pub joint_efforts: Vec<Option<f64>>,
    /// `[operating] sigma`: the synergy references the hand is operated at, which the
    /// commands reach from the unloaded start by continuation (docs/design.md,
    /// "Operating state"); the generated code keeps the unloaded start.
    pub operating_sigma: Option<Vec<f64>>,
    /// The URDF file.
    pub urdf_file: PathBuf,
    /// The SRDF file whose `<disable_collisions>` pairs the collision checks skip
    /// (`srdf` in model.toml, relative to the model's directory), when given.
    pub srdf_file: Option<PathBuf>,
    /// mm per URDF length unit (1000 for metres, 1 for millimetres).
    pub urdf_unit: f64,
    /// Warnings found while loading (e.g. a likely wrong `urdf_length_unit`, a contact
    /// allowed off the surface by `--allow-gap`).
    pub warnings: Vec<String>,
}

impl Model {
    /// Number of contact force components.
    pub fn n_c(&self) -> usize {
        self.contacts.iter().map(|c| c.selection.len()).sum()
    }
    /// Number of actuated joints.
    pub fn n_q(&self) -> usize {
        self.joints.len()
    }
    /// Number of synergies.
    pub fn n_s(&self) -> usize {
        self.synergies.len()
    }
    /// Number of virtual-chain coordinates.
    pub fn n_u(&self) -> usize {
        self.kind.n_u()
    }
}

/// Whether `name` can name a model: any directory name without control characters (a
/// newline would end the generated file's doc comments); its Rust identifiers are
/// derived by [`crate::names::rust_identifier`].
pub fn is_model_name(name: &str) -> bool {
    !name.is_empty() && name != "." && name != ".." && !name.chars().any(char::is_control)
}

/// Whether `name` is a lower-case Rust identifier as it is (no mangling needed).
pub fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_lowercase() || c == '_')
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
        && name != "_"
}

/// Read a URDF file within the limits (`crate::limits`): its size before it is read, its
/// markup (element counts, nesting) in a streaming pass before the URDF reader builds
/// its document tree. The only way graspc reads a URDF.
pub fn read_urdf(file: &Path) -> Result<urdf_rs::Robot, ModelError> {
    let src = crate::limits::read_bounded(file, crate::limits::MAX_URDF_BYTES)?;
    crate::limits::check_urdf_markup(file, &src)?;
    urdf_rs::read_from_string(&src).map_err(|e| ModelError::Urdf {
        file: file.to_path_buf(),
        message: e.to_string(),
    })
}

/// How one load reads a model: the options a caller chooses per load (the CLI's
/// `--lock` and `--allow-units`), never process-wide. The default reads the files as
/// they are and refuses a unit mismatch.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
#[non_exhaustive]
pub struct LoadOptions {
    /// Joints to lock in addition to those the file locks ([`Model::lock`]).
    pub lock: Vec<String>,
    /// Accept a hand, contact offsets and object whose sizes disagree by more than a
    /// factor of 100 ([`ModelError::UnitMismatch`]): the mismatch becomes a warning.
    pub allow_units: bool,
    /// Start from the unloaded state even where the model declares `[operating] sigma`
    /// (the CLI's `--from-unloaded`; read by the facade, not by the loader).
    pub from_unloaded: bool,
}

impl LoadOptions {
    /// The default options: nothing locked, a unit mismatch refused.
    pub fn new() -> Self {
        Self::default()
    }

    /// These options with the joints `lock` locked in addition to the file's.
    pub fn with_lock(mut self, lock: &[String]) -> Self {
        self.lock = lock.to_vec();
        self
    }

    /// These options starting every command from the unloaded state (`true`) or from the
    /// model's `[operating] sigma` (`false`, the default).
    pub fn with_from_unloaded(mut self, from_unloaded: bool) -> Self {
        self.from_unloaded = from_unloaded;
        self
    }

    /// These options with a unit mismatch accepted (`true`) or refused (`false`).
    pub fn with_allow_units(mut self, allow: bool) -> Self {
        self.allow_units = allow;
        self
    }

    /// Whether these are the default options (a load that any compiled-in code of the
    /// same files answers as well).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

/// Load and validate the model in directory `dir` (its `model.toml` and URDF).
pub fn load(dir: &Path) -> Result<Model, ModelError> {
    load_with(dir, &LoadOptions::default())
}

/// [`load`] with the options `opts`: a unit mismatch accepted when they say so, the
/// joints they name locked.
pub fn load_with(dir: &Path, opts: &LoadOptions) -> Result<Model, ModelError> {
    let file = dir.join("model.toml");
    let src = crate::limits::read_bounded(&file, crate::limits::MAX_MODEL_TOML_BYTES)?;
    // `.` or `..` names no folder: the folder it is (`graspc fk .` in a model directory)
    let named = |d: &Path| d.file_name().and_then(|n| n.to_str()).map(str::to_string);
    let name = named(dir)
        .or_else(|| dir.canonicalize().ok().as_deref().and_then(named))
        .unwrap_or_default();
    let mut model = parse_with(&name, dir, &file, &src, opts)?;
    model.lock(&opts.lock)?;
    Ok(model)
}

/// Validate a model given as text (`file` names it in messages; the URDF is read from
/// `dir`): the raw file (`raw.rs`), then each section against the URDF (`validate.rs`,
/// `urdf.rs`), in the order below.
pub fn parse(name: &str, dir: &Path, file: &Path, src: &str) -> Result<Model, ModelError> {
    parse_with(name, dir, file, src, &LoadOptions::default())
}

/// [`parse`] with the options `opts` (their `allow_units`; locking is [`load_with`]'s).
pub fn parse_with(
    name: &str,
    dir: &Path,
    file: &Path,
    src: &str,
    opts: &LoadOptions,
) -> Result<Model, ModelError> {
    let cx = Ctx { file, src };
    if !is_model_name(name) {
        return Err(ModelError::InvalidField {
            file: file.to_path_buf(),
            field: "(model directory name)".into(),
            location: None,
            message: format!(
                "{name:?} is not a valid model name: a model directory's name must not be empty nor contain control characters"
            ),
        });
    }
    // the TOML reader builds a value tree: bound it before it runs
    crate::limits::check_toml_size(file, src)?;
    let raw: RawModel = toml::from_str(src).map_err(|e| ModelError::Toml {
        file: file.to_path_buf(),
        location: e.span().map(|s| Location::of_offset(src, s.start)),
        message: e.message().trim().to_string(),
    })?;
    let kind = *raw.kind.get_ref();
    check_size_limits(file, &raw, kind)?;

    let (unit, urdf_path, tree) = validate::urdf(&cx, &raw, dir)?;
    let validate::Hand {
        joints,
        prismatic,
        q0,
        locked,
    } = validate::hand(&cx, &raw, &tree)?;
    let (u0, shape) = validate::object(&cx, &raw, kind)?;
    let (kq0, kq_min, kq_max) = validate::stiffness(&cx, &raw, &joints)?;
    let (names, s, sigma_bounds) = validate::synergy(&cx, &raw, joints.len())?;
    let synergy_compliance = validate::synergy_stiffness(&cx, &raw, names.len())?;
    let operating_sigma = validate::operating(&cx, &raw, names.len(), sigma_bounds.as_ref())?;
    let root = validate::root_link(&cx, &raw, &tree, &urdf_path)?;
    let contacts = validate::contacts(
        &cx,
        &raw,
        kind,
        &tree,
        &urdf_path,
        &root,
        &joints,
        shape.as_ref(),
    )?;
    validate::every_joint_moves_a_contact(&cx, &raw, &joints, &contacts)?;
    let length_scale = validate::length_scale(&cx, &raw)?;
    let srdf_file = validate::srdf(&cx, &raw, dir)?;

    let joint_limits = joints
        .iter()
        .map(|j| tree.joint(j).and_then(|u| u.limit))
        .collect();
    let joint_efforts = joints
        .iter()
        .map(|j| tree.joint(j).and_then(|u| u.effort))
        .collect();
    let mut model = Model {
        name: name.to_string(),
        dir: dir.to_path_buf(),
        description: raw.description.unwrap_or_default(),
        kind,
        joints,
        prismatic,
        q0,
        u0,
        kq0,
        kq_min,
        kq_max,
        synergies: names,
        s,
        sigma_bounds,
        synergy_compliance,
        locked,
        contacts,
        length_scale,
        shape,
        root_link: root,
        joint_limits,
        joint_efforts,
        operating_sigma,
        urdf_file: urdf_path,
        srdf_file,
        urdf_unit: unit,
        warnings: Vec::new(),
    };
    // the unit check first: a unit mistake also puts every contact off the surface, and
    // the unit is the mistake to name
    let mismatch = validate::unit_mismatch(file, &model);
    if let Some(e) = &mismatch {
        if !opts.allow_units {
            return mismatch.map_or(Ok(model), Err);
        }
        let said = e.to_string();
        model.warnings.push(format!(
            "{} (accepted: --allow-units)",
            said.trim_end_matches(" (--allow-units accepts it)")
        ));
    }
    validate::length_scale_range(&cx, raw.length_scale.as_ref(), &model)?;
    let contact_spans: Vec<_> = raw.contact.iter().map(|c| c.name.span()).collect();
    validate::check_surface(&cx, &mut model, &contact_spans)?;
    // (an accepted mismatch already says what the object's distance would)
    if let Some(w) = validate::object_distance_warning(&model).filter(|_| mismatch.is_none()) {
        model.warnings.push(w);
    }
    Ok(model)
}

impl Model {
    /// Lock the joints `names` in addition to those the file locks (the CLI's `--lock`):
    /// an unknown name is [`ModelError::UnknownLockedJoint`], which lists the joints.
    pub fn lock(&mut self, names: &[String]) -> Result<(), ModelError> {
        for n in names {
            match self.joints.iter().position(|j| j == n) {
                Some(k) => self.locked[k] = true,
                None => {
                    return Err(ModelError::UnknownLockedJoint {
                        name: n.clone(),
                        file: self.dir.join("model.toml"),
                        field: "--lock".into(),
                        joints: self.joints.join(", "),
                    });
                }
            }
        }
        Ok(())
    }

    /// The hand's size, mm: the largest distance of a link origin on a contact chain
    /// from {A} at q0 (the size the unit check compares, [`ModelError::UnitMismatch`]).
    pub fn hand_size(&self) -> f64 {
        validate::hand_size(self)
    }

    /// Whether any joint is locked.
    pub fn any_locked(&self) -> bool {
        self.locked.iter().any(|&l| l)
    }
}

/// Whether contacts off the declared surface are accepted (with a warning) instead of
/// refused: the CLI's `--allow-gap`. Process-wide, off by default.
static ALLOW_GAP: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Accept (`true`) or refuse (`false`, the default) contacts that do not touch the
/// declared object shape at the start; accepted misses become [`Model::warnings`].
pub fn set_allow_gap(allow: bool) {
    ALLOW_GAP.store(allow, std::sync::atomic::Ordering::Relaxed);
}

/// Relative tolerance of the surface checks: a contact point lies on the surface when
/// its distance is at most `SURFACE_TOLERANCE` × the model's length scale (printed
/// geometry has three to four significant digits), and a given normal is the surface
/// normal when the angle between them is at most `SURFACE_TOLERANCE` rad.
pub const SURFACE_TOLERANCE: f64 = 1e-3;

pub use validate::UNIT_RATIO;
