//! `regulate --metric frobenius|log-euclidean|affine-invariant` on a planar two-finger
//! hand this file writes (two RR fingers holding a 40 mm ball): a reachable target is
//! reached in every metric; on a one-parameter family (one synergy, σ regulated) with an
//! unreachable target each metric's minimiser, found here by a scan of re-solved
//! equilibria with the distances written out in this file (nalgebra's symmetric
//! eigen-decomposition, not the runtime's), is what `regulate` returns; the
//! affine-invariant answer of a copy of the hand with every length 1000× larger is the
//! same grasp (its C_g the congruent one); and the refusals are named.

use std::path::{Path, PathBuf};

use graspc::api::Inputs;
use nalgebra::DMatrix;

#[path = "common/cli.rs"]
mod cli;

/// The hand's URDF: lengths in the unit `urdf_length_unit` names, multiplied by `s`.
fn urdf(s: f64) -> String {
    let joint = |name: &str, parent: &str, child: &str, x: f64| {
        format!(
            "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/><origin xyz=\"{} 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-6.3\" upper=\"6.3\" effort=\"1\" velocity=\"1\"/></joint>\n",
            x * s
        )
    };
    let mut u = String::from(
        "<?xml version=\"1.0\"?>\n<robot name=\"rr\">\n<link name=\"palm\"/><link name=\"f1_l1\"/><link name=\"f1_l2\"/><link name=\"f2_l1\"/><link name=\"f2_l2\"/>\n",
    );
    u += &joint("f1_j1", "palm", "f1_l1", -45.0);
    u += &joint("f1_j2", "f1_l1", "f1_l2", 60.0);
    u += &joint("f2_j1", "palm", "f2_l1", 45.0);
    u += &joint("f2_j2", "f2_l1", "f2_l2", 60.0);
    u + "</robot>\n"
}

/// The hand, every length × `s` (mm) and the contact stiffness ÷ s² (N/mm), written to
/// `dir/name`: two fingers of links 60 mm (up) and 25 mm (inwards) from x = ∓45 mm whose
/// tips touch the ball (radius 20 mm, centre (0, 60) mm) at its equator, joint
/// stiffness 300 N·mm/rad in [200, 400], one synergy `close` (the first joints close, the
/// second open by half as much), no friction declared (no contact constraints).
///
/// The rescaled hand is the same mechanics (docs/design.md, "Distances on SPD
/// compliances"): at equal k_q and σ every angle is the same, displacements are s×,
/// contact forces 1/s× (the springs store the same energy), so C_g' = D C_g D with
/// D = diag(s, s, 1).
fn hand(dir: &Path, name: &str, s: f64) -> PathBuf {
    let m = dir.join(name);
    std::fs::create_dir_all(&m).expect("dir");
    std::fs::write(m.join("rr.urdf"), urdf(s)).expect("urdf");
    let half_pi = std::f64::consts::FRAC_PI_2;
    let contact = |n: &str, link: &str, normal: f64, yaw: f64| {
        format!(
            "[[contact]]\nname = \"{n}\"\nlink = \"{link}\"\ntype = \"hard\"\nnormal = [{normal:.1}, 0.0]\nstiffness = {:e}\nxyz = [{:e}, 0.0, 0.0]\nrpy = [0.0, 0.0, {yaw}]\n",
            10.0 / (s * s),
            25.0 * s
        )
    };
    let toml = format!(
        "kind = \"planar\"\nurdf = \"rr.urdf\"\nurdf_length_unit = \"mm\"\n[hand]\njoints = [\"f1_j1\", \"f1_j2\", \"f2_j1\", \"f2_j2\"]\nq0 = [{half_pi}, {}, {half_pi}, {half_pi}]\n[object]\nu0 = [0.0, {:e}, 0.0]\nshape = \"sphere\"\nradius = {:e}\n[stiffness]\nkq = 300.0\nkq_min = 200.0\nkq_max = 400.0\n[synergy]\nnames = [\"close\"]\nmatrix = [[-1.0], [0.5], [1.0], [-0.5]]\n{}{}",
        -half_pi,
        60.0 * s,
        20.0 * s,
        contact("tip1", "f1_l2", 1.0, 0.0),
        contact("tip2", "f2_l2", -1.0, std::f64::consts::PI),
    );
    std::fs::write(m.join("model.toml"), toml).expect("toml");
    m
}

fn arg(m: &Path) -> &str {
    m.to_str().expect("utf-8 path")
}

/// C_g of the equilibrium solved at k_q, σ.
fn compliance(m: &Path, kq: Option<Vec<f64>>, sigma: f64) -> DMatrix<f64> {
    let (out, _) = graspc::api::with_model(
        arg(m),
        graspc::api::ComplianceJob(Inputs {
            kq,
            sigma: Some(vec![sigma]),
            w: None,
        }),
    )
    .expect("model")
    .expect("an equilibrium");
    out.compliance
}

