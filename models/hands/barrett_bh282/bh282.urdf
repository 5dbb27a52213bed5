<?xml version="1.0"?>
<!-- Barrett BH8-282, expanded from Robotnik's BSD-3 barrett_hand_description/urdf/bh282.urdf.xacro
     (macro bhand_macro with name="bh"); see README.md in this folder. Inertial, transmission and
     Gazebo elements are dropped; mesh paths are relative to this file. Metres, radians. -->
<robot name="barrett_bh282">
  <link name="bh_base_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/palm_282.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/palm_282.dae"/></geometry></collision>
  </link>
  <link name="bh_finger_31_link">
    <visual><origin xyz="-0.04 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/knuckle_fixed.dae"/></geometry></visual>
    <collision><origin xyz="-0.04 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/knuckle_fixed.dae"/></geometry></collision>
  </link>
  <joint name="bh_j31_joint" type="fixed">
    <parent link="bh_base_link"/>
    <child link="bh_finger_31_link"/>
    <origin xyz="0 0 0.0252" rpy="0 0 -1.570796327"/>
  </joint>
  <link name="bh_finger_11_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/knuckle.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/knuckle.dae"/></geometry></collision>
  </link>
  <joint name="bh_j11_joint" type="revolute">
    <parent link="bh_base_link"/>
    <child link="bh_finger_11_link"/>
    <origin xyz="-0.025 0 0.0252" rpy="0 0 1.5708"/>
    <axis xyz="0 0 -1"/>
    <limit effort="30.0" lower="0" upper="3.1416" velocity="2.0"/>
  </joint>
  <link name="bh_finger_12_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger.dae"/></geometry></collision>
  </link>
  <joint name="bh_j12_joint" type="revolute">
    <parent link="bh_finger_11_link"/>
    <child link="bh_finger_12_link"/>
    <origin xyz="-0.05 0 0.0339" rpy="1.5708 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="30.0" lower="0.0" upper="2.44" velocity="2.0"/>
  </joint>
  <link name="bh_finger_13_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger_tip.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger_tip.dae"/></geometry></collision>
  </link>
  <joint name="bh_j13_joint" type="revolute">
    <parent link="bh_finger_12_link"/>
    <child link="bh_finger_13_link"/>
    <origin xyz="-0.069936 0.003 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="30.0" lower="0.0" upper="0.84" velocity="2.0"/>
    <mimic joint="bh_j12_joint" multiplier="0.344262295"/>
  </joint>
  <link name="bh_finger_21_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/knuckle.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/knuckle.dae"/></geometry></collision>
  </link>
  <joint name="bh_j21_joint" type="revolute">
    <parent link="bh_base_link"/>
    <child link="bh_finger_21_link"/>
    <origin xyz="0.025 0 0.0252" rpy="0 0 1.5708"/>
    <axis xyz="0 0 1"/>
    <limit effort="30.0" lower="0" upper="3.1416" velocity="2.0"/>
    <mimic joint="bh_j11_joint" multiplier="1"/>
  </joint>
  <link name="bh_finger_22_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger.dae"/></geometry></collision>
  </link>
  <joint name="bh_j22_joint" type="revolute">
    <parent link="bh_finger_21_link"/>
    <child link="bh_finger_22_link"/>
    <origin xyz="-0.05 0 0.0339" rpy="1.5708 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="30.0" lower="0.0" upper="2.44" velocity="2.0"/>
  </joint>
  <link name="bh_finger_23_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger_tip.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger_tip.dae"/></geometry></collision>
  </link>
  <joint name="bh_j23_joint" type="revolute">
    <parent link="bh_finger_22_link"/>
    <child link="bh_finger_23_link"/>
    <origin xyz="-0.069936 0.003 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="30.0" lower="0.0" upper="0.84" velocity="2.0"/>
    <mimic joint="bh_j22_joint" multiplier="0.344262295"/>
  </joint>
  <link name="bh_finger_32_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger.dae"/></geometry></collision>
  </link>
  <joint name="bh_j32_joint" type="revolute">
    <parent link="bh_finger_31_link"/>
    <child link="bh_finger_32_link"/>
    <origin xyz="-0.05 0 0.0339" rpy="1.5708 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="30.0" lower="0.0" upper="2.44" velocity="2.0"/>
  </joint>
  <link name="bh_finger_33_link">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger_tip.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/finger_tip.dae"/></geometry></collision>
  </link>
  <joint name="bh_j33_joint" type="revolute">
    <parent link="bh_finger_32_link"/>
    <child link="bh_finger_33_link"/>
    <origin xyz="-0.069936 0.003 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit effort="30.0" lower="0.0" upper="0.84" velocity="2.0"/>
    <mimic joint="bh_j32_joint" multiplier="0.344262295"/>
  </joint>
</robot>
