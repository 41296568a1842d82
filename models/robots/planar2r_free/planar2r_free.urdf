<?xml version="1.0"?>
<!-- The seed lesson's Problem 1 arm: a planar 2R arm whose configuration space is the lesson's
     C = [0, 2π] × [0, 2π] (planar2r.urdf's limits are ±2.8 and ±2.6 rad, narrower). Lengths in
     m. Both revolute joints turn about world z: the shoulder j1 0.2 m above the base frame, the
     elbow j2 0.4 m out along link1; link2 (0.35 m) lies one layer above link1 and carries no stub,
     so no two links can touch in any configuration (the base box ends below link1, link2 lies
     above both): with no obstacles every configuration is free, as in the lesson. The frame `tip`
     at link2's end is the gripper frame the scene needs (nothing is grasped). -->
<robot name="planar2r_free">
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
    <limit lower="0.0" upper="6.283185307179586" effort="50" velocity="2.0"/>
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
    <limit lower="0.0" upper="6.283185307179586" effort="50" velocity="2.0"/>
  </joint>

  <link name="tip"/>
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.35 0 0.08" rpy="0 0 0"/>
  </joint>
</robot>
