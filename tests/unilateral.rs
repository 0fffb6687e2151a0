//! Unilateral contacts (docs/design.md, "Unilateral contacts"): the planar model
//! `models/rrr2d_palm` is the paper's 2-RRR gripper holding its ball 0.5 mm above a
//! unilateral palm pad. Pushing the ball down (w_y < 0) closes the pad once the ball has
//! come down 0.5 mm, and taking the load off opens it again. The tests follow that
//! loading path: the switching point (bracketed, and predicted independently from the
//! bilateral `rrr2d`, which is the same grasp without the pad), the reported state on
//! each side, C_g on each side against re-solved central differences, the generated code
//! against the interpreter on both branches, and the load errors.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{Rng, model_dir, random_phi, vars};
use graspc::runtime::chart::MAX_UNILATERAL;
use graspc::runtime::{
    Chart, GraspModel, InnerOptions, InnerStop, ModelAllocator, UnilateralState, compliance,
    solve_equilibrium, tangent, unilateral_states,
};
use nalgebra::{DefaultAllocator, OMatrix, OVector, U1};

/// φ_d and φ_i of the compiled rrr2d_palm.
type PdPalm = nalgebra::SVector<f64, { graspc::compiled::rrr2d_palm::N_D }>;
type PiPalm = nalgebra::SVector<f64, { graspc::compiled::rrr2d_palm::N_I }>;

/// A solved state: φ_d, φ_i, the chart (with the active set found), C_g row-major.
struct Solved {
    phi_d: Vec<f64>,
    phi_i: Vec<f64>,
    chart: Chart,
    c: Vec<f64>,
    stop: InnerStop,
}

/// φ_i of the model's start with w = (0, w_y, 0).
fn phi_i_at<M: GraspModel>(m: &M, w_y: f64) -> Vec<f64> {
    let d = m.dims();
    let mut pi = vec![0.0; d.n_i()];
    let [_, k, s] = d.i_offsets();
    pi[k..s].copy_from_slice(m.kq0());
    pi[1] = w_y;
    pi
}

/// Solves the equilibrium at `phi_i` from `start` (φ_d and chart), or from the model's
/// start, and computes C_g on the branch found.
fn solve<M: GraspModel>(m: &M, phi_i: &[f64], start: Option<(&[f64], Chart)>) -> Solved
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let mut pd = OVector::<f64, M::D>::zeros_generic(m.dim_d(), U1);
    let mut chart = Chart::initial(m);
    match start {
        Some((s, c)) => {
            pd.as_mut_slice().copy_from_slice(s);
            chart = c;
        }
        None => m.initial_phi_d(&mut pd),
    }
    let pi = OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), U1, phi_i);
    let mut p = graspc::runtime::Point::new(chart, pd.clone(), pi.clone());
    let rep = solve_equilibrium(m, &mut p, &InnerOptions::default()).expect("the solve runs");
    (chart, pd) = (p.chart, p.phi_d);
    let n = m.dims().n_u;
    let c = if rep.converged() {
        let cg = compliance(
            m,
            &tangent(
                m,
                &graspc::runtime::Point::new(chart, pd.clone(), pi.clone()),
            )
            .expect("regular Φ_d*"),
        );
        (0..n * n).map(|k| cg[(k / n, k % n)]).collect()
    } else {
        Vec::new()
    };
    Solved {
        phi_d: pd.as_slice().to_vec(),
        phi_i: phi_i.to_vec(),
        chart,
        c,
        stop: rep.stop,
    }
}

/// The palm pad's state at a solved state (the model's only unilateral contact).
fn palm<M: GraspModel>(m: &M, s: &Solved) -> UnilateralState
where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let mut out = [UnilateralState::default(); 1];
    let point = graspc::runtime::ModelPoint::<M>::from_slices(m, s.chart, &s.phi_d, &s.phi_i)
        .expect("the model's sizes");
    let n = unilateral_states(m, &point, &mut out).expect("states");
    assert_eq!(n, 1);
    out[0]
}

fn compiled() -> graspc::compiled::Rrr2dPalm {
    graspc::compiled::Rrr2dPalm
}

fn interpreted() -> graspc::InterpretedModel {
    graspc::InterpretedModel::load(&model_dir("rrr2d_palm")).expect("rrr2d_palm loads")
}

/// The pad's penetration computed by hand from the ball's pose u = (x, y, θ): {H} is the
/// pad point (0, 24.5) on the palm, {O} the point (0, −25.5) of the ball frame (where {H}
/// is at the start), n = +y of {O}, g = 0.5 mm: δ = nᵀ R(θ)ᵀ (p_h − p_o) − g.
fn penetration_by_hand(u: &[f64]) -> f64 {
    let (s, c) = u[2].sin_cos();
    let p_o = [u[0] + 25.5 * s, u[1] - 25.5 * c];
    let d = [0.0 - p_o[0], 24.5 - p_o[1]];
    -s * d[0] + c * d[1] - 0.5
}

