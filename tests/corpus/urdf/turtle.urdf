<?xml version="1.0"?>
<!-- A turtle-like robot with four flippers (tests/corpus/scenes/turtle.toml): a box hull and, at
     the corners of its underside, four one-joint flippers, each a paddle hanging along -z from a
     hip that swings it fore and aft about body +y (positive: backward, as the beaver's legs).
     Box inertias: hull 0.30 x 0.20 x 0.08 m, 2.0 kg; paddles 0.05 x 0.01 x 0.10 m, 0.08 kg. -->
<robot name="turtle">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.00773333" ixy="0" ixz="0" iyy="0.01606667" iyz="0" izz="0.02166667"/>
    </inertial>
    <visual>
      <geometry><box size="0.3 0.2 0.08"/></geometry>
    </visual>
  </link>
  <link name="front_left_flipper">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.00006733" ixy="0" ixz="0" iyy="0.00008333" iyz="0" izz="0.00001733"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.1"/></geometry>
    </visual>
  </link>
  <joint name="front_left_hip" type="revolute">
    <parent link="body"/>
    <child link="front_left_flipper"/>
    <origin xyz="0.1 0.11 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="20"/>
  </joint>
  <link name="front_right_flipper">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.00006733" ixy="0" ixz="0" iyy="0.00008333" iyz="0" izz="0.00001733"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.1"/></geometry>
    </visual>
  </link>
  <joint name="front_right_hip" type="revolute">
    <parent link="body"/>
    <child link="front_right_flipper"/>
    <origin xyz="0.1 -0.11 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="20"/>
  </joint>
  <link name="rear_left_flipper">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.00006733" ixy="0" ixz="0" iyy="0.00008333" iyz="0" izz="0.00001733"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.1"/></geometry>
    </visual>
  </link>
  <joint name="rear_left_hip" type="revolute">
    <parent link="body"/>
    <child link="rear_left_flipper"/>
    <origin xyz="-0.1 0.11 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="20"/>
  </joint>
  <link name="rear_right_flipper">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.00006733" ixy="0" ixz="0" iyy="0.00008333" iyz="0" izz="0.00001733"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.1"/></geometry>
    </visual>
  </link>
  <joint name="rear_right_hip" type="revolute">
    <parent link="body"/>
    <child link="rear_right_flipper"/>
    <origin xyz="-0.1 -0.11 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="20"/>
  </joint>
</robot>
