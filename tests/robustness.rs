//! Nothing lost, nothing aborted: atomic outputs, failed stdout writes, bounded inputs,
//! model size limits, the JSON error contract on every failure path, and a grasp
//! described from a far reference point.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn graspc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("graspc runs")
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("robustness")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// A copy of models/rrr2d in `dir/name`, with `edit` applied to its model.toml.
fn rrr2d_copy(dir: &Path, name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let m = dir.join(name);
    std::fs::create_dir_all(&m).expect("dir");
    for f in ["model.toml", "rrr2d.urdf"] {
        std::fs::copy(root().join("models/rrr2d").join(f), m.join(f)).expect("copy");
    }
    let t = std::fs::read_to_string(m.join("model.toml")).expect("read");
    std::fs::write(m.join("model.toml"), edit(t)).expect("write");
    m
}

/// The JSON error object of a failed `--json` run: stdout is one JSON object whose
/// `error` has a non-empty `kind` and `message` and the process's exit status.
fn json_error(o: &Output) -> serde_json::Value {
    let s = String::from_utf8_lossy(&o.stdout);
    let v: serde_json::Value =
        serde_json::from_str(&s).unwrap_or_else(|e| panic!("stdout is not JSON ({e}): {s}"));
    let e = &v["error"];
    assert!(e["kind"].as_str().is_some_and(|k| !k.is_empty()), "{s}");
    assert!(e["message"].as_str().is_some_and(|k| !k.is_empty()), "{s}");
    assert_eq!(
        e["exit_status"].as_i64(),
        o.status.code().map(i64::from),
        "{s}"
    );
    // the sentence on stderr as well (clap's own format for a rejected command line)
    let e = stderr(o);
    assert!(
        e.starts_with("graspc:") || e.starts_with("error:"),
        "stderr: {e}"
    );
    v
}

// ---------------------------------------------------------------- atomic outputs

#[test]
fn a_failed_write_keeps_the_old_file_and_leaves_no_temporary() {
    let d = tmp("atomic");
    let f = d.join("out.rs");
    std::fs::write(&f, "old contents\n").expect("write");
    let r = graspc_cli::output::write_atomic_with(&f, |w| {
        w.write_all(&[b'x'; 409_600])?;
        w.flush()?;
        // this is the state a kill at this moment would leave: the target untouched
        let now = std::fs::read_to_string(&f).map_err(std::io::Error::other)?;
        assert_eq!(
            now, "old contents\n",
            "the target changed before the rename"
        );
        Err(std::io::Error::other("injected: no space left on device"))
    });
    let e = r.expect_err("the injected failure is reported");
    assert!(e.to_string().contains("injected"), "{e}");
    assert_eq!(std::fs::read_to_string(&f).expect("read"), "old contents\n");
    let left: Vec<_> = std::fs::read_dir(&d).expect("dir").collect();
    assert_eq!(left.len(), 1, "a temporary file was left behind: {left:?}");
    // and a successful write replaces the file whole
    graspc_cli::output::write_atomic(&f, b"new\n").expect("write");
    assert_eq!(std::fs::read_to_string(&f).expect("read"), "new\n");
    assert_eq!(std::fs::read_dir(&d).expect("dir").count(), 1);
}

#[test]
fn codegen_into_a_missing_directory_path_fails_without_touching_anything() {
    let d = tmp("codegen_fail");
    // the target's "directory" is a file: creating the temporary fails, exit 2
    let blocker = d.join("blocker");
    std::fs::write(&blocker, "x").expect("write");
    let out = blocker.join("rrr2d.rs");
    let o = graspc(&[
        "codegen",
        "models/rrr2d",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&blocker).expect("read"), "x");
}

