<?xml version="1.0"?>
<!-- A mobile-base test robot whose root link is base_link, as the robots of MotionBenchMaker's
     problem sets: base_link -> torso (fixed, raised and turned by 90 degrees) -> upper_arm
     (revolute) -> forearm (fixed) -> hand (revolute) -> tool (fixed), and a laser fixed to
     base_link (turned by 180 degrees). Used only by the scene loader tests. -->
<robot name="mobile_arm">
  <link name="base_link"/>
  <link name="torso"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <link name="hand"/>
  <link name="tool"/>
  <link name="laser"/>
  <joint name="torso_mount" type="fixed">
    <parent link="base_link"/>
    <child link="torso"/>
    <origin xyz="0.05 0 0.4" rpy="0 0 1.5707963267948966"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="torso"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow_mount" type="fixed">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.3 0 0"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/>
    <child link="hand"/>
    <origin xyz="0.25 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="hand"/>
    <child link="tool"/>
    <origin xyz="0.1 0 0"/>
  </joint>
  <joint name="laser_mount" type="fixed">
    <parent link="base_link"/>
    <child link="laser"/>
    <origin xyz="0.2 0 0.1" rpy="0 0 3.141592653589793"/>
  </joint>
</robot>
