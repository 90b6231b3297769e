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

  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="2.871" effort="12"/>
    <safety_controller soft_lower_limit="-2.8973" soft_upper_limit="2.8973" k_position="100.0" k_velocity="40.0"/>
  </joint>
  <link name="panda_link5">
    <visual>
      <origin xyz="0.0007 0.0328 -0.1389" rpy="-0.2106 -0.014 -0.0654"/>
      <geometry><box size="0.1118 0.1354 0.2737"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.0001 0.0641 -0.0017" rpy="-1.570796326794897 0 0"/>
      <geometry><cylinder length="0.1337" radius="0.0551"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0.0007 0.0328 -0.1389" rpy="-0.2106 -0.014 -0.0654"/>
      <geometry><box size="0.1118 0.1354 0.2737"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0001 0.0641 -0.0017" rpy="-1.570796326794897 0 0"/>
      <geometry><cylinder length="0.1337" radius="0.0551"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0873" upper="3.8223" velocity="2.871" effort="12"/>
    <safety_controller soft_lower_limit="-0.0175" soft_upper_limit="3.7525" k_position="100.0" k_velocity="40.0"/>
  </joint>
  <link name="panda_link6">
    <visual>
      <origin xyz="0.0421 0.0019 0.0102" rpy="0 0.221 0"/>
      <geometry><box size="0.1844 0.1086 0.0904"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.0655 0.0684 0.0054" rpy="0 0.2328 0"/>
      <geometry><box size="0.1252 0.0287 0.0809"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0.0421 0.0019 0.0102" rpy="0 0.221 0"/>
      <geometry><box size="0.1844 0.1086 0.0904"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0655 0.0684 0.0054" rpy="0 0.2328 0"/>
      <geometry><box size="0.1252 0.0287 0.0809"/></geometry>
    </collision>
  </link>

  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="2.871" effort="12"/>
    <safety_controller soft_lower_limit="-2.8973" soft_upper_limit="2.8973" k_position="100.0" k_velocity="40.0"/>
  </joint>
  <link name="panda_link7">
    <visual>
      <origin xyz="-0.0018 -0.0019 0.0794" rpy="0 0 0"/>
      <geometry><cylinder length="0.0569" radius="0.0525"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <visual>
      <origin xyz="0.0283 0.0283 0.0794" rpy="0 0 -0.785398163397448"/>
      <geometry><box size="0.0816 0.0221 0.0569"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <visual>
      <origin xyz="0.0407 0.0407 0.0792" rpy="0 0 -0.785398163397448"/>
      <geometry><box size="0.0751 0.0172 0.0494"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <visual>
      <origin xyz="0.0541 0.0541 0.0822" rpy="0 0 -0.785398163397448"/>
      <geometry><box size="0.0703 0.0251 0.0372"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <collision>
      <origin xyz="-0.0018 -0.0019 0.0794" rpy="0 0 0"/>
      <geometry><cylinder length="0.0569" radius="0.0525"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0283 0.0283 0.0794" rpy="0 0 -0.785398163397448"/>
      <geometry><box size="0.0816 0.0221 0.0569"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0407 0.0407 0.0792" rpy="0 0 -0.785398163397448"/>
      <geometry><box size="0.0751 0.0172 0.0494"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0541 0.0541 0.0822" rpy="0 0 -0.785398163397448"/>
      <geometry><box size="0.0703 0.0251 0.0372"/></geometry>
    </collision>
  </link>

  <!-- The flange frame, 0.107 m along joint 7's axis. -->
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
    <axis xyz="0 0 0"/>
  </joint>
  <link name="panda_link8"/>

  <!-- The gripper sits on the flange turned by -45 degrees. -->
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.785398163397"/>
  </joint>
  <link name="panda_hand">
    <visual>
      <origin xyz="0 -0.0359 -0.0204" rpy="0 0 0"/>
      <geometry><box size="0.0353 0.1316 0.0131"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <visual>
      <origin xyz="0 -0.0026 0.0072" rpy="0 0 0"/>
      <geometry><box size="0.0653 0.2048 0.0463"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <visual>
      <origin xyz="0 -0.001 0.0476" rpy="0 0 0"/>
      <geometry><box size="0.0537 0.2049 0.0389"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <collision>
      <origin xyz="0 -0.0359 -0.0204" rpy="0 0 0"/>
      <geometry><box size="0.0353 0.1316 0.0131"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0026 0.0072" rpy="0 0 0"/>
      <geometry><box size="0.0653 0.2048 0.0463"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.001 0.0476" rpy="0 0 0"/>
      <geometry><box size="0.0537 0.2049 0.0389"/></geometry>
    </collision>
  </link>

  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.2" effort="20"/>
  </joint>
  <link name="panda_leftfinger">
    <visual>
      <origin xyz="0 0.0127 0.0269" rpy="0.071 0 0"/>
      <geometry><box size="0.023 0.0261 0.0574"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0.0127 0.0269" rpy="0.071 0 0"/>
      <geometry><box size="0.023 0.0261 0.0574"/></geometry>
    </collision>
  </link>

  <!-- The right finger opens the other way and always mirrors the left one. -->
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.2" effort="20"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
  <link name="panda_rightfinger">
    <visual>
      <origin xyz="0 -0.0127 0.0269" rpy="0.071 0 3.141592653589793"/>
      <geometry><box size="0.023 0.0261 0.0574"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <collision>
      <origin xyz="0 -0.0127 0.0269" rpy="0.071 0 3.141592653589793"/>
      <geometry><box size="0.023 0.0261 0.0574"/></geometry>
    </collision>
  </link>
</robot>
