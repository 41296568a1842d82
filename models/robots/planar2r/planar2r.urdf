<?xml version="1.0"?>
<!-- A planar 2R arm (SCARA-like, no vertical axis), lengths in m. Both revolute joints turn about
     world z: the shoulder j1 at 0.2 m above the base frame, the elbow j2 0.4 m out along link1;
     link2 (0.35 m, one layer above link1) carries at its end a vertical stub reaching down to
     the tool point `tip` (0.07 m above the base frame), the gripper frame of a point grasp. -->
<robot name="planar2r">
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

  <!-- the stub: 0.02 x 0.02, from link2's underside (0.26 m) down to 0.06 m -->
  <link name="stub">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <visual><origin xyz="0 0 -0.04"/><geometry><box size="0.02 0.02 0.2"/></geometry></visual>
    <collision><origin xyz="0 0 -0.04"/><geometry><box size="0.02 0.02 0.2"/></geometry></collision>
  </link>
  <joint name="stub_joint" type="fixed">
    <parent link="link2"/>
    <child link="stub"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>

  <link name="tip"/>
  <joint name="tip_joint" type="fixed">
    <parent link="stub"/>
    <child link="tip"/>
    <origin xyz="0 0 -0.13" rpy="0 0 0"/>
  </joint>
</robot>
