<?xml version="1.0"?>
<!-- The leg of Fan, Pei and Tang (Table 1) as a URDF: the same leg as data/paper_leg.yaml.
     Table 1 gives link lengths and masses only; every link is a uniform slender rod
     (centre at mid-length, m l^2/12 about the two axes across the rod), as docs/theory.md
     section 1 states. Joints: hip roll about x, hip pitch and knee about y; the paper states
     no joint or torque limits, so the joints are continuous. The body link has no inertial:
     the paper gives no body mass, so a design states it (vic design, body-mass option). -->
<robot name="paper_leg">
  <link name="body"/>
  <link name="hip">
    <inertial>
      <origin xyz="0 -0.075 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00018749999999999998" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.00018749999999999998"/>
    </inertial>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.175" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0030624999999999997" ixy="0" ixz="0" iyy="0.0030624999999999997" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="calf">
    <inertial>
      <origin xyz="0 0 -0.191" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.004864133333333334" ixy="0" ixz="0" iyy="0.004864133333333334" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="foot"/>
  <joint name="hip_roll" type="continuous">
    <parent link="body"/>
    <child link="hip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="hip_pitch" type="continuous">
    <parent link="hip"/>
    <child link="thigh"/>
    <origin xyz="0 -0.15 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="knee" type="continuous">
    <parent link="thigh"/>
    <child link="calf"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="foot_fixed" type="fixed">
    <parent link="calf"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.382" rpy="0 0 0"/>
  </joint>
</robot>
