//! Loading and validating a model directory: `model.toml` (format in
//! `docs/model-format.md`) and the URDF it names.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use crate::errors::{Location, ModelError};
use crate::shape::Shape;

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

/// Contact type (paper Sec. II).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ContactType {
    /// Hard finger: forces only.
    Hard,
    /// Soft finger: forces and the moment about the contact normal (z of {O}).
    Soft,
    /// Complete constraint: all forces and moments.
    Complete,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
enum OneOrMany {
    One(f64),
    Many(Vec<f64>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawModel {
    description: Option<String>,
    kind: Spanned<Kind>,
    urdf: Spanned<String>,
    urdf_length_unit: Option<Spanned<String>>,
    root_link: Option<Spanned<String>>,
    length_scale: Option<Spanned<f64>>,
    hand: RawHand,
    object: RawObject,
    stiffness: RawStiffness,
    synergy: RawSynergy,
    #[serde(default)]
    contact: Vec<RawContact>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHand {
    joints: Spanned<Vec<Spanned<String>>>,
    q0: Spanned<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObject {
    u0: Spanned<Vec<f64>>,
    shape: Option<Spanned<String>>,
    radius: Option<Spanned<f64>>,
    size: Option<Spanned<Vec<f64>>>,
    length: Option<Spanned<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStiffness {
    kq: Spanned<OneOrMany>,
    kq_min: Spanned<OneOrMany>,
    kq_max: Spanned<OneOrMany>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSynergy {
    names: Spanned<Vec<String>>,
    matrix: Spanned<Vec<Vec<f64>>>,
    sigma_min: Option<Spanned<Vec<f64>>>,
    sigma_max: Option<Spanned<Vec<f64>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawContact {
    name: Spanned<String>,
    link: Spanned<String>,
    #[serde(rename = "type")]
    ctype: Spanned<ContactType>,
    stiffness: Spanned<OneOrMany>,
    rotational_stiffness: Option<Spanned<f64>>,
    #[serde(default)]
    xyz: Option<Spanned<[f64; 3]>>,
    #[serde(default)]
    rpy: Option<Spanned<[f64; 3]>>,
    object_xyz: Option<Spanned<[f64; 3]>>,
    object_rpy: Option<Spanned<[f64; 3]>>,
    normal: Option<Spanned<Vec<f64>>>,
    friction: Option<Spanned<f64>>,
    torsional_friction: Option<Spanned<f64>>,
    min_normal_force: Option<Spanned<f64>>,
    gap: Option<Spanned<f64>>,
}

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
    /// Coulomb friction coefficient μ (|f_t| ≤ μ f_n), when given.
    pub friction: Option<f64>,
    /// Soft contacts: torsional friction coefficient μ_t, mm (|m_n| ≤ μ_t f_n), when given.
    pub torsional_friction: Option<f64>,
    /// Smallest admissible normal force, N (default 0).
    pub min_normal_force: f64,
    /// Declared distance of the contact point from the object's surface at the start, mm
    /// (positive: outside), when the model gives `gap`; checked against the shape.
    pub gap: Option<f64>,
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
    /// The URDF file.
    pub urdf_file: PathBuf,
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

struct Ctx<'a> {
    file: &'a Path,
    src: &'a str,
}

impl Ctx<'_> {
    fn loc(&self, span: std::ops::Range<usize>) -> Option<Location> {
        Some(Location::of_offset(self.src, span.start))
    }
    fn invalid(
        &self,
        field: impl Into<String>,
        span: std::ops::Range<usize>,
        message: impl Into<String>,
    ) -> ModelError {
        ModelError::InvalidField {
            file: self.file.to_path_buf(),
            field: field.into(),
            location: self.loc(span),
            message: message.into(),
        }
    }
    fn dim(
        &self,
        field: impl Into<String>,
        span: std::ops::Range<usize>,
        what: &'static str,
        expected: usize,
        found: usize,
    ) -> ModelError {
        ModelError::Dimension {
            file: self.file.to_path_buf(),
            field: field.into(),
            location: self.loc(span),
            what,
            expected,
            found,
        }
    }
    fn positive(
        &self,
        field: String,
        span: std::ops::Range<usize>,
        v: f64,
    ) -> Result<(), ModelError> {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(ModelError::NonPositive {
                file: self.file.to_path_buf(),
                field,
                location: self.loc(span),
                value: v,
            })
        }
    }
    fn finite(
        &self,
        field: &str,
        span: std::ops::Range<usize>,
        v: &[f64],
    ) -> Result<(), ModelError> {
        match v.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(self.invalid(
                format!("{field}[{i}]"),
                span,
                format!("value {} is not finite", v[i]),
            )),
            None => Ok(()),
        }
    }
    fn expand(
        &self,
        field: &str,
        v: &Spanned<OneOrMany>,
        n: usize,
    ) -> Result<Vec<f64>, ModelError> {
        match v.get_ref() {
            OneOrMany::One(x) => Ok(vec![*x; n]),
            OneOrMany::Many(xs) if xs.len() == n => Ok(xs.clone()),
            OneOrMany::Many(xs) => Err(self.dim(field, v.span(), "values", n, xs.len())),
        }
    }
}

/// The physical data of a contact (DESIGN.md, "Physical validity"): its inward normal in
/// {O} (normalised), μ, μ_t and the smallest admissible normal force, validated.
type ContactPhysics = (Option<[f64; 3]>, Option<f64>, Option<f64>, f64);

fn contact_physics(
    cx: &Ctx<'_>,
    kind: Kind,
    ctype: ContactType,
    rc: &RawContact,
    field: &dyn Fn(&str) -> String,
) -> Result<ContactPhysics, ModelError> {
    let normal = match &rc.normal {
        None => None,
        Some(n) => {
            let v = n.get_ref();
            let want = match kind {
                Kind::Planar => 2,
                Kind::Spatial => 3,
            };
            if v.len() != want {
                return Err(cx.dim(field("normal"), n.span(), "values", want, v.len()));
            }
            cx.finite(&field("normal"), n.span(), v)?;
            let mut a = [0.0; 3];
            a[..v.len()].copy_from_slice(v);
            let len = a.iter().map(|x| x * x).sum::<f64>().sqrt();
            if len == 0.0 {
                return Err(cx.invalid(
                    field("normal"),
                    n.span(),
                    "the normal must not be the zero vector",
                ));
            }
            let a = a.map(|x| x / len);
            if ctype == ContactType::Soft && (a[0].abs() > 1e-9 || a[1].abs() > 1e-9) {
                return Err(cx.invalid(
                    field("normal"),
                    n.span(),
                    "a soft contact's normal is the z axis of {O} ([0, 0, 1] or [0, 0, -1]); turn {O} with `rpy`/`object_rpy` instead",
                ));
            }
            Some(a)
        }
    };
    let nonneg = |name: &str, v: &Option<Spanned<f64>>| -> Result<Option<f64>, ModelError> {
        match v {
            None => Ok(None),
            Some(x) if x.get_ref().is_finite() && *x.get_ref() >= 0.0 => Ok(Some(*x.get_ref())),
            Some(x) => Err(cx.invalid(
                field(name),
                x.span(),
                format!("must be finite and >= 0, found {}", x.get_ref()),
            )),
        }
    };
    let friction = nonneg("friction", &rc.friction)?;
    let torsional_friction = nonneg("torsional_friction", &rc.torsional_friction)?;
    let min_normal_force = nonneg("min_normal_force", &rc.min_normal_force)?.unwrap_or(0.0);
    if let (ContactType::Complete, Some(x)) = (ctype, &rc.friction) {
        return Err(cx.invalid(
            field("friction"),
            x.span(),
            "a complete contact is bonded (it transmits every force and moment): it has no friction cone",
        ));
    }
    if let Some(x) = &rc.torsional_friction {
        if ctype != ContactType::Soft {
            return Err(cx.invalid(
                field("torsional_friction"),
                x.span(),
                "only soft contacts transmit a moment about the normal, so only they take `torsional_friction`",
            ));
        }
        if friction.is_none() {
            return Err(cx.invalid(
                field("torsional_friction"),
                x.span(),
                "`torsional_friction` needs `friction` too",
            ));
        }
    }
    Ok((normal, friction, torsional_friction, min_normal_force))
}

/// Whether `name` can name a Rust module.
pub fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_lowercase() || c == '_')
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
        && name != "_"
}

/// The model's sizes against [`crate::limits`], before anything is built from them.
fn check_size_limits(file: &Path, raw: &RawModel, kind: Kind) -> Result<(), ModelError> {
    use crate::limits::{MAX_CONTACTS, MAX_JOINTS, MAX_VARIABLES, exceeded};
    let n_q = raw.hand.joints.get_ref().len();
    let n_c = raw.contact.len();
    if n_q > MAX_JOINTS {
        return Err(exceeded(
            file,
            "number of actuated joints",
            n_q as u64,
            MAX_JOINTS as u64,
        ));
    }
    if n_c > MAX_CONTACTS {
        return Err(exceeded(
            file,
            "number of contacts",
            n_c as u64,
            MAX_CONTACTS as u64,
        ));
    }
    // n_d + n_i = 2 n_u + n_c·(≤ 6) + 3 n_q + 2 n_s, with n_s ≤ n_q (full column rank)
    let n_vars = 2 * kind.n_u() + 6 * n_c + 5 * n_q;
    if n_vars > MAX_VARIABLES {
        return Err(exceeded(
            file,
            "number of variables (bound 2·n_u + 6·contacts + 5·joints)",
            n_vars as u64,
            MAX_VARIABLES as u64,
        ));
    }
    Ok(())
}

/// Load and validate the model in directory `dir` (its `model.toml` and URDF).
pub fn load(dir: &Path) -> Result<Model, ModelError> {
    let file = dir.join("model.toml");
    let src = crate::limits::read_bounded(&file, crate::limits::MAX_FILE_BYTES)?;
    let name = dir
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or_default()
        .to_string();
    parse(&name, dir, &file, &src)
}

/// Validate a model given as text (`file` names it in messages; the URDF is read from
/// `dir`).
pub fn parse(name: &str, dir: &Path, file: &Path, src: &str) -> Result<Model, ModelError> {
    let cx = Ctx { file, src };
    if !is_identifier(name) {
        return Err(ModelError::InvalidField {
            file: file.to_path_buf(),
            field: "(model directory name)".into(),
            location: None,
            message: format!(
                "`{name}` is not a valid model name: use lower-case letters, digits and `_`, not starting with a digit"
            ),
        });
    }
    let raw: RawModel = toml::from_str(src).map_err(|e| ModelError::Toml {
        file: file.to_path_buf(),
        location: e.span().map(|s| Location::of_offset(src, s.start)),
        message: e.message().trim().to_string(),
    })?;
    let kind = *raw.kind.get_ref();
    check_size_limits(file, &raw, kind)?;

    // --- length unit and URDF
    let unit = match raw.urdf_length_unit.as_ref() {
        None => 1000.0,
        Some(u) => match u.get_ref().as_str() {
            "m" => 1000.0,
            "mm" => 1.0,
            other => {
                return Err(cx.invalid(
                    "urdf_length_unit",
                    u.span(),
                    format!("unknown unit `{other}`; use \"m\" or \"mm\""),
                ));
            }
        },
    };
    let urdf_path = dir.join(raw.urdf.get_ref());
    let urdf_src = crate::limits::read_bounded(&urdf_path, crate::limits::MAX_FILE_BYTES)?;
    // the XML reader recurses per element: bound the depth before it runs
    if let Err(depth) = crate::limits::xml_depth(&urdf_src, crate::limits::MAX_XML_DEPTH) {
        return Err(crate::limits::exceeded(
            &urdf_path,
            "XML nesting depth",
            depth as u64,
            crate::limits::MAX_XML_DEPTH as u64,
        ));
    }
    let robot = urdf_rs::read_from_string(&urdf_src).map_err(|e| ModelError::Urdf {
        file: urdf_path.clone(),
        message: e.to_string(),
    })?;
    let tree = UrdfTree::new(&robot, &urdf_path, unit)?;

    // --- actuated joints
    let joints_sp = &raw.hand.joints;
    let mut joints = Vec::new();
    let mut seen = HashSet::new();
    for (k, j) in joints_sp.get_ref().iter().enumerate() {
        let name = j.get_ref();
        let Some(uj) = tree.joint(name) else {
            return Err(ModelError::UnknownJoint {
                name: name.clone(),
                file: file.to_path_buf(),
                field: format!("hand.joints[{k}]"),
                location: cx.loc(j.span()),
            });
        };
        if !seen.insert(name.clone()) {
            return Err(ModelError::Duplicate {
                file: file.to_path_buf(),
                field: format!("hand.joints[{k}]"),
                what: "joint",
                name: name.clone(),
                location: cx.loc(j.span()),
            });
        }
        if uj.mimic.is_some() {
            return Err(cx.invalid(
                format!("hand.joints[{k}]"),
                j.span(),
                format!("joint `{name}` is a <mimic> joint: it follows its leader and must not be listed"),
            ));
        }
        if uj.motion == JointMotion::Fixed {
            return Err(cx.invalid(
                format!("hand.joints[{k}]"),
                j.span(),
                format!("joint `{name}` is fixed and has no coordinate"),
            ));
        }
        joints.push(name.clone());
    }
    let n_q = joints.len();
    if n_q == 0 {
        return Err(cx.invalid(
            "hand.joints",
            joints_sp.span(),
            "at least one actuated joint is needed",
        ));
    }
    let prismatic: Vec<bool> = joints
        .iter()
        .map(|j| {
            matches!(
                tree.joint(j).map(|u| u.motion),
                Some(JointMotion::Prismatic(_))
            )
        })
        .collect();
    let q0 = raw.hand.q0.get_ref().clone();
    if q0.len() != n_q {
        return Err(cx.dim("hand.q0", raw.hand.q0.span(), "values", n_q, q0.len()));
    }
    cx.finite("hand.q0", raw.hand.q0.span(), &q0)?;

    // --- object
    let u0 = raw.object.u0.get_ref().clone();
    if u0.len() != kind.n_u() {
        return Err(cx.dim(
            "object.u0",
            raw.object.u0.span(),
            "values",
            kind.n_u(),
            u0.len(),
        ));
    }
    cx.finite("object.u0", raw.object.u0.span(), &u0)?;
    let shape = object_shape(&cx, kind, &raw.object)?;

    // --- stiffness
    let st = &raw.stiffness;
    let kq0 = cx.expand("stiffness.kq", &st.kq, n_q)?;
    let kq_min = cx.expand("stiffness.kq_min", &st.kq_min, n_q)?;
    let kq_max = cx.expand("stiffness.kq_max", &st.kq_max, n_q)?;
    for (field, v, sp) in [
        ("stiffness.kq", &kq0, st.kq.span()),
        ("stiffness.kq_min", &kq_min, st.kq_min.span()),
        ("stiffness.kq_max", &kq_max, st.kq_max.span()),
    ] {
        for (i, x) in v.iter().enumerate() {
            cx.positive(format!("{field}[{i}]"), sp.clone(), *x)?;
        }
    }
    for i in 0..n_q {
        if kq_min[i] > kq_max[i] {
            return Err(ModelError::Bounds {
                file: file.to_path_buf(),
                field: format!("stiffness.kq_min[{i}]"),
                location: cx.loc(st.kq_min.span()),
                message: format!(
                    "lower bound {} is above the upper bound {} (joint `{}`)",
                    kq_min[i], kq_max[i], joints[i]
                ),
            });
        }
        if kq0[i] < kq_min[i] || kq0[i] > kq_max[i] {
            return Err(ModelError::Bounds {
                file: file.to_path_buf(),
                field: format!("stiffness.kq[{i}]"),
                location: cx.loc(st.kq.span()),
                message: format!(
                    "initial stiffness {} is outside its bounds [{}, {}] (joint `{}`)",
                    kq0[i], kq_min[i], kq_max[i], joints[i]
                ),
            });
        }
    }

    // --- synergy
    let sy = &raw.synergy;
    let names = sy.names.get_ref().clone();
    let n_s = names.len();
    if n_s == 0 {
        return Err(cx.invalid(
            "synergy.names",
            sy.names.span(),
            "at least one synergy is needed",
        ));
    }
    let mut seen = HashSet::new();
    for n in &names {
        if !seen.insert(n.clone()) {
            return Err(ModelError::Duplicate {
                file: file.to_path_buf(),
                field: "synergy.names".into(),
                what: "synergy",
                name: n.clone(),
                location: cx.loc(sy.names.span()),
            });
        }
    }
    let s = sy.matrix.get_ref().clone();
    if s.len() != n_q {
        return Err(cx.dim(
            "synergy.matrix",
            sy.matrix.span(),
            "rows (one per joint)",
            n_q,
            s.len(),
        ));
    }
    for (r, row) in s.iter().enumerate() {
        if row.len() != n_s {
            return Err(cx.dim(
                format!("synergy.matrix[{r}]"),
                sy.matrix.span(),
                "columns (one per synergy)",
                n_s,
                row.len(),
            ));
        }
        cx.finite(&format!("synergy.matrix[{r}]"), sy.matrix.span(), row)?;
    }
    let rank = numeric_rank(&s, n_s);
    if rank < n_s {
        return Err(ModelError::RankDeficient {
            file: file.to_path_buf(),
            location: cx.loc(sy.matrix.span()),
            rank,
            expected: n_s,
        });
    }
    let sigma_bounds = match (&sy.sigma_min, &sy.sigma_max) {
        (None, None) => None,
        (Some(lo), Some(hi)) => {
            for (field, v) in [("synergy.sigma_min", lo), ("synergy.sigma_max", hi)] {
                if v.get_ref().len() != n_s {
                    return Err(cx.dim(field, v.span(), "values", n_s, v.get_ref().len()));
                }
                cx.finite(field, v.span(), v.get_ref())?;
            }
            for i in 0..n_s {
                if lo.get_ref()[i] > hi.get_ref()[i] {
                    return Err(ModelError::Bounds {
                        file: file.to_path_buf(),
                        field: format!("synergy.sigma_min[{i}]"),
                        location: cx.loc(lo.span()),
                        message: format!(
                            "lower bound {} is above the upper bound {}",
                            lo.get_ref()[i],
                            hi.get_ref()[i]
                        ),
                    });
                }
                if lo.get_ref()[i] > 0.0 || hi.get_ref()[i] < 0.0 {
                    return Err(ModelError::Bounds {
                        file: file.to_path_buf(),
                        field: format!("synergy.sigma_min[{i}]"),
                        location: cx.loc(lo.span()),
                        message: "σ bounds must contain the initial value 0".into(),
                    });
                }
            }
            Some((lo.get_ref().clone(), hi.get_ref().clone()))
        }
        (Some(v), None) | (None, Some(v)) => {
            return Err(cx.invalid(
                "synergy.sigma_min",
                v.span(),
                "give both sigma_min and sigma_max, or neither",
            ));
        }
    };

    // --- root link
    let root = match &raw.root_link {
        Some(r) => {
            if !tree.links.contains(r.get_ref()) {
                return Err(ModelError::UnknownLink {
                    name: r.get_ref().clone(),
                    file: file.to_path_buf(),
                    urdf: urdf_path.clone(),
                    field: "root_link".into(),
                    location: cx.loc(r.span()),
                });
            }
            r.get_ref().clone()
        }
        None => tree.root()?,
    };

    // --- contacts
    if raw.contact.is_empty() {
        return Err(ModelError::InvalidField {
            file: file.to_path_buf(),
            field: "contact".into(),
            location: None,
            message: "at least one [[contact]] is needed".into(),
        });
    }
    let index_of: HashMap<&str, usize> = joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.as_str(), i))
        .collect();
    let mut contacts = Vec::new();
    let mut names_seen = HashSet::new();
    let mut frames_seen: Vec<(String, [f64; 3], [f64; 3], usize)> = Vec::new();
    for (ci, rc) in raw.contact.iter().enumerate() {
        let field = |f: &str| format!("contact[{ci}].{f}");
        let cname = rc.name.get_ref().clone();
        if !names_seen.insert(cname.clone()) {
            return Err(ModelError::Duplicate {
                file: file.to_path_buf(),
                field: field("name"),
                what: "contact",
                name: cname,
                location: cx.loc(rc.name.span()),
            });
        }
        let link = rc.link.get_ref().clone();
        if !tree.links.contains(&link) {
            return Err(ModelError::UnknownLink {
                name: link,
                file: file.to_path_buf(),
                urdf: urdf_path.clone(),
                field: field("link"),
                location: cx.loc(rc.link.span()),
            });
        }
        let ctype = *rc.ctype.get_ref();
        let Some(sel) = kind.selection(ctype) else {
            return Err(cx.invalid(
                field("type"),
                rc.ctype.span(),
                "soft-finger contacts need a spatial model (kind = \"spatial\")",
            ));
        };
        let stiffness = match rc.stiffness.get_ref() {
            OneOrMany::One(k) => {
                let rot = sel.iter().any(|&c| c >= 3);
                let kr = match (&rc.rotational_stiffness, rot) {
                    (Some(kr), _) => {
                        cx.positive(field("rotational_stiffness"), kr.span(), *kr.get_ref())?;
                        *kr.get_ref()
                    }
                    (None, false) => 0.0,
                    (None, true) => {
                        return Err(cx.invalid(
                            field("rotational_stiffness"),
                            rc.stiffness.span(),
                            "a soft or complete contact with a single `stiffness` needs `rotational_stiffness` (N·mm/rad)",
                        ));
                    }
                };
                sel.iter().map(|&c| if c >= 3 { kr } else { *k }).collect()
            }
            OneOrMany::Many(ks) => {
                if ks.len() != sel.len() {
                    return Err(cx.dim(
                        field("stiffness"),
                        rc.stiffness.span(),
                        "values (one per selected direction)",
                        sel.len(),
                        ks.len(),
                    ));
                }
                ks.clone()
            }
        };
        for (i, k) in stiffness.iter().enumerate() {
            cx.positive(
                format!("{}[{i}]", field("stiffness")),
                rc.stiffness.span(),
                *k,
            )?;
        }
        let xyz = rc.xyz.as_ref().map_or([0.0; 3], |v| *v.get_ref());
        let rpy = rc.rpy.as_ref().map_or([0.0; 3], |v| *v.get_ref());
        for (f, v, sp) in [
            ("xyz", xyz, rc.xyz.as_ref().map(|s| s.span())),
            ("rpy", rpy, rc.rpy.as_ref().map(|s| s.span())),
        ] {
            cx.finite(&field(f), sp.unwrap_or(rc.name.span()), &v)?;
        }
        let object_pose = match (&rc.object_xyz, &rc.object_rpy) {
            (None, None) => None,
            (a, b) => {
                let x = a.as_ref().map_or([0.0; 3], |v| *v.get_ref());
                let r = b.as_ref().map_or([0.0; 3], |v| *v.get_ref());
                cx.finite(&field("object_xyz"), rc.name.span(), &x)?;
                cx.finite(&field("object_rpy"), rc.name.span(), &r)?;
                Some((x, r))
            }
        };
        if let Some((_, _, _, other)) = frames_seen
            .iter()
            .find(|(l, x, r, _)| *l == link && close3(x, &xyz) && close3(r, &rpy))
        {
            return Err(cx.invalid(
                field("xyz"),
                rc.name.span(),
                format!(
                    "contact `{cname}` uses the same frame on link `{link}` as contact[{other}]"
                ),
            ));
        }
        frames_seen.push((link.clone(), xyz, rpy, ci));
        let (normal, friction, torsional_friction, min_normal_force) =
            contact_physics(&cx, kind, ctype, rc, &field)?;
        let gap = match &rc.gap {
            None => None,
            Some(g) => {
                cx.finite(&field("gap"), g.span(), &[*g.get_ref()])?;
                if shape.is_none() {
                    return Err(cx.invalid(
                        field("gap"),
                        g.span(),
                        "`gap` is the contact's distance from the object's surface: declare the object's `shape` in [object]",
                    ));
                }
                Some(*g.get_ref())
            }
        };
        let chain = tree.chain(&root, &link, &index_of, kind, &cname)?;
        contacts.push(Contact {
            name: cname,
            link,
            ctype,
            selection: sel.to_vec(),
            stiffness,
            xyz,
            rpy,
            object_pose,
            normal,
            friction,
            torsional_friction,
            min_normal_force,
            gap,
            chain,
        });
    }
    // every actuated joint should move some contact; otherwise Φ_d* is singular
    for (k, j) in joints.iter().enumerate() {
        let used = contacts.iter().any(|c| {
            c.chain.iter().any(|cj| match cj.value {
                JointValue::Actuated(i) => i == k,
                JointValue::Mimic { leader, .. } => leader == k,
                JointValue::None => false,
            })
        });
        if !used {
            return Err(cx.invalid(
                format!("hand.joints[{k}]"),
                joints_sp.get_ref()[k].span(),
                format!("joint `{j}` is not on the chain of any contact link, so nothing balances its torque"),
            ));
        }
    }

    let length_scale = match &raw.length_scale {
        Some(l) => {
            cx.positive("length_scale".into(), l.span(), *l.get_ref())?;
            Some(*l.get_ref())
        }
        None => None,
    };

    let joint_limits = joints
        .iter()
        .map(|j| tree.joint(j).and_then(|u| u.limit))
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
        contacts,
        length_scale,
        shape,
        root_link: root,
        joint_limits,
        urdf_file: urdf_path,
        urdf_unit: unit,
        warnings: Vec::new(),
    };
    let contact_spans: Vec<_> = raw.contact.iter().map(|c| c.name.span()).collect();
    check_surface(&cx, &mut model, &contact_spans)?;
    if let Some(w) = unit_warning(&model) {
        model.warnings.push(w);
    }
    Ok(model)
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

