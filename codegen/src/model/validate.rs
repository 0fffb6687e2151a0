//! Validation of a raw `model.toml` against its URDF, one function per section of the
//! file (the order of [`super::parse`]); every failure is a [`ModelError`] naming the
//! file, the field and, where it has one, the line.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use toml::Spanned;

use super::raw::{OneOrMany, RawContact, RawModel, RawObject};
use super::urdf::UrdfTree;
use super::{
    ALLOW_GAP, Contact, ContactType, JointMotion, JointValue, Kind, Model, SURFACE_TOLERANCE,
};
use crate::errors::{Location, ModelError};
use crate::num::Num;
use crate::shape::Shape;

/// The file being validated, for the locations in messages.
pub(super) struct Ctx<'a> {
    pub(super) file: &'a Path,
    pub(super) src: &'a str,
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
                format!("value {} is not finite", Num(v[i])),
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

/// A contact's `pad_axis` (normalised): only for a hard or complete contact without a
/// `normal` (a given normal is the pad's direction; a soft contact's pad faces z of {O}).
fn pad_axis(
    cx: &Ctx<'_>,
    kind: Kind,
    ctype: ContactType,
    rc: &RawContact,
    field: &dyn Fn(&str) -> String,
) -> Result<Option<[f64; 3]>, ModelError> {
    let Some(n) = &rc.pad_axis else {
        return Ok(None);
    };
    let f = field("pad_axis");
    if rc.normal.is_some() {
        return Err(cx.invalid(
            f,
            n.span(),
            "a contact with a `normal` faces along it: `pad_axis` is for a hard or complete contact without one",
        ));
    }
    if ctype == ContactType::Soft {
        return Err(cx.invalid(
            f,
            n.span(),
            "a soft contact's pad faces the z axis of {O}: turn {O} with `rpy` instead of giving `pad_axis`",
        ));
    }
    let v = n.get_ref();
    let want = match kind {
        Kind::Planar => 2,
        Kind::Spatial => 3,
    };
    if v.len() != want {
        return Err(cx.dim(f, n.span(), "values", want, v.len()));
    }
    cx.finite(&f, n.span(), v)?;
    let mut a = [0.0; 3];
    a[..v.len()].copy_from_slice(v);
    let len = a.iter().map(|x| x * x).sum::<f64>().sqrt();
    if len == 0.0 {
        return Err(cx.invalid(f, n.span(), "the pad axis must not be the zero vector"));
    }
    Ok(Some(a.map(|x| x / len)))
}

/// The physical data of a contact (docs/design.md, "Physical validity"): its inward normal in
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
                format!("must be finite and >= 0, found {}", Num(*x.get_ref())),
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

