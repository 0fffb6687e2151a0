//! Hostile inputs, the remaining exit statuses and honest answers: options that size a
//! preallocation are refused up front (usage, exit 2) against a stated limit; `--kq` and
//! `--sigma` outside the model's bounds are usage errors for every command that takes
//! them; `--strict draw` of an invalid grasp is status 5; a state given by hand that is
//! no equilibrium is reported so (`equilibrium: false`, never "a valid grasp"); `bench`
//! fails when the solve fails; numbers in messages are short; the JSON error object is
//! spelled `exit_status` everywhere.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use common::limits::{Measured, run_measured};
use serde_json::Value;

/// Every run here is a single solve, evaluation or refusal (well under a second in
/// release); 60 s only catches a hang on a loaded machine.
const TIMEOUT: Duration = Duration::from_secs(60);

fn graspc(args: &[&str]) -> Measured {
    let mut c = Command::new(env!("CARGO_BIN_EXE_graspc"));
    c.args(args).current_dir(env!("CARGO_MANIFEST_DIR"));
    let m = run_measured(&mut c, TIMEOUT);
    assert!(
        !m.timed_out,
        "graspc {args:?} did not finish in {TIMEOUT:?}"
    );
    m
}

fn json(m: &Measured) -> Value {
    serde_json::from_slice(&m.stdout)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", m.stdout_text()))
}

/// A failure under `--json`: the exit status, and the error object on stdout with the
/// same status under `exit_status` (and no `exit_code`), its kind and message.
fn failure(m: &Measured, code: i32, kind: &str, phrase: &str) -> Value {
    assert_eq!(m.code, Some(code), "{}", m.stderr_text());
    let v = json(m);
    let e = &v["error"];
    assert_eq!(e["kind"], kind, "{v}");
    assert_eq!(e["exit_status"], code, "{v}");
    assert!(e.get("exit_code").is_none(), "{v}");
    let msg = e["message"].as_str().expect("message");
    assert!(msg.contains(phrase), "`{phrase}` not in: {msg}");
    assert!(m.stderr_text().contains(phrase), "{}", m.stderr_text());
    v
}

fn path(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

fn model_copy(dir: &Path, name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let src = common::model_dir(name);
    let d = dir.join(name);
    std::fs::create_dir_all(&d).expect("dir");
    for e in std::fs::read_dir(&src).expect("model dir") {
        let e = e.expect("entry");
        if e.file_name() != "model.toml" {
            std::fs::copy(e.path(), d.join(e.file_name())).expect("copy");
        }
    }
    let text = std::fs::read_to_string(src.join("model.toml")).expect("read");
    std::fs::write(d.join("model.toml"), edit(text)).expect("write");
    d
}

/// The longest run of digits in `s`: every number in a message is short (at most the
/// 17 significant digits of a shortest round trip, README's number rule).
fn longest_digit_run(s: &str) -> usize {
    s.split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0)
}

const RRR2D_TARGET: &str = "8.4,6.1,0.0125,0,0.12,0";

/// `--max-iter` sizes the regulation's preallocated history: a value above the limit is
/// refused before anything is solved, as bad usage naming the option and the limit
/// (was: exit 3 `numerical`, "too large to preallocate"). On the shipped models the
/// limit is the fixed 100 000; on a model with many contacts it is the history budget's
/// (fewer), stated by the same function the check uses.
#[test]
fn max_iter_beyond_its_limit_is_a_usage_error() {
    for v in ["1000000000", "100001", &usize::MAX.to_string()] {
        let o = graspc(&[
            "regulate",
            "rrr2d",
            "--target",
            RRR2D_TARGET,
            "--max-iter",
            v,
            "--json",
        ]);
        failure(&o, 2, "usage", "--max-iter");
        failure(&o, 2, "usage", "above the limit 100000");
        // up front: no regulation ran (a refusal, not minutes of iterations)
        assert!(o.elapsed < Duration::from_secs(10), "{:?}", o.elapsed);
    }
    // the limit itself is accepted (the run stops long before it)
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        RRR2D_TARGET,
        "--max-iter",
        "100000",
        "--json",
    ]);
    assert!(matches!(o.code, Some(0 | 4)), "{}", o.stderr_text());

    // a larger model: rrr2d with 82 hard fingertip contacts per finger (the stiffness
    // shared), 492 contact constraints, whose history records are ~8 KB each
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = model_copy(tmp.path(), "rrr2d", |t| many_contacts(&t, 82));
    let m = graspc::InterpretedModel::load(&dir).expect("the many-contact model loads");
    let limit =
        graspc::runtime::regulate::max_iter_limit(&m, graspc::runtime::regulate::Vary::Both, true);
    assert!(
        limit < graspc::runtime::regulate::MAX_ITER_LIMIT && limit > 1000,
        "{limit}"
    );
    let above = (limit + 1).to_string();
    let o = graspc(&[
        "regulate",
        path(&dir),
        "--target",
        RRR2D_TARGET,
        "--max-iter",
        &above,
        "--json",
    ]);
    failure(
        &o,
        2,
        "usage",
        &format!("above the limit {limit} for this model"),
    );
}

