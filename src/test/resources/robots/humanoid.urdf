<?xml version="1.0"?>
<!-- A humanoid, kinematics only: a pelvis with two 6-joint legs and, above a torso joint, two 7-joint arms. Written for iksolver from the published dimensions of PAL Robotics' TALOS (hip width 0.17 m, thigh 0.38 m, shin 0.325 m, ankle to sole 0.107 m; shoulders 0.46 m apart, 0.43 m above the torso joint; upper arm 0.30 m, forearm 0.28 m) and its joint ranges. X forward, Z up. Tips: left_hand, right_hand, left_sole, right_sole. -->
<robot name="humanoid">
  <link name="pelvis"/>
  <link name="left_hip_yaw_link"/>
  <link name="left_hip_roll_link"/>
  <link name="left_hip_pitch_link"/>
  <link name="left_knee_link"/>
  <link name="left_ankle_pitch_link"/>
  <link name="left_ankle_roll_link"/>
  <link name="left_sole"/>
  <link name="right_hip_yaw_link"/>
  <link name="right_hip_roll_link"/>
  <link name="right_hip_pitch_link"/>
  <link name="right_knee_link"/>
  <link name="right_ankle_pitch_link"/>
  <link name="right_ankle_roll_link"/>
  <link name="right_sole"/>
  <link name="torso"/>
  <link name="left_shoulder_pitch_link"/>
  <link name="left_shoulder_roll_link"/>
  <link name="left_shoulder_yaw_link"/>
  <link name="left_elbow_link"/>
  <link name="left_wrist_yaw_link"/>
  <link name="left_wrist_pitch_link"/>
  <link name="left_wrist_roll_link"/>
  <link name="left_hand"/>
  <link name="right_shoulder_pitch_link"/>
  <link name="right_shoulder_roll_link"/>
  <link name="right_shoulder_yaw_link"/>
  <link name="right_elbow_link"/>
  <link name="right_wrist_yaw_link"/>
  <link name="right_wrist_pitch_link"/>
  <link name="right_wrist_roll_link"/>
  <link name="right_hand"/>
  <joint name="left_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="left_hip_yaw_link"/>
    <origin xyz="0 0.085 -0.0271" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.349066" upper="0.785398" effort="10" velocity="2"/>
  </joint>
  <joint name="left_hip_roll" type="revolute">
    <parent link="left_hip_yaw_link"/>
    <child link="left_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.610865" effort="10" velocity="2"/>
  </joint>
  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_roll_link"/>
    <child link="left_hip_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="0.785398" effort="10" velocity="2"/>
  </joint>
  <joint name="left_knee" type="revolute">
    <parent link="left_hip_pitch_link"/>
    <child link="left_knee_link"/>
    <origin xyz="0 0 -0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.617994" effort="10" velocity="2"/>
  </joint>
  <joint name="left_ankle_pitch" type="revolute">
    <parent link="left_knee_link"/>
    <child link="left_ankle_pitch_link"/>
    <origin xyz="0 0 -0.325" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308997" upper="0.785398" effort="10" velocity="2"/>
  </joint>
  <joint name="left_ankle_roll" type="revolute">
    <parent link="left_ankle_pitch_link"/>
    <child link="left_ankle_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="10" velocity="2"/>
  </joint>
  <joint name="left_sole_joint" type="fixed">
    <parent link="left_ankle_roll_link"/>
    <child link="left_sole"/>
    <origin xyz="0 0 -0.107" rpy="0 0 0"/>
  </joint>
  <joint name="right_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="right_hip_yaw_link"/>
    <origin xyz="0 -0.085 -0.0271" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.349066" effort="10" velocity="2"/>
  </joint>
  <joint name="right_hip_roll" type="revolute">
    <parent link="right_hip_yaw_link"/>
    <child link="right_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.610865" upper="0.523599" effort="10" velocity="2"/>
  </joint>
  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_roll_link"/>
    <child link="right_hip_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="0.785398" effort="10" velocity="2"/>
  </joint>
  <joint name="right_knee" type="revolute">
    <parent link="right_hip_pitch_link"/>
    <child link="right_knee_link"/>
    <origin xyz="0 0 -0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.617994" effort="10" velocity="2"/>
  </joint>
  <joint name="right_ankle_pitch" type="revolute">
    <parent link="right_knee_link"/>
    <child link="right_ankle_pitch_link"/>
    <origin xyz="0 0 -0.325" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308997" upper="0.785398" effort="10" velocity="2"/>
  </joint>
  <joint name="right_ankle_roll" type="revolute">
    <parent link="right_ankle_pitch_link"/>
    <child link="right_ankle_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="10" velocity="2"/>
  </joint>
  <joint name="right_sole_joint" type="fixed">
    <parent link="right_ankle_roll_link"/>
    <child link="right_sole"/>
    <origin xyz="0 0 -0.107" rpy="0 0 0"/>
  </joint>
  <joint name="torso_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="torso"/>
    <origin xyz="0 0 0.0722" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.308997" upper="1.308997" effort="10" velocity="2"/>
  </joint>
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="left_shoulder_pitch_link"/>
    <origin xyz="0 0.23 0.43" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="0.785398" effort="10" velocity="2"/>
  </joint>
  <joint name="left_shoulder_roll" type="revolute">
    <parent link="left_shoulder_pitch_link"/>
    <child link="left_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.174533" upper="2.879793" effort="10" velocity="2"/>
  </joint>
  <joint name="left_shoulder_yaw" type="revolute">
    <parent link="left_shoulder_roll_link"/>
    <child link="left_shoulder_yaw_link"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.443461" upper="2.443461" effort="10" velocity="2"/>
  </joint>
  <joint name="left_elbow" type="revolute">
    <parent link="left_shoulder_yaw_link"/>
    <child link="left_elbow_link"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.268928" upper="0.0" effort="10" velocity="2"/>
  </joint>
  <joint name="left_wrist_yaw" type="revolute">
    <parent link="left_elbow_link"/>
    <child link="left_wrist_yaw_link"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.443461" upper="2.443461" effort="10" velocity="2"/>
  </joint>
  <joint name="left_wrist_pitch" type="revolute">
    <parent link="left_wrist_yaw_link"/>
    <child link="left_wrist_pitch_link"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.396263" upper="1.396263" effort="10" velocity="2"/>
  </joint>
  <joint name="left_wrist_roll" type="revolute">
    <parent link="left_wrist_pitch_link"/>
    <child link="left_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.396263" upper="1.396263" effort="10" velocity="2"/>
  </joint>
  <joint name="left_hand_joint" type="fixed">
    <parent link="left_wrist_roll_link"/>
    <child link="left_hand"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="right_shoulder_pitch_link"/>
    <origin xyz="0 -0.23 0.43" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="0.785398" effort="10" velocity="2"/>
  </joint>
  <joint name="right_shoulder_roll" type="revolute">
    <parent link="right_shoulder_pitch_link"/>
    <child link="right_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.879793" upper="0.174533" effort="10" velocity="2"/>
  </joint>
  <joint name="right_shoulder_yaw" type="revolute">
    <parent link="right_shoulder_roll_link"/>
    <child link="right_shoulder_yaw_link"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.443461" upper="2.443461" effort="10" velocity="2"/>
  </joint>
  <joint name="right_elbow" type="revolute">
    <parent link="right_shoulder_yaw_link"/>
    <child link="right_elbow_link"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.268928" upper="0.0" effort="10" velocity="2"/>
  </joint>
  <joint name="right_wrist_yaw" type="revolute">
    <parent link="right_elbow_link"/>
    <child link="right_wrist_yaw_link"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.443461" upper="2.443461" effort="10" velocity="2"/>
  </joint>
  <joint name="right_wrist_pitch" type="revolute">
    <parent link="right_wrist_yaw_link"/>
    <child link="right_wrist_pitch_link"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.396263" upper="1.396263" effort="10" velocity="2"/>
  </joint>
  <joint name="right_wrist_roll" type="revolute">
    <parent link="right_wrist_pitch_link"/>
    <child link="right_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.396263" upper="1.396263" effort="10" velocity="2"/>
  </joint>
  <joint name="right_hand_joint" type="fixed">
    <parent link="right_wrist_roll_link"/>
    <child link="right_hand"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
  </joint>
</robot>
