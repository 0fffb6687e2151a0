//! No false equilibria from the orientation chart: spatial answers satisfy the wrench
//! balance in {A} whatever the object's orientation (β = ±π/2 of the model file's
//! Rx·Ry·Rz angles included), and the same physical state is reached when the object
//! frame is rotated.
//!
//! The wrench balance is computed here from the contact frames and forces alone, not
//! from E: contact i stores the energy V_i(p_oh,i) with ∂V_i/∂p = f_i, so under a rigid
//! motion of the object (translation δp, rotation δθ about {A}'s axes through its origin
//! p_B) virtual work gives the force F_i = R_o f_lin and the moment
//! M_i = (p_h − p_B) × F_i + ½ R_o (tr Q · I − Qᵀ) m (Q = R_oᵀ R_h, m the rotational
//! components of f_i in {O}; δρ(Q) = −½ (tr Q · I − Q) R_oᵀ δθ). Equilibrium is
//! w + Σ (F_i, M_i) = 0 with w's moment about {A}'s axes through p_B.

mod common;

use std::path::{Path, PathBuf};

use common::model_dir;
use graspc::api::{self, Evaluation, Inputs, SolveOutput};
use graspc::codegen::{GraspSystem, Interpreted};
use graspc::runtime::{Chart, ContactFrame, GraspModel, Part};

/// A copy of `models/pinch3d` whose object frame {B'} starts at the Rx(α)·Ry(β)·Rz(γ)
/// orientation `angles` instead of the shipped one; its contact frames {O} are derived
/// from the start configuration (the file gives no `object_xyz`), so the physical grasp
/// is the same and only the object frame is rotated, by R_c = R_B0ᵀ R_B0'.
fn rotated_copy(tag: &str, angles: [f64; 3]) -> PathBuf {
    let src = model_dir("pinch3d");
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("orientation")
        .join(tag)
        .join("pinch3d");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let toml = std::fs::read_to_string(src.join("model.toml")).expect("model file");
    let shipped = "u0 = [0.0, 0.0, 80.0, 0.1, -0.05, 0.2]";
    assert!(
        toml.contains(shipped),
        "pinch3d's u0 changed; update this test"
    );
    let u0 = format!(
        "u0 = [0.0, 0.0, 80.0, {:?}, {:?}, {:?}]",
        angles[0], angles[1], angles[2]
    );
    std::fs::write(dir.join("model.toml"), toml.replace(shipped, &u0)).expect("write");
    std::fs::copy(src.join("pinch3d.urdf"), dir.join("pinch3d.urdf")).expect("copy urdf");
    dir
}

fn mat(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut t = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            t[i][j] = a[j][i];
        }
    }
    t
}

fn apply(a: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2])
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The orientation of an answer's object frame (its `rotation`, with u's ω = 0).
fn rotation_of(out: &SolveOutput) -> [[f64; 3]; 3] {
    let r = out
        .state
        .rotation
        .as_ref()
        .expect("spatial state has a rotation");
    assert_eq!(&out.state.u[3..], &[0.0; 3], "answers have ω = 0");
    [0, 1, 2].map(|i| [r[i][0], r[i][1], r[i][2]])
}

/// w + Σ (F_i, M_i) in {A} for the answer `out` of the model `sys` (see the module docs),
/// divided by the row scales (1 N; the length scale L for moments, N·mm).
fn wrench_imbalance(sys: &GraspSystem, out: &SolveOutput) -> [f64; 6] {
    let st = &out.state;
    let r = rotation_of(out);
    let chart: Vec<f64> = r.iter().flatten().copied().collect();
    let mut phi = Vec::new();
    for p in Part::ALL {
        phi.extend_from_slice(st.part(p));
    }
    let it = Interpreted::new(sys.clone());
    let mut frames = vec![0.0; ContactFrame::LEN * sys.model.contacts.len()];
    it.frames(&common::vars(&phi, &chart), &mut Vec::new(), &mut frames);
    let p_b = [st.u[0], st.u[1], st.u[2]];
    let mut total = [st.w[0], st.w[1], st.w[2], st.w[3], st.w[4], st.w[5]];
    let mut k = 0;
    for (c, fr) in sys
        .model
        .contacts
        .iter()
        .zip(frames.chunks_exact(ContactFrame::LEN))
    {
        let fr = ContactFrame::from_slice(fr).expect("a contact-frame record");
        let (p_h, r_h, r_o) = (fr.hand.position, fr.hand.rotation, fr.object.rotation);
        let mut f6 = [0.0; 6];
        for &s in &c.selection {
            f6[s] = st.f[k];
            k += 1;
        }
        let force = apply(&r_o, [f6[0], f6[1], f6[2]]);
        let arm = [0, 1, 2].map(|i| p_h[i] - p_b[i]);
        let mut moment = cross(arm, force);
        let q = mat(&transpose(&r_o), &r_h);
        let tr = q[0][0] + q[1][1] + q[2][2];
        let m = [f6[3], f6[4], f6[5]];
        // ½ (tr Q · I − Qᵀ) m, then into {A}
        let local = [0, 1, 2]
            .map(|i| 0.5 * (tr * m[i] - (q[0][i] * m[0] + q[1][i] * m[1] + q[2][i] * m[2])));
        let rot = apply(&r_o, local);
        for i in 0..3 {
            moment[i] += rot[i];
            total[i] += force[i];
            total[3 + i] += moment[i];
        }
    }
    let l = sys.length_scale;
    [0, 1, 2, 3, 4, 5].map(|i| total[i] / if i < 3 { 1.0 } else { l })
}

