<?xml version="1.0"?>
<!-- A two-finger test gripper: not the Barrett, to show any URDF hand with a sidecar loads. -->
<robot name="test_gripper">
  <link name="palm"><collision><geometry><mesh filename="meshes/palm.obj"/></geometry></collision></link>
  <link name="left"><collision><geometry><mesh filename="meshes/finger.obj"/></geometry></collision></link>
  <link name="right"><collision><geometry><mesh filename="meshes/finger.obj"/></geometry></collision></link>
  <joint name="left_joint" type="revolute">
    <parent link="palm"/><child link="left"/>
    <origin xyz="-0.025 0 0.02" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="1.2" effort="1" velocity="1"/>
  </joint>
  <joint name="right_joint" type="revolute">
    <parent link="palm"/><child link="right"/>
    <origin xyz="0.025 0 0.02" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.2" effort="1" velocity="1"/>
    <mimic joint="left_joint" multiplier="1"/>
  </joint>
</robot>
