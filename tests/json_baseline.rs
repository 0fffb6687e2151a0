//! The CLI's JSON against a baseline frozen before the architecture move (issue 24): the
//! move must keep every behaviour, so the same commands must print the same keys and
//! structure, and the same numbers to within rounding.
//!
//! This is a regression check, labelled as one: the expected files under
//! `tests/data/json-baseline/` were written by graspc itself (`GRASPC_FREEZE_BASELINE=1
//! cargo test --release --test json_baseline` re-freezes them), and they are trusted
//! because every figure in them is checked against an independent source by the other
//! tests (the paper, CasADi, closed forms, re-solved equilibria). What this test adds is
//! that a restructuring cannot change any of them unnoticed.
//!
//! Rules of the comparison:
//! - Objects have the same keys (after the renames in [`RENAMES`], the deprecation list of
//!   the move, and beside the keys later features add, [`ADDED`]), arrays the same
//!   lengths, and every leaf the same JSON type.
//! - Strings, booleans and nulls are equal. Keys that count (`iterations`, `exit_status`,
//!   …) are equal exactly: a restructuring that changes an iteration count changed the
//!   algorithm.
//! - Other numbers agree to `REL` of the largest magnitude in their innermost array (a
//!   matrix counts as one array): the solvers' answers are determined to rounding times the
//!   problem's condition (κ(Φ_d*) ≲ 1e5 on the shipped grasps, so ~1e-11 relative) and a
//!   regulation stops within its tolerance on a path a reordered sum can move by as much
//!   again; 1e-8 bounds both with a margin, and is far below the least digit any paper
//!   value is checked at.
//! - Timings (keys naming a time) are not compared.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

/// Relative agreement of numbers (see the module's rules).
const REL: f64 = 1e-8;

/// Keys renamed since the freeze: (old, new). Empty until the move renames one.
const RENAMES: &[(&str, &str)] = &[];

/// Keys features added after the move, which the frozen output cannot have: (the key,
/// the feature). Every frozen key must still be there.
const ADDED: &[(&str, &str)] = &[
    (
        "stiffness",
        "regulate reports K_g beside C_g (--target-stiffness)",
    ),
    (
        "target_form",
        "regulate says whether its target is C_g or K_g",
    ),
    (
        "metric",
        "regulate names the distance it minimised (--metric)",
    ),
    (
        "metric_distance",
        "regulate reports the distance reached in that metric",
    ),
    (
        "sigma_actual",
        "the actual synergies z = σ − c_σ ⊙ η of a model with soft synergies (absent for rigid ones)",
    ),
    (
        "task",
        "regulate reports each term of --task (directions and bounds) at the answer",
    ),
];

