//! Forward kinematics of a model at a state (the `fk` command): every link frame on a
//! contact's chain and every contact's hand-side and object-side frames, in {A}, mm.
//!
//! All numeric kinematics of the facade (fk, place, draw) go through [`object_pose`]
//! and [`link_pose`], so a change of the object's orientation chart is made here once.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use graspc_codegen::Model;
use graspc_codegen::grasp::{
    NormalSource, chain_pose_numeric, contact_normals, object_pose_numeric, start_object_frames,
    start_pose,
};
use graspc_codegen::kinematics::Pose;
use graspc_codegen::model::{ChainJoint, JointMotion, JointValue};
use serde::Serialize;

use crate::errors::Error;

/// The object frame {B} in {A} at the object coordinates `u` and the chart parameters
/// `chart` (R_ref row-major, 9 values; empty for planar models): R = R(ω) R_ref
/// (docs/model-format.md, "Spatial orientation").
pub fn object_pose(model: &Model, u: &[f64], chart: &[f64]) -> Pose {
    object_pose_numeric(model.kind, u, chart)
}

/// The model's start pose as (u, chart): the model file's u0 with its angles turned
/// into R_ref (spatial), ω = 0.
pub fn start(model: &Model) -> (Vec<f64>, Vec<f64>) {
    start_pose(model.kind, &model.u0)
}

/// A state's (u, chart): its `rotation` as R_ref when it has one, else the start's.
pub fn state_pose(model: &Model, st: &crate::api::State) -> (Vec<f64>, Vec<f64>) {
    let (_, start_chart) = start(model);
    let chart = match &st.rotation {
        Some(r) if model.kind == graspc_codegen::model::Kind::Spatial => {
            r.iter().flatten().copied().collect()
        }
        _ => start_chart,
    };
    (st.u.clone(), chart)
}

/// The frame of the link at the end of `chain` (a prefix of a contact's chain), in {A},
/// at joint displacements `q` relative to q0.
pub fn link_pose(model: &Model, chain: &[graspc_codegen::model::ChainJoint], q: &[f64]) -> Pose {
    let q_abs: Vec<f64> = model.q0.iter().zip(q).map(|(a, b)| a + b).collect();
    chain_pose_numeric(chain, &q_abs)
}

/// The joint chains of a URDF's links, from {A}'s link (`root_link`) down: what poses a
/// link that carries no contact (visuals, collision geometry) by the same kinematics as
/// the contacts' chains. Joint values: an actuated joint its entry of q0 + q, a mimic
/// joint its leader's (multiplier, offset), any other movable joint 0.
pub struct Chains<'a> {
    model: &'a Model,
    index: HashMap<&'a str, usize>,
    parent: HashMap<&'a str, &'a urdf_rs::Joint>,
    n_joints: usize,
}

impl<'a> Chains<'a> {
    /// The chains of `robot`, the model's URDF.
    pub fn new(model: &'a Model, robot: &'a urdf_rs::Robot) -> Self {
        Chains {
            model,
            index: model
                .joints
                .iter()
                .enumerate()
                .map(|(k, n)| (n.as_str(), k))
                .collect(),
            parent: robot
                .joints
                .iter()
                .map(|j| (j.child.link.as_str(), j))
                .collect(),
            n_joints: robot.joints.len(),
        }
    }

    /// The URDF joint whose child is `link`, if any.
    pub fn parent_joint(&self, link: &str) -> Option<&'a urdf_rs::Joint> {
        self.parent.get(link).copied()
    }

    /// The joints from {A}'s link to `link`, root first; `None` when `link` is not below
    /// {A}'s link.
    pub fn to(&self, link: &str) -> Option<Vec<ChainJoint>> {
        let unit = self.model.urdf_unit;
        let mut out = Vec::new();
        let mut cur = link;
        while cur != self.model.root_link {
            let j = self.parent.get(cur)?;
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
                (Some(m), _) => match self.index.get(m.joint.as_str()) {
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
                (None, _) => self
                    .index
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
            if out.len() > self.n_joints {
                return None;
            }
        }
        out.reverse();
        Some(out)
    }
}

/// A frame in {A}: origin (mm) and rotation (rows), the runtime's one frame record
/// ([`graspc_runtime::Pose`], serialized as `position` and `rotation`).
pub use graspc_runtime::Pose as Frame;

/// One contact's frames in {A}.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContactFrames {
    /// The contact's name.
    pub name: String,
    /// Origin of {H} (on the hand link), mm.
    pub hand_position: [f64; 3],
    /// Origin of {O} (on the object), mm.
    pub object_position: [f64; 3],
    /// The inward unit normal (into the object) in {A}.
    pub normal: [f64; 3],
    /// Where the normal comes from (`given`, `soft_z`, `surface`, `towards_object_origin`).
    pub normal_source: &'static str,
    /// Signed distance of the hand point from the object's surface, mm (positive:
    /// outside), when the object declares a shape.
    pub surface_distance: Option<f64>,
    /// Rotation of {H}, rows.
    pub hand_rotation: [[f64; 3]; 3],
    /// Rotation of {O}, rows.
    pub object_rotation: [[f64; 3]; 3],
}