/// The model's sizes against [`crate::limits`], before anything is built from them.
pub(super) fn check_size_limits(file: &Path, raw: &RawModel, kind: Kind) -> Result<(), ModelError> {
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

/// `urdf_length_unit` and the URDF it scales: (mm per URDF unit, the URDF's path, its
/// joint tree).
/// `srdf`: an existing file, relative to the model's directory.
pub(super) fn srdf(
    cx: &Ctx<'_>,
    raw: &RawModel,
    dir: &Path,
) -> Result<Option<PathBuf>, ModelError> {
    let Some(s) = &raw.srdf else {
        return Ok(None);
    };
    let path = dir.join(s.get_ref());
    if !path.is_file() {
        return Err(cx.invalid(
            "srdf",
            s.span(),
            format!("no SRDF file at {}", path.display()),
        ));
    }
    Ok(Some(path))
}

pub(super) fn urdf(
    cx: &Ctx<'_>,
    raw: &RawModel,
    dir: &Path,
) -> Result<(f64, PathBuf, UrdfTree), ModelError> {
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
    let robot = super::read_urdf(&urdf_path)?;
    let tree = UrdfTree::new(&robot, &urdf_path, unit)?;
    Ok((unit, urdf_path, tree))
}

/// `[hand]`: the actuated joints (in the URDF, not fixed, not mimic, no duplicates) and
/// q0.
pub(super) struct Hand {
    pub(super) joints: Vec<String>,
    pub(super) prismatic: Vec<bool>,
    pub(super) q0: Vec<f64>,
    pub(super) locked: Vec<bool>,
}

/// Validates `[hand]`.
pub(super) fn hand(cx: &Ctx<'_>, raw: &RawModel, tree: &UrdfTree) -> Result<Hand, ModelError> {
    let file = cx.file;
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
    let mut locked = vec![false; n_q];
    if let Some(names) = &raw.hand.locked {
        for (k, j) in names.get_ref().iter().enumerate() {
            let Some(i) = joints.iter().position(|x| x == j.get_ref()) else {
                return Err(cx.invalid(
                    format!("hand.locked[{k}]"),
                    j.span(),
                    format!(
                        "unknown joint `{}` to lock (the model's joints: {})",
                        j.get_ref(),
                        joints.join(", ")
                    ),
                ));
            };
            if locked[i] {
                return Err(ModelError::Duplicate {
                    file: file.to_path_buf(),
                    field: format!("hand.locked[{k}]"),
                    what: "joint",
                    name: j.get_ref().clone(),
                    location: cx.loc(j.span()),
                });
            }
            locked[i] = true;
        }
    }
    Ok(Hand {
        joints,
        prismatic,
        q0,
        locked,
    })
}

/// `[object]`: u0 and the optional shape.
pub(super) fn object(
    cx: &Ctx<'_>,
    raw: &RawModel,
    kind: Kind,
) -> Result<(Vec<f64>, Option<Shape>), ModelError> {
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
    let shape = object_shape(cx, kind, &raw.object)?;
    Ok((u0, shape))
}

/// (k_q, k_q min, k_q max), one value per joint.
pub(super) type JointStiffness = (Vec<f64>, Vec<f64>, Vec<f64>);

/// `[stiffness]`: (k_q, k_q min, k_q max), one per joint, positive, ordered.
pub(super) fn stiffness(
    cx: &Ctx<'_>,
    raw: &RawModel,
    joints: &[String],
) -> Result<JointStiffness, ModelError> {
    let file = cx.file;
    let n_q = joints.len();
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
                    Num(kq_min[i]),
                    Num(kq_max[i]),
                    joints[i]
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
                    Num(kq0[i]),
                    Num(kq_min[i]),
                    Num(kq_max[i]),
                    joints[i]
                ),
            });
        }
    }
    Ok((kq0, kq_min, kq_max))
}

/// The synergies of `[synergy]`: names, S (n_q × n_s, full column rank) and the
/// optional σ bounds.
pub(super) type Synergies = (Vec<String>, Vec<Vec<f64>>, Option<(Vec<f64>, Vec<f64>)>);

/// Validates `[synergy]` for `n_q` joints.
pub(super) fn synergy(cx: &Ctx<'_>, raw: &RawModel, n_q: usize) -> Result<Synergies, ModelError> {
    let file = cx.file;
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
                            Num(lo.get_ref()[i]),
                            Num(hi.get_ref()[i])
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
    Ok((names, s, sigma_bounds))
}

/// `[operating] sigma`: one finite value per synergy, inside `[sigma_min, sigma_max]`
/// where the model bounds σ.
pub(super) fn operating(
    cx: &Ctx<'_>,
    raw: &RawModel,
    n_s: usize,
    bounds: Option<&(Vec<f64>, Vec<f64>)>,
) -> Result<Option<Vec<f64>>, ModelError> {
    let Some(op) = &raw.operating else {
        return Ok(None);
    };
    let v = &op.sigma;
    if v.get_ref().len() != n_s {
        return Err(cx.dim(
            "operating.sigma",
            v.span(),
            "values",
            n_s,
            v.get_ref().len(),
        ));
    }
    cx.finite("operating.sigma", v.span(), v.get_ref())?;
    if let Some((lo, hi)) = bounds {
        for (i, &x) in v.get_ref().iter().enumerate() {
            if x < lo[i] || x > hi[i] {
                return Err(cx.invalid(
                    format!("operating.sigma[{i}]"),
                    v.span(),
                    format!(
                        "{} is outside [sigma_min, sigma_max] = [{}, {}]",
                        Num(x),
                        Num(lo[i]),
                        Num(hi[i])
                    ),
                ));
            }
        }
    }
    Ok(Some(v.get_ref().clone()))
}