/// rrr2d's text with each fingertip contact replaced by `n` copies (stiffness / n each,
/// the same total spring), μ 0.5. Two contacts may not share a frame, so copy k's frame
/// is turned about the normal's plane by k µrad (at most 8.2e-5 rad for 82 copies, inside
/// the 1e-3 rad the normal check allows; the point stays on the ball).
fn many_contacts(text: &str, n: usize) -> String {
    let head = text.split("[[contact]]").next().expect("head").to_string();
    let mut s = head;
    for (tip, link, normal, yaw) in [
        ("tip1", "f1_l3", "[1.0, 0.0]", 0.0),
        ("tip2", "f2_l3", "[-1.0, 0.0]", std::f64::consts::PI),
    ] {
        for k in 0..n {
            s.push_str(&format!(
                "[[contact]]\nname = \"{tip}_{k}\"\nlink = \"{link}\"\ntype = \"hard\"\nnormal = {normal}\nfriction = 0.5\nstiffness = {:?}\nxyz = [50.0, 0.0, 0.0]\nrpy = [0.0, 0.0, {:?}]\n\n",
                10.0 / n as f64,
                yaw + 1e-6 * k as f64
            ));
        }
    }
    s
}

/// `--kq` outside [kq_min, kq_max] and `--sigma` outside the declared synergy bounds are
/// bad input (README's exit-status table) for every command that takes them: the CLI's
/// `compliance` (was: exit 0 for `--kq 1000` on rrr2d, k_q_max 400), a sweep case, and
/// `regulate --kq-start` whatever `--vary` moves.
#[test]
fn stiffness_and_synergies_outside_their_bounds_are_usage_errors() {
    let o = graspc(&["compliance", "rrr2d", "--kq", "1000", "--json"]);
    let v = failure(&o, 2, "usage", "kq[f1_j1] = 1000 is above kq_max = 400");
    assert_eq!(v["model"], "rrr2d");
    let o = graspc(&[
        "compliance",
        "rrr2d",
        "--kq",
        "300,300,300,300,300,150",
        "--json",
    ]);
    failure(&o, 2, "usage", "kq[f2_j3] = 150 is below kq_min = 200");
    // the bounds themselves are inside
    let o = graspc(&["compliance", "rrr2d", "--kq", "400", "--json"]);
    assert_eq!(o.code, Some(0), "{}", o.stderr_text());
    let o = graspc(&["compliance", "rrr2d", "--kq", "200", "--json"]);
    assert_eq!(o.code, Some(0), "{}", o.stderr_text());
    // dlr_hit_ii declares sigma_min = -0.12, sigma_max = 1.6
    let o = graspc(&["compliance", "dlr_hit_ii", "--sigma", "1.7", "--json"]);
    failure(
        &o,
        2,
        "usage",
        "sigma[close] = 1.7 is outside [sigma_min, sigma_max] = [-0.12, 1.6]",
    );
    // a huge stiffness is refused by the bound, not found singular (was exit 3)
    let o = graspc(&["compliance", "rrr2d", "--kq", "1e300", "--json"]);
    failure(&o, 2, "usage", "kq[f1_j1] = 1e300 is above kq_max = 400");
    // regulate: the start stiffness is checked even when only σ is varied
    let o = graspc(&[
        "regulate",
        "rrr2d",
        "--target",
        RRR2D_TARGET,
        "--vary",
        "sigma",
        "--kq-start",
        "1000",
        "--json",
    ]);
    failure(
        &o,
        2,
        "usage",
        "kq_start[f1_j1] = 1000 is above kq_max = 400",
    );
    // a sweep case: that case's line carries the usage error (exit_status 2), the
    // others are answered, and the sweep's status is the worst case's
    let tmp = tempfile::tempdir().expect("tmp");
    let cases = tmp.path().join("cases.jsonl");
    std::fs::write(&cases, "{\"kq\": 300}\n{\"kq\": 1000}\n").expect("write");
    let o = graspc(&["sweep", "rrr2d", "--cases", path(&cases)]);
    assert_eq!(o.code, Some(2), "{}", o.stderr_text());
    let lines: Vec<Value> = o
        .stdout_text()
        .lines()
        .map(|l| serde_json::from_str(l).expect("a JSON line"))
        .collect();
    assert_eq!(lines.len(), 2, "{}", o.stdout_text());
    assert!(lines[0].get("error").is_none(), "{}", lines[0]);
    let e = &lines[1]["error"];
    assert_eq!(e["kind"], "usage", "{e}");
    assert_eq!(e["exit_status"], 2, "{e}");
    assert!(e.get("exit_code").is_none(), "{e}");
    assert!(
        e["message"]
            .as_str()
            .expect("message")
            .contains("is above kq_max = 400"),
        "{e}"
    );
}

