//! Soft synergies (`[synergy] stiffness`) and locked joints (`[hand] locked`, `--lock`)
//! on hands this test writes itself: the closed form of a planar pinch, the limits
//! k_σ → ∞ and k_q → ∞, the JSON of `--lock` and of the actual synergies, and a
//! regulation on a soft-synergy hand.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/pinch.rs"]
mod pinch;

use std::path::Path;

use cli::{graspc, json, stderr, tmp};
use graspc::InterpretedModel;
use graspc::api::{Evaluation, Inputs, compliance};
use graspc::codegen::Interpreted;
use nalgebra::{DMatrix, Matrix2, Vector2};
use pinch::{A, KC, KQ, S, pinch};

/// The pinch's C_g at the start (no force, so the linear model is exact), derived by
/// hand. The x strains are p_1 = q_1 − x and p_2 = −q_2 − x, so J = diag(1, −1) and
/// ᵛG = [1 1] on the x components; at fixed σ the joints give q = −C_j τ with
/// C_j = K_q⁻¹ + c_σ S Sᵀ (a locked joint's 1/k_q is 0): the joint reference S z moves
/// by −c_σ S η with η = Sᵀ τ. With τ = Jᵀ f and f = K_c (J q + a x), a = (−1, −1):
/// δw_x = aᵀ (K_c⁻¹ + J C_j Jᵀ)⁻¹ a δx. The y strains a θ − y and −a θ − y involve no
/// joint: C_yy = 1/(2 k_c), C_θθ = 1/(2 k_c A²), and nothing couples x, y and θ.
fn closed_form(c_sigma: f64, locked: [bool; 2]) -> DMatrix<f64> {
    let s = Vector2::new(S[0], S[1]);
    let inv_kq = Matrix2::new(
        if locked[0] { 0.0 } else { 1.0 / KQ[0] },
        0.0,
        0.0,
        if locked[1] { 0.0 } else { 1.0 / KQ[1] },
    );
    let cj = inv_kq + s * s.transpose() * c_sigma;
    let j = Matrix2::new(1.0, 0.0, 0.0, -1.0);
    let m = Matrix2::identity() / KC + j * cj * j.transpose();
    let a = Vector2::new(-1.0, -1.0);
    let kxx = (a.transpose() * m.try_inverse().expect("regular") * a)[(0, 0)];
    DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
        1.0 / kxx,
        1.0 / (2.0 * KC),
        1.0 / (2.0 * KC * A * A),
    ]))
}

/// C_g of the model in `dir` at the start through the interpreter, with `lock` locked.
fn cg(dir: &Path, lock: &[&str], kq: Option<Vec<f64>>) -> DMatrix<f64> {
    let lock: Vec<String> = lock.iter().map(|s| s.to_string()).collect();
    let sys = graspc::codegen::build_system_locked(dir, &lock).expect("loads");
    let m = InterpretedModel::from_interpreted(Interpreted::new(sys));
    let out = compliance(
        &m,
        Evaluation::Interpreted,
        &Inputs {
            kq,
            ..Inputs::default()
        },
    )
    .expect("solves");
    assert!(out.physics.valid, "{:?}", out.physics.warnings);
    out.compliance
}

fn rel(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).abs().max() / b.abs().max()
}