/// `[synergy] stiffness`: k_σ per synergy (one value for all, or one each), positive and
/// finite, N·mm/rad; returned as the compliance c_σ = 1/k_σ, empty when absent (rigid
/// synergies).
pub(super) fn synergy_stiffness(
    cx: &Ctx<'_>,
    raw: &RawModel,
    n_s: usize,
) -> Result<Vec<f64>, ModelError> {
    let Some(st) = &raw.synergy.stiffness else {
        return Ok(Vec::new());
    };
    let k = cx.expand("synergy.stiffness", st, n_s)?;
    for (i, x) in k.iter().enumerate() {
        cx.positive(format!("synergy.stiffness[{i}]"), st.span(), *x)?;
    }
    Ok(k.iter().map(|x| 1.0 / x).collect())
}

/// `root_link`, or the URDF's root.
pub(super) fn root_link(
    cx: &Ctx<'_>,
    raw: &RawModel,
    tree: &UrdfTree,
    urdf_path: &Path,
) -> Result<String, ModelError> {
    let file = cx.file;
    let root = match &raw.root_link {
        Some(r) => {
            if !tree.links.contains(r.get_ref()) {
                return Err(ModelError::UnknownLink {
                    name: r.get_ref().clone(),
                    file: file.to_path_buf(),
                    urdf: urdf_path.to_path_buf(),
                    field: "root_link".into(),
                    location: cx.loc(r.span()),
                });
            }
            r.get_ref().clone()
        }
        None => tree.root()?,
    };
    Ok(root)
}

/// Every `[[contact]]`: names, links, types, stiffness, frames, physics and the chain
/// from `root` to the contact's link.
#[allow(clippy::too_many_arguments)]
pub(super) fn contacts(
    cx: &Ctx<'_>,
    raw: &RawModel,
    kind: Kind,
    tree: &UrdfTree,
    urdf_path: &Path,
    root: &str,
    joints: &[String],
    shape: Option<&Shape>,
) -> Result<Vec<Contact>, ModelError> {
    let file = cx.file;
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
                urdf: urdf_path.to_path_buf(),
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
            contact_physics(cx, kind, ctype, rc, &field)?;
        let pad_axis = pad_axis(cx, kind, ctype, rc, &field)?;
        let unilateral = rc.unilateral.as_ref().is_some_and(|u| *u.get_ref());
        let gap = match &rc.gap {
            None => None,
            Some(g) => {
                cx.finite(&field("gap"), g.span(), &[*g.get_ref()])?;
                if unilateral && *g.get_ref() < 0.0 {
                    return Err(cx.invalid(
                        field("gap"),
                        g.span(),
                        format!(
                            "a unilateral contact's `gap` is the distance it must close along its normal before it carries force: it must be >= 0, found {}",
                            Num(*g.get_ref())
                        ),
                    ));
                }
                if shape.is_none() && !unilateral {
                    return Err(cx.invalid(
                        field("gap"),
                        g.span(),
                        "`gap` is the contact's distance from the object's surface: declare the object's `shape` in [object] (or make the contact `unilateral = true`)",
                    ));
                }
                Some(*g.get_ref())
            }
        };
        if unilateral {
            let sp = rc.unilateral.as_ref().map_or(rc.name.span(), |u| u.span());
            if normal.is_none() && ctype != ContactType::Soft {
                return Err(cx.invalid(
                    field("normal"),
                    sp,
                    format!(
                        "contact `{cname}` is unilateral: declare its inward `normal` in {{O}} (the direction along which it opens and closes)"
                    ),
                ));
            }
            if ctype == ContactType::Complete {
                return Err(cx.invalid(
                    field("unilateral"),
                    sp,
                    "a complete contact is bonded (it transmits every force and moment): it cannot open; use a hard or soft contact",
                ));
            }
            let n_uni = raw.contact[..ci]
                .iter()
                .filter(|c| c.unilateral.as_ref().is_some_and(|u| *u.get_ref()))
                .count();
            if n_uni >= crate::limits::MAX_UNILATERAL {
                return Err(crate::limits::exceeded(
                    file,
                    "number of unilateral contacts",
                    (n_uni + 1) as u64,
                    crate::limits::MAX_UNILATERAL as u64,
                ));
            }
        }
        let chain = tree.chain(root, &link, &index_of, kind, &cname)?;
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
            pad_axis,
            friction,
            torsional_friction,
            min_normal_force,
            gap,
            unilateral,
            chain,
        });
    }
    Ok(contacts)
}

