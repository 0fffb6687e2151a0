//! Rigid transforms, numeric (for constants fixed at generation time) and symbolic
//! (over the expression graph), and the URDF forward kinematics built from them.

use crate::expr::{Graph, Id, exact_sin_cos};
use crate::model::{ChainJoint, JointMotion, JointValue};

/// A numeric rotation matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rot3(pub [[f64; 3]; 3]);

impl Rot3 {
    /// The identity.
    pub fn identity() -> Self {
        Rot3([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    }

    /// URDF roll-pitch-yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll).
    pub fn from_rpy(rpy: [f64; 3]) -> Self {
        let (sr, cr) = exact_sin_cos(rpy[0]);
        let (sp, cp) = exact_sin_cos(rpy[1]);
        let (sy, cy) = exact_sin_cos(rpy[2]);
        Rot3([
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ])
    }

    /// Matrix product self·other.
    pub fn mul(&self, o: &Rot3) -> Rot3 {
        let mut r = [[0.0; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = (0..3).map(|k| self.0[i][k] * o.0[k][j]).sum();
            }
        }
        Rot3(r)
    }

    /// self·v.
    pub fn apply(&self, v: [f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|i| (0..3).map(|k| self.0[i][k] * v[k]).sum())
    }

    /// Column j.
    pub fn col(&self, j: usize) -> [f64; 3] {
        [self.0[0][j], self.0[1][j], self.0[2][j]]
    }

    /// Transpose (inverse).
    pub fn transpose(&self) -> Rot3 {
        let mut r = [[0.0; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = self.0[j][i];
            }
        }
        Rot3(r)
    }
}

/// A numeric rigid transform (rotation, translation in mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Rotation.
    pub r: Rot3,
    /// Translation.
    pub p: [f64; 3],
}

/// The runtime's frame record ([`graspc_runtime::Pose`]: position, rotation rows) of a
/// transform in {A}.
impl From<&Pose> for graspc_runtime::Pose {
    fn from(t: &Pose) -> Self {
        graspc_runtime::Pose {
            position: t.p,
            rotation: t.r.0,
        }
    }
}

impl Pose {
    /// From a translation and URDF rpy.
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Pose {
            r: Rot3::from_rpy(rpy),
            p: xyz,
        }
    }

    /// self ∘ o.
    pub fn compose(&self, o: &Pose) -> Pose {
        let rp = self.r.apply(o.p);
        Pose {
            r: self.r.mul(&o.r),
            p: [0, 1, 2].map(|i| self.p[i] + rp[i]),
        }
    }

    /// The inverse transform.
    pub fn inverse(&self) -> Pose {
        let rt = self.r.transpose();
        let p = rt.apply(self.p);
        Pose {
            r: rt,
            p: p.map(|x| -x),
        }
    }
}

/// A symbolic rigid transform over the expression graph.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SymPose {
    /// Rotation entries.
    pub r: [[Id; 3]; 3],
    /// Translation entries, mm.
    pub p: [Id; 3],
}

impl SymPose {
    /// A constant transform.
    pub fn constant(g: &mut Graph, pose: &Pose) -> Self {
        let r = pose.r.0.map(|row| row.map(|x| g.constant(x)));
        let p = pose.p.map(|x| g.constant(x));
        SymPose { r, p }
    }

    /// The identity.
    pub fn identity(g: &mut Graph) -> Self {
        Self::constant(
            g,
            &Pose {
                r: Rot3::identity(),
                p: [0.0; 3],
            },
        )
    }

    /// Rotation by angle θ about a constant unit axis (Rodrigues, coefficients folded
    /// numerically so that coordinate axes give the textbook matrices).
    pub fn rotation(g: &mut Graph, axis: [f64; 3], theta: Id) -> Self {
        let c = g.cos(theta);
        let s = g.sin(theta);
        let cross = |i: usize, j: usize| -> f64 {
            // [a]× entry (i, j)
            match (i, j) {
                (0, 1) => -axis[2],
                (0, 2) => axis[1],
                (1, 0) => axis[2],
                (1, 2) => -axis[0],
                (2, 0) => -axis[1],
                (2, 1) => axis[0],
                _ => 0.0,
            }
        };
        let mut r = [[g.zero(); 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                let aa = axis[i] * axis[j];
                let delta = if i == j { 1.0 } else { 0.0 };
                let k1 = g.constant(aa);
                let kc = g.constant(delta - aa);
                let ks = g.constant(cross(i, j));
                let tc = g.mul(kc, c);
                let ts = g.mul(ks, s);
                let t = g.add(tc, ts);
                *x = g.add(k1, t);
            }
        }
        let z = g.zero();
        SymPose { r, p: [z, z, z] }
    }

