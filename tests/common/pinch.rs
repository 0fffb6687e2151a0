//! The planar pinch of the soft-synergy tests (tests/soft_synergy.rs and the CasADi
//! cross-check): a hand the project does not ship, written by the test.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// Half the distance between the two fingertips, mm.
pub const A: f64 = 20.0;
/// Contact stiffness, N/mm (both directions of both hard contacts).
pub const KC: f64 = 10.0;
/// Joint stiffness of the two prismatic fingers, N/mm.
pub const KQ: [f64; 2] = [2.0, 3.0];
/// The one synergy: the left finger closes while the right one opens half as far (the
/// grip shifts to the right), so it and the object's x translation interact.
pub const S: [f64; 2] = [1.0, -0.5];

/// A planar pinch the project does not ship: two prismatic fingers on the x axis of the
/// palm, the left one at x = −A moving along +x, the right one at x = +A moving along −x,
/// each touching the object (origin at the palm origin) with a hard contact at its link
/// origin. `extra_synergy` and `extra_hand` are appended to `[synergy]` and `[hand]`.
pub fn pinch(dir: &Path, extra_hand: &str, extra_synergy: &str) -> PathBuf {
    std::fs::create_dir_all(dir).expect("dir");
    let urdf = format!(
        r#"<robot name="pinch">
  <link name="palm"/>
  <link name="lf"/>
  <link name="rf"/>
  <joint name="left" type="prismatic">
    <parent link="palm"/><child link="lf"/>
    <origin xyz="{m} 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="1" velocity="1"/>
  </joint>
  <joint name="right" type="prismatic">
    <parent link="palm"/><child link="rf"/>
    <origin xyz="{a} 0 0" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="-10" upper="10" effort="1" velocity="1"/>
  </joint>
</robot>
"#,
        m = -A,
        a = A
    );
    std::fs::write(dir.join("pinch.urdf"), urdf).expect("urdf");
    let toml = format!(
        r#"kind = "planar"
urdf = "pinch.urdf"
urdf_length_unit = "mm"

[hand]
joints = ["left", "right"]
q0 = [0.0, 0.0]
{extra_hand}

[object]
u0 = [0.0, 0.0, 0.0]

[stiffness]
kq = [{k0}, {k1}]
kq_min = 0.5
kq_max = 50.0

[synergy]
names = ["shift"]
matrix = [[{s0}], [{s1}]]
{extra_synergy}

[[contact]]
name = "tip_l"
link = "lf"
type = "hard"
normal = [1.0, 0.0]
friction = 0.8
stiffness = {KC}

[[contact]]
name = "tip_r"
link = "rf"
type = "hard"
normal = [-1.0, 0.0]
friction = 0.8
stiffness = {KC}
"#,
        k0 = KQ[0],
        k1 = KQ[1],
        s0 = S[0],
        s1 = S[1],
    );
    std::fs::write(dir.join("model.toml"), toml).expect("model.toml");
    dir.to_path_buf()
}
