"""`graspc.load(..., allow_units=True)`: the CLI's `--allow-units` as a load option, on a
planar two-finger hand this file writes (its URDF in metres, read as millimetres)."""

from pathlib import Path

import pytest

import graspc

URDF = """<robot name="two">
  <link name="palm"/>
  {fingers}</robot>
"""

FINGER = """<link name="f{f}_l1"/>
  <link name="f{f}_l2"/>
  <joint name="f{f}_j1" type="revolute">
    <parent link="palm"/><child link="f{f}_l1"/>
    <origin xyz="{x} 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="f{f}_j2" type="revolute">
    <parent link="f{f}_l1"/><child link="f{f}_l2"/>
    <origin xyz="0 0.03 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  """

MODEL = """kind = "planar"
urdf = "two.urdf"
urdf_length_unit = "{unit}"

[hand]
joints = ["f1_j1", "f1_j2", "f2_j1", "f2_j2"]
q0 = [0.0, 0.0, 0.0, 0.0]

[object]
u0 = [0.0, 50.0, 0.0]

[stiffness]
kq = 300.0
kq_min = 200.0
kq_max = 400.0

[synergy]
names = ["close"]
matrix = [[-1.0], [-0.5], [1.0], [0.5]]
""" + "".join(
    f"""
[[contact]]
name = "tip{f}"
link = "f{f}_l2"
type = "hard"
normal = [{n}, 0.0]
friction = 0.5
stiffness = 10.0
xyz = [0.0, 20.0, 0.0]
rpy = [0.0, 0.0, 0.0]
"""
    for f, n in ((1, "1.0"), (2, "-1.0"))
)


def hand(tmp_path: Path, unit: str) -> Path:
    d = tmp_path / f"two_{unit}"
    d.mkdir()
    fingers = FINGER.format(f=1, x=-0.04) + FINGER.format(f=2, x=0.04)
    (d / "two.urdf").write_text(URDF.format(fingers=fingers))
    (d / "model.toml").write_text(MODEL.format(unit=unit))
    return d


def test_a_metre_urdf_read_as_millimetres_is_refused_unless_allowed(tmp_path):
    # the metre URDF read as mm: a 0.05 mm hand against 20 mm contact offsets (400 times)
    d = hand(tmp_path, "mm")
    with pytest.raises(graspc.GraspcError) as e:
        graspc.load(str(d))
    assert 'urdf_length_unit = "mm"` on a URDF in metres' in str(e.value)
    m = graspc.load(str(d), allow_units=True)
    assert m.evaluation == "jit"
    # the same URDF read as metres loads as it is
    ok = graspc.load(str(hand(tmp_path, "m")))
    assert ok.evaluation == "jit"
