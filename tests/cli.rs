//! The `graspc` binary end to end: JSON output, exit statuses, one-sentence errors, the
//! interpreted path for a model that was not compiled in.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn graspc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("graspc runs")
}

fn json(o: &Output) -> serde_json::Value {
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(!s.contains("NaN"), "non-finite value in output: {s}");
    let v: serde_json::Value =
        serde_json::from_str(&s).unwrap_or_else(|e| panic!("not JSON ({e}): {s}"));
    no_null_but_documented(&v, "", &s);
    v
}

/// serde_json writes a non-finite number as null: a null is allowed only where the
/// output documents one (a contact's friction data when the model declares no μ, or
/// when the contact does not push).
fn no_null_but_documented(v: &serde_json::Value, key: &str, all: &str) {
    match v {
        serde_json::Value::Null => assert!(
            matches!(key, "friction_coefficient" | "friction_usage"),
            "null (non-finite?) value at `{key}` in output: {all}"
        ),
        serde_json::Value::Array(a) => a.iter().for_each(|x| no_null_but_documented(x, key, all)),
        serde_json::Value::Object(m) => m
            .iter()
            .for_each(|(k, x)| no_null_but_documented(x, k, all)),
        _ => {}
    }
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

fn matrix(v: &serde_json::Value) -> Vec<Vec<f64>> {
    serde_json::from_value(v.clone()).expect("nested rows")
}

#[test]
fn compliance_json_has_the_documented_fields() {
    let o = graspc(&["compliance", "rrr2d", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["converged"], true);
    assert_eq!(v["evaluation"], "compiled");
    for f in ["u", "f", "tau", "q", "eta", "w", "kq", "sigma"] {
        assert!(v["state"][f].is_array(), "state.{f}");
    }
    let c = matrix(&v["compliance"]);
    assert_eq!(c.len(), 3);
    // exact value: the unloaded C11 = 503/60 (closed form derived in tests/compliance.rs;
    // the paper's (43) prints it truncated, 8.38); JSON carries full precision, so the
    // tolerance is rounding only (1e-12 relative, see the closed-form test for the bound)
    assert!((c[0][0] - 503.0 / 60.0).abs() <= 1e-12 * 503.0 / 60.0);
    assert!(v["equilibrium_residual"].as_f64().expect("number") < 1e-9);
}

#[test]
fn a_model_directory_that_was_not_compiled_in_runs_through_the_jit_with_the_same_answer() {
    let dir = tmp("myhand").join("myhand");
    std::fs::create_dir_all(&dir).expect("dir");
    for f in ["model.toml", "rrr2d.urdf"] {
        std::fs::copy(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("models/rrr2d")
                .join(f),
            dir.join(f),
        )
        .expect("copy");
    }
    let d = dir.to_str().expect("utf-8 path");
    let a = json(&graspc(&[
        "compliance",
        d,
        "--kq",
        "350",
        "--sigma=-0.3,0.1,0.2",
        "--json",
    ]));
    let b = json(&graspc(&[
        "compliance",
        "rrr2d",
        "--kq",
        "350",
        "--sigma=-0.3,0.1,0.2",
        "--json",
    ]));
    // the model directory runs compiled at load time (the JIT), not the binary's code
    assert_eq!(a["evaluation"], "jit");
    assert_eq!(b["evaluation"], "compiled");
    let (ca, cb) = (matrix(&a["compliance"]), matrix(&b["compliance"]));
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (ca[i][j] - cb[i][j]).abs() <= 1e-10 * cb[0][0].abs(),
                "C[{i}][{j}]: {} vs {}",
                ca[i][j],
                cb[i][j]
            );
        }
    }
}