/// Every actuated joint moves some contact; otherwise nothing balances its torque and
/// Φ_d* is singular.
pub(super) fn every_joint_moves_a_contact(
    cx: &Ctx<'_>,
    raw: &RawModel,
    joints: &[String],
    contacts: &[Contact],
) -> Result<(), ModelError> {
    let joints_sp = &raw.hand.joints;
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
    Ok(())
}

/// The optional `length_scale` (positive).
pub(super) fn length_scale(cx: &Ctx<'_>, raw: &RawModel) -> Result<Option<f64>, ModelError> {
    let length_scale = match &raw.length_scale {
        Some(l) => {
            cx.positive("length_scale".into(), l.span(), *l.get_ref())?;
            Some(*l.get_ref())
        }
        None => None,
    };
    Ok(length_scale)
}

/// Largest ratio between a given `length_scale` and the grasp's own length
/// ([`crate::grasp::geometric_length_scale`]), either way. The length scale divides the
/// moment rows of E and multiplies the angle and torque variables (`residual_scale`,
/// `variable_scale`): a scale ρ times off the grasp's length scales rows and columns of
/// the scaled Φ_d* against each other by up to ρ each, its condition number by up to ρ².
/// The singularity test refuses a reciprocal condition below 1e-13
/// (`graspc_runtime::tangent`), and a well-posed grasp scaled by its own length has one
/// of 1e-2 to 1e-5: ρ = 10³ (a factor of 10⁶) keeps such a grasp regular with margin,
/// while 10⁸ (the mistake of a length in metres where mm are meant, squared by the two
/// scalings, or a typo) makes an unchanged grasp "singular". The shipped models solve at
/// both ends of the range.
pub const LENGTH_SCALE_RATIO: f64 = 1e3;