/// The commands whose JSON is frozen: (file name, arguments after `graspc`).
fn cases() -> Vec<(&'static str, Vec<&'static str>)> {
    vec![
        ("compliance-rrr2d", vec!["compliance", "rrr2d", "--json"]),
        (
            "compliance-rrr2d-kq350",
            vec!["compliance", "rrr2d", "--kq", "350", "--json"],
        ),
        (
            "compliance-rrr2d_palm",
            vec!["compliance", "rrr2d_palm", "--json"],
        ),
        (
            "compliance-pinch3d",
            vec!["compliance", "pinch3d", "--json"],
        ),
        (
            "compliance-pinch3d-load",
            vec!["compliance", "pinch3d", "--w", "0,0,-30,0,0,0", "--json"],
        ),
        (
            "compliance-dlr_hit_ii",
            vec!["compliance", "dlr_hit_ii", "--json"],
        ),
        (
            "eval-rrr2d",
            vec![
                "eval",
                "rrr2d",
                "--state",
                "docs/examples/rrr2d-state-kq350.json",
                "--json",
            ],
        ),
        ("fk-pinch3d", vec!["fk", "pinch3d", "--json"]),
        (
            "regulate-rrr2d-kq",
            vec![
                "regulate",
                "rrr2d",
                "--target",
                "docs/examples/rrr2d-target-kq350.json",
                "--vary",
                "kq",
                "--json",
            ],
        ),
        (
            "regulate-rrr2d-vi-c",
            vec![
                "regulate",
                "rrr2d",
                "--target",
                "56.15,3.64,0.03,0,1.07,0",
                "--vary",
                "kq,sigma",
                "--json",
            ],
        ),
        (
            "regulate-rrr2d-sigma-unreachable",
            vec![
                "regulate",
                "rrr2d",
                "--target",
                "docs/examples/rrr2d-target-kq350.json",
                "--vary",
                "sigma",
                "--json",
            ],
        ),
        (
            "sweep-rrr2d",
            vec!["sweep", "rrr2d", "--grid", "sigma1=0:0.3:4", "--jobs", "1"],
        ),
        ("example-dlr-hit", vec!["example", "--json"]),
        ("paper", vec!["paper", "--json"]),
        (
            "error-kq-start",
            vec![
                "regulate",
                "rrr2d",
                "--target",
                "docs/examples/rrr2d-target-kq350.json",
                "--vary",
                "kq",
                "--kq-start",
                "1000",
                "--json",
            ],
        ),
    ]
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The command's JSON: one value, or an array of the JSON lines it printed (`sweep`).
fn run(args: &[&str]) -> (Value, Option<i32>) {
    let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("run graspc");
    let text = String::from_utf8(o.stdout).expect("UTF-8 output");
    let v = serde_json::from_str(&text).unwrap_or_else(|_| {
        Value::Array(
            text.lines()
                .filter(|l| !l.trim().is_empty())
                .map(|l| {
                    serde_json::from_str(l)
                        .unwrap_or_else(|e| panic!("graspc {args:?}: not JSON ({e}): {l}"))
                })
                .collect(),
        )
    });
    (v, o.status.code())
}

fn is_timing(key: &str) -> bool {
    let k = key.to_ascii_lowercase();
    [
        "time", "seconds", "elapsed", "_ns", "_us", "_ms", "duration",
    ]
    .iter()
    .any(|t| k.contains(t))
}

fn is_count(key: &str) -> bool {
    let k = key.to_ascii_lowercase();
    [
        "iterations",
        "iteration",
        "exit_status",
        "outer",
        "inner",
        "evaluations",
        "case",
    ]
    .iter()
    .any(|t| k == *t || k.ends_with(&format!("_{t}")) || k.starts_with(&format!("{t}_")))
}

fn renamed(key: &str) -> &str {
    RENAMES
        .iter()
        .find(|(old, _)| *old == key)
        .map_or(key, |(_, new)| new)
}

/// The largest magnitude among the numbers of an array (its nested arrays included).
fn scale(v: &Value) -> f64 {
    match v {
        Value::Number(n) => n.as_f64().unwrap_or(0.0).abs(),
        Value::Array(a) => a.iter().map(scale).fold(0.0, f64::max),
        _ => 0.0,
    }
}

fn compare(
    path: &str,
    key: &str,
    want: &Value,
    got: &Value,
    arr_scale: f64,
    errs: &mut Vec<String>,
) {
    if is_timing(key) {
        return;
    }
    match (want, got) {
        (Value::Object(w), Value::Object(g)) => {
            let wk: Vec<&str> = w.keys().map(|k| renamed(k)).collect();
            let mut wk_sorted = wk.clone();
            wk_sorted.sort_unstable();
            let mut gk: Vec<&str> = g
                .keys()
                .map(String::as_str)
                .filter(|k| wk.contains(k) || !ADDED.iter().any(|(a, _)| a == k))
                .collect();
            gk.sort_unstable();
            if wk_sorted != gk {
                errs.push(format!("{path}: keys {wk_sorted:?} became {gk:?}"));
                return;
            }
            for (k, wv) in w {
                let nk = renamed(k);
                compare(&format!("{path}.{nk}"), nk, wv, &g[nk], 0.0, errs);
            }
        }
        (Value::Array(w), Value::Array(g)) => {
            if w.len() != g.len() {
                errs.push(format!("{path}: {} entries became {}", w.len(), g.len()));
                return;
            }
            // a nested array (a matrix row) shares its parent's scale
            let s = if arr_scale > 0.0 {
                arr_scale
            } else {
                scale(want).max(scale(got))
            };
            for (i, (wv, gv)) in w.iter().zip(g).enumerate() {
                compare(&format!("{path}[{i}]"), key, wv, gv, s, errs);
            }
        }
        (Value::Number(w), Value::Number(g)) => {
            let (a, b) = (
                w.as_f64().unwrap_or(f64::NAN),
                g.as_f64().unwrap_or(f64::NAN),
            );
            if is_count(key) {
                if a != b {
                    errs.push(format!("{path}: count {a} became {b}"));
                }
                return;
            }
            let s = arr_scale.max(a.abs()).max(b.abs());
            // NaN compares false, so it is reported too
            let close = (a - b).abs() <= REL * s;
            if !close {
                errs.push(format!("{path}: {a:e} became {b:e} (scale {s:e})"));
            }
        }
        (w, g) if w == g => {}
        (w, g) => errs.push(format!("{path}: {w} became {g}")),
    }
}

#[test]
fn cli_json_matches_the_frozen_baseline() {
    let dir = root().join("tests/data/json-baseline");
    let freeze = std::env::var_os("GRASPC_FREEZE_BASELINE").is_some();
    let mut failures = Vec::new();
    for (name, args) in cases() {
        let (got, code) = run(&args);
        let doc = serde_json::json!({ "args": args, "exit_status": code, "output": got });
        let file = dir.join(format!("{name}.json"));
        if freeze {
            std::fs::create_dir_all(&dir).unwrap();
            let text = serde_json::to_string_pretty(&doc).unwrap() + "\n";
            std::fs::write(&file, text).unwrap();
            continue;
        }
        let want: Value = read(&file);
        let mut errs = Vec::new();
        compare(name, "", &want, &doc, 0.0, &mut errs);
        if !errs.is_empty() {
            failures.push(format!(
                "graspc {}:\n  {}",
                args.join(" "),
                errs.iter()
                    .take(12)
                    .cloned()
                    .collect::<Vec<_>>()
                    .join("\n  ")
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "the CLI's JSON moved from the frozen baseline (tests/data/json-baseline):\n{}",
        failures.join("\n")
    );
}

fn read(file: &Path) -> Value {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (freeze with GRASPC_FREEZE_BASELINE=1)",
            file.display()
        )
    });
    serde_json::from_str(&text).unwrap()
}

/// The comparison itself can fail: a moved number, a renamed key and a changed count
/// are each reported, and rounding-level noise is not.
#[test]
fn the_comparison_catches_what_it_should() {
    let want = serde_json::json!({"a": [1.0, 2.0e-3], "iterations": 4, "time_s": 1.0, "s": "x"});
    let cases = [
        (
            serde_json::json!({"a": [1.0 + 1e-12, 2.0e-3], "iterations": 4, "time_s": 9.0, "s": "x"}),
            0,
        ),
        (
            serde_json::json!({"a": [1.0, 2.1e-3], "iterations": 4, "time_s": 1.0, "s": "x"}),
            1,
        ),
        (
            serde_json::json!({"a": [1.0, 2.0e-3], "iterations": 5, "time_s": 1.0, "s": "x"}),
            1,
        ),
        (
            serde_json::json!({"b": [1.0, 2.0e-3], "iterations": 4, "time_s": 1.0, "s": "x"}),
            1,
        ),
        (
            serde_json::json!({"a": [1.0], "iterations": 4, "time_s": 1.0, "s": "x"}),
            1,
        ),
        (
            serde_json::json!({"a": [1.0, 2.0e-3], "iterations": 4, "time_s": 1.0, "s": "y"}),
            1,
        ),
    ];
    for (got, n) in cases {
        let mut errs = Vec::new();
        compare("t", "", &want, &got, 0.0, &mut errs);
        assert_eq!(errs.len(), n, "{got}: {errs:?}");
    }
}
