//! Targets a task states (docs/design.md, "Targets a task states"): free entries, the
//! translational block of a spatial grasp, per-entry weights, and their errors.

use std::path::{Path, PathBuf};

use serde_json::{Value, json};

#[path = "common/cli.rs"]
mod cli;

use cli::{graspc, json as json_of, placed_four_finger};

/// A fresh directory for this file's test `name`.
fn tmp(name: &str) -> PathBuf {
    cli::tmp("targets", name)
}

fn write(path: &Path, v: &Value) -> String {
    std::fs::write(path, serde_json::to_string(v).expect("json")).expect("write");
    path.to_str().expect("utf-8 path").to_string()
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    serde_json::from_value(v.clone()).expect("a matrix of numbers")
}

fn numbers(v: &Value) -> Vec<f64> {
    serde_json::from_value(v.clone()).expect("numbers")
}

/// ‖C − T‖_F / ‖T‖_F over the entries of `target`'s rows and columns (its size) where
/// `stated(r, k)`: the relative residual of W_c = I over the stated entries.
fn stated_distance(
    c: &[Vec<f64>],
    target: &[Vec<f64>],
    stated: impl Fn(usize, usize) -> bool,
) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for (r, row) in target.iter().enumerate() {
        for (k, t) in row.iter().enumerate() {
            if stated(r, k) {
                num += (c[r][k] - t).powi(2);
                den += t * t;
            }
        }
    }
    (num / den).sqrt()
}

/// C_g of rrr2d at a stiffness other than the model's (a reachable compliance).
fn reachable_rrr2d() -> Vec<Vec<f64>> {
    let o = graspc(&[
        "compliance",
        "rrr2d",
        "--kq",
        "250,320,380,260,300,350",
        "--sigma",
        "0.01,-0.02,0.015",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0));
    matrix(&json_of(&o)["compliance"])
}

/// A `null` entry is free: the regulation with C13 and C23 free equals the same
/// regulation with those entries' weights set to 0 (`--weights-file`, the others 1, as
/// `--weights identity`), whatever value the full target holds there; and it ends at a
/// C_g whose stated entries meet the target within the reported tolerance.
#[test]
fn a_null_entry_is_an_entry_of_weight_zero() {
    let d = tmp("null");
    let c = reachable_rrr2d();
    let free = [(0, 2), (2, 0), (1, 2), (2, 1)];
    let mut partial: Vec<Vec<Value>> = c
        .iter()
        .map(|r| r.iter().map(|&x| json!(x)).collect())
        .collect();
    // the full target holds a value no grasp near here has at the free entries
    let mut filled = c.clone();
    let mut w = vec![vec![1.0; 3]; 3];
    for &(r, k) in &free {
        partial[r][k] = Value::Null;
        filled[r][k] = 0.5 * c[r][k] + 3.0 * c[2][2].sqrt() * c[0][0].sqrt();
        w[r][k] = 0.0;
    }
    let partial = write(&d.join("partial.json"), &json!(partial));
    let filled = write(&d.join("filled.json"), &json!(filled));
    let weights = write(&d.join("weights.json"), &json!(w));
    let run = |extra: &[&str]| {
        let mut a = vec!["regulate", "rrr2d", "--vary", "kq,sigma", "--json"];
        a.extend_from_slice(extra);
        let o = graspc(&a);
        let v = json_of(&o);
        assert_eq!(o.status.code(), Some(0), "{v}");
        v
    };
    let a = run(&["--target", &partial, "--weights", "identity"]);
    // (the filled target is not positive definite: regulated towards anyway, `--force`)
    let b = run(&["--target", &filled, "--weights-file", &weights, "--force"]);
    assert_eq!(a["stop_reason"], "converged", "{a}");
    assert_eq!(a["stop_reason"], b["stop_reason"]);
    assert_eq!(a["outer_iterations"], b["outer_iterations"]);
    // the same path: the two residuals are the same numbers in the same order (W_c and
    // the stated entries are equal), so the answers agree to rounding; 1e-9 relative
    // leaves the rounding of a few dozen trust-region steps a wide margin
    for key in ["kq", "sigma"] {
        let (x, y) = (numbers(&a["state"][key]), numbers(&b["state"][key]));
        for (p, q) in x.iter().zip(&y) {
            assert!(
                (p - q).abs() <= 1e-9 * p.abs().max(1.0),
                "{key}: {x:?} vs {y:?}"
            );
        }
    }
    // the free entries are reported as null, the stated ones as typed
    assert!(a["target"][0][2].is_null() && a["target"][2][1].is_null());
    assert_eq!(a["target"][1][1], json!(c[1][1]));
    // the stated entries are met within the tolerance the run reports (relative to the
    // stated entries' norm, W_c = I)
    let cg = matrix(&a["compliance"]);
    let tol = a["tol"].as_f64().expect("tol");
    let rel = stated_distance(&cg, &c, |r, k| !free.contains(&(r, k)));
    assert!(rel <= tol, "{rel} > {tol}");
    // and the full target, whose filled entries no grasp near here has, is not reached
    // with every weight 1
    let f = graspc(&[
        "regulate",
        "rrr2d",
        "--vary",
        "kq,sigma",
        "--weights",
        "identity",
        "--target",
        &filled,
        "--json",
        "--force",
    ]);
    let f = json_of(&f);
    assert_ne!(f["stop_reason"], "converged", "{f}");
}