/// The load w_y* at which the pad touches, predicted without the pad: the bilateral
/// `rrr2d` is the same grasp with the pad absent (open), so the pad touches where the
/// hand-computed penetration of its ball pose reaches 0 (bisection on w_y; δ decreases
/// with w_y).
fn switch_predicted_without_the_pad() -> f64 {
    let m = graspc::compiled::Rrr2d;
    let delta = |w: f64| {
        let s = solve(&m, &phi_i_at(&m, w), None);
        assert_eq!(s.stop, InnerStop::Converged);
        penetration_by_hand(&s.phi_d[..3])
    };
    let (mut lo, mut hi) = (-0.2, 0.0);
    assert!(delta(lo) > 0.0 && delta(hi) < 0.0);
    while hi - lo > 1e-12 {
        let mid = 0.5 * (lo + hi);
        if delta(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

#[test]
fn the_pad_closes_and_opens_at_the_predicted_load_and_reports_it() {
    let m = compiled();
    let w_star = switch_predicted_without_the_pad();
    // C_yy ≈ 6.3 mm/N and g = 0.5 mm: the pad touches near −0.08 N
    assert!((-0.1..-0.06).contains(&w_star), "w* = {w_star}");

    // bracket the switch with the active-set solve from the model's start
    let state = |w: f64| {
        let s = solve(&m, &phi_i_at(&m, w), None);
        assert_eq!(s.stop, InnerStop::Converged, "w_y = {w}");
        let p = palm(&m, &s);
        (s, p)
    };
    let (mut open, mut closed) = (0.0, -0.2);
    assert!(!state(open).1.closed && state(closed).1.closed);
    while open - closed > 1e-10 {
        let mid = 0.5 * (open + closed);
        if state(mid).1.closed {
            closed = mid;
        } else {
            open = mid;
        }
    }
    // The switch decision has a slack of 1e-9 N on k_n δ (k_n = 10 N/mm), i.e. 1e-10 mm
    // of ball travel, which is 1.6e-11 N of w_y at C_yy ≈ 6.3 mm/N; the inner tolerance
    // (1e-11 N on the force rows) moves the ball by ≈ 6e-11 mm, 1e-11 N of w_y. So the
    // bracket and the prediction agree to well within 1e-9 N.
    assert!(
        (open - w_star).abs() < 1e-9 && (closed - w_star).abs() < 1e-9,
        "bracket [{closed}, {open}] vs predicted {w_star}"
    );

    // on each side of the switch: the reported state, and near_switch within 1e-6 N
    let (s_open, p_open) = state(open);
    let (s_closed, p_closed) = state(closed);
    assert!(!p_open.closed && p_closed.closed);
    assert!(p_open.near_switch && p_closed.near_switch);
    assert!(p_open.penetration <= 0.0 && p_open.penetration > -1e-9);
    assert!(p_closed.normal_force >= 0.0 && p_closed.normal_force < 1e-8);
    // both branches meet at the switch: the same pose to the bracket's width × C_yy
    for k in 0..3 {
        assert!((s_open.phi_d[k] - s_closed.phi_d[k]).abs() < 1e-8);
    }
    // far from it (0.03 N ≫ 1e-6 N / (k_n C_yy)): not near the switch
    for w in [w_star + 0.03, w_star - 0.03] {
        assert!(!state(w).1.near_switch, "w_y = {w}");
    }
    // the open side's penetration is the hand-computed one
    let (s, p) = state(w_star + 0.03);
    assert!((p.penetration - penetration_by_hand(&s.phi_d[..3])).abs() < 1e-12);
    // open: f = 0 to the inner tolerance (1e-11 N on the force rows)
    assert!(p.penetration < 0.0 && p.normal_force.abs() < 1e-11);
    // the closed side pushes: the pad carries the load the fingers do not
    let (_, p) = state(w_star - 0.1);
    // beyond the switch the pad (10 N/mm) and the fingers (1 / C_yy ≈ 0.16 N/mm) share
    // the extra 0.1 N in proportion to their stiffness: the pad ≈ 0.098 N (within 2 %:
    // C_yy = 6.31 mm/N to three digits, and it changes by 0.3 % along the path)
    assert!(p.closed && p.penetration > 0.0);
    assert!((p.normal_force - 0.1 * 10.0 / (10.0 + 1.0 / 6.31)).abs() < 2e-3);
}

#[test]
fn along_a_loading_and_unloading_path_the_pad_closes_then_opens_again() {
    let m = compiled();
    let w_star = switch_predicted_without_the_pad();
    // continuation: each solve starts from the previous state and its active set
    let mut path: Vec<f64> = (0..=16).map(|k| -0.0125 * k as f64).collect();
    path.extend((0..16).rev().map(|k| -0.0125 * k as f64));
    let mut prev: Option<Solved> = None;
    let mut switches = 0;
    for &w in &path {
        let s = solve(
            &m,
            &phi_i_at(&m, w),
            prev.as_ref().map(|p| (p.phi_d.as_slice(), p.chart)),
        );
        assert_eq!(s.stop, InnerStop::Converged, "w_y = {w}");
        let closed = palm(&m, &s).closed;
        // no step lands within 1e-3 N of the switch, so the expected state is clear
        assert!((w - w_star).abs() > 1e-3, "w_y = {w}, w* = {w_star}");
        assert_eq!(closed, w < w_star, "w_y = {w}");
        if let Some(p) = &prev
            && p.chart.is_closed(0) != closed
        {
            switches += 1;
        }
        prev = Some(s);
    }
    assert_eq!(switches, 2, "closes once and opens once");
}

/// C_g on each side of the switch against re-solved central differences: δu / (2h) for
/// w ± h e_k, each solved by the active-set solve from the model's start.
///
/// Tolerance 1e-4 of the column's largest entry: the truncation error of the central difference is
/// h² |u'''| / 6; u(w) is smooth on each side within the distance W = 0.04 N to the
/// switch (the geometric nonlinearity changes C_g by 0.3 % over 0.05 N), so with
/// h = 1e-4 N it is below (h / W)² / 6 ≈ 1e-6 relative. The rounding error is the inner
/// tolerance (1e-11 N on the force rows) times C_g over the difference 2 h C_g: ≈ 5e-8
/// relative. 1e-4 is the bound the issue sets and is far above both.
#[test]
fn compliance_on_each_side_matches_re_solved_central_differences() {
    let m = compiled();
    let w_star = switch_predicted_without_the_pad();
    let h = 1e-4;
    let mut cyy = Vec::new();
    for (w, want_closed) in [(w_star + 0.04, false), (w_star - 0.04, true)] {
        let pi0 = phi_i_at(&m, w);
        let s = solve(&m, &pi0, None);
        assert_eq!(palm(&m, &s).closed, want_closed);
        for k in 0..3 {
            // the column's largest entry: ∂u/∂w_k
            let scale = (0..3).fold(0.0_f64, |a, i| a.max(s.c[3 * i + k].abs()));
            let at = |d: f64| {
                let mut pi = pi0.clone();
                pi[k] += d;
                let r = solve(&m, &pi, None);
                assert_eq!(r.stop, InnerStop::Converged);
                assert_eq!(
                    r.chart.is_closed(0),
                    want_closed,
                    "the step stays on its side"
                );
                r.phi_d
            };
            let (p, q) = (at(h), at(-h));
            for i in 0..3 {
                let fd = (p[i] - q[i]) / (2.0 * h);
                let c = s.c[3 * i + k];
                assert!(
                    (fd - c).abs() <= 1e-4 * scale,
                    "w_y = {w}, C[{i}][{k}] = {c} vs central difference {fd}"
                );
            }
        }
        cyy.push(s.c[4]);
    }
    // the branches differ: the closed pad takes most of the vertical compliance away
    assert!(
        cyy[0] > 6.0 && cyy[1] < 0.2,
        "C_yy open {} closed {}",
        cyy[0],
        cyy[1]
    );
}

#[test]
fn compiled_and_interpreted_agree_on_both_branches() {
    let (mc, mi) = (compiled(), interpreted());
    assert_eq!(mc.n_unilateral(), 1);
    assert_eq!(mi.n_unilateral(), 1);
    assert_eq!(mc.chart_len(), mi.chart_len());
    assert_eq!(mc.unilateral(2), mi.unilateral(2));
    assert!(mc.unilateral(0).is_none() && mi.unilateral(1).is_none());
    let sys = mi.interpreted().system.clone();
    let it = graspc::codegen::Interpreted::new(sys.clone());
    let mut rng = Rng::new(11);
    let mut work = Vec::new();
    let n_d = sys.sizes.n_d();
    for trial in 0..40 {
        let phi = random_phi(&sys, &mut rng);
        let mut chart = Chart::initial(&mc);
        chart.set_closed(0, trial % 2 == 1);
        let (pd_c, pi_c) = (
            PdPalm::from_column_slice(&phi[..n_d]),
            PiPalm::from_column_slice(&phi[n_d..]),
        );
        let (pd_i, pi_i) = (
            nalgebra::DVector::from_column_slice(&phi[..n_d]),
            nalgebra::DVector::from_column_slice(&phi[n_d..]),
        );
        let (mut a, mut b) = ([0.0; MAX_UNILATERAL], [0.0; MAX_UNILATERAL]);
        mc.penetrations(&chart, &pd_c, &pi_c, &mut a);
        mi.penetrations(&chart, &pd_i, &pi_i, &mut b);
        let mut c = vec![0.0];
        it.penetration(&vars(&phi, chart.as_slice()), &mut work, &mut c);
        // the same graph evaluated in two orders: 1e-12 relative (floor 1 mm)
        assert!((a[0] - b[0]).abs() <= 1e-12 * a[0].abs().max(1.0));
        assert_eq!(b[0], c[0]);
        // and the residual's unilateral rows on both branches
        let mut ra = PdPalm::zeros();
        let mut rb = nalgebra::DVector::zeros(n_d);
        mc.residual(&chart, &pd_c, &pi_c, &mut ra);
        mi.residual(&chart, &pd_i, &pi_i, &mut rb);
        for r in 0..n_d {
            assert!(
                (ra[r] - rb[r]).abs() <= 1e-12 * ra[r].abs().max(1.0),
                "row {r}"
            );
        }
    }
    // the same states along the switch
    for w in [0.0, -0.05, -0.1, -0.3] {
        let (a, b) = (
            solve(&mc, &phi_i_at(&mc, w), None),
            solve(&mi, &phi_i_at(&mi, w), None),
        );
        assert_eq!(a.chart.is_closed(0), b.chart.is_closed(0));
        for (x, y) in a.c.iter().zip(&b.c) {
            assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0), "C_g {x} vs {y}");
        }
    }
}

/// With the pad open, row 3 of E is f − 0 for its components (no spring): changing the
/// pad's strain does not change E; closed, it is f − K_c (p_oh − g n̂).
#[test]
fn the_active_set_switches_the_spring_in_e() {
    let m = compiled();
    let d = m.dims();
    let mut pd = PdPalm::zeros();
    m.initial_phi_d(&mut pd);
    pd[1] -= 1.0; // the ball 1 mm down: 0.5 mm into the pad
    let pi = PiPalm::from_column_slice(&phi_i_at(&m, 0.0));
    let row = d.row_offsets()[2] + 4 + 1; // f − K p, the pad's y component
    for (a, want) in [(0.0, 0.0), (1.0, -10.0 * 0.5)] {
        let mut r = PdPalm::zeros();
        let mut chart = Chart::initial(&m);
        chart.set_closed(0, a == 1.0);
        m.residual(&chart, &pd, &pi, &mut r);
        assert!((r[row] - want).abs() < 1e-12, "a = {a}: {}", r[row]);
    }
}

fn tmp_variant(name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("unilateral")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("dir");
    let src = model_dir("rrr2d_palm");
    std::fs::copy(src.join("rrr2d_palm.urdf"), d.join("rrr2d_palm.urdf")).expect("copy");
    let text = std::fs::read_to_string(src.join("model.toml")).expect("read");
    std::fs::write(d.join("model.toml"), edit(text)).expect("write");
    d
}

/// An edit of a model file's text.
type Edit = dyn Fn(String) -> String;

#[test]
fn bad_unilateral_fields_are_named_load_errors() {
    let cases: [(&str, &Edit, &[&str]); 5] = [
        (
            "negative_gap",
            &|t: String| t.replace("gap = 0.5", "gap = -0.5"),
            &["contact[2].gap", ">= 0"],
        ),
        (
            "nan_gap",
            &|t: String| t.replace("gap = 0.5", "gap = nan"),
            &["contact[2].gap", "not finite"],
        ),
        (
            "no_normal",
            &|t: String| t.replace("normal = [0.0, 1.0]\n", ""),
            &["contact[2].normal", "unilateral"],
        ),
        (
            "complete",
            &|t: String| {
                t.replace(
                    "unilateral = true",
                    "unilateral = true\nrotational_stiffness = 100.0",
                )
                .replace(
                    "name = \"palm\"\nlink = \"palm\"\ntype = \"hard\"",
                    "name = \"palm\"\nlink = \"palm\"\ntype = \"complete\"",
                )
                .replace(
                    "friction = 0.5\nstiffness = 10.0\nxyz = [0.0, 24.5",
                    "stiffness = 10.0\nxyz = [0.0, 24.5",
                )
            },
            &["contact[2].unilateral", "bonded"],
        ),
        (
            "not_a_bool",
            &|t: String| t.replace("unilateral = true", "unilateral = 1"),
            &["model.toml", "bool"],
        ),
    ];
    for (name, edit, want) in cases {
        let dir = tmp_variant(name, edit);
        let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
            .args(["compliance", dir.to_str().expect("utf-8"), "--json"])
            .output()
            .expect("graspc runs");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            !o.status.success() && o.status.code().is_some(),
            "{name}: {err}"
        );
        assert!(!err.contains("panicked"), "{name}: {err}");
        for w in want {
            assert!(err.contains(w), "{name}: `{w}` not in {err}");
        }
    }
}

