<?xml version="1.0"?>
<!-- A 6-joint arm with a one-jaw gripper, laid out as the Unitree Z1 is in z1_description
     (origins, axes and limits rounded; meshes and inertias left out): the jaw turns about a
     revolute joint, so the tree's one end, gripperMover, lies 7 joints from the base. The
     default tip search must not take it silently. Test data for tests/urdf/chain_test.cpp and
     the CLI tests. -->
<robot name="z1_like">
  <link name="link00"/>
  <link name="link01"/>
  <link name="link02"/>
  <link name="link03"/>
  <link name="link04"/>
  <link name="link05"/>
  <link name="link06"/>
  <link name="gripperStator"/>
  <link name="gripperMover"/>
  <joint name="joint1" type="revolute">
    <parent link="link00"/>
    <child link="link01"/>
    <origin xyz="0 0 0.0585" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link01"/>
    <child link="link02"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.967" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link02"/>
    <child link="link03"/>
    <origin xyz="-0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.879" upper="0" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link03"/>
    <child link="link04"/>
    <origin xyz="0.218 0 0.057" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.518" upper="1.518" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link04"/>
    <child link="link05"/>
    <origin xyz="0.07 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.344" upper="1.344" effort="87" velocity="2.175"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link05"/>
    <child link="link06"/>
    <origin xyz="0.0492 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.793" upper="2.793" effort="87" velocity="2.175"/>
  </joint>
  <joint name="gripperStator_joint" type="fixed">
    <parent link="link06"/>
    <child link="gripperStator"/>
    <origin xyz="0.051 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="jointGripper" type="revolute">
    <parent link="gripperStator"/>
    <child link="gripperMover"/>
    <origin xyz="0.049 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.571" upper="0" effort="87" velocity="2.175"/>
  </joint>
</robot>