/// Required: the wrench balance within 1e-9 of the row scale (the solver stops at 1e-11
/// of it on E, whose first rows are this balance when ω = 0; a chart artefact leaves
/// imbalances of the order of the moments themselves, 1e-3 … 1 of the scale).
const BALANCE_TOL: f64 = 1e-9;

fn assert_balanced(sys: &GraspSystem, out: &SolveOutput, label: &str) {
    assert!(out.stop.converged(), "{label}: not converged");
    let e = wrench_imbalance(sys, out);
    let worst = e.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    assert!(
        worst <= BALANCE_TOL,
        "{label}: wrench imbalance in {{A}} (force N, moment / L) {e:?}"
    );
}

fn inputs(sigma: [f64; 2], w: [f64; 6]) -> Inputs {
    Inputs {
        sigma: Some(sigma.to_vec()),
        w: Some(w.to_vec()),
        ..Inputs::default()
    }
}

/// Solves the model in `dir` by the interpreter (a copy is not compiled in).
fn solve_dir(dir: &Path, inp: &Inputs) -> (GraspSystem, SolveOutput) {
    let sys = graspc::codegen::build_system(dir).expect("copy loads");
    let m = graspc::InterpretedModel::load(dir).expect("copy loads");
    let out = api::compliance(&m, Evaluation::Interpreted, inp).expect("copy solves");
    (sys, out)
}

/// The same physical state: joints, forces and the object's position equal, and its
/// orientation R' = R R_c. `tol` in the variables' own scales (see the caller).
fn assert_same_state(a: &SolveOutput, b: &SolveOutput, r_c: &[[f64; 3]; 3], tol: f64, l: f64) {
    let close = |x: &[f64], y: &[f64], scale: f64, what: &str| {
        for (i, (p, q)) in x.iter().zip(y).enumerate() {
            assert!(
                (p - q).abs() <= tol * scale.max(p.abs()),
                "{what}[{i}]: {p} vs {q} in the rotated copy"
            );
        }
    };
    close(&a.state.u[..3], &b.state.u[..3], l, "position");
    close(&a.state.q, &b.state.q, 1.0, "q");
    close(&a.state.f, &b.state.f, 1.0, "f");
    close(&a.state.tau, &b.state.tau, l, "tau");
    let expect = mat(&rotation_of(a), r_c);
    let got = rotation_of(b);
    for i in 0..3 {
        close(&expect[i], &got[i], 1.0, "rotation row");
    }
}

fn rxyz(a: [f64; 3]) -> [[f64; 3]; 3] {
    let (sa, ca) = a[0].sin_cos();
    let (sb, cb) = a[1].sin_cos();
    let (sg, cg) = a[2].sin_cos();
    let rx = [[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]];
    let ry = [[cb, 0.0, sb], [0.0, 1.0, 0.0], [-sb, 0.0, cb]];
    let rz = [[cg, -sg, 0.0], [sg, cg, 0.0], [0.0, 0.0, 1.0]];
    mat(&mat(&rx, &ry), &rz)
}

/// Loads of the checks: the issue's σ = (0.2, 0.1) unloaded, and a load with forces and
/// moments about every axis of {A} (N, N·mm).
const CASES: [([f64; 2], [f64; 6]); 2] = [
    ([0.2, 0.1], [0.0; 6]),
    ([0.1, -0.05], [0.4, -0.3, 0.5, 6.0, -4.0, 5.0]),
];