/// The forward kinematics at one state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fk {
    /// The model's name.
    pub model: String,
    /// Object pose u.
    pub u: Vec<f64>,
    /// The chart parameters of u (R_ref row-major; empty for planar models).
    #[serde(skip)]
    pub chart: Vec<f64>,
    /// Joint displacements relative to q0.
    pub q: Vec<f64>,
    /// The object frame {B}.
    pub object: Frame,
    /// The object's shape (`sphere`, `box`, `cylinder`), when declared.
    pub shape: Option<&'static str>,
    /// Every link on a contact's chain (and the root link), by name.
    pub links: BTreeMap<String, Frame>,
    /// Every contact, file order.
    pub contacts: Vec<ContactFrames>,
}

/// Forward kinematics at object pose `u` (with the chart parameters `chart`, see
/// [`object_pose`]) and joint displacements `q` (relative to q0).
pub fn forward(model: &Model, q: &[f64], u: &[f64], chart: &[f64]) -> Fk {
    let t_ab = object_pose(model, u, chart);
    let frames_b = start_object_frames(model);
    let normals = contact_normals(model, &frames_b);
    let mut links = BTreeMap::new();
    links.insert(
        model.root_link.clone(),
        Frame {
            position: [0.0; 3],
            rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        },
    );
    let mut contacts = Vec::new();
    for ((c, t_bo), (n, src)) in model.contacts.iter().zip(&frames_b).zip(&normals) {
        for k in 1..=c.chain.len() {
            links
                .entry(c.chain[k - 1].child.clone())
                .or_insert_with(|| Frame::from(&link_pose(model, &c.chain[..k], q)));
        }
        let t_al = link_pose(model, &c.chain, q);
        let h = t_al.compose(&Pose::from_xyz_rpy(c.xyz, c.rpy));
        let o = t_ab.compose(t_bo);
        let surface_distance = model.shape.map(|s| {
            let p_b = t_ab.inverse().compose(&h).p;
            s.distance_and_normal(model.kind, p_b).0
        });
        contacts.push(ContactFrames {
            name: c.name.clone(),
            hand_position: h.p,
            object_position: o.p,
            normal: o.r.apply(*n),
            normal_source: NormalSource::as_str(*src),
            surface_distance,
            hand_rotation: h.r.0,
            object_rotation: o.r.0,
        });
    }
    Fk {
        model: model.name.clone(),
        chart: chart.to_vec(),
        u: u.to_vec(),
        q: q.to_vec(),
        object: Frame::from(&t_ab),
        shape: model.shape.map(|s| s.kind_name()),
        links,
        contacts,
    }
}

/// The model directory for a model argument ([`crate::api::ModelSpec`]: the directory
/// itself, a shipped or compiled-in model's name): for the commands that read the
/// model's files.
pub fn model_dir(arg: &str) -> Result<PathBuf, Error> {
    let spec = crate::api::ModelSpec::resolve(arg).ok();
    spec.and_then(|s| s.files()).ok_or_else(|| Error::Usage {
        option: "MODEL".into(),
        message: format!(
            "`{arg}` is not a model directory (a directory with a model.toml), nor is there a models/{arg}: this command reads the model's files"
        ),
    })
}

/// Load a model directory (or a shipped model's, [`model_dir`]); its load warnings are
/// in [`Model::warnings`].
pub fn load_model(arg: &str) -> Result<Model, Error> {
    load_model_with(arg, &graspc_codegen::LoadOptions::default())
}

/// [`load_model`] with the load options `opts` (joints to lock, a unit mismatch
/// accepted).
pub fn load_model_with(arg: &str, opts: &graspc_codegen::LoadOptions) -> Result<Model, Error> {
    Ok(graspc_codegen::model::load_with(&model_dir(arg)?, opts)?)
}

/// u, its chart and q of a state file (a bare state or a solve output), checked against
/// the model; the model's start (u0, q = 0) without a file.
#[allow(clippy::type_complexity)]
pub fn state_uq(
    model: &Model,
    state: Option<&Path>,
) -> Result<(Vec<f64>, Vec<f64>, Vec<f64>), Error> {
    let Some(file) = state else {
        let (u, chart) = start(model);
        return Ok((u, chart, vec![0.0; model.n_q()]));
    };
    // only the pose is used: a state of `u` and `q` (and `rotation`) is enough
    let st = crate::api::pose_state_from_value(crate::input::read_json(file)?, file)?;
    for (name, v, n) in [("u", &st.u, model.n_u()), ("q", &st.q, model.n_q())] {
        if v.len() != n {
            return Err(Error::InputFile {
                file: file.to_path_buf(),
                message: format!("field `{name}` has {} values, expected {n}", v.len()),
            });
        }
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(Error::InputFile {
                file: file.to_path_buf(),
                message: format!("field `{name}[{i}]` is not finite"),
            });
        }
    }
    // `rotation` checked as every state-taking command checks it (`eval`, `draw`)
    let (_, start_chart) = start(model);
    let start = match <[f64; 9]>::try_from(start_chart.as_slice()) {
        Ok(r) => graspc_runtime::Chart::from_rotation([
            [r[0], r[1], r[2]],
            [r[3], r[4], r[5]],
            [r[6], r[7], r[8]],
        ])
        .map_err(|e| Error::InputFile {
            file: file.to_path_buf(),
            message: format!("the model's start orientation: {e}"),
        })?,
        Err(_) => graspc_runtime::Chart::NONE,
    };
    let chart = st
        .rotation_chart(&start)
        .map_err(|message| Error::InputFile {
            file: file.to_path_buf(),
            message,
        })?;
    let chart = chart
        .rotation()
        .map_or_else(Vec::new, |r| r.iter().flatten().copied().collect());
    Ok((st.u.clone(), chart, st.q))
}