/// A target file: the matrix as nested rows, every digit (a full-precision target).
fn target_file(dir: &Path, name: &str, c: &DMatrix<f64>) -> String {
    let rows: Vec<Vec<f64>> = (0..c.nrows())
        .map(|i| (0..c.ncols()).map(|j| c[(i, j)]).collect())
        .collect();
    let f = dir.join(format!("{name}.json"));
    std::fs::write(&f, serde_json::to_string(&rows).expect("json")).expect("write");
    f.to_str().expect("utf-8").to_string()
}

fn regulate(
    m: &Path,
    target: &str,
    vary: &str,
    metric: &str,
    weights: &str,
) -> Result<graspc::regulation::RegulateOutput, graspc::errors::Error> {
    graspc_cli::commands::regulate_args(graspc_cli::commands::RegulateArgs {
        tol: Some(1e-10),
        weights: weights.into(),
        metric: metric.into(),
        ..graspc_cli::commands::RegulateArgs::new(arg(m), target, vary)
    })
}

/// f(C) = V f(Λ) Vᵀ of a symmetric matrix (nalgebra's symmetric QR).
fn spectral(c: &DMatrix<f64>, f: impl Fn(f64) -> f64) -> DMatrix<f64> {
    let e = (0.5 * (c + c.transpose())).symmetric_eigen();
    let l = DMatrix::from_diagonal(&e.eigenvalues.map(f));
    &e.eigenvectors * l * e.eigenvectors.transpose()
}

/// The distances, written out: ‖C_des − C‖_F (W_c = I), ‖log C − log C_des‖_F,
/// ‖log(C_des^{-1/2} C C_des^{-1/2})‖_F.
fn distance(metric: &str, c_des: &DMatrix<f64>, c: &DMatrix<f64>) -> f64 {
    match metric {
        "frobenius" => (c_des - c).norm(),
        "log-euclidean" => (spectral(c, f64::ln) - spectral(c_des, f64::ln)).norm(),
        "affine-invariant" => {
            let a = spectral(c_des, |x| 1.0 / x.sqrt());
            spectral(&(&a * c * &a), f64::ln).norm()
        }
        _ => unreachable!(),
    }
}

/// A reachable target (C_g at k_q = (250, 350, 320, 280), σ = 0) is reached from
/// k_q = 300 in every metric: the stop is `converged`, the distance reported is the
/// distance computed here and within the tolerance 1e-10, and C_g equals the target to
/// 2√3 × 1e-10 relative (to first order ‖C − C_des‖ ≤ λ_max(C_des) d in either SPD
/// metric and λ_max ≤ ‖C_des‖_F, and the Frobenius norm of a 3 × 3 matrix is at most √3
/// times its spectral norm; a factor 2 for the second-order terms).
#[test]
fn a_reachable_target_is_reached_in_every_metric() {
    let dir = cli::tmp("metrics", "reachable");
    let m = hand(&dir, "rr", 1.0);
    let c_des = compliance(&m, Some(vec![250.0, 350.0, 320.0, 280.0]), 0.0);
    let t = target_file(&dir, "target", &c_des);
    for metric in ["frobenius", "log-euclidean", "affine-invariant"] {
        let out = regulate(&m, &t, "kq", metric, "scaled").expect("regulation");
        assert!(out.stop.converged(), "{metric}: {}", out.stop);
        assert_eq!(graspc::runtime::regulate::Metric::name(out.metric), metric);
        let rel = (&out.compliance - &c_des).norm() / c_des.norm();
        assert!(rel <= 2.0 * 3f64.sqrt() * 1e-10, "{metric}: {rel:e}");
        if metric != "frobenius" {
            let d = distance(metric, &c_des, &out.compliance);
            assert!(
                out.metric_distance <= 1e-10,
                "{metric}: {}",
                out.metric_distance
            );
            // the same distance to rounding: log of eigenvalues ≥ 1e-3 computed to
            // 1e-16 relative, summed over 9 entries
            assert!(
                (out.metric_distance - d).abs() < 1e-12,
                "{metric}: {} vs {d}",
                out.metric_distance
            );
        }
    }
}

