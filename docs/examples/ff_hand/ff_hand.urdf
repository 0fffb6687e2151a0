<?xml version="1.0"?>
<!-- A four-finger test hand (graspc docs/examples): fingers 90 degrees apart on a
     50 mm circle, each two phalanges (40 and 30 mm) bending towards the palm axis. -->
<robot name="ff_hand">
  <material name="palm_grey"><color rgba="0.55 0.57 0.6 1"/></material>
  <material name="finger_blue"><color rgba="0.25 0.45 0.75 1"/></material>
  <link name="palm">
    <visual><origin xyz="0 0 -0.005"/><geometry><box size="0.12 0.12 0.01"/></geometry><material name="palm_grey"/></visual>
    <collision><origin xyz="0 0 -0.005"/><geometry><box size="0.12 0.12 0.01"/></geometry></collision>
  </link>
  <link name="f0_base"/>
  <link name="f0_proximal">
    <visual><geometry><mesh filename="package://ff_hand/meshes/proximal.stl"/></geometry><material name="finger_blue"/></visual>
    <collision><geometry><mesh filename="package://ff_hand/meshes/proximal.stl"/></geometry></collision>
  </link>
  <link name="f0_distal">
    <visual><geometry><mesh filename="package://ff_hand/meshes/distal.stl"/></geometry><material name="finger_blue"/></visual>
    <collision><geometry><mesh filename="package://ff_hand/meshes/distal.stl"/></geometry></collision>
  </link>
  <link name="f0_tip"/>
  <joint name="f0_mount" type="fixed"><parent link="palm"/><child link="f0_base"/><origin xyz="0.05 0 0" rpy="0 0 0"/></joint>
  <joint name="f0_j1" type="revolute"><parent link="f0_base"/><child link="f0_proximal"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.6" effort="1" velocity="1"/></joint>
  <joint name="f0_j2" type="revolute"><parent link="f0_proximal"/><child link="f0_distal"/><origin xyz="0 0 0.04"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.8" effort="1" velocity="1"/></joint>
  <joint name="f0_tip_mount" type="fixed"><parent link="f0_distal"/><child link="f0_tip"/><origin xyz="0 0 0.03"/></joint>
  <link name="f1_base"/>
  <link name="f1_proximal">
    <visual><geometry><mesh filename="package://ff_hand/meshes/proximal.stl"/></geometry><material name="finger_blue"/></visual>
    <collision><geometry><mesh filename="package://ff_hand/meshes/proximal.stl"/></geometry></collision>
  </link>
  <link name="f1_distal">
    <visual><geometry><mesh filename="package://ff_hand/meshes/distal.stl"/></geometry><material name="finger_blue"/></visual>
    <collision><geometry><mesh filename="package://ff_hand/meshes/distal.stl"/></geometry></collision>
  </link>
  <link name="f1_tip"/>
  <joint name="f1_mount" type="fixed"><parent link="palm"/><child link="f1_base"/><origin xyz="3.06162e-18 0.05 0" rpy="0 0 1.5707963267948966"/></joint>
  <joint name="f1_j1" type="revolute"><parent link="f1_base"/><child link="f1_proximal"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.6" effort="1" velocity="1"/></joint>
  <joint name="f1_j2" type="revolute"><parent link="f1_proximal"/><child link="f1_distal"/><origin xyz="0 0 0.04"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.8" effort="1" velocity="1"/></joint>
  <joint name="f1_tip_mount" type="fixed"><parent link="f1_distal"/><child link="f1_tip"/><origin xyz="0 0 0.03"/></joint>
  <link name="f2_base"/>
  <link name="f2_proximal">
    <visual><geometry><mesh filename="package://ff_hand/meshes/proximal.stl"/></geometry><material name="finger_blue"/></visual>
    <collision><geometry><mesh filename="package://ff_hand/meshes/proximal.stl"/></geometry></collision>
  </link>
  <link name="f2_distal">
    <visual><geometry><mesh filename="package://ff_hand/meshes/distal.stl"/></geometry><material name="finger_blue"/></visual>
    <collision><geometry><mesh filename="package://ff_hand/meshes/distal.stl"/></geometry></collision>
  </link>
  <link name="f2_tip"/>
  <joint name="f2_mount" type="fixed"><parent link="palm"/><child link="f2_base"/><origin xyz="-0.05 6.12323e-18 0" rpy="0 0 3.1415926535897931"/></joint>
  <joint name="f2_j1" type="revolute"><parent link="f2_base"/><child link="f2_proximal"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.6" effort="1" velocity="1"/></joint>
  <joint name="f2_j2" type="revolute"><parent link="f2_proximal"/><child link="f2_distal"/><origin xyz="0 0 0.04"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.8" effort="1" velocity="1"/></joint>
  <joint name="f2_tip_mount" type="fixed"><parent link="f2_distal"/><child link="f2_tip"/><origin xyz="0 0 0.03"/></joint>
  <link name="f3_base"/>
  <link name="f3_proximal">
    <visual><geometry><mesh filename="package://ff_hand/meshes/proximal.stl"/></geometry><material name="finger_blue"/></visual>
    <collision><geometry><mesh filename="package://ff_hand/meshes/proximal.stl"/></geometry></collision>
  </link>
  <link name="f3_distal">
    <visual><geometry><mesh filename="package://ff_hand/meshes/distal.stl"/></geometry><material name="finger_blue"/></visual>
    <collision><geometry><mesh filename="package://ff_hand/meshes/distal.stl"/></geometry></collision>
  </link>
  <link name="f3_tip"/>
  <joint name="f3_mount" type="fixed"><parent link="palm"/><child link="f3_base"/><origin xyz="-9.18485e-18 -0.05 0" rpy="0 0 4.7123889803846897"/></joint>
  <joint name="f3_j1" type="revolute"><parent link="f3_base"/><child link="f3_proximal"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.6" effort="1" velocity="1"/></joint>
  <joint name="f3_j2" type="revolute"><parent link="f3_proximal"/><child link="f3_distal"/><origin xyz="0 0 0.04"/><axis xyz="0 -1 0"/><limit lower="-0.3" upper="1.8" effort="1" velocity="1"/></joint>
  <joint name="f3_tip_mount" type="fixed"><parent link="f3_distal"/><child link="f3_tip"/><origin xyz="0 0 0.03"/></joint>
</robot>