    /// Translation by d along a constant unit axis.
    pub fn translation(g: &mut Graph, axis: [f64; 3], d: Id) -> Self {
        let mut t = Self::identity(g);
        for (i, p) in t.p.iter_mut().enumerate() {
            let a = g.constant(axis[i]);
            *p = g.mul(a, d);
        }
        t
    }

    /// A pure translation with symbolic components.
    pub fn translation_xyz(g: &mut Graph, p: [Id; 3]) -> Self {
        let mut t = Self::identity(g);
        t.p = p;
        t
    }

    /// self ∘ o.
    pub fn compose(&self, g: &mut Graph, o: &SymPose) -> SymPose {
        let mut r = [[g.zero(); 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                let terms: Vec<Id> = (0..3).map(|k| g.mul(self.r[i][k], o.r[k][j])).collect();
                *x = g.sum(terms);
            }
        }
        let mut p = [g.zero(); 3];
        for (i, x) in p.iter_mut().enumerate() {
            let terms: Vec<Id> = (0..3).map(|k| g.mul(self.r[i][k], o.p[k])).collect();
            let rp = g.sum(terms);
            *x = g.add(rp, self.p[i]);
        }
        SymPose { r, p }
    }
}

/// Forward kinematics of a chain from {A}: `q_var(k)` is the graph variable of q_k
/// (relative to `q0`); the joint value is `q0[k] + q_k` or the mimic rule.
pub fn chain_pose(
    g: &mut Graph,
    chain: &[ChainJoint],
    q0: &[f64],
    q_var: &dyn Fn(usize) -> usize,
) -> SymPose {
    let mut t = SymPose::identity(g);
    for j in chain {
        let origin = SymPose::constant(g, &Pose::from_xyz_rpy(j.xyz, j.rpy));
        t = t.compose(g, &origin);
        let value = match j.value {
            JointValue::Actuated(k) => {
                let c = g.constant(q0[k]);
                let v = g.var(q_var(k));
                Some(g.add(c, v))
            }
            JointValue::Mimic {
                leader,
                multiplier,
                offset,
            } => {
                let c = g.constant(q0[leader]);
                let v = g.var(q_var(leader));
                let abs = g.add(c, v);
                let m = g.constant(multiplier);
                let scaled = g.mul(m, abs);
                let o = g.constant(offset);
                Some(g.add(scaled, o))
            }
            JointValue::None => None,
        };
        let motion = match (j.motion, value) {
            (JointMotion::Revolute(a), Some(v)) => Some(SymPose::rotation(g, a, v)),
            (JointMotion::Prismatic(a), Some(v)) => Some(SymPose::translation(g, a, v)),
            _ => None,
        };
        if let Some(m) = motion {
            t = t.compose(g, &m);
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_matches_composition_of_elementary_rotations() {
        let rpy = [0.3, -0.7, 1.1];
        let r = Rot3::from_rpy(rpy);
        let rx = Rot3::from_rpy([rpy[0], 0.0, 0.0]);
        let ry = Rot3::from_rpy([0.0, rpy[1], 0.0]);
        let rz = Rot3::from_rpy([0.0, 0.0, rpy[2]]);
        let c = rz.mul(&ry).mul(&rx);
        for i in 0..3 {
            for j in 0..3 {
                assert!((r.0[i][j] - c.0[i][j]).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn symbolic_rotation_about_z_is_the_textbook_matrix() {
        let mut g = Graph::new(1);
        let th = g.var(0);
        let r = SymPose::rotation(&mut g, [0.0, 0.0, 1.0], th);
        assert_eq!(g.const_value(r.r[2][2]), Some(1.0));
        assert!(g.is_zero(r.r[0][2]));
        let outs: Vec<Id> = r.r.iter().flatten().copied().collect();
        let tape = g.tape(&outs);
        let mut out = [0.0; 9];
        tape.eval(&[0.4], &mut Vec::new(), &mut out);
        let (s, c) = 0.4_f64.sin_cos();
        let exact = [c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0];
        for (a, b) in out.iter().zip(exact) {
            assert!((a - b).abs() < 1e-15);
        }
    }

    #[test]
    fn pose_inverse_composes_to_identity() {
        let p = Pose::from_xyz_rpy([1.0, -2.0, 3.0], [0.1, 0.2, 0.3]);
        let i = p.compose(&p.inverse());
        for k in 0..3 {
            assert!(i.p[k].abs() < 1e-14);
            for l in 0..3 {
                let e = if k == l { 1.0 } else { 0.0 };
                assert!((i.r.0[k][l] - e).abs() < 1e-14);
            }
        }
    }
}