/// The Sec. VI-D round trip on the translational block alone: the loaded state's
/// translational C_g (graspc's, the counterpart of (54)) as the target, regulated from the
/// unloaded start over k_q and σ among valid grasps. Six entries do not fix nine
/// stiffnesses and a synergy, so the test checks the block and the validity, not k_q.
#[test]
fn the_dlr_round_trip_reaches_the_translational_block() {
    let o = graspc(&["example", "dlr-hit", "--json"]);
    assert_eq!(o.status.code(), Some(0));
    let ex = json_of(&o);
    let loaded = matrix(&ex["target_compliance"]);
    let block: Vec<Vec<f64>> = (0..3).map(|r| loaded[r][..3].to_vec()).collect();
    let d = tmp("dlr");
    let t = write(&d.join("block.json"), &json!(block));
    let o = graspc(&[
        "regulate",
        "dlr_hit_ii",
        "--target",
        &t,
        "--target-block",
        "translational",
        "--vary",
        "kq,sigma",
        "--json",
    ]);
    let v = json_of(&o);
    assert_eq!(o.status.code(), Some(0), "{v}");
    assert_eq!(v["stop_reason"], "converged", "{v}");
    assert_eq!(v["valid"], true, "{v}");
    let cg = matrix(&v["compliance"]);
    let tol = v["tol"].as_f64().expect("tol");
    // the default weighting on the translational block is plain mm/N: the relative
    // Frobenius distance of the 3×3 blocks
    let rel = stated_distance(&cg, &block, |_, _| true);
    assert!(rel <= tol, "{rel} > {tol}");
    // the rotational rows are free and reported as null
    for r in 3..6 {
        assert!(v["target"][r][r].is_null());
    }
    eprintln!(
        "translational block reached: kq = {}, sigma = {} (the loaded state: kq0 + {}, sigma = {})",
        v["state"]["kq"], v["state"]["sigma"], ex["dkq"], ex["dsigma"]
    );
}

/// A block target may be typed as the block's own flattening (6 values for a 3×3 block),
/// and the errors of the new forms are named.
#[test]
fn block_flattening_and_named_errors() {
    let o = graspc(&["compliance", "pinch3d", "--json"]);
    let c = matrix(&json_of(&o)["compliance"]);
    let flat = format!(
        "{},{},{},{},{},{}",
        c[0][0], c[1][1], c[2][2], c[0][1], c[0][2], c[1][2]
    );
    let o = graspc(&[
        "regulate",
        "pinch3d",
        "--target",
        &flat,
        "--target-block",
        "translational",
        "--vary",
        "kq",
        "--json",
    ]);
    let v = json_of(&o);
    // the start's own block: reached at once
    assert_eq!(v["stop_reason"], "converged", "{v}");
    assert_eq!(v["outer_iterations"], 0, "{v}");
    let err = |args: &[&str], needle: &str| {
        let o = graspc(args);
        let e = String::from_utf8_lossy(&o.stderr).to_string();
        assert_eq!(o.status.code(), Some(2), "{e}");
        assert!(e.contains(needle), "expected `{needle}` in: {e}");
    };
    err(
        &[
            "regulate",
            "pinch3d",
            "--target",
            &flat,
            "--target-block",
            "diagonal",
        ],
        "--target-block: `diagonal` is not one of full, translational, rotational",
    );
    err(
        &[
            "regulate",
            "rrr2d",
            "--target",
            "null,null,null,null,null,null",
        ],
        "every entry of the target is free",
    );
    let d = tmp("errors");
    let w = write(&d.join("w.json"), &json!([[1.0, 1.0], [1.0, 1.0]]));
    err(
        &[
            "regulate",
            "rrr2d",
            "--target",
            "1,1,1,0,0,0",
            "--weights-file",
            &w,
        ],
        "the weights must be 3×3",
    );
    let w = write(
        &d.join("neg.json"),
        &json!([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]),
    );
    err(
        &[
            "regulate",
            "rrr2d",
            "--target",
            "1,1,1,0,0,0",
            "--weights-file",
            &w,
        ],
        "weight [1][1] = -1 is not a finite number ≥ 0",
    );
    let w = write(&d.join("zero.json"), &json!(vec![vec![0.0; 3]; 3]));
    err(
        &[
            "regulate",
            "rrr2d",
            "--target",
            "1,1,1,0,0,0",
            "--weights-file",
            &w,
        ],
        "zero norm in the weighting",
    );
}

