//! Physical validity of answers (docs/design.md, "Physical validity"): per-contact normal and
//! tangential forces, the stability of the equilibrium from the energy Hessian, `valid`,
//! `--strict`, and regulation among valid grasps.

mod common;

use std::path::PathBuf;
use std::process::{Command, Output};

use graspc::api::{self, Evaluation, Inputs};
use graspc::runtime::GraspModel;
use nalgebra::{DMatrix, OVector};

fn graspc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(args)
        .output()
        .expect("the graspc binary runs")
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not JSON ({e}): {}\nstderr: {}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("graspc-physics-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The Fig. 3 state (k_q = 350, σ = [−0.76, 0.21, 0.54], the paper's printed inputs):
/// both fingertips push on the ball. Oracle: the geometry — {O_i} is parallel to {B}
/// and the fingertips touch the ball's equator, so the inward normals are ±x and
/// f_n = f_1x = −f_2x exactly (checked against the state's own force components, not
/// against the validity code's split); and 0.9947 N, that force to the four decimals
/// of a hand computation (tolerance: half a unit of the fourth decimal).
#[test]
fn rrr2d_fig3_both_contacts_push() {
    let o = graspc(&[
        "compliance",
        "rrr2d",
        "--kq",
        "350",
        "--sigma",
        "-0.76,0.21,0.54",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0));
    let v = json(&o);
    let f: Vec<f64> = v["state"]["f"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let c = v["contacts"].as_array().unwrap();
    assert_eq!(c.len(), 2);
    let fn1 = c[0]["normal_force"].as_f64().unwrap();
    let fn2 = c[1]["normal_force"].as_f64().unwrap();
    assert!((fn1 - f[0]).abs() <= 1e-15 * f[0].abs());
    assert!((fn2 + f[2]).abs() <= 1e-15 * f[2].abs());
    for x in [fn1, fn2] {
        assert!((x - 0.9947).abs() <= 5e-5, "f_n = {x}");
    }
    // tangential parts: f_1y and f_2y, zero by the grasp's mirror symmetry
    for (k, ci) in c.iter().enumerate() {
        let ft = ci["tangential_force"].as_f64().unwrap();
        assert!((ft - f[2 * k + 1].abs()).abs() <= 1e-15, "{ci}");
        assert_eq!(ci["pushing"], true);
        assert_eq!(ci["in_cone"], true);
        assert_eq!(ci["friction_coefficient"].as_f64(), Some(0.5));
        let usage = ci["friction_usage"].as_f64().unwrap();
        assert!((usage - ft / (0.5 * ci["normal_force"].as_f64().unwrap())).abs() < 1e-15);
    }
    assert_eq!(v["stable"], true);
    assert!(v["min_stiffness_eigenvalue"].as_f64().unwrap() > 0.0);
    assert_eq!(v["valid"], true);
}

/// Solves the start of `name` with `inputs` and returns the model's C_g and the energy
/// Hessian's stability report.
struct Checked {
    c: DMatrix<f64>,
    hinv_uu: DMatrix<f64>,
    stable: bool,
    min_eig: f64,
}

struct HessianJob(Inputs);
impl api::Job for HessianJob {
    type Output = Checked;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Checked
    where
        nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
    {
        let out = api::compliance(m, ev, &self.0).expect("the equilibrium solves");
        let d = m.dims();
        let (pd, pi, chart) = out
            .state
            .to_phi(&d, &graspc::runtime::Chart::initial(m))
            .unwrap();
        let pd = OVector::<f64, M::D>::from_column_slice_generic(m.dim_d(), nalgebra::U1, &pd);
        let pi = OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), nalgebra::U1, &pi);
        let st = graspc::runtime::stability(
            m,
            &graspc::runtime::Point::new(chart, pd.clone(), pi.clone()),
        )
        .unwrap();
        // H⁻¹ = D (D H D)⁻¹ D; its u block
        let n_u = d.n_u;
        let inv = st
            .scaled_hessian
            .clone()
            .try_inverse()
            .expect("D H D is regular");
        let vs = m.variable_scale();
        let hinv_uu = DMatrix::from_fn(n_u, n_u, |r, c| inv[(r, c)] * vs[r] * vs[c]);
        let c = out.compliance.clone();
        Checked {
            c,
            hinv_uu,
            stable: st.stable,
            min_eig: st.min_eigenvalue,
        }
    }
}

