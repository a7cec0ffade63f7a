<?xml version="1.0"?>
<!--
  KUKA LBR iiwa 7 R800, written for ftk from KUKA's published kinematics (specification
  "LBR iiwa 7 R800", KUKA Roboter GmbH): 7 revolute joints, shoulder height 0.34 m from the
  mounting flange, upper arm 0.4 m, forearm 0.4 m, wrist centre to flange 0.126 m; axes A1..A7
  alternate between the arm's long axis and a transverse axis (standard DH: d = 0.34, 0, 0.4,
  0, 0.4, 0, 0.126, a = 0, alpha = -+90 deg). Zero pose: the arm stands straight up.
  Joint limits (deg): A1 +-170, A2 +-120, A3 +-170, A4 +-120, A5 +-170, A6 +-120, A7 +-175;
  velocities (deg/s): 98, 98, 100, 130, 140, 180, 180; torques (Nm): 176, 176, 110, 110, 110,
  40, 40. Link geometry and inertia are simple cylinders (not KUKA's meshes or mass data).
  Beyond the flange: a gripper mounted with a fixed 22.5 deg turn, its tool centre point
  (tcp, 0.1034 m out) and two prismatic fingers (one a mimic), which are not part of the arm.
  Chains for ftk: world -> iiwa_link_ee (flange) or world -> tcp (the default tip).
-->
<robot name="kuka_iiwa7">
  <material name="kuka_orange"><color rgba="1 0.42 0.04 1"/></material>
  <material name="grey"><color rgba="0.4 0.4 0.4 1"/></material>
  <link name="world"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/>
    <child link="iiwa_link_0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="iiwa_link_0">
    <inertial>
      <origin xyz="0 0 0.07875"/>
      <mass value="5"/>
      <inertia ixx="0.0204609" ixy="0" ixz="0" iyy="0.0204609" iyz="0" izz="0.02025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07875"/>
      <geometry><cylinder radius="0.09" length="0.1575"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.07875"/>
      <geometry><cylinder radius="0.09" length="0.1575"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="176" velocity="1.7104226669544429"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_1">
    <inertial>
      <origin xyz="0 0 0.09125"/>
      <mass value="4"/>
      <inertia ixx="0.0175021" ixy="0" ixz="0" iyy="0.0175021" iyz="0" izz="0.0128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09125"/>
      <geometry><cylinder radius="0.08" length="0.1825"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09125"/>
      <geometry><cylinder radius="0.08" length="0.1825"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin xyz="0 0 0.1825" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="176" velocity="1.7104226669544429"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_2">
    <inertial>
      <origin xyz="0 0 0.10225"/>
      <mass value="4"/>
      <inertia ixx="0.0188401" ixy="0" ixz="0" iyy="0.0188401" iyz="0" izz="0.0098"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10225"/>
      <geometry><cylinder radius="0.07" length="0.2045"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.10225"/>
      <geometry><cylinder radius="0.07" length="0.2045"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin xyz="0 0 0.2045" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="1.7453292519943295"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_3">
    <inertial>
      <origin xyz="0 0 0.09775"/>
      <mass value="3"/>
      <inertia ixx="0.0132301" ixy="0" ixz="0" iyy="0.0132301" iyz="0" izz="0.00735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09775"/>
      <geometry><cylinder radius="0.07" length="0.1955"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09775"/>
      <geometry><cylinder radius="0.07" length="0.1955"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin xyz="0 0 0.1955" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="110" velocity="2.2689280275926285"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_4">
    <inertial>
      <origin xyz="0 0 0.09225"/>
      <mass value="2.7"/>
      <inertia ixx="0.0105109" ixy="0" ixz="0" iyy="0.0105109" iyz="0" izz="0.00570375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09225"/>
      <geometry><cylinder radius="0.065" length="0.1845"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09225"/>
      <geometry><cylinder radius="0.065" length="0.1845"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin xyz="0 0 0.1845" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="110" velocity="2.4434609527920612"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_5">
    <inertial>
      <origin xyz="0 0 0.10775"/>
      <mass value="1.7"/>
      <inertia ixx="0.00810904" ixy="0" ixz="0" iyy="0.00810904" iyz="0" izz="0.00306"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10775"/>
      <geometry><cylinder radius="0.06" length="0.2155"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.10775"/>
      <geometry><cylinder radius="0.06" length="0.2155"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin xyz="0 0 0.2155" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="40" velocity="3.1415926535897931"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_6">
    <inertial>
      <origin xyz="0 0 0.0405"/>
      <mass value="1.8"/>
      <inertia ixx="0.00210915" ixy="0" ixz="0" iyy="0.00210915" iyz="0" izz="0.00225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0405"/>
      <geometry><cylinder radius="0.05" length="0.081"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0405"/>
      <geometry><cylinder radius="0.05" length="0.081"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin xyz="0 0 0.081" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900767" upper="3.0543261909900767" effort="40" velocity="3.1415926535897931"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_7">
    <inertial>
      <origin xyz="0 0 0.0225"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002025" ixy="0" ixz="0" iyy="0.0002025" iyz="0" izz="0.00030375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225"/>
      <geometry><cylinder radius="0.045" length="0.045"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225"/>
      <geometry><cylinder radius="0.045" length="0.045"/></geometry>
    </collision>
  </link>
  <joint name="iiwa_joint_ee" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_ee"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
  <link name="iiwa_link_ee"/>
  <joint name="gripper_mount" type="fixed">
    <parent link="iiwa_link_ee"/>
    <child link="gripper_base"/>
    <origin xyz="0 0 0" rpy="0 0 -0.39269908169872414"/>
  </joint>
  <link name="gripper_base">
    <visual>
      <origin xyz="0 0 0.03"/>
      <geometry><box size="0.06 0.2 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><box size="0.06 0.2 0.06"/></geometry>
    </collision>
  </link>
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.06"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="finger_left">
    <visual>
      <origin xyz="0 0.01 0.025"/>
      <geometry><box size="0.02 0.02 0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.06"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="finger_left_joint"/>
  </joint>
  <link name="finger_right">
    <visual>
      <origin xyz="0 -0.01 0.025"/>
      <geometry><box size="0.02 0.02 0.05"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
</robot>
