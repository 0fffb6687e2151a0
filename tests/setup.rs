//! Grasp setup: forward kinematics (`fk`) against the generated `contact_frames` and the
//! interpreter, object shapes checked at load, the unit-mix-up warning.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::{Rng, model_dir, random_phi};
use graspc::codegen::Interpreted;
use graspc::runtime::{ContactFrame, Part, Pose};

fn graspc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("graspc runs")
}

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("setup")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

/// A copy of models/rrr2d with `edit` applied to its model.toml.
fn rrr2d_variant(name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let d = tmp(name).join(name);
    std::fs::create_dir_all(&d).expect("dir");
    let src = model_dir("rrr2d");
    std::fs::copy(src.join("rrr2d.urdf"), d.join("rrr2d.urdf")).expect("copy");
    let text = std::fs::read_to_string(src.join("model.toml")).expect("read");
    std::fs::write(d.join("model.toml"), edit(text)).expect("write");
    d
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

/// fk's contact frames as the generated/interpreted layout: per contact {H} position,
/// rotation rows, then {O}.
fn fk_layout(fk: &graspc::fk::Fk) -> Vec<f64> {
    let mut v = vec![0.0; ContactFrame::LEN * fk.contacts.len()];
    for (c, out) in fk
        .contacts
        .iter()
        .zip(v.chunks_exact_mut(ContactFrame::LEN))
    {
        ContactFrame {
            hand: Pose {
                position: c.hand_position,
                rotation: c.hand_rotation,
            },
            object: Pose {
                position: c.object_position,
                rotation: c.object_rotation,
            },
        }
        .write(out);
    }
    v
}

macro_rules! fk_matches_generated {
    ($test:ident, $name:ident) => {
        #[test]
        fn $test() {
            use graspc::compiled::$name as g;
            let sys = graspc::codegen::build_system(&model_dir(stringify!($name))).expect("model");
            let interp = Interpreted::new(sys.clone());
            let sz = sys.sizes;
            let mut rng = Rng::new(0x5e7_u64);
            let mut work = Vec::new();
            for _ in 0..50 {
                let phi = random_phi(&sys, &mut rng);
                let u = &phi[..sz.n_u];
                let q: Vec<f64> = (0..sz.n_q)
                    .map(|k| phi[Part::Q.phi_index(&sz, k)])
                    .collect();
                // a random reference orientation of the chart (spatial models)
                let chart: Vec<f64> = if sys.rotation_chart_len() == 0 {
                    Vec::new()
                } else {
                    graspc::codegen::kinematics::Rot3::from_rpy([
                        rng.sym(3.0),
                        rng.sym(1.5),
                        rng.sym(3.0),
                    ])
                    .0
                    .iter()
                    .flatten()
                    .copied()
                    .collect()
                };
                let fk = graspc::fk::forward(&sys.model, &q, u, &chart);
                let mine = fk_layout(&fk);
                let mut arr = [0.0; g::N_PHI];
                arr.copy_from_slice(&phi);
                // the generated code's chart parameters: R_ref, then the unilateral
                // contacts' states (the frames do not depend on them)
                let params: Vec<f64> = chart
                    .iter()
                    .copied()
                    .chain(sys.unilateral.iter().map(|_| 1.0))
                    .collect();
                assert_eq!(params.len(), g::N_CHART);
                let mut carr: g::ChartParams = [0.0; graspc::runtime::chart::CHART_CAPACITY];
                carr[..params.len()].copy_from_slice(&params);
                let mut out = [[0.0; ContactFrame::LEN]; g::N_CONTACTS];
                g::contact_frames(&arr, &carr, &mut out);
                let generated: Vec<f64> = out.iter().flatten().copied().collect();
                let mut interpreted = vec![0.0; generated.len()];
                let with_chart: Vec<f64> = phi.iter().chain(&params).copied().collect();
                interp.frames(&with_chart, &mut work, &mut interpreted);
                // positions are O(100) mm, rotations O(1): 1e-12 relative to the larger
                // is a few hundred ulps of accumulated rounding along a 4-joint chain
                let scale = mine.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
                assert!(
                    max_diff(&mine, &generated) <= 1e-12 * scale,
                    "fk vs generated: {}",
                    max_diff(&mine, &generated)
                );
                assert!(
                    max_diff(&mine, &interpreted) <= 1e-12 * scale,
                    "fk vs interpreter: {}",
                    max_diff(&mine, &interpreted)
                );
                // every contact link is among the link frames, at the chain's end
                for (c, cf) in sys.model.contacts.iter().zip(&fk.contacts) {
                    let l = &fk.links[&c.link];
                    let h = graspc::codegen::kinematics::Pose {
                        r: graspc::codegen::kinematics::Rot3(l.rotation),
                        p: l.position,
                    }
                    .compose(&graspc::codegen::kinematics::Pose::from_xyz_rpy(
                        c.xyz, c.rpy,
                    ));
                    assert!(max_diff(&h.p, &cf.hand_position) <= 1e-12 * scale);
                }
            }
        }
    };
}

fk_matches_generated!(fk_matches_generated_rrr2d, rrr2d);
fk_matches_generated!(fk_matches_generated_pinch3d, pinch3d);
fk_matches_generated!(fk_matches_generated_dlr_hit_ii, dlr_hit_ii);
fk_matches_generated!(fk_matches_generated_rrr2d_palm, rrr2d_palm);

#[test]
fn fk_json_has_the_documented_keys_and_the_paper_geometry() {
    let o = graspc(&["fk", "models/rrr2d", "--json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    // docs/design.md's geometry: finger 1's third link starts at (−75, 50), its tip touches
    // the ball's left equator (−25, 50); the ball (radius 25) is centred at (0, 50)
    let l3 = &v["links"]["f1_l3"];
    assert_eq!(l3["position"][0].as_f64(), Some(-75.0));
    assert!((l3["position"][1].as_f64().unwrap() - 50.0).abs() < 1e-12);
    assert_eq!(l3["rotation"].as_array().map(|r| r.len()), Some(3));
    let c = &v["contacts"][0];
    for k in [
        "name",
        "hand_position",
        "object_position",
        "normal",
        "surface_distance",
    ] {
        assert!(c.get(k).is_some(), "missing `{k}`");
    }
    assert_eq!(c["name"], "tip1");
    assert!((c["hand_position"][0].as_f64().unwrap() + 25.0).abs() < 1e-12);
    // the tip is on the 25 mm ball: |(−25, 50) − (0, 50)| − 25 = 0 up to rounding of π
    assert!(c["surface_distance"].as_f64().unwrap().abs() < 1e-12);
    assert_eq!(c["normal"][0].as_f64(), Some(1.0));
    // without a shape the distance is null
    let p = graspc(&["fk", "models/pinch3d", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&p.stdout).expect("json");
    assert!(v["contacts"][0]["surface_distance"].is_null());
}

#[test]
fn fk_reads_a_state_file() {
    let d = tmp("fkstate");
    let f = d.join("state.json");
    // finger 1's first joint turned by −π/2 from q0: the finger turns about its base
    // (−25, 0) by −90°, the tip's offset from the base (0, 50) becomes (50, 0): the tip
    // is at (25, 0)
    let state = serde_json::json!({
        "u": [0.0, 50.0, 0.0], "f": [0.0, 0.0, 0.0, 0.0],
        "tau": vec![0.0; 6], "q": [-std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0],
        "eta": vec![0.0; 3], "w": vec![0.0; 3], "kq": vec![300.0; 6], "sigma": vec![0.0; 3]
    });
    std::fs::write(&f, state.to_string()).expect("write");
    let o = graspc(&[
        "fk",
        "models/rrr2d",
        "--state",
        f.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let h = &v["contacts"][0]["hand_position"];
    assert!((h[0].as_f64().unwrap() - 25.0).abs() < 1e-12, "{h}");
    assert!(h[1].as_f64().unwrap().abs() < 1e-12, "{h}");
    // the tip (25, 0) is √(25² + 50²) − 25 mm from the ball's surface
    let d = v["contacts"][0]["surface_distance"].as_f64().unwrap();
    assert!((d - (25.0_f64.hypot(50.0) - 25.0)).abs() < 1e-12);
}

/// `fk --state` needs only the pose (`u` and `q`; the forces are not used), `graspc fk .`
/// names the model by its folder, and a folder name with `-` is a model name.
#[test]
fn fk_takes_a_pose_alone_the_current_folder_and_a_hyphenated_name() {
    let d = tmp("fk_small_things");
    let f = d.join("pose.json");
    let q = [-std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0];
    std::fs::write(
        &f,
        serde_json::json!({"u": [0.0, 50.0, 0.0], "q": q}).to_string(),
    )
    .unwrap();
    let o = graspc(&[
        "fk",
        "models/rrr2d",
        "--state",
        f.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    // the same tip as fk_reads_a_state_file's full state: (25, 0)
    let h = &v["contacts"][0]["hand_position"];
    assert!((h[0].as_f64().unwrap() - 25.0).abs() < 1e-12, "{h}");
    // a misspelt field is still named
    std::fs::write(
        &f,
        serde_json::json!({"u": [0.0, 50.0, 0.0], "q": q, "sigmaa": [0.0]}).to_string(),
    )
    .unwrap();
    let o = graspc(&["fk", "models/rrr2d", "--state", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("unknown field `sigmaa`"));
    // a copy of rrr2d named my-hand, run from inside it as `.`
    let hand = d.join("my-hand");
    std::fs::create_dir_all(&hand).unwrap();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/rrr2d");
    for e in std::fs::read_dir(&src).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), hand.join(e.file_name())).unwrap();
    }
    let o = Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(["fk", ".", "--json"])
        .current_dir(&hand)
        .output()
        .expect("graspc runs");
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(v["model"], "my-hand");
}

#[test]
fn a_contact_that_misses_the_ball_by_2_mm_is_refused_with_the_distance() {
    // a 23 mm ball around the same centre: both tips are 2 mm outside it
    let d = rrr2d_variant("miss", |t| t.replace("radius = 25.0", "radius = 23.0"));
    let o = graspc(&["compliance", d.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("tip1") && e.contains("2 mm outside") && e.contains("--allow-gap"),
        "{e}"
    );
    assert_eq!(e.trim().lines().count(), 1, "{e}");
    // --allow-gap accepts it with a warning naming the distance
    let o = graspc(&["compliance", d.to_str().unwrap(), "--allow-gap"]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{e}");
    assert!(e.contains("warning") && e.contains("2 mm outside"), "{e}");
    // a declared gap of 2 mm on both contacts is accepted without warning
    let d = rrr2d_variant("gap", |t| {
        t.replace("radius = 25.0", "radius = 23.0")
            .replace("stiffness = 10.0", "stiffness = 10.0\ngap = 2.0")
    });
    let o = graspc(&["fk", d.to_str().unwrap()]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!String::from_utf8_lossy(&o.stderr).contains("warning"));
}

#[test]
fn a_normal_that_is_not_the_surface_normal_is_refused_and_a_missing_one_derived() {
    let d = rrr2d_variant("badnormal", |t| {
        t.replacen("normal = [1.0, 0.0]", "normal = [1.0, 0.1]", 1)
    });
    let o = graspc(&["fk", d.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    // atan(0.1) = 0.0997 rad from the surface normal
    assert!(e.contains("tip1") && e.contains("9.967e-2 rad"), "{e}");
    // without normals the box derives them: the tips touch the faces x = ∓25 of a
    // 50 × 80 box, inward normals ±x
    let d = rrr2d_variant("boxnormal", |t| {
        t.replace("normal = [1.0, 0.0]\n", "")
            .replace("normal = [-1.0, 0.0]\n", "")
            .replace(
                "shape = \"sphere\"\nradius = 25.0",
                "shape = \"box\"\nsize = [50.0, 80.0]",
            )
    });
    let m = graspc::codegen::model::load(&d).expect("loads");
    let (u0, chart0) = graspc::fk::start(&m);
    let fk = graspc::fk::forward(&m, &[0.0; 6], &u0, &chart0);
    assert_eq!(fk.contacts[0].normal_source, "surface");
    assert!(max_diff(&fk.contacts[0].normal, &[1.0, 0.0, 0.0]) < 1e-12);
    assert!(max_diff(&fk.contacts[1].normal, &[-1.0, 0.0, 0.0]) < 1e-12);
}

#[test]
fn a_metre_urdf_read_as_millimetres_is_refused_unless_allowed() {
    let d = rrr2d_variant("mm", |t| {
        t.replace("urdf_length_unit = \"m\"", "urdf_length_unit = \"mm\"")
            .replace("shape = \"sphere\"\nradius = 25.0\n", "")
    });
    // links of 0.05 mm against contact offsets of 50 mm: a factor of 1000
    let e = graspc::codegen::model::load(&d).expect_err("refused");
    assert!(
        matches!(e, graspc::codegen::ModelError::UnitMismatch { .. }),
        "{e}"
    );
    assert!(e.to_string().contains("urdf_length_unit"), "{e}");
    let m = graspc::codegen::model::load_with(
        &d,
        &graspc::codegen::LoadOptions::new().with_allow_units(true),
    )
    .expect("loads with allow_units");
    assert_eq!(m.warnings.len(), 1, "{:?}", m.warnings);
    assert!(
        m.warnings[0].contains("urdf_length_unit"),
        "{}",
        m.warnings[0]
    );
    let o = graspc(&["fk", d.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("urdf_length_unit"));
    // the shipped models are consistent
    for name in ["rrr2d", "pinch3d", "dlr_hit_ii", "rrr2d_palm"] {
        let m = graspc::codegen::model::load(&model_dir(name)).expect("loads");
        assert!(m.warnings.is_empty(), "{name}: {:?}", m.warnings);
    }
}

fn place_json(args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let mut a = vec!["place"];
    a.extend_from_slice(args);
    a.push("--json");
    let o = graspc(&a);
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    let v = serde_json::from_slice(&o.stdout).unwrap_or(serde_json::Value::Null);
    (o.status.code(), v, err)
}

fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

#[test]
fn place_rederives_rrr2d_q0_from_the_ball_alone() {
    // rrr2d without its q0: every joint at 0, the contact points named on the ball (its
    // left and right equator), the ball of radius 25 at (0, 50)
    let d = rrr2d_variant("rrr2d_bare", |t| {
        let start = t.find("q0 = [").expect("q0");
        let end = start + t[start..].find(']').expect("]") + 1;
        let t = format!(
            "{}q0 = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]{}",
            &t[..start],
            &t[end..]
        );
        t.replace(
            "name = \"tip1\"",
            "name = \"tip1\"\nobject_xyz = [-25.0, 0.0, 0.0]",
        )
        .replace(
            "name = \"tip2\"",
            "name = \"tip2\"\nobject_xyz = [25.0, 0.0, 0.0]",
        )
    });
    let paper = [
        std::f64::consts::PI,
        -std::f64::consts::FRAC_PI_2,
        -std::f64::consts::FRAC_PI_2,
        0.0,
        std::f64::consts::FRAC_PI_2,
        std::f64::consts::FRAC_PI_2,
    ];
    // from the geometry alone (the model's q0 = 0 start leads nowhere, so the deterministic
    // further starts place each finger), and from an open pre-grasp (fingers spread, 1.07
    // rad from q0 at the first joints), which places both fingers at once
    for (tag, start) in [
        ("alone", None),
        ("pregrasp", Some("2.0,-0.5,-0.5,1.1416,0.5,0.5")),
    ] {
        let out = d.parent().unwrap().join(format!("rrr2d_placed_{tag}"));
        let mut args = vec![
            d.to_str().unwrap().to_string(),
            "--object".into(),
            "sphere".into(),
            "--radius".into(),
            "25".into(),
            "--center".into(),
            "0,50".into(),
            "-o".into(),
            out.to_str().unwrap().into(),
        ];
        if let Some(s) = start {
            args.extend(["--start".to_string(), s.to_string()]);
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, v, err) = place_json(&args);
        assert_eq!(code, Some(0), "{tag}: {err}");
        let q0 = floats(&v["q0"]);
        for (a, b) in q0.iter().zip(&paper) {
            // angles compare modulo 2π; the issue asks for 1e-6 rad
            let e = (a - b).rem_euclid(std::f64::consts::TAU);
            let e = e.min(std::f64::consts::TAU - e);
            assert!(e < 1e-6, "{tag}: q0 {q0:?} vs {paper:?}");
        }
        assert_eq!(v["solves"], true);
        // the written model loads (its contacts pass the surface check) and solves
        let o = graspc(&["compliance", out.to_str().unwrap(), "--json"]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{tag}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}

#[test]
fn place_grasps_a_70_mm_ball_with_the_dlr_hit_hand_from_zero_posture() {
    let out = tmp("dlr").join("dlr_placed");
    let (code, v, err) = place_json(&[
        "tests/data/dlr_fingertips",
        "--object",
        "sphere",
        "--radius",
        "35",
        "--from-zero",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(v["contacts"].as_array().map(|c| c.len()), Some(5));
    assert_eq!(v["solves"], true);
    // every joint inside its URDF limits less the 1 % margin
    let m = graspc::codegen::model::load(&out).expect("the placed model loads");
    for (k, (q, lim)) in m.q0.iter().zip(&m.joint_limits).enumerate() {
        let (lo, hi) = lim.expect("the DLR/HIT URDF limits every joint");
        let margin = 0.01 * (hi - lo) * (1.0 - 1e-9);
        assert!(
            *q >= lo + margin && *q <= hi - margin,
            "joint {k}: {q} not in [{lo}, {hi}]"
        );
    }
    // independent check of the geometry: each fingertip's distance from the ball centre
    // is 35 mm and its {H} z axis (the soft contact's normal) points at the centre; the
    // solver stops at ~1e-14 mm, the check allows 1e-9 mm and 1e-6 rad
    let (u0, chart0) = graspc::fk::start(&m);
    let fk = graspc::fk::forward(&m, &vec![0.0; m.n_q()], &u0, &chart0);
    let c = [m.u0[0], m.u0[1], m.u0[2]];
    for k in &fk.contacts {
        let d: Vec<f64> = (0..3).map(|i| c[i] - k.hand_position[i]).collect();
        let r = d.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((r - 35.0).abs() < 1e-9, "{}: {r}", k.name);
        let z: Vec<f64> = (0..3).map(|i| k.hand_rotation[i][2]).collect();
        let cos: f64 = (0..3).map(|i| z[i] * d[i] / r).sum();
        assert!(cos > (1e-6_f64).cos(), "{}: cos {cos}", k.name);
    }
}

#[test]
fn place_puts_an_unshipped_four_finger_metre_hand_on_a_ball_and_it_solves() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/four_finger");
    let out = tmp("four").join("four_placed");
    let (code, v, err) = place_json(&[
        src.to_str().unwrap(),
        "--object",
        "sphere",
        "--radius",
        "30",
        "--center",
        "0,0,60",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(v["solves"], true);
    let q = floats(&v["q0"]);
    // by hand, in each finger's plane: the tip is at radius 50 − 40 sin q1 − 30 sin(q1+q2)
    // and height 40 cos q1 + 30 cos(q1+q2) (metre URDF: 0.04 m and 0.03 m links), 30 mm
    // from the centre (0, 60), its pad normal (−cos(q1+q2), −sin(q1+q2)) towards it
    for f in 0..4 {
        let (q1, q2) = (q[2 * f], q[2 * f + 1]);
        let r = 50.0 - 40.0 * q1.sin() - 30.0 * (q1 + q2).sin();
        let z = 40.0 * q1.cos() + 30.0 * (q1 + q2).cos();
        let dist = r.hypot(z - 60.0);
        assert!((dist - 30.0).abs() < 1e-9, "finger {f}: {dist}");
        let n = (-(q1 + q2).cos(), -(q1 + q2).sin());
        let to_c = (-r / dist, (60.0 - z) / dist);
        assert!((n.0 - to_c.0).abs() < 1e-6 && (n.1 - to_c.1).abs() < 1e-6);
    }
    // and the placed model's compliance is positive definite
    let o = graspc(&["compliance", out.to_str().unwrap(), "--json"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn place_fails_with_a_named_error_when_the_ball_is_out_of_reach() {
    let (code, _, err) = place_json(&[
        "tests/data/dlr_fingertips",
        "--object",
        "sphere",
        "--radius",
        "35",
        "--center",
        "0,0,-600",
    ]);
    assert_eq!(code, Some(3), "{err}");
    assert!(
        err.contains("no placement found") && err.contains("_tip"),
        "{err}"
    );
    let (code, _, err) = place_json(&["models/rrr2d", "--object", "torus", "--radius", "3"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("unknown object"), "{err}");
}

/// `--free-object`: a ball 40 mm beyond the DLR/HIT hand's reach from its zero posture
/// (the shipped u0 moved 40 mm along −z, away from the palm) cannot be placed where it
/// is; with its centre an unknown too, the ball comes back into the hand and every
/// fingertip sits on it.
#[test]
fn place_with_a_free_object_moves_the_ball_into_reach() {
    let m0 = graspc::codegen::model::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/dlr_fingertips"),
    )
    .expect("model");
    let far = format!("{},{},{}", m0.u0[0], m0.u0[1], m0.u0[2] - 40.0);
    let base = [
        "tests/data/dlr_fingertips",
        "--object",
        "sphere",
        "--radius",
        "35",
        "--from-zero",
        "--center",
        far.as_str(),
    ];
    let (code, _, err) = place_json(&base);
    assert_eq!(code, Some(3), "{err}");
    assert!(err.contains("no placement found"), "{err}");
    let out = tmp("dlr_free").join("dlr_free");
    let mut args = base.to_vec();
    let o = out.to_str().unwrap();
    args.extend(["--free-object", "-o", o]);
    let (code, v, err) = place_json(&args);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(v["solves"], true);
    let u0 = floats(&v["u0"]);
    let moved = ((u0[0] - m0.u0[0]).powi(2)
        + (u0[1] - m0.u0[1]).powi(2)
        + (u0[2] - (m0.u0[2] - 40.0)).powi(2))
    .sqrt();
    // it had to move: from where it was given no placement exists
    assert!(moved > 1.0, "the centre moved {moved} mm");
    // independent check on the written model: every fingertip 35 mm from the written
    // centre (to 1e-9 mm, the solver stopping at ~1e-14 mm), its soft contact's normal
    // (z of {H}) at the centre to 1e-6 rad
    let m = graspc::codegen::model::load(&out).expect("the placed model loads");
    let (u, chart) = graspc::fk::start(&m);
    let fk = graspc::fk::forward(&m, &vec![0.0; m.n_q()], &u, &chart);
    for k in &fk.contacts {
        let d: Vec<f64> = (0..3).map(|i| u0[i] - k.hand_position[i]).collect();
        let r = d.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((r - 35.0).abs() < 1e-9, "{}: {r}", k.name);
        let z: Vec<f64> = (0..3).map(|i| k.hand_rotation[i][2]).collect();
        let cos: f64 = (0..3).map(|i| z[i] * d[i] / r).sum();
        assert!(cos > (1e-6_f64).cos(), "{}: cos {cos}", k.name);
    }
}
