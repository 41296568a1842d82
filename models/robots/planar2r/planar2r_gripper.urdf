<?xml version="1.0"?>
<!-- planar2r.urdf's 2R arm (lengths in m) with a parallel gripper instead of the point stub: a wrist
     drops from link2's end to a palm at 0.07 m above the base frame, whose frame is the gripper
     frame's orientation (Panda-style): z_g along link2 (the approach axis, horizontal), x_g
     down, fingers closing along y_g (finger_joint1 moves +y_g, finger_joint2 -y_g; each joint is
     its pad's inner face's distance from the centre plane, 0 .. 0.04 m). The gripper frame `tcp`
     lies 0.045 m in front of the wrist axis (0.395 m from the elbow), between the pads. -->
<robot name="planar2r_gripper">
  <link name="world"/>

  <link name="base">
    <inertial><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0 0 0.15"/><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="link1">
    <inertial><origin xyz="0.2 0 0.03"/><mass value="1.0"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-2" iyz="0" izz="1e-2"/></inertial>
    <visual><origin xyz="0.2 0 0.03"/><geometry><box size="0.4 0.05 0.04"/></geometry></visual>
    <collision><origin xyz="0.2 0 0.03"/><geometry><box size="0.4 0.05 0.04"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="50" velocity="2.0"/>
  </joint>

  <link name="link2">
    <inertial><origin xyz="0.175 0 0.08"/><mass value="0.8"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-2" iyz="0" izz="1e-2"/></inertial>
    <visual><origin xyz="0.175 0 0.08"/><geometry><box size="0.35 0.04 0.04"/></geometry></visual>
    <collision><origin xyz="0.175 0 0.08"/><geometry><box size="0.35 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="2.0"/>
  </joint>

  <!-- the wrist: 0.02 x 0.04, from link2's underside (0.26 m) down to the palm's top (0.095 m) -->
  <link name="wrist">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <visual><origin xyz="0 0 -0.0225"/><geometry><box size="0.02 0.04 0.165"/></geometry></visual>
    <collision><origin xyz="0 0 -0.0225"/><geometry><box size="0.02 0.04 0.165"/></geometry></collision>
  </link>
  <joint name="wrist_joint" type="fixed">
    <parent link="link2"/>
    <child link="wrist"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>

  <!-- the palm; its frame: z along link2, x down (rotated pi/2 about y) -->
  <link name="palm">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <visual><origin xyz="0 0 0.01"/><geometry><box size="0.05 0.1 0.02"/></geometry></visual>
    <collision><origin xyz="0 0 0.01"/><geometry><box size="0.05 0.1 0.02"/></geometry></collision>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist"/>
    <child link="palm"/>
    <origin xyz="0 0 -0.13" rpy="0 1.5707963267948966 0"/>
  </joint>

  <link name="tcp"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="palm"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>

  <!-- finger pads: 0.03 (x_g, vertical) x 0.01 (y_g) x 0.045 (z_g, forward from the palm's face) -->
  <link name="left_finger">
    <inertial><mass value="0.02"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <visual><origin xyz="0 0.005 0.0225"/><geometry><box size="0.03 0.01 0.045"/></geometry></visual>
    <collision><origin xyz="0 0.005 0.0225"/><geometry><box size="0.03 0.01 0.045"/></geometry></collision>
  </link>
  <joint name="finger_joint1" type="prismatic">
    <parent link="palm"/>
    <child link="left_finger"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>

  <link name="right_finger">
    <inertial><mass value="0.02"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <visual><origin xyz="0 -0.005 0.0225"/><geometry><box size="0.03 0.01 0.045"/></geometry></visual>
    <collision><origin xyz="0 -0.005 0.0225"/><geometry><box size="0.03 0.01 0.045"/></geometry></collision>
  </link>
  <joint name="finger_joint2" type="prismatic">
    <parent link="palm"/>
    <child link="right_finger"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
</robot>