#[test]
fn gimbal_lock_and_large_rotations_solve_to_true_equilibria_with_the_same_physical_state() {
    let orig_dir = model_dir("pinch3d");
    let shipped = [0.1, -0.05, 0.2];
    let r_b0 = rxyz(shipped);
    let h = std::f64::consts::FRAC_PI_2;
    let starts: [(&str, [f64; 3]); 5] = [
        ("beta+pi_2", [0.3, h, -0.4]),
        ("beta-pi_2", [0.3, -h, -0.4]),
        ("rx2", [2.0, 0.0, 0.0]),
        ("ry2", [0.0, 2.0, 0.0]),
        ("rz2", [0.0, 0.0, 2.0]),
    ];
    for (sigma, w) in CASES {
        let inp = inputs(sigma, w);
        let (sys, orig) = solve_dir(&orig_dir, &inp);
        assert_balanced(&sys, &orig, "pinch3d");
        let l = sys.length_scale;
        for (tag, angles) in starts {
            let dir = rotated_copy(tag, angles);
            let (sys_c, out) = solve_dir(&dir, &inp);
            let label = format!("start {tag}, σ = {sigma:?}, w = {w:?}");
            // the start orientation of the copy is the one asked for
            let r0 = Chart::initial(&graspc::InterpretedModel::load(&dir).expect("loads"))
                .rotation()
                .expect("spatial");
            let want = rxyz(angles);
            for i in 0..3 {
                for j in 0..3 {
                    assert!((r0[i][j] - want[i][j]).abs() < 1e-15, "{label}: start");
                }
            }
            assert_balanced(&sys_c, &out, &label);
            // Both solves stop at 1e-11 of the row scales; an error δE moves the state by
            // Φ_d*⁻¹ δE, ≤ δE / rcond in scaled variables: 1e-11 / rcond, with a factor
            // 10 for the 1-norm estimate and the two solves.
            let tol = 10.0 * 1e-11 / out.rcond.min(orig.rcond);
            assert!(tol < 1e-5, "{label}: ill-conditioned ({})", out.rcond);
            let r_c = mat(&transpose(&r_b0), &want);
            assert_same_state(&orig, &out, &r_c, tol, l);
        }
    }
}

#[test]
fn the_issues_pinch3d_case_reaches_a_true_equilibrium_or_reports_failure() {
    // `graspc compliance pinch3d --sigma 0.2,0.1 --json`
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(["compliance", "pinch3d", "--sigma", "0.2,0.1", "--json"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("graspc runs");
    let text = String::from_utf8_lossy(&o.stdout);
    let v: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    if v["converged"] != true {
        assert_ne!(o.status.code(), Some(0), "a failure must not exit 0");
        return;
    }
    assert_eq!(o.status.code(), Some(0));
    let state: api::State = serde_json::from_value(v["state"].clone()).expect("a state");
    let out = SolveOutput {
        model: "pinch3d".into(),
        evaluation: Evaluation::Compiled,
        stop: graspc::stop::Stop(graspc::runtime::InnerStop::Converged),
        state,
        compliance: nalgebra::DMatrix::zeros(0, 0),
        equilibrium_residual: 0.0,
        scaled_residual: 0.0,
        inner_iterations: 0,
        rcond: 1.0,
        asymmetry: 0.0,
        physics: api::Physics::default(),
    };
    let sys = graspc::codegen::build_system(&model_dir("pinch3d")).expect("loads");
    assert_balanced(&sys, &out, "graspc compliance pinch3d --sigma 0.2,0.1");
}

#[test]
fn a_state_file_gives_the_orientation_and_defaults_to_the_start() {
    let m = graspc::compiled::Pinch3d;
    let d = m.dims();
    let out =
        api::compliance(&m, Evaluation::Compiled, &inputs([0.2, 0.1], [0.0; 6])).expect("solves");
    // the answer's own state evaluates to E ≈ 0 (its rotation is read back)
    let file = Path::new(env!("CARGO_TARGET_TMPDIR")).join("orientation-state.json");
    let e = api::eval(&m, Evaluation::Compiled, &out.state, &file).expect("eval");
    assert!(e.equilibrium_residual <= 1e-8 * m.residual_scale()[3]);
    // without `rotation` the start orientation is used: not an equilibrium any more
    let mut st = out.state.clone();
    st.rotation = None;
    let (_, _, chart) = st.to_phi(&d, &Chart::initial(&m)).expect("valid");
    assert_eq!(chart, Chart::initial(&m));
    let e = api::eval(&m, Evaluation::Compiled, &st, &file).expect("eval");
    assert!(e.equilibrium_residual > 1e-3);
    // a rotation that is not one is an input error, and so is one on a planar model
    let mut bad = out.state.clone();
    bad.rotation = Some(vec![
        vec![1.0, 0.0, 0.0],
        vec![0.0, 1.0, 0.0],
        vec![0.0, 0.0, -1.0],
    ]);
    let err = api::eval(&m, Evaluation::Compiled, &bad, &file).unwrap_err();
    assert!(err.to_string().contains("rotation"), "{err}");
    let p = graspc::compiled::Rrr2d;
    let mut planar = api::compliance(&p, Evaluation::Compiled, &Inputs::default())
        .expect("solves")
        .state;
    assert!(planar.rotation.is_none());
    planar.rotation = out.state.rotation.clone();
    let err = api::eval(&p, Evaluation::Compiled, &planar, &file).unwrap_err();
    assert!(err.to_string().contains("rotation"), "{err}");
}