/// The solved state of `args` (a `compliance … --json` command line) written to a file.
fn solved_state(dir: &Path, name: &str, args: &[&str]) -> (PathBuf, Value) {
    let o = graspc(args);
    assert_eq!(o.code, Some(0), "{}", o.stderr_text());
    let v = json(&o);
    let file = dir.join(name);
    std::fs::write(&file, v["state"].to_string()).expect("write");
    (file, v)
}

/// `--strict draw` of a grasp that is not valid writes the picture and exits 5, like
/// `compliance` and `eval` (was: exit 0); a valid one keeps 0. pinch3d pressed down with
/// 30 N is an equilibrium whose b_tip pulls and which is not stable.
#[test]
fn strict_draw_of_an_invalid_grasp_is_status_5() {
    let tmp = tempfile::tempdir().expect("tmp");
    let (state, v) = solved_state(
        tmp.path(),
        "pressed.json",
        &["compliance", "pinch3d", "--w", "0,0,-30,0,0,0", "--json"],
    );
    assert_eq!(v["valid"], false);
    assert_eq!(v["equilibrium"], true, "a solved answer is an equilibrium");
    let svg = tmp.path().join("pressed.svg");
    let o = graspc(&[
        "--strict",
        "draw",
        "pinch3d",
        "--state",
        path(&state),
        "-o",
        path(&svg),
    ]);
    assert_eq!(o.code, Some(5), "{}", o.stderr_text());
    let e = o.stderr_text();
    assert!(e.contains("not a valid grasp (--strict)"), "{e}");
    assert!(e.contains("contact `b_tip` pulls"), "{e}");
    let text = std::fs::read_to_string(&svg).expect("the picture is written");
    assert!(text.contains("<svg") && text.contains("not a valid grasp"));
    // without --strict: the same picture, status 0, the warnings on stderr
    let o = graspc(&["draw", "pinch3d", "--state", path(&state), "-o", path(&svg)]);
    assert_eq!(o.code, Some(0), "{}", o.stderr_text());
    assert!(o.stderr_text().contains("warning: contact `b_tip` pulls"));
    // a valid grasp keeps status 0 under --strict
    let ok = tmp.path().join("ok.svg");
    let o = graspc(&["--strict", "draw", "rrr2d", "-o", path(&ok)]);
    assert_eq!(o.code, Some(0), "{}", o.stderr_text());
    assert!(ok.is_file());
}

