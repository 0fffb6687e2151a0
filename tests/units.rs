//! The unit check (issue "grasp search", item 5) on a hand the project does not ship: a
//! planar two-finger hand whose URDF this test writes in metres or in millimetres, and
//! a model file whose lengths are mm. A hand, contact offsets and object that differ in
//! size by more than a factor of 100 (`graspc::codegen::model::UNIT_RATIO`) are refused
//! with exit 2 and one sentence naming the three sizes and the likely mistake, with and
//! without a declared shape; `--allow-units` goes on.

#[path = "common/cli.rs"]
mod cli;

use std::path::{Path, PathBuf};

use cli::{graspc, stderr, tmp};

/// The hand: two fingers of two revolute joints about z, the first joints 40 mm either
/// side of {A}'s origin, the second 30 mm above them; each contact 20 mm above its
/// second joint, so at q0 = 0 the tips are at (∓40, 50) mm, on a 40 mm ball centred at
/// (0, 50). `scale` is the URDF's length per mm (1e-3: metres; 1: millimetres).
fn hand(dir: &Path, scale: f64, unit: &str, object: &str) -> PathBuf {
    std::fs::create_dir_all(dir).expect("dir");
    let finger = |f: u32, x: f64| {
        format!(
            r#"  <link name="f{f}_l1"/>
  <link name="f{f}_l2"/>
  <joint name="f{f}_j1" type="revolute">
    <parent link="palm"/><child link="f{f}_l1"/>
    <origin xyz="{x} 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="f{f}_j2" type="revolute">
    <parent link="f{f}_l1"/><child link="f{f}_l2"/>
    <origin xyz="0 {y} 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
"#,
            x = x * scale,
            y = 30.0 * scale
        )
    };
    let urdf = format!(
        "<robot name=\"two\">\n  <link name=\"palm\"/>\n{}{}</robot>\n",
        finger(1, -40.0),
        finger(2, 40.0)
    );
    std::fs::write(dir.join("two.urdf"), urdf).expect("urdf");
    let model = format!(
        r#"kind = "planar"
urdf = "two.urdf"
urdf_length_unit = "{unit}"

[hand]
joints = ["f1_j1", "f1_j2", "f2_j1", "f2_j2"]
q0 = [0.0, 0.0, 0.0, 0.0]

[object]
u0 = [0.0, 50.0, 0.0]
{object}
[stiffness]
kq = 300.0
kq_min = 200.0
kq_max = 400.0

[synergy]
names = ["close"]
matrix = [[-1.0], [-0.5], [1.0], [0.5]]

[[contact]]
name = "tip1"
link = "f1_l2"
type = "hard"
normal = [1.0, 0.0]
friction = 0.5
stiffness = 10.0
xyz = [0.0, 20.0, 0.0]
rpy = [0.0, 0.0, 0.0]

[[contact]]
name = "tip2"
link = "f2_l2"
type = "hard"
normal = [-1.0, 0.0]
friction = 0.5
stiffness = 10.0
xyz = [0.0, 20.0, 0.0]
rpy = [0.0, 0.0, 0.0]
"#
    );
    std::fs::write(dir.join("model.toml"), model).expect("model");
    dir.to_path_buf()
}

const BALL: &str = "shape = \"sphere\"\nradius = 40.0\n";

#[test]
fn the_consistent_hand_loads_without_a_unit_warning() {
    for (name, scale, unit) in [("m", 1e-3, "m"), ("mm", 1.0, "mm")] {
        for (with, object) in [("shape", BALL), ("noshape", "")] {
            let d = hand(
                &tmp("units", &format!("ok_{name}_{with}")),
                scale,
                unit,
                object,
            );
            let o = graspc(&["fk", d.to_str().unwrap()]);
            assert_eq!(o.status.code(), Some(0), "{name} {with}: {}", stderr(&o));
            assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
        }
    }
}

#[test]
fn both_unit_mix_ups_stop_with_and_without_a_shape() {
    // (the URDF's length per mm, the unit the model file claims, the mistake the
    // sentence must name): a metre URDF read as mm makes a 0.05 mm hand against 20 mm
    // offsets (a factor of 400), a mm URDF read as metres a 50 m one (a factor of 1250)
    let cases = [
        (
            1e-3,
            "mm",
            "`urdf_length_unit = \"mm\"` on a URDF in metres",
        ),
        (
            1.0,
            "m",
            "`urdf_length_unit = \"m\"` on a URDF in millimetres",
        ),
    ];
    for (scale, unit, mistake) in cases {
        for (with, object) in [("shape", BALL), ("noshape", "")] {
            let d = hand(
                &tmp("units", &format!("mix_{unit}_{with}")),
                scale,
                unit,
                object,
            );
            let arg = d.to_str().unwrap();
            let o = graspc(&["fk", arg]);
            let e = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{unit} {with}: {e}");
            assert!(e.contains(mistake), "{unit} {with}: {e}");
            // one sentence naming the three sizes
            for size in [
                "hand measures",
                "contact offsets reach 20 mm",
                "object's size is",
            ] {
                assert!(e.contains(size), "{unit} {with}: {size}: {e}");
            }
            assert!(
                e.contains(if with == "shape" {
                    "object's size is 40 mm"
                } else {
                    "object's size is none"
                }),
                "{e}"
            );
            assert!(!e.contains("surface"), "the unit is named first: {e}");
            // the JSON error is a model error with the same sentence
            let o = graspc(&["compliance", arg, "--json"]);
            assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
            let v: serde_json::Value =
                serde_json::from_slice(&o.stdout).expect("json error on stdout");
            assert_eq!(v["error"]["kind"], "model", "{v}");
            assert!(
                v["error"]["message"].as_str().unwrap().contains(mistake),
                "{v}"
            );
            // --allow-units goes on: without a shape the hand loads with a warning
            // naming the mismatch; with one, the contacts are then off the ball
            let o = graspc(&["fk", arg, "--allow-units"]);
            let e = stderr(&o);
            if with == "noshape" {
                assert_eq!(o.status.code(), Some(0), "{e}");
                assert!(e.contains("warning") && e.contains(mistake), "{e}");
            } else {
                assert_eq!(o.status.code(), Some(2), "{e}");
                assert!(e.contains("surface"), "{e}");
            }
        }
    }
}

#[test]
fn an_object_in_metres_is_named_and_off_the_surface_says_unit() {
    let d = hand(
        &tmp("units", "object_m"),
        1e-3,
        "m",
        "shape = \"sphere\"\nradius = 0.04\n",
    );
    let arg = d.to_str().unwrap();
    let o = graspc(&["fk", arg]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("the object's size in metres"), "{e}");
    // accepted, the 40 mm-from-centre contacts of a 0.04 mm ball are off its surface,
    // and the message says that distance is the signature of a unit mistake
    let o = graspc(&["fk", arg, "--allow-units"]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("surface") && e.contains("signature of a unit mistake"),
        "{e}"
    );
}

#[test]
fn place_refuses_an_object_a_hundred_times_off_the_hand_before_searching() {
    let d = hand(&tmp("units", "place"), 1e-3, "m", "");
    let arg = d.to_str().unwrap();
    // a 30 mm ball given in metres: 0.03 mm against a 50 mm hand
    let o = graspc(&["place", arg, "--object", "sphere", "--radius", "0.03"]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("--radius") && e.contains("unit mistake") && e.contains("--radius 30"),
        "{e}"
    );
    // and a 30 m one
    let o = graspc(&["place", arg, "--object", "sphere", "--radius", "30000"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("unit mistake"), "{}", stderr(&o));
}
