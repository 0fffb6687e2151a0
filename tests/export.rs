//! `graspc export mjcf` end to end: the file is written, it is well-formed XML with the
//! documented structure (docs/mujoco.md), bad input is a named error with exit status 2,
//! and a hand the project does not ship exports too. MuJoCo itself runs the exported
//! models in the Python tests (python/tests/test_mujoco.py).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use quick_xml::Reader;
use quick_xml::events::Event;

#[path = "common/cli.rs"]
mod cli;

use cli::{graspc, placed_four_finger, stderr};

/// A fresh directory for this file's test `name`.
fn tmp(name: &str) -> PathBuf {
    cli::tmp("export", name)
}

/// One element: its name, its attributes and its depth.
#[derive(Debug, Clone)]
struct El {
    name: String,
    attrs: BTreeMap<String, String>,
    path: Vec<String>,
}

/// Every element of a well-formed document (the parse panics on malformed XML), and
/// the leading comment.
fn parse(xml: &str) -> (Vec<El>, String) {
    let mut r = Reader::from_str(xml);
    let mut out = Vec::new();
    let mut stack: Vec<String> = Vec::new();
    let mut comment = String::new();
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Eof => break,
            Event::Comment(c) if comment.is_empty() => {
                comment = String::from_utf8_lossy(&c).to_string();
            }
            ev @ (Event::Start(_) | Event::Empty(_)) => {
                let empty = matches!(ev, Event::Empty(_));
                let (Event::Start(e) | Event::Empty(e)) = ev else {
                    unreachable!()
                };
                let name = String::from_utf8_lossy(e.name().as_ref()).to_string();
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.expect("attribute");
                        (
                            String::from_utf8_lossy(a.key.as_ref()).to_string(),
                            a.unescape_value().expect("value").to_string(),
                        )
                    })
                    .collect();
                out.push(El {
                    name: name.clone(),
                    attrs,
                    path: stack.clone(),
                });
                if !empty {
                    stack.push(name);
                }
            }
            Event::End(e) => {
                let name = String::from_utf8_lossy(e.name().as_ref()).to_string();
                assert_eq!(stack.pop().as_deref(), Some(name.as_str()), "balanced tags");
            }
            _ => {}
        }
    }
    assert!(stack.is_empty(), "every element closed");
    (out, comment)
}

fn nums(s: &str) -> Vec<f64> {
    s.split_whitespace()
        .map(|x| x.parse().expect("a number"))
        .collect()
}

fn export(model: &str, extra: &[&str], dir: &Path) -> (Vec<El>, String) {
    let file = dir.join(format!(
        "{}.xml",
        Path::new(model).file_name().unwrap().to_str().unwrap()
    ));
    let mut args = vec!["export", "mjcf", model, "-o", file.to_str().unwrap()];
    args.extend_from_slice(extra);
    let o = graspc(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains("wrote"), "{}", stderr(&o));
    let xml = std::fs::read_to_string(&file).expect("the file is written");
    parse(&xml)
}

fn named<'a>(els: &'a [El], tag: &str, name: &str) -> Option<&'a El> {
    els.iter()
        .find(|e| e.name == tag && e.attrs.get("name").map(String::as_str) == Some(name))
}