#[test]
fn concurrent_codegen_into_one_file_never_mixes() {
    let d = tmp("codegen_race");
    let out = d.join("model.rs");
    let out_s = out.to_str().expect("utf-8").to_string();
    let expected: Vec<String> = ["rrr2d", "pinch3d"]
        .iter()
        .map(|m| {
            std::fs::read_to_string(root().join("generated").join(format!("{m}.rs"))).expect("read")
        })
        .collect();
    for round in 0..4 {
        let children: Vec<_> = [
            "models/rrr2d",
            "models/pinch3d",
            "models/rrr2d",
            "models/pinch3d",
        ]
        .iter()
        .map(|m| {
            Command::new(env!("CARGO_BIN_EXE_graspc"))
                .args(["codegen", m, "--out", &out_s])
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .stderr(std::process::Stdio::null())
                .spawn()
                .expect("spawn")
        })
        .collect();
        for mut c in children {
            assert!(c.wait().expect("wait").success());
        }
        let got = std::fs::read_to_string(&out).expect("read");
        assert!(
            expected.contains(&got),
            "round {round}: the file is neither model's complete output ({} bytes)",
            got.len()
        );
        assert_eq!(
            std::fs::read_dir(&d).expect("dir").count(),
            1,
            "temporaries left"
        );
    }
}

