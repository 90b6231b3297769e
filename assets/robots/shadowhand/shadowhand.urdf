<?xml version="1.0"?>
<!-- written by mbm robot fit-primitives from shadowhand.yaml -->
<robot name="shadowhand">
  <link name="calib_kuka_arm_base_link">
    <visual>
      <origin xyz="0 0 0.011797" rpy="0 0 0"/>
      <geometry><cylinder length="0.025723" radius="0.081041"/></geometry>
      <material name="calib_kuka_arm_base_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -2e-06 0.03552" rpy="0 0 0"/>
      <geometry><cylinder length="0.025723" radius="0.072866"/></geometry>
      <material name="calib_kuka_arm_base_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -2.9e-05 0.082964" rpy="0 0 0"/>
      <geometry><cylinder length="0.073167" radius="0.067036"/></geometry>
      <material name="calib_kuka_arm_base_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.011797" rpy="0 0 0"/>
      <geometry><cylinder length="0.025723" radius="0.081041"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -2e-06 0.03552" rpy="0 0 0"/>
      <geometry><cylinder length="0.025723" radius="0.072866"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -2.9e-05 0.082964" rpy="0 0 0"/>
      <geometry><cylinder length="0.073167" radius="0.067036"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_1_link">
    <visual>
      <origin xyz="0 0.053859 0.2" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.126495" radius="0.062002"/></geometry>
      <material name="kuka_arm_1_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.000216 0.076235 0.11476" rpy="-0.266667 0.002567 0.000827"/>
      <geometry><box size="0.103336 0.02654 0.101641"/></geometry>
      <material name="kuka_arm_1_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-8e-06 0.03724 0.142922" rpy="-0.290989 0.00046 0.001524"/>
      <geometry><box size="0.12598 0.070558 0.125768"/></geometry>
      <material name="kuka_arm_1_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-5e-06 0.004202 0.053503" rpy="-0.124566 0.006032 -0.000376"/>
      <geometry><cylinder length="0.107303" radius="0.062526"/></geometry>
      <material name="kuka_arm_1_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.053859 0.2" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.126495" radius="0.062002"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.000216 0.076235 0.11476" rpy="-0.266667 0.002567 0.000827"/>
      <geometry><box size="0.103336 0.02654 0.101641"/></geometry>
    </collision>
    <collision>
      <origin xyz="-8e-06 0.03724 0.142922" rpy="-0.290989 0.00046 0.001524"/>
      <geometry><box size="0.12598 0.070558 0.125768"/></geometry>
    </collision>
    <collision>
      <origin xyz="-5e-06 0.004202 0.053503" rpy="-0.124566 0.006032 -0.000376"/>
      <geometry><cylinder length="0.107303" radius="0.062526"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_2_link">
    <visual>
      <origin xyz="0 -0.062013 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.109482" radius="0.062002"/></geometry>
      <material name="kuka_arm_2_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.001492 -0.072063 0.085534" rpy="-0.33189 -0.017823 -0.006471"/>
      <geometry><box size="0.1073 0.02992 0.108204"/></geometry>
      <material name="kuka_arm_2_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-5e-06 -0.033272 0.05733" rpy="-0.343097 -0.004035 -0.011294"/>
      <geometry><box size="0.12606 0.067254 0.128155"/></geometry>
      <material name="kuka_arm_2_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.000145 -0.002809 0.156557" rpy="-0.094271 -0.006044 0.000285"/>
      <geometry><cylinder length="0.117344" radius="0.06283"/></geometry>
      <material name="kuka_arm_2_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.062013 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.109482" radius="0.062002"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.001492 -0.072063 0.085534" rpy="-0.33189 -0.017823 -0.006471"/>
      <geometry><box size="0.1073 0.02992 0.108204"/></geometry>
    </collision>
    <collision>
      <origin xyz="-5e-06 -0.033272 0.05733" rpy="-0.343097 -0.004035 -0.011294"/>
      <geometry><box size="0.12606 0.067254 0.128155"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.000145 -0.002809 0.156557" rpy="-0.094271 -0.006044 0.000285"/>
      <geometry><cylinder length="0.117344" radius="0.06283"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_3_link">
    <visual>
      <origin xyz="0 -0.053859 0.2" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.126495" radius="0.062002"/></geometry>
      <material name="kuka_arm_3_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.000131 -0.004245 0.05367" rpy="0.125265 -0.002861 -0.000179"/>
      <geometry><cylinder length="0.107727" radius="0.062531"/></geometry>
      <material name="kuka_arm_3_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -0.046753 0.139401" rpy="0.36731 0 0"/>
      <geometry><box size="0.125981 0.094089 0.124219"/></geometry>
      <material name="kuka_arm_3_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.053859 0.2" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.126495" radius="0.062002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.000131 -0.004245 0.05367" rpy="0.125265 -0.002861 -0.000179"/>
      <geometry><cylinder length="0.107727" radius="0.062531"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.046753 0.139401" rpy="0.36731 0 0"/>
      <geometry><box size="0.125981 0.094089 0.124219"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_4_link">
    <visual>
      <origin xyz="0 0.062349 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.109515" radius="0.062002"/></geometry>
      <material name="kuka_arm_4_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-4.9e-05 0.002908 0.156435" rpy="0.096052 0.006739 0.000324"/>
      <geometry><cylinder length="0.117622" radius="0.062846"/></geometry>
      <material name="kuka_arm_4_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.045884 0.063382" rpy="0.354188 0 0"/>
      <geometry><box size="0.125981 0.093832 0.130581"/></geometry>
      <material name="kuka_arm_4_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.062349 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.109515" radius="0.062002"/></geometry>
    </collision>
    <collision>
      <origin xyz="-4.9e-05 0.002908 0.156435" rpy="0.096052 0.006739 0.000324"/>
      <geometry><cylinder length="0.117622" radius="0.062846"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.045884 0.063382" rpy="0.354188 0 0"/>
      <geometry><box size="0.125981 0.093832 0.130581"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_5_link">
    <visual>
      <origin xyz="0 0.065674 0.19" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.044431" radius="0.062002"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="1.2e-05 0.002071 0.029262" rpy="-0.000793 0 0"/>
      <geometry><cylinder length="0.043528" radius="0.063608"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-2e-06 0.006462 0.063821" rpy="0 0 0"/>
      <geometry><cylinder length="0.029685" radius="0.064054"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-1e-05 0.012896 0.085078" rpy="0 0 0"/>
      <geometry><cylinder length="0.016831" radius="0.062953"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="5e-06 0.03007 0.099909" rpy="0 0 8e-05"/>
      <geometry><box size="0.123444 0.0882 0.016831"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="1.1e-05 0.042186 0.112598" rpy="0 0 0"/>
      <geometry><box size="0.120527 0.069413 0.012547"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="1.1e-05 0.049959 0.125781" rpy="0 0 8.4e-05"/>
      <geometry><box size="0.118477 0.059446 0.01782"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-1.7e-05 0.056018 0.15344" rpy="0.000342 0.000458 0"/>
      <geometry><box size="0.119292 0.043605 0.041547"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.065674 0.19" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.044431" radius="0.062002"/></geometry>
    </collision>
    <collision>
      <origin xyz="1.2e-05 0.002071 0.029262" rpy="-0.000793 0 0"/>
      <geometry><cylinder length="0.043528" radius="0.063608"/></geometry>
    </collision>
    <collision>
      <origin xyz="-2e-06 0.006462 0.063821" rpy="0 0 0"/>
      <geometry><cylinder length="0.029685" radius="0.064054"/></geometry>
    </collision>
    <collision>
      <origin xyz="-1e-05 0.012896 0.085078" rpy="0 0 0"/>
      <geometry><cylinder length="0.016831" radius="0.062953"/></geometry>
    </collision>
    <collision>
      <origin xyz="5e-06 0.03007 0.099909" rpy="0 0 8e-05"/>
      <geometry><box size="0.123444 0.0882 0.016831"/></geometry>
    </collision>
    <collision>
      <origin xyz="1.1e-05 0.042186 0.112598" rpy="0 0 0"/>
      <geometry><box size="0.120527 0.069413 0.012547"/></geometry>
    </collision>
    <collision>
      <origin xyz="1.1e-05 0.049959 0.125781" rpy="0 0 8.4e-05"/>
      <geometry><box size="0.118477 0.059446 0.01782"/></geometry>
    </collision>
    <collision>
      <origin xyz="-1.7e-05 0.056018 0.15344" rpy="0.000342 0.000458 0"/>
      <geometry><box size="0.119292 0.043605 0.041547"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_6_link">
    <visual>
      <origin xyz="0 -0.074134 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.013016" radius="0.033002"/></geometry>
      <material name="kuka_arm_6_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-2.2e-05 -0.061552 0.001572" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.019278" radius="0.05333"/></geometry>
      <material name="kuka_arm_6_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="1.1e-05 -0.044274 0.001623" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.019278" radius="0.063705"/></geometry>
      <material name="kuka_arm_6_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="5.4e-05 0.00504 0.001415" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.08335" radius="0.073072"/></geometry>
      <material name="kuka_arm_6_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.074134 0" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.013016" radius="0.033002"/></geometry>
    </collision>
    <collision>
      <origin xyz="-2.2e-05 -0.061552 0.001572" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.019278" radius="0.05333"/></geometry>
    </collision>
    <collision>
      <origin xyz="1.1e-05 -0.044274 0.001623" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.019278" radius="0.063705"/></geometry>
    </collision>
    <collision>
      <origin xyz="5.4e-05 0.00504 0.001415" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.08335" radius="0.073072"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_7_link">
    <visual>
      <origin xyz="0 -1.5e-05 -0.018747" rpy="-0.000793 0 0"/>
      <geometry><cylinder length="0.004506" radius="0.041006"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -3e-05 -0.016271" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.039713"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -2.8e-05 -0.013765" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.038404"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -2.5e-05 -0.011258" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.037094"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -2.2e-05 -0.008751" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.035785"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -2e-05 -0.006244" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.034476"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -1.7e-05 -0.003737" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.033166"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -1.5e-05 -0.00123" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.031857"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -1.5e-05 -0.018747" rpy="-0.000793 0 0"/>
      <geometry><cylinder length="0.004506" radius="0.041006"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -3e-05 -0.016271" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.039713"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -2.8e-05 -0.013765" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.038404"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -2.5e-05 -0.011258" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.037094"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -2.2e-05 -0.008751" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.035785"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -2e-05 -0.006244" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.034476"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -1.7e-05 -0.003737" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.033166"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -1.5e-05 -0.00123" rpy="0 0 0"/>
      <geometry><cylinder length="0.004507" radius="0.031857"/></geometry>
    </collision>
  </link>
  <link name="wrist">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.02"/></geometry>
      <material name="wrist_colour"><color rgba="0.6 0.6 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.02"/></geometry>
    </collision>
  </link>
  <link name="palm">
    <visual>
      <origin xyz="0.005 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.05 0.02 0.07"/></geometry>
      <material name="palm_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.005 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.05 0.02 0.07"/></geometry>
    </collision>
  </link>
  <link name="ffknuckle">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.005 0.005 0.005"/></geometry>
      <material name="ffknuckle_colour"><color rgba="0.6 0.6 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.005 0.005 0.005"/></geometry>
    </collision>
  </link>
  <link name="ffproximal">
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.04"/></geometry>
      <material name="ffproximal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.04"/></geometry>
    </collision>
  </link>
  <link name="ffmiddle">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
      <material name="ffmiddle_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
    </collision>
  </link>
  <link name="ffdistal">
    <visual>
      <origin xyz="-2.9e-05 -0.008414 0.017041" rpy="0 0 0"/>
      <geometry><box size="0.014021 0.004193 0.020083"/></geometry>
      <material name="ffdistal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-2e-06 -0.006222 0.018682" rpy="0 0 0"/>
      <geometry><box size="0.017916 0.004193 0.023364"/></geometry>
      <material name="ffdistal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -1.1e-05 0.019989" rpy="0 0 0"/>
      <geometry><box size="0.021012 0.01223 0.025978"/></geometry>
      <material name="ffdistal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="-2.9e-05 -0.008414 0.017041" rpy="0 0 0"/>
      <geometry><box size="0.014021 0.004193 0.020083"/></geometry>
    </collision>
    <collision>
      <origin xyz="-2e-06 -0.006222 0.018682" rpy="0 0 0"/>
      <geometry><box size="0.017916 0.004193 0.023364"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -1.1e-05 0.019989" rpy="0 0 0"/>
      <geometry><box size="0.021012 0.01223 0.025978"/></geometry>
    </collision>
  </link>
  <link name="fftip">
  </link>
  <link name="KTHbase">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.001 0.001 0.001"/></geometry>
      <material name="KTHbase_colour"><color rgba="0.5 0.5 0.5 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <link name="thproximal">
    <visual>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.02"/></geometry>
      <material name="thproximal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.02"/></geometry>
    </collision>
  </link>
  <link name="thhub">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.001 0.001 0.001"/></geometry>
      <material name="thhub_colour"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <link name="thmiddle">
    <visual>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
      <material name="thmiddle_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
    </collision>
  </link>
  <link name="thdistal">
    <visual>
      <origin xyz="-4e-06 0.002047 0.022489" rpy="0 0 0"/>
      <geometry><cylinder length="0.025978" radius="0.010557"/></geometry>
      <material name="thdistal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="-4e-06 0.002047 0.022489" rpy="0 0 0"/>
      <geometry><cylinder length="0.025978" radius="0.010557"/></geometry>
    </collision>
  </link>
  <link name="thtip">
  </link>
  <link name="lfmetacarpal">
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.03"/></geometry>
      <material name="lfmetacarpal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.03"/></geometry>
    </collision>
  </link>
  <link name="lfknuckle">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.005 0.005 0.005"/></geometry>
      <material name="lfknuckle_colour"><color rgba="0.6 0.6 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.005 0.005 0.005"/></geometry>
    </collision>
  </link>
  <link name="lfproximal">
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.04"/></geometry>
      <material name="lfproximal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.04"/></geometry>
    </collision>
  </link>
  <link name="lfmiddle">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
      <material name="lfmiddle_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
    </collision>
  </link>
  <link name="lfdistal">
    <visual>
      <origin xyz="0 0.000982 0.016213" rpy="-0.100169 0 0"/>
      <geometry><cylinder length="0.028561" radius="0.010275"/></geometry>
      <material name="lfdistal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.000982 0.016213" rpy="-0.100169 0 0"/>
      <geometry><cylinder length="0.028561" radius="0.010275"/></geometry>
    </collision>
  </link>
  <link name="lftip">
  </link>
  <link name="mfknuckle">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.005 0.005 0.005"/></geometry>
      <material name="mfknuckle_colour"><color rgba="0.6 0.6 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.005 0.005 0.005"/></geometry>
    </collision>
  </link>
  <link name="mfproximal">
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.04"/></geometry>
      <material name="mfproximal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.04"/></geometry>
    </collision>
  </link>
  <link name="mfmiddle">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
      <material name="mfmiddle_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
    </collision>
  </link>
  <link name="mfdistal">
    <visual>
      <origin xyz="0 0.000982 0.016213" rpy="-0.100169 0 0"/>
      <geometry><cylinder length="0.028561" radius="0.010275"/></geometry>
      <material name="mfdistal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.000982 0.016213" rpy="-0.100169 0 0"/>
      <geometry><cylinder length="0.028561" radius="0.010275"/></geometry>
    </collision>
  </link>
  <link name="mftip">
  </link>
  <link name="rfknuckle">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.005 0.005 0.005"/></geometry>
      <material name="rfknuckle_colour"><color rgba="0.6 0.6 0.6 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.005 0.005 0.005"/></geometry>
    </collision>
  </link>
  <link name="rfproximal">
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.04"/></geometry>
      <material name="rfproximal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.04"/></geometry>
    </collision>
  </link>
  <link name="rfmiddle">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
      <material name="rfmiddle_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><box size="0.008 0.008 0.015"/></geometry>
    </collision>
  </link>
  <link name="rfdistal">
    <visual>
      <origin xyz="-2.9e-05 -0.008414 0.017041" rpy="0 0 0"/>
      <geometry><box size="0.014021 0.004193 0.020083"/></geometry>
      <material name="rfdistal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-2e-06 -0.006222 0.018682" rpy="0 0 0"/>
      <geometry><box size="0.017916 0.004193 0.023364"/></geometry>
      <material name="rfdistal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -1.1e-05 0.019989" rpy="0 0 0"/>
      <geometry><box size="0.021012 0.01223 0.025978"/></geometry>
      <material name="rfdistal_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="-2.9e-05 -0.008414 0.017041" rpy="0 0 0"/>
      <geometry><box size="0.014021 0.004193 0.020083"/></geometry>
    </collision>
    <collision>
      <origin xyz="-2e-06 -0.006222 0.018682" rpy="0 0 0"/>
      <geometry><box size="0.017916 0.004193 0.023364"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -1.1e-05 0.019989" rpy="0 0 0"/>
      <geometry><box size="0.021012 0.01223 0.025978"/></geometry>
    </collision>
  </link>
  <link name="rftip">
  </link>
  <joint name="kuka_arm_0_joint" type="revolute">
    <parent link="calib_kuka_arm_base_link"/>
    <child link="kuka_arm_1_link"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="204" velocity="1.91986217719"/>
  </joint>
  <joint name="kuka_arm_1_joint" type="revolute">
    <parent link="kuka_arm_1_link"/>
    <child link="kuka_arm_2_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="306" velocity="1.91986217719"/>
  </joint>
  <joint name="kuka_arm_2_joint" type="revolute">
    <parent link="kuka_arm_2_link"/>
    <child link="kuka_arm_3_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="204" velocity="2.26892802759"/>
  </joint>
  <joint name="kuka_arm_3_joint" type="revolute">
    <parent link="kuka_arm_3_link"/>
    <child link="kuka_arm_4_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="306" velocity="2.26892802759"/>
  </joint>
  <joint name="kuka_arm_4_joint" type="revolute">
    <parent link="kuka_arm_4_link"/>
    <child link="kuka_arm_5_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="204" velocity="2.26892802759"/>
  </joint>
  <joint name="kuka_arm_5_joint" type="revolute">
    <parent link="kuka_arm_5_link"/>
    <child link="kuka_arm_6_link"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.49439510239" upper="1.70439510239" effort="306" velocity="3.14159265359"/>
  </joint>
  <joint name="kuka_arm_6_joint" type="revolute">
    <parent link="kuka_arm_6_link"/>
    <child link="kuka_arm_7_link"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="204" velocity="3.14159265359"/>
  </joint>
  <joint name="WRJ2" type="revolute">
    <parent link="kuka_arm_7_link"/>
    <child link="wrist"/>
    <origin xyz="0 -0.01 0.012" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5235987755982988" upper="0.17453292519943295" effort="5" velocity="1"/>
  </joint>
  <joint name="WRJ1" type="revolute">
    <parent link="wrist"/>
    <child link="palm"/>
    <origin xyz="0 0 0.034" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7853981633974483" upper="0.6108652381980153" effort="5" velocity="1"/>
  </joint>
  <joint name="FFJ4" type="revolute">
    <parent link="palm"/>
    <child link="ffknuckle"/>
    <origin xyz="0.033 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="100" velocity="1"/>
  </joint>
  <joint name="FFJ3" type="revolute">
    <parent link="ffknuckle"/>
    <child link="ffproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="FFJ2" type="revolute">
    <parent link="ffproximal"/>
    <child link="ffmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="FFJ1" type="revolute">
    <parent link="ffmiddle"/>
    <child link="ffdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="FFtip" type="fixed">
    <parent link="ffdistal"/>
    <child link="fftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <joint name="KTHJ5" type="revolute">
    <parent link="palm"/>
    <child link="KTHbase"/>
    <origin xyz="0.034 -0.0085 0.029" rpy="0 0.785398163397 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.047" upper="1.047" effort="100" velocity="1"/>
  </joint>
  <joint name="THJ4" type="revolute">
    <parent link="KTHbase"/>
    <child link="thproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.309" effort="100" velocity="1"/>
  </joint>
  <joint name="THJ3" type="revolute">
    <parent link="thproximal"/>
    <child link="thhub"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2618" upper="0.2618" effort="100" velocity="1"/>
  </joint>
  <joint name="THJ2" type="revolute">
    <parent link="thhub"/>
    <child link="thmiddle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.5237" upper="0.5237" effort="100" velocity="1"/>
  </joint>
  <joint name="THJ1" type="revolute">
    <parent link="thmiddle"/>
    <child link="thdistal"/>
    <origin xyz="0 0 0.032" rpy="0 0 -1.570796327"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.571" effort="100" velocity="1"/>
  </joint>
  <joint name="thtip_joint" type="fixed">
    <parent link="thdistal"/>
    <child link="thtip"/>
    <origin xyz="0 0 0.0275" rpy="0 0 0"/>
  </joint>
  <joint name="LFJ5" type="revolute">
    <parent link="palm"/>
    <child link="lfmetacarpal"/>
    <origin xyz="-0.033 0 0.02071" rpy="0 0 0"/>
    <axis xyz="0.5735764362512723 0 0.8191520443588541"/>
    <limit lower="0" upper="0.6981317007977318" effort="100" velocity="1"/>
  </joint>
  <joint name="LFJ4" type="revolute">
    <parent link="lfmetacarpal"/>
    <child link="lfknuckle"/>
    <origin xyz="0 0 0.06579" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="100" velocity="1"/>
  </joint>
  <joint name="LFJ3" type="revolute">
    <parent link="lfknuckle"/>
    <child link="lfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="LFJ2" type="revolute">
    <parent link="lfproximal"/>
    <child link="lfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="LFJ1" type="revolute">
    <parent link="lfmiddle"/>
    <child link="lfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="LFtip" type="fixed">
    <parent link="lfdistal"/>
    <child link="lftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <joint name="MFJ4" type="revolute">
    <parent link="palm"/>
    <child link="mfknuckle"/>
    <origin xyz="0.011 0 0.099" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="100" velocity="1"/>
  </joint>
  <joint name="MFJ3" type="revolute">
    <parent link="mfknuckle"/>
    <child link="mfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="MFJ2" type="revolute">
    <parent link="mfproximal"/>
    <child link="mfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="MFJ1" type="revolute">
    <parent link="mfmiddle"/>
    <child link="mfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="MFtip" type="fixed">
    <parent link="mfdistal"/>
    <child link="mftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <joint name="RFJ4" type="revolute">
    <parent link="palm"/>
    <child link="rfknuckle"/>
    <origin xyz="-0.011 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4363323129985824" upper="0.4363323129985824" effort="100" velocity="1"/>
  </joint>
  <joint name="RFJ3" type="revolute">
    <parent link="rfknuckle"/>
    <child link="rfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="RFJ2" type="revolute">
    <parent link="rfproximal"/>
    <child link="rfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="RFJ1" type="revolute">
    <parent link="rfmiddle"/>
    <child link="rfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57079632679" effort="100" velocity="1"/>
  </joint>
  <joint name="RFtip" type="fixed">
    <parent link="rfdistal"/>
    <child link="rftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
</robot>
