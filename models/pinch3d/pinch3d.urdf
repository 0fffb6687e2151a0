<?xml version="1.0"?>
<!-- A spatial two-finger test hand (graspc's spatial test model). Finger a: abduction
     about z, two flexion joints about y. Finger b: abduction about x, flexion about y,
     a continuous joint and a distal joint that mimics it (multiplier 0.5). Lengths in
     millimetres (urdf_length_unit = "mm" in model.toml). -->
<robot name="pinch3d">
  <link name="palm"/>
  <link name="a_base"/>
  <link name="a_l1"/>
  <link name="a_l2"/>
  <link name="a_l3"/>
  <link name="b_l1"/>
  <link name="b_l2"/>
  <link name="b_l3"/>
  <link name="b_l4"/>
  <joint name="a_mount" type="fixed">
    <parent link="palm"/><child link="a_base"/>
    <origin xyz="-40 0 0" rpy="0 0 0.3"/>
  </joint>
  <joint name="a_j1" type="revolute">
    <parent link="a_base"/><child link="a_l1"/>
    <origin xyz="0 0 5" rpy="0 0 -0.3"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="a_j2" type="revolute">
    <parent link="a_l1"/><child link="a_l2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="a_j3" type="revolute">
    <parent link="a_l2"/><child link="a_l3"/>
    <origin xyz="0 0 50" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="b_j1" type="revolute">
    <parent link="palm"/><child link="b_l1"/>
    <origin xyz="40 0 5" rpy="0.1 0 3.141592653589793"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="b_j2" type="revolute">
    <parent link="b_l1"/><child link="b_l2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="b_j3" type="continuous">
    <parent link="b_l2"/><child link="b_l3"/>
    <origin xyz="0 0 45" rpy="0 0 0"/><axis xyz="0 0.6 0.8"/>
  </joint>
  <joint name="b_j4" type="revolute">
    <parent link="b_l3"/><child link="b_l4"/>
    <origin xyz="0 0 20" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <mimic joint="b_j3" multiplier="0.5" offset="0.05"/>
    <limit lower="-1" upper="2" effort="1" velocity="1"/>
  </joint>
</robot>
