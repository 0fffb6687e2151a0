//! Sec. VI-D on the DLR/HIT Hand II model (`models/dlr_hit_ii`): the start is an
//! unloaded equilibrium and C_g agrees with finite differences of re-solved equilibria;
//! the ball is clear of the palm and of every inner phalanx at the start and the loaded
//! state (why unilateral contacts there would not change this placement: NOTES.md). That
//! the round trip δk_q = +100, δσ = +0.6 is recovered is tested beside the round trip, in
//! the binary's `cli::example` tests.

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

/// Distance from the ball's surface to the palm plane and to every proximal and middle
/// phalanx at the solved state for `inputs`, mm: the surfaces a unilateral palm or phalanx
/// contact would use (models/dlr_hit_ii/NOTES.md, "Physical validity": the links are
/// lines, the palm is the y–z plane of {A}, normal +x).
fn surface_gaps(inputs: &graspc::api::Inputs) -> (graspc::api::SolveOutput, Vec<(String, f64)>) {
    let out = graspc::api::compliance(&DlrHitIi, graspc::api::Evaluation::Compiled, inputs)
        .expect("solve");
    let m = graspc::fk::load_model("dlr_hit_ii").expect("model");
    let (u, chart) = graspc::fk::state_pose(&m, &out.state);
    let fk = graspc::fk::forward(&m, &out.state.q, &u, &chart);
    let c = fk.object.position;
    let r = 35.0;
    let mut gaps = vec![("palm".to_string(), c[0] - r)];
    for f in ["thumb", "index", "middle", "ring", "little"] {
        for (a, b) in [("l2", "l3"), ("l3", "l4")] {
            let pa = fk.links[&format!("{f}_{a}")].position;
            let pb = fk.links[&format!("{f}_{b}")].position;
            let ab: Vec<f64> = (0..3).map(|i| pb[i] - pa[i]).collect();
            let ac: Vec<f64> = (0..3).map(|i| c[i] - pa[i]).collect();
            let t = (ab.iter().zip(&ac).map(|(x, y)| x * y).sum::<f64>()
                / ab.iter().map(|x| x * x).sum::<f64>())
            .clamp(0.0, 1.0);
            let d = (0..3)
                .map(|i| (ac[i] - t * ab[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            gaps.push((format!("{f}_{a}"), d - r));
        }
    }
    (out, gaps)
}

/// Why unilateral palm or phalanx contacts cannot make this placement's loaded state
/// physical: at the start and at the loaded state (k_q + 100, σ + 0.6) the ball is clear of
/// the palm and of every inner phalanx, so such a contact would be open at both and carry
/// nothing; the loaded state stays invalid (NOTES.md). A re-placement that changes this
/// must update NOTES.md and this test.
#[test]
fn no_palm_or_phalanx_surface_reaches_the_ball() {
    let start = graspc::api::Inputs::default();
    let loaded = graspc::api::Inputs {
        kq: Some(vec![250.0]),
        sigma: Some(vec![0.6]),
        w: None,
    };
    for (name, inputs, valid) in [("start", &start, true), ("loaded", &loaded, false)] {
        let (out, gaps) = surface_gaps(inputs);
        assert!(out.stop.converged(), "{name}: {}", out.stop);
        assert_eq!(
            out.physics.valid, valid,
            "{name}: {:?}",
            out.physics.warnings
        );
        for (s, g) in &gaps {
            // open means a positive gap; the positions are exact to the solve's accuracy
            // (far below a µm), so any positive value is open
            assert!(*g > 0.0, "{name}: {s} gap {g} mm");
        }
    }
}
