<?xml version="1.0"?>
<!-- mbm's table with bars, an articulated scene (the original MotionBenchMaker's scene URDF
     format): a two-level table 2 m wide (two boards between two side panels) and, in front of
     its lower level, two pairs of vertical bars that slide sideways. mbm makes each link with
     collision geometry an object named after the link (queries name `shelves`; the variation
     moves `left_bars` and `right_bars`) and draws the bars' joints uniformly until the links
     are collision-free.
     Frames, link names and joints (origins, axes, limits) are the original's; its meshes are
     modelled here with boxes and cylinders that cover them, their bounds measured on the
     meshes and rounded outward to the millimetre (docs/ENVIRONMENTS.md gives the fit).
     Frame: x away from the robot, z up, the floor near z = 0; metres. An object's pose, for
     queries, is its first collision shape's (as for any mbm scene object), so each link's
     first shape is the one its queries are written against. No visual elements. -->
<robot name="table_bars">
  <link name="root"/>
  <!-- The table: boards 2 m wide, the top one (x -0.061..1.241, z 0.851..0.909) deeper than
       the middle one (x 0.241..1.218, z 0.479..0.538), so that the bars stand under the top
       board in front of the middle one; the side panels at y = -0.97 and 0.97. -->
  <link name="shelves">
    <collision>  <!-- top board; first: the query frame -->
      <origin xyz="0.59 0 0.88" rpy="0 0 0"/>
      <geometry><box size="1.302 2 0.058"/></geometry>
    </collision>
    <collision>  <!-- middle board -->
      <origin xyz="0.7295 0 0.5085" rpy="0 0 0"/>
      <geometry><box size="0.977 2 0.059"/></geometry>
    </collision>
    <collision>  <!-- left side panel (+y) -->
      <origin xyz="0.7355 0.9735 0.4145" rpy="0 0 0"/>
      <geometry><box size="1.005 0.061 0.977"/></geometry>
    </collision>
    <collision>  <!-- right side panel (-y) -->
      <origin xyz="0.7355 -0.9685 0.4145" rpy="0 0 0"/>
      <geometry><box size="1.005 0.061 0.977"/></geometry>
    </collision>
  </link>
  <joint name="shelves_connector" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="root"/>
    <child link="shelves"/>
  </joint>
  <!-- Each pair of bars: two vertical cylinders, 3.6 cm radius, from the floor to the top
       board (z -0.007..0.898), 0.34 m and 0.43 m to the side of the middle; the left pair
       slides outwards (+y) by up to 0.35 m, the right pair outwards (-y). -->
  <link name="right_bars">
    <collision>  <!-- front bar -->
      <origin xyz="0.0172 -0.345 0.4455" rpy="0 0 0"/>
      <geometry><cylinder radius="0.036" length="0.905"/></geometry>
    </collision>
    <collision>  <!-- rear bar -->
      <origin xyz="0.1402 -0.4301 0.4455" rpy="0 0 0"/>
      <geometry><cylinder radius="0.036" length="0.905"/></geometry>
    </collision>
  </link>
  <joint name="right_bars_joint" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="shelves"/>
    <child link="right_bars"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.35" upper="0" effort="0.32" velocity="1.57"/>
  </joint>
  <link name="left_bars">
    <collision>  <!-- front bar -->
      <origin xyz="0.0172 0.345 0.4455" rpy="0 0 0"/>
      <geometry><cylinder radius="0.036" length="0.905"/></geometry>
    </collision>
    <collision>  <!-- rear bar -->
      <origin xyz="0.1454 0.4301 0.4455" rpy="0 0 0"/>
      <geometry><cylinder radius="0.036" length="0.905"/></geometry>
    </collision>
  </link>
  <joint name="left_bars_joint" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="shelves"/>
    <child link="left_bars"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.35" effort="0.32" velocity="1.57"/>
  </joint>
</robot>
