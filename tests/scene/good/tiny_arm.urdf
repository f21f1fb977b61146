<?xml version="1.0"?>
<!-- A three-joint test arm: base -> mount (fixed) -> link1 -> link2 -> link3 -> hand (fixed),
     with a fixed camera branch on link1. Used only by the scene loader tests. -->
<robot name="tiny_arm">
  <link name="base"/>
  <link name="mount"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="hand"/>
  <link name="camera"/>
  <joint name="base_mount" type="fixed">
    <parent link="base"/>
    <child link="mount"/>
    <origin xyz="0 0 0.3"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="mount"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="10" velocity="0.1"/>
  </joint>
  <joint name="wrist_hand" type="fixed">
    <parent link="link3"/>
    <child link="hand"/>
    <origin xyz="0.1 0 0"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="link1"/>
    <child link="camera"/>
    <origin xyz="0 0.1 0"/>
  </joint>
</robot>
