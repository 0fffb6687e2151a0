//! The block elimination of Φ_d* (`Factorisation::Block`, the default) against the dense
//! LU on every shipped model, at random states: it is taken (no model needs the dense
//! fallback), and its solves equal the dense LU's within the bound that backward
//! stability gives.

mod common;

use common::Rng;
use graspc::runtime::{
    Chart, Factorisation, GraspModel, InnerOptions, Lu, TangentOptions, solve_equilibrium,
    tangent_with,
};
use nalgebra::{Const, DMatrix, SMatrix, SVector};

fn norm1(m: &DMatrix<f64>) -> f64 {
    (0..m.ncols())
        .map(|j| m.column(j).iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// A random state around the model's start: every φ_d entry moved by up to 0.1 of its
/// scale (forces, torques and synergy forces by up to 5: a loaded grasp), k_q inside its
/// bounds, σ within ±0.5, w of a few N (N·mm).
fn random_state<const ND: usize, const NI: usize, const NU: usize>(
    m: &impl GraspModel<D = Const<ND>, I = Const<NI>, U = Const<NU>>,
    rng: &mut Rng,
) -> (SVector<f64, ND>, SVector<f64, NI>) {
    let d = m.dims();
    let [_, f, _, q, _] = d.d_offsets();
    let mut pd = SVector::<f64, ND>::zeros();
    m.initial_phi_d(&mut pd);
    let vs = m.variable_scale();
    for k in 0..ND {
        let a = if (f..q).contains(&k) || k >= q + d.n_q {
            5.0
        } else {
            0.1
        };
        pd[k] += rng.sym(a) * vs[k];
    }
    let mut pi = SVector::<f64, NI>::zeros();
    let [w, kq, s] = d.i_offsets();
    for k in 0..d.n_u {
        pi[w + k] = rng.sym(5.0) * m.residual_scale()[k];
    }
    for k in 0..d.n_q {
        pi[kq + k] = rng.range(m.kq_min()[k], m.kq_max()[k]);
    }
    for k in 0..d.n_s {
        pi[s + k] = rng.sym(0.5);
    }
    (pd, pi)
}

/// Both solutions solve (A + δA) x̂ = b with ‖δA‖₁ ≤ η ‖A‖₁, η = γ_3n · g (g the
/// factorisation's growth ‖|L||U|‖₁/‖A‖₁, Higham Thm. 9.4), so each is within
/// κη / (1 − κη) of x (relative, 1-norm; Higham Thm. 7.2) and they differ by at most
/// the sum. κ = ‖A‖₁ ‖A⁻¹‖₁ from the inverse (its own error is of relative order κε,
/// negligible in a bound of that order).
fn check<M, const ND: usize, const NI: usize, const NU: usize>(m: &M, seed: u64)
where
    M: GraspModel<D = Const<ND>, I = Const<NI>, U = Const<NU>>,
{
    let dims = m.dims();
    let mut rng = Rng::new(seed);
    let chart = Chart::initial(m);
    let n = ND as f64;
    let g3 = 3.0 * n * f64::EPSILON / (1.0 - 3.0 * n * f64::EPSILON);
    for case in 0..20 {
        let (pd, pi) = random_state::<ND, NI, NU>(m, &mut rng);
        let mut a = SMatrix::<f64, ND, ND>::zeros();
        let mut b = SMatrix::<f64, ND, NI>::zeros();
        m.jacobians(&chart, &pd, &pi, &mut a, &mut b);
        // the solvers' scaling, W_e^{1/2} Φ_d* S_v, and the right-hand sides W_e^{1/2} Φ_i*
        let (rs, vs) = (m.residual_scale(), m.variable_scale());
        for c in 0..ND {
            for r in 0..ND {
                a[(r, c)] *= vs[c] / rs[r];
            }
        }
        for c in 0..NI {
            for r in 0..ND {
                b[(r, c)] /= rs[r];
            }
        }
        let block = Lu::phi_d(a, &dims, Factorisation::Block);
        let dense = Lu::phi_d(a, &dims, Factorisation::Dense);
        assert_eq!(
            block.factorisation(),
            Factorisation::Block,
            "{}: case {case} fell back to the dense LU",
            m.name()
        );
        let ad = DMatrix::from_column_slice(ND, ND, a.as_slice());
        let inv = ad.clone().try_inverse().expect("regular Φ_d*");
        let kappa = norm1(&ad) * norm1(&inv);
        let bound = |g: f64| {
            let e = kappa * g3 * g;
            assert!(e < 0.5, "{}: case {case}: κη = {e} too large", m.name());
            e / (1.0 - e)
        };
        let tol = bound(block.growth()) + bound(dense.growth());
        for c in 0..NI {
            let mut xb = b.column(c).clone_owned();
            let mut xd = xb;
            block.solve_in_place(xb.as_mut_slice());
            dense.solve_in_place(xd.as_mut_slice());
            let scale: f64 = xd.iter().map(|x| x.abs()).sum();
            let diff: f64 = (xb - xd).iter().map(|x| x.abs()).sum();
            assert!(
                diff <= tol * scale,
                "{}: case {case}, column {c}: {diff:e} > {tol:e} × {scale:e}",
                m.name()
            );
        }
        // the condition estimates agree: each estimate of ‖A⁻¹‖₁ is ‖A⁻¹x‖₁ for some
        // ‖x‖₁ = 1, a lower bound (so rcond is never below the truth), and within the
        // factor 10 that Higham (1988) reports it practically never exceeds
        for lu in [&block, &dense] {
            let mut z = [0.0; ND];
            let r = lu.rcond(&mut z);
            let exact = 1.0 / kappa;
            assert!(
                r >= exact * (1.0 - 1e-9) && r <= 10.0 * exact,
                "{}: case {case}: rcond {r:e} vs {exact:e}",
                m.name()
            );
        }
    }
    // at the solved equilibrium the tangent takes the block elimination by default
    let (mut pd, pi) = random_state::<ND, NI, NU>(m, &mut rng);
    m.initial_phi_d(&mut pd);
    let mut pi0 = pi;
    pi0.as_mut_slice()[..dims.n_u].fill(0.0);
    // a closing synergy: with σ < 0 the fingers open, and a grasp held by unilateral
    // contacts only (dlr_hit_ii) lets the ball go, where Φ_d* is singular, as it must be
    let [_, _, s0] = dims.i_offsets();
    for k in 0..dims.n_s {
        pi0[s0 + k] = pi0[s0 + k].abs();
    }
    let mut c = chart;
    {
        let mut p = graspc::runtime::Point::new(c, pd, pi0);
        let rep = solve_equilibrium(m, &mut p, &InnerOptions::default());
        c = p.chart;
        pd = p.phi_d;
        rep
    }
    .expect("solve");
    let t = tangent_with(
        m,
        &graspc::runtime::Point::new(c, pd, pi0),
        &TangentOptions::default(),
    )
    .expect("tangent");
    assert_eq!(t.factorisation, Factorisation::Block, "{}", m.name());
}

#[test]
fn block_elimination_equals_dense_lu_on_every_shipped_model() {
    // the large model's fixed-size matrices need more than a test thread's default stack
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| {
            check(&graspc::compiled::Rrr2d, 1);
            check(&graspc::compiled::Rrr2dPalm, 2);
            check(&graspc::compiled::Pinch3d, 3);
            check(&graspc::compiled::DlrHitIi, 4);
        })
        .expect("thread")
        .join()
        .expect("the checks ran");
}