/// Validity includes the equilibrium residual, at the inner solver's acceptance. rrr2d's
/// solved start with the ball moved 20 mm along x: both 10 N/mm fingertip springs
/// stretch by 20 mm, ‖E‖_∞ = 200 N. `eval` reports `equilibrium: false` and not valid
/// (was: "a valid grasp"), `--strict` exits 5, the text names it; the unmoved state (the
/// solver's own answer, printed to full precision) is an equilibrium and valid.
#[test]
fn a_state_off_equilibrium_is_not_called_a_valid_grasp() {
    let tmp = tempfile::tempdir().expect("tmp");
    let (state, v) = solved_state(tmp.path(), "start.json", &["compliance", "rrr2d", "--json"]);
    assert_eq!(v["valid"], true);
    let mut off = v["state"].clone();
    off["u"][0] = (off["u"][0].as_f64().expect("u") + 20.0).into();
    let off_file = tmp.path().join("off.json");
    std::fs::write(&off_file, off.to_string()).expect("write");

    let o = graspc(&[
        "--strict",
        "eval",
        "rrr2d",
        "--state",
        path(&state),
        "--json",
    ]);
    assert_eq!(o.code, Some(0), "{}", o.stderr_text());
    let e = json(&o);
    assert_eq!(e["equilibrium"], true);
    assert_eq!(e["valid"], true);

    let o = graspc(&[
        "--strict",
        "eval",
        "rrr2d",
        "--state",
        path(&off_file),
        "--json",
    ]);
    let e = failure(&o, 5, "invalid_grasp", "not an equilibrium");
    assert_eq!(e["equilibrium"], false);
    assert_eq!(e["valid"], false);
    // ‖E‖_∞ = k Δx = 10 N/mm × 20 mm on the spring rows f − K_c p (to rounding)
    let r = e["equilibrium_residual"].as_f64().expect("residual");
    assert!((r - 200.0).abs() < 1e-9, "{r}");
    // the contacts and stability of that state are still reported
    assert_eq!(e["contacts"].as_array().map(Vec::len), Some(2));
    // text: a sentence, and never the verdict "a valid grasp"
    let o = graspc(&["eval", "rrr2d", "--state", path(&off_file)]);
    assert_eq!(
        o.code,
        Some(0),
        "without --strict the answer is printed, status 0"
    );
    let out = o.stdout_text();
    assert!(out.contains("NOT an equilibrium"), "{out}");
    assert!(out.contains("NOT a valid grasp"), "{out}");
    assert!(!out.contains("; a valid grasp"), "{out}");
    let err = o.stderr_text();
    assert!(
        err.contains("warning: the state is not an equilibrium: ‖E‖_∞ = 200"),
        "{err}"
    );
    // draw --state of it: the picture says so, --strict exits 5
    let svg = tmp.path().join("off.svg");
    let o = graspc(&[
        "--strict",
        "draw",
        "rrr2d",
        "--state",
        path(&off_file),
        "-o",
        path(&svg),
    ]);
    assert_eq!(o.code, Some(5), "{}", o.stderr_text());
    assert!(o.stderr_text().contains("not an equilibrium"));
    let text = std::fs::read_to_string(&svg).expect("written");
    assert!(
        text.contains("not an equilibrium"),
        "the picture's title says so"
    );
}

/// Solved answers of every kind round-trip as equilibria through a state file: a spatial
/// model (its `rotation`) and a unilateral one (its `closed`); declaring the pad open
/// while it carries force contradicts the state (no equilibrium, the force rows say
/// f = 0 while f ≠ 0).
#[test]
fn solved_states_are_equilibria_and_a_contradicted_active_set_is_not() {
    let tmp = tempfile::tempdir().expect("tmp");
    for (name, args) in [
        ("pinch3d", vec!["compliance", "pinch3d", "--json"]),
        (
            "pinch3d_w",
            vec!["compliance", "pinch3d", "--w", "1,0.5,-2,10,0,5", "--json"],
        ),
        (
            "rrr2d_palm",
            vec!["compliance", "rrr2d_palm", "--w=0,-0.2,0", "--json"],
        ),
        ("dlr_hit_ii", vec!["compliance", "dlr_hit_ii", "--json"]),
    ] {
        let (state, _) = solved_state(tmp.path(), &format!("{name}.json"), &args);
        let o = graspc(&["eval", args[1], "--state", path(&state), "--json"]);
        assert_eq!(o.code, Some(0), "{name}: {}", o.stderr_text());
        assert_eq!(json(&o)["equilibrium"], true, "{name}");
    }
    let (_, v) = solved_state(
        tmp.path(),
        "palm.json",
        &["compliance", "rrr2d_palm", "--w=0,-0.2,0", "--json"],
    );
    let mut st = v["state"].clone();
    st["closed"] = serde_json::json!([false]);
    let f = tmp.path().join("palm_open.json");
    std::fs::write(&f, st.to_string()).expect("write");
    let o = graspc(&[
        "--strict",
        "eval",
        "rrr2d_palm",
        "--state",
        path(&f),
        "--json",
    ]);
    let e = failure(&o, 5, "invalid_grasp", "not an equilibrium");
    assert_eq!(e["equilibrium"], false);
}

