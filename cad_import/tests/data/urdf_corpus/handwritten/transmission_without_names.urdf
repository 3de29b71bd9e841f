<?xml version="1.0"?>
<!-- urdfdom does not read transmissions; a transmission and a joint of it without name -->
<robot name="transmission_without_names">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="elbow" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/></joint>
  <transmission><joint name="elbow"/><joint/><actuator name="motor"><mechanicalReduction>20</mechanicalReduction></actuator></transmission>
</robot>