/// `--target-stiffness`: the target is K_g = C_g⁻¹. K_des is the inverse (computed here)
/// of a reachable C_g; the regulation ends with K_g = inv(C_g reached) within its
/// tolerance of K_des, and reports both matrices.
#[test]
fn a_stiffness_target_is_met_on_k() {
    let c = reachable_rrr2d();
    let cm = nalgebra::DMatrix::from_fn(3, 3, |r, k| c[r][k]);
    let k_des = cm.clone().try_inverse().expect("C_g is invertible");
    let rows: Vec<Vec<f64>> = (0..3)
        .map(|r| {
            (0..3)
                .map(|k| 0.5 * (k_des[(r, k)] + k_des[(k, r)]))
                .collect()
        })
        .collect();
    let d = tmp("stiffness");
    let t = write(&d.join("k.json"), &json!(rows));
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        &t,
        "--target-stiffness",
        "--weights",
        "identity",
        "--vary",
        "kq,sigma",
        "--json",
    ]);
    let v = json_of(&o);
    assert_eq!(o.status.code(), Some(0), "{v}");
    assert_eq!(v["stop_reason"], "converged", "{v}");
    assert_eq!(v["target_form"], "stiffness");
    let reached = matrix(&v["compliance"]);
    let k = nalgebra::DMatrix::from_fn(3, 3, |r, j| reached[r][j])
        .try_inverse()
        .expect("the reached C_g is invertible");
    let kd = nalgebra::DMatrix::from_fn(3, 3, |r, j| rows[r][j]);
    let rel = (&kd - &k).norm() / kd.norm();
    // the tolerance the run reports, plus the inversion here of a C_g printed to 17
    // digits: relative error ≤ κ(C_g) ε with κ ≈ 1e3 on this grasp, < 1e-12
    let tol = v["tol"].as_f64().expect("tol");
    assert!(
        rel <= tol + 1e-12,
        "‖K_des − K_g‖/‖K_des‖ = {rel:e} > {tol:e}"
    );
    // the reported K_g is the inverse of the reported C_g
    let ks = matrix(&v["stiffness"]);
    for r in 0..3 {
        for j in 0..3 {
            assert!((ks[r][j] - k[(r, j)]).abs() <= 1e-9 * kd.norm());
        }
    }
    // and C_g itself is the one K_des was made from: the map C ↦ C⁻¹ is one to one
    let crel = (nalgebra::DMatrix::from_fn(3, 3, |r, j| reached[r][j]) - &cm).norm() / cm.norm();
    assert!(crel <= 1e-8, "C_g off by {crel:e}");
}

