//! Sec. VI-D on the DLR/HIT Hand II model (`models/dlr_hit_ii`): the start is an
//! unloaded equilibrium and C_g agrees with finite differences of re-solved equilibria
//! (that the round trip δk_q = +100, δσ = +0.6 is recovered is tested beside the round
//! trip, in the binary's `cli::example` tests).

mod common;

use graspc::compiled::DlrHitIi;
use graspc::runtime::{Chart, GraspModel, InnerOptions, solve_equilibrium};
use nalgebra::SVector;

type Pd = SVector<f64, { graspc::compiled::dlr_hit_ii::N_D }>;
type Pi = SVector<f64, { graspc::compiled::dlr_hit_ii::N_I }>;

#[test]
fn start_is_an_unloaded_equilibrium() {
    let m = DlrHitIi;
    let d = m.dims();
    assert_eq!(
        (d.n_u, d.n_q, d.n_s),
        (6, 15, 1),
        "15 actuated joints (distal joints are mimics), one synergy"
    );
    let mut pd = Pd::zeros();
    m.initial_phi_d(pd.as_mut_slice());
    let mut pi = Pi::zeros();
    let [_, k0, s0] = d.i_offsets();
    pi.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    let mut r = vec![0.0; d.n_d()];
    let mut chart = Chart::initial(&m);
    m.residual(chart.as_slice(), pd.as_slice(), pi.as_slice(), &mut r);
    for (i, (x, s)) in r.iter().zip(m.residual_scale()).enumerate() {
        assert!((x / s).abs() <= 1e-9, "row {i}: E = {x}");
    }
    let rep =
        solve_equilibrium(&m, &mut chart, &mut pd, &pi, &InnerOptions::default()).expect("solve");
    assert!(rep.converged());
    let [_, f0, t0, ..] = d.d_offsets();
    assert!(
        pd.as_slice()[f0..t0].iter().all(|f| f.abs() <= 1e-6),
        "contact forces at the start"
    );
}

fn check_fd(sigma: f64, dkq: f64) {
    let m = DlrHitIi;
    let d = m.dims();
    let mut pd = Pd::zeros();
    m.initial_phi_d(pd.as_mut_slice());
    let mut pi = Pi::zeros();
    let [_, k0, s0] = d.i_offsets();
    for k in 0..d.n_q {
        pi[k0 + k] = m.kq0()[k] + dkq;
    }
    let mut chart = Chart::initial(&m);
    for step in 1..=6 {
        pi[s0] = sigma * f64::from(step) / 6.0;
        assert!(
            solve_equilibrium(&m, &mut chart, &mut pd, &pi, &InnerOptions::default())
                .expect("solve")
                .converged()
        );
    }
    let t = graspc::runtime::tangent(&m, &chart, &pd, &pi).expect("tangent");
    let c = graspc::runtime::compliance(&m, &t);
    let scale = c.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    for j in 0..d.n_u {
        // 1e-4 N or 1e-4·L N·mm, as in tests/compliance.rs
        let h = 1e-4 * m.residual_scale()[j];
        let (mut p, mut q) = (pi, pi);
        p[j] += h;
        q[j] -= h;
        let (mut up, mut um) = (pd, pd);
        let (mut cp, mut cm) = (chart, chart);
        assert!(
            solve_equilibrium(&m, &mut cp, &mut up, &p, &InnerOptions::default())
                .expect("solve")
                .converged()
        );
        assert!(
            solve_equilibrium(&m, &mut cm, &mut um, &q, &InnerOptions::default())
                .expect("solve")
                .converged()
        );
        // rotations as rotation vectors about {A}'s axes (the solver re-centres its chart)
        let du = common::pose_difference(&up.as_slice()[..6], &cp, &um.as_slice()[..6], &cm);
        for i in 0..d.n_u {
            let fd = du[i] / (2.0 * h);
            let e = (c[(i, j)] - fd).abs() / c[(i, j)].abs().max(1e-3 * scale);
            assert!(
                e <= 1e-4,
                "σ = {sigma}: C_g[{i}][{j}] = {} vs re-solved {fd} (rel {e:.2e})",
                c[(i, j)]
            );
        }
    }
}

#[test]
fn compliance_matches_resolved_equilibria_at_start_and_loaded() {
    check_fd(0.0, 0.0);
    check_fd(0.6, 100.0);
}