/// `bench` on a model whose equilibrium solve fails reports the failure (exit 3, the
/// solver's stop reason), not a solve time (was: a time, exit 0).
#[test]
fn bench_fails_when_the_solve_fails() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = model_copy(tmp.path(), "rrr2d", unsolvable);
    let o = graspc(&["bench", path(&dir), "--json"]);
    let v = failure(
        &o,
        3,
        "no_equilibrium",
        "the equilibrium solve did not converge",
    );
    assert_eq!(v["converged"], false);
    assert!(v["stop_reason"].is_string(), "{v}");
    assert!(v.get("solve_us_median").is_none(), "{v}");
    // a solvable model still benches
    let o = graspc(&["bench", "rrr2d", "--json"]);
    assert_eq!(o.code, Some(0), "{}", o.stderr_text());
    assert!(json(&o)["solve_us_median"].as_f64().expect("time") > 0.0);
}

/// rrr2d without its ball shape, both fingertips unilateral with {O} 5 mm inside the
/// ball along the normal (object_xyz at x = ∓20 instead of the equator's ∓25): the start
/// overlaps, and from the bench's perturbed starts the equilibrium solve stops at its
/// iteration limit (the compliance solve finds the grasp singular there).
fn unsolvable(t: String) -> String {
    let t = t.replace("shape = \"sphere\"\nradius = 25.0\n", "");
    let mut parts: Vec<String> = t.split("[[contact]]").map(str::to_string).collect();
    assert_eq!(parts.len(), 3, "rrr2d has two contacts");
    parts[1] = parts[1].replace(
        "rpy = [0.0, 0.0, 0.0]\n",
        "rpy = [0.0, 0.0, 0.0]\nunilateral = true\nobject_xyz = [-20.0, 0.0, 0.0]\n",
    );
    parts[2] = parts[2].replace(
        "rpy = [0.0, 0.0, 3.141592653589793]\n",
        "rpy = [0.0, 0.0, 3.141592653589793]\nunilateral = true\nobject_xyz = [20.0, 0.0, 0.0]\n",
    );
    assert!(parts[1].contains("object_xyz") && parts[2].contains("object_xyz"));
    parts.join("[[contact]]")
}

/// Numbers in messages follow one rule (`graspc::num`): shortest round trip for
/// ordinary magnitudes, at most 9 significant digits with an exponent otherwise (was:
/// up to 330 digits for `1e300` or `1e-300`).
#[test]
fn numbers_in_messages_are_short() {
    let tmp = tempfile::tempdir().expect("tmp");
    let big = model_copy(tmp.path(), "rrr2d", |t| {
        t.replace("kq_min = 200.0", "kq_min = 1e300")
    });
    let tiny = tmp.path().join("tiny");
    std::fs::create_dir_all(&tiny).expect("dir");
    let tiny = model_copy(&tiny, "rrr2d", |t| {
        t.replace("friction = 0.5", "friction = -1e-300")
    });
    let cases: Vec<(Vec<&str>, i32, &str)> = vec![
        (vec!["compliance", "rrr2d", "--kq", "1e300"], 2, "1e300"),
        (vec!["compliance", "rrr2d", "--kq", "1e-300"], 2, "1e-300"),
        (
            vec!["compliance", "rrr2d", "--kq", "0.1234567890123456789e-200"],
            2,
            "1.23456789e-201",
        ),
        (vec!["example", "dlr-hit", "--dkq", "1e300"], 2, "1e300"),
        (
            vec![
                "regulate",
                "rrr2d",
                "--target",
                "1e-300,1e-300,1e-300,0,0,0",
                "--force",
            ],
            2,
            "1.73205081e-300",
        ),
        (vec!["compliance", path(&big)], 2, "1e300"),
        (vec!["compliance", path(&tiny)], 2, "-1e-300"),
        (
            vec!["place", "rrr2d", "--object", "sphere", "--radius=-1e300"],
            2,
            "-1e300",
        ),
    ];
    for (args, code, want) in cases {
        let mut a = args.clone();
        a.push("--json");
        let o = graspc(&a);
        assert_eq!(o.code, Some(code), "{args:?}: {}", o.stderr_text());
        let msg = json(&o)["error"]["message"]
            .as_str()
            .expect("message")
            .to_string();
        assert!(msg.contains(want), "{args:?}: `{want}` not in {msg}");
        assert!(longest_digit_run(&msg) <= 17, "{args:?}: {msg}");
        assert!(longest_digit_run(&o.stderr_text()) <= 17, "{args:?}");
    }
}
