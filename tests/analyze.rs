//! `graspc analyze` end to end: the JSON keys of issue 27, the named errors and their
//! exit statuses, the 2-RRR gripper's closed forms, and a hand the project does not ship
//! (the four-finger test hand placed on a ball), each measure checked against a
//! computation in this file (nalgebra on the printed matrices, the definitions written
//! out), never against graspc's own analysis code.

use std::path::PathBuf;

use nalgebra::{DMatrix, DVector};

#[path = "common/cli.rs"]
mod cli;

use cli::{graspc, json, placed_four_finger};

/// A fresh directory for this file's test `name`.
fn tmp(name: &str) -> PathBuf {
    cli::tmp("analyze", name)
}

fn matrix(v: &serde_json::Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = serde_json::from_value(v.clone()).expect("nested rows");
    let (r, c) = (rows.len(), rows.first().map_or(0, Vec::len));
    DMatrix::from_fn(r, c, |i, j| rows[i][j])
}

/// A list of vectors as the columns of a matrix with `n` rows.
fn basis(v: &serde_json::Value, n: usize) -> DMatrix<f64> {
    let cols: Vec<Vec<f64>> = serde_json::from_value(v.clone()).expect("list of vectors");
    DMatrix::from_fn(n, cols.len(), |i, j| cols[j][i])
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn singular_values(m: &DMatrix<f64>) -> Vec<f64> {
    let mut s: Vec<f64> = m
        .clone()
        .svd(false, false)
        .singular_values
        .iter()
        .copied()
        .collect();
    s.sort_by(|a, b| b.total_cmp(a));
    s
}

fn rank(m: &DMatrix<f64>, tol: f64) -> usize {
    let s = singular_values(m);
    let max = s.first().copied().unwrap_or(0.0);
    s.iter().filter(|&&x| x > tol * max).count()
}

#[test]
fn analyze_json_has_the_issue_keys() {
    let o = graspc(&["analyze", "rrr2d", "--json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = json(&o);
    for k in [
        "grasp_matrix",
        "grasp_matrix_scaled",
        "hand_jacobian",
        "grasp_matrix_rank",
        "grasp_matrix_singular_values",
        "hand_jacobian_rank",
        "hand_jacobian_singular_values",
        "rigid_body_motions",
        "internal_forces",
        "quality",
        "compliance_axes",
        "state",
        "valid",
        "stable",
        "contacts",
        "length_scale",
        "rank_tolerance",
    ] {
        assert!(v.get(k).is_some(), "key `{k}` missing");
    }
    for k in ["dimension", "basis"] {
        assert!(
            v["rigid_body_motions"].get(k).is_some(),
            "rigid_body_motions.{k}"
        );
    }
    for k in [
        "dimension",
        "basis",
        "controllable_dimension",
        "controllable_basis",
        "controllable_commands",
    ] {
        assert!(v["internal_forces"].get(k).is_some(), "internal_forces.{k}");
    }
    for k in [
        "min_singular_value_g",
        "isotropy_index",
        "wrench_ellipsoid_volume",
        "hand_min_singular_value",
        "uniformity",
        "epsilon_l1",
        "epsilon_linf",
        "force_closure",
        "velocity_ellipsoid",
        "force_ellipsoid",
    ] {
        assert!(v["quality"].get(k).is_some(), "quality.{k}");
    }
    // the same G and J as `eval` prints at the same state
    let dir = tmp("keys");
    let state = dir.join("state.json");
    std::fs::write(&state, serde_json::to_string(&v["state"]).unwrap()).unwrap();
    let e = json(&graspc(&[
        "eval",
        "rrr2d",
        "--state",
        state.to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(
        matrix(&v["grasp_matrix"]),
        matrix(&e["blocks"]["grasp_matrix"])
    );
    assert_eq!(
        matrix(&v["hand_jacobian"]),
        matrix(&e["blocks"]["hand_jacobian"])
    );
    // and the same analysis from the state file as from the solve
    let f = json(&graspc(&[
        "analyze",
        "rrr2d",
        "--state",
        state.to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(f["quality"], v["quality"]);
    // the text form: a table with units
    let t = graspc(&["analyze", "rrr2d"]);
    assert_eq!(t.status.code(), Some(0));
    let text = String::from_utf8_lossy(&t.stdout);
    for s in [
        "isotropy index",
        "ε L1",
        "force closure",
        "rigid-body motions",
        "mm/N",
    ] {
        assert!(
            text.contains(s),
            "`{s}` missing from the text form:\n{text}"
        );
    }
}

/// The 2-RRR gripper at its start (no preload), by hand. L = 25 mm (the length scale, the
/// ball's radius); the contacts sit at (∓25, 0) mm from the ball's centre with inward
/// normals ±x and μ = 1/2. Scaled (moments / L): ᵛG̃ = [[1,0,1,0],[0,1,0,1],[0,−1,0,1]] up
/// to signs, so G̃G̃ᵀ = 2 I: every singular value √2, isotropy 1, wrench-ellipsoid volume
/// (4π/3) 2^{3/2}. Primitive wrenches (f_n = 1, f_t = ±μ, moment r × f / L = ∓μ):
/// (1, ½, −½), (1, −½, ½), (−1, −½, −½), (−1, ½, ½), a tetrahedron with its centroid
/// at 0 whose faces have normals (±1, ±2, ±2)/3 at distance 1/3: ε_L1 = 1/3. The L∞ set
/// (each f_n ≤ 1) adds the sums (0, 0, ±1), (0, ±1, 0); its nearest facet is
/// x + y + z = 1/√3·√3 through (1, ½, −½), (1, −½, ½), (0, 1, 0), (0, 0, 1): ε_L∞ = 1/√3.
/// JS / L (S = [I; −I], J of the three-link fingers) = [[−2,−2,0],[0,2,2],[2,2,0],[0,2,2]]
/// up to signs: singular values √24, √8, 0 (its middle column is the sum of the others).
/// Tolerance 1e-12: the entries are sums of a few products of O(1) numbers, so rounding
/// is ~1e-15; 1e-12 leaves a margin for the SVD's and Qhull's own rounding.
#[test]
fn the_2rrr_gripper_matches_its_closed_forms() {
    let v = json(&graspc(&["analyze", "rrr2d", "--json"]));
    let q = &v["quality"];
    let tol = 1e-12;
    let close = |a: f64, b: f64, what: &str| {
        assert!(
            (a - b).abs() <= tol * b.abs().max(1.0),
            "{what}: {a} vs {b}"
        );
    };
    close(num(&v["length_scale"]), 25.0, "L");
    let s2 = 2f64.sqrt();
    for s in v["grasp_matrix_singular_values"].as_array().unwrap() {
        close(num(s), s2, "σ(G̃)");
    }
    close(num(&q["min_singular_value_g"]), s2, "σ_min(G̃)");
    close(num(&q["isotropy_index"]), 1.0, "isotropy");
    close(
        num(&q["wrench_ellipsoid_volume"]),
        4.0 * std::f64::consts::PI / 3.0 * 2f64.powf(1.5),
        "volume",
    );
    close(num(&q["epsilon_l1"]), 1.0 / 3.0, "ε_L1");
    close(num(&q["epsilon_linf"]), 1.0 / 3f64.sqrt(), "ε_L∞");
    assert_eq!(q["force_closure"], true);
    let sj: Vec<f64> =
        serde_json::from_value(v["synergy_jacobian_singular_values"].clone()).unwrap();
    close(sj[0], 24f64.sqrt(), "σ1(J̃S̃)");
    close(sj[1], 8f64.sqrt(), "σ2(J̃S̃)");
    assert!(sj[2].abs() < 1e-12, "σ3(J̃S̃) = {}", sj[2]);
    // one internal force (squeeze along x), spanned by the synergies
    assert_eq!(v["internal_forces"]["dimension"], 1);
    assert_eq!(v["internal_forces"]["controllable_dimension"], 1);
    // rigid-body motions: 3 + 3 unknowns, rank of [−Gᵀ JS] = 4 (the ball's y translation
    // by s3, and the null direction s2 − s1 − s3 of JS)
    assert_eq!(v["rigid_body_motions"]["dimension"], 2);
}

#[test]
fn analyze_errors_are_named_with_their_exit_status() {
    let dir = tmp("errors");
    let bad = dir.join("bad.json");
    std::fs::write(&bad, r#"{"u": [0, 50]}"#).unwrap();
    let missing = dir.join("missing.json");
    let garbage = dir.join("garbage.json");
    std::fs::write(&garbage, "not json").unwrap();
    for (args, kind) in [
        (
            vec!["analyze", "rrr2d", "--state", bad.to_str().unwrap()],
            "input_file",
        ),
        (
            vec!["analyze", "rrr2d", "--state", missing.to_str().unwrap()],
            "input_file",
        ),
        (
            vec!["analyze", "rrr2d", "--state", garbage.to_str().unwrap()],
            "input_file",
        ),
        (vec!["analyze", "nope"], "unknown_model"),
        (vec!["analyze", "rrr2d", "--sigma", "0.1,0.2"], "usage"),
        (vec!["analyze", "rrr2d", "--vary", "w"], "usage"),
        (vec!["analyze", "rrr2d", "--cone-edges", "2"], "usage"),
        (vec!["analyze", "rrr2d", "--rank-tol", "0"], "usage"),
        (vec!["analyze", "rrr2d", "--kq", "1000"], "usage"),
    ] {
        let mut a = args.clone();
        a.push("--json");
        let o = graspc(&a);
        assert_eq!(
            o.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let v = json(&o);
        assert_eq!(v["error"]["kind"], kind, "{args:?}: {v}");
        assert_eq!(v["error"]["exit_status"], 2);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.starts_with("graspc: error: "), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "one sentence: {err}");
    }
    // --state excludes the solve's inputs (clap's usage error, status 2)
    let o = graspc(&[
        "analyze",
        "rrr2d",
        "--state",
        bad.to_str().unwrap(),
        "--kq",
        "300",
    ]);
    assert_eq!(o.status.code(), Some(2));
    // pressed down with 30 N the pinch lets go: the analysis is printed, --strict says 5
    let o = graspc(&[
        "--strict",
        "analyze",
        "pinch3d",
        "--w",
        "0,0,-30,0,0,0",
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(5),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = json(&o);
    assert_eq!(v["error"]["kind"], "invalid_grasp");
    assert!(v.get("quality").is_some());
}

/// The primitive wrenches of hard contacts (scaled: moments / L) with unit normal force
/// and a cone of `edges` edges, built here from the contacts' normals and μ and the
/// printed ᵛG̃.
fn primitives(
    gs: &DMatrix<f64>,
    normals: &[[f64; 3]],
    mu: &[f64],
    edges: usize,
) -> Vec<DVector<f64>> {
    let mut out = Vec::new();
    for (i, (n, &mu)) in normals.iter().zip(mu).enumerate() {
        let n = nalgebra::Vector3::from(*n).normalize();
        let h = if n.x.abs() < 0.9 {
            nalgebra::Vector3::x()
        } else {
            nalgebra::Vector3::y()
        };
        let t1 = n.cross(&h).normalize();
        let t2 = n.cross(&t1);
        for k in 0..edges {
            let a = 2.0 * std::f64::consts::PI * k as f64 / edges as f64;
            let f = n + (t1 * a.cos() + t2 * a.sin()) * mu;
            out.push(gs.columns(3 * i, 3) * f);
        }
    }
    out
}

/// A hand the project does not ship: the four-finger test hand (tests/data/four_finger,
/// metre URDF) placed on a 30 mm ball, analysed through the interpreter. Checked here:
/// G̃ and J̃ are the printed G and J scaled by the printed L (moments / L, joint columns
/// / L); the singular-value measures from nalgebra's SVD of them; the null spaces by
/// their defining products (‖G b‖, ‖[−Gᵀ JS] b‖ at rounding level, tolerance 1e-9 of
/// the matrix's scale: the SVD's null vectors are accurate to ~1e-15 relative, the
/// margin covers the conditioning of G) and their dimensions by rank; ε_L1 by the
/// support function of the primitive wrenches built here: every ball of radius ε about
/// 0 lies in the hull, so h(u) = max_p u·p ≥ ε for every unit u (sampled), and the
/// hull's nearest facet is within the sampled minimum.
#[test]
fn a_hand_the_project_does_not_ship() {
    let out = placed_four_finger(&tmp("four"));
    let o = graspc(&[
        "analyze",
        out.to_str().unwrap(),
        "--cone-edges",
        "4",
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = json(&o);
    assert_eq!(v["evaluation"], "jit");
    let l = num(&v["length_scale"]);
    let g = matrix(&v["grasp_matrix"]);
    let j = matrix(&v["hand_jacobian"]);
    let s = matrix(&v["synergy_matrix"]);
    assert_eq!((g.nrows(), g.ncols(), j.nrows(), j.ncols()), (6, 12, 12, 8));
    // the synergy matrix is the model file's (one column of ones)
    assert!(s.iter().all(|&x| x == 1.0) && s.shape() == (8, 1));
    // scaled as stated: moment rows of G / L; J's joint columns / L (hard contacts have
    // no moment components)
    let gs = DMatrix::from_fn(6, 12, |r, c| g[(r, c)] / if r >= 3 { l } else { 1.0 });
    let js = &j / l;
    let gs_printed = matrix(&v["grasp_matrix_scaled"]);
    assert!((&gs - &gs_printed).amax() <= 1e-14 * gs.amax());
    let sg = singular_values(&gs);
    let q = &v["quality"];
    let rel = |a: f64, b: f64| (a - b).abs() <= 1e-10 * b.abs().max(1e-300);
    assert!(rel(num(&q["min_singular_value_g"]), sg[5]));
    assert!(rel(num(&q["isotropy_index"]), sg[5] / sg[0]));
    let vol = std::f64::consts::PI.powi(3) / 6.0 * sg.iter().product::<f64>();
    assert!(rel(num(&q["wrench_ellipsoid_volume"]), vol));
    let jss = &js * &s;
    let sj = singular_values(&jss);
    assert!(rel(num(&q["hand_min_singular_value"]), *sj.last().unwrap()));
    // H̃ = G̃⁺ᵀ J̃S̃
    let h = gs.clone().pseudo_inverse(1e-12).unwrap().transpose() * &jss;
    let sh = singular_values(&h);
    assert!(rel(num(&q["singularity_distance"]), *sh.last().unwrap()));
    // null spaces
    let ifs = &v["internal_forces"];
    let nb = basis(&ifs["basis"], 12);
    assert_eq!(nb.ncols(), 12 - rank(&gs, 1e-9));
    assert!((&g * &nb).amax() <= 1e-9 * g.amax() * nb.amax());
    let mut a = DMatrix::zeros(12, 7);
    a.view_mut((0, 0), (12, 6)).copy_from(&(-g.transpose()));
    a.view_mut((0, 6), (12, 1)).copy_from(&(&j * &s));
    let rb = basis(&v["rigid_body_motions"]["basis"], 7);
    // scaled: rotation and synergy columns (angles) / L
    let a_scaled = DMatrix::from_fn(12, 7, |r, c| a[(r, c)] / if c >= 3 { l } else { 1.0 });
    assert_eq!(rb.ncols(), 7 - rank(&a_scaled, 1e-9));
    if rb.ncols() > 0 {
        assert!((&a * &rb).amax() <= 1e-9 * a.amax() * rb.amax());
    }
    // ε_L1 against the support function of the primitives built here
    assert_eq!(q["epsilon_contacts"].as_array().unwrap().len(), 4);
    let m = graspc::InterpretedModel::load(&out).expect("the placed hand loads");
    use graspc::runtime::GraspModel;
    let normals: Vec<[f64; 3]> = (0..4).map(|i| m.contact(i).unwrap().normal).collect();
    let mu: Vec<f64> = (0..4)
        .map(|i| m.contact(i).unwrap().friction.unwrap())
        .collect();
    let p = primitives(&gs, &normals, &mu, 4);
    let eps = num(&q["epsilon_l1"]);
    assert!(
        eps > 0.0 && q["force_closure"] == true,
        "a four-finger grasp of a ball: {q}"
    );
    let mut rng = 0x2545F4914F6CDD1Du64;
    let mut unit = || {
        // xorshift, normal-ish by summing uniforms
        let mut x = [0.0; 6];
        for xi in &mut x {
            for _ in 0..4 {
                rng ^= rng << 13;
                rng ^= rng >> 7;
                rng ^= rng << 17;
                *xi += (rng >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            }
        }
        DVector::from_column_slice(&x).normalize()
    };
    let mut hmin = f64::INFINITY;
    for _ in 0..20000 {
        let u = unit();
        let hu = p.iter().map(|w| u.dot(w)).fold(f64::NEG_INFINITY, f64::max);
        assert!(
            hu >= eps - 1e-12,
            "the ε ball leaves the hull along {u}: h = {hu} < ε = {eps}"
        );
        hmin = hmin.min(hu);
    }
    // sampling 6-D directions approaches the minimum from above only slowly: within 2×
    assert!(hmin <= 2.0 * eps, "sampled min h = {hmin}, ε = {eps}");
}
