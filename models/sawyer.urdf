<?xml version="1.0"?>
<!-- Rethink Sawyer, 7 DoF, written from the published kinematics (joint origins, axes,
     limits, velocity limits of the Rethink description) with primitive geometry.
     Generated shapes: one capsule per link from the link origin to the next joint origin.
     Frames the planner uses: right_hand (tool flange), held_cup (where a held cup sits). -->
<robot name="sawyer" xmlns:drake="http://drake.mit.edu">
  <link name="pedestal">
    <visual name="pedestal_visual"><origin xyz="0 0 0.43"/><geometry><cylinder radius="0.16" length="0.86"/></geometry><material><color rgba="0.2 0.2 0.2 1"/></material></visual>
    <collision name="pedestal"><origin xyz="0 0 0.43"/><geometry><cylinder radius="0.16" length="0.86"/></geometry></collision>
  </link>
  <link name="right_arm_base_link">
    <inertial><mass value="2.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="base_visual"><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.09" length="0.08"/></geometry><material><color rgba="0.2 0.2 0.2 1"/></material></visual>
  </link>
  <joint name="pedestal_to_base" type="fixed"><parent link="pedestal"/><child link="right_arm_base_link"/><origin xyz="0 0 0.91"/></joint>
  <link name="right_l0">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="right_l0_visual"><origin xyz="0.0405 0.0250 0.1185" rpy="0 0.3819 0.5530"/><geometry><drake:capsule radius="0.075" length="0.2554"/></geometry><material><color rgba="0.7 0.1 0.1 1"/></material></visual>
    <collision name="right_l0"><origin xyz="0.0405 0.0250 0.1185" rpy="0 0.3819 0.5530"/><geometry><drake:capsule radius="0.075" length="0.2554"/></geometry></collision>
  </link>
  <joint name="right_j0" type="revolute"><parent link="right_arm_base_link"/><child link="right_l0"/><origin xyz="0 0 0.08" rpy="0.00000 0.00000 0.00000"/><axis xyz="0 0 1"/><limit lower="-3.0503" upper="3.0503" effort="80" velocity="1.74"/></joint>
  <link name="right_l1">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="right_l1_visual"><origin xyz="0.0000 -0.0700 0.0712" rpy="0 0.7765 -1.5708"/><geometry><drake:capsule radius="0.07" length="0.1998"/></geometry><material><color rgba="0.7 0.1 0.1 1"/></material></visual>
    <collision name="right_l1"><origin xyz="0.0000 -0.0700 0.0712" rpy="0 0.7765 -1.5708"/><geometry><drake:capsule radius="0.07" length="0.1998"/></geometry></collision>
  </link>
  <joint name="right_j1" type="revolute"><parent link="right_l0"/><child link="right_l1"/><origin xyz="0.081 0.05 0.237" rpy="-1.57080 1.57080 0.00000"/><axis xyz="0 0 1"/><limit lower="-3.8095" upper="2.2736" effort="80" velocity="1.328"/></joint>
  <link name="right_l2">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="right_l2_visual"><origin xyz="0.0000 -0.0210 0.1300" rpy="0 0.1602 -1.5708"/><geometry><drake:capsule radius="0.06" length="0.2634"/></geometry><material><color rgba="0.75 0.15 0.15 1"/></material></visual>
    <collision name="right_l2"><origin xyz="0.0000 -0.0210 0.1300" rpy="0 0.1602 -1.5708"/><geometry><drake:capsule radius="0.06" length="0.2634"/></geometry></collision>
  </link>
  <joint name="right_j2" type="revolute"><parent link="right_l1"/><child link="right_l2"/><origin xyz="0 -0.14 0.1425" rpy="1.57080 0.00000 0.00000"/><axis xyz="0 0 1"/><limit lower="-3.0426" upper="3.0426" effort="80" velocity="1.957"/></joint>
  <link name="right_l3">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="right_l3_visual"><origin xyz="0.0000 -0.0625 -0.0633" rpy="0 2.3622 -1.5708"/><geometry><drake:capsule radius="0.06" length="0.1778"/></geometry><material><color rgba="0.7 0.1 0.1 1"/></material></visual>
    <collision name="right_l3"><origin xyz="0.0000 -0.0625 -0.0633" rpy="0 2.3622 -1.5708"/><geometry><drake:capsule radius="0.06" length="0.1778"/></geometry></collision>
  </link>
  <joint name="right_j3" type="revolute"><parent link="right_l2"/><child link="right_l3"/><origin xyz="0 -0.042 0.26" rpy="-1.57080 0.00000 0.00000"/><axis xyz="0 0 1"/><limit lower="-3.0439" upper="3.0439" effort="80" velocity="1.957"/></joint>
  <link name="right_l4">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="right_l4_visual"><origin xyz="0.0000 0.0155 0.1375" rpy="0 0.1123 1.5708"/><geometry><drake:capsule radius="0.05" length="0.2767"/></geometry><material><color rgba="0.75 0.15 0.15 1"/></material></visual>
    <collision name="right_l4"><origin xyz="0.0000 0.0155 0.1375" rpy="0 0.1123 1.5708"/><geometry><drake:capsule radius="0.05" length="0.2767"/></geometry></collision>
  </link>
  <joint name="right_j4" type="revolute"><parent link="right_l3"/><child link="right_l4"/><origin xyz="0 -0.125 -0.1265" rpy="1.57080 0.00000 0.00000"/><axis xyz="0 0 1"/><limit lower="-2.9761" upper="2.9761" effort="80" velocity="3.485"/></joint>
  <link name="right_l5">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="right_l5_visual"><origin xyz="0.0000 -0.0550 0.0527" rpy="0 0.8072 -1.5708"/><geometry><drake:capsule radius="0.05" length="0.1523"/></geometry><material><color rgba="0.7 0.1 0.1 1"/></material></visual>
    <collision name="right_l5"><origin xyz="0.0000 -0.0550 0.0527" rpy="0 0.8072 -1.5708"/><geometry><drake:capsule radius="0.05" length="0.1523"/></geometry></collision>
  </link>
  <joint name="right_j5" type="revolute"><parent link="right_l4"/><child link="right_l5"/><origin xyz="0 0.031 0.275" rpy="-1.57080 0.00000 0.00000"/><axis xyz="0 0 1"/><limit lower="-2.9761" upper="2.9761" effort="80" velocity="3.485"/></joint>
  <link name="right_l6">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="right_l6_visual"><origin xyz="0.0000 0.0000 0.0123" rpy="0 0.0000 0.0000"/><geometry><drake:capsule radius="0.045" length="0.0245"/></geometry><material><color rgba="0.3 0.3 0.3 1"/></material></visual>
    <collision name="right_l6"><origin xyz="0.0000 0.0000 0.0123" rpy="0 0.0000 0.0000"/><geometry><drake:capsule radius="0.045" length="0.0245"/></geometry></collision>
  </link>
  <joint name="right_j6" type="revolute"><parent link="right_l5"/><child link="right_l6"/><origin xyz="0 -0.11 0.1053" rpy="-1.57080 -0.17453 3.14160"/><axis xyz="0 0 1"/><limit lower="-4.7124" upper="4.7124" effort="80" velocity="4.545"/></joint>
  <!-- Tool flange and a two-finger gripper (palm box, two finger boxes). -->
  <link name="right_hand">
    <inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual name="gripper_palm_visual"><origin xyz="0 0 0.03"/><geometry><box size="0.06 0.12 0.06"/></geometry><material><color rgba="0.25 0.25 0.25 1"/></material></visual>
    <collision name="gripper_palm"><origin xyz="0 0 0.03"/><geometry><box size="0.06 0.12 0.06"/></geometry></collision>
    <visual name="gripper_finger_left_visual"><origin xyz="0 0.055 0.09"/><geometry><box size="0.02 0.015 0.07"/></geometry><material><color rgba="0.4 0.4 0.4 1"/></material></visual>
    <collision name="gripper_finger_left"><origin xyz="0 0.055 0.09"/><geometry><box size="0.02 0.015 0.07"/></geometry></collision>
    <visual name="gripper_finger_right_visual"><origin xyz="0 -0.055 0.09"/><geometry><box size="0.02 0.015 0.07"/></geometry><material><color rgba="0.4 0.4 0.4 1"/></material></visual>
    <collision name="gripper_finger_right"><origin xyz="0 -0.055 0.09"/><geometry><box size="0.02 0.015 0.07"/></geometry></collision>
  </link>
  <joint name="right_hand" type="fixed"><parent link="right_l6"/><child link="right_hand"/><origin xyz="0 0 0.0245" rpy="0 0 1.5708"/></joint>
  <!-- A held cup sits between the fingers with its axis along the hand's x axis, so the cup is
       upright when the hand's x axis points up. -->
  <link name="held_cup"/>
  <joint name="held_cup" type="fixed"><parent link="right_hand"/><child link="held_cup"/><origin xyz="0 0 0.11" rpy="0 1.5708 0"/></joint>
</robot>
