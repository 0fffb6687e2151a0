//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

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
        phi[sz.u(i)] += if m.kind.u_is_angle(i) {
            rng.sym(0.2)
        } else {
            rng.sym(0.1 * l)
        };
        phi[sz.w(i)] = if m.kind.u_is_angle(i) {
            rng.sym(5.0 * l)
        } else {
            rng.sym(5.0)
        };
    }
    for i in 0..sz.n_c {
        phi[sz.f(i)] = rng.sym(5.0) * sys.variable_scale[sz.f(i)];
    }
    for k in 0..sz.n_q {
        phi[sz.tau(k)] = rng.sym(300.0);
        phi[sz.q(k)] = rng.sym(0.3);
        phi[sz.kq(k)] = rng.range(m.kq_min[k], m.kq_max[k]);
    }
    for s in 0..sz.n_s {
        phi[sz.eta(s)] = rng.sym(300.0);
        phi[sz.sigma(s)] = rng.sym(0.5);
    }
    phi
}
