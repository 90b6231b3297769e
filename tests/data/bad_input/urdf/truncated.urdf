<?xml version="1.0"?>
<!-- mbm's built-in Franka Emika Panda.

     Kinematics: the links, joints, joint frames, axes and limits of the Panda (as in
     robowflex_resources / moveit_resources panda_description).

     Geometry: primitives only, no mesh files. They were fitted with mbm's primitive fitting
     (engine/fit) around the convex collision meshes of the real description, each piece
     around the mesh cut by planes, then grown by 1 mm (except below panda_link0, which
     stands on z = 0) and rounded outward to 0.1 mm, so that each link's primitives together
     contain that link's whole collision mesh (checked by
     tests/unit/assets/builtin_panda_test.cpp).
     URDF has no capsule: a capsule is written as a <cylinder> and two <sphere>s of the same
     radius centred on the cylinder's end-cap centres, all in the same link; mbm's loader
     reads that pattern as one capsule. The visuals are the same primitives.
     Units: metres, radians; forces N, torques N m, velocities rad/s or m/s. -->
<robot name="panda">
  <material name="panda_white">
    <color rgba="0.93 0.93 0.92 1"/>
  </material>
  <material name="panda_dark">
    <color rgba="0.22 0.22 0.24 1"/>
  </material>

  <link name="panda_link0">
    <visual>
      <origin xyz="-0.0429 0 0.019725" rpy="0 0 0"/>
      <geometry><cylinder length="0.03965" radius="0.1156"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="-0.0353 0 0.0577" rpy="0 0 0"/>
      <geometry><cylinder length="0.0407" radius="0.1036"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="-0.0238 0 0.1085" rpy="0 0 0"/>
      <geometry><cylinder length="0.0651" radius="0.0875"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="-0.0429 0 0.019725" rpy="0 0 0"/>
      <geometry><cylinder length="0.03965" radius="0.1156"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0353 0 0.0577" rpy="0 0 0"/>
      <geometry><cylinder length="0.0407" radius="0.1036"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0238 0 0.1085" rpy="0 0 0"/>
      <geometry><cylinder length="0.0651" radius="0.0875"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="2.3925" effort="87"/>
    <safety_controller soft_lower_limit="-2.8973" soft_upper_limit="2.8973" k_position="100.0" k_velocity="40.0"/>
  </joint>
  <link name="panda_link1">
    <visual>
      <origin xyz="0.0001 -0.0347 -0.0755" rpy="0.2983 0 0"/>
      <geometry><box size="0.1122 0.1442 0.2776"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0.0001 -0.0347 -0.0755" rpy="0.2983 0 0"/>
      <geometry><box size="0.1122 0.1442 0.2776"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.8326" upper="1.8326" velocity="2.3925" effort="87"/>
    <safety_controller soft_lower_limit="-1.7628" soft_upper_limit="1.7628" k_position="100.0" k_velocity="40.0"/>
  </joint>
  <link name="panda_link2">
    <visual>
      <origin xyz="-0.0001 -0.0764 0.0345" rpy="0.2973 0 0"/>
      <geometry><box size="0.1122 0.2794 0.1442"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="-0.0001 -0.0764 0.0345" rpy="0.2973 0 0"/>
      <geometry><box size="0.1122 0.2794 0.1442"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="2.3925" effort="87"/>
    <safety_controller soft_lower_limit="-2.8973" soft_upper_limit="2.8973" k_position="100.0" k_velocity="40.0"/>
  </joint>
  <link name="panda_link3">
    <!-- capsule: a cylinder and spheres on its end-cap centres -->
    <visual>
      <origin xyz="0.0416 0.0214 -0.0397" rpy="-0.4864 0.7391 -0.1916"/>
      <geometry><cylinder length="0.1227" radius="0.0703"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.000273671 0.000204059 -0.079783526" rpy="0 0 0"/>
      <geometry><sphere radius="0.0703"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.082926329 0.042595941 0.000383526" rpy="0 0 0"/>
      <geometry><sphere radius="0.0703"/></geometry>
      <material name="panda_white"/>
    </visual>
    <!-- capsule: a cylinder and spheres on its end-cap centres -->
    <collision>
      <origin xyz="0.0416 0.0214 -0.0397" rpy="-0.4864 0.7391 -0.1916"/>
      <geometry><cylinder length="0.1227" radius="0.0703"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.000273671 0.000204059 -0.079783526" rpy="0 0 0"/>
      <geometry><sphere radius="0.0703"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.082926329 0.042595941 0.000383526" rpy="0 0 0"/>
      <geometry><sphere radius="0.0703"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="0.0873" velocity="2.3925" effort="87"/>
    <safety_controller soft_lower_limit="-3.0718" soft_upper_limit="0.0175" k_position="100.0" k_velocity="40.0"/>
  </joint>
  <link name="panda_link4">
    <!-- capsule: a cylinder and spheres on its end-cap centres -->
    <visual>
      <origin xyz="-0.0405 0.0422 0.0216" rpy="-2.0271 -0.7107 1.0743"/>
      <geometry><cylinder length="0.1239" radius="0.0705"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="-0.000085675 0.0000519 0.042288705" rpy="0 0 0"/>
      <geometry><sphere radius="0.0705"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="-0.080914325 0.0843481 0.000911295" rpy="0 0 0"/>
      <geometry><sphere radius="0.0705"/></geometry>
      <material name="panda_white"/>
    </visual>
    <!-- capsule: a cylinder and spheres on its end-cap centres -->
    <collision>
      <origin xyz="-0.0405 0.0422 0.0216" rpy="-2.0271 -0.7107 1.0743"/>
      <geometry><cylinder length="0.1239" radius="0.0705"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.000085675 0.0000519 0.042288705" rpy="0 0 0"/>
      <geometry><sphere radius="0.0705"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.080914325 0.0843481 0.000911295" rpy="0 0 0"/>
      <geometry><sphere radius="0.0705"/></geometry>
    </collision>
  </link>

  <joint name="pan