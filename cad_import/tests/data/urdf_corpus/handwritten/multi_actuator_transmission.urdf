<?xml version="1.0"?>
<!-- a transmission of two actuators and two reductions -->
<robot name="multi_actuator_transmission">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="elbow" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/></joint>
  <transmission name="drive"><type>transmission_interface/SimpleTransmission</type><joint name="elbow"><hardwareInterface>EffortJointInterface</hardwareInterface></joint><actuator name="motor_a"><mechanicalReduction>50</mechanicalReduction></actuator><actuator name="motor_b"><mechanicalReduction>100</mechanicalReduction></actuator></transmission>
</robot>
