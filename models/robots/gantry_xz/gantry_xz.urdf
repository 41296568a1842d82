<?xml version="1.0"?>
<!-- Planar x-z gantry with a parallel gripper (lengths in m).
     Joint x: the carriage along world x; joint z: the height of the tool frame `tcp` above the
     world origin (the z slide hangs from the carriage). The hand frame is turned by pi about x,
     like the Panda's panda_hand in a top grasp: its z axis (the approach axis) points down (-world z),
     its y axis along -world y. The fingers close along the hand's y axis (panda_finger_joint1/2
     style: finger_joint1 moves +y_hand, finger_joint2 moves -y_hand); each finger joint is the
     distance [m] of its pad's inner face from the hand's centre plane, so the opening is their sum
     (0 .. 0.26 m). `tcp` lies 0.13 m below the palm, between the pads, 0.06 m above the fingertips. -->
<robot name="gantry_xz">
  <link name="world"/>

  <!-- the overhead beam: far above anything the gripper reaches -->
  <link name="beam">
    <inertial><mass value="10.0"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><origin xyz="1.0 0 1.85"/><geometry><box size="2.8 0.1 0.1"/></geometry></visual>
    <collision><origin xyz="1.0 0 1.85"/><geometry><box size="2.8 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="world_to_beam" type="fixed">
    <parent link="world"/>
    <child link="beam"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="carriage">
    <inertial><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0 0 1.75"/><geometry><box size="0.2 0.2 0.1"/></geometry></visual>
    <collision><origin xyz="0 0 1.75"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <joint name="x" type="prismatic">
    <parent link="beam"/>
    <child link="carriage"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="2.2" effort="100" velocity="1.0"/>
  </joint>

  <!-- the z slide: its origin is at the height of tcp; the mast rises from the palm's top -->
  <link name="slide">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0 0 0.42"/><geometry><box size="0.04 0.04 0.5"/></geometry></visual>
    <collision><origin xyz="0 0 0.42"/><geometry><box size="0.04 0.04 0.5"/></geometry></collision>
  </link>
  <joint name="z" type="prismatic">
    <parent link="carriage"/>
    <child link="slide"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.05" upper="1.0" effort="100" velocity="1.0"/>
  </joint>

  <!-- the palm; hand frame: z down (approach), y along -world y -->
  <link name="hand">
    <inertial><mass value="0.5"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.1 0.32 0.04"/></geometry></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.1 0.32 0.04"/></geometry></collision>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="slide"/>
    <child link="hand"/>
    <origin xyz="0 0 0.15" rpy="3.141592653589793 0 0"/>
  </joint>

  <link name="tcp"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="hand"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>

  <!-- finger pads: 0.08 (x) x 0.02 (y) x 0.19 (z, down from the palm's bottom face) -->
  <link name="left_finger">
    <inertial><mass value="0.05"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <visual><origin xyz="0 0.01 0.095"/><geometry><box size="0.08 0.02 0.19"/></geometry></visual>
    <collision><origin xyz="0 0.01 0.095"/><geometry><box size="0.08 0.02 0.19"/></geometry></collision>
  </link>
  <joint name="finger_joint1" type="prismatic">
    <parent link="hand"/>
    <child link="left_finger"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.13" effort="100" velocity="0.2"/>
  </joint>

  <link name="right_finger">
    <inertial><mass value="0.05"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <visual><origin xyz="0 -0.01 0.095"/><geometry><box size="0.08 0.02 0.19"/></geometry></visual>
    <collision><origin xyz="0 -0.01 0.095"/><geometry><box size="0.08 0.02 0.19"/></geometry></collision>
  </link>
  <joint name="finger_joint2" type="prismatic">
    <parent link="hand"/>
    <child link="right_finger"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.13" effort="100" velocity="0.2"/>
  </joint>
</robot>
