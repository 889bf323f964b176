<?xml version="1.0"?>
<!-- A five-finger hand, kinematics only. Written for iksolver from the Shadow Dexterous Hand's published dimensions (forearm to palm 0.034 m; palm 0.095 m; phalanges 0.045 / 0.025 / 0.026 m; thumb 0.038 / 0.032 / 0.0275 m) and joint ranges; the J1/J2 coupling is left out, each joint free. Z is along the fingers, X across the palm. Tips: ff_tip, mf_tip, rf_tip, lf_tip, th_tip. -->
<robot name="five_finger_hand">
  <link name="forearm"/>
  <link name="wrist"/>
  <link name="palm"/>
  <link name="ffknuckle"/>
  <link name="ffproximal"/>
  <link name="ffmiddle"/>
  <link name="ffdistal"/>
  <link name="ff_tip"/>
  <link name="mfknuckle"/>
  <link name="mfproximal"/>
  <link name="mfmiddle"/>
  <link name="mfdistal"/>
  <link name="mf_tip"/>
  <link name="rfknuckle"/>
  <link name="rfproximal"/>
  <link name="rfmiddle"/>
  <link name="rfdistal"/>
  <link name="rf_tip"/>
  <link name="lfknuckle"/>
  <link name="lfproximal"/>
  <link name="lfmiddle"/>
  <link name="lfdistal"/>
  <link name="lf_tip"/>
  <link name="thbase"/>
  <link name="thproximal"/>
  <link name="thhub"/>
  <link name="thmiddle"/>
  <link name="thdistal"/>
  <link name="th_tip"/>
  <joint name="WRJ2" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0 -0.01 0.21301" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.174533" effort="10" velocity="2"/>
  </joint>
  <joint name="WRJ1" type="revolute">
    <parent link="wrist"/>
    <child link="palm"/>
    <origin xyz="0 0 0.034" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.698132" upper="0.488692" effort="10" velocity="2"/>
  </joint>
  <joint name="FFJ4" type="revolute">
    <parent link="palm"/>
    <child link="ffknuckle"/>
    <origin xyz="0.033 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="10" velocity="2"/>
  </joint>
  <joint name="FFJ3" type="revolute">
    <parent link="ffknuckle"/>
    <child link="ffproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="FFJ2" type="revolute">
    <parent link="ffproximal"/>
    <child link="ffmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="FFJ1" type="revolute">
    <parent link="ffmiddle"/>
    <child link="ffdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="ff_tip_joint" type="fixed">
    <parent link="ffdistal"/>
    <child link="ff_tip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <joint name="MFJ4" type="revolute">
    <parent link="palm"/>
    <child link="mfknuckle"/>
    <origin xyz="0.011 0 0.099" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="10" velocity="2"/>
  </joint>
  <joint name="MFJ3" type="revolute">
    <parent link="mfknuckle"/>
    <child link="mfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="MFJ2" type="revolute">
    <parent link="mfproximal"/>
    <child link="mfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="MFJ1" type="revolute">
    <parent link="mfmiddle"/>
    <child link="mfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="mf_tip_joint" type="fixed">
    <parent link="mfdistal"/>
    <child link="mf_tip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <joint name="RFJ4" type="revolute">
    <parent link="palm"/>
    <child link="rfknuckle"/>
    <origin xyz="-0.011 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="10" velocity="2"/>
  </joint>
  <joint name="RFJ3" type="revolute">
    <parent link="rfknuckle"/>
    <child link="rfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="RFJ2" type="revolute">
    <parent link="rfproximal"/>
    <child link="rfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="RFJ1" type="revolute">
    <parent link="rfmiddle"/>
    <child link="rfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="rf_tip_joint" type="fixed">
    <parent link="rfdistal"/>
    <child link="rf_tip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <joint name="LFJ4" type="revolute">
    <parent link="palm"/>
    <child link="lfknuckle"/>
    <origin xyz="-0.033 0 0.08651" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="10" velocity="2"/>
  </joint>
  <joint name="LFJ3" type="revolute">
    <parent link="lfknuckle"/>
    <child link="lfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="LFJ2" type="revolute">
    <parent link="lfproximal"/>
    <child link="lfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="LFJ1" type="revolute">
    <parent link="lfmiddle"/>
    <child link="lfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="lf_tip_joint" type="fixed">
    <parent link="lfdistal"/>
    <child link="lf_tip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <joint name="THJ5" type="revolute">
    <parent link="palm"/>
    <child link="thbase"/>
    <origin xyz="0.034 -0.0085 0.029" rpy="0 0.7853981634 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.047198" upper="1.047198" effort="10" velocity="2"/>
  </joint>
  <joint name="THJ4" type="revolute">
    <parent link="thbase"/>
    <child link="thproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.22173" effort="10" velocity="2"/>
  </joint>
  <joint name="THJ3" type="revolute">
    <parent link="thproximal"/>
    <child link="thhub"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.20944" upper="0.20944" effort="10" velocity="2"/>
  </joint>
  <joint name="THJ2" type="revolute">
    <parent link="thhub"/>
    <child link="thmiddle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.523599" upper="0.523599" effort="10" velocity="2"/>
  </joint>
  <joint name="THJ1" type="revolute">
    <parent link="thmiddle"/>
    <child link="thdistal"/>
    <origin xyz="0 0 0.032" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.570796" effort="10" velocity="2"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="thdistal"/>
    <child link="th_tip"/>
    <origin xyz="0 0 0.0275" rpy="0 0 0"/>
  </joint>
</robot>
