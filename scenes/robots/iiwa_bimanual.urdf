<?xml version="1.0"?>
<!--
  Bimanual KUKA LBR iiwa 7 R800 platform for pregrasp-bench: a pedestal torso carrying two iiwa 7 R800
  arms side by side, base faces at z = 0.80 m, each with a simple parallel-jaw gripper (boxes).

  Sources
  * Kinematics: KUKA "LBR iiwa 7 R800, LBR iiwa 14 R820 Specification", working envelope of the
    iiwa 7 R800 (base to A2 340 mm, A2 to A4 400 mm, A4 to A6 400 mm, A6 to flange 126 mm), written
    as standard DH with a_i = 0, d = [0.34, 0, 0.40, 0, 0.40, 0, 0.126] m,
    alpha = [-pi/2, pi/2, pi/2, -pi/2, -pi/2, pi/2, 0], theta offsets 0.
  * Joint ranges and speeds: same specification, "Axis data, LBR iiwa 7 R800": A1 +-170, A2 +-120,
    A3 +-170, A4 +-120, A5 +-170, A6 +-120, A7 +-175 deg; 98, 98, 100, 130, 140, 180, 180 deg/s.
  * Joint torques (effort): 176, 176, 110, 110, 110, 40, 40 N m, the iiwa 7 R800 maximum joint
    torques as used in published iiwa descriptions (see README.md).
  * Link masses and centres of mass: Explicit-robotics documentation of the LBR iiwa 7
    (explicit-robotics.github.io, "Kuka LBR iiwa7"); weight of the arm 23.9 kg from the data sheet.
  * Collision primitives: cylinders sized to the iiwa link envelopes (housing diameter about 0.13 m).

  Frame convention (standard DH, T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)):
  <p>iiwa_base_link = DH frame 0; the frame of link <p>iiwa<i> is DH frame i-1 rotated about its z
  by q_i; joint <p>j<i> (i >= 2) has origin Tz(d_{i-1}) Tx(a_{i-1}) Rx(alpha_{i-1});
  <p>iiwa_flange = DH frame 7. SI units, radians. Root: iiwa_base on the floor, x forward, z up.
