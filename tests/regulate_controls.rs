//! `regulate`'s controls: `--tol` (and its default from the target's printed digits),
//! `--max-iter`, `--sigma-start`, `-v` and the JSON `history`.

use std::process::{Command, Output};

fn graspc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("graspc runs")
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).expect("JSON on stdout")
}

/// VI-A's target (46) for k_q = 350, typed with 4 significant digits after the point.
const VI_A_4_DIGITS: &str = "7.1929,5.4196,0.0115,0,0.1429,0";

fn kq(v: &serde_json::Value) -> Vec<f64> {
    serde_json::from_value(v["state"]["kq"].clone()).expect("kq")
}

#[test]
fn a_rounded_target_is_reached_within_tol() {
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        VI_A_4_DIGITS,
        "--vary",
        "kq",
        "--tol",
        "1e-3",
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = json(&o);
    assert_eq!(v["converged"], true);
    assert_eq!(v["stop_reason"], "converged");
    assert_eq!(v["tol"], 1e-3);
    assert!(v["compliance_residual"].as_f64().expect("residual") <= 1e-3);
    // the entries are rounded by ≤ 5e-5 (relative ≤ 4e-3 on C33 = 0.0115): C ∝ 1/k_q to
    // first order at zero preload, so k_q is determined to ≈ 350 · 4e-3 ≈ 1.5 in the
    // worst entry and much better by the 7.19 and 5.42 entries (≈ 350 · 7e-6); 0.5 is
    // the acceptance the issue sets
    for k in kq(&v) {
        assert!((k - 350.0).abs() < 0.5, "k_q = {k}");
    }
    // the loop does not stop at the first state within tol but at the closest one: the
    // history's last residual is the smallest
    let h = v["history"].as_array().expect("history");
    assert!(h.len() >= 2);
    let res: Vec<f64> = h
        .iter()
        .map(|e| e["compliance_residual"].as_f64().expect("residual"))
        .collect();
    let last = *res.last().expect("last");
    assert!(res.iter().all(|&r| r >= last));
    assert!(res.iter().filter(|&&r| r <= 1e-3).count() >= 2, "{res:?}");
    for (i, e) in h.iter().enumerate() {
        assert_eq!(e["iteration"].as_u64(), Some(i as u64));
        assert!(e["trust_radius"].as_f64().expect("radius") > 0.0);
    }
}

#[test]
fn the_default_tolerance_comes_from_the_printed_digits() {
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        VI_A_4_DIGITS,
        "--vary",
        "kq",
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = json(&o);
    let tol = v["tol"].as_f64().expect("tol");
    // half a unit in the 4th decimal, 5e-5, on C11, C22, C33, C13 (twice) against
    // ‖C‖ in the default W_c (C33 ×L², C13 ×L with L the model's length): between the
    // unweighted 1.2e-5 (δ ‖(1,1,1,√2)‖ / ‖C‖_F, ‖C‖_F ≈ 9.0) and the L² ratio of C33
    // alone (5e-5 / 0.0115 = 4.3e-3)
    assert!(tol > 1.2e-5 && tol < 4.4e-3, "tol = {tol}");
    for k in kq(&v) {
        assert!((k - 350.0).abs() < 0.5, "k_q = {k}");
    }
    // an exact match asked for: the rounded target is not reachable exactly
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        VI_A_4_DIGITS,
        "--vary",
        "kq",
        "--tol",
        "1e-10",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(4));
    assert_eq!(json(&o)["stop_reason"], "stationary");
}

#[test]
fn max_iter_reports_the_iteration_limit_with_the_best_state() {
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        VI_A_4_DIGITS,
        "--vary",
        "kq",
        "--max-iter",
        "1",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(3));
    let v = json(&o);
    assert_eq!(v["converged"], false);
    assert_eq!(v["stop_reason"], "iteration_limit");
    assert_eq!(v["outer_iterations"], 1);
    // the answer is the better of the start (k_q = 300) and the one trial point
    let h = v["history"].as_array().expect("history");
    assert_eq!(h.len(), 2);
    let r0 = h[0]["compliance_residual"].as_f64().expect("r0");
    let r = v["compliance_residual"].as_f64().expect("r");
    assert!(r <= r0);
    assert_eq!(h[1]["compliance_residual"].as_f64(), Some(r));
    assert!(kq(&v).iter().all(|&k| k != 300.0));
}

#[test]
fn verbose_prints_one_line_per_iteration() {
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        VI_A_4_DIGITS,
        "--vary",
        "kq",
        "-v",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0));
    let n = json(&o)["history"].as_array().expect("history").len();
    let err = String::from_utf8_lossy(&o.stderr);
    let lines: Vec<&str> = err.lines().filter(|l| l.contains("iter ")).collect();
    assert_eq!(lines.len(), n, "{err}");
    for (i, l) in lines.iter().enumerate() {
        assert!(l.contains(&format!("iter {i:>3}")), "{l}");
        for word in ["residual", "radius", "bounds", "constraints"] {
            assert!(l.contains(word), "{l}");
        }
    }
    // without -v, nothing per iteration
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        VI_A_4_DIGITS,
        "--vary",
        "kq",
        "--json",
    ]);
    assert!(!String::from_utf8_lossy(&o.stderr).contains("iter "));
}

#[test]
fn sigma_start_and_bad_values() {
    // starting from the VI-B answer's σ changes the start state
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        VI_A_4_DIGITS,
        "--vary",
        "kq",
        "--sigma-start=0.1,0,0",
        "--max-iter",
        "0",
        "--json",
    ]);
    let v = json(&o);
    let s: Vec<f64> = serde_json::from_value(v["state"]["sigma"].clone()).expect("sigma");
    assert_eq!(s, vec![0.1, 0.0, 0.0]);
    for (bad, option) in [
        ("--tol=-1", "--tol"),
        ("--tol=nan", "--tol"),
        ("--sigma-start=1,2", "sigma"),
    ] {
        let o = graspc(&[
            "regulate",
            "rrr2d",
            "--target",
            VI_A_4_DIGITS,
            "--vary",
            "kq",
            bad,
        ]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(option), "{bad}: {err}");
    }
}