/// The closed form holds for soft synergies, locked joints and both: C_g is computed by
/// one LU of the scaled Φ_d* (rcond ~ 1e-2 here), so it agrees to a few hundred ε;
/// 1e-12 leaves a margin and is far below any modelling error (a missing c_σ term changes
/// C_xx by 38 % at k_σ = 5).
#[test]
fn the_pinch_matches_its_closed_form() {
    let d = tmp("soft_synergy", "closed_form");
    for (name, k_sigma, lock) in [
        ("rigid", None, [false, false]),
        ("soft", Some(5.0), [false, false]),
        ("locked", None, [true, false]),
        ("soft_locked", Some(5.0), [true, false]),
    ] {
        let extra_syn = k_sigma.map_or(String::new(), |k| format!("stiffness = {k}"));
        let extra_hand = if lock[0] { r#"locked = ["left"]"# } else { "" };
        let dir = pinch(&d.join(name), extra_hand, &extra_syn);
        let c = cg(&dir, &[], None);
        let want = closed_form(k_sigma.map_or(0.0, |k| 1.0 / k), lock);
        assert!(
            rel(&c, &want) <= 1e-12,
            "{name}: C_g {c} against the closed form {want}"
        );
    }
    // and the soft term is not negligible on this hand: the test would see it missing
    let soft = closed_form(0.2, [false, false]);
    let rigid = closed_form(0.0, [false, false]);
    assert!((soft[(0, 0)] - rigid[(0, 0)]).abs() > 0.3 * rigid[(0, 0)]);
}

/// The log-log slope of ‖C(k) − C_∞‖ between successive k.
fn slopes(ks: &[f64], diffs: &[f64]) -> Vec<f64> {
    ks.windows(2)
        .zip(diffs.windows(2))
        .map(|(k, d)| (d[0] / d[1]).ln() / (k[1] / k[0]).ln())
        .collect()
}

/// k_σ → ∞ is today's rigid model, at the rate the series compliance predicts: the
/// joint-level compliance is K_q⁻¹ + c_σ S Sᵀ, and C_g is a smooth function of it, so
/// C(k_σ) = C_∞ + C₁/k_σ + O(1/k_σ²) and the log-log slope of ‖C(k) − C_∞‖ is 1. The
/// second-order term is relatively of the order k_ref/k, k_ref = ‖Sᵀ K S‖ ≤ 15 N/mm
/// (K the largest joint-level stiffness, k_c or k_q), so between k = 1e4 and 1e6 it
/// moves the slope by at most 2 k_ref/1e4 / ln 100 < 1e-2; rounding (ε times
/// cond(Φ_d*) ~ 1e2 on C_g, divided by the difference's relative size ≥ 1e-7 at
/// k = 1e8) adds < 1e-5. So |slope − 1| ≤ 2e-2. The same for a locked joint against a
/// very stiff one: C(k_q) = C_lock + O(1/k_q).
#[test]
fn soft_synergies_and_locks_are_the_stiff_limits() {
    let d = tmp("soft_synergy", "limits");
    let rigid = cg(&pinch(&d.join("rigid"), "", ""), &[], None);
    let ks = [1e4, 1e6, 1e8];
    let diffs: Vec<f64> = ks
        .iter()
        .map(|&k| {
            let dir = pinch(
                &d.join(format!("soft{k:e}")),
                "",
                &format!("stiffness = {k:e}"),
            );
            (cg(&dir, &[], None) - &rigid).abs().max()
        })
        .collect();
    for s in slopes(&ks, &diffs) {
        assert!(
            (s - 1.0).abs() <= 2e-2,
            "k_σ slope {s} (differences {diffs:?})"
        );
    }
    // the difference is there (not a rounding-level zero): C₁/k at k = 1e4 is of the
    // order of C_xx k_ref / k ~ 1e-4 of C
    assert!(diffs[0] > 1e-6 * rigid.abs().max(), "{diffs:?}");

    // a locked joint against a stiff one: kq_max of the hand is 50, so lift it here
    let base = pinch(&d.join("stiff"), "", "");
    let toml = std::fs::read_to_string(base.join("model.toml")).expect("read");
    std::fs::write(
        base.join("model.toml"),
        toml.replace("kq_max = 50.0", "kq_max = 1e12"),
    )
    .expect("write");
    let locked = cg(&base, &["left"], None);
    let kqs = [1e4, 1e6, 1e8];
    let diffs: Vec<f64> = kqs
        .iter()
        .map(|&k| (cg(&base, &[], Some(vec![k, KQ[1]])) - &locked).abs().max())
        .collect();
    for s in slopes(&kqs, &diffs) {
        assert!(
            (s - 1.0).abs() <= 2e-2,
            "k_q slope {s} (differences {diffs:?})"
        );
    }
}

/// `--lock` on a compiled-in model runs its files through the interpreter, and the
/// locked joint's q equals its reference S σ (rrr2d: S's row of f1_j1 is e_1, so
/// q = σ_1) to the solver's tolerance (1e-11 of the row's scale, 1 rad); the other
/// joints still give way. Unknown names are named errors listing the joints.
#[test]
fn lock_on_the_command_line() {
    let o = graspc(&[
        "compliance",
        "rrr2d",
        "--lock",
        "f1_j1",
        "--sigma",
        "0.05,0.02,0.01",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["evaluation"], "jit");
    let q: Vec<f64> = serde_json::from_value(v["state"]["q"].clone()).expect("q");
    assert!((q[0] - 0.05).abs() <= 1e-10, "q = {q:?}");
    // f1_j2 is not locked: it yields to the grasp force (q ≠ its reference 0.02)
    assert!((q[1] - 0.02).abs() > 1e-6, "q = {q:?}");
    // rigid synergies: no actual-synergy key
    assert!(v["state"].get("sigma_actual").is_none());

    let o = graspc(&["compliance", "rrr2d", "--lock", "thumb", "--json"]);
    assert_ne!(o.status.code(), Some(0));
    let e = stderr(&o) + &String::from_utf8_lossy(&o.stdout);
    assert!(
        e.contains("thumb") && e.contains("f1_j1, f1_j2"),
        "the error names the joint and lists the joints: {e}"
    );
    let o = graspc(&["fk", "rrr2d", "--lock", "f1_j1"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// The actual synergy z = σ − η/k_σ is reported for a soft-synergy hand: its
/// `sigma_actual` is computed from the printed σ and η, which JSON prints to the last
/// digit, so they agree to rounding (1e-12 relative to σ).
#[test]
fn the_actual_synergy_is_reported() {
    let d = tmp("soft_synergy", "actual");
    let dir = pinch(&d.join("soft"), "", "stiffness = 5.0");
    let o = graspc(&[
        "compliance",
        dir.to_str().expect("utf-8"),
        "--sigma",
        "0.5",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    let sigma = v["state"]["sigma"][0].as_f64().expect("sigma");
    let eta = v["state"]["eta"][0].as_f64().expect("eta");
    let z = v["state"]["sigma_actual"][0]
        .as_f64()
        .expect("sigma_actual");
    assert!((z - (sigma - eta / 5.0)).abs() <= 1e-12 * sigma.abs());
    // the fingers squeeze: η pushes back on the synergy, so z lags behind σ
    assert!(eta.abs() > 1e-3 && z < sigma, "σ {sigma}, η {eta}, z {z}");
    // q follows S z minus the joint springs' give: q_k = S_k z − τ_k / k_q,k
    let q: Vec<f64> = serde_json::from_value(v["state"]["q"].clone()).expect("q");
    let tau: Vec<f64> = serde_json::from_value(v["state"]["tau"].clone()).expect("tau");
    for k in 0..2 {
        let want = S[k] * z - tau[k] / KQ[k];
        assert!((q[k] - want).abs() <= 1e-9, "q[{k}] {} vs {want}", q[k]);
    }
}

/// Regulation on a soft-synergy hand: the target is the C_g the hand has at other
/// inputs (k_q = 2.5, 2.5 and σ = 0.3), so it is reachable; `--vary kq,sigma` must stop
/// converged. A locked joint's k_q has no effect: with it locked, the answer keeps its
/// start value and says so.
#[test]
fn regulation_on_a_soft_hand_converges() {
    let d = tmp("soft_synergy", "regulate");
    let dir = pinch(&d.join("soft"), "", "stiffness = 5.0");
    let ds = dir.to_str().expect("utf-8");
    let o = graspc(&[
        "compliance",
        ds,
        "--kq",
        "2.5,2.5",
        "--sigma",
        "0.3",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let c: Vec<Vec<f64>> = serde_json::from_value(json(&o)["compliance"].clone()).expect("C");
    let target = format!(
        "{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e}",
        c[0][0], c[1][1], c[2][2], c[0][1], c[0][2], c[1][2]
    );
    let o = graspc(&[
        "regulate", ds, "--target", &target, "--vary", "kq,sigma", "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["converged"], true, "{v}");
    assert!(v["state"]["sigma_actual"].is_array());

    let o = graspc(&[
        "regulate", ds, "--target", &target, "--vary", "kq", "--lock", "left", "--json",
    ]);
    let v = json(&o);
    let kq: Vec<f64> = serde_json::from_value(v["state"]["kq"].clone()).expect("kq");
    assert_eq!(kq[0], KQ[0], "the locked joint's k_q is not varied");
    let warnings = v["warnings"].to_string();
    assert!(warnings.contains("locked"), "{warnings}");

    let o = graspc(&[
        "regulate",
        ds,
        "--target",
        &target,
        "--vary",
        "kq",
        "--lock",
        "left,right",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("every joint is locked"),
        "{}",
        stderr(&o)
    );
}

/// The generated code of a hand with a soft synergy and a locked joint, compiled: a
/// crate the test writes (the `graspc codegen` output beside a `main` that solves the
/// equilibrium from the start at the given φ_i and prints q, C_g and the stability
/// eigenvalues), built against this repository's runtime with its lock file, offline.
/// It must agree with the interpreter: both evaluate the same graph (the generated file
/// is its emission), so they differ by rounding in the operation order only, amplified
/// by the solve (rcond ~ 1e-2..1e-6 here): 1e-9 relative bounds that with a margin, and
/// a missing term of the rows (c_σ η or the lock) moves C_xx by tens of percent.
#[test]
fn the_generated_code_of_a_soft_locked_hand_agrees_with_the_interpreter() {
    let d = tmp("soft_synergy", "generated");
    let dir = pinch(
        &d.join("pinch_soft_locked"),
        r#"locked = ["left"]"#,
        "stiffness = 5.0",
    );
    let krate = d.join("check");
    std::fs::create_dir_all(krate.join("src")).expect("crate dir");
    let o = graspc(&[
        "codegen",
        dir.to_str().expect("utf-8"),
        "-o",
        krate.join("src/model.rs").to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let generated = std::fs::read_to_string(krate.join("src/model.rs")).expect("generated");
    assert!(generated.contains("SYNERGY_COMPLIANCE") && generated.contains("LOCKED_JOINTS"));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    std::fs::write(
        krate.join("Cargo.toml"),
        format!(
            "[package]\nname = \"soft-generated-check\"\nversion = \"0.0.0\"\nedition = \"2024\"\n\n\
             [workspace]\n\n[dependencies]\ngraspc-runtime = {{ path = {:?} }}\n",
            root.join("runtime")
        ),
    )
    .expect("Cargo.toml");
    std::fs::copy(root.join("Cargo.lock"), krate.join("Cargo.lock")).expect("Cargo.lock");
    std::fs::write(
        krate.join("src/main.rs"),
        r#"#[allow(clippy::all, unused, missing_docs)]
mod model {
    include!("model.rs");
}
use graspc_runtime::{Chart, GraspModel, InnerOptions, Point};
fn main() {
    let m = model::PinchSoftLocked;
    let phi_i: Vec<f64> = std::env::args()
        .nth(1)
        .expect("phi_i")
        .split(',')
        .map(|x| x.parse().expect("number"))
        .collect();
    let mut phi_d = graspc_runtime::nalgebra::SVector::<f64, { model::N_D }>::zeros();
    m.initial_phi_d(&mut phi_d);
    let mut p = Point::from_slices(&m, Chart::initial(&m), phi_d.as_slice(), &phi_i).expect("point");
    let rep = graspc_runtime::solve_equilibrium(&m, &mut p, &InnerOptions::default()).expect("solves");
    assert!(rep.converged());
    let t = graspc_runtime::tangent(&m, &p).expect("tangent");
    let c = graspc_runtime::compliance(&m, &t);
    let s = graspc_runtime::stability(&m, &p).expect("stability");
    let q = &p.phi_d.as_slice()[graspc_runtime::Part::Q.range(&m.dims())];
    let join = |v: &[f64]| v.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(" ");
    println!("q {}", join(q));
    println!("cg {}", join(c.as_slice()));
    println!("stability {:e} {:e}", s.min_eigenvalue, s.max_eigenvalue);
}
"#,
    )
    .expect("main.rs");
    let out = std::process::Command::new(env!("CARGO"))
        .args([
            "run",
            "--release",
            "--offline",
            "-q",
            "--",
            "0,0,0,2.5,4,0.4",
        ])
        .current_dir(&krate)
        // kept between runs (outside the fresh test directory): the runtime builds once
        .env(
            "CARGO_TARGET_DIR",
            Path::new(env!("CARGO_TARGET_TMPDIR")).join("soft-generated-target"),
        )
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "the generated crate builds and runs: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    let line = |key: &str| -> Vec<f64> {
        text.lines()
            .find_map(|l| l.strip_prefix(&format!("{key} ")))
            .unwrap_or_else(|| panic!("no `{key}` line in {text}"))
            .split(' ')
            .map(|x| x.parse().expect("number"))
            .collect()
    };
    let (q, c, st) = (line("q"), line("cg"), line("stability"));

    let sys = graspc::codegen::build_system(&dir).expect("loads");
    let m = InterpretedModel::from_interpreted(Interpreted::new(sys));
    let ours = compliance(
        &m,
        Evaluation::Interpreted,
        &Inputs {
            kq: Some(vec![2.5, 4.0]),
            sigma: Some(vec![0.4]),
            w: None,
        },
    )
    .expect("solves");
    // column-major, as the generated side printed it
    let ci: Vec<f64> = ours.compliance.as_slice().to_vec();
    let scale = ci.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    for (k, (a, b)) in c.iter().zip(&ci).enumerate() {
        assert!(
            (a - b).abs() <= 1e-9 * scale,
            "C_g entry {k}: generated {a}, interpreted {b}"
        );
    }
    for (k, (a, b)) in q.iter().zip(&ours.state.q).enumerate() {
        assert!(
            (a - b).abs() <= 1e-9,
            "q[{k}]: generated {a}, interpreted {b}"
        );
    }
    // the locked joint (left, S's entry 1) sits at its reference z = σ − η/k_σ
    let z = ours.state.sigma_actual.as_ref().expect("sigma_actual")[0];
    assert!(
        (q[0] - S[0] * z).abs() <= 1e-10,
        "q_left {} vs S z {}",
        q[0],
        S[0] * z
    );
    let min_i = ours.physics.min_stiffness_eigenvalue;
    assert!(
        (st[0] - min_i).abs() <= 1e-9 * st[1],
        "stability {st:?} vs {min_i}"
    );
    assert!(st[0] > 0.0 && ours.physics.stable, "stable: {st:?}");
}

/// Bad `[synergy] stiffness` and `[hand] locked` are named errors (file, field), never a
/// panic or a NaN.
#[test]
fn bad_soft_and_locked_fields_are_named_errors() {
    let d = tmp("soft_synergy", "bad");
    for (name, hand, syn, field) in [
        ("zero", "", "stiffness = 0.0", "synergy.stiffness[0]"),
        ("negative", "", "stiffness = [-5.0]", "synergy.stiffness[0]"),
        ("infinite", "", "stiffness = inf", "synergy.stiffness[0]"),
        ("nan", "", "stiffness = nan", "synergy.stiffness[0]"),
        ("count", "", "stiffness = [1.0, 2.0]", "synergy.stiffness"),
        ("unknown", r#"locked = ["thumb"]"#, "", "hand.locked[0]"),
        (
            "twice",
            r#"locked = ["left", "left"]"#,
            "",
            "hand.locked[1]",
        ),
    ] {
        let dir = pinch(&d.join(name), hand, syn);
        let o = graspc(&["compliance", dir.to_str().expect("utf-8"), "--json"]);
        let e = stderr(&o) + &String::from_utf8_lossy(&o.stdout);
        assert_eq!(o.status.code(), Some(2), "{name}: {e}");
        assert!(
            e.contains(field) && e.contains("model.toml") && !e.contains("panicked"),
            "{name}: the error names `{field}` and the file: {e}"
        );
    }
    // an unknown joint to lock lists the joints
    let dir = pinch(&d.join("unknown_listed"), r#"locked = ["thumb"]"#, "");
    let e = stderr(&graspc(&["compliance", dir.to_str().expect("utf-8")]));
    assert!(e.contains("left, right"), "{e}");
}