fn object_shape(cx: &Ctx<'_>, kind: Kind, o: &RawObject) -> Result<Option<Shape>, ModelError> {
    let Some(name) = &o.shape else {
        for (f, sp) in [
            ("object.radius", o.radius.as_ref().map(|x| x.span())),
            ("object.size", o.size.as_ref().map(|x| x.span())),
            ("object.length", o.length.as_ref().map(|x| x.span())),
        ] {
            if let Some(sp) = sp {
                return Err(cx.invalid(
                    f,
                    sp,
                    "a dimension without `shape`: add shape = \"sphere\", \"box\" or \"cylinder\"",
                ));
            }
        }
        return Ok(None);
    };
    let positive = |f: &str, v: &Option<Spanned<f64>>| -> Result<f64, ModelError> {
        match v {
            Some(x) => {
                cx.positive(f.to_string(), x.span(), *x.get_ref())?;
                Ok(*x.get_ref())
            }
            None => Err(cx.invalid(
                f,
                name.span(),
                format!("a {} needs `{}` (mm)", name.get_ref(), &f[7..]),
            )),
        }
    };
    let unexpected = |f: &str, present: Option<std::ops::Range<usize>>| -> Result<(), ModelError> {
        match present {
            Some(sp) => {
                Err(cx.invalid(f, sp, format!("a {} has no `{}`", name.get_ref(), &f[7..])))
            }
            None => Ok(()),
        }
    };
    let shape = match name.get_ref().as_str() {
        "sphere" => {
            unexpected("object.size", o.size.as_ref().map(|x| x.span()))?;
            unexpected("object.length", o.length.as_ref().map(|x| x.span()))?;
            Shape::Sphere {
                radius: positive("object.radius", &o.radius)?,
            }
        }
        "cylinder" => {
            unexpected("object.size", o.size.as_ref().map(|x| x.span()))?;
            let radius = positive("object.radius", &o.radius)?;
            let length = match (kind, &o.length) {
                (Kind::Planar, None) => f64::INFINITY,
                _ => positive("object.length", &o.length)?,
            };
            Shape::Cylinder { radius, length }
        }
        "box" => {
            unexpected("object.radius", o.radius.as_ref().map(|x| x.span()))?;
            unexpected("object.length", o.length.as_ref().map(|x| x.span()))?;
            let Some(sz) = &o.size else {
                return Err(cx.invalid(
                    "object.size",
                    name.span(),
                    "a box needs `size` (edge lengths, mm)",
                ));
            };
            let want = match kind {
                Kind::Planar => 2,
                Kind::Spatial => 3,
            };
            let v = sz.get_ref();
            if v.len() != want {
                return Err(cx.dim("object.size", sz.span(), "values", want, v.len()));
            }
            for (i, x) in v.iter().enumerate() {
                cx.positive(format!("object.size[{i}]"), sz.span(), *x)?;
            }
            let mut size = [f64::INFINITY; 3];
            size[..want].copy_from_slice(v);
            Shape::Box { size }
        }
        other => {
            return Err(cx.invalid(
                "object.shape",
                name.span(),
                format!("unknown shape `{other}`; use \"sphere\", \"box\" or \"cylinder\""),
            ));
        }
    };
    Ok(Some(shape))
}