#[test]
fn a_killed_codegen_leaves_the_old_file_intact() {
    let d = tmp("codegen_kill");
    let out = d.join("dlr.rs");
    std::fs::write(&out, "old\n").expect("write");
    // dlr_hit_ii takes long enough to generate that the kill lands before the rename
    let mut c = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args([
            "codegen",
            "models/dlr_hit_ii",
            "--out",
            out.to_str().expect("utf-8"),
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    std::thread::sleep(Duration::from_millis(20));
    let _ = c.kill();
    let status = c.wait().expect("wait");
    let got = std::fs::read_to_string(&out).expect("read");
    if status.success() {
        // it finished first: then the file is the whole output
        assert!(got.starts_with("//"), "{}", &got[..got.len().min(80)]);
    } else {
        assert_eq!(got, "old\n");
    }
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_stdout_is_an_error_and_a_closed_pipe_is_not() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(["compliance", "rrr2d", "--json"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(full)
        .output()
        .expect("runs");
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("standard output") && e.lines().count() == 1,
        "{e}"
    );
    // a full stderr is no panic (exit 101) either: the status still says what happened
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(["compliance", "nosuch"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stderr(full)
        .output()
        .expect("runs");
    assert_eq!(o.status.code(), Some(2));
    // a reader that stops early: quiet, exit 0
    let mut c = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(["paper", "--json"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn");
    drop(c.stdout.take());
    let o = c.wait_with_output().expect("wait");
    // the paper passes, and the closed pipe does not change that
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    assert!(!stderr(&o).contains("standard output"), "{}", stderr(&o));
}

// ---------------------------------------------------------------- bounded inputs

/// Runs `compliance` on `model` with a time limit; returns the output. Where GNU time is
/// installed, the peak memory is measured too and must stay below 2 GB.
fn bounded_run(model: &Path, limit: Duration) -> (Output, Duration) {
    let t = Instant::now();
    let args = ["compliance", model.to_str().expect("utf-8"), "--json"];
    let gnu_time = Path::new("/usr/bin/time");
    let rss_file = model.with_extension("rss");
    let o = if gnu_time.exists() {
        Command::new(gnu_time)
            .arg("-f")
            .arg("%M")
            .arg("-o")
            .arg(&rss_file)
            .arg(env!("CARGO_BIN_EXE_graspc"))
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("graspc runs")
    } else {
        graspc(&args)
    };
    let el = t.elapsed();
    assert!(el < limit, "took {el:?}");
    if let Ok(s) = std::fs::read_to_string(&rss_file) {
        // GNU time writes "Command exited with non-zero status N" before the figure
        let kib: u64 = s
            .lines()
            .last()
            .and_then(|l| l.trim().parse().ok())
            .unwrap_or_else(|| panic!("GNU time output: {s}"));
        assert!(kib < 2 * 1024 * 1024, "peak memory {kib} KiB");
        eprintln!("{}: {el:?}, peak {kib} KiB", model.display());
    }
    (o, el)
}

#[cfg(unix)]
#[test]
fn non_regular_files_are_refused_before_reading() {
    let d = tmp("nonregular");
    let fifo = d.join("fifo");
    let ok = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .map(|s| s.success());
    for (name, target) in [
        ("fifo", fifo.clone()),
        ("zero", PathBuf::from("/dev/zero")),
        ("dir", d.clone()),
    ] {
        if name == "fifo" && ok.as_ref().map_or(true, |s| !s) {
            continue;
        }
        let m = rrr2d_copy(&d, &format!("m_{name}"), |t| {
            t.replace("urdf = \"rrr2d.urdf\"", "urdf = \"x.urdf\"")
        });
        std::os::unix::fs::symlink(&target, m.join("x.urdf")).expect("symlink");
        // a FIFO would block forever and /dev/zero never ends: 10 s is plenty
        let (o, _) = bounded_run(&m, Duration::from_secs(10));
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        let v = json_error(&o);
        assert_eq!(v["error"]["kind"], "model");
        assert!(
            stderr(&o).contains("not a regular file"),
            "{name}: {}",
            stderr(&o)
        );
        // the same for a state file
        let st = graspc(&[
            "eval",
            "rrr2d",
            "--state",
            target.to_str().expect("utf-8"),
            "--json",
        ]);
        assert_eq!(st.status.code(), Some(2), "{name}: {}", stderr(&st));
        json_error(&st);
    }
}

#[test]
fn a_30000_deep_urdf_is_a_named_error_not_a_stack_overflow() {
    let d = tmp("deep");
    let m = rrr2d_copy(&d, "deep", |t| t);
    let urdf = std::fs::read_to_string(m.join("rrr2d.urdf")).expect("read");
    let deep = format!("{}{}", "<a>".repeat(30_000), "</a>".repeat(30_000));
    let urdf = urdf.replacen("</robot>", &format!("{deep}</robot>"), 1);
    std::fs::write(m.join("rrr2d.urdf"), urdf).expect("write");
    let (o, _) = bounded_run(&m, Duration::from_secs(20));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(json_error(&o)["error"]["kind"], "limit");
    assert!(stderr(&o).contains("XML nesting depth"), "{}", stderr(&o));
}

#[test]
fn a_10000_contact_model_ends_with_a_named_limit() {
    let d = tmp("contacts");
    let m = rrr2d_copy(&d, "many", |t| {
        let c = "\n[[contact]]\nname = \"c{i}\"\nlink = \"f1_l3\"\ntype = \"hard\"\nstiffness = 10.0\nxyz = [50.0, 0.0, 0.0]\nrpy = [0.0, 0.0, 0.0]\n";
        let mut t = t;
        for i in 0..10_000 {
            t.push_str(&c.replace("{i}", &i.to_string()));
        }
        t
    });
    // within 60 s (and far below 2 GB: the limit is checked before anything is built)
    let (o, _) = bounded_run(&m, Duration::from_secs(60));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    json_error(&o);
    assert!(
        stderr(&o).contains("number of contacts: 10002 > 256"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_2000_joint_chain_ends_with_a_named_limit() {
    let d = tmp("chain");
    let m = d.join("chain");
    std::fs::create_dir_all(&m).expect("dir");
    let n = 2000;
    let mut u =
        String::from("<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=n {
        u.push_str(&format!(
            "<link name=\"l{i}\"/>\n<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{i}\"/><origin xyz=\"0.001 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\n",
            i - 1
        ));
    }
    u.push_str("</robot>\n");
    std::fs::write(m.join("chain.urdf"), u).expect("write");
    let joints: Vec<String> = (1..=n).map(|i| format!("\"j{i}\"")).collect();
    let toml = format!(
        "kind = \"planar\"\nurdf = \"chain.urdf\"\n[hand]\njoints = [{}]\nq0 = [{}]\n[object]\nu0 = [2000.0, 0.0, 0.0]\n[stiffness]\nkq = 300.0\nkq_min = 200.0\nkq_max = 400.0\n[synergy]\nnames = [\"s1\"]\nmatrix = [{}]\n[[contact]]\nname = \"tip\"\nlink = \"l{n}\"\ntype = \"hard\"\nstiffness = 10.0\nxyz = [0.0, 0.0, 0.0]\nrpy = [0.0, 0.0, 0.0]\n",
        joints.join(", "),
        vec!["0.0"; n].join(", "),
        vec!["[1.0]"; n].join(", ")
    );
    std::fs::write(m.join("model.toml"), toml).expect("write");
    let (o, _) = bounded_run(&m, Duration::from_secs(60));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(json_error(&o)["error"]["kind"], "limit");
    assert!(
        stderr(&o).contains("number of actuated joints: 2000 > 256"),
        "{}",
        stderr(&o)
    );
}

// ---------------------------------------------------------------- the error contract

#[test]
fn every_subcommands_failures_print_the_json_error_with_the_right_status() {
    let d = tmp("contract");
    let dup = d.join("dup.json");
    std::fs::write(&dup, r#"{"u": [0, 50, 0], "u": [1, 2, 3]}"#).expect("write");
    let target = "8.4,6.1,0.0125,0,0.12,0";
    // (arguments, exit status, error kind, a phrase of the message)
    let cases: Vec<(Vec<&str>, i32, &str, &str)> = vec![
        (
            vec!["compliance", "nosuch"],
            2,
            "unknown_model",
            "unknown model",
        ),
        (
            vec!["compliance", "rrr2d", "--kq", "0"],
            2,
            "usage",
            "kq = 0 (every joint) must be positive",
        ),
        (
            vec!["compliance", "rrr2d", "--kq", "1,2"],
            2,
            "usage",
            "expected 6 values",
        ),
        (
            vec!["compliance", "rrr2d", "--sigma", "nan,0,0"],
            2,
            "usage",
            "sigma[s1] = NaN",
        ),
        (
            // outside [kq_min, kq_max]: bad input (README), refused before the solve that
            // would find it singular
            vec!["compliance", "rrr2d", "--kq", "1e300"],
            2,
            "usage",
            "kq[f1_j1] = 1e300 is above kq_max = 400",
        ),
        (
            vec!["compliance", "rrr2d", "--bogus"],
            2,
            "usage",
            "--bogus",
        ),
        (
            vec!["eval", "rrr2d", "--state", dup.to_str().expect("utf-8")],
            2,
            "input_file",
            "duplicate key `u`",
        ),
        (
            vec!["eval", "rrr2d", "--state", "no/such/file.json"],
            2,
            "input_file",
            "cannot read",
        ),
        (
            vec!["regulate", "rrr2d", "--target", "0,0,0,0,0,0", "--force"],
            2,
            "usage",
            "the target is zero",
        ),
        (
            vec![
                "regulate",
                "rrr2d",
                "--target",
                "1e308,1e308,1e308,0,0,0",
                "--force",
            ],
            2,
            "usage",
            "magnitude",
        ),
        (
            vec![
                "regulate",
                "rrr2d",
                "--target",
                target,
                "--kq-start",
                "1000",
            ],
            2,
            "usage",
            "kq_start[f1_j1] = 1000 is above kq_max = 400",
        ),
        (
            vec!["regulate", "rrr2d", "--target", target, "--kq-start", "100"],
            2,
            "usage",
            "kq_start[f1_j1] = 100 is below kq_min = 200",
        ),
        (
            vec!["regulate", "rrr2d", "--target", target, "--vary", "kq,kq"],
            2,
            "usage",
            "`kq` is given twice",
        ),
        (
            vec!["regulate", "rrr2d", "--target", target, "--weights", "x"],
            2,
            "usage",
            "--weights",
        ),
        (
            vec!["regulate", "rrr2d", "--target", "1,1,1,5,0,0"],
            2,
            "usage",
            "not positive definite",
        ),
        (
            vec![
                "regulate",
                "rrr2d",
                "--target",
                "1000,1000,1,0,0,0",
                "--vary",
                "kq",
            ],
            4,
            "unreachable",
            "not reachable",
        ),
        (
            vec!["example", "--dkq", "-1000"],
            2,
            "usage",
            "kq[index_j1] = 150 + -1000 = -850",
        ),
        (vec!["example", "nosuch"], 2, "usage", "unknown example"),
    ];
    for (args, code, kind, phrase) in cases {
        let mut a = args.clone();
        a.push("--json");
        let o = graspc(&a);
        assert_eq!(o.status.code(), Some(code), "{args:?}: {}", stderr(&o));
        let v = json_error(&o);
        assert_eq!(v["error"]["kind"], kind, "{args:?}: {v}");
        let msg = v["error"]["message"].as_str().unwrap_or_default();
        assert!(msg.contains(phrase), "{args:?}: `{msg}` lacks `{phrase}`");
        assert!(
            !msg.contains("φ_i[") && !msg.contains("φ_d["),
            "internal index in `{msg}`"
        );
        if args[0] != "example" && args[1] != "nosuch" && !args.contains(&"--bogus") {
            assert_eq!(v["model"], args[1], "{args:?}: {v}");
        }
        if kind == "unreachable" {
            // the best state reached is part of the answer
            assert!(v["state"]["kq"].is_array(), "{v}");
        }
    }
    // codegen has no --json; its failures still exit 2 with one sentence
    let o = graspc(&["codegen"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stderr(&o).lines().count(), 1, "{}", stderr(&o));
}

// ---------------------------------------------------------------- scale-free numerics

/// rrr2d with the object's reference point moved to u0 = (1e6, 1e6) mm: the contacts and
/// the hand are unchanged, so the object frames {O_i} are given relative to the new point
/// (rrr2d's {O_1} = (−25, 0), {O_2} = (25, 0) from the ball centre (0, 50), both with
/// the identity rotation). With `length_scale`, that is set explicitly; without, the
/// default must not be the 1.4e6 mm distance to the far point.
fn far_rrr2d(dir: &Path, length_scale: Option<f64>) -> PathBuf {
    let name = if length_scale.is_some() {
        "far_l"
    } else {
        "far"
    };
    rrr2d_copy(dir, name, |t| {
        let t = t.replace("u0 = [0.0, 50.0, 0.0]", "u0 = [1000000.0, 1000000.0, 0.0]");
        // a declared shape is centred on {B}, which is now the far point: the copy
        // describes the ball by its contacts only
        let t = t.replace("shape = \"sphere\"\nradius = 25.0\n", "");
        let t = match length_scale {
            Some(l) => t.replace(
                "urdf_length_unit = \"m\"",
                &format!("urdf_length_unit = \"m\"\nlength_scale = {l:?}"),
            ),
            None => t,
        };
        let t = t.replacen(
            "rpy = [0.0, 0.0, 0.0]\n",
            "rpy = [0.0, 0.0, 0.0]\nobject_xyz = [-1000025.0, -999950.0, 0.0]\nobject_rpy = [0.0, 0.0, 0.0]\n",
            1,
        );
        t.replace(
            "rpy = [0.0, 0.0, 3.141592653589793]",
            "rpy = [0.0, 0.0, 3.141592653589793]\nobject_xyz = [-999975.0, -999950.0, 0.0]\nobject_rpy = [0.0, 0.0, 0.0]",
        )
    })
}

#[test]
fn the_far_reference_point_copy_converges_and_its_compliance_is_the_moved_one() {
    use graspc::runtime::{
        GraspModel, InnerOptions, TangentOptions, solve_equilibrium, tangent_with,
    };
    use nalgebra::{DMatrix, DVector};
    let d = tmp("far");
    let fars = [
        graspc::InterpretedModel::load(&far_rrr2d(&d, None)).expect("far model loads"),
        graspc::InterpretedModel::load(&far_rrr2d(&d, Some(50.0))).expect("far model loads"),
    ];
    // the default length scale is the grasp's (rrr2d's contacts are 50 mm apart and 25 mm
    // from the ball centre), not the distance to the far point
    let l_default = fars[0].residual_scale()[2];
    assert!(
        (l_default - 50.0).abs() < 1e-6,
        "default length scale {l_default}"
    );
    let near = graspc::InterpretedModel::load(&root().join("models/rrr2d")).expect("rrr2d loads");
    let solve = |m: &graspc::InterpretedModel, sigma: [f64; 3]| {
        let dims = m.dims();
        let mut pd = DVector::zeros(dims.n_d());
        m.initial_phi_d(&mut pd);
        let mut pi = DVector::zeros(dims.n_i());
        let [_, k0, s0] = dims.i_offsets();
        pi.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
        pi.as_mut_slice()[s0..].copy_from_slice(&sigma);
        let mut chart = graspc::runtime::Chart::NONE;
        let mut p = graspc::runtime::Point::new(chart, pd.clone(), pi.clone());
        let rep = solve_equilibrium(m, &mut p, &InnerOptions::default()).expect("solve");
        (chart, pd) = (p.chart, p.phi_d);
        assert!(rep.converged(), "{}: {rep:?}", m.name());
        // the default rcond gate: the tangent is factorised about the grasp centre, so the
        // 1e6 mm lever arm does not make the far copy look singular
        let t = tangent_with(
            m,
            &graspc::runtime::Point::new(chart, pd.clone(), pi.clone()),
            &TangentOptions::default(),
        )
        .unwrap_or_else(|e| panic!("{}: tangent at σ = {sigma:?}: {e}", m.name()));
        let c = graspc::runtime::compliance(m, &t);
        (DMatrix::from_fn(3, 3, |r, k| c[(r, k)]), pd, t.rcond)
    };
    for (far, sigma) in fars
        .iter()
        .flat_map(|f| [[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.05, -0.05, 0.1]].map(|s| (f, s)))
    {
        let (c, pd_near, rcond_near) = solve(&near, sigma);
        let (c_far, pd_far, rcond_far) = solve(far, sigma);
        // what is factorised is the same grasp-centred matrix for both, up to the far
        // copy's rounding of its coordinates (ε·|u| ≈ 2e-10 mm against 50 mm): the
        // condition estimates agree well within a factor 2 (Hager's estimator is exact
        // to that factor at worst on matrices this small and this close)
        assert!(
            (0.5..2.0).contains(&(rcond_far / rcond_near)),
            "rcond far {rcond_far:e} vs near {rcond_near:e} at σ = {sigma:?}"
        );
        // the same grasp: the same joint displacements
        let dims = near.dims();
        let [_, _, _, q0, e0] = dims.d_offsets();
        for k in q0..e0 {
            assert!(
                (pd_near[k] - pd_far[k]).abs() < 1e-9,
                "q differs at {sigma:?}"
            );
        }
        // A: a small motion (δx, δy, δθ) of the ball centre moves the far point by
        // (δx − δθ r_y, δy + δθ r_x, δθ), r = far point − centre at the solved pose
        let th = pd_near[2];
        let centre = [pd_near[0], pd_near[1]];
        let far_p = [pd_far[0], pd_far[1]];
        let r = [far_p[0] - centre[0], far_p[1] - centre[1]];
        // the far coordinates carry ε·|u| ≈ 3e-10 mm of rounding, which over the
        // contacts' 50 mm and the grasp's conditioning (~100) is ≲ 1e-9 rad
        assert!(
            (pd_far[2] - th).abs() < 1e-9,
            "θ {} vs {} at {sigma:?}",
            pd_far[2],
            th
        );
        let a = DMatrix::from_row_slice(3, 3, &[1.0, 0.0, -r[1], 0.0, 1.0, r[0], 0.0, 0.0, 1.0]);
        let moved = &a * &c * a.transpose();
        // entry (i, j) compared relative to sqrt(C_ii C_jj) of the far compliance: the
        // far entries are ~1e10 mm/N built from rrr2d's ~10 mm/N by the 1e6 mm lever,
        // so rrr2d's rounding (1e-15 relative) becomes ~1e-9 of the far diagonal
        for i in 0..3 {
            for j in 0..3 {
                let s = (c_far[(i, i)] * c_far[(j, j)]).sqrt();
                let e = (c_far[(i, j)] - moved[(i, j)]).abs() / s;
                assert!(
                    e < 1e-6,
                    "C_far[{i}][{j}] = {} vs A C Aᵀ = {} (rel {e:e}) at σ = {sigma:?}",
                    c_far[(i, j)],
                    moved[(i, j)]
                );
            }
        }
    }
}

/// The CLI on the far copy: `compliance` answers at σ = (0.1, 0, 0), where the issue saw
/// `iteration_limit`, and `regulate --vary sigma` towards the far copy's own compliance at
/// a known σ converges back to it. Bound on σ: 1e-6 rad, two orders below the resolution
/// of a 16-bit encoder over a turn (1e-4 rad), i.e. the same grasp for any hardware.
#[test]
fn the_far_reference_point_copy_answers_and_regulates_through_the_cli() {
    let d = tmp("far_cli");
    let far = far_rrr2d(&d, None);
    let far = far.to_str().expect("utf-8 path");
    for sigma in ["0.1,0,0", "0.05,-0.05,0.1"] {
        let o = graspc(&["compliance", far, "--sigma", sigma, "--json"]);
        assert_eq!(o.status.code(), Some(0), "σ = {sigma}: {}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
        let c = v["compliance"].as_array().expect("compliance");
        assert!(
            c.iter()
                .flat_map(|r| r.as_array().expect("row"))
                .all(|x| x.as_f64().is_some_and(f64::is_finite)),
            "{v}"
        );
        if sigma == "0.05,-0.05,0.1" {
            std::fs::write(
                d.join("target.json"),
                serde_json::to_string(c).expect("JSON"),
            )
            .expect("write target");
        }
    }
    let target = d.join("target.json");
    let o = graspc(&[
        "regulate",
        far,
        "--target",
        target.to_str().expect("utf-8 path"),
        "--vary",
        "sigma",
        "--no-contact-constraints",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(v["stop_reason"], "converged", "{v}");
    let sigma: Vec<f64> = v["state"]["sigma"]
        .as_array()
        .expect("sigma")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect();
    for (got, want) in sigma.iter().zip([0.05, -0.05, 0.1]) {
        assert!((got - want).abs() < 1e-6, "σ = {sigma:?}");
    }
}

// ---------------------------------------------------------------- regulate --plot

/// `regulate --plot`: the plot is written for any outcome (here a converged run, exit 0,
/// and σ alone towards (45), exit 4); a plot that cannot be written is an `output` error
/// (exit 2, the JSON error object under `--json`) that leaves the old file intact and no
/// temporary behind.
#[test]
fn a_convergence_plot_that_cannot_be_written_is_an_output_error() {
    let d = tmp("plot");
    let run = |target: &str, vary: &str, plot: &Path| {
        graspc(&[
            "regulate",
            "rrr2d",
            "--target",
            target,
            "--vary",
            vary,
            "--plot",
            plot.to_str().expect("utf-8"),
            "--json",
        ])
    };
    let vi_a = "7.1929,5.4196,0.0115,0,0.1429,0";
    let good = d.join("good.svg");
    std::fs::write(&good, "old\n").expect("write");
    let o = run(vi_a, "kq", &good);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&good).expect("read");
    assert!(
        svg.starts_with("<svg") && svg.ends_with("</svg>\n"),
        "{svg:.80}"
    );
    let unreachable = d.join("vi_b.svg");
    let o = run("56.2288,3.6642,0.0292,0,1.0847,0", "sigma", &unreachable);
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    assert_eq!(json_error(&o)["error"]["kind"], "unreachable");
    assert!(
        std::fs::read_to_string(&unreachable)
            .expect("read")
            .starts_with("<svg")
    );

    let old = d.join("old.svg");
    std::fs::write(&old, "old\n").expect("write");
    let dir_target = d.join("dir.svg");
    std::fs::create_dir_all(&dir_target).expect("dir");
    std::fs::write(dir_target.join("keep"), "keep\n").expect("write");
    for bad in [
        d.join("missing").join("x.svg"), // no such directory
        old.join("x.svg"),               // through a regular file
        dir_target.clone(),              // a directory cannot be replaced by the plot
    ] {
        let o = run(vi_a, "kq", &bad);
        assert_eq!(
            o.status.code(),
            Some(2),
            "{}: {}",
            bad.display(),
            stderr(&o)
        );
        let v = json_error(&o);
        assert_eq!(v["error"]["kind"], "output", "{v}");
        assert_eq!(v["model"], "rrr2d");
        assert!(stderr(&o).contains("cannot write"), "{}", stderr(&o));
    }
    assert_eq!(std::fs::read_to_string(&old).expect("read"), "old\n");
    assert_eq!(
        std::fs::read_to_string(dir_target.join("keep")).expect("read"),
        "keep\n"
    );
    // no temporary left in the directories written to
    for dir in [&d, &dir_target] {
        let tmps: Vec<_> = std::fs::read_dir(dir)
            .expect("dir")
            .filter_map(Result::ok)
            .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
            .collect();
        assert!(tmps.is_empty(), "{tmps:?}");
    }
}
