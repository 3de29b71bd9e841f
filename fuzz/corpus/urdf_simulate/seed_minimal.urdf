<?xml version="1.0"?>
<robot name="pendulum">
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <link name="base"/>
  <link name="arm">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.5"/>
      <geometry><cylinder radius="0.02" length="1"/></geometry>
      <material name="blue"/>
    </visual>
    <collision><geometry><mesh filename="package://pendulum/meshes/arm.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <link name="tip">
    <inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
    <visual><geometry><sphere radius="0.05"/></geometry></visual>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 1" rpy="0 1.5708 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="10" velocity="5"/>
    <dynamics damping="0.1" friction="0.01"/>
  </joint>
  <joint name="slider" type="prismatic">
    <parent link="arm"/><child link="tip"/>
    <origin xyz="0 0 -1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.2" effort="10" velocity="1"/>
    <mimic joint="hinge" multiplier="0.1" offset="0"/>
  </joint>
  <transmission name="hinge_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="hinge"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="hinge_motor"><mechanicalReduction>50</mechanicalReduction></actuator>
  </transmission>
</robot>