/// `length_scale`, when given, within [`LENGTH_SCALE_RATIO`] of the grasp's own length.
pub(super) fn length_scale_range(
    cx: &Ctx<'_>,
    given: Option<&Spanned<f64>>,
    model: &Model,
) -> Result<(), ModelError> {
    let (Some(l), Some(sp)) = (model.length_scale, given) else {
        return Ok(());
    };
    let own = crate::grasp::geometric_length_scale(&crate::grasp::start_object_frames(model));
    let (lo, hi) = (own / LENGTH_SCALE_RATIO, own * LENGTH_SCALE_RATIO);
    if l < lo || l > hi {
        return Err(cx.invalid(
            "length_scale",
            sp.span(),
            format!(
                "{l:e} mm is outside [{lo:.3e}, {hi:.3e}] mm, within a factor {LENGTH_SCALE_RATIO:e} of the grasp's own length ({own:.4} mm, the mean distance of the contacts from the object origin): the moment rows and angles would be weighted so far from the forces that an unchanged grasp becomes numerically singular"
            ),
        ));
    }
    Ok(())
}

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
pub(super) fn check_surface(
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
                "contact `{}`'s point ({}, {}, {}) mm in {{B}} is {} mm {} the object's {} surface{} (tolerance {:.2e} mm = {:.0e} of the length scale {} mm); fix q0/u0/xyz, run `graspc place`, declare `gap = {}` or pass --allow-gap",
                c.name,
                Num(round4(t_bo.p[0])),
                Num(round4(t_bo.p[1])),
                Num(round4(t_bo.p[2])),
                Num(round4(d.abs())),
                if d >= 0.0 { "outside" } else { "inside" },
                shape.kind_name(),
                if c.gap.is_some() {
                    format!(", not at its declared gap {} mm", Num(want))
                } else {
                    String::new()
                },
                tol,
                SURFACE_TOLERANCE,
                Num(round4(scale)),
                Num(round4(d)),
            );
            // a point 100 times farther from the centre than the surface (or 100 times
            // nearer) is not a placement error but a unit one
            let extent = shape.extent(model.kind);
            let from_centre = norm3(if model.kind == Kind::Planar {
                [t_bo.p[0], t_bo.p[1], 0.0]
            } else {
                t_bo.p
            });
            let message = if from_centre > UNIT_RATIO * extent || from_centre * UNIT_RATIO < extent
            {
                format!(
                    "{message}; the point is {} mm from the centre of a {} mm object, a factor of more than {} — the signature of a unit mistake (`urdf_length_unit`, now \"{}\", or model.toml lengths not in mm)",
                    Num(round4(from_centre)),
                    Num(round4(extent)),
                    UNIT_RATIO,
                    if (model.urdf_unit - 1000.0).abs() < 1e-9 {
                        "m"
                    } else {
                        "mm"
                    }
                )
            } else {
                message
            };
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

/// The URDF's hand size, mm: the largest distance of a link origin on a contact chain
/// from {A} at q0.
pub(super) fn hand_size(model: &Model) -> f64 {
    let mut hand: f64 = 0.0;
    for c in &model.contacts {
        for k in 1..=c.chain.len() {
            let t = crate::grasp::chain_pose_numeric(&c.chain[..k], &model.q0);
            hand = hand.max(norm3(t.p));
        }
    }
    hand
}

