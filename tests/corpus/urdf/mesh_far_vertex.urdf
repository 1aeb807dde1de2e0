<?xml version="1.0"?>
<!-- A buoyancy mesh with a vertex 1e300 m away. -->
<robot name="one_link">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.28"/>
      <inertia ixx="0.00489439" ixy="0" ixz="0.00079780" iyy="0.01167586" iyz="0" izz="0.01330041"/>
    </inertial>
    <visual>
      <geometry><mesh filename="../meshes/far_vertex.obj"/></geometry>
    </visual>
  </link>
</robot>