/// The minimiser over σ of `metric`'s distance to `c_des` along the hand's equilibria,
/// by a grid over [0, 0.5] rad (step 0.025) and golden-section search in the best grid
/// cell's neighbours to a bracket of 1e-9 rad (the distance is smooth and unimodal
/// there: the grid's neighbours of the least point bracket a minimum).
fn scan(m: &Path, metric: &str, c_des: &DMatrix<f64>) -> f64 {
    let d = |s: f64| distance(metric, c_des, &compliance(m, None, s));
    let grid: Vec<f64> = (0..=20).map(|k| 0.025 * k as f64).collect();
    let vals: Vec<f64> = grid.iter().map(|&s| d(s)).collect();
    let k = (0..grid.len())
        .min_by(|&a, &b| vals[a].total_cmp(&vals[b]))
        .expect("grid");
    assert!(
        k > 0 && k < grid.len() - 1,
        "{metric}: the minimum is inside the grid"
    );
    let (mut a, mut b) = (grid[k - 1], grid[k + 1]);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (d(x1), d(x2));
    while b - a > 1e-9 {
        if f1 < f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = d(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = d(x2);
        }
    }
    0.5 * (a + b)
}

/// An unreachable target on the one-parameter family of σ: C_g at σ = 0.25 rad with C22
/// × 0.8 and C33 × 1.3 (σ moves C11 and C33 together and C22 barely: no σ gives it).
/// Each metric's minimiser from the scan is `regulate`'s answer to 1e-6 rad: regulate
/// stops where the gradient's cosine with the residual is below 1e-8 (a stationary or
/// converged stop), which for this one smooth parameter puts σ within about
/// 1e-8 × ‖r‖ / ‖J‖ ≲ 1e-8 rad of the minimiser, and the golden-section bracket is 1e-9
/// rad; 1e-6 leaves room for the flatness of the distance near its minimum (a relative
/// rounding error ε in the distance moves a scanned minimiser by √ε / curvature ≈ 1e-7).
/// The three minimisers differ from each other by far more, so each metric is
/// checked against its own.
#[test]
fn on_a_one_parameter_family_each_metric_returns_its_own_minimiser() {
    let dir = cli::tmp("metrics", "family");
    let m = hand(&dir, "rr", 1.0);
    let mut c_des = compliance(&m, None, 0.25);
    c_des[(1, 1)] *= 0.8;
    c_des[(2, 2)] *= 1.3;
    let t = target_file(&dir, "target", &c_des);
    let mut found = Vec::new();
    for (metric, weights) in [
        ("frobenius", "identity"),
        ("log-euclidean", "scaled"),
        ("affine-invariant", "scaled"),
    ] {
        let out = regulate(&m, &t, "sigma", metric, weights).expect("regulation");
        assert!(
            !out.stop.converged(),
            "{metric}: unreachable, yet {}",
            out.stop
        );
        let sigma = out.state.sigma[0];
        let want = scan(&m, metric, &c_des);
        assert!(
            (sigma - want).abs() < 1e-6,
            "{metric}: regulate {sigma}, scan {want} ({})",
            out.stop
        );
        // the distance it reports is the one at its answer
        if metric != "frobenius" {
            let d = distance(metric, &c_des, &out.compliance);
            assert!((out.metric_distance - d).abs() < 1e-12 * d.max(1.0));
        }
        found.push(want);
    }
    for i in 0..3 {
        for j in i + 1..3 {
            assert!(
                (found[i] - found[j]).abs() > 1e-3,
                "the metrics' minimisers {found:?} are distinct"
            );
        }
    }
}

/// The affine-invariant answer does not depend on the unit of length: the hand with
/// every length 1000× larger (contact stiffness ÷ 10⁶, [`hand`]) regulated from the
/// same start towards the congruent target D C_des D, D = diag(1000, 1000, 1), reaches
/// the congruent compliance, D C_g D to 1e-6 relative, with k_q and σ both varied (a
/// continuum of answers: compared on C_g, not on k_q and σ). The two runs are the same
/// iteration in exact arithmetic (their residuals log(A C A) are orthogonally similar,
/// so steps, ratios and stops agree), rounding (1e-13 relative in C_g) perturbs each
/// step by as much, and the stops leave C_g within the stationarity tolerance (1e-8
/// relative) of the stationary point: 1e-6 covers both.
#[test]
fn the_affine_invariant_answer_is_the_same_grasp_in_units_1000_times_larger() {
    let dir = cli::tmp("metrics", "rescaled");
    let m1 = hand(&dir, "rr", 1.0);
    let m2 = hand(&dir, "rr_big", 1000.0);
    let d = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1000.0, 1000.0, 1.0]));
    // the rescaled hand is the same mechanics: its start's C_g is D C_g D
    let (c1, c2) = (compliance(&m1, None, 0.2), compliance(&m2, None, 0.2));
    let conv = &d * &c1 * &d;
    assert!((&c2 - &conv).norm() < 1e-9 * conv.norm(), "{c2} vs {conv}");
    let mut c_des = compliance(&m1, Some(vec![250.0, 350.0, 320.0, 280.0]), 0.25);
    c_des[(1, 1)] *= 0.8;
    c_des[(2, 2)] *= 1.3;
    let t1 = target_file(&dir, "target", &c_des);
    let t2 = target_file(&dir, "target_big", &(&d * &c_des * &d));
    let rel = |a: &DMatrix<f64>, b: &DMatrix<f64>| (a - b).norm() / b.norm();
    let ai1 = regulate(&m1, &t1, "kq,sigma", "affine-invariant", "scaled").expect("regulation");
    let ai2 = regulate(&m2, &t2, "kq,sigma", "affine-invariant", "scaled").expect("regulation");
    assert_eq!(ai1.stop.to_string(), ai2.stop.to_string());
    let back = &d * &ai1.compliance * &d;
    // compared entry-wise in the units of each entry (D⁻¹ (·) D⁻¹ brings them back)
    let di = d.map(|x| if x != 0.0 { 1.0 / x } else { 0.0 });
    let (a, b) = (&di * &ai2.compliance * &di, &di * &back * &di);
    assert!(rel(&a, &b) < 1e-6, "{a} vs {b}");
    assert!(
        (ai1.metric_distance - ai2.metric_distance).abs() < 1e-6 * ai1.metric_distance.max(1e-12)
    );
}