-->
<robot name="iiwa_bimanual">
  <material name="grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <material name="dark"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="orange"><color rgba="0.95 0.45 0.1 1"/></material>
  <!-- root: pedestal (nominal mass, not actuated) -->
  <link name="iiwa_base">
    <inertial>
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <mass value="120"/>
      <inertia ixx="11.3" ixy="0" ixz="0" iyy="8.9" iyz="0" izz="7.4"/>
    </inertial>
    <!-- pedestal torso 0.5 x 0.7 x 0.8 m; front face at x = 0.25, top at z = 0.80 -->
    <visual>
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <geometry><box size="0.5 0.7 0.8"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <geometry><box size="0.5 0.7 0.8"/></geometry>
    </collision>
  </link>

  <!-- ================= right_arm: KUKA LBR iiwa 7 R800 ================= -->
  <!-- right_iiwa_base_link = DH frame 0 of this arm: centre of the base mounting face, J1 axis vertical -->
  <joint name="right_iiwa_mount" type="fixed">
    <parent link="iiwa_base"/>
    <child link="right_iiwa_base_link"/>
    <origin xyz="0.15 -0.22 0.8" rpy="0 0 0"/>
  </joint>
  <!-- link 0: mass 4.4652 kg = 23.9 kg (data-sheet arm weight) minus the seven link masses; COM estimated -->
  <link name="right_iiwa_base_link">
    <inertial>
      <origin xyz="-0.013 0 0.07" rpy="0 0 0"/>
      <mass value="4.4652"/>
      <inertia ixx="0.01729567313" ixy="0" ixz="0" iyy="0.01729567313" iyz="0" izz="0.016130535"/>
    </inertial>
    <!-- link 0 (base), 0.1575 m tall -->
    <visual>
      <origin xyz="0 0 0.07875" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.1575"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.07875" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.1575"/></geometry>
    </collision>
  </link>
  <!-- origin identity: link 1 frame = DH frame 0 rotated by q1; +-170 deg, 98 deg/s, 176 N m -->
  <joint name="right_j1" type="revolute">
    <parent link="right_iiwa_base_link"/>
    <child link="right_iiwa1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" effort="176" velocity="1.7104"/>
  </joint>
  <!-- link 1: 2.7426 kg, COM (0, -0.0187, 0.2541) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.07 h 0.2 along z (approximation) -->
  <link name="right_iiwa1">
    <inertial>
      <origin xyz="0 -0.0187 0.2541" rpy="0 0 0"/>
      <mass value="2.7426"/>
      <inertia ixx="0.012501685" ixy="0" ixz="0" iyy="0.012501685" iyz="0" izz="0.00671937"/>
    </inertial>
    <!-- link 1 housing, 0.16 m to 0.30 m above the base flange (J2 axis at z = d1 = 0.34) -->
    <visual>
      <origin xyz="0 0 0.23" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.23" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d1) Tx(a1) Rx(alpha1) = DH frame 1 in link 1; link 2 frame = DH frame 1 rotated by q2; +-120 deg, 98 deg/s, 176 N m -->
  <joint name="right_j2" type="revolute">
    <parent link="right_iiwa1"/>
    <child link="right_iiwa2"/>
    <origin xyz="0 0 0.34" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="176" velocity="1.7104"/>
  </joint>
  <!-- link 2: 4.9464 kg, COM (-0.0002, 0.014, 0.4225) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.07 h 0.2 along y (approximation) -->
  <link name="right_iiwa2">
    <inertial>
      <origin xyz="-0.0002 -0.0825 0.014" rpy="0 0 0"/>
      <mass value="4.9464"/>
      <inertia ixx="0.02254734" ixy="0" ixz="0" iyy="0.01211868" iyz="0" izz="0.02254734"/>
    </inertial>
    <!-- shoulder housing coaxial with J2 (this link's z) -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
    </collision>
    <!-- link 2 towards J3 (-y of this frame), 0.05 m to 0.18 m -->
    <visual>
      <origin xyz="0 -0.115 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 -0.115 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d2) Tx(a2) Rx(alpha2) = DH frame 2 in link 2; link 3 frame = DH frame 2 rotated by q3; +-170 deg, 100 deg/s, 110 N m -->
  <joint name="right_j3" type="revolute">
    <parent link="right_iiwa2"/>
    <child link="right_iiwa3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" effort="110" velocity="1.7453"/>
  </joint>
  <!-- link 3: 2.5451 kg, COM (-0.0002, 0.0195, 0.6509) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.065 h 0.25 along z (approximation) -->
  <link name="right_iiwa3">
    <inertial>
      <origin xyz="-0.0002 0.0195 0.3109" rpy="0 0 0"/>
      <mass value="2.5451"/>
      <inertia ixx="0.01594399104" ixy="0" ixz="0" iyy="0.01594399104" iyz="0" izz="0.00537652375"/>
    </inertial>
    <!-- upper arm, along J3, 0.20 m to 0.33 m (J4 axis at z = d3 = 0.40) -->
    <visual>
      <origin xyz="0 0 0.265" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.265" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d3) Tx(a3) Rx(alpha3) = DH frame 3 in link 3; link 4 frame = DH frame 3 rotated by q4; +-120 deg, 130 deg/s, 110 N m -->
  <joint name="right_j4" type="revolute">
    <parent link="right_iiwa3"/>
    <child link="right_iiwa4"/>
    <origin xyz="0 0 0.4" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="110" velocity="2.2689"/>
  </joint>
  <!-- link 4: 4.6376 kg, COM (-0.0002, -0.0091, 0.826) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.065 h 0.2 along y (approximation) -->
  <link name="right_iiwa4">
    <inertial>
      <origin xyz="-0.0002 0.086 0.0091" rpy="0 0 0"/>
      <mass value="4.6376"/>
      <inertia ixx="0.02035713167" ixy="0" ixz="0" iyy="0.00979693" iyz="0" izz="0.02035713167"/>
    </inertial>
    <!-- elbow housing coaxial with J4 (this link's z) -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
    <!-- link 4 towards J5 (+y of this frame), 0.05 m to 0.18 m -->
    <visual>
      <origin xyz="0 0.115 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.115 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d4) Tx(a4) Rx(alpha4) = DH frame 4 in link 4; link 5 frame = DH frame 4 rotated by q5; +-170 deg, 140 deg/s, 110 N m -->
  <joint name="right_j5" type="revolute">
    <parent link="right_iiwa4"/>
    <child link="right_iiwa5"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" effort="110" velocity="2.4435"/>
  </joint>
  <!-- link 5: 1.714 kg, COM (0.0, -0.0135, 1.0185) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.06 h 0.25 along z (approximation) -->
  <link name="right_iiwa5">
    <inertial>
      <origin xyz="0 -0.0135 0.2785" rpy="0 0 0"/>
      <mass value="1.714"/>
      <inertia ixx="0.01046968333" ixy="0" ixz="0" iyy="0.01046968333" iyz="0" izz="0.0030852"/>
    </inertial>
    <!-- forearm, along J5, 0.20 m to 0.31 m (J6 axis at z = d5 = 0.40) -->
    <visual>
      <origin xyz="0 0 0.255" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.255" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d5) Tx(a5) Rx(alpha5) = DH frame 5 in link 5; link 6 frame = DH frame 5 rotated by q6; +-120 deg, 180 deg/s, 40 N m -->
  <joint name="right_j6" type="revolute">
    <parent link="right_iiwa5"/>
    <child link="right_iiwa6"/>
    <origin xyz="0 0 0.4" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="40" velocity="3.1416"/>
  </joint>
  <!-- link 6: 2.4272 kg, COM (-0.0003, -0.0196, 1.1571) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.06 h 0.14 along z (approximation) -->
  <link name="right_iiwa6">
    <inertial>
      <origin xyz="-0.0003 -0.0171 -0.0196" rpy="0 0 0"/>
      <mass value="2.4272"/>
      <inertia ixx="0.006148906667" ixy="0" ixz="0" iyy="0.006148906667" iyz="0" izz="0.00436896"/>
    </inertial>
    <!-- wrist housing coaxial with J6 (this link's z) -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d6) Tx(a6) Rx(alpha6) = DH frame 6 in link 6; link 7 frame = DH frame 6 rotated by q7; +-175 deg, 180 deg/s, 40 N m -->
  <joint name="right_j7" type="revolute">
    <parent link="right_iiwa6"/>
    <child link="right_iiwa7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.054326191" upper="3.054326191" effort="40" velocity="3.1416"/>
  </joint>
  <!-- link 7: 0.4219 kg, COM (0.0, 0.0001, 1.2306) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.045 h 0.06 along z (approximation) -->
  <link name="right_iiwa7">
    <inertial>
      <origin xyz="0 0.0001 0.0906" rpy="0 0 0"/>
      <mass value="0.4219"/>
      <inertia ixx="0.000340156875" ixy="0" ixz="0" iyy="0.000340156875" iyz="0" izz="0.00042717375"/>
    </inertial>
    <!-- output link, 0.07 m to 0.123 m along J7 (flange face at d7 = 0.126) -->
    <visual>
      <origin xyz="0 0 0.0965" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.053"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0965" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.053"/></geometry>
    </collision>
  </link>
  <!-- Tz(d7) = Tz(0.126): the flange frame IS DH frame 7 (media-flange face) -->
  <joint name="right_iiwa_flange_joint" type="fixed">
    <parent link="right_iiwa7"/>
    <child link="right_iiwa_flange"/>
    <origin xyz="0 0 0.126" rpy="0 0 0"/>
  </joint>
  <!-- DH frame 7, no geometry (negligible inertial) -->
  <link name="right_iiwa_flange">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <!-- simple parallel-jaw gripper (boxes), jaws fixed 0.04 m apart -->
  <!-- hand frame = flange frame (z out of the palm) -->
  <joint name="right_hand_mount" type="fixed">
    <parent link="right_iiwa_flange"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- gripper body; 0.7 kg + 2 x 0.1 kg jaws = 0.9 kg -->
  <link name="right_hand">
    <inertial>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.0003558333333" ixy="0" ixz="0" iyy="0.0006183333333" iyz="0" izz="0.0006825"/>
    </inertial>
    <!-- palm box, 0.003 m to 0.053 m from the flange -->
    <visual>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <geometry><box size="0.09 0.06 0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <geometry><box size="0.09 0.06 0.05"/></geometry>
    </collision>
  </link>
  <!-- jaw1: pad face at x = +0.02 -->
  <joint name="right_jaw1_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_jaw1"/>
    <origin xyz="0.0275 0 0.053" rpy="0 0 0"/>
  </joint>
  <link name="right_jaw1">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.083333333e-05" ixy="0" ixz="0" iyy="5.520833333e-05" iyz="0" izz="9.375e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.08"/></geometry>
    </collision>
  </link>
  <!-- jaw2: pad face at x = -0.02 -->
  <joint name="right_jaw2_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_jaw2"/>
    <origin xyz="-0.0275 0 0.053" rpy="0 0 0"/>
  </joint>
  <link name="right_jaw2">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.083333333e-05" ixy="0" ixz="0" iyy="5.520833333e-05" iyz="0" izz="9.375e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.08"/></geometry>
    </collision>
  </link>
  <!-- tool frame: centre between the jaw pads (x = +-0.02, 0.053..0.133 m), z = approach, x = closing direction -->
  <joint name="right_hand_grasp_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_hand_grasp"/>
    <origin xyz="0 0 0.093" rpy="0 0 0"/>
  </joint>
  <!-- tool frame, no geometry (negligible inertial) -->
  <link name="right_hand_grasp">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>

  <!-- ================= left_arm: KUKA LBR iiwa 7 R800 ================= -->
  <!-- left_iiwa_base_link = DH frame 0 of this arm: centre of the base mounting face, J1 axis vertical -->
  <joint name="left_iiwa_mount" type="fixed">
    <parent link="iiwa_base"/>
    <child link="left_iiwa_base_link"/>
    <origin xyz="0.15 0.22 0.8" rpy="0 0 0"/>
  </joint>
  <!-- link 0: mass 4.4652 kg = 23.9 kg (data-sheet arm weight) minus the seven link masses; COM estimated -->
  <link name="left_iiwa_base_link">
    <inertial>
      <origin xyz="-0.013 0 0.07" rpy="0 0 0"/>
      <mass value="4.4652"/>
      <inertia ixx="0.01729567313" ixy="0" ixz="0" iyy="0.01729567313" iyz="0" izz="0.016130535"/>
    </inertial>
    <!-- link 0 (base), 0.1575 m tall -->
    <visual>
      <origin xyz="0 0 0.07875" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.1575"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.07875" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.1575"/></geometry>
    </collision>
  </link>
  <!-- origin identity: link 1 frame = DH frame 0 rotated by q1; +-170 deg, 98 deg/s, 176 N m -->
  <joint name="left_j1" type="revolute">
    <parent link="left_iiwa_base_link"/>
    <child link="left_iiwa1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" effort="176" velocity="1.7104"/>
  </joint>
  <!-- link 1: 2.7426 kg, COM (0, -0.0187, 0.2541) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.07 h 0.2 along z (approximation) -->
  <link name="left_iiwa1">
    <inertial>
      <origin xyz="0 -0.0187 0.2541" rpy="0 0 0"/>
      <mass value="2.7426"/>
      <inertia ixx="0.012501685" ixy="0" ixz="0" iyy="0.012501685" iyz="0" izz="0.00671937"/>
    </inertial>
    <!-- link 1 housing, 0.16 m to 0.30 m above the base flange (J2 axis at z = d1 = 0.34) -->
    <visual>
      <origin xyz="0 0 0.23" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.23" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d1) Tx(a1) Rx(alpha1) = DH frame 1 in link 1; link 2 frame = DH frame 1 rotated by q2; +-120 deg, 98 deg/s, 176 N m -->
  <joint name="left_j2" type="revolute">
    <parent link="left_iiwa1"/>
    <child link="left_iiwa2"/>
    <origin xyz="0 0 0.34" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="176" velocity="1.7104"/>
  </joint>
  <!-- link 2: 4.9464 kg, COM (-0.0002, 0.014, 0.4225) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.07 h 0.2 along y (approximation) -->
  <link name="left_iiwa2">
    <inertial>
      <origin xyz="-0.0002 -0.0825 0.014" rpy="0 0 0"/>
      <mass value="4.9464"/>
      <inertia ixx="0.02254734" ixy="0" ixz="0" iyy="0.01211868" iyz="0" izz="0.02254734"/>
    </inertial>
    <!-- shoulder housing coaxial with J2 (this link's z) -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.14"/></geometry>
    </collision>
    <!-- link 2 towards J3 (-y of this frame), 0.05 m to 0.18 m -->
    <visual>
      <origin xyz="0 -0.115 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 -0.115 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d2) Tx(a2) Rx(alpha2) = DH frame 2 in link 2; link 3 frame = DH frame 2 rotated by q3; +-170 deg, 100 deg/s, 110 N m -->
  <joint name="left_j3" type="revolute">
    <parent link="left_iiwa2"/>
    <child link="left_iiwa3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" effort="110" velocity="1.7453"/>
  </joint>
  <!-- link 3: 2.5451 kg, COM (-0.0002, 0.0195, 0.6509) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.065 h 0.25 along z (approximation) -->
  <link name="left_iiwa3">
    <inertial>
      <origin xyz="-0.0002 0.0195 0.3109" rpy="0 0 0"/>
      <mass value="2.5451"/>
      <inertia ixx="0.01594399104" ixy="0" ixz="0" iyy="0.01594399104" iyz="0" izz="0.00537652375"/>
    </inertial>
    <!-- upper arm, along J3, 0.20 m to 0.33 m (J4 axis at z = d3 = 0.40) -->
    <visual>
      <origin xyz="0 0 0.265" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.265" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d3) Tx(a3) Rx(alpha3) = DH frame 3 in link 3; link 4 frame = DH frame 3 rotated by q4; +-120 deg, 130 deg/s, 110 N m -->
  <joint name="left_j4" type="revolute">
    <parent link="left_iiwa3"/>
    <child link="left_iiwa4"/>
    <origin xyz="0 0 0.4" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="110" velocity="2.2689"/>
  </joint>
  <!-- link 4: 4.6376 kg, COM (-0.0002, -0.0091, 0.826) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.065 h 0.2 along y (approximation) -->
  <link name="left_iiwa4">
    <inertial>
      <origin xyz="-0.0002 0.086 0.0091" rpy="0 0 0"/>
      <mass value="4.6376"/>
      <inertia ixx="0.02035713167" ixy="0" ixz="0" iyy="0.00979693" iyz="0" izz="0.02035713167"/>
    </inertial>
    <!-- elbow housing coaxial with J4 (this link's z) -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
    <!-- link 4 towards J5 (+y of this frame), 0.05 m to 0.18 m -->
    <visual>
      <origin xyz="0 0.115 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.115 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d4) Tx(a4) Rx(alpha4) = DH frame 4 in link 4; link 5 frame = DH frame 4 rotated by q5; +-170 deg, 140 deg/s, 110 N m -->
  <joint name="left_j5" type="revolute">
    <parent link="left_iiwa4"/>
    <child link="left_iiwa5"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" effort="110" velocity="2.4435"/>
  </joint>
  <!-- link 5: 1.714 kg, COM (0.0, -0.0135, 1.0185) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.06 h 0.25 along z (approximation) -->
  <link name="left_iiwa5">
    <inertial>
      <origin xyz="0 -0.0135 0.2785" rpy="0 0 0"/>
      <mass value="1.714"/>
      <inertia ixx="0.01046968333" ixy="0" ixz="0" iyy="0.01046968333" iyz="0" izz="0.0030852"/>
    </inertial>
    <!-- forearm, along J5, 0.20 m to 0.31 m (J6 axis at z = d5 = 0.40) -->
    <visual>
      <origin xyz="0 0 0.255" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.255" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.11"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d5) Tx(a5) Rx(alpha5) = DH frame 5 in link 5; link 6 frame = DH frame 5 rotated by q6; +-120 deg, 180 deg/s, 40 N m -->
  <joint name="left_j6" type="revolute">
    <parent link="left_iiwa5"/>
    <child link="left_iiwa6"/>
    <origin xyz="0 0 0.4" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="40" velocity="3.1416"/>
  </joint>
  <!-- link 6: 2.4272 kg, COM (-0.0003, -0.0196, 1.1571) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.06 h 0.14 along z (approximation) -->
  <link name="left_iiwa6">
    <inertial>
      <origin xyz="-0.0003 -0.0171 -0.0196" rpy="0 0 0"/>
      <mass value="2.4272"/>
      <inertia ixx="0.006148906667" ixy="0" ixz="0" iyy="0.006148906667" iyz="0" izz="0.00436896"/>
    </inertial>
    <!-- wrist housing coaxial with J6 (this link's z) -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d6) Tx(a6) Rx(alpha6) = DH frame 6 in link 6; link 7 frame = DH frame 6 rotated by q7; +-175 deg, 180 deg/s, 40 N m -->
  <joint name="left_j7" type="revolute">
    <parent link="left_iiwa6"/>
    <child link="left_iiwa7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.054326191" upper="3.054326191" effort="40" velocity="3.1416"/>
  </joint>
  <!-- link 7: 0.4219 kg, COM (0.0, 0.0001, 1.2306) m in the base frame at q = 0, re-expressed here; inertia of a solid cylinder r 0.045 h 0.06 along z (approximation) -->
  <link name="left_iiwa7">
    <inertial>
      <origin xyz="0 0.0001 0.0906" rpy="0 0 0"/>
      <mass value="0.4219"/>
      <inertia ixx="0.000340156875" ixy="0" ixz="0" iyy="0.000340156875" iyz="0" izz="0.00042717375"/>
    </inertial>
    <!-- output link, 0.07 m to 0.123 m along J7 (flange face at d7 = 0.126) -->
    <visual>
      <origin xyz="0 0 0.0965" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.053"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0965" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.053"/></geometry>
    </collision>
  </link>
  <!-- Tz(d7) = Tz(0.126): the flange frame IS DH frame 7 (media-flange face) -->
  <joint name="left_iiwa_flange_joint" type="fixed">
    <parent link="left_iiwa7"/>
    <child link="left_iiwa_flange"/>
    <origin xyz="0 0 0.126" rpy="0 0 0"/>
  </joint>
  <!-- DH frame 7, no geometry (negligible inertial) -->
  <link name="left_iiwa_flange">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <!-- simple parallel-jaw gripper (boxes), jaws fixed 0.04 m apart -->
  <!-- hand frame = flange frame (z out of the palm) -->
  <joint name="left_hand_mount" type="fixed">
    <parent link="left_iiwa_flange"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- gripper body; 0.7 kg + 2 x 0.1 kg jaws = 0.9 kg -->
  <link name="left_hand">
    <inertial>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.0003558333333" ixy="0" ixz="0" iyy="0.0006183333333" iyz="0" izz="0.0006825"/>
    </inertial>
    <!-- palm box, 0.003 m to 0.053 m from the flange -->
    <visual>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <geometry><box size="0.09 0.06 0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <geometry><box size="0.09 0.06 0.05"/></geometry>
    </collision>
  </link>
  <!-- jaw1: pad face at x = +0.02 -->
  <joint name="left_jaw1_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_jaw1"/>
    <origin xyz="0.0275 0 0.053" rpy="0 0 0"/>
  </joint>
  <link name="left_jaw1">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.083333333e-05" ixy="0" ixz="0" iyy="5.520833333e-05" iyz="0" izz="9.375e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.08"/></geometry>
    </collision>
  </link>
  <!-- jaw2: pad face at x = -0.02 -->
  <joint name="left_jaw2_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_jaw2"/>
    <origin xyz="-0.0275 0 0.053" rpy="0 0 0"/>
  </joint>
  <link name="left_jaw2">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6.083333333e-05" ixy="0" ixz="0" iyy="5.520833333e-05" iyz="0" izz="9.375e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.08"/></geometry>
    </collision>
  </link>
  <!-- tool frame: centre between the jaw pads (x = +-0.02, 0.053..0.133 m), z = approach, x = closing direction -->
  <joint name="left_hand_grasp_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_hand_grasp"/>
    <origin xyz="0 0 0.093" rpy="0 0 0"/>
  </joint>
  <!-- tool frame, no geometry (negligible inertial) -->
  <link name="left_hand_grasp">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
</robot>
