<?xml version="1.0"?>
<!-- urdfdom reads an rgba of three numbers without a word -->
<robot name="colour_of_three_numbers">
  <material name="white"><color rgba="1 1 1"/></material>
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial><visual><geometry><box size="0.1 0.1 0.1"/></geometry><material name="white"/></visual></link>
</robot>