/// `--weights-file` with a full W_c over the unique entries (6×6 for the planar grasp,
/// in the flattening's order): a diagonal one equals the per-entry weights (an
/// off-diagonal entry appears twice in vec(C), so its unique weight is twice the
/// per-entry one), and a rank-one W_c = u uᵀ regulates uᵀ(C_des − C_g) alone.
#[test]
fn a_full_weight_matrix_over_the_unique_entries() {
    let d = tmp("full-wc");
    let c = reachable_rrr2d();
    let t = write(&d.join("t.json"), &json!(c));
    let per_entry = [[1.0, 0.5, 2.0], [0.5, 3.0, 0.25], [2.0, 0.25, 4.0]];
    // unique entries: C11, C22, C33, C12, C13, C23
    let unique = [
        per_entry[0][0],
        per_entry[1][1],
        per_entry[2][2],
        2.0 * per_entry[0][1],
        2.0 * per_entry[0][2],
        2.0 * per_entry[1][2],
    ];
    let full: Vec<Vec<f64>> = (0..6)
        .map(|a| {
            (0..6)
                .map(|b| if a == b { unique[a] } else { 0.0 })
                .collect()
        })
        .collect();
    let we = write(&d.join("entries.json"), &json!(per_entry));
    let wf = write(&d.join("full.json"), &json!(full));
    let run = |w: &str| {
        let o = graspc(&[
            "regulate",
            "rrr2d",
            "--target",
            &t,
            "--vary",
            "kq,sigma",
            "--weights-file",
            w,
            "--json",
        ]);
        let v = json_of(&o);
        assert_eq!(o.status.code(), Some(0), "{v}");
        v
    };
    let (a, b) = (run(&we), run(&wf));
    assert_eq!(a["stop_reason"], "converged", "{a}");
    assert_eq!(b["stop_reason"], "converged", "{b}");
    // the same objective, so the same path and answer up to the rounding of two
    // summation orders on the way (1e-6 relative on k_q: the steps are the same
    // minimum-norm steps, and a rounding difference of 1e-15 grows by at most the
    // inverse of the smallest singular value kept, 1e-8 relative, per step)
    let (ka, kb) = (numbers(&a["state"]["kq"]), numbers(&b["state"]["kq"]));
    for (x, y) in ka.iter().zip(&kb) {
        assert!((x - y).abs() <= 1e-6 * x.abs(), "{ka:?} vs {kb:?}");
    }
    assert!(
        (a["compliance_residual"].as_f64().unwrap() - b["compliance_residual"].as_f64().unwrap())
            .abs()
            <= 1e-9
    );
    // rank one: only C11 + C22 is regulated
    let u: Vec<Vec<f64>> = (0..6)
        .map(|r| {
            (0..6)
                .map(|k| if r < 2 && k < 2 { 1.0 } else { 0.0 })
                .collect()
        })
        .collect();
    let wu = write(&d.join("rank1.json"), &json!(u));
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        &t,
        "--vary",
        "kq,sigma",
        "--weights-file",
        &wu,
        "--json",
    ]);
    let v = json_of(&o);
    assert_eq!(v["stop_reason"], "converged", "{v}");
    let cg = matrix(&v["compliance"]);
    let tol = v["tol"].as_f64().expect("tol");
    let (want, got) = (c[0][0] + c[1][1], cg[0][0] + cg[1][1]);
    assert!((want - got).abs() <= tol * want, "{got} vs {want}");
    // not positive semi-definite: refused, named
    let mut bad = full.clone();
    bad[0][1] = 10.0;
    bad[1][0] = 10.0;
    let wb = write(&d.join("bad.json"), &json!(bad));
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        &t,
        "--vary",
        "kq",
        "--weights-file",
        &wb,
    ]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("bad.json") && e.contains("not positive semi-definite"),
        "{e}"
    );
}

/// A hand the project does not ship (tests/data/four_finger, placed on a 30 mm ball):
/// the translational block of the compliance it has at other joint stiffnesses is
/// reached from its own stiffness, through the interpreter, in a valid grasp; the
/// rotational entries stay free.
#[test]
fn a_translational_block_on_a_hand_the_project_does_not_ship() {
    let out = placed_four_finger(&tmp("four"));
    let dir = out.to_str().expect("utf-8");
    let o = graspc(&["compliance", dir, "--json"]);
    let v = json_of(&o);
    assert_eq!(o.status.code(), Some(0), "{v}");
    let kq0 = numbers(&v["state"]["kq"]);
    // the model's own k_q, scaled: a compliance reachable by k_q alone
    let kq: Vec<String> = kq0.iter().map(|k| format!("{}", 1.3 * k)).collect();
    let o = graspc(&["compliance", dir, "--kq", &kq.join(","), "--json"]);
    let c = matrix(&json_of(&o)["compliance"]);
    let block: Vec<Vec<f64>> = (0..3).map(|r| c[r][..3].to_vec()).collect();
    let t = write(&tmp("four-target").join("block.json"), &json!(block));
    let o = graspc(&[
        "regulate",
        dir,
        "--target",
        &t,
        "--target-block",
        "translational",
        "--vary",
        "kq",
        "--json",
    ]);
    let v = json_of(&o);
    assert_eq!(v["stop_reason"], "converged", "{v}");
    assert_eq!(v["evaluation"], "jit");
    assert_eq!(v["valid"], true, "{v}");
    let cg = matrix(&v["compliance"]);
    let tol = v["tol"].as_f64().expect("tol");
    let rel = stated_distance(&cg, &block, |_, _| true);
    assert!(rel <= tol, "{rel} > {tol}");
}