/// The refusals: a partial target, weights, the stiffness form, a target that is not
/// positive definite (even forced) and an unknown metric, each a usage or target error
/// naming the metric, with exit status 2 from the command line; an unstable start, a
/// numerical error (3).
#[test]
fn what_a_metric_on_spd_compliances_refuses_is_named() {
    let dir = cli::tmp("metrics", "refusals");
    let m = hand(&dir, "rr", 1.0);
    let c = compliance(&m, None, 0.0);
    let full = format!(
        "{},{},{},{},{},{}",
        c[(0, 0)],
        c[(1, 1)],
        c[(2, 2)],
        c[(0, 1)],
        c[(0, 2)],
        c[(1, 2)]
    );
    let partial = format!("{},null,{},0,{},0", c[(0, 0)], c[(2, 2)], c[(0, 2)]);
    // C13 beyond √(C11 C33): symmetric, not positive definite
    let indefinite = format!(
        "{},{},{},0,{},0",
        c[(0, 0)],
        c[(1, 1)],
        c[(2, 2)],
        2.0 * (c[(0, 0)] * c[(2, 2)]).sqrt()
    );
    let run = |extra: &[&str], target: &str| {
        let mut a = vec![
            "regulate",
            arg(&m),
            "--vary",
            "kq",
            "--target",
            target,
            "--metric",
            "affine-invariant",
        ];
        a.extend_from_slice(extra);
        cli::graspc(&a)
    };
    for (extra, target, phrase) in [
        (
            vec![],
            partial.as_str(),
            "affine-invariant needs a full target",
        ),
        (
            vec!["--weights", "identity"],
            full.as_str(),
            "takes no weights",
        ),
        (
            vec!["--target-stiffness"],
            full.as_str(),
            "takes the target as a compliance",
        ),
        (
            vec!["--force"],
            indefinite.as_str(),
            "not symmetric positive definite, which a metric on SPD compliances needs",
        ),
        (vec![], indefinite.as_str(), "not positive definite"),
    ] {
        let o = run(&extra, target);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", cli::stderr(&o));
        assert!(
            cli::stderr(&o).contains(phrase),
            "{extra:?}: {}",
            cli::stderr(&o)
        );
    }
    // a start that is not a stable grasp (σ = 0.8 rad buckles the fingers: `compliance`
    // says unstable, and C_g has a negative diagonal entry) has no SPD C_g: a named
    // numerical error (exit 3), its JSON error object, no answer with NaN
    let st = cli::json(&cli::graspc(&[
        "compliance",
        arg(&m),
        "--sigma",
        "0.8",
        "--json",
    ]));
    assert_eq!(st["stable"], false);
    let o = run(&["--sigma-start", "0.8", "--json"], &full);
    assert_eq!(o.status.code(), Some(3), "{}", cli::stderr(&o));
    assert!(
        cli::stderr(&o).contains("the start's C_g is not symmetric positive definite"),
        "{}",
        cli::stderr(&o)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(v["error"]["kind"], "numerical");
    assert!(!String::from_utf8_lossy(&o.stdout).contains("NaN"));
    let o = cli::graspc(&[
        "regulate",
        arg(&m),
        "--vary",
        "kq",
        "--target",
        &full,
        "--metric",
        "riemann",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        cli::stderr(&o).contains(
            "--metric: `riemann` is not one of frobenius, log-euclidean, affine-invariant"
        )
    );
}