fn norm3(p: [f64; 3]) -> f64 {
    (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()
}

/// The ratio beyond which two sizes of one grasp are taken for a unit mistake: a hand and
/// the object it holds are within two orders of magnitude of each other (a 1 mm bead in
/// a 100 mm hand is a ratio of 100), and no contact sits farther from its link than that
/// many hand sizes, while a metre/millimetre mix-up is a ratio of 1000.
pub const UNIT_RATIO: f64 = 100.0;

/// The largest hand graspc takes for one, mm: a hand (or an arm and hand, from its
/// base) of 10 m is a millimetre URDF read as metres.
pub const MAX_HAND_SIZE: f64 = 10_000.0;

/// The unit check ([`ModelError::UnitMismatch`]) on three sizes: the URDF's hand size
/// (the largest distance of a link origin from {A} at q0), the largest contact offset
/// `xyz` and the object's size (its declared shape's extent). A mismatch is a hand and an
/// object more than [`UNIT_RATIO`] apart (either way), contact offsets more than that
/// larger than the hand or the object (a contact near its link's origin is legitimate,
/// so small offsets are not one), or, without a shape, a hand larger than
/// [`MAX_HAND_SIZE`] (what is left to see of a millimetre URDF read as metres). Sizes
/// that are zero take no part.
pub(super) fn unit_mismatch(file: &Path, model: &Model) -> Option<ModelError> {
    let hand = hand_size(model);
    let offsets = model
        .contacts
        .iter()
        .map(|c| norm3(c.xyz))
        .fold(0.0, f64::max);
    let object = model.shape.map_or(0.0, |s| s.extent(model.kind));
    let some = |x: f64| x > 1e-9;
    let apart =
        (some(hand) && some(object) && (hand > UNIT_RATIO * object || object > UNIT_RATIO * hand))
            || (some(hand) && offsets > UNIT_RATIO * hand)
            || (some(object) && offsets > UNIT_RATIO * object);
    // with a shape, the hand is compared with the object instead (a grasp may be large:
    // tests/metrics.rs scales one 1000 times)
    let huge = model.shape.is_none() && hand > MAX_HAND_SIZE;
    if !apart && !huge {
        return None;
    }
    let in_metres = (model.urdf_unit - 1000.0).abs() < 1e-9;
    // the model file's own lengths, when they agree with each other and not with the hand
    let file_sizes: Vec<f64> = [offsets, object]
        .into_iter()
        .filter(|&x| x > 1e-9)
        .collect();
    let file_hi = file_sizes.iter().copied().fold(0.0, f64::max);
    let file_lo = file_sizes.iter().copied().fold(f64::INFINITY, f64::min);
    let file_agrees = !file_sizes.is_empty() && file_hi <= UNIT_RATIO * file_lo;
    let likely = if file_agrees && hand > 1e-9 && hand * UNIT_RATIO < file_lo && !in_metres {
        "`urdf_length_unit = \"mm\"` on a URDF in metres? (set `urdf_length_unit = \"m\"`)"
            .to_string()
    } else if file_agrees && hand > UNIT_RATIO * file_hi && in_metres {
        "`urdf_length_unit = \"m\"` on a URDF in millimetres? (set `urdf_length_unit = \"mm\"`)"
            .to_string()
    } else if object > 1e-9 && (object * UNIT_RATIO < hand.max(offsets)) {
        "the object's size in metres? (model.toml's lengths are mm)".to_string()
    } else if offsets > 1e-9 && offsets * UNIT_RATIO < hand.max(object) {
        "the contact offsets `xyz` in metres? (model.toml's lengths are mm)".to_string()
    } else {
        format!(
            "a wrong `urdf_length_unit` (now \"{}\") or model.toml lengths not in mm?",
            if in_metres { "m" } else { "mm" }
        )
    };
    let shown = |x: f64| {
        if x > 1e-9 {
            format!("{} mm", Num(round4(x)))
        } else {
            "none".to_string()
        }
    };
    let why = if apart {
        format!("they differ by more than a factor of {UNIT_RATIO}")
    } else {
        format!("no hand is larger than {} m", MAX_HAND_SIZE / 1000.0)
    };
    let message = format!(
        "the URDF's hand measures {} from {{A}}, the contact offsets reach {} and the object's size is {}: {why}, the signature of a unit mistake: {likely} (--allow-units accepts it)",
        shown(hand),
        shown(offsets),
        shown(object),
    );
    Some(ModelError::UnitMismatch {
        file: file.to_path_buf(),
        hand,
        offsets,
        object,
        message,
    })
}

/// A warning when the object's distance from {A} disagrees with the hand's size by more
/// than [`UNIT_RATIO`]: legitimate (an object far from the palm frame), so only a warning.
pub(super) fn object_distance_warning(model: &Model) -> Option<String> {
    let hand = hand_size(model);
    let object = norm3([
        model.u0[0],
        model.u0[1],
        if model.kind == Kind::Planar {
            0.0
        } else {
            model.u0[2]
        },
    ]);
    let (hi, lo) = (hand.max(object), hand.min(object));
    (lo > 1e-9 && hi > UNIT_RATIO * lo).then(|| {
        format!(
            "the URDF's hand measures {} mm from {{A}} and the object is {} mm from {{A}}: they differ by more than a factor of {}, which can be the signature of a wrong `urdf_length_unit` (now \"{}\")",
            Num(round4(hand)),
            Num(round4(object)),
            UNIT_RATIO,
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

/// A computed length for a message: rounded to 4 decimals (0.1 µm, what the messages
/// always showed) where that is a short number, then printed by [`Num`]'s rule (an
/// exponent for magnitudes where four decimals would mean dozens of digits).
fn round4(x: f64) -> f64 {
    if x.abs() < 1e12 {
        (x * 1e4).round() / 1e4
    } else {
        x
    }
}