#[test]
fn bad_values_are_usage_errors_with_one_sentence() {
    for (args, needle) in [
        (vec!["compliance", "rrr2d", "--kq", "nan"], "--kq"),
        (
            vec!["compliance", "rrr2d", "--kq", "1,2"],
            "expected 6 values",
        ),
        (vec!["compliance", "rrr2d", "--kq", "-5"], "positive"),
        (vec!["compliance", "rrr2d", "--sigma", "1"], "--sigma"),
        (vec!["compliance", "rrr2d", "--w", "1,2,inf"], "--w"),
        (vec!["compliance", "no_such_model"], "unknown model"),
        (
            vec!["regulate", "rrr2d", "--target", "1,2,3"],
            "expected 6 values",
        ),
        (
            vec![
                "regulate",
                "rrr2d",
                "--target",
                "8,6,0.01,0,0.16,0",
                "--vary",
                "stiffness",
            ],
            "--vary",
        ),
        (
            vec!["regulate", "rrr2d", "--target", "-8,6,0.01,0,0.16,0"],
            "positive definite",
        ),
        (vec!["compliance"], "MODEL"),
        (
            vec![
                "regulate",
                "rrr2d",
                "--target",
                "8,6,0.01,0,0.16,0",
                "--weights",
                "bogus",
            ],
            "--weights",
        ),
    ] {
        let o = graspc(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(
            e.contains(needle),
            "{args:?}: stderr `{e}` does not mention `{needle}`"
        );
        assert!(o.stdout.is_empty(), "{args:?}: printed an answer");
    }
}

#[test]
fn eval_reports_a_state_file_with_a_missing_field() {
    let d = tmp("state");
    let f = d.join("state.json");
    std::fs::write(&f, r#"{"u": [0, 50, 0], "f": [0, 0, 0, 0]}"#).expect("write");
    let o = graspc(&["eval", "rrr2d", "--state", f.to_str().expect("path")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("state.json") && stderr(&o).contains("tau"),
        "{}",
        stderr(&o)
    );
    std::fs::write(&f, r#"{"u": [0, 50, 0], "f": [0, 0, 0, 0], "tau": [0,0,0,0,0,0], "q": [0,0,0,0,0,0], "eta": [0,0,0], "w": [0,0,0], "kq": [300,300,300,300,300], "sigma": [0,0,0]}"#).expect("write");
    let o = graspc(&["eval", "rrr2d", "--state", f.to_str().expect("path")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("kq") && stderr(&o).contains("expected 6"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn eval_prints_residual_jacobians_blocks_and_compliance() {
    let o = graspc(&[
        "eval",
        "rrr2d",
        "--state",
        "docs/examples/rrr2d-state-kq350.json",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["residual"].as_array().map(Vec::len), Some(22));
    assert_eq!(matrix(&v["phi_d"]).len(), 22);
    assert_eq!(matrix(&v["phi_i"])[0].len(), 12);
    for b in [
        "grasp_matrix",
        "hand_jacobian",
        "u_g",
        "q_g",
        "u_j",
        "q_j",
        "d_kq",
    ] {
        assert!(v["blocks"][b].is_array(), "block {b}");
    }
}

#[test]
fn regulate_reachable_unreachable_and_forced() {
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        "docs/examples/rrr2d-target-kq350.json",
        "--vary",
        "kq",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["converged"], true);
    // the file is the paper's (46) target, C_g at k_q = 350, written at full precision:
    // check it against the closed form [1007/140, 764049/140980, 1007/87500, 0, 1/7, 0]
    // (tests/compliance.rs) so that this test's oracle is not graspc's own output
    let file: Vec<Vec<f64>> = serde_json::from_str(
        &std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/examples/rrr2d-target-kq350.json"),
        )
        .expect("example target"),
    )
    .expect("nested rows");
    let exact = [
        [1007.0 / 140.0, 0.0, 1.0 / 7.0],
        [0.0, 764049.0 / 140980.0, 0.0],
        [1.0 / 7.0, 0.0, 1007.0 / 87500.0],
    ];
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (file[i][j] - exact[i][j]).abs() <= 1e-14 * 7.2,
                "({i}, {j})"
            );
        }
    }
    // k_q = 350 comes back, at the paper's printing unit 0.01
    for k in v["state"]["kq"].as_array().expect("kq") {
        assert!((k.as_f64().expect("number") - 350.0).abs() <= 0.01);
    }
    for f in [
        "target",
        "compliance_residual",
        "outer_iterations",
        "inner_iterations",
    ] {
        assert!(!v[f].is_null(), "{f}");
    }
    // VI-A, the paper's printed (45) as the target: out of reach of k_q alone (the
    // paper: "the method converges to a minimum ... hitting the boundary limits")
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        "56.15,3.64,0.03,0,1.07,0",
        "--vary",
        "kq",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["converged"], false);
    assert!(
        v["stop_reason"]
            .as_str()
            .expect("reason")
            .starts_with("stationary")
    );
    assert!(stderr(&o).contains("not reachable"));
    // the paper's (46) target in exact form (closed form of tests/compliance.rs, k = 350:
    // [1007/140, 764049/140980, 1007/87500, 0, 1/7, 0] at 17 digits) is reached and
    // k_q = 350 comes back (the paper prints 350; its printing unit is 0.01)
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        "7.192857142857143,5.419555965385161,0.011508571428571429,0,0.14285714285714285,0",
        "--vary",
        "kq",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for k in json(&o)["state"]["kq"].as_array().expect("kq") {
        assert!((k.as_f64().expect("number") - 350.0).abs() <= 0.01);
    }
    // regression (graspc's own behaviour, not an oracle): the same target rounded to 6
    // significant digits is slightly out of reach; the closest reachable state is a
    // stationary point (exit 4), not a failure (exit 3)
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        "7.19286,5.41956,0.0115086,0,0.142857,0",
        "--vary",
        "kq",
        "--tol",
        "1e-10",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    assert_eq!(json(&o)["stop_reason"], "stationary");
    // the paper's W_c = I from the command line: VI-A stops on the bounds of (47),
    // k_q = [200, 200, 400, 200, 200, 400], with C_g = (47) = [12.55, 6.31, 0.01, 0,
    // 0.25, 0] within the paper's printing unit 0.01 (truncated figures)
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        "56.15,3.64,0.03,0,1.07,0",
        "--vary",
        "kq",
        "--weights",
        "identity",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["stop_reason"], "stationary_on_bounds");
    let kq: Vec<f64> = serde_json::from_value(v["state"]["kq"].clone()).expect("kq");
    assert_eq!(kq, vec![200.0, 200.0, 400.0, 200.0, 200.0, 400.0]);
    let c = matrix(&v["compliance"]);
    for ((i, j), p) in [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]
        .iter()
        .zip([12.55, 6.31, 0.01, 0.0, 0.25, 0.0])
    {
        assert!(
            (c[*i][*j] - p).abs() <= 0.01,
            "C{}{} = {}",
            i + 1,
            j + 1,
            c[*i][*j]
        );
    }
    // a non-symmetric target needs --force
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        "tests/data/nonsymmetric-target.json",
        "--vary",
        "kq",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not symmetric"), "{}", stderr(&o));
    // the library's advice names its argument (`force`); the command line names the flag
    assert!(
        stderr(&o).contains("(set --force to regulate towards it anyway)"),
        "{}",
        stderr(&o)
    );
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        "tests/data/nonsymmetric-target.json",
        "--vary",
        "kq",
        "--force",
        "--json",
    ]);
    assert!(stderr(&o).contains("warning"), "{}", stderr(&o));
    assert!(
        matches!(o.status.code(), Some(0) | Some(4)),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_model_error_names_file_field_and_line() {
    let d = tmp("badmodel").join("bad");
    std::fs::create_dir_all(&d).expect("dir");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/rrr2d");
    std::fs::copy(src.join("rrr2d.urdf"), d.join("rrr2d.urdf")).expect("copy");
    let text = std::fs::read_to_string(src.join("model.toml"))
        .expect("read")
        .replace("kq_max = 400.0", "kq_max = 100.0");
    std::fs::write(d.join("model.toml"), text).expect("write");
    let o = graspc(&["compliance", d.to_str().expect("path")]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("model.toml") && e.contains("stiffness.kq_min[0]") && e.contains("line"),
        "{e}"
    );
    assert_eq!(e.trim().lines().count(), 1, "more than one line: {e}");
}

#[test]
fn numerical_failures_are_named_with_status_3() {
    // a grasp with (almost) no contact stiffness does not hold the object
    let d = tmp("singular").join("limp");
    std::fs::create_dir_all(&d).expect("dir");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/rrr2d");
    std::fs::copy(src.join("rrr2d.urdf"), d.join("rrr2d.urdf")).expect("copy");
    let text = std::fs::read_to_string(src.join("model.toml"))
        .expect("read")
        .replace("stiffness = 10.0", "stiffness = 1e-20");
    std::fs::write(d.join("model.toml"), text).expect("write");
    let o = graspc(&["compliance", d.to_str().expect("path"), "--json"]);
    assert_eq!(o.status.code(), Some(3));
    let e = stderr(&o);
    assert!(
        e.contains("singular") && e.contains("rcond") && e.contains("u_x"),
        "{e}"
    );
    // under --json the failure is a JSON error object on stdout (docs/cli.md, exit statuses)
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON error on stdout");
    assert_eq!(v["error"]["kind"], "singular", "{v}");
    assert_eq!(v["error"]["exit_status"], 3, "{v}");
    // a squeeze far beyond the hand's range: no equilibrium, residual per row group
    let o = graspc(&["compliance", "rrr2d", "--sigma=100,100,100", "--kq", "200"]);
    assert_eq!(o.status.code(), Some(3));
    let e = stderr(&o);
    assert!(
        e.contains("did not converge") && e.contains("τ − Jᵀf"),
        "{e}"
    );
}

#[test]
fn paper_json_has_absolute_differences_where_the_paper_prints_zero() {
    let o = graspc(&["paper", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["pass"], true);
    let rows = v["planar"]["rows"].as_array().expect("rows");
    for r in rows {
        let kind = r["difference_kind"].as_str().expect("kind");
        assert!(kind == "absolute" || kind == "value", "{kind}");
        assert!(!r["tolerance_source"].as_str().expect("source").is_empty());
        if r["paper"].as_f64() == Some(0.0) {
            assert_eq!(kind, "absolute");
            let d = r["difference"].as_f64().expect("a number, not NaN");
            assert!(
                d <= 1.0,
                "{}: difference {d} where the paper prints 0",
                r["quantity"]
            );
            assert!(r["relative_difference"].is_null());
        }
        let status = r["status"].as_str().expect("status");
        assert!(["pass", "fail", "expected_to_differ"].contains(&status));
    }
    assert!(
        v["planar"]["vi_c_solutions"]
            .as_array()
            .expect("solutions")
            .len()
            >= 2
    );
    assert!(v["planar"]["vi_b"]["verdict"].is_string());
}

/// `graspc bench MODEL --json`: the documented keys, every timing positive and finite, the
/// median never below the minimum; an unknown model is a named error (exit ≠ 0).
#[test]
fn bench_json_has_positive_finite_timings() {
    for model in ["rrr2d", "pinch3d"] {
        let o = graspc(&["bench", model, "--json"]);
        assert!(o.status.success(), "bench {model}: {}", stderr(&o));
        let v = json(&o);
        assert_eq!(v["model"], model);
        assert_eq!(v["evaluation"], "compiled");
        let num = |k: &str| {
            v[k].as_f64()
                .unwrap_or_else(|| panic!("bench {model}: `{k}` missing or not a number: {v}"))
        };
        for k in ["kernel_ns_min", "kernel_ns_median", "solve_us_median"] {
            let x = num(k);
            assert!(x.is_finite() && x > 0.0, "bench {model}: {k} = {x}");
        }
        assert!(num("kernel_ns_median") >= num("kernel_ns_min"));
    }
    let o = graspc(&["bench", "no_such_model", "--json"]);
    assert!(!o.status.success());
    // the shipped model with the compiled code bypassed: its files, compiled now or
    // interpreted
    for (ev, compile) in [("jit", true), ("interpreted", false)] {
        let o = graspc(&["bench", "rrr2d", "--evaluation", ev, "--json"]);
        assert!(
            o.status.success(),
            "bench --evaluation {ev}: {}",
            stderr(&o)
        );
        let v = json(&o);
        assert_eq!(v["evaluation"], ev);
        let ms = v["jit_compile_ms"].as_f64();
        assert_eq!(ms.is_some(), compile, "jit_compile_ms with {ev}: {v}");
        assert!(ms.is_none_or(|x| x.is_finite() && x > 0.0));
    }
    // a directory that is not compiled in has no compiled code to time
    let dir = tmp("bench_compiled");
    let copy = dir.join("mine");
    std::fs::create_dir_all(&copy).expect("dir");
    for f in ["model.toml", "rrr2d.urdf"] {
        let src = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("models/rrr2d")
            .join(f);
        std::fs::copy(src, copy.join(f)).expect("copy");
    }
    let d = copy.to_str().expect("utf-8 path");
    let o = graspc(&["bench", d, "--evaluation", "compiled", "--json"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("not compiled into this binary"),
        "{}",
        stderr(&o)
    );
}
