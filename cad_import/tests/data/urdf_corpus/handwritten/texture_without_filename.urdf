<?xml version="1.0"?>
<!-- an empty texture, as the iCub and Romeo descriptions have: both read it -->
<robot name="texture_without_filename">
  <material name="metal"><texture/><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial><visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="metal"/></visual></link>
</robot>