#[test]
fn the_compliance_report_names_the_state_of_the_pad() {
    let run = |w: &str| -> serde_json::Value {
        let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
            .args([
                "compliance",
                "rrr2d_palm",
                "--json",
                &format!("--w=0,{w},0"),
            ])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("graspc runs");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice(&o.stdout).expect("json")
    };
    let open = run("-0.03");
    let pad = &open["contacts"][2];
    assert_eq!(pad["name"], "palm");
    assert_eq!(pad["unilateral"], true);
    assert_eq!(pad["closed"], false);
    assert_eq!(pad["gap"], 0.5);
    assert_eq!(pad["near_switch"], false);
    assert!(pad["penetration"].as_f64().expect("number") < 0.0);
    // open: no force, neither pulling nor slipping
    assert!(pad["normal_force"].as_f64().expect("number").abs() < 1e-11);
    assert_eq!(pad["pushing"], true);
    assert_eq!(pad["in_cone"], true);
    assert!(open.get("compliance_one_sided").is_none());
    assert_eq!(open["state"]["closed"], serde_json::json!([false]));
    // a bilateral contact says so and has no unilateral fields
    assert_eq!(open["contacts"][0]["unilateral"], false);
    assert!(open["contacts"][0].get("closed").is_none());

    let closed = run("-0.2");
    let pad = &closed["contacts"][2];
    assert_eq!(pad["closed"], true);
    assert!(pad["normal_force"].as_f64().expect("number") > 0.0);
    assert_eq!(pad["pushing"], true);
    assert_eq!(closed["state"]["closed"], serde_json::json!([true]));

    // at the start the pad is 0.5 mm away (k_n |δ| = 5 N): not near its switch
    let start = run("0");
    assert_eq!(start["contacts"][2]["near_switch"], false);
    assert!(
        (start["contacts"][2]["penetration"]
            .as_f64()
            .expect("number")
            + 0.5)
            .abs()
            < 1e-12
    );
}

