//! The URDF's joint tree in graspc units: links, joints, and the chain from the root
//! link to a contact's link.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};

use super::{ChainJoint, JointMotion, JointValue, Kind};
use crate::errors::ModelError;

#[derive(Debug, Clone)]
pub(super) struct UrdfJoint {
    pub(super) name: String,
    pub(super) parent: String,
    pub(super) xyz: [f64; 3],
    pub(super) rpy: [f64; 3],
    pub(super) motion: JointMotion,
    pub(super) mimic: Option<(String, f64, f64)>,
    pub(super) child: String,
    pub(super) limit: Option<(f64, f64)>,
    /// The `<limit effort>` (N·mm for revolute, N for prismatic joints), when positive.
    pub(super) effort: Option<f64>,
}

pub(super) struct UrdfTree {
    pub(super) file: PathBuf,
    pub(super) links: HashSet<String>,
    pub(super) joints: Vec<UrdfJoint>,
    pub(super) by_name: HashMap<String, usize>,
    pub(super) parent_joint: HashMap<String, usize>,
}

impl UrdfTree {
    pub(super) fn new(robot: &urdf_rs::Robot, file: &Path, unit: f64) -> Result<Self, ModelError> {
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
            // the actuator's effort limit: N·m (in the URDF's length unit) for revolute
            // joints, N for prismatic ones; 0, what an absent attribute reads as, is none
            let effort = match j.joint_type {
                T::Revolute | T::Continuous | T::Prismatic
                    if j.limit.effort.is_finite() && j.limit.effort > 0.0 =>
                {
                    Some(if j.joint_type == T::Prismatic {
                        j.limit.effort
                    } else {
                        j.limit.effort * unit
                    })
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
                effort,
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

    pub(super) fn joint(&self, name: &str) -> Option<&UrdfJoint> {
        self.by_name.get(name).map(|&i| &self.joints[i])
    }

    pub(super) fn root(&self) -> Result<String, ModelError> {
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

    pub(super) fn chain(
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
    pub(super) fn check_planar(&self, chain: &[ChainJoint]) -> Result<(), ModelError> {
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
