//! Sec. VI-D on the DLR/HIT Hand II model (`models/dlr_hit_ii`, a ball pressed into the
//! palm by three fingertip pads): the start is an unloaded equilibrium and C_g agrees with
//! finite differences of re-solved equilibria; at the start and the loaded state the grasp
//! is physical (every contact pushing inside μ = 0.5, no link inside the ball, every joint
//! inside its limits). That the round trip δk_q = +100, δσ = +0.6 is recovered, with the
//! contact constraints on, is tested beside the round trip, in the binary's `cli::example`
//! tests.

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
        (6, 9, 1),
        "9 actuated joints (index, middle, ring; distal joints are mimics), one synergy"
    );
    let mut pd = Pd::zeros();
    m.initial_phi_d(&mut pd);
    let mut pi = Pi::zeros();
    let [_, k0, s0] = d.i_offsets();
    pi.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    let mut r = Pd::zeros();
    let chart = Chart::initial(&m);
    m.residual(&chart, &pd, &pi, &mut r);
    for (i, (x, s)) in r.iter().zip(m.residual_scale()).enumerate() {
        assert!((x / s).abs() <= 1e-9, "row {i}: E = {x}");
    }
    let mut p = graspc::runtime::Point::new(chart, pd, pi);
    let rep = solve_equilibrium(&m, &mut p, &InnerOptions::default()).expect("solve");
    let pd = p.phi_d;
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
    m.initial_phi_d(&mut pd);
    let mut pi = Pi::zeros();
    let [_, k0, s0] = d.i_offsets();
    for k in 0..d.n_q {
        pi[k0 + k] = m.kq0()[k] + dkq;
    }
    let mut chart = Chart::initial(&m);
    for step in 1..=6 {
        pi[s0] = sigma * f64::from(step) / 6.0;
        assert!(
            {
                let mut p = graspc::runtime::Point::new(chart, pd, pi);
                let rep = solve_equilibrium(&m, &mut p, &InnerOptions::default());
                chart = p.chart;
                pd = p.phi_d;
                rep
            }
            .expect("solve")
            .converged()
        );
    }
    let t =
        graspc::runtime::tangent(&m, &graspc::runtime::Point::new(chart, pd, pi)).expect("tangent");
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
            {
                let mut p = graspc::runtime::Point::new(cp, up, p);
                let rep = solve_equilibrium(&m, &mut p, &InnerOptions::default());
                cp = p.chart;
                up = p.phi_d;
                rep
            }
            .expect("solve")
            .converged()
        );
        assert!(
            {
                let mut p = graspc::runtime::Point::new(cm, um, q);
                let rep = solve_equilibrium(&m, &mut p, &InnerOptions::default());
                cm = p.chart;
                um = p.phi_d;
                rep
            }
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
fn compliance_matches_resolved_equilibria_near_start_and_loaded() {
    // the start itself is the switching point of the four unilateral contacts (closed at
    // zero force), where C_g holds on one side only ("C_g one-sided"), so central
    // differences are taken just off it, with every contact pushing (σ = 0.05)
    check_fd(0.05, 0.0);
    check_fd(0.6, 100.0);
}

/// Distance from the ball's surface to the palm plane and to every phalanx of the model's
/// fingers (proximal, middle, distal: joint to joint, the distal to its tip 25 mm along
/// x of `<f>_l4`) at the solved state for `inputs`, mm. The links are lines and the palm
/// is the y–z plane of {A} (models/dlr_hit_ii/NOTES.md, "Physical validity").
fn surface_gaps(inputs: &graspc::api::Inputs) -> (graspc::api::SolveOutput, Vec<(String, f64)>) {
    let out = graspc::api::compliance(&DlrHitIi, graspc::api::Evaluation::Compiled, inputs)
        .expect("solve");
    let m = graspc::fk::load_model("dlr_hit_ii").expect("model");
    let (u, chart) = graspc::fk::state_pose(&m, &out.state);
    let fk = graspc::fk::forward(&m, &out.state.q, &u, &chart);
    let c = fk.object.position;
    let r = 44.0;
    let mut gaps = vec![("palm".to_string(), c[0] - r)];
    for f in ["index", "middle", "ring"] {
        let p = |l: &str| fk.links[&format!("{f}_{l}")].position;
        let l4 = &fk.links[&format!("{f}_l4")];
        let tip: Vec<f64> = (0..3)
            .map(|i| l4.position[i] + 25.0 * l4.rotation[i][0])
            .collect();
        for (name, pa, pb) in [
            ("l2", p("l2").to_vec(), p("l3").to_vec()),
            ("l3", p("l3").to_vec(), p("l4").to_vec()),
            ("l4", p("l4").to_vec(), tip),
        ] {
            let ab: Vec<f64> = (0..3).map(|i| pb[i] - pa[i]).collect();
            let ac: Vec<f64> = (0..3).map(|i| c[i] - pa[i]).collect();
            let t = (ab.iter().zip(&ac).map(|(x, y)| x * y).sum::<f64>()
                / ab.iter().map(|x| x * x).sum::<f64>())
            .clamp(0.0, 1.0);
            let d = (0..3)
                .map(|i| (ac[i] - t * ab[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            gaps.push((format!("{f}_{name}"), d - r));
        }
    }
    (out, gaps)
}

/// The redone Sec. VI-D grasp is physical at the start and at the loaded state (k_q + 100,
/// σ + 0.6): every contact pushes inside μ = 0.5 and the equilibrium is stable (`valid`),
/// no phalanx and not the palm is inside the ball by more than the contact springs'
/// compression (the largest normal force over k_c = 30 N/mm: a contact point sits that far
/// inside the surface, the model of the pads' deformation), plus R(1 − cos θ) for a ball
/// turned by θ (a contact is a point bonded to the ball: the ball rolls about it, and its
/// surface overlaps the palm or a phalanx by up to that much more), plus the placement's
/// accuracy (3e-4 mm, model.toml's bound on the start's surface distances); and every joint is inside the
/// URDF's limits (abduction ±15°, proximal 0–85°, middle 0–65°).
#[test]
fn the_grasp_is_physical_at_the_start_and_the_loaded_state() {
    let start = graspc::api::Inputs::default();
    let loaded = graspc::api::Inputs {
        kq: Some(vec![250.0]),
        sigma: Some(vec![0.6]),
        w: None,
    };
    let m = graspc::fk::load_model("dlr_hit_ii").expect("model");
    for (name, inputs) in [("start", &start), ("loaded", &loaded)] {
        let (out, gaps) = surface_gaps(inputs);
        assert!(out.stop.converged(), "{name}: {}", out.stop);
        assert!(out.physics.valid, "{name}: {:?}", out.physics.warnings);
        let f_max = out
            .physics
            .contacts
            .iter()
            .fold(0.0_f64, |a, c| a.max(c.normal_force));
        let rot = out.state.rotation.clone().expect("spatial state");
        let cos_theta = ((rot[0][0] + rot[1][1] + rot[2][2] - 1.0) / 2.0).clamp(-1.0, 1.0);
        let bound = f_max / 30.0 + 44.0 * (1.0 - cos_theta) + 3e-4;
        for (s, g) in &gaps {
            assert!(*g >= -bound, "{name}: {s} gap {g} mm (bound {bound} mm)");
        }
        for (k, j) in m.joints.iter().enumerate() {
            let q = m.q0[k] + out.state.q[k];
            let hi = if j.ends_with("_j1") {
                15.0
            } else if j.ends_with("_j2") {
                85.0
            } else {
                65.0
            };
            let lo = if j.ends_with("_j1") { -15.0 } else { 0.0 };
            assert!(
                (lo..=hi).contains(&q.to_degrees()),
                "{name}: {j} at {} deg",
                q.to_degrees()
            );
        }
    }
}
