//! `graspc sweep`: answers equal to single `compliance` calls, input order under
//! parallelism, per-case errors, CSV, and the plot checked as a picture.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use graspc::api::ComplianceJob;
use graspc::api::Inputs;
use graspc::loaded::LoadedModel;

fn graspc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("graspc runs")
}

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("sweep")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

fn lines(o: &Output) -> Vec<serde_json::Value> {
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("a JSON line"))
        .collect()
}

fn matrix(v: &serde_json::Value) -> nalgebra::DMatrix<f64> {
    let rows: Vec<Vec<f64>> = serde_json::from_value(v.clone()).expect("nested rows");
    let n = rows.len();
    nalgebra::DMatrix::from_fn(n, n, |r, c| rows[r][c])
}

/// Largest |a − b| over max |b|.
fn rel_diff(a: &nalgebra::DMatrix<f64>, b: &nalgebra::DMatrix<f64>) -> f64 {
    assert_eq!(a.shape(), b.shape());
    (a - b).amax() / b.amax()
}

#[test]
fn a_1000_case_sigma_sweep_equals_single_compliance_calls() {
    let model = LoadedModel::load("dlr_hit_ii").expect("model");
    let n = 1000;
    for (flag, tol) in [
        // without continuation every case is the single call's computation: identical
        // (serde_json prints and reads f64 exactly, `float_roundtrip`)
        (Some("--no-continuation"), 0.0),
        // with continuation the solve starts from the neighbour's equilibrium and stops
        // at the residual floor (‖W_e E‖∞ ≈ 1e-12 here), where the single call stops too:
        // two different points within rounding of the exact equilibrium. C_g is computed
        // there by a backward-stable elimination of Φ_d*, to κ(Φ_d*)·ε relative, so the
        // two answers may differ by 2 κ ε (κ = 1/rcond, the cases' own reported rcond:
        // ≈ 7e4 on this model, so ≈ 3e-11), and by at least the requirement of 1e-12
        // (largest seen: printed by the test)
        (None, 1e-12),
    ] {
        let mut args = vec![
            "sweep",
            "dlr_hit_ii",
            "--grid",
            "sigma1=0:0.6:1000",
            "--jobs",
            "2",
        ];
        args.extend(flag);
        let o = graspc(&args);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        let v = lines(&o);
        assert_eq!(v.len(), n);
        let mut worst = 0.0_f64;
        let mut rcond_min = f64::INFINITY;
        for (k, line) in v.iter().enumerate() {
            rcond_min = rcond_min.min(line["rcond"].as_f64().expect("rcond"));
            assert_eq!(line["case"], k);
            // the grid's value, computed as the grid does
            let s = 0.0 + (0.6 - 0.0) * k as f64 / (n - 1) as f64;
            assert_eq!(line["input"]["sigma1"].as_f64(), Some(s));
            assert_eq!(line["state"]["sigma"][0].as_f64(), Some(s));
            let (single, _) = model
                .run(ComplianceJob(Inputs {
                    sigma: Some(vec![s]),
                    ..Inputs::default()
                }))
                .expect("runs")
                .expect("single call solves");
            let d = rel_diff(&matrix(&line["compliance"]), &single.compliance);
            worst = worst.max(d);
            // the validity flags are the single call's
            assert_eq!(line["valid"].as_bool(), Some(single.physics.valid));
        }
        let tol = if flag.is_some() {
            tol
        } else {
            f64::max(tol, 2.0 * f64::EPSILON / rcond_min)
        };
        eprintln!(
            "{flag:?}: largest relative difference from single calls {worst:.2e} (allowed {tol:.2e})"
        );
        assert!(worst <= tol, "{flag:?}: {worst:e} > {tol:e}");
    }
}

