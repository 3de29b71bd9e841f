<?xml version="1.0"?>
<!-- a negative scale factor mirrors the mesh (a left part from a right one) -->
<robot name="mirrored_mesh_scale">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial><visual><geometry><mesh filename="base.stl" scale="1 -1 1"/></geometry></visual></link>
</robot>
