<?xml version="1.0"?>
<!--
  HERB-like bimanual platform for pregrasp-bench: a box base and torso post carrying two 7-DOF
  Barrett WAM arms, each with a Barrett-hand-like end effector held in a fixed pinch pre-shape.

  Sources
  * Kinematics: Barrett WAM standard DH parameters (a, alpha, d; theta offsets 0), Barrett WAM
    Arm User's Manual D1001 AH.00 (2008), "Forward Kinematics for the 7-DOF WAM" and Table 6
    "Joint Limits" (j1 +-2.6, j2 +-2.0, j3 +-2.8, j4 [-0.9, 3.1], j5 [-4.76, 1.24], j6 +-1.6,
    j7 +-3.0 rad).
  * Masses, centres of mass and inertia tensors of links 0-7: Barrett Technology,
    "WAM Inertial Specifications" AC-02 (WAM_InertialSpecifications_AC-02.pdf). AC-02 gives them
    in DH frame i (the distal frame of link i); here they are re-expressed in the URDF link frame.
  * Effort and velocity limits: derived from Barrett's motor table ("WAM Specifications: Motors,
    Materials, Power": max. continuous motor torque 1.490 / 0.356 / 0.091 N m and no-load speed
    100.2 / 192.3 / 569.0 rad/s for motors 1-4 / 5-6 / 7) and the AC-02 drive ratios
    (42.00, 28.25, 28.25, 18.00, 9.48, 9.48, 14.93): effort = continuous torque x ratio,
    velocity = no-load speed / ratio. See README.md.
  * Collision primitives: cylinders and boxes sized to the real link envelopes
    (upper arm radius 0.06, forearm 0.05, shoulder about 0.09; compare the 16-sphere model of the
    WAM used with CHOMP on HERB: r 0.15 shoulder, 0.06 links, 0.04 fingers).

  Frame convention (standard DH, T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)):
  <p>wam_base = DH frame 0; the frame of link <p>wam<i> is DH frame i-1 rotated about its z by q_i;
  joint <p>j<i> (i >= 2) has origin Tz(d_{i-1}) Tx(a_{i-1}) Rx(alpha_{i-1}); <p>wam_flange = DH frame 7.
  SI units, radians. Root: herb_base on the floor, x forward, z up.