#[test]
fn rrr2d_exports_the_documented_structure() {
    let (els, comment) = export("rrr2d", &[], &tmp("rrr2d"));
    assert_eq!(els[0].name, "mujoco");
    assert!(comment.contains("Units: MuJoCo's SI"), "{comment}");
    assert!(comment.contains("Damping"), "{comment}");
    assert!(comment.contains("solref"), "{comment}");
    // the object: a body `object` on two slides and a hinge, centre of mass at {B}
    let obj = named(&els, "body", "object").expect("body `object`");
    assert!(obj.path.iter().any(|p| p == "worldbody"));
    for j in ["object_x", "object_y", "object_rz"] {
        assert!(named(&els, "joint", j).is_some(), "joint {j}");
    }
    let inertial = els
        .iter()
        .find(|e| {
            e.name == "inertial" && e.path.len() == obj.path.len() + 1 && {
                // the inertial right under `object`
                let i = els.iter().position(|x| std::ptr::eq(x, obj)).unwrap();
                els[i + 1..]
                    .iter()
                    .take_while(|x| x.path.len() > obj.path.len())
                    .any(|x| std::ptr::eq(x, *e))
            }
        })
        .expect("object inertial");
    assert_eq!(inertial.attrs["pos"], "0 0 0");
    // six position actuators, kp = k_q = 300 N·mm/rad = 0.3 N·m/rad
    let acts: Vec<&El> = els.iter().filter(|e| e.name == "position").collect();
    assert_eq!(acts.len(), 6);
    for a in &acts {
        assert_eq!(nums(&a.attrs["kp"]), vec![0.3]);
    }
    // two hard contacts: two `connect`s, springs of 10 N/mm = 1e4 N/m along {O}'s axes
    let connects: Vec<&El> = els.iter().filter(|e| e.name == "connect").collect();
    assert_eq!(connects.len(), 2);
    let s = named(&els, "joint", "contact_tip1_x").expect("contact slide");
    assert_eq!(nums(&s.attrs["stiffness"]), vec![1e4]);
    // collisions off, gravity off
    assert!(
        els.iter()
            .any(|e| e.name == "flag"
                && e.attrs.get("contact").map(String::as_str) == Some("disable"))
    );
    let opt = els.iter().find(|e| e.name == "option").unwrap();
    assert_eq!(nums(&opt.attrs["gravity"]), vec![0.0, 0.0, 0.0]);
    // the keyframe `state`: qpos = each joint's ref (the state), ctrl = q0 at the start
    let key = named(&els, "key", "state").expect("keyframe state");
    let refs: Vec<f64> = els
        .iter()
        .filter(|e| e.name == "joint")
        .map(|e| nums(&e.attrs["ref"])[0])
        .collect();
    assert_eq!(nums(&key.attrs["qpos"]), refs);
    let pi = std::f64::consts::PI;
    let q0 = [pi, -pi / 2.0, -pi / 2.0, 0.0, pi / 2.0, pi / 2.0];
    assert_eq!(nums(&key.attrs["ctrl"]), q0.to_vec());
}