/// A gap of 0 starts closed, touching with no force: exactly on the switch, so C_g is
/// reported one-sided (the closed branch's tangent).
#[test]
fn a_touching_unilateral_contact_is_reported_one_sided() {
    let dir = tmp_variant("touching", |t| {
        t.replace("gap = 0.5", "gap = 0.0")
            .replace("xyz = [0.0, 24.5, 0.0]", "xyz = [0.0, 25.0, 0.0]")
    });
    let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(["compliance", dir.to_str().expect("utf-8"), "--json"])
        .output()
        .expect("graspc runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(v["contacts"][2]["closed"], true);
    assert_eq!(v["contacts"][2]["near_switch"], true);
    assert_eq!(v["compliance_one_sided"], true);
    assert!(
        v["notes"][0]
            .as_str()
            .is_some_and(|n| n.contains("C_g one-sided"))
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("C_g one-sided"));
}

/// Regulation across the switch: from the start (pad open) towards the compliance of
/// σ = (0.05, 0, 0), where the synergy has lowered the ball onto the pad (closed). The
/// outer loop's trial steps that close the pad are re-equilibrated with the new active
/// set, and their C_g is the closed branch's: the round trip recovers σ and ends closed.
#[test]
fn regulation_crosses_the_switch_to_a_closed_target() {
    let m = compiled();
    let mut pi = phi_i_at(&m, 0.0);
    let s0 = m.dims().i_offsets()[2];
    pi[s0] = 0.05;
    let target = solve(&m, &pi, None);
    assert!(
        target.chart.is_closed(0),
        "the target state's pad is closed"
    );
    let start = solve(&m, &phi_i_at(&m, 0.0), None);
    assert!(!start.chart.is_closed(0), "the start's pad is open");
    let rows: Vec<Vec<f64>> = (0..3)
        .map(|i| target.c[3 * i..3 * i + 3].to_vec())
        .collect();
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("unilateral");
    std::fs::create_dir_all(&dir).expect("dir");
    let file = dir.join("closed-target.json");
    std::fs::write(&file, serde_json::to_string(&rows).expect("json")).expect("write");
    // no contact constraints: at the unloaded start every fingertip's cone is at its apex
    // (f = 0), where the constrained loop cannot move
    let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args([
            "regulate",
            "rrr2d_palm",
            "--target",
            file.to_str().expect("utf-8"),
            "--vary",
            "sigma",
            "--no-contact-constraints",
            "--json",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("graspc runs");
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(
        v["converged"],
        true,
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert_eq!(v["state"]["closed"], serde_json::json!([true]));
    assert_eq!(v["contacts"][2]["closed"], true);
    // converged: relative compliance residual ≤ tol (1e-10 for a full-precision target);
    // dC_g/dσ is O(1) relative per rad here, so σ is recovered to ≈ 1e-10 rad (1e-6 is
    // a wide margin)
    let tol = v["tol"].as_f64().expect("tol");
    assert!(v["compliance_residual"].as_f64().expect("residual") <= tol);
    let sigma = v["state"]["sigma"].as_array().expect("sigma");
    for (k, want) in [0.05, 0.0, 0.0].iter().enumerate() {
        let got = sigma[k].as_f64().expect("number");
        assert!((got - want).abs() < 1e-6, "σ[{k}] = {got}, want {want}");
    }
}

/// The palm model with a lying penetration: the pad always claims to overlap the object
/// when open, while closed at the start it pulls (f = K_c (0 − g n) = −5 N). No active
/// set is consistent, so the loop must stop with a named outcome instead of cycling.
struct Contradictory(graspc::compiled::Rrr2dPalm);

impl GraspModel for Contradictory {
    type D = <graspc::compiled::Rrr2dPalm as GraspModel>::D;
    type I = <graspc::compiled::Rrr2dPalm as GraspModel>::I;
    type U = <graspc::compiled::Rrr2dPalm as GraspModel>::U;
    fn name(&self) -> &str {
        "contradictory"
    }
    fn dims(&self) -> graspc::runtime::Dims {
        self.0.dims()
    }
    fn dim_d(&self) -> Self::D {
        self.0.dim_d()
    }
    fn dim_i(&self) -> Self::I {
        self.0.dim_i()
    }
    fn dim_u(&self) -> Self::U {
        self.0.dim_u()
    }
    fn chart_len(&self) -> usize {
        self.0.chart_len()
    }
    fn initial_chart(&self, out: &mut [f64]) {
        self.0.initial_chart(out);
    }
    fn residual(&self, chart: &Chart, phi_d: &PdPalm, phi_i: &PiPalm, out: &mut PdPalm) {
        self.0.residual(chart, phi_d, phi_i, out);
    }
    fn jacobians(
        &self,
        c: &Chart,
        d: &PdPalm,
        i: &PiPalm,
        jd: &mut OMatrix<f64, Self::D, Self::D>,
        ji: &mut OMatrix<f64, Self::D, Self::I>,
    ) {
        self.0.jacobians(c, d, i, jd, ji);
    }
    fn residual_scale(&self) -> &[f64] {
        self.0.residual_scale()
    }
    fn variable_scale(&self) -> &[f64] {
        self.0.variable_scale()
    }
    fn initial_phi_d(&self, out: &mut PdPalm) {
        self.0.initial_phi_d(out);
    }
    fn kq0(&self) -> &[f64] {
        self.0.kq0()
    }
    fn kq_min(&self) -> &[f64] {
        self.0.kq_min()
    }
    fn kq_max(&self) -> &[f64] {
        self.0.kq_max()
    }
    fn sigma_bounds(&self) -> Option<(&[f64], &[f64])> {
        self.0.sigma_bounds()
    }
    fn u_is_angle(&self) -> &[bool] {
        self.0.u_is_angle()
    }
    fn n_contacts(&self) -> usize {
        self.0.n_contacts()
    }
    fn contact(&self, i: usize) -> Option<graspc::runtime::ContactSpec<'_>> {
        self.0.contact(i)
    }
    fn n_unilateral(&self) -> usize {
        self.0.n_unilateral()
    }
    fn unilateral(&self, i: usize) -> Option<graspc::runtime::UnilateralSpec> {
        self.0.unilateral(i)
    }
    fn penetrations(&self, _: &Chart, _: &PdPalm, _: &PiPalm, out: &mut [f64; MAX_UNILATERAL]) {
        out.fill(1.0);
    }
}

#[test]
fn an_inconsistent_active_set_ends_with_a_named_stop() {
    let m = Contradictory(compiled());
    let mut chart = Chart::initial(&m);
    chart.set_closed(0, true);
    let mut pd = OVector::<f64, <Contradictory as GraspModel>::D>::zeros();
    m.initial_phi_d(&mut pd);
    let pi =
        OVector::<f64, <Contradictory as GraspModel>::I>::from_column_slice(&phi_i_at(&m, 0.0));
    let mut p = graspc::runtime::Point::new(chart, pd, pi);
    let rep = solve_equilibrium(&m, &mut p, &InnerOptions::default()).expect("the solve runs");
    assert_eq!(rep.stop, InnerStop::ActiveSetCycle, "{rep:?}");
    assert!(!rep.converged());
    // closed → open → closed is a revisit; the single-switch retry revisits too (the
    // loop allows 2 c + 8 = 10 rounds for c = 1)
    assert!(rep.active_set_changes >= 1 && rep.active_set_changes <= 10);
}

/// A hand whose contacts are all unilateral lets the object go when its synergy opens the
/// fingers: on dlr_hit_ii (three pads and the palm, all unilateral) σ = −0.3 pulls the pads
/// off the ball. The solve ends with the named stop `Released` instead of running a branch
/// with no contact force to its iteration limit; at the state it returns (the last branch
/// solved) the physics says so independently: every closed contact pulls
/// (f_n < −SWITCH_FORCE) and no open one touches (k_n δ ≤ SWITCH_FORCE), so the next set is
/// all open. The CLI names it (exit 3, `object_released`, what it means).
#[test]
fn opening_every_unilateral_contact_is_a_named_release() {
    let m = graspc::compiled::DlrHitIi;
    assert_eq!(m.n_unilateral(), m.n_contacts());
    let d = m.dims();
    let mut pd = OVector::<f64, <graspc::compiled::DlrHitIi as GraspModel>::D>::zeros();
    m.initial_phi_d(&mut pd);
    let mut pi = OVector::<f64, <graspc::compiled::DlrHitIi as GraspModel>::I>::zeros();
    let [_, k, s] = d.i_offsets();
    pi.as_mut_slice()[k..s].copy_from_slice(m.kq0());
    pi[s] = -0.3;
    let mut chart = Chart::initial(&m);
    let mut p = graspc::runtime::Point::new(chart, pd, pi);
    let rep = solve_equilibrium(&m, &mut p, &InnerOptions::default()).expect("the solve runs");
    (chart, pd) = (p.chart, p.phi_d);
    assert_eq!(rep.stop, InnerStop::Released, "{rep:?}");
    assert!(!rep.converged());
    let mut st = [UnilateralState::default(); graspc::runtime::chart::MAX_UNILATERAL];
    unilateral_states(&m, &graspc::runtime::Point::new(chart, pd, pi), &mut st).expect("states");
    assert!(st[..m.n_unilateral()].iter().any(|s| s.closed));
    for s in &st[..m.n_unilateral()] {
        if s.closed {
            assert!(s.normal_force < -graspc::runtime::SWITCH_FORCE, "{s:?}");
        } else {
            assert!(s.violation() <= graspc::runtime::SWITCH_FORCE, "{s:?}");
        }
    }
    // σ = −0.3 is below the model's declared sigma_min = −0.12, which the CLI refuses as
    // bad input (exit 2): the CLI half runs on a copy whose declared range includes it
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("unilateral")
        .join("dlr_hit_ii");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    let src = model_dir("dlr_hit_ii");
    std::fs::copy(src.join("dlr_hit_ii.urdf"), dir.join("dlr_hit_ii.urdf")).expect("copy");
    let text = std::fs::read_to_string(src.join("model.toml")).expect("read");
    assert!(text.contains("sigma_min = [-0.12]"));
    std::fs::write(
        dir.join("model.toml"),
        text.replace("sigma_min = [-0.12]", "sigma_min = [-0.5]"),
    )
    .expect("write");
    let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args([
            "compliance",
            dir.to_str().expect("utf-8"),
            "--sigma=-0.3",
            "--json",
        ])
        .output()
        .expect("graspc runs");
    assert_eq!(
        o.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(v["converged"], false);
    assert_eq!(v["stop_reason"], "object_released");
    let msg = v["error"]["message"].as_str().expect("message");
    assert!(msg.contains("nothing holds the object"), "{msg}");
}

/// A state file carries the active set (`closed`): `eval` of a solved closed state is an
/// equilibrium; the same state with the pad declared open is not (the pad's force rows
/// then say f = 0).
#[test]
fn eval_reads_the_active_set_of_a_state_file() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("unilateral");
    std::fs::create_dir_all(&dir).expect("dir");
    let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(["compliance", "rrr2d_palm", "--json", "--w=0,-0.2,0"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("graspc runs");
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let mut state = v["state"].clone();
    assert_eq!(state["closed"], serde_json::json!([true]));
    let eval = |state: &serde_json::Value, name: &str| -> (bool, serde_json::Value) {
        let file = dir.join(name);
        std::fs::write(&file, state.to_string()).expect("write");
        let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
            .args([
                "eval",
                "rrr2d_palm",
                "--state",
                file.to_str().expect("utf-8"),
                "--json",
            ])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("graspc runs");
        let v = serde_json::from_slice(&o.stdout).unwrap_or(serde_json::Value::Null);
        (o.status.success(), v)
    };
    let (ok, v) = eval(&state, "closed.json");
    assert!(ok);
    // the solve's accuracy (1e-11 N scaled) in the rows' own units
    assert!(v["equilibrium_residual"].as_f64().expect("number") < 1e-9);
    state["closed"] = serde_json::json!([false]);
    let (ok, v) = eval(&state, "open.json");
    assert!(ok);
    // f_palm,y ≈ 0.119 N is then a residual of its own
    assert!(v["equilibrium_residual"].as_f64().expect("number") > 0.1);
    state["closed"] = serde_json::json!([true, false]);
    let (ok, _) = eval(&state, "wrong.json");
    assert!(!ok, "a wrong number of states is a named input error");
}

/// A spatial model (rotation chart and unilateral states together): pinch3d with both
/// fingertips unilateral (gap 0). Where they push, both stay closed and the answer is
/// the bilateral pinch3d's: the same equations (f = K_c p), so the same state and C_g to
/// the solver's accuracy, 1e-9 relative.
#[test]
fn a_spatial_grasp_whose_unilateral_contacts_push_is_the_bilateral_one() {
    let src = model_dir("pinch3d");
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("unilateral")
        .join("pinch3d_uni");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    std::fs::copy(src.join("pinch3d.urdf"), dir.join("pinch3d.urdf")).expect("copy");
    let text = std::fs::read_to_string(src.join("model.toml")).expect("read");
    let text = text
        .replace("type = \"hard\"", "type = \"hard\"\nunilateral = true")
        .replace("type = \"soft\"", "type = \"soft\"\nunilateral = true");
    std::fs::write(dir.join("model.toml"), text).expect("write");
    let uni = graspc::InterpretedModel::load(&dir).expect("loads");
    assert_eq!(uni.n_unilateral(), 2);
    assert_eq!(uni.chart_len(), 9 + 2);
    let bil = graspc::compiled::Pinch3d;
    let mut pi = vec![0.0; bil.dims().n_i()];
    let [_, k, s] = bil.dims().i_offsets();
    pi[k..s].copy_from_slice(bil.kq0());
    pi[s] = 0.1; // the "close" synergy squeezes the object
    let a = solve(&bil, &pi, None);
    let b = solve(&uni, &pi, None);
    assert_eq!(a.stop, InnerStop::Converged);
    assert_eq!(b.stop, InnerStop::Converged);
    assert!(b.chart.is_closed(0) && b.chart.is_closed(1));
    for (x, y) in a.c.iter().zip(&b.c) {
        assert!((x - y).abs() <= 1e-9 * x.abs().max(1e-3), "C_g {x} vs {y}");
    }
    for (x, y) in a.phi_d.iter().zip(&b.phi_d) {
        assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0));
    }
    // the orientation is carried beside the states (compiled and interpreted round
    // differently: 1e-12)
    let (ra, rb) = (
        a.chart.rotation().expect("R"),
        b.chart.rotation().expect("R"),
    );
    for i in 0..3 {
        for j in 0..3 {
            assert!((ra[i][j] - rb[i][j]).abs() < 1e-12);
        }
    }
}

/// The gap declared the other way (docs/model-format.md): {O} on the ball's surface by
/// `object_xyz` (its lowest point, (0, −25) in {B}) and `gap` = 0, so that the start
/// strain holds the 0.5 mm. The pad starts open and the answers are the same equations,
/// so the same numbers (1e-9 relative).
#[test]
fn a_gap_held_by_object_xyz_is_the_same_pad() {
    let dir = tmp_variant("object_xyz", |t| {
        t.replace("gap = 0.5\n", "object_xyz = [0.0, -25.0, 0.0]\n")
    });
    let other = graspc::InterpretedModel::load(&dir).expect("loads");
    let m = compiled();
    assert!(!Chart::initial(&other).is_closed(0), "open at the start");
    for w in [0.0, -0.03, -0.2] {
        let (a, b) = (
            solve(&m, &phi_i_at(&m, w), None),
            solve(&other, &phi_i_at(&other, w), None),
        );
        assert_eq!(a.chart.is_closed(0), b.chart.is_closed(0), "w_y = {w}");
        for (x, y) in a.c.iter().zip(&b.c) {
            assert!(
                (x - y).abs() <= 1e-9 * x.abs().max(1e-3),
                "w_y = {w}: {x} vs {y}"
            );
        }
        let (pa, pb) = (palm(&m, &a), palm(&other, &b));
        assert!((pa.penetration - pb.penetration).abs() < 1e-9);
    }
}
