<?xml version="1.0"?>
<!-- The meshed_arm test robot of iksolver, written by src/test/scripts/meshed-arm.py. -->
<robot name="meshed_arm">
  <material name="grey"><color rgba="0.55 0.57 0.6 1"/></material>
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="1"/>
  </joint>
  <link name="shoulder_link">
    <visual><geometry><mesh filename="package://meshed_arm/meshes/visual/shoulder.obj"/></geometry></visual>
    <collision><geometry><mesh filename="package://meshed_arm/meshes/collision/shoulder.stl"/></geometry></collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.12"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="upper_arm_link">
    <visual>
      <geometry><mesh filename="../meshes/visual/upper_arm.stl"/></geometry>
      <material name="orange"><color rgba="0.95 0.5 0.1 1"/></material>
    </visual>
  </link>
  <joint name="sensor_mount" type="fixed">
    <parent link="upper_arm_link"/><child link="sensor_link"/>
    <origin xyz="0.06 0 0.2"/>
  </joint>
  <link name="sensor_link">
    <visual>
      <geometry><box size="0.04 0.04 0.04"/></geometry>
      <material name="green"><color rgba="0.1 0.8 0.2 1"/></material>
    </visual>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 0 0.4"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <link name="forearm_link">
    <visual>
      <geometry><mesh filename="package://meshed_arm/meshes/visual/forearm_mm.stl" scale="0.001 0.001 0.001"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="forearm_link"/><child link="wrist_link"/>
    <origin xyz="0 0 0.35"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="1"/>
  </joint>
  <link name="wrist_link">
    <visual><geometry><mesh filename="package://meshed_arm/meshes/visual/wrist.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://meshed_arm/meshes/collision/wrist.stl"/></geometry></collision>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="wrist_link"/><child link="hand_link"/>
    <origin xyz="0 0 0.08"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="hand_link">
    <visual><geometry><mesh filename="package://meshed_arm/meshes/visual/missing.stl"/></geometry></visual>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="hand_link"/><child link="flange"/>
    <origin xyz="0 0 0.08"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="10" velocity="1"/>
  </joint>
  <link name="flange">
    <visual>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="red"><color rgba="0.9 0.1 0.1 1"/></material>
    </visual>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="flange"/><child link="tool0"/>
    <origin xyz="0 0 0.04"/>
  </joint>
  <link name="tool0"/>
</robot>