/// C_g = (H⁻¹)_uu (docs/design.md): the energy Hessian, built by a Schur complement of Φ_d*,
/// and the canonical form Φ_d*⁻¹ Φ_i* (eq. 33) are two different computations of the
/// same compliance. Tolerance 1e-8 relative: both are direct solves of systems whose
/// condition number is below 1e6 on these states, so each carries ≲ 1e-10 relative
/// error.
#[test]
fn compliance_is_the_inverse_hessian_block_on_every_shipped_model() {
    let cases: [(&str, Inputs); 4] = [
        ("rrr2d", Inputs::default()),
        (
            "rrr2d",
            Inputs {
                kq: Some(vec![350.0]),
                sigma: Some(vec![-0.76, 0.21, 0.54]),
                w: None,
            },
        ),
        (
            "pinch3d",
            Inputs {
                sigma: Some(vec![0.1, 0.0]),
                ..Inputs::default()
            },
        ),
        (
            "dlr_hit_ii",
            Inputs {
                kq: Some(vec![250.0]),
                sigma: Some(vec![0.6]),
                w: None,
            },
        ),
    ];
    for (name, inputs) in cases {
        let r = api::with_model(name, HessianJob(inputs)).unwrap();
        let err = (&r.c - &r.hinv_uu).abs().max();
        assert!(
            err <= 1e-8 * r.c.abs().max(),
            "{name}: C_g {} vs (H⁻¹)_uu {} ({err:.3e})",
            r.c,
            r.hinv_uu
        );
        assert!(r.stable && r.min_eig > 0.0, "{name}: {}", r.min_eig);
    }
}

/// pinch3d pressed down with 30 N: the equilibrium exists but is not stable. Oracle
/// independent of the Hessian: C_g there has a negative eigenvalue, and a positive
/// definite C_g is necessary for a strict energy minimum (C_g⁻¹ = H_uu − H_uq H_qq⁻¹ H_qu
/// is a Schur complement of H).
#[test]
fn an_unstable_equilibrium_is_flagged_and_strict_exits_5() {
    let args = ["compliance", "pinch3d", "--w", "0,0,-30,0,0,0", "--json"];
    let o = graspc(&args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "without --strict the answer is printed"
    );
    let v = json(&o);
    let c = DMatrix::from_fn(6, 6, |r, k| v["compliance"][r][k].as_f64().unwrap());
    let sym = (&c + c.transpose()) * 0.5;
    let lmin = sym.symmetric_eigenvalues().min();
    assert!(lmin < 0.0, "the oracle needs a non-PD C_g here: {lmin}");
    assert_eq!(v["stable"], false);
    assert!(v["min_stiffness_eigenvalue"].as_f64().unwrap() < 0.0);
    assert_eq!(v["valid"], false);
    let warn = String::from_utf8_lossy(&o.stderr);
    assert!(warn.contains("not stable"), "{warn}");
    // one warning line per violated condition, naming the contact
    assert!(warn.contains("contact `b_tip` pulls"), "{warn}");

    let mut strict = vec!["--strict"];
    strict.extend_from_slice(&args);
    let o = graspc(&strict);
    assert_eq!(o.status.code(), Some(5));
    assert_eq!(
        json(&o)["valid"],
        false,
        "the answer is printed under --strict too"
    );
    // a valid answer keeps exit 0 under --strict
    let o = graspc(&["--strict", "compliance", "rrr2d"]);
    assert_eq!(o.status.code(), Some(0));
}