-->
<robot name="herb">
  <material name="grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <material name="dark"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="orange"><color rgba="0.95 0.45 0.1 1"/></material>
  <!-- root: mobile base and torso (nominal mass; the base is not actuated) -->
  <link name="herb_base">
    <inertial>
      <origin xyz="0 0 0.425" rpy="0 0 0"/>
      <mass value="80"/>
      <inertia ixx="7.216666667" ixy="0" ixz="0" iyy="7.216666667" iyz="0" izz="4.8"/>
    </inertial>
    <!-- mobile base, 0.6 x 0.6 x 0.5 m on the floor -->
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.6 0.6 0.5"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.6 0.6 0.5"/></geometry>
    </collision>
    <!-- torso block carrying the arm mounts, behind the arms' workspace: x in [-0.3, 0.05],
         z in [0.5, 0.85]; the space below the shoulders in front of it stays free, so the
         hands can work at table height close to the robot -->
    <visual>
      <origin xyz="-0.125 0 0.675" rpy="0 0 0"/>
      <geometry><box size="0.35 0.6 0.35"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.125 0 0.675" rpy="0 0 0"/>
      <geometry><box size="0.35 0.6 0.35"/></geometry>
    </collision>
    <!-- torso post / sensor mast behind the shoulders, up to 1.5 m -->
    <visual>
      <origin xyz="-0.22 0 1.175" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.65"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.22 0 1.175" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.65"/></geometry>
    </collision>
  </link>

  <!-- ================= right_arm: Barrett WAM 7-DOF ================= -->
  <!-- right_wam_base = DH frame 0 of this arm (shoulder centre, intersection of the J1 and J2 axes); J1 axis vertical -->
  <joint name="right_wam_mount" type="fixed">
    <parent link="herb_base"/>
    <child link="right_wam_base"/>
    <origin xyz="0.15 -0.22 1.08" rpy="0 0 0"/>
  </joint>
  <!-- WAM link 0 (base). Mass 9.97 kg from Barrett AC-02; COM placed at the housing centre (approximation) -->
  <link name="right_wam_base">
    <inertial>
      <origin xyz="-0.04 0 -0.273" rpy="0 0 0"/>
      <mass value="9.97059584"/>
      <inertia ixx="0.06556996178" ixy="0" ixz="0" iyy="0.07387879164" iyz="0" izz="0.1040265499"/>
    </inertial>
    <!-- WAM base housing (J1 motor), 0.200 m to 0.346 m below the shoulder centre -->
    <visual>
      <origin xyz="-0.04 0 -0.273" rpy="0 0 0"/>
      <geometry><box size="0.26 0.24 0.146"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.04 0 -0.273" rpy="0 0 0"/>
      <geometry><box size="0.26 0.24 0.146"/></geometry>
    </collision>
  </link>
  <!-- origin identity: link 1 frame = DH frame 0 rotated by q1 -->
  <joint name="right_j1" type="revolute">
    <parent link="right_wam_base"/>
    <child link="right_wam1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="62.58" velocity="2.39"/>
  </joint>
  <!-- WAM link 1: mass 10.7677 kg, COM (-0.00443, 0.12189, -0.00066) in DH frame 1 (AC-02), re-expressed in this link frame -->
  <link name="right_wam1">
    <inertial>
      <origin xyz="-0.004434219998 -0.0006648900135 -0.12189039" rpy="0 0 0"/>
      <mass value="10.76768767"/>
      <inertia ixx="0.1348803304" ixy="0.0001248460354" ixz="-0.002130410362" iyy="0.09046329998" iyz="0.0006855502817" izz="0.1132836903"/>
    </inertial>
    <!-- shoulder turret (rotates with J1), 0.06 m to 0.18 m below the shoulder centre -->
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.12"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.12"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d1) Tx(a1) Rx(alpha1) = DH frame 1 in link 1; link 2 frame = DH frame 1 rotated by q2 -->
  <joint name="right_j2" type="revolute">
    <parent link="right_wam1"/>
    <child link="right_wam2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="42.09" velocity="3.55"/>
  </joint>
  <!-- WAM link 2: mass 3.8749 kg, COM (-0.00237, 0.03106, 0.01542) in DH frame 2 (AC-02), re-expressed in this link frame -->
  <link name="right_wam2">
    <inertial>
      <origin xyz="-0.002369829928 -0.0154211401 0.03105613991" rpy="0 0 0"/>
      <mass value="3.87493756"/>
      <inertia ixx="0.02140958044" ixy="2.461045055e-05" ixz="-0.0002716867626" iyy="0.01558906038" iyz="-0.001819189299" izz="0.01377875003"/>
    </inertial>
    <!-- shoulder pitch housing, coaxial with J2 (this link's z) -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.18"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d2) Tx(a2) Rx(alpha2) = DH frame 2 in link 2; link 3 frame = DH frame 2 rotated by q3 -->
  <joint name="right_j3" type="revolute">
    <parent link="right_wam2"/>
    <child link="right_wam3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="42.09" velocity="3.55"/>
  </joint>
  <!-- WAM link 3: mass 1.8023 kg, COM (-0.03826, 0.20751, 0.00003) in DH frame 3 (AC-02), re-expressed in this link frame -->
  <link name="right_wam3">
    <inertial>
      <origin xyz="0.006741419726 3.306919756e-05 0.3424923001" rpy="0 0 0"/>
      <mass value="1.80228141"/>
      <inertia ixx="0.05911076983" ixy="-7.380211384e-06" ixz="-0.002496120009" iyy="0.05927043032" iyz="-1.765745892e-05" izz="0.00324549955"/>
    </inertial>
    <!-- upper arm, along J3 from 0.12 m to 0.50 m above the shoulder centre -->
    <visual>
      <origin xyz="0 0 0.31" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.38"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.31" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.38"/></geometry>
    </collision>
    <!-- elbow housing around the J4 axis (y of this frame) at (a3, 0, d3) -->
    <visual>
      <origin xyz="0.045 0 0.55" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.045 0 0.55" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d3) Tx(a3) Rx(alpha3) = DH frame 3 in link 3; link 4 frame = DH frame 3 rotated by q4 -->
  <joint name="right_j4" type="revolute">
    <parent link="right_wam3"/>
    <child link="right_wam4"/>
    <origin xyz="0.045 0 0.55" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9" upper="3.1" effort="26.82" velocity="5.57"/>
  </joint>
  <!-- WAM link 4: mass 2.4002 kg, COM (0.00499, -0.00023, 0.13272) in DH frame 4 (AC-02), re-expressed in this link frame -->
  <link name="right_wam4">
    <inertial>
      <origin xyz="-0.04001487987 -0.1327166201 -0.0002294201868" rpy="0 0 0"/>
      <mass value="2.40016804"/>
      <inertia ixx="0.01491671985" ixy="-0.001506071082" ixz="-1.744504144e-05" iyy="0.00294463008" iyz="-2.111999128e-05" izz="0.01482921959"/>
    </inertial>
    <!-- forearm, coaxial with J5 (x = a4 = -0.045, along -y), 0.07 m to 0.225 m along the forearm -->
    <visual>
      <origin xyz="-0.045 -0.1475 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.155"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.045 -0.1475 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.155"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d4) Tx(a4) Rx(alpha4) = DH frame 4 in link 4; link 5 frame = DH frame 4 rotated by q5 -->
  <joint name="right_j5" type="revolute">
    <parent link="right_wam4"/>
    <child link="right_wam5"/>
    <origin xyz="-0.045 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.76" upper="1.24" effort="3.37" velocity="20.29"/>
  </joint>
  <!-- WAM link 5: mass 0.1238 kg, COM (0.00009, 0.00511, 0.00436) in DH frame 5 (AC-02), re-expressed in this link frame -->
  <link name="right_wam5">
    <inertial>
      <origin xyz="8.888157008e-05 0.004358243147 0.2948878311" rpy="0 0 0"/>
      <mass value="0.12376019"/>
      <inertia ixx="5.03148815e-05" ixy="4.982067462e-08" ixz="1.997661416e-07" iyy="6.266463992e-05" iyz="-3.590386349e-06" izz="7.584828619e-05"/>
    </inertial>
    <!-- wrist yaw ring 0.045 m to 0.075 m below the wrist centre (wrist centre at z = d5 = 0.3) -->
    <visual>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.03"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d5) Tx(a5) Rx(alpha5) = DH frame 5 in link 5; link 6 frame = DH frame 5 rotated by q6 -->
  <joint name="right_j6" type="revolute">
    <parent link="right_wam5"/>
    <child link="right_wam6"/>
    <origin xyz="0 0 0.3" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="3.37" velocity="20.29"/>
  </joint>
  <!-- WAM link 6: mass 0.4180 kg, COM (-0.00012, -0.01703, 0.02468) in DH frame 6 (AC-02), re-expressed in this link frame -->
  <link name="right_wam6">
    <inertial>
      <origin xyz="-0.0001227350127 -0.02468336041 -0.0170319401" rpy="0 0 0"/>
      <mass value="0.41797364"/>
      <inertia ixx="0.0005551602063" ixy="-7.437436107e-07" ixz="-6.062614729e-07" iyy="0.0004535799912" iyz="-4.589957618e-05" izz="0.0002436696224"/>
    </inertial>
    <!-- wrist pitch yoke, coaxial with J6 (this link's z), centred on the wrist centre -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.09"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d6) Tx(a6) Rx(alpha6) = DH frame 6 in link 6; link 7 frame = DH frame 6 rotated by q7 -->
  <joint name="right_j7" type="revolute">
    <parent link="right_wam6"/>
    <child link="right_wam7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1.36" velocity="38.11"/>
  </joint>
  <!-- WAM link 7: mass 0.0686 kg, COM (-0.00008, 0.00016, -0.00324) in DH frame 7 (AC-02), re-expressed in this link frame -->
  <link name="right_wam7">
    <inertial>
      <origin xyz="-7.968240081e-05 0.0001631522649 0.05676448665" rpy="0 0 0"/>
      <mass value="0.06864753"/>
      <inertia ixx="3.777953282e-05" ixy="1.901075571e-07" ixz="-1.741956338e-12" iyy="3.808092427e-05" iyz="-3.774955923e-11" izz="7.409773683e-05"/>
    </inertial>
    <!-- palm-yaw drive and tool plate, 0.03 m to 0.055 m along J7 (flange at d7 = 0.06) -->
    <visual>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.025"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.025"/></geometry>
    </collision>
  </link>
  <!-- Tz(d7) Tx(a7) Rx(alpha7) = Tz(0.06): the flange frame IS DH frame 7 (tool plate) -->
  <joint name="right_wam_flange_joint" type="fixed">
    <parent link="right_wam7"/>
    <child link="right_wam_flange"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
  <!-- DH frame 7, no geometry (negligible inertial) -->
  <link name="right_wam_flange">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <!-- Barrett-hand-like end effector (BH8-280 envelope), fingers fixed in a pinch pre-shape -->
  <!-- hand frame = flange frame (z out of the palm) -->
  <joint name="right_hand_mount" type="fixed">
    <parent link="right_wam_flange"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- palm; 0.9 kg + 3 x 0.1 kg fingers = 1.2 kg (BH8-280 is 0.98 kg, plus adapter and cable) -->
  <link name="right_hand">
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.000935625" ixy="0" ixz="0" iyy="0.000935625" iyz="0" izz="0.00091125"/>
    </inertial>
    <!-- palm: radius 0.045, 0.005 m to 0.085 m from the flange -->
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
    </collision>
  </link>
  <!-- finger1 (on +x): base on the palm face; pad face at x = +0.02 -->
  <joint name="right_finger1_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_finger1"/>
    <origin xyz="0.03 0.025 0.085" rpy="0 0 0"/>
  </joint>
  <link name="right_finger1">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="8.666666667e-05" ixy="0" ixz="0" iyy="8.666666667e-05" iyz="0" izz="6.666666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.1"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.1"/></geometry>
    </collision>
  </link>
  <!-- finger2 (on +x): base on the palm face; pad face at x = +0.02 -->
  <joint name="right_finger2_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_finger2"/>
    <origin xyz="0.03 -0.025 0.085" rpy="0 0 0"/>
  </joint>
  <link name="right_finger2">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="8.666666667e-05" ixy="0" ixz="0" iyy="8.666666667e-05" iyz="0" izz="6.666666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.1"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.1"/></geometry>
    </collision>
  </link>
  <!-- finger3 (thumb, on -x): base on the palm face; pad face at x = -0.02 -->
  <joint name="right_finger3_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_finger3"/>
    <origin xyz="-0.03 0 0.085" rpy="0 0 0"/>
  </joint>
  <link name="right_finger3">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="8.854166667e-05" ixy="0" ixz="0" iyy="8.666666667e-05" iyz="0" izz="8.541666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.025 0.1"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.025 0.1"/></geometry>
    </collision>
  </link>
  <!-- tool frame: centre between the pads (pad faces x = +-0.02, 0.085..0.185 m), z = approach, x = closing direction -->
  <joint name="right_hand_grasp_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="right_hand_grasp"/>
    <origin xyz="0 0 0.135" rpy="0 0 0"/>
  </joint>
  <!-- tool frame, no geometry (negligible inertial) -->
  <link name="right_hand_grasp">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>

  <!-- ================= left_arm: Barrett WAM 7-DOF ================= -->
  <!-- left_wam_base = DH frame 0 of this arm (shoulder centre, intersection of the J1 and J2 axes); J1 axis vertical -->
  <joint name="left_wam_mount" type="fixed">
    <parent link="herb_base"/>
    <child link="left_wam_base"/>
    <origin xyz="0.15 0.22 1.08" rpy="0 0 0"/>
  </joint>
  <!-- WAM link 0 (base). Mass 9.97 kg from Barrett AC-02; COM placed at the housing centre (approximation) -->
  <link name="left_wam_base">
    <inertial>
      <origin xyz="-0.04 0 -0.273" rpy="0 0 0"/>
      <mass value="9.97059584"/>
      <inertia ixx="0.06556996178" ixy="0" ixz="0" iyy="0.07387879164" iyz="0" izz="0.1040265499"/>
    </inertial>
    <!-- WAM base housing (J1 motor), 0.200 m to 0.346 m below the shoulder centre -->
    <visual>
      <origin xyz="-0.04 0 -0.273" rpy="0 0 0"/>
      <geometry><box size="0.26 0.24 0.146"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.04 0 -0.273" rpy="0 0 0"/>
      <geometry><box size="0.26 0.24 0.146"/></geometry>
    </collision>
  </link>
  <!-- origin identity: link 1 frame = DH frame 0 rotated by q1 -->
  <joint name="left_j1" type="revolute">
    <parent link="left_wam_base"/>
    <child link="left_wam1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="62.58" velocity="2.39"/>
  </joint>
  <!-- WAM link 1: mass 10.7677 kg, COM (-0.00443, 0.12189, -0.00066) in DH frame 1 (AC-02), re-expressed in this link frame -->
  <link name="left_wam1">
    <inertial>
      <origin xyz="-0.004434219998 -0.0006648900135 -0.12189039" rpy="0 0 0"/>
      <mass value="10.76768767"/>
      <inertia ixx="0.1348803304" ixy="0.0001248460354" ixz="-0.002130410362" iyy="0.09046329998" iyz="0.0006855502817" izz="0.1132836903"/>
    </inertial>
    <!-- shoulder turret (rotates with J1), 0.06 m to 0.18 m below the shoulder centre -->
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.12"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.12"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d1) Tx(a1) Rx(alpha1) = DH frame 1 in link 1; link 2 frame = DH frame 1 rotated by q2 -->
  <joint name="left_j2" type="revolute">
    <parent link="left_wam1"/>
    <child link="left_wam2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="42.09" velocity="3.55"/>
  </joint>
  <!-- WAM link 2: mass 3.8749 kg, COM (-0.00237, 0.03106, 0.01542) in DH frame 2 (AC-02), re-expressed in this link frame -->
  <link name="left_wam2">
    <inertial>
      <origin xyz="-0.002369829928 -0.0154211401 0.03105613991" rpy="0 0 0"/>
      <mass value="3.87493756"/>
      <inertia ixx="0.02140958044" ixy="2.461045055e-05" ixz="-0.0002716867626" iyy="0.01558906038" iyz="-0.001819189299" izz="0.01377875003"/>
    </inertial>
    <!-- shoulder pitch housing, coaxial with J2 (this link's z) -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.18"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d2) Tx(a2) Rx(alpha2) = DH frame 2 in link 2; link 3 frame = DH frame 2 rotated by q3 -->
  <joint name="left_j3" type="revolute">
    <parent link="left_wam2"/>
    <child link="left_wam3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="42.09" velocity="3.55"/>
  </joint>
  <!-- WAM link 3: mass 1.8023 kg, COM (-0.03826, 0.20751, 0.00003) in DH frame 3 (AC-02), re-expressed in this link frame -->
  <link name="left_wam3">
    <inertial>
      <origin xyz="0.006741419726 3.306919756e-05 0.3424923001" rpy="0 0 0"/>
      <mass value="1.80228141"/>
      <inertia ixx="0.05911076983" ixy="-7.380211384e-06" ixz="-0.002496120009" iyy="0.05927043032" iyz="-1.765745892e-05" izz="0.00324549955"/>
    </inertial>
    <!-- upper arm, along J3 from 0.12 m to 0.50 m above the shoulder centre -->
    <visual>
      <origin xyz="0 0 0.31" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.38"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.31" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.38"/></geometry>
    </collision>
    <!-- elbow housing around the J4 axis (y of this frame) at (a3, 0, d3) -->
    <visual>
      <origin xyz="0.045 0 0.55" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.045 0 0.55" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d3) Tx(a3) Rx(alpha3) = DH frame 3 in link 3; link 4 frame = DH frame 3 rotated by q4 -->
  <joint name="left_j4" type="revolute">
    <parent link="left_wam3"/>
    <child link="left_wam4"/>
    <origin xyz="0.045 0 0.55" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9" upper="3.1" effort="26.82" velocity="5.57"/>
  </joint>
  <!-- WAM link 4: mass 2.4002 kg, COM (0.00499, -0.00023, 0.13272) in DH frame 4 (AC-02), re-expressed in this link frame -->
  <link name="left_wam4">
    <inertial>
      <origin xyz="-0.04001487987 -0.1327166201 -0.0002294201868" rpy="0 0 0"/>
      <mass value="2.40016804"/>
      <inertia ixx="0.01491671985" ixy="-0.001506071082" ixz="-1.744504144e-05" iyy="0.00294463008" iyz="-2.111999128e-05" izz="0.01482921959"/>
    </inertial>
    <!-- forearm, coaxial with J5 (x = a4 = -0.045, along -y), 0.07 m to 0.225 m along the forearm -->
    <visual>
      <origin xyz="-0.045 -0.1475 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.155"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.045 -0.1475 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.155"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d4) Tx(a4) Rx(alpha4) = DH frame 4 in link 4; link 5 frame = DH frame 4 rotated by q5 -->
  <joint name="left_j5" type="revolute">
    <parent link="left_wam4"/>
    <child link="left_wam5"/>
    <origin xyz="-0.045 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.76" upper="1.24" effort="3.37" velocity="20.29"/>
  </joint>
  <!-- WAM link 5: mass 0.1238 kg, COM (0.00009, 0.00511, 0.00436) in DH frame 5 (AC-02), re-expressed in this link frame -->
  <link name="left_wam5">
    <inertial>
      <origin xyz="8.888157008e-05 0.004358243147 0.2948878311" rpy="0 0 0"/>
      <mass value="0.12376019"/>
      <inertia ixx="5.03148815e-05" ixy="4.982067462e-08" ixz="1.997661416e-07" iyy="6.266463992e-05" iyz="-3.590386349e-06" izz="7.584828619e-05"/>
    </inertial>
    <!-- wrist yaw ring 0.045 m to 0.075 m below the wrist centre (wrist centre at z = d5 = 0.3) -->
    <visual>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.03"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.03"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d5) Tx(a5) Rx(alpha5) = DH frame 5 in link 5; link 6 frame = DH frame 5 rotated by q6 -->
  <joint name="left_j6" type="revolute">
    <parent link="left_wam5"/>
    <child link="left_wam6"/>
    <origin xyz="0 0 0.3" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="3.37" velocity="20.29"/>
  </joint>
  <!-- WAM link 6: mass 0.4180 kg, COM (-0.00012, -0.01703, 0.02468) in DH frame 6 (AC-02), re-expressed in this link frame -->
  <link name="left_wam6">
    <inertial>
      <origin xyz="-0.0001227350127 -0.02468336041 -0.0170319401" rpy="0 0 0"/>
      <mass value="0.41797364"/>
      <inertia ixx="0.0005551602063" ixy="-7.437436107e-07" ixz="-6.062614729e-07" iyy="0.0004535799912" iyz="-4.589957618e-05" izz="0.0002436696224"/>
    </inertial>
    <!-- wrist pitch yoke, coaxial with J6 (this link's z), centred on the wrist centre -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.09"/></geometry>
    </collision>
  </link>
  <!-- origin = Tz(d6) Tx(a6) Rx(alpha6) = DH frame 6 in link 6; link 7 frame = DH frame 6 rotated by q7 -->
  <joint name="left_j7" type="revolute">
    <parent link="left_wam6"/>
    <child link="left_wam7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1.36" velocity="38.11"/>
  </joint>
  <!-- WAM link 7: mass 0.0686 kg, COM (-0.00008, 0.00016, -0.00324) in DH frame 7 (AC-02), re-expressed in this link frame -->
  <link name="left_wam7">
    <inertial>
      <origin xyz="-7.968240081e-05 0.0001631522649 0.05676448665" rpy="0 0 0"/>
      <mass value="0.06864753"/>
      <inertia ixx="3.777953282e-05" ixy="1.901075571e-07" ixz="-1.741956338e-12" iyy="3.808092427e-05" iyz="-3.774955923e-11" izz="7.409773683e-05"/>
    </inertial>
    <!-- palm-yaw drive and tool plate, 0.03 m to 0.055 m along J7 (flange at d7 = 0.06) -->
    <visual>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.025"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0425" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.025"/></geometry>
    </collision>
  </link>
  <!-- Tz(d7) Tx(a7) Rx(alpha7) = Tz(0.06): the flange frame IS DH frame 7 (tool plate) -->
  <joint name="left_wam_flange_joint" type="fixed">
    <parent link="left_wam7"/>
    <child link="left_wam_flange"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
  <!-- DH frame 7, no geometry (negligible inertial) -->
  <link name="left_wam_flange">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <!-- Barrett-hand-like end effector (BH8-280 envelope), fingers fixed in a pinch pre-shape -->
  <!-- hand frame = flange frame (z out of the palm) -->
  <joint name="left_hand_mount" type="fixed">
    <parent link="left_wam_flange"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- palm; 0.9 kg + 3 x 0.1 kg fingers = 1.2 kg (BH8-280 is 0.98 kg, plus adapter and cable) -->
  <link name="left_hand">
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.000935625" ixy="0" ixz="0" iyy="0.000935625" iyz="0" izz="0.00091125"/>
    </inertial>
    <!-- palm: radius 0.045, 0.005 m to 0.085 m from the flange -->
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
    </collision>
  </link>
  <!-- finger1 (on +x): base on the palm face; pad face at x = +0.02 -->
  <joint name="left_finger1_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_finger1"/>
    <origin xyz="0.03 0.025 0.085" rpy="0 0 0"/>
  </joint>
  <link name="left_finger1">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="8.666666667e-05" ixy="0" ixz="0" iyy="8.666666667e-05" iyz="0" izz="6.666666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.1"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.1"/></geometry>
    </collision>
  </link>
  <!-- finger2 (on +x): base on the palm face; pad face at x = +0.02 -->
  <joint name="left_finger2_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_finger2"/>
    <origin xyz="0.03 -0.025 0.085" rpy="0 0 0"/>
  </joint>
  <link name="left_finger2">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="8.666666667e-05" ixy="0" ixz="0" iyy="8.666666667e-05" iyz="0" izz="6.666666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.1"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.1"/></geometry>
    </collision>
  </link>
  <!-- finger3 (thumb, on -x): base on the palm face; pad face at x = -0.02 -->
  <joint name="left_finger3_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_finger3"/>
    <origin xyz="-0.03 0 0.085" rpy="0 0 0"/>
  </joint>
  <link name="left_finger3">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="8.854166667e-05" ixy="0" ixz="0" iyy="8.666666667e-05" iyz="0" izz="8.541666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.025 0.1"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.02 0.025 0.1"/></geometry>
    </collision>
  </link>
  <!-- tool frame: centre between the pads (pad faces x = +-0.02, 0.085..0.185 m), z = approach, x = closing direction -->
  <joint name="left_hand_grasp_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="left_hand_grasp"/>
    <origin xyz="0 0 0.135" rpy="0 0 0"/>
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
