<?xml version="1.0"?>
<!-- mbm's kitchen, an articulated scene (the original MotionBenchMaker's scene URDF format):
     a wall cupboard with two doors above a dishwasher with a door and a counter with a sink.
     mbm makes each link with collision geometry an object named after the link (queries
     name `cupboard` and `kitchen_counter`) and draws the three doors' joints uniformly
     until the links are collision-free.
     Frames, link names and joints (origins, axes, limits) are the original's; its meshes are
     modelled here with boxes and cylinders that cover them, their bounds measured on the
     meshes and rounded outward to the millimetre (docs/ENVIRONMENTS.md gives the fit).
     Kitchen frame: x away from the robot (the units' fronts face -x), z up, the floor at
     z = 0; metres, radians. An object's pose, for queries, is its first collision shape's
     (as for any mbm scene object), so each link's first shape is the one its queries are
     written against. No visual elements: collision geometry is all mbm reads. -->
<robot name="kitchen">
  <link name="root"/>
  <!-- The wall cupboard: an open-front cabinet with one shelf, x 0.453..1.174,
       y -1.147..0.547, z 1.321..2.047; inside x < 1.045, y -1.031..0.430, z 1.371..1.996. -->
  <link name="cupboard">
    <collision>  <!-- bottom board, the full footprint; first: the query frame -->
      <origin xyz="0.8135 -0.3 1.346" rpy="0 0 0"/>
      <geometry><box size="0.721 1.694 0.05"/></geometry>
    </collision>
    <collision>  <!-- back wall -->
      <origin xyz="1.1095 -0.3 1.709" rpy="0 0 0"/>
      <geometry><box size="0.129 1.694 0.676"/></geometry>
    </collision>
    <collision>  <!-- right side wall (-y) -->
      <origin xyz="0.749 -1.089 1.709" rpy="0 0 0"/>
      <geometry><box size="0.592 0.116 0.676"/></geometry>
    </collision>
    <collision>  <!-- left side wall (+y) -->
      <origin xyz="0.749 0.4885 1.709" rpy="0 0 0"/>
      <geometry><box size="0.592 0.117 0.676"/></geometry>
    </collision>
    <collision>  <!-- top board -->
      <origin xyz="0.749 -0.3005 2.0215" rpy="0 0 0"/>
      <geometry><box size="0.592 1.461 0.051"/></geometry>
    </collision>
    <collision>  <!-- shelf, set back 4 cm from the front -->
      <origin xyz="0.77 -0.3005 1.675" rpy="0 0 0"/>
      <geometry><box size="0.55 1.461 0.062"/></geometry>
    </collision>
  </link>
  <joint name="cupboard_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="root"/>
    <child link="cupboard"/>
  </joint>
  <!-- The cupboard's doors, 0.845 m wide, hinged on vertical axes at its front corners:
       closed at 0, the left one opens to -3.14 rad, the right one to 3.14. -->
  <link name="cupboard_door_l">
    <collision>  <!-- panel, hinged at its +y edge -->
      <origin xyz="-0.003 -0.422 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.846 0.726"/></geometry>
    </collision>
    <collision>  <!-- knob, a disc on the front face -->
      <origin xyz="-0.0275 -0.7747 0.001" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.039" length="0.033"/></geometry>
    </collision>
  </link>
  <joint name="cupboard_door_l_joint" type="revolute">
    <origin xyz="0.44637 0.54793 1.6839" rpy="0 0 0"/>
    <parent link="cupboard"/>
    <child link="cupboard_door_l"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="0" effort="0.32" velocity="1.57"/>
  </joint>
  <link name="cupboard_door_r">
    <collision>  <!-- panel, hinged at its -y edge -->
      <origin xyz="0.003 0.422 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.846 0.726"/></geometry>
    </collision>
    <collision>  <!-- knob -->
      <origin xyz="-0.033 0.7525 0.001" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.039" length="0.032"/></geometry>
    </collision>
  </link>
  <joint name="cupboard_door_r_joint" type="revolute">
    <origin xyz="0.44637 -1.1497 1.6839" rpy="0 0 0"/>
    <parent link="cupboard"/>
    <child link="cupboard_door_r"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.14" effort="0.32" velocity="1.57"/>
  </joint>
  <!-- The floor units: a dishwasher (an open-front box with a rack, y -1.143..-0.314) and
       a counter with a sink (y -0.320..1.318), both 0.88 m tall, x 0.348..1.177. -->
  <link name="kitchen_counter">
    <collision>  <!-- dishwasher: bottom, the full footprint; first: the query frame -->
      <origin xyz="0.7625 -0.7285 0.0405" rpy="0 0 0"/>
      <geometry><box size="0.829 0.829 0.071"/></geometry>
    </collision>
    <collision>  <!-- dishwasher: back wall -->
      <origin xyz="1.0565 -0.7285 0.4785" rpy="0 0 0"/>
      <geometry><box size="0.241 0.829 0.805"/></geometry>
    </collision>
    <collision>  <!-- dishwasher: top -->
      <origin xyz="0.642 -0.7285 0.813" rpy="0 0 0"/>
      <geometry><box size="0.588 0.829 0.136"/></geometry>
    </collision>
    <collision>  <!-- dishwasher: right side wall (-y) -->
      <origin xyz="0.642 -1.1095 0.4105" rpy="0 0 0"/>
      <geometry><box size="0.588 0.067 0.669"/></geometry>
    </collision>
    <collision>  <!-- dishwasher: left side wall (+y) -->
      <origin xyz="0.642 -0.3475 0.4105" rpy="0 0 0"/>
      <geometry><box size="0.588 0.067 0.669"/></geometry>
    </collision>
    <collision>  <!-- dishwasher: rack, 0.36 m above the bottom -->
      <origin xyz="0.6465 -0.7285 0.463" rpy="0 0 0"/>
      <geometry><box size="0.579 0.695 0.056"/></geometry>
    </collision>
    <collision>  <!-- counter: the block below the sink -->
      <origin xyz="0.765 0.499 0.3435" rpy="0 0 0"/>
      <geometry><box size="0.818 1.638 0.677"/></geometry>
    </collision>
    <collision>  <!-- counter: worktop in front of the sink -->
      <origin xyz="0.4625 0.499 0.78" rpy="0 0 0"/>
      <geometry><box size="0.213 1.638 0.196"/></geometry>
    </collision>
    <collision>  <!-- counter: worktop behind the sink -->
      <origin xyz="1.0675 0.499 0.78" rpy="0 0 0"/>
      <geometry><box size="0.213 1.638 0.196"/></geometry>
    </collision>
    <collision>  <!-- counter: worktop right of the sink -->
      <origin xyz="0.765 -0.211 0.78" rpy="0 0 0"/>
      <geometry><box size="0.392 0.218 0.196"/></geometry>
    </collision>
    <collision>  <!-- counter: worktop left of the sink -->
      <origin xyz="0.765 0.8835 0.78" rpy="0 0 0"/>
      <geometry><box size="0.392 0.869 0.196"/></geometry>
    </collision>
  </link>
  <joint name="kitchen_counter_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="root"/>
    <child link="kitchen_counter"/>
  </joint>
  <!-- The dishwasher's door, hinged at its bottom edge on a y axis: closed (upright) at 0,
       folded down towards the robot at -1.57 rad. Its parent is the cupboard, as in the
       original (both are fixed to the root). -->
  <link name="dishwasher_door">
    <collision>  <!-- door panel, hinged at its bottom edge -->
      <origin xyz="-0.0025 0 0.415" rpy="0 0 0"/>
      <geometry><box size="0.049 0.828 0.832"/></geometry>
    </collision>
  </link>
  <joint name="dishwasher_door_joint" type="revolute">
    <origin xyz="0.33637 -0.72851 0.030766" rpy="0 0 0"/>
    <parent link="cupboard"/>
    <child link="dishwasher_door"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="0" effort="0.32" velocity="1.57"/>
  </joint>
</robot>
