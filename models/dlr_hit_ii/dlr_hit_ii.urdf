<?xml version="1.0"?>
<!-- DLR/HIT Hand II, kinematics only (graspc model dlr_hit_ii). Written from the finger DH
     table and base frames of SynGrasp 2.2 SGDLRHandII.m (standard DH, rows [alpha a theta d]:
     J1 [pi/2 0 q 0], J2 [0 55 q 0], J3 [0 25 q 0], J4 [0 25 q 0], mm), finger bases
     base = H*B, H = diag(1,-1,-1,1). Root link "palm" is the inertial frame {A}.
     Each DH step T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) is split: joint <f>_j<i> rotates
     about z of DH frame i-1 (its child link <f>_l<i> is DH frame i-1 rotated by q_i); the
     constant Tx(a_i) Rx(alpha_i) is the origin of the next joint. <f>_tip (fixed, 25 mm
     along x of <f>_l4) is DH frame 4, the fingertip. The distal joint j4 mimics j3 1:1
     (steel coupling). Limits (hithand_ros): abduction +-15 deg, proximal 0..85 deg,
     middle/distal 0..65 deg. Lengths in metres. -->
<robot name="dlr_hit_ii">
  <link name="palm"/>
  <link name="thumb_l1"/>
  <link name="thumb_l2"/>
  <link name="thumb_l3"/>
  <link name="thumb_l4"/>
  <link name="thumb_tip"/>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/><child link="thumb_l1"/>
    <origin xyz="0.062569 -0.044545 -0.080045" rpy="-2.915788963 1.083655820 -0.411359803"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.261799" upper="0.261799" effort="10" velocity="1"/>
  </joint>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_l1"/><child link="thumb_l2"/>
    <origin xyz="0 0 0" rpy="1.570796327 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.483530" effort="10" velocity="1"/>
  </joint>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_l2"/><child link="thumb_l3"/>
    <origin xyz="0.055 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
  </joint>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_l3"/><child link="thumb_l4"/>
    <origin xyz="0.025 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
    <mimic joint="thumb_j3" multiplier="1" offset="0"/>
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_l4"/><child link="thumb_tip"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
  </joint>
  <link name="index_l1"/>
  <link name="index_l2"/>
  <link name="index_l3"/>
  <link name="index_l4"/>
  <link name="index_tip"/>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/><child link="index_l1"/>
    <origin xyz="-0.00253 -0.0368 -0.108744" rpy="0.000000000 1.570796327 0.087266693"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.261799" upper="0.261799" effort="10" velocity="1"/>
  </joint>
  <joint name="index_j2" type="revolute">
    <parent link="index_l1"/><child link="index_l2"/>
    <origin xyz="0 0 0" rpy="1.570796327 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.483530" effort="10" velocity="1"/>
  </joint>
  <joint name="index_j3" type="revolute">
    <parent link="index_l2"/><child link="index_l3"/>
    <origin xyz="0.055 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
  </joint>
  <joint name="index_j4" type="revolute">
    <parent link="index_l3"/><child link="index_l4"/>
    <origin xyz="0.025 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
    <mimic joint="index_j3" multiplier="1" offset="0"/>
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_l4"/><child link="index_tip"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
  </joint>
  <link name="middle_l1"/>
  <link name="middle_l2"/>
  <link name="middle_l3"/>
  <link name="middle_l4"/>
  <link name="middle_tip"/>
  <joint name="middle_j1" type="revolute">
    <parent link="palm"/><child link="middle_l1"/>
    <origin xyz="-0.0037 -0.01 -0.119044" rpy="0.000000000 1.570796327 -0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.261799" upper="0.261799" effort="10" velocity="1"/>
  </joint>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_l1"/><child link="middle_l2"/>
    <origin xyz="0 0 0" rpy="1.570796327 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.483530" effort="10" velocity="1"/>
  </joint>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_l2"/><child link="middle_l3"/>
    <origin xyz="0.055 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
  </joint>
  <joint name="middle_j4" type="revolute">
    <parent link="middle_l3"/><child link="middle_l4"/>
    <origin xyz="0.025 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
    <mimic joint="middle_j3" multiplier="1" offset="0"/>
  </joint>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_l4"/><child link="middle_tip"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
  </joint>
  <link name="ring_l1"/>
  <link name="ring_l2"/>
  <link name="ring_l3"/>
  <link name="ring_l4"/>
  <link name="ring_tip"/>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/><child link="ring_l1"/>
    <origin xyz="-0.00253 0.0168 -0.114044" rpy="0.000000000 1.570796327 -0.087266693"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.261799" upper="0.261799" effort="10" velocity="1"/>
  </joint>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_l1"/><child link="ring_l2"/>
    <origin xyz="0 0 0" rpy="1.570796327 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.483530" effort="10" velocity="1"/>
  </joint>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_l2"/><child link="ring_l3"/>
    <origin xyz="0.055 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
  </joint>
  <joint name="ring_j4" type="revolute">
    <parent link="ring_l3"/><child link="ring_l4"/>
    <origin xyz="0.025 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
    <mimic joint="ring_j3" multiplier="1" offset="0"/>
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_l4"/><child link="ring_tip"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
  </joint>
  <link name="little_l1"/>
  <link name="little_l2"/>
  <link name="little_l3"/>
  <link name="little_l4"/>
  <link name="little_tip"/>
  <joint name="little_j1" type="revolute">
    <parent link="palm"/><child link="little_l1"/>
    <origin xyz="0.000972 0.043396 -0.095044" rpy="0.000000000 1.570796327 -0.174532707"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.261799" upper="0.261799" effort="10" velocity="1"/>
  </joint>
  <joint name="little_j2" type="revolute">
    <parent link="little_l1"/><child link="little_l2"/>
    <origin xyz="0 0 0" rpy="1.570796327 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.483530" effort="10" velocity="1"/>
  </joint>
  <joint name="little_j3" type="revolute">
    <parent link="little_l2"/><child link="little_l3"/>
    <origin xyz="0.055 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
  </joint>
  <joint name="little_j4" type="revolute">
    <parent link="little_l3"/><child link="little_l4"/>
    <origin xyz="0.025 0 0" rpy="0.000000000 0.000000000 0.000000000"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.000000" upper="1.134464" effort="10" velocity="1"/>
    <mimic joint="little_j3" multiplier="1" offset="0"/>
  </joint>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_l4"/><child link="little_tip"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
  </joint>
</robot>
