<?xml version="1.0"?>
<!-- written by mbm robot fit-primitives from fetch.yaml -->
<robot name="fetch">
  <link name="base_link">
    <visual>
      <origin xyz="-0.006783 0.000157 0.01346" rpy="0 0 0"/>
      <geometry><box size="0.515436 0.439911 0.028919"/></geometry>
      <material name="base_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.000379 0 0.040378" rpy="0 0 0.000105"/>
      <geometry><box size="0.569536 0.522198 0.028919"/></geometry>
      <material name="base_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.000235 -1e-06 0.206375" rpy="0 0 0"/>
      <geometry><box size="0.57527 0.530285 0.307076"/></geometry>
      <material name="base_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.006783 0.000157 0.01346" rpy="0 0 0"/>
      <geometry><box size="0.515436 0.439911 0.028919"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.000379 0 0.040378" rpy="0 0 0.000105"/>
      <geometry><box size="0.569536 0.522198 0.028919"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.000235 -1e-06 0.206375" rpy="0 0 0"/>
      <geometry><box size="0.57527 0.530285 0.307076"/></geometry>
    </collision>
  </link>
  <link name="estop_link">
    <visual>
      <origin xyz="0.003248 -0.005031 0.010639" rpy="0.448436 0.28582 0.065606"/>
      <geometry><cylinder length="0.045358" radius="0.017"/></geometry>
      <material name="estop_link_colour"><color rgba="0.8 0 0 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.003248 -0.005031 0.010639" rpy="0.448436 0.28582 0.065606"/>
      <geometry><cylinder length="0.045358" radius="0.017"/></geometry>
    </collision>
  </link>
  <link name="l_wheel_link">
    <visual>
      <origin xyz="0 0 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.091501" radius="0.061326"/></geometry>
      <material name="l_wheel_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.091501" radius="0.061326"/></geometry>
    </collision>
  </link>
  <link name="laser_link">
    <visual>
      <origin xyz="-0.031641 0 0.053522" rpy="9.8e-05 0 0"/>
      <geometry><box size="0.033302 0.039702 0.01826"/></geometry>
      <material name="laser_link_colour"><color rgba="0.7922 0.8196 0.9333 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.028046 0.012002 0.035691" rpy="0 0 0.160687"/>
      <geometry><box size="0.002025 0.002406 0.0036"/></geometry>
      <material name="laser_link_colour"><color rgba="0.7922 0.8196 0.9333 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.031641 0 0.053522" rpy="9.8e-05 0 0"/>
      <geometry><box size="0.033302 0.039702 0.01826"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.028046 0.012002 0.035691" rpy="0 0 0.160687"/>
      <geometry><box size="0.002025 0.002406 0.0036"/></geometry>
    </collision>
  </link>
  <link name="r_wheel_link">
    <visual>
      <origin xyz="0 0 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.091501" radius="0.061326"/></geometry>
      <material name="r_wheel_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.091501" radius="0.061326"/></geometry>
    </collision>
  </link>
  <link name="torso_fixed_link">
    <visual>
      <origin xyz="-0.100176 0 0.212368" rpy="0 1e-06 0"/>
      <geometry><box size="0.138223 0.3127 0.463876"/></geometry>
      <material name="torso_fixed_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.100176 0 0.212368" rpy="0 1e-06 0"/>
      <geometry><box size="0.138223 0.3127 0.463876"/></geometry>
    </collision>
  </link>
  <link name="torso_lift_link">
    <visual>
      <origin xyz="-0.115279 0 0.287025" rpy="0 0 0"/>
      <geometry><box size="0.14187 0.341815 0.51905"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.015372 0 0.287025" rpy="0 0 0"/>
      <geometry><box size="0.061945 0.343678 0.519051"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.115021 -1.5e-05 0.572688" rpy="0 0 0"/>
      <geometry><box size="0.113104 0.322039 0.056276"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.022435 2e-06 0.574275" rpy="0 0 0"/>
      <geometry><box size="0.07607 0.32564 0.059451"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.032083 0.000627 0.272662" rpy="0 0 0"/>
      <geometry><box size="0.036968 0.310914 0.490326"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.032083 -0.001095 0.559912" rpy="0 0 0"/>
      <geometry><box size="0.036968 0.270853 0.088176"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.05706 0 0.233582" rpy="0 0 0"/>
      <geometry><box size="0.016987 0.106001 0.106003"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.05706 1e-06 0.539239" rpy="1e-05 0 0"/>
      <geometry><box size="0.016987 0.161859 0.129524"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.102018 0 0.232581" rpy="0 0 0"/>
      <geometry><box size="0.076931 0.106001 0.103999"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.102018 0 0.29258" rpy="0 0 0"/>
      <geometry><box size="0.076931 0.106 0.02"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.149117 -3.4e-05 0.241639" rpy="0.001482 0 0"/>
      <geometry><box size="0.021268 0.09787 0.121997"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.165174 3e-05 0.241638" rpy="0 0 0"/>
      <geometry><box size="0.014846 0.070339 0.121884"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.06949 3.1e-05 0.509603" rpy="0 0 0"/>
      <geometry><box size="0.011875 0.108085 0.064268"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.071402 0.00014 0.571869" rpy="2.7e-05 0 0"/>
      <geometry><box size="0.015699 0.158665 0.064267"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.094327 0.000288 0.581748" rpy="2.9e-05 0 0"/>
      <geometry><box size="0.034152 0.154168 0.04451"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.121724 0.000428 0.582723" rpy="0 0 0"/>
      <geometry><box size="0.024642 0.113932 0.042554"/></geometry>
      <material name="torso_lift_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.115279 0 0.287025" rpy="0 0 0"/>
      <geometry><box size="0.14187 0.341815 0.51905"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.015372 0 0.287025" rpy="0 0 0"/>
      <geometry><box size="0.061945 0.343678 0.519051"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.115021 -1.5e-05 0.572688" rpy="0 0 0"/>
      <geometry><box size="0.113104 0.322039 0.056276"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.022435 2e-06 0.574275" rpy="0 0 0"/>
      <geometry><box size="0.07607 0.32564 0.059451"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.032083 0.000627 0.272662" rpy="0 0 0"/>
      <geometry><box size="0.036968 0.310914 0.490326"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.032083 -0.001095 0.559912" rpy="0 0 0"/>
      <geometry><box size="0.036968 0.270853 0.088176"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05706 0 0.233582" rpy="0 0 0"/>
      <geometry><box size="0.016987 0.106001 0.106003"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05706 1e-06 0.539239" rpy="1e-05 0 0"/>
      <geometry><box size="0.016987 0.161859 0.129524"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.102018 0 0.232581" rpy="0 0 0"/>
      <geometry><box size="0.076931 0.106001 0.103999"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.102018 0 0.29258" rpy="0 0 0"/>
      <geometry><box size="0.076931 0.106 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.149117 -3.4e-05 0.241639" rpy="0.001482 0 0"/>
      <geometry><box size="0.021268 0.09787 0.121997"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.165174 3e-05 0.241638" rpy="0 0 0"/>
      <geometry><box size="0.014846 0.070339 0.121884"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.06949 3.1e-05 0.509603" rpy="0 0 0"/>
      <geometry><box size="0.011875 0.108085 0.064268"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.071402 0.00014 0.571869" rpy="2.7e-05 0 0"/>
      <geometry><box size="0.015699 0.158665 0.064267"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.094327 0.000288 0.581748" rpy="2.9e-05 0 0"/>
      <geometry><box size="0.034152 0.154168 0.04451"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.121724 0.000428 0.582723" rpy="0 0 0"/>
      <geometry><box size="0.024642 0.113932 0.042554"/></geometry>
    </collision>
  </link>
  <link name="bellows_link">
    <visual>
      <origin xyz="0.004969 0 -0.134904" rpy="0 0 0"/>
      <geometry><box size="0.078356 0.3008 0.328808"/></geometry>
      <material name="bellows_link_colour"><color rgba="0 0 0 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.004969 0 -0.134904" rpy="0 0 0"/>
      <geometry><box size="0.078356 0.3008 0.328808"/></geometry>
    </collision>
  </link>
  <link name="bellows_link2">
    <visual>
      <origin xyz="0.004969 0 -0.134904" rpy="0 0 0"/>
      <geometry><box size="0.078356 0.3008 0.328808"/></geometry>
      <material name="bellows_link2_colour"><color rgba="0 0 0 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.004969 0 -0.134904" rpy="0 0 0"/>
      <geometry><box size="0.078356 0.3008 0.328808"/></geometry>
    </collision>
  </link>
  <link name="head_pan_link">
    <visual>
      <origin xyz="0.036302 0 0.054999" rpy="0 0 0"/>
      <geometry><box size="0.324397 0.288006 0.118001"/></geometry>
      <material name="head_pan_link_colour"><color rgba="0.356 0.361 0.376 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.036302 0 0.054999" rpy="0 0 0"/>
      <geometry><box size="0.324397 0.288006 0.118001"/></geometry>
    </collision>
  </link>
  <link name="head_tilt_link">
    <visual>
      <origin xyz="5e-06 0 0" rpy="0 0 0"/>
      <geometry><box size="0.111922 0.212 0.112001"/></geometry>
      <material name="head_tilt_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <collision>
      <origin xyz="5e-06 0 0" rpy="0 0 0"/>
      <geometry><box size="0.111922 0.212 0.112001"/></geometry>
    </collision>
  </link>
  <link name="head_camera_link">
  </link>
  <link name="head_camera_depth_frame">
  </link>
  <link name="head_camera_depth_optical_frame">
  </link>
  <link name="head_camera_rgb_frame">
  </link>
  <link name="head_camera_rgb_optical_frame">
  </link>
  <link name="shoulder_pan_link">
    <visual>
      <origin xyz="0.011277 -0.00344 0.025097" rpy="-0.000447 -0.233699 -0.303705"/>
      <geometry><box size="0.159937 0.105984 0.162836"/></geometry>
      <material name="shoulder_pan_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.120054 -0.049941 0.059173" rpy="0 -0.237043 0"/>
      <geometry><box size="0.11671 0.051119 0.147666"/></geometry>
      <material name="shoulder_pan_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.128391 -0.000822 0.061691" rpy="0 -0.247755 0"/>
      <geometry><box size="0.099881 0.051119 0.146413"/></geometry>
      <material name="shoulder_pan_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.011277 -0.00344 0.025097" rpy="-0.000447 -0.233699 -0.303705"/>
      <geometry><box size="0.159937 0.105984 0.162836"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.120054 -0.049941 0.059173" rpy="0 -0.237043 0"/>
      <geometry><box size="0.11671 0.051119 0.147666"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.128391 -0.000822 0.061691" rpy="0 -0.247755 0"/>
      <geometry><box size="0.099881 0.051119 0.146413"/></geometry>
    </collision>
  </link>
  <link name="shoulder_lift_link">
    <visual>
      <origin xyz="0.024386 -0.013203 -0.04829" rpy="0.67022 0.071333 -0.089676"/>
      <geometry><box size="0.043179 0.003529 0.013253"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.024387 -0.0132 0.048295" rpy="-0.670206 -0.071103 -0.089859"/>
      <geometry><box size="0.04318 0.003529 0.013253"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.010693 -0.017724 -0.000126" rpy="0 -0.008514 -0.282669"/>
      <geometry><box size="0.074979 0.009038 0.078486"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.01853 -0.015132 0" rpy="0 0 -0.238571"/>
      <geometry><box size="0.05713 0.006748 0.0954"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.052459 0.032632 0" rpy="0 0 0"/>
      <geometry><box size="0.017083 0.077736 0.080583"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.037377 0.030442 0" rpy="0 0 0"/>
      <geometry><box size="0.017083 0.082116 0.10607"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.007459 -0.006853 0" rpy="0 0 0"/>
      <geometry><box size="0.07659 0.010143 0.118715"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.007459 0.033859 0" rpy="0 0 0"/>
      <geometry><box size="0.07659 0.075282 0.121343"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.071269 -0.038982 0" rpy="0 0 0"/>
      <geometry><box size="0.025316 0.008773 0.063084"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.06384 -0.030517 0" rpy="0 0 0"/>
      <geometry><box size="0.040174 0.012159 0.090402"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.06384 -0.015844 0" rpy="0 0 0"/>
      <geometry><box size="0.040174 0.021188 0.114673"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.06384 0.032125 0" rpy="0 0 0"/>
      <geometry><box size="0.040174 0.078751 0.117726"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.089608 0.01455 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.015361" radius="0.062066"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.102969 0.010615 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.015361" radius="0.061745"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.125237 0.007747 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.033176" radius="0.060748"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.156412 0.003706 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.033176" radius="0.056707"/></geometry>
      <material name="shoulder_lift_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.024386 -0.013203 -0.04829" rpy="0.67022 0.071333 -0.089676"/>
      <geometry><box size="0.043179 0.003529 0.013253"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.024387 -0.0132 0.048295" rpy="-0.670206 -0.071103 -0.089859"/>
      <geometry><box size="0.04318 0.003529 0.013253"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.010693 -0.017724 -0.000126" rpy="0 -0.008514 -0.282669"/>
      <geometry><box size="0.074979 0.009038 0.078486"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.01853 -0.015132 0" rpy="0 0 -0.238571"/>
      <geometry><box size="0.05713 0.006748 0.0954"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.052459 0.032632 0" rpy="0 0 0"/>
      <geometry><box size="0.017083 0.077736 0.080583"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.037377 0.030442 0" rpy="0 0 0"/>
      <geometry><box size="0.017083 0.082116 0.10607"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.007459 -0.006853 0" rpy="0 0 0"/>
      <geometry><box size="0.07659 0.010143 0.118715"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.007459 0.033859 0" rpy="0 0 0"/>
      <geometry><box size="0.07659 0.075282 0.121343"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.071269 -0.038982 0" rpy="0 0 0"/>
      <geometry><box size="0.025316 0.008773 0.063084"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.06384 -0.030517 0" rpy="0 0 0"/>
      <geometry><box size="0.040174 0.012159 0.090402"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.06384 -0.015844 0" rpy="0 0 0"/>
      <geometry><box size="0.040174 0.021188 0.114673"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.06384 0.032125 0" rpy="0 0 0"/>
      <geometry><box size="0.040174 0.078751 0.117726"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.089608 0.01455 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.015361" radius="0.062066"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.102969 0.010615 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.015361" radius="0.061745"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.125237 0.007747 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.033176" radius="0.060748"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.156412 0.003706 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.033176" radius="0.056707"/></geometry>
    </collision>
  </link>
  <link name="upperarm_roll_link">
    <visual>
      <origin xyz="-0.00285 -0.009132 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.0923" radius="0.062132"/></geometry>
      <material name="upperarm_roll_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.06165 -0.014061 0" rpy="0 0 0"/>
      <geometry><box size="0.0407 0.112815 0.106001"/></geometry>
      <material name="upperarm_roll_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.133 -0.029985 0" rpy="0 0 0"/>
      <geometry><box size="0.106001 0.08303 0.106001"/></geometry>
      <material name="upperarm_roll_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.11812 0.020658 0" rpy="0 0 0"/>
      <geometry><box size="0.07624 0.022258 0.099902"/></geometry>
      <material name="upperarm_roll_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.00285 -0.009132 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.0923" radius="0.062132"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.06165 -0.014061 0" rpy="0 0 0"/>
      <geometry><box size="0.0407 0.112815 0.106001"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.133 -0.029985 0" rpy="0 0 0"/>
      <geometry><box size="0.106001 0.08303 0.106001"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.11812 0.020658 0" rpy="0 0 0"/>
      <geometry><box size="0.07624 0.022258 0.099902"/></geometry>
    </collision>
  </link>
  <link name="elbow_flex_link">
    <visual>
      <origin xyz="0.057112 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.219777" radius="0.018002"/></geometry>
      <material name="elbow_flex_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.006529 0.020876 0" rpy="0 0 0"/>
      <geometry><box size="0.092943 0.101249 0.105904"/></geometry>
      <material name="elbow_flex_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.102471 0.00925 0" rpy="0 0 0"/>
      <geometry><box size="0.129058 0.124501 0.106001"/></geometry>
      <material name="elbow_flex_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.057112 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.219777" radius="0.018002"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.006529 0.020876 0" rpy="0 0 0"/>
      <geometry><box size="0.092943 0.101249 0.105904"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.102471 0.00925 0" rpy="0 0 0"/>
      <geometry><box size="0.129058 0.124501 0.106001"/></geometry>
    </collision>
  </link>
  <link name="forearm_roll_link">
    <visual>
      <origin xyz="0.068101 -0.01933 8e-06" rpy="0.000844 0.000131 -0.556604"/>
      <geometry><box size="0.247352 0.057695 0.106002"/></geometry>
      <material name="forearm_roll_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.003096 -0.041346 -4.3e-05" rpy="0.000873 0.000572 -0.579952"/>
      <geometry><box size="0.122787 0.058289 0.10594"/></geometry>
      <material name="forearm_roll_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.088741 -0.080962 -0.000443" rpy="0.001739 0.011894 -0.507447"/>
      <geometry><box size="0.070917 0.035782 0.105442"/></geometry>
      <material name="forearm_roll_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.068101 -0.01933 8e-06" rpy="0.000844 0.000131 -0.556604"/>
      <geometry><box size="0.247352 0.057695 0.106002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.003096 -0.041346 -4.3e-05" rpy="0.000873 0.000572 -0.579952"/>
      <geometry><box size="0.122787 0.058289 0.10594"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.088741 -0.080962 -0.000443" rpy="0.001739 0.011894 -0.507447"/>
      <geometry><box size="0.070917 0.035782 0.105442"/></geometry>
    </collision>
  </link>
  <link name="wrist_flex_link">
    <visual>
      <origin xyz="0 0.0065 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.123001" radius="0.054002"/></geometry>
      <material name="wrist_flex_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.022609 0.004066 -0.051236" rpy="0 -0.415581 0"/>
      <geometry><box size="0.025227 0.116666 0.010579"/></geometry>
      <material name="wrist_flex_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.022609 0.00409 0.051236" rpy="-7e-06 0.415579 -3e-06"/>
      <geometry><box size="0.025227 0.116517 0.010579"/></geometry>
      <material name="wrist_flex_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.074001 0.005628 1e-06" rpy="0.000246 0 0"/>
      <geometry><box size="0.086999 0.121062 0.106"/></geometry>
      <material name="wrist_flex_link_colour"><color rgba="0.086 0.506 0.767 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.0065 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.123001" radius="0.054002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.022609 0.004066 -0.051236" rpy="0 -0.415581 0"/>
      <geometry><box size="0.025227 0.116666 0.010579"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.022609 0.00409 0.051236" rpy="-7e-06 0.415579 -3e-06"/>
      <geometry><box size="0.025227 0.116517 0.010579"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.074001 0.005628 1e-06" rpy="0.000246 0 0"/>
      <geometry><box size="0.086999 0.121062 0.106"/></geometry>
    </collision>
  </link>
  <link name="wrist_roll_link">
    <visual>
      <origin xyz="-0.00175 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.044501" radius="0.053001"/></geometry>
      <material name="wrist_roll_link_colour"><color rgba="1 1 1 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.00175 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder length="0.044501" radius="0.053001"/></geometry>
    </collision>
  </link>
  <link name="gripper_link">
    <visual>
      <origin xyz="-0.093 0 -0.000129" rpy="0 0 0"/>
      <geometry><box size="0.12395 0.128076 0.081459"/></geometry>
      <material name="gripper_link_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.093 0 -0.000129" rpy="0 0 0"/>
      <geometry><box size="0.12395 0.128076 0.081459"/></geometry>
    </collision>
  </link>
  <link name="l_gripper_finger_link">
    <visual>
      <origin xyz="0.001 0.008575 0" rpy="0 0 0"/>
      <geometry><box size="0.062 0.016301 0.028301"/></geometry>
      <material name="l_gripper_finger_link_colour"><color rgba="0.356 0.361 0.376 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.001 0.008575 0" rpy="0 0 0"/>
      <geometry><box size="0.062 0.016301 0.028301"/></geometry>
    </collision>
  </link>
  <link name="r_gripper_finger_link">
    <visual>
      <origin xyz="0.001 -0.008575 0" rpy="0 0 0"/>
      <geometry><box size="0.062 0.016301 0.028301"/></geometry>
      <material name="r_gripper_finger_link_colour"><color rgba="0.356 0.361 0.376 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.001 -0.008575 0" rpy="0 0 0"/>
      <geometry><box size="0.062 0.016301 0.028301"/></geometry>
    </collision>
  </link>
  <joint name="estop_joint" type="fixed">
    <parent link="base_link"/>
    <child link="estop_link"/>
    <origin xyz="-0.12465 0.23892 0.31127" rpy="1.5708000000000002 0 0"/>
  </joint>
  <joint name="l_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="l_wheel_link"/>
    <origin xyz="0.0012914 0.18738 0.055325" rpy="-6.123e-17 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="8.85" velocity="17.4"/>
  </joint>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser_link"/>
    <origin xyz="0.235 0 0.2878" rpy="-3.1415926535895866 0 0"/>
  </joint>
  <joint name="r_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="r_wheel_link"/>
    <origin xyz="0.0012914 -0.18738 0.055325" rpy="-6.123e-17 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="8.85" velocity="17.4"/>
  </joint>
  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_link"/>
    <origin xyz="-0.086875 0 0.377425" rpy="-6.12303176911189e-17 0 0"/>
  </joint>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.086875 0 0.37743" rpy="-6.123e-17 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.38615" effort="450" velocity="0.1"/>
  </joint>
  <joint name="bellows_joint" type="prismatic">
    <parent link="torso_lift_link"/>
    <child link="bellows_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.4" effort="5" velocity="0.1"/>
  </joint>
  <joint name="bellows_joint2" type="fixed">
    <parent link="torso_lift_link"/>
    <child link="bellows_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
    <origin xyz="0.053125 0 0.603001417713939" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="0.32" velocity="1.57"/>
  </joint>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0.14253 0 0.057999" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.76" upper="1.45" effort="0.68" velocity="1.57"/>
  </joint>
  <joint name="head_camera_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="head_camera_link"/>
    <origin xyz="0.055 0 0.0225" rpy="0 0 0"/>
  </joint>
  <joint name="head_camera_depth_joint" type="fixed">
    <parent link="head_camera_link"/>
    <child link="head_camera_depth_frame"/>
    <origin xyz="0 0.045 0" rpy="0 0 0"/>
  </joint>
  <joint name="head_camera_depth_optical_joint" type="fixed">
    <parent link="head_camera_depth_frame"/>
    <child link="head_camera_depth_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.57079632679 -5.551115123125783e-17 -1.57079632679"/>
  </joint>
  <joint name="head_camera_rgb_joint" type="fixed">
    <parent link="head_camera_link"/>
    <child link="head_camera_rgb_frame"/>
    <origin xyz="0 0.02 0" rpy="0 0 0"/>
  </joint>
  <joint name="head_camera_rgb_optical_joint" type="fixed">
    <parent link="head_camera_rgb_frame"/>
    <child link="head_camera_rgb_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.57079632679 -5.551115123125783e-17 -1.57079632679"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="shoulder_pan_link"/>
    <origin xyz="0.119525 0 0.34858" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6056" upper="1.6056" effort="33.82" velocity="1.256"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_pan_link"/>
    <child link="shoulder_lift_link"/>
    <origin xyz="0.117 0 0.0599999999999999" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.221" upper="1.518" effort="131.76" velocity="1"/>
  </joint>
  <joint name="upperarm_roll_joint" type="continuous">
    <parent link="shoulder_lift_link"/>
    <child link="upperarm_roll_link"/>
    <origin xyz="0.219 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="76.94" velocity="1.57"/>
  </joint>
  <joint name="elbow_flex_joint" type="revolute">
    <parent link="upperarm_roll_link"/>
    <child link="elbow_flex_link"/>
    <origin xyz="0.133 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.251" upper="2.251" effort="66.18" velocity="1.5"/>
  </joint>
  <joint name="forearm_roll_joint" type="continuous">
    <parent link="elbow_flex_link"/>
    <child link="forearm_roll_link"/>
    <origin xyz="0.197 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="29.35" velocity="1.57"/>
  </joint>
  <joint name="wrist_flex_joint" type="revolute">
    <parent link="forearm_roll_link"/>
    <child link="wrist_flex_link"/>
    <origin xyz="0.1245 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.16" upper="2.16" effort="25.7" velocity="2.26"/>
  </joint>
  <joint name="wrist_roll_joint" type="continuous">
    <parent link="wrist_flex_link"/>
    <child link="wrist_roll_link"/>
    <origin xyz="0.1385 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="7.36" velocity="2.26"/>
  </joint>
  <joint name="gripper_axis" type="fixed">
    <parent link="wrist_roll_link"/>
    <child link="gripper_link"/>
    <origin xyz="0.16645 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="l_gripper_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="l_gripper_finger_link"/>
    <origin xyz="0 -0.015425 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.05" effort="60" velocity="0.05"/>
  </joint>
  <joint name="r_gripper_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="r_gripper_finger_link"/>
    <origin xyz="0 0.015425 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.05" effort="60" velocity="0.05"/>
  </joint>
</robot>
