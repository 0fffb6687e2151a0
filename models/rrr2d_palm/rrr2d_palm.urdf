<?xml version="1.0"?>
<!-- The 2-RRR planar gripper of the paper's Sec. VI (see docs/design.md): two fingers of
     three 50 mm links each, first joints at x = -25 mm and x = +25 mm, all joint axes
     along z of the palm frame. Lengths in metres (URDF convention). -->
<robot name="rrr2d_palm">
  <link name="palm"/>
  <link name="f1_l1"/>
  <link name="f1_l2"/>
  <link name="f1_l3"/>
  <link name="f2_l1"/>
  <link name="f2_l2"/>
  <link name="f2_l3"/>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.025 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.3" upper="6.3" effort="10" velocity="1"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.3" upper="6.3" effort="10" velocity="1"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.3" upper="6.3" effort="10" velocity="1"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.3" upper="6.3" effort="10" velocity="1"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.3" upper="6.3" effort="10" velocity="1"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.3" upper="6.3" effort="10" velocity="1"/>
  </joint>
</robot>
