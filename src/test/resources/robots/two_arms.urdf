<?xml version="1.0"?>
<!-- A two-armed robot, kinematics only: a torso that turns about its vertical axis (+-170 deg) carrying two 7-joint arms with the Franka Emika Panda's published Denavit-Hartenberg parameters and limits, mounted 0.25 m either side of the torso's axis at 0.9 m, tilted 45 deg outward. Written for iksolver. Tips: left_hand, right_hand. -->
<robot name="two_armed_robot">
  <link name="base"/>
  <link name="torso"/>
  <link name="left_arm_mount"/>
  <link name="left_link1"/>
  <link name="left_link2"/>
  <link name="left_link3"/>
  <link name="left_link4"/>
  <link name="left_link5"/>
  <link name="left_link6"/>
  <link name="left_link7"/>
  <link name="left_hand"/>
  <link name="right_arm_mount"/>
  <link name="right_link1"/>
  <link name="right_link2"/>
  <link name="right_link3"/>
  <link name="right_link4"/>
  <link name="right_link5"/>
  <link name="right_link6"/>
  <link name="right_link7"/>
  <link name="right_hand"/>
  <joint name="torso_joint" type="revolute">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0.9" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="10" velocity="2"/>
  </joint>
  <joint name="left_arm_mount_joint" type="fixed">
    <parent link="torso"/>
    <child link="left_arm_mount"/>
    <origin xyz="0 0.25 0" rpy="-0.7853981634 0 0"/>
  </joint>
  <joint name="left_joint1" type="revolute">
    <parent link="left_arm_mount"/>
    <child link="left_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="10" velocity="2"/>
  </joint>
  <joint name="left_joint2" type="revolute">
    <parent link="left_link1"/>
    <child link="left_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="10" velocity="2"/>
  </joint>
  <joint name="left_joint3" type="revolute">
    <parent link="left_link2"/>
    <child link="left_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="10" velocity="2"/>
  </joint>
  <joint name="left_joint4" type="revolute">
    <parent link="left_link3"/>
    <child link="left_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="10" velocity="2"/>
  </joint>
  <joint name="left_joint5" type="revolute">
    <parent link="left_link4"/>
    <child link="left_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="10" velocity="2"/>
  </joint>
  <joint name="left_joint6" type="revolute">
    <parent link="left_link5"/>
    <child link="left_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="10" velocity="2"/>
  </joint>
  <joint name="left_joint7" type="revolute">
    <parent link="left_link6"/>
    <child link="left_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="10" velocity="2"/>
  </joint>
  <joint name="left_hand_joint" type="fixed">
    <parent link="left_link7"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.107" rpy="0 0 -0.7853981634"/>
  </joint>
  <joint name="right_arm_mount_joint" type="fixed">
    <parent link="torso"/>
    <child link="right_arm_mount"/>
    <origin xyz="0 -0.25 0" rpy="0.7853981634 0 0"/>
  </joint>
  <joint name="right_joint1" type="revolute">
    <parent link="right_arm_mount"/>
    <child link="right_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="10" velocity="2"/>
  </joint>
  <joint name="right_joint2" type="revolute">
    <parent link="right_link1"/>
    <child link="right_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="10" velocity="2"/>
  </joint>
  <joint name="right_joint3" type="revolute">
    <parent link="right_link2"/>
    <child link="right_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="10" velocity="2"/>
  </joint>
  <joint name="right_joint4" type="revolute">
    <parent link="right_link3"/>
    <child link="right_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="10" velocity="2"/>
  </joint>
  <joint name="right_joint5" type="revolute">
    <parent link="right_link4"/>
    <child link="right_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="10" velocity="2"/>
  </joint>
  <joint name="right_joint6" type="revolute">
    <parent link="right_link5"/>
    <child link="right_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="10" velocity="2"/>
  </joint>
  <joint name="right_joint7" type="revolute">
    <parent link="right_link6"/>
    <child link="right_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="10" velocity="2"/>
  </joint>
  <joint name="right_hand_joint" type="fixed">
    <parent link="right_link7"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.107" rpy="0 0 -0.7853981634"/>
  </joint>
</robot>