/// Negative or zero joint stiffness is an input error (exit 2), not a computation: on
/// the command line and in a state file.
#[test]
fn non_positive_stiffness_is_an_input_error() {
    let o = graspc(&["compliance", "rrr2d", "--kq", "-300"]);
    assert_eq!(o.status.code(), Some(2));
    let d = tmp("kq");
    let state = d.join("state.json");
    let o = graspc(&["compliance", "rrr2d", "--json"]);
    let mut v = json(&o);
    v["state"]["kq"][2] = serde_json::json!(-5.0);
    std::fs::write(&state, v.to_string()).unwrap();
    let o = graspc(&["eval", "rrr2d", "--state", state.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("kq[2]") && e.contains("positive"), "{e}");
    let o = graspc(&["example", "dlr-hit", "--dkq", "-1000"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!o.stderr.is_empty());
}

/// The earlier five-fingertip DLR/HIT Hand II grasp, kept as test data.
const FINGERTIPS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/dlr_fingertips");

/// A regulation on the earlier five-fingertip DLR/HIT grasp (`tests/data/dlr_fingertips`,
/// ball free; models/dlr_hit_ii/NOTES.md) towards the compliance of
/// the loaded state (k_q + 100, σ + 0.6): the paper's unconstrained algorithm reaches it
/// with a fingertip pulling; with the contact constraints the answer is a valid grasp
/// (every contact pushing and inside μ = 0.5, stable), the target is not reachable among
/// valid grasps (exit 4), and the binding constraints are named.
#[test]
fn regulation_keeps_to_valid_grasps_with_constraints() {
    let loaded = graspc(&[
        "compliance",
        FINGERTIPS,
        "--kq",
        "250",
        "--sigma",
        "0.6",
        "--json",
    ]);
    let lv = json(&loaded);
    assert_eq!(
        lv["valid"], false,
        "the loaded state of the ball-free grasp is not physical"
    );
    let d = tmp("dlr");
    let target = d.join("target.json");
    std::fs::write(&target, lv["compliance"].to_string()).unwrap();
    let t = target.to_str().unwrap();

    let free = graspc(&[
        "regulate",
        FINGERTIPS,
        "--target",
        t,
        "--no-contact-constraints",
        "--json",
    ]);
    assert_eq!(free.status.code(), Some(0));
    let fv = json(&free);
    assert_eq!(fv["converged"], true);
    assert_eq!(fv["contact_constraints"], false);
    let pulling = fv["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["normal_force"].as_f64().unwrap() < 0.0)
        .count();
    assert!(pulling >= 1, "{}", fv["contacts"]);
    assert_eq!(fv["valid"], false);

    let cons = graspc(&["regulate", FINGERTIPS, "--target", t, "--json"]);
    assert_eq!(
        cons.status.code(),
        Some(4),
        "{}",
        String::from_utf8_lossy(&cons.stderr)
    );
    let cv = json(&cons);
    assert_eq!(
        cv["contact_constraints"], true,
        "on by default: the model declares μ"
    );
    assert_eq!(cv["stop_reason"], "stationary_on_constraints");
    for c in cv["contacts"].as_array().unwrap() {
        assert_eq!(c["pushing"], true, "{c}");
        assert_eq!(c["in_cone"], true, "{c}");
    }
    assert_eq!(cv["stable"], true);
    assert_eq!(cv["valid"], true);
    let binding = cv["binding_constraints"].as_array().unwrap();
    assert!(!binding.is_empty());
    assert!(
        binding
            .iter()
            .any(|b| b.as_str().unwrap().contains("pushing")),
        "{binding:?}"
    );
}

/// A model whose state is valid along the whole path gives the paper's answer with the
/// constraints on: VI-A's reachable target (46) (k_q = 350 at the start configuration,
/// where no contact carries force) is recovered exactly either way.
#[test]
fn constraints_do_not_change_a_valid_regulation() {
    let c = graspc(&["compliance", "rrr2d", "--kq", "350", "--json"]);
    let cm = json(&c)["compliance"].clone();
    let d = tmp("vi-a");
    let t = d.join("t.json");
    std::fs::write(&t, cm.to_string()).unwrap();
    for flag in ["--contact-constraints", "--no-contact-constraints"] {
        let o = graspc(&[
            "regulate",
            "rrr2d",
            "--target",
            t.to_str().unwrap(),
            "--vary",
            "kq",
            flag,
            "--json",
        ]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{flag}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let v = json(&o);
        for k in v["state"]["kq"].as_array().unwrap() {
            assert!((k.as_f64().unwrap() - 350.0).abs() < 1e-6, "{flag}: {k}");
        }
        assert_eq!(v["valid"], true);
    }
}

/// Model files: normals, friction and the limits are validated with named errors.
#[test]
fn contact_physics_fields_are_validated() {
    let src = common::model_dir("rrr2d");
    let cases = [
        ("normal = [1.0, 0.0]", "normal = [0.0, 0.0]", "zero vector"),
        ("normal = [1.0, 0.0]", "normal = [1.0, 0.0, 0.0]", "normal"),
        ("friction = 0.5\n", "friction = -0.5\n", "friction"),
        (
            "friction = 0.5\n",
            "friction = 0.5\nmin_normal_force = -1.0\n",
            "min_normal_force",
        ),
        (
            "friction = 0.5\n",
            "friction = 0.5\ntorsional_friction = 1.0\n",
            "torsional_friction",
        ),
    ];
    for (k, (from, to, needle)) in cases.iter().enumerate() {
        let d = tmp(&format!("model{k}"));
        let dir = d.join("rrr2d_bad");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::copy(src.join("rrr2d.urdf"), dir.join("rrr2d.urdf")).unwrap();
        let toml = std::fs::read_to_string(src.join("model.toml")).unwrap();
        assert!(toml.contains(from));
        std::fs::write(dir.join("model.toml"), toml.replacen(from, to, 1)).unwrap();
        let o = graspc(&["compliance", dir.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{to}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(needle) && e.contains("contact[0]"), "{to}: {e}");
    }
}

/// Solve `m`'s equilibrium from its start under the load `w` (its default k_q and σ).
fn solved<M: GraspModel>(m: &M, w: &[f64]) -> graspc::runtime::ModelPoint<M>
where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    use graspc::runtime::{Chart, InnerOptions, Part, Point, solve_equilibrium};
    let d = m.dims();
    let mut phi_d = OVector::<f64, M::D>::zeros_generic(m.dim_d(), nalgebra::Const::<1>);
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = OVector::<f64, M::I>::zeros_generic(m.dim_i(), nalgebra::Const::<1>);
    phi_i.as_mut_slice()[Part::Kq.range(&d)].copy_from_slice(m.kq0());
    phi_i.as_mut_slice()[Part::W.range(&d)].copy_from_slice(w);
    let mut p = Point::new(Chart::initial(m), phi_d, phi_i);
    let rep = solve_equilibrium(m, &mut p, &InnerOptions::default()).expect("solve");
    assert!(
        rep.converged(),
        "{}: the equilibrium solve converges",
        m.name()
    );
    p
}

/// Each contact's (f_n, |f_t|) at `p`, by hand from its components in {O} (the
/// directions the model selects) and its inward normal.
fn by_hand<M: GraspModel>(m: &M, p: &graspc::runtime::ModelPoint<M>) -> Vec<(f64, f64)>
where
    nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
{
    let f = &p.phi_d.as_slice()[graspc::runtime::Part::F.range(&m.dims())];
    (0..m.n_contacts())
        .map(|i| {
            let c = m.contact(i).expect("contact");
            let lin: Vec<f64> = (0..3)
                .map(|axis| {
                    c.directions
                        .iter()
                        .position(|&dir| dir as usize == axis)
                        .map_or(0.0, |k| f[c.offset + k])
                })
                .collect();
            let f_n: f64 = (0..3).map(|k| c.normal[k] * lin[k]).sum();
            let f_t = (0..3)
                .map(|k| (lin[k] - f_n * c.normal[k]).powi(2))
                .sum::<f64>()
                .sqrt();
            (f_n, f_t)
        })
        .collect()
}

/// The runtime's one verdict, `validity(model, point)`, the question firmware can ask
/// ("is this a grasp?"), against independent oracles: the residual of a moved state,
/// the contact forces' signs by hand, and the definiteness of C_g (a stable grasp has a
/// positive definite compliance, eq. 36 being the inverse of the Hessian's Schur block).
#[test]
fn the_runtime_verdict_says_whether_a_state_is_a_grasp() {
    use graspc::runtime::{Part, validity};
    // the paper's gripper at rest: an equilibrium, both contacts pushing, stable
    let m = graspc::compiled::Rrr2d;
    let p = solved(&m, &[0.0; 3]);
    let v = validity(&m, &p).expect("validity");
    assert!(v.equilibrium.accepted && v.contacts_hold && v.stability.stable && v.valid);
    // the same state with one joint moved by 1 mrad is no equilibrium: E = K_q q ≠ 0
    let mut moved = p.clone();
    let q = Part::Q.offset(&m.dims());
    moved.phi_d[q] += 1e-3;
    let mut e = moved.phi_d;
    m.residual(&moved.chart, &moved.phi_d, &moved.phi_i, &mut e);
    assert!(e.iter().any(|x| x.abs() > 1e-3), "the oracle: E ≠ 0 there");
    let v = validity(&m, &moved).expect("validity");
    assert!(!v.equilibrium.accepted && !v.valid);

    // the spatial pinch pulled down by 30 N: one contact pulls and C_g is not positive
    // definite; the verdict says no on both counts
    let m = graspc::compiled::Pinch3d;
    let p = solved(&m, &[0.0, 0.0, -30.0, 0.0, 0.0, 0.0]);
    let v = validity(&m, &p).expect("validity");
    let t = graspc::runtime::tangent(&m, &p).expect("tangent");
    let c = graspc::runtime::compliance(&m, &t);
    let lmin = ((c.transpose() + c) * 0.5).symmetric_eigenvalues().min();
    assert!(lmin < 0.0, "the oracle needs a non-PD C_g here: {lmin}");
    assert!(!v.stability.stable && !v.valid && v.equilibrium.accepted);
    let pulls = by_hand(&m, &p).iter().any(|&(f_n, _)| f_n < 0.0);
    assert!(pulls, "the oracle: some contact's normal force is negative");
    assert!(!v.contacts_hold);
}

/// The verdict on a hand the project does not ship: the four-finger test hand
/// (tests/data/four_finger, a metre URDF) placed on a 30 mm ball. Unpreloaded, it holds
/// the ball at rest; lifted by 20 N its fingertips pull; pressed down by 20 N they push,
/// but the tangential share of the load exceeds μ f_n: every answer checked by hand from
/// the contact forces (and C_g's definiteness for stability).
#[test]
fn the_verdict_on_a_hand_the_project_does_not_ship() {
    use graspc::runtime::validity;
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/four_finger");
    let out = tmp("verdict_four").join("four");
    let o = graspc(&[
        "place",
        src.to_str().unwrap(),
        "--object",
        "sphere",
        "--radius",
        "30",
        "--center",
        "0,0,60",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let m = graspc::InterpretedModel::load(&out).expect("the placed hand loads");
    let limits: Vec<(f64, f64)> = (0..m.n_contacts())
        .map(|i| {
            let c = m.contact(i).expect("contact");
            (c.friction.expect("μ declared"), c.min_normal_force)
        })
        .collect();
    for (w_z, valid) in [(0.0, true), (20.0, false), (-20.0, false)] {
        let p = solved(&m, &[0.0, 0.0, w_z, 0.0, 0.0, 0.0]);
        let v = validity(&m, &p).expect("validity");
        let t = graspc::runtime::tangent(&m, &p).expect("tangent");
        let c = graspc::runtime::compliance(&m, &t);
        let lmin = ((c.transpose() + c) * 0.5).symmetric_eigenvalues().min();
        assert!(
            lmin > 0.0 && v.stability.stable,
            "w_z = {w_z}: C_g PD, stable"
        );
        // by hand: a contact holds when f_n ≥ f_min and |f_t| ≤ μ f_n, within the
        // runtime's force tolerance (1e-9 N, two orders above the inner solve's on the
        // force rows; the loads' forces are 0 or of order 0.1 to 10 N, far from it)
        let tol = graspc::runtime::FORCE_TOLERANCE;
        let hold = by_hand(&m, &p)
            .iter()
            .zip(&limits)
            .all(|(&(f_n, f_t), &(mu, f_min))| f_n >= f_min - tol && f_t <= mu * f_n + tol);
        assert_eq!(hold, valid, "w_z = {w_z}: the oracle's verdict");
        assert_eq!(v.contacts_hold, hold, "w_z = {w_z}");
        assert_eq!(v.valid, valid, "w_z = {w_z}");
        assert!(v.equilibrium.accepted);
    }
}
