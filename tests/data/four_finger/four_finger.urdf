<?xml version="1.0"?>
<!-- A four-finger test hand (not a real one), in metres: four two-joint fingers on a
     50 mm circle of the palm, each mounted by a fixed joint, a revolute proximal joint
     and a continuous distal joint, and a fingertip link on a fixed joint. Positive
     joint values curl a finger towards the palm's z axis. -->
<robot name="four_finger">
  <link name="palm"/>
  <link name="f0_base"/>
  <link name="f0_l1"/>
  <link name="f0_l2"/>
  <link name="f0_tip"/>
  <joint name="f0_mount" type="fixed">
    <parent link="palm"/><child link="f0_base"/>
    <origin xyz="0.050000 0.000000 0" rpy="0 0 0.000000000000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_base"/><child link="f0_l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.3" upper="1.6" effort="1" velocity="1"/>
  </joint>
  <joint name="f0_j2" type="continuous">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="f0_tip_mount" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="f1_base"/>
  <link name="f1_l1"/>
  <link name="f1_l2"/>
  <link name="f1_tip"/>
  <joint name="f1_mount" type="fixed">
    <parent link="palm"/><child link="f1_base"/>
    <origin xyz="0.000000 0.050000 0" rpy="0 0 1.570796326794897"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_base"/><child link="f1_l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.3" upper="1.6" effort="1" velocity="1"/>
  </joint>
  <joint name="f1_j2" type="continuous">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="f1_tip_mount" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="f2_base"/>
  <link name="f2_l1"/>
  <link name="f2_l2"/>
  <link name="f2_tip"/>
  <joint name="f2_mount" type="fixed">
    <parent link="palm"/><child link="f2_base"/>
    <origin xyz="-0.050000 0.000000 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_base"/><child link="f2_l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.3" upper="1.6" effort="1" velocity="1"/>
  </joint>
  <joint name="f2_j2" type="continuous">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="f2_tip_mount" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="f3_base"/>
  <link name="f3_l1"/>
  <link name="f3_l2"/>
  <link name="f3_tip"/>
  <joint name="f3_mount" type="fixed">
    <parent link="palm"/><child link="f3_base"/>
    <origin xyz="-0.000000 -0.050000 0" rpy="0 0 4.712388980384690"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_base"/><child link="f3_l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.3" upper="1.6" effort="1" velocity="1"/>
  </joint>
  <joint name="f3_j2" type="continuous">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="f3_tip_mount" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
</robot>
