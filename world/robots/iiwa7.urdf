<?xml version="1.0"?>
<!-- KUKA LBR iiwa 7 R800, written for els from the arm's published kinematics: joint
     offsets along the arm (0.1575 + 0.2025 + 0.2045 + 0.2155 + 0.1845 + 0.2155 + 0.081 m to
     the flange, then 0.045 m to the hand), alternating z and y axes, joint limits
     (+-170, 120, 170, 120, 170, 120, 175 degrees), speeds and torques from the data sheet,
     link masses rounded. Collision shapes are cylinders along each link; no meshes. -->
<robot name="iiwa7">
  <link name="link0">
    <inertial><origin xyz="0 0 0.07875"/><mass value="5.0"/>
      <inertia ixx="0.015617" ixy="0" ixz="0" iyy="0.015617" iyz="0" izz="0.010563"/></inertial>
    <collision><origin xyz="0 0 0.07875"/><geometry><cylinder radius="0.065" length="0.1575"/></geometry></collision>
  </link>
  <link name="link1">
    <inertial><origin xyz="0 0 0.10125"/><mass value="4.0"/>
      <inertia ixx="0.017894" ixy="0" ixz="0" iyy="0.017894" iyz="0" izz="0.008450"/></inertial>
    <collision><origin xyz="0 0 0.10125"/><geometry><cylinder radius="0.065" length="0.2025"/></geometry></collision>
  </link>
  <link name="link2">
    <inertial><origin xyz="0 0 0.10225"/><mass value="4.0"/>
      <inertia ixx="0.018165" ixy="0" ixz="0" iyy="0.018165" iyz="0" izz="0.008450"/></inertial>
    <collision><origin xyz="0 0 0.10225"/><geometry><cylinder radius="0.065" length="0.2045"/></geometry></collision>
  </link>
  <link name="link3">
    <inertial><origin xyz="0 0 0.10775"/><mass value="3.0"/>
      <inertia ixx="0.014779" ixy="0" ixz="0" iyy="0.014779" iyz="0" izz="0.006338"/></inertial>
    <collision><origin xyz="0 0 0.10775"/><geometry><cylinder radius="0.065" length="0.2155"/></geometry></collision>
  </link>
  <link name="link4">
    <inertial><origin xyz="0 0 0.09225"/><mass value="2.7"/>
      <inertia ixx="0.010511" ixy="0" ixz="0" iyy="0.010511" iyz="0" izz="0.005704"/></inertial>
    <collision><origin xyz="0 0 0.09225"/><geometry><cylinder radius="0.065" length="0.1845"/></geometry></collision>
  </link>
  <link name="link5">
    <inertial><origin xyz="0 0 0.10775"/><mass value="1.7"/>
      <inertia ixx="0.008375" ixy="0" ixz="0" iyy="0.008375" iyz="0" izz="0.003591"/></inertial>
    <collision><origin xyz="0 0 0.10775"/><geometry><cylinder radius="0.065" length="0.2155"/></geometry></collision>
  </link>
  <link name="link6">
    <inertial><origin xyz="0 0 0.04050"/><mass value="1.8"/>
      <inertia ixx="0.002885" ixy="0" ixz="0" iyy="0.002885" iyz="0" izz="0.003803"/></inertial>
    <collision><origin xyz="0 0 0.04050"/><geometry><cylinder radius="0.065" length="0.0810"/></geometry></collision>
  </link>
  <link name="link7">
    <inertial><origin xyz="0 0 0.02250"/><mass value="0.3"/>
      <inertia ixx="0.000367" ixy="0" ixz="0" iyy="0.000367" iyz="0" izz="0.000634"/></inertial>
    <collision><origin xyz="0 0 0.02250"/><geometry><cylinder radius="0.065" length="0.0450"/></geometry></collision>
  </link>
  <joint name="a1" type="revolute">
    <parent link="link0"/><child link="link1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" velocity="1.710423" effort="176"/>
  </joint>
  <joint name="a2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.2025" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="2.094395" velocity="1.710423" effort="176"/>
  </joint>
  <joint name="a3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 0.2045" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" velocity="1.745329" effort="110"/>
  </joint>
  <joint name="a4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0 0 0.2155" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.094395" upper="2.094395" velocity="2.268928" effort="110"/>
  </joint>
  <joint name="a5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0 0 0.1845" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" velocity="2.443461" effort="110"/>
  </joint>
  <joint name="a6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0.2155" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="2.094395" velocity="3.141593" effort="40"/>
  </joint>
  <joint name="a7" type="revolute">
    <parent link="link6"/><child link="link7"/>
    <origin xyz="0 0 0.081" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.054326" upper="3.054326" velocity="3.141593" effort="40"/>
  </joint>
  <!-- A parallel-jaw hand (not KUKA's): a palm on the flange and two fingers on prismatic
       joints that open along the palm's x axis, each driven by a force-limited motor. A
       finger's joint position is its pad's distance from the tool axis (0 to 62 mm, a gap
       of up to 124 mm). The tool point is between the pads, 20 mm above their tips. -->
  <link name="hand">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.4"/>
      <inertia ixx="0.000067" ixy="0" ixz="0" iyy="0.000667" iyz="0" izz="0.000707"/></inertial>
    <collision><origin xyz="0 0 0.01"/><geometry><box size="0.14 0.04 0.02"/></geometry></collision>
  </link>
  <joint name="flange_to_hand" type="fixed">
    <parent link="link7"/><child link="hand"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
  <link name="finger_right">
    <inertial><origin xyz="0.004 0 0.04"/><mass value="0.1"/>
      <inertia ixx="0.000057" ixy="0" ixz="0" iyy="0.000054" iyz="0" izz="0.000004"/></inertial>
    <collision><origin xyz="0.004 0 0.04"/><geometry><box size="0.008 0.02 0.08"/></geometry></collision>
  </link>
  <joint name="finger_right" type="prismatic">
    <parent link="hand"/><child link="finger_right"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.062" velocity="0.15" effort="140"/>
  </joint>
  <link name="finger_left">
    <inertial><origin xyz="-0.004 0 0.04"/><mass value="0.1"/>
      <inertia ixx="0.000057" ixy="0" ixz="0" iyy="0.000054" iyz="0" izz="0.000004"/></inertial>
    <collision><origin xyz="-0.004 0 0.04"/><geometry><box size="0.008 0.02 0.08"/></geometry></collision>
  </link>
  <joint name="finger_left" type="prismatic">
    <parent link="hand"/><child link="finger_left"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.062" velocity="0.15" effort="140"/>
  </joint>
  <link name="tool"/>
  <joint name="hand_to_tool" type="fixed">
    <parent link="hand"/><child link="tool"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
</robot>