#[test]
fn cases_file_order_errors_and_csv() {
    let d = tmp("cases");
    let cases = d.join("cases.jsonl");
    let mut text = String::from("# k_q and sigma cases of the 2-RRR gripper\n");
    for k in 0..40 {
        text.push_str(&format!(
            "{{\"kq\": {}, \"sigma\": [0.01, 0, 0]}}\n",
            200 + 5 * k
        ));
    }
    text.push_str("{\"kq\": [1, 2]}\n");
    text.push_str(
        "{\"target\": [7.1929, 5.4196, 0.0115, 0, 0.1429, 0], \"vary\": \"kq\", \"tol\": 1e-3}\n",
    );
    std::fs::write(&cases, text).expect("write");
    let o = graspc(&[
        "sweep",
        "rrr2d",
        "--cases",
        cases.to_str().expect("path"),
        "--jobs",
        "2",
    ]);
    // one case is bad usage: its line says so and the exit status is that case's
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = lines(&o);
    assert_eq!(v.len(), 42);
    for (k, line) in v.iter().enumerate() {
        assert_eq!(line["case"], k);
    }
    for (k, line) in v.iter().take(40).enumerate() {
        let kq = 200.0 + 5.0 * k as f64;
        assert_eq!(line["state"]["kq"][0].as_f64(), Some(kq));
        assert_eq!(line["input"]["kq"].as_f64(), Some(kq));
    }
    assert_eq!(v[40]["error"]["kind"], "usage");
    // a case's bad value is named by its key in the case, not by a flag
    let msg = v[40]["error"]["message"].as_str().expect("msg");
    assert!(msg.starts_with("kq: "), "{msg}");
    // a regulation case answers with regulate's keys
    assert_eq!(v[41]["converged"], true);
    for k in v[41]["state"]["kq"].as_array().expect("kq") {
        assert!((k.as_f64().expect("kq") - 350.0).abs() < 0.5);
    }
    assert!(v[41]["history"].is_array());
    // CSV: a header and one row per case, the C entries in the flattening's order
    let csv_path = d.join("out.csv");
    let o = graspc(&[
        "sweep",
        "rrr2d",
        "--cases",
        cases.to_str().expect("path"),
        "-o",
        csv_path.to_str().expect("path"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let mut r = csv::Reader::from_path(&csv_path).expect("csv");
    let head = r.headers().expect("header").clone();
    let c11 = head.iter().position(|h| h == "C11").expect("C11");
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.expect("row")).collect();
    assert_eq!(rows.len(), 42);
    let first: f64 = rows[20][c11].parse().expect("number");
    assert_eq!(first, v[20]["compliance"][0][0].as_f64().expect("C11"));
    assert!(rows[40][c11].is_empty());
    assert!(!rows[40][head.len() - 1].is_empty());
}

#[test]
fn bad_sweep_arguments_are_named() {
    for (args, needle) in [
        (vec!["sweep", "rrr2d"], "--cases"),
        (vec!["sweep", "rrr2d", "--grid", "sigma9=0:1:3"], "sigma9"),
        (
            vec!["sweep", "rrr2d", "--grid", "sigma1=0:1"],
            "START:STOP:N",
        ),
        (vec!["sweep", "rrr2d", "--grid", "q1=0:1:3"], "kq, kqN"),
        (vec!["sweep", "rrr2d", "--grid", "sigma1=0:1:0"], "N must"),
        (
            vec!["sweep", "rrr2d", "--grid", "sigma1=0:1:3", "--jobs", "0"],
            "--jobs",
        ),
        (
            vec![
                "sweep",
                "rrr2d",
                "--grid",
                "sigma1=0:1:3",
                "--plot-entries",
                "C99",
                "--plot",
                "x.svg",
            ],
            "C99",
        ),
    ] {
        let o = graspc(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"));
    }
    let d = tmp("badcases");
    let f = d.join("c.jsonl");
    std::fs::write(&f, "{\"kq\": 300}\n{\"stiffness\": 3}\n").expect("write");
    let o = graspc(&["sweep", "rrr2d", "--cases", f.to_str().expect("path")]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("line 2") && err.contains("stiffness"), "{err}");
}

/// Non-white pixels of a colour far from grey (a curve, not the black axes, grid or
/// text) in the column range [x0, x1) and row range [y0, y1).
fn coloured(p: &resvg::tiny_skia::Pixmap, x0: u32, x1: u32, y0: u32, y1: u32) -> usize {
    let mut n = 0;
    for y in y0..y1 {
        for x in x0..x1 {
            let c = p.pixel(x, y).expect("pixel");
            let (r, g, b) = (c.red() as i32, c.green() as i32, c.blue() as i32);
            if (r - g).abs().max((g - b).abs()).max((r - b).abs()) > 60 {
                n += 1;
            }
        }
    }
    n
}

#[test]
fn the_plot_renders_one_panel_per_entry_with_its_curves() {
    let d = tmp("plot");
    let svg = d.join("c.svg");
    let o = graspc(&[
        "sweep",
        "rrr2d",
        "--grid",
        "kq=200:400:3",
        "--grid",
        "sigma1=-0.3:0.3:31",
        "--plot",
        svg.to_str().expect("path"),
        "--plot-entries",
        "C11,C13",
        "-o",
        d.join("out.jsonl").to_str().expect("path"),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = std::fs::read_to_string(&svg).expect("svg");
    let tree =
        resvg::usvg::Tree::from_str(&text, &resvg::usvg::Options::default()).expect("valid SVG");
    let size = tree.size().to_int_size();
    let mut pm = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).expect("pixmap");
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pm.as_mut(),
    );
    pm.save_png(d.join("c.png")).expect("png");
    let (w, h) = (pm.width(), pm.height());
    assert_eq!((w, h), (720, 520), "two panels of 260 px");
    // every panel has coloured curves across its whole plotting width (x is the last
    // axis, σ1 from −0.3 to 0.3, one curve per k_q), in its left, middle and right
    // thirds
    for panel in 0..2 {
        let (y0, y1) = (panel * 260 + 30, panel * 260 + 225);
        let plot_x0 = 90;
        let third = (w - 10 - plot_x0) / 3;
        for t in 0..3 {
            let n = coloured(&pm, plot_x0 + t * third, plot_x0 + (t + 1) * third, y0, y1);
            assert!(n > 50, "panel {panel}, third {t}: {n} coloured pixels");
        }
    }
    // nothing coloured outside the panels' plotting areas (the margins stay white)
    assert_eq!(coloured(&pm, 0, 10, 0, h), 0);
}

/// `sweep -o` writes atomically (as every file graspc writes): two sweeps with different
/// grids started together into the same file leave exactly one of their complete outputs
/// (never a mix, never a truncated file), no temporary file remains, and an output path
/// whose directory does not exist is an `output` error (exit 2) that creates nothing.
#[test]
fn sweep_outputs_are_atomic_and_never_mixed() {
    let d = tmp("atomic");
    let target = d.join("out.jsonl");
    let t = target.to_str().expect("path");
    std::fs::write(&target, "old contents\n").expect("write");
    let spawn = |grid: &str| {
        Command::new(env!("CARGO_BIN_EXE_graspc"))
            .args(["sweep", "rrr2d", "--grid", grid, "-o", t])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .expect("graspc runs")
    };
    let (ga, gb) = ("sigma1=0:0.2:300", "sigma2=-0.1:0.1:200");
    let (mut a, mut b) = (spawn(ga), spawn(gb));
    assert!(a.wait().expect("wait").success());
    assert!(b.wait().expect("wait").success());
    let text = std::fs::read_to_string(&target).expect("read");
    let got: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("every line is one whole JSON answer"))
        .collect();
    assert!(
        got.len() == 300 || got.len() == 200,
        "{} lines: not one sweep's whole output",
        got.len()
    );
    // the lines all come from the one sweep whose count they have
    let axis = if got.len() == 300 { "sigma1" } else { "sigma2" };
    for v in &got {
        let input = v["input"].as_object().expect("input");
        assert!(
            input.len() == 1 && input.contains_key(axis),
            "a line of the other sweep: {v}"
        );
    }
    let leftovers: Vec<_> = std::fs::read_dir(&d)
        .expect("dir")
        .filter_map(Result::ok)
        .filter(|e| e.file_name() != "out.jsonl")
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");

    let missing = d.join("no-such-dir").join("out.csv");
    let o = graspc(&[
        "sweep",
        "rrr2d",
        "--grid",
        "sigma1=0:0.1:3",
        "-o",
        missing.to_str().expect("path"),
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!missing.exists() && !d.join("no-such-dir").exists());
}
