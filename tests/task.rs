//! `regulate --task FILE` (docs/cli.md, "Directions and bounds"): directional
//! compliances dᵀ C_g d as equalities, bounds on them and on the largest compliance in a
//! plane, kept as constraints by the regulation's active-set machinery.
//!
//! Every answer is re-solved by `graspc compliance` at the k_q and σ the regulation
//! printed, and the terms are recomputed here from that C_g with their own arithmetic
//! (a Gram–Schmidt plane basis and the 2×2 characteristic polynomial), independent of
//! the runtime's.
//!
//! The bounds' gradients are assembled from the exact outer derivative dC_g/dp that the
//! objective's Jacobian uses (checked against re-solved finite differences in
//! tests/outer_derivative.rs and the engine's own Jacobian test) and from the terms'
//! derivatives along dC, which the runtime's unit tests check against differences of the
//! terms (including the one-sided derivative at a repeated eigenvalue); this file checks
//! what the loop does with them.

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

use serde_json::Value;

use cli::{graspc, json, stderr, tmp};

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p.to_str().expect("utf-8").to_string()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(",")
}

/// C_g (row-major rows) re-solved by `graspc compliance` at the answer's k_q and σ.
fn resolved(model: &str, out: &Value) -> Vec<Vec<f64>> {
    let kq = floats(&out["state"]["kq"]);
    let sigma = floats(&out["state"]["sigma"]);
    let o = graspc(&[
        "compliance",
        model,
        "--kq",
        &list(&kq),
        "--sigma",
        &list(&sigma),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    json(&o)["compliance"]
        .as_array()
        .expect("rows")
        .iter()
        .map(floats)
        .collect()
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// xᵀ B y for the translational block B = C[0..3][0..3] (pinch3d's u = position, then
/// rotation).
fn quad(c: &[Vec<f64>], x: &[f64; 3], y: &[f64; 3]) -> f64 {
    let mut s = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            s += x[i] * 0.5 * (c[i][j] + c[j][i]) * y[j];
        }
    }
    s
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = dot(&a, &a).sqrt();
    a.map(|x| x / l)
}

/// dᵀ B d.
fn along(c: &[Vec<f64>], d: [f64; 3]) -> f64 {
    let d = unit(d);
    quad(c, &d, &d)
}

/// The largest eigenvalue of B projected onto the plane ⊥ n: a basis by Gram–Schmidt of
/// two coordinate axes against n, the 2×2 P = Eᵀ B E and
/// the larger root of λ² − tr P λ + det P.
fn across(c: &[Vec<f64>], n: [f64; 3]) -> f64 {
    let n = unit(n);
    let gs = |v: [f64; 3], against: &[[f64; 3]]| {
        let mut w = v;
        for a in against {
            let p = dot(&w, a);
            for k in 0..3 {
                w[k] -= p * a[k];
            }
        }
        unit(w)
    };
    // the first two coordinate axes not nearly parallel to n (|component| < 0.9)
    let axes: Vec<[f64; 3]> = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        .into_iter()
        .filter(|a| dot(a, &n).abs() < 0.9)
        .collect();
    let e1 = gs(axes[0], &[n]);
    let e2 = gs(axes[1], &[n, e1]);
    let (a, b, d) = (quad(c, &e1, &e1), quad(c, &e1, &e2), quad(c, &e2, &e2));
    let (tr, det) = (a + d, a * d - b * b);
    0.5 * (tr + (tr * tr - 4.0 * det).sqrt())
}

fn regulate(dir: &Path, name: &str, task: &str) -> (std::process::Output, Value) {
    let f = write(dir, name, task);
    let o = graspc(&["regulate", "pinch3d", "--task", &f, "--json"]);
    let v = json(&o);
    (o, v)
}

/// The issue's case on pinch3d: one equality (0.25 mm/N along z, the start's 0.20) and two bounds (x at
/// most 3.5 mm/N, the largest compliance across z at most 4.2 mm/N). The equality is
/// met to the regulation's tolerance (its relative residual ≤ tol = 1e-10, the runtime's
/// default for a task without printed digits), both bounds hold at the re-solved C_g
/// (to 1e-9 relative: the loop's feasibility tolerance, a relative 1e-9 of the bound's
/// scaled form, plus the ≈1e-12 agreement of two solves of the same equilibrium), and
/// the bound on x is the one the answer sits on: without the bounds the same equality
/// ends with x above 3.5 (so the bound had to act), and with them x is within 1e-6 of
/// 3.5 (the relative slack at which the loop counts a bound active) and reported active.
#[test]
fn equality_with_two_bounds_on_pinch3d() {
    let dir = tmp("task", "pinch3d");
    let (o, out) = regulate(
        &dir,
        "t.json",
        r#"[{"direction": "z", "compliance": 0.25},
            {"direction": "x", "max": 3.5},
            {"plane_normal": "z", "max": 4.2}]"#,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(out["stop_reason"], "converged");
    let c = resolved("pinch3d", &out);
    let z = along(&c, [0.0, 0.0, 1.0]);
    assert!((z - 0.25).abs() <= 1e-10 * 0.25 + 1e-12, "z: {z}");
    let x = along(&c, [1.0, 0.0, 0.0]);
    assert!(x <= 3.5 * (1.0 + 1e-9), "x: {x}");
    let p = across(&c, [0.0, 0.0, 1.0]);
    assert!(p <= 4.2 * (1.0 + 1e-9), "plane: {p}");
    let task = out["task"].as_array().expect("task list");
    assert_eq!(task.len(), 3);
    assert_eq!(task[0]["kind"], "compliance");
    assert_eq!(task[0]["target"], 0.25);
    assert!(task[0].get("active").is_none());
    assert_eq!(task[1]["kind"], "max");
    assert_eq!(task[1]["bound"], 3.5);
    assert_eq!(task[1]["active"], true, "{}", task[1]);
    assert!((3.5 - x) <= 1e-6 * 3.5, "x: {x}");
    assert_eq!(task[2]["active"], false, "{}", task[2]);
    assert_eq!(floats(&task[2]["plane_normal"]), vec![0.0, 0.0, 1.0]);
    // the reported values are those of the printed C_g (the same arithmetic on the same
    // numbers up to the order of a few sums: 1e-13 relative)
    for (t, want) in task.iter().zip([z, x, p]) {
        let a = t["achieved"].as_f64().expect("achieved");
        assert!((a - want).abs() <= 1e-12 * want, "{t}: {want}");
    }
    // without the bounds, the equality alone ends above x = 3.5
    let (o, free) = regulate(
        &dir,
        "eq.json",
        r#"[{"direction": "z", "compliance": 0.25}]"#,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let xf = along(&resolved("pinch3d", &free), [1.0, 0.0, 0.0]);
    assert!(xf > 3.5 * (1.0 + 1e-3), "x without the bound: {xf}");
}

/// A bound that decides the answer: an equality x = 4.0 mm/N that the bound x ≤ 3.5
/// forbids. The answer is the constrained minimiser, on the bound: x = 3.5 within 1e-6
/// relative below (the loop stops at a stationary point once the bound blocks the
/// descent, which it counts from a relative slack of 1e-6) and at most 1e-9 above (the
/// feasibility tolerance); the stop says the target is unreachable and names the bound.
/// Without the bound, x = 4.0 is reached (to the default tolerance 1e-10), which
/// violates it.
#[test]
fn a_bound_becomes_active() {
    let dir = tmp("task", "active");
    let (o, out) = regulate(
        &dir,
        "t.json",
        r#"[{"direction": "x", "compliance": 4.0}, {"direction": [2, 0, 0], "max": 3.5}]"#,
    );
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    assert_eq!(out["stop_reason"], "stationary_on_constraints");
    let x = along(&resolved("pinch3d", &out), [1.0, 0.0, 0.0]);
    assert!(
        (3.5 * (1.0 - 1e-6)..=3.5 * (1.0 + 1e-9)).contains(&x),
        "x: {x}"
    );
    assert_eq!(out["task"][1]["active"], true);
    assert_eq!(floats(&out["task"][1]["direction"]), vec![1.0, 0.0, 0.0]);
    let binding: Vec<&str> = out["binding_constraints"]
        .as_array()
        .expect("list")
        .iter()
        .map(|s| s.as_str().expect("name"))
        .collect();
    assert!(binding.contains(&"task term 1: bound"), "{binding:?}");
    // the reported residual is the equality's relative miss, |3.5 − 4| / 4
    let rc = out["compliance_residual"].as_f64().expect("residual");
    assert!((rc - 0.125).abs() <= 1e-6, "{rc}");
    let (o, free) = regulate(
        &dir,
        "eq.json",
        r#"[{"direction": "x", "compliance": 4.0}]"#,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let xf = along(&resolved("pinch3d", &free), [1.0, 0.0, 0.0]);
    assert!((xf - 4.0).abs() <= 1e-10 * 4.0 + 1e-12, "{xf}");
}

/// The plane bound along an oblique normal: the reported largest compliance across
/// n = (0.3, 0.1, 1) equals the independent eigenvalue of the re-solved C_g's
/// projection (1e-12 relative: both are a few dozen flops on the same numbers), and the
/// bound 3.0 mm/N, below the start's (≈ 4.1), holds and is active (a bound alone only
/// moves the grasp until it holds, so the answer stops on it).
#[test]
fn plane_bound_by_an_independent_eigenvalue() {
    let dir = tmp("task", "plane");
    let (o, out) = regulate(
        &dir,
        "t.json",
        r#"[{"plane_normal": [0.3, 0.1, 1.0], "max": 3.0}]"#,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let c = resolved("pinch3d", &out);
    let p = across(&c, [0.3, 0.1, 1.0]);
    let a = out["task"][0]["achieved"].as_f64().expect("achieved");
    assert!((a - p).abs() <= 1e-12 * p, "{a} vs {p}");
    assert!(p <= 3.0 * (1.0 + 1e-9), "{p}");
    assert_eq!(out["task"][0]["active"], true);
    // the start's value is above the bound (so it is the bound that moved the grasp)
    let start = graspc(&["compliance", "pinch3d", "--json"]);
    let c0: Vec<Vec<f64>> = json(&start)["compliance"]
        .as_array()
        .expect("rows")
        .iter()
        .map(floats)
        .collect();
    assert!(across(&c0, [0.3, 0.1, 1.0]) > 3.5);
}

/// Bad task files: a clear error naming the file and the term, a non-zero exit, no
/// answer.
#[test]
fn bad_task_files_are_named() {
    let dir = tmp("task", "bad");
    for (text, says) in [
        (r#"{"direction": "x"}"#, "a JSON list of terms"),
        (r#"[]"#, "no terms"),
        (
            r#"[{"direction": "x", "compliance": 1, "speed": 2}]"#,
            "unknown key `speed`",
        ),
        (
            r#"[{"direction": "w", "compliance": 1}]"#,
            "`w` is not one of x, y, z",
        ),
        (
            r#"[{"direction": [0, 0, 0], "max": 1}]"#,
            "the vector is zero",
        ),
        (r#"[{"direction": [1, 0], "max": 1}]"#, "expected 3 numbers"),
        (r#"[{"direction": "x", "max": -1}]"#, "must be a number > 0"),
        (
            r#"[{"direction": "x", "max": 1, "min": 0.5}]"#,
            "exactly one of",
        ),
        (
            r#"[{"plane_normal": "z", "compliance": 1}]"#,
            "takes a bound",
        ),
        (
            r#"[{"plane_normal": "z", "max": 1, "rotational": 1}]"#,
            "true or false",
        ),
    ] {
        let f = write(&dir, "t.json", text);
        let o = graspc(&["regulate", "pinch3d", "--task", &f]);
        let e = stderr(&o);
        assert!(!o.status.success(), "{text}");
        assert!(e.contains(says) && e.contains("t.json"), "{text}: {e}");
        assert!(!e.contains("panicked"), "{e}");
    }
    // neither a target nor a task
    let o = graspc(&["regulate", "pinch3d"]);
    assert!(!o.status.success());
}
