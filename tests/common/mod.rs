//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod fuzz;
pub mod limits;

use std::path::PathBuf;

use graspc::runtime::Part;

/// A small deterministic generator (SplitMix64): reproducible random points without a
/// dependency.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Uniform in [-a, a).
    pub fn sym(&mut self, a: f64) -> f64 {
        self.range(-a, a)
    }
}

/// The repository's `models/<name>` directory.
pub fn model_dir(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("models")
        .join(name)
}

/// A random state φ around the model's initial one: object displaced by ~10 % of the
/// length scale and 0.2 rad, forces of a few N, torques of a few hundred N·mm, joint
/// displacements of ±0.3 rad, k_q inside its bounds, σ of ±0.5 rad.
pub fn random_phi(sys: &graspc::codegen::GraspSystem, rng: &mut Rng) -> Vec<f64> {
    let sz = sys.sizes;
    let m = &sys.model;
    let l = sys.length_scale;
    let mut phi = sys.initial_phi();
    for i in 0..sz.n_u {
        phi[Part::U.phi_index(&sz, i)] += if m.kind.u_is_angle(i) {
            rng.sym(0.2)
        } else {
            rng.sym(0.1 * l)
        };
        phi[Part::W.phi_index(&sz, i)] = if m.kind.u_is_angle(i) {
            rng.sym(5.0 * l)
        } else {
            rng.sym(5.0)
        };
    }
    for i in 0..sz.n_c {
        phi[Part::F.phi_index(&sz, i)] =
            rng.sym(5.0) * sys.variable_scale[Part::F.phi_index(&sz, i)];
    }
    for k in 0..sz.n_q {
        phi[Part::Tau.phi_index(&sz, k)] = rng.sym(300.0);
        phi[Part::Q.phi_index(&sz, k)] = rng.sym(0.3);
        phi[Part::Kq.phi_index(&sz, k)] = rng.range(m.kq_min[k], m.kq_max[k]);
    }
    for s in 0..sz.n_s {
        phi[Part::Eta.phi_index(&sz, s)] = rng.sym(300.0);
        phi[Part::Sigma.phi_index(&sz, s)] = rng.sym(0.5);
    }
    phi
}

/// A uniformly random rotation (rows, row-major 9 values): a unit quaternion drawn by
/// rejection from the unit ball of R⁴.
pub fn random_rotation(rng: &mut Rng) -> Vec<f64> {
    let q = loop {
        let q = [rng.sym(1.0), rng.sym(1.0), rng.sym(1.0), rng.sym(1.0)];
        let n2: f64 = q.iter().map(|x| x * x).sum();
        if n2 > 1e-2 && n2 <= 1.0 {
            let n = n2.sqrt();
            break q.map(|x| x / n);
        }
    };
    let [w, x, y, z] = q;
    vec![
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    ]
}

/// The rotation vector (about the axes of {A}) of R_p R_mᵀ: the log map, exact for any
/// angle below π.
pub fn rotation_vector(rp: &[[f64; 3]; 3], rm: &[[f64; 3]; 3]) -> [f64; 3] {
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = (0..3).map(|k| rp[i][k] * rm[j][k]).sum();
        }
    }
    let v = [
        0.5 * (m[2][1] - m[1][2]),
        0.5 * (m[0][2] - m[2][0]),
        0.5 * (m[1][0] - m[0][1]),
    ];
    let s = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let c = 0.5 * (m[0][0] + m[1][1] + m[2][2] - 1.0);
    let th = s.atan2(c);
    let k = if s > 1e-300 { th / s } else { 1.0 };
    v.map(|x| k * x)
}

/// u_p − u_m as a pose difference: translations (and a planar angle) subtracted; with a
/// rotation chart, the rotational part is the rotation vector of R_p R_mᵀ about {A}'s
/// axes, R = R(ω) R_ref of each state.
pub fn pose_difference(
    up: &[f64],
    cp: &graspc::runtime::Chart,
    um: &[f64],
    cm: &graspc::runtime::Chart,
) -> Vec<f64> {
    let mut d: Vec<f64> = up.iter().zip(um).map(|(a, b)| a - b).collect();
    if up.len() < 6 {
        return d;
    }
    if let (Some(rp), Some(rm)) = (
        cp.orientation([up[3], up[4], up[5]]),
        cm.orientation([um[3], um[4], um[5]]),
    ) {
        d[3..6].copy_from_slice(&rotation_vector(&rp, &rm));
    }
    d
}

/// Chart parameters for a random state of `sys`: a random rotation for spatial models,
/// nothing for planar ones.
pub fn random_chart(sys: &graspc::codegen::GraspSystem, rng: &mut Rng) -> Vec<f64> {
    let mut out = Vec::new();
    if sys.rotation_chart_len() > 0 {
        // made orthonormal to rounding as the solvers' charts are
        let r = random_rotation(rng);
        out = graspc::runtime::Chart::from_rotation([
            [r[0], r[1], r[2]],
            [r[3], r[4], r[5]],
            [r[6], r[7], r[8]],
        ])
        .expect("a rotation")
        .as_slice()
        .to_vec();
    }
    // every unilateral contact open (0) or closed (1) at random: both branches of E
    out.extend(
        sys.unilateral
            .iter()
            .map(|_| if rng.range(0.0, 1.0) < 0.5 { 0.0 } else { 1.0 }),
    );
    out
}

/// The interpreter's input: φ followed by the chart parameters.
pub fn vars(phi: &[f64], chart: &[f64]) -> Vec<f64> {
    phi.iter().chain(chart).copied().collect()
}