#[test]
fn a_state_file_sets_the_keyframe_and_the_gains() {
    let dir = tmp("state");
    let o = graspc(&[
        "compliance",
        "rrr2d",
        "--kq",
        "350",
        "--sigma=-0.76,0.21,0.54",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0));
    let state = dir.join("fig3.json");
    std::fs::write(&state, &o.stdout).unwrap();
    let (els, _) = export(
        "rrr2d",
        &["--state", state.to_str().unwrap(), "--gravity", "0,-9.81,0"],
        &dir,
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let st = &v["state"];
    let key = named(&els, "key", "state").unwrap();
    let ctrl = nums(&key.attrs["ctrl"]);
    let pi = std::f64::consts::PI;
    let q0 = [pi, -pi / 2.0, -pi / 2.0, 0.0, pi / 2.0, pi / 2.0];
    let sigma: Vec<f64> = serde_json::from_value(st["sigma"].clone()).unwrap();
    for k in 0..6 {
        // S = [I; −I]
        let s = if k < 3 { sigma[k] } else { -sigma[k - 3] };
        assert!((ctrl[k] - (q0[k] + s)).abs() < 1e-12, "ctrl[{k}]");
    }
    for a in els.iter().filter(|e| e.name == "position") {
        assert!((nums(&a.attrs["kp"])[0] - 0.35).abs() < 1e-12);
    }
    // the object starts at the state's pose (m)
    let y = named(&els, "joint", "object_y").unwrap();
    let u: Vec<f64> = serde_json::from_value(st["u"].clone()).unwrap();
    assert!((nums(&y.attrs["ref"])[0] - u[1] * 1e-3).abs() < 1e-15);
    let opt = els.iter().find(|e| e.name == "option").unwrap();
    assert_eq!(nums(&opt.attrs["gravity"]), vec![0.0, -9.81, 0.0]);
}

#[test]
fn pinch3d_merges_fixed_joints_and_couples_mimic_joints() {
    let (els, _) = export("pinch3d", &[], &tmp("pinch3d"));
    // the free object
    assert!(
        els.iter()
            .any(|e| e.name == "joint" && e.attrs.get("type").map(String::as_str) == Some("free"))
    );
    // a_mount is fixed: its child link is merged into the palm (no body of its own)
    assert!(
        !els.iter().any(
            |e| e.name == "joint" && e.attrs.get("name").map(String::as_str) == Some("a_mount")
        )
    );
    // b_j4 mimics b_j3 (multiplier 0.5): a joint equality about qpos0
    let eq = named(&els, "joint", "mimic_b_j4").expect("mimic equality");
    assert_eq!(eq.attrs["joint1"], "b_j4");
    assert_eq!(eq.attrs["joint2"], "b_j3");
    assert_eq!(nums(&eq.attrs["polycoef"]), vec![0.0, 0.5, 0.0, 0.0, 0.0]);
    // the soft contact: a point connect plus two hand points and its torsion tendon
    assert!(named(&els, "connect", "contact_b_tip").is_some());
    assert!(named(&els, "connect", "contact_b_tip_px").is_some());
    assert!(named(&els, "connect", "contact_b_tip_py").is_some());
    let t = named(&els, "fixed", "contact_b_tip_rz").expect("torsion tendon");
    // 200 N·mm/rad = 0.2 N·m/rad
    assert_eq!(nums(&t.attrs["stiffness"]), vec![0.2]);
    assert_eq!(nums(&t.attrs["springlength"]), vec![0.0, 0.0]);
}

#[test]
fn a_hand_the_project_does_not_ship_exports() {
    // the four-finger test hand (tests/data/four_finger, metre URDF), placed on a 30 mm
    // ball as tests/physics.rs places it
    let dir = tmp("four");
    let out = placed_four_finger(&dir);
    let (els, comment) = export(out.to_str().unwrap(), &[], &dir);
    assert!(comment.contains("`four`"), "{comment}");
    assert_eq!(els.iter().filter(|e| e.name == "position").count(), 8);
    assert_eq!(els.iter().filter(|e| e.name == "connect").count(), 4);
    let geom = named(&els, "geom", "object").expect("the ball");
    assert_eq!(geom.attrs["type"], "sphere");
    assert_eq!(nums(&geom.attrs["size"]), vec![0.03]);
    // `contacts` mode: one explicit pair per contact, fingertip sphere and ball, the
    // model's μ, a direct-form solref (negative: stiffness, damping with the ratio β =
    // 10 ms of every other spring) and the constant impedance d = 0.99; no geom
    // collides by contype
    let (els, _) = export(
        out.to_str().unwrap(),
        &["--contacts", "contacts", "--gravity", "0,0,-9.81"],
        &tmp("four_contacts"),
    );
    let pairs: Vec<&El> = els.iter().filter(|e| e.name == "pair").collect();
    assert_eq!(pairs.len(), 4);
    for p in pairs {
        let name = &p.attrs["name"];
        assert_eq!(p.attrs["geom1"], format!("{name}_tip"));
        assert_eq!(p.attrs["geom2"], "object");
        assert_eq!(p.attrs["condim"], "3");
        assert_eq!(nums(&p.attrs["friction"])[..2], [0.5, 0.5]);
        let sr = nums(&p.attrs["solref"]);
        assert!(sr[0] < 0.0 && sr[1] < 0.0, "{sr:?}");
        assert!((sr[1] / sr[0] - 0.01).abs() < 1e-15, "{sr:?}");
        assert_eq!(nums(&p.attrs["solimp"])[..2], [0.99, 0.99]);
    }
    assert!(
        els.iter()
            .filter(|e| e.name == "geom")
            .all(|e| e.attrs.get("contype").map(String::as_str) == Some("0")),
        "collisions only through the pairs"
    );
    assert_eq!(els.iter().filter(|e| e.name == "connect").count(), 0);
}

#[test]
fn bad_input_is_a_named_error() {
    let dir = tmp("bad");
    let file = dir.join("x.xml");
    let f = file.to_str().unwrap();
    for (args, says) in [
        (
            vec!["export", "mjcf", "rrr2d", "--contacts", "bogus", "-o", f],
            "unknown contact mode `bogus`",
        ),
        (
            vec!["export", "mjcf", "rrr2d", "--gravity", "0,1", "-o", f],
            "--gravity: expected 3 values",
        ),
        (
            vec!["export", "mjcf", "no_such_model", "-o", f],
            "no_such_model",
        ),
    ] {
        let o = graspc(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains(says), "{args:?}: {e}");
        assert_eq!(e.lines().count(), 1, "one sentence: {e}");
    }
    // a state of the wrong model names the file and the field
    let state = dir.join("pinch.json");
    let o = graspc(&["compliance", "pinch3d", "--json"]);
    std::fs::write(&state, &o.stdout).unwrap();
    let o = graspc(&[
        "export",
        "mjcf",
        "rrr2d",
        "--state",
        state.to_str().unwrap(),
        "-o",
        f,
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("pinch.json") && e.contains("field `u`"), "{e}");
    assert!(!file.exists(), "no file is written on an error");
}
