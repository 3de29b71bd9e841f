<?xml version="1.0"?>
<!-- urdfdom reads a mesh scale with a zero factor, which flattens the mesh -->
<robot name="zero_mesh_scale">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial><visual><geometry><mesh filename="base.stl" scale="1 0 1"/></geometry></visual></link>
</robot>