/// With a declared shape: every contact point {O} of the start state lies on the
/// surface (or at its declared `gap`), and every given normal (soft contacts: z of {O})
/// is the inward surface normal, within [`SURFACE_TOLERANCE`].
fn check_surface(
    cx: &Ctx<'_>,
    model: &mut Model,
    spans: &[std::ops::Range<usize>],
) -> Result<(), ModelError> {
    let Some(shape) = model.shape else {
        return Ok(());
    };
    let frames = crate::grasp::start_object_frames(model);
    let scale = crate::grasp::default_length_scale(model, &frames);
    let tol = SURFACE_TOLERANCE * scale;
    let allow = ALLOW_GAP.load(std::sync::atomic::Ordering::Relaxed);
    for (ci, (c, t_bo)) in model.contacts.iter().zip(&frames).enumerate() {
        let (d, n_out) = shape.distance_and_normal(model.kind, t_bo.p);
        let want = c.gap.unwrap_or(0.0);
        if (d - want).abs() > tol {
            let message = format!(
                "contact `{}`'s point ({:.4}, {:.4}, {:.4}) mm in {{B}} is {:.4} mm {} the object's {} surface{} (tolerance {:.2e} mm = {:.0e} of the length scale {:.4} mm); fix q0/u0/xyz, run `graspc place`, declare `gap = {:.4}` or pass --allow-gap",
                c.name,
                t_bo.p[0],
                t_bo.p[1],
                t_bo.p[2],
                d.abs(),
                if d >= 0.0 { "outside" } else { "inside" },
                shape.kind_name(),
                if c.gap.is_some() {
                    format!(", not at its declared gap {want} mm")
                } else {
                    String::new()
                },
                tol,
                SURFACE_TOLERANCE,
                scale,
                d,
            );
            if allow {
                model.warnings.push(message);
            } else {
                return Err(ModelError::OffSurface {
                    file: cx.file.to_path_buf(),
                    contact: c.name.clone(),
                    location: cx.loc(spans[ci].clone()),
                    distance: d,
                    tolerance: tol,
                    message,
                });
            }
        }
        let given = match (c.normal, c.ctype) {
            (Some(n), _) => Some(n),
            (None, ContactType::Soft) => Some([0.0, 0.0, 1.0]),
            (None, _) => None,
        };
        if let Some(n) = given {
            // the inward normal in {O}: −R_boᵀ n_out
            let inward = t_bo.r.transpose().apply(n_out.map(|x| -x));
            let dot: f64 = n.iter().zip(&inward).map(|(a, b)| a * b).sum();
            let angle = dot.clamp(-1.0, 1.0).acos();
            if angle > SURFACE_TOLERANCE {
                return Err(cx.invalid(
                    format!("contact[{ci}].normal"),
                    spans[ci].clone(),
                    format!(
                        "contact `{}`'s normal ({:.4}, {:.4}, {:.4}) in {{O}} is {:.3e} rad from the {}'s inward surface normal ({:.4}, {:.4}, {:.4}) there (tolerance {:.0e} rad); omit `normal` to derive it from the shape",
                        c.name, n[0], n[1], n[2], angle, shape.kind_name(), inward[0], inward[1], inward[2], SURFACE_TOLERANCE
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// The signature of a wrong `urdf_length_unit`: the URDF's hand size (the largest
/// distance of a link origin from {A} at q0), the largest contact offset `xyz` and the
/// object's distance from {A} disagree by more than a factor of 100.
fn unit_warning(model: &Model) -> Option<String> {
    let len = |p: [f64; 3]| (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    let mut hand: f64 = 0.0;
    for c in &model.contacts {
        for k in 1..=c.chain.len() {
            let t = crate::grasp::chain_pose_numeric(&c.chain[..k], &model.q0);
            hand = hand.max(len(t.p));
        }
    }
    let offsets = model
        .contacts
        .iter()
        .map(|c| len(c.xyz))
        .fold(0.0, f64::max);
    let object = len([
        model.u0[0],
        model.u0[1],
        if model.kind == Kind::Planar {
            0.0
        } else {
            model.u0[2]
        },
    ]);
    let named = [
        ("hand", hand),
        ("contact offsets", offsets),
        ("object distance", object),
    ];
    let present: Vec<f64> = named.iter().map(|x| x.1).filter(|&x| x > 1e-9).collect();
    let hi = present.iter().copied().fold(0.0, f64::max);
    let lo = present.iter().copied().fold(f64::INFINITY, f64::min);
    (present.len() >= 2 && hi > 100.0 * lo).then(|| {
        format!(
            "the URDF's hand measures {hand:.4} mm from {{A}}, the contact offsets reach {offsets:.4} mm and the object is {object:.4} mm from {{A}}: they differ by more than a factor of 100, the signature of a wrong `urdf_length_unit` (now \"{}\")",
            if (model.urdf_unit - 1000.0).abs() < 1e-9 { "m" } else { "mm" }
        )
    })
}

fn close3(a: &[f64; 3], b: &[f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-9)
}

/// Numerical rank of an n × m matrix given as rows (Gaussian elimination with partial
/// pivoting, relative tolerance 1e-10).
fn numeric_rank(rows: &[Vec<f64>], m: usize) -> usize {
    let mut a: Vec<Vec<f64>> = rows.to_vec();
    let scale = a.iter().flatten().fold(0.0_f64, |s, x| s.max(x.abs()));
    if scale == 0.0 {
        return 0;
    }
    let tol = 1e-10 * scale;
    let mut rank = 0;
    for col in 0..m {
        let Some((p, _)) = a
            .iter()
            .enumerate()
            .skip(rank)
            .map(|(i, r)| (i, r[col].abs()))
            .filter(|(_, v)| *v > tol)
            .max_by(|x, y| x.1.total_cmp(&y.1))
        else {
            continue;
        };
        a.swap(rank, p);
        let pivot = a[rank].clone();
        for r in a.iter_mut().skip(rank + 1) {
            let f = r[col] / pivot[col];
            for (x, pv) in r.iter_mut().zip(&pivot) {
                *x -= f * pv;
            }
        }
        rank += 1;
    }
    rank
}

#[derive(Debug, Clone)]
struct UrdfJoint {
    name: String,
    parent: String,
    xyz: [f64; 3],
    rpy: [f64; 3],
    motion: JointMotion,
    mimic: Option<(String, f64, f64)>,
    child: String,
    limit: Option<(f64, f64)>,
}

struct UrdfTree {
    file: PathBuf,
    links: HashSet<String>,
    joints: Vec<UrdfJoint>,
    by_name: HashMap<String, usize>,
    parent_joint: HashMap<String, usize>,
}

impl UrdfTree {
    fn new(robot: &urdf_rs::Robot, file: &Path, unit: f64) -> Result<Self, ModelError> {
        let mut links = HashSet::new();
        for l in &robot.links {
            if !links.insert(l.name.clone()) {
                return Err(ModelError::Duplicate {
                    file: file.to_path_buf(),
                    field: "<link>".into(),
                    what: "link",
                    name: l.name.clone(),
                    location: None,
                });
            }
        }
        if robot.joints.len() > crate::limits::MAX_URDF_JOINTS {
            return Err(crate::limits::exceeded(
                file,
                "number of URDF joints",
                robot.joints.len() as u64,
                crate::limits::MAX_URDF_JOINTS as u64,
            ));
        }
        let mut joints = Vec::new();
        let mut by_name = HashMap::new();
        let mut parent_joint = HashMap::new();
        for (i, j) in robot.joints.iter().enumerate() {
            if by_name.insert(j.name.clone(), i).is_some() {
                return Err(ModelError::Duplicate {
                    file: file.to_path_buf(),
                    field: "<joint>".into(),
                    what: "joint",
                    name: j.name.clone(),
                    location: None,
                });
            }
            for (role, l) in [("parent", &j.parent.link), ("child", &j.child.link)] {
                if !links.contains(l) {
                    return Err(ModelError::Chain {
                        file: file.to_path_buf(),
                        message: format!("joint `{}` names the unknown {role} link `{l}`", j.name),
                    });
                }
            }
            if parent_joint.insert(j.child.link.clone(), i).is_some() {
                return Err(ModelError::Chain {
                    file: file.to_path_buf(),
                    message: format!(
                        "link `{}` is the child of two joints; a URDF must be a tree",
                        j.child.link
                    ),
                });
            }
            let xyz = j.origin.xyz.0.map(|v| v * unit);
            let rpy = j.origin.rpy.0;
            let axis = j.axis.xyz.0;
            if xyz.iter().chain(&rpy).chain(&axis).any(|v| !v.is_finite()) {
                return Err(ModelError::Chain {
                    file: file.to_path_buf(),
                    message: format!("joint `{}` has a non-finite origin or axis", j.name),
                });
            }
            let norm = axis.iter().map(|a| a * a).sum::<f64>().sqrt();
            let unit_axis = || -> Result<[f64; 3], ModelError> {
                if norm < 1e-9 {
                    Err(ModelError::Chain {
                        file: file.to_path_buf(),
                        message: format!("joint `{}` has a zero axis", j.name),
                    })
                } else {
                    Ok(axis.map(|a| a / norm))
                }
            };
            use urdf_rs::JointType as T;
            let motion = match j.joint_type {
                T::Revolute | T::Continuous => JointMotion::Revolute(unit_axis()?),
                T::Prismatic => JointMotion::Prismatic(unit_axis()?),
                T::Fixed => JointMotion::Fixed,
                ref other => {
                    return Err(ModelError::Chain {
                        file: file.to_path_buf(),
                        message: format!(
                            "joint `{}` has type {other:?}; graspc supports revolute, continuous, prismatic and fixed joints",
                            j.name
                        ),
                    });
                }
            };
            // a prismatic follower's offset is a length: convert it like the origins
            let offset_unit = if matches!(motion, JointMotion::Prismatic(_)) {
                unit
            } else {
                1.0
            };
            let mimic = j.mimic.as_ref().map(|m| {
                (
                    m.joint.clone(),
                    m.multiplier.unwrap_or(1.0),
                    m.offset.unwrap_or(0.0) * offset_unit,
                )
            });
            // position limits: revolute (rad) and prismatic (length) joints; a limit
            // of lower = upper = 0 is what an absent <limit> reads as
            let limit = match j.joint_type {
                T::Revolute | T::Prismatic
                    if j.limit.lower.is_finite()
                        && j.limit.upper.is_finite()
                        && j.limit.lower < j.limit.upper =>
                {
                    let s = if j.joint_type == T::Prismatic {
                        unit
                    } else {
                        1.0
                    };
                    Some((j.limit.lower * s, j.limit.upper * s))
                }
                _ => None,
            };
            joints.push(UrdfJoint {
                name: j.name.clone(),
                parent: j.parent.link.clone(),
                xyz,
                rpy,
                motion,
                mimic,
                child: j.child.link.clone(),
                limit,
            });
        }
        for j in &joints {
            if let Some((leader, m, o)) = &j.mimic {
                if !by_name.contains_key(leader) {
                    return Err(ModelError::UnknownJoint {
                        name: leader.clone(),
                        file: file.to_path_buf(),
                        field: format!("<joint name=\"{}\"><mimic joint>", j.name),
                        location: None,
                    });
                }
                if !m.is_finite() || !o.is_finite() {
                    return Err(ModelError::Chain {
                        file: file.to_path_buf(),
                        message: format!(
                            "mimic joint `{}` has a non-finite multiplier or offset",
                            j.name
                        ),
                    });
                }
            }
        }
        Ok(UrdfTree {
            file: file.to_path_buf(),
            links,
            joints,
            by_name,
            parent_joint,
        })
    }

    fn joint(&self, name: &str) -> Option<&UrdfJoint> {
        self.by_name.get(name).map(|&i| &self.joints[i])
    }

    fn root(&self) -> Result<String, ModelError> {
        let mut roots: Vec<&String> = self
            .links
            .iter()
            .filter(|l| !self.parent_joint.contains_key(*l))
            .collect();
        roots.sort();
        match roots.as_slice() {
            [one] => Ok((*one).clone()),
            [] => Err(ModelError::Chain {
                file: self.file.clone(),
                message: "the URDF has no root link (its joints form a cycle)".into(),
            }),
            many => Err(ModelError::Chain {
                file: self.file.clone(),
                message: format!(
                    "the URDF has {} root links ({}); connect them or set `root_link`",
                    many.len(),
                    many.iter()
                        .map(|s| s.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            }),
        }
    }

    fn chain(
        &self,
        root: &str,
        link: &str,
        index_of: &HashMap<&str, usize>,
        kind: Kind,
        contact: &str,
    ) -> Result<Vec<ChainJoint>, ModelError> {
        let mut out = Vec::new();
        let mut cur = link.to_string();
        let mut guard = 0;
        while cur != root {
            let Some(&ji) = self.parent_joint.get(&cur) else {
                return Err(ModelError::Chain {
                    file: self.file.clone(),
                    message: format!(
                        "link `{link}` of contact `{contact}` is not connected to the root link `{root}`"
                    ),
                });
            };
            let j = &self.joints[ji];
            let value = match (&j.mimic, j.motion) {
                (_, JointMotion::Fixed) => JointValue::None,
                (Some((leader, multiplier, offset)), _) => match index_of.get(leader.as_str()) {
                    Some(&k) => JointValue::Mimic {
                        leader: k,
                        multiplier: *multiplier,
                        offset: *offset,
                    },
                    None => {
                        return Err(ModelError::Chain {
                            file: self.file.clone(),
                            message: format!(
                                "mimic joint `{}` follows `{leader}`, which is not an actuated joint (list it in hand.joints)",
                                j.name
                            ),
                        });
                    }
                },
                (None, _) => match index_of.get(j.name.as_str()) {
                    Some(&k) => JointValue::Actuated(k),
                    None => {
                        return Err(ModelError::Chain {
                            file: self.file.clone(),
                            message: format!(
                                "joint `{}` on the chain of contact `{contact}` is neither actuated (listed in hand.joints) nor a mimic joint",
                                j.name
                            ),
                        });
                    }
                },
            };
            out.push(ChainJoint {
                name: j.name.clone(),
                xyz: j.xyz,
                rpy: j.rpy,
                motion: j.motion,
                value,
                child: j.child.clone(),
            });
            cur = j.parent.clone();
            guard += 1;
            if guard > self.joints.len() {
                return Err(ModelError::Chain {
                    file: self.file.clone(),
                    message: format!("the chain of link `{link}` loops"),
                });
            }
        }
        out.reverse();
        if kind == Kind::Planar {
            self.check_planar(&out)?;
        }
        Ok(out)
    }

    /// Planar models: every moving joint's axis, expressed in {A} at any configuration of
    /// the in-plane joints before it, must be z (revolute) or in the x-y plane
    /// (prismatic); and every origin must keep the frames parallel to the plane.
    fn check_planar(&self, chain: &[ChainJoint]) -> Result<(), ModelError> {
        let mut r = crate::kinematics::Rot3::identity();
        for j in chain {
            let ro = crate::kinematics::Rot3::from_rpy(j.rpy);
            r = r.mul(&ro);
            // the frame must stay parallel to the plane (its z axis along ±z of {A});
            // offsets along z are allowed (fingers in layers move in parallel planes)
            let z = r.col(2);
            let bad_frame = (z[2].abs() - 1.0).abs() > 1e-9;
            let msg = match j.motion {
                JointMotion::Revolute(a) => {
                    let wa = r.apply(a);
                    (bad_frame || (wa[2].abs() - 1.0).abs() > 1e-9).then(|| {
                        format!(
                            "revolute axis in {{A}} is ({:.3}, {:.3}, {:.3})",
                            wa[0], wa[1], wa[2]
                        )
                    })
                }
                JointMotion::Prismatic(a) => {
                    let wa = r.apply(a);
                    (bad_frame || wa[2].abs() > 1e-9).then(|| {
                        format!(
                            "prismatic axis in {{A}} is ({:.3}, {:.3}, {:.3})",
                            wa[0], wa[1], wa[2]
                        )
                    })
                }
                JointMotion::Fixed => {
                    bad_frame.then(|| "its origin tilts the frame out of the x-y plane".to_string())
                }
            };
            if let Some(message) = msg {
                return Err(ModelError::OutOfPlane {
                    file: self.file.clone(),
                    joint: j.name.clone(),
                    message,
                });
            }
        }
        Ok(())
    }
}
