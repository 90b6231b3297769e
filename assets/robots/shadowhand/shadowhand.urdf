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
      <origin xyz="0 0.005637 0.043745" rpy="0 0 0"/>
      <geometry><cylinder length="0.072586" radius="0.0672"/></geometry>
      <material name="kuka_arm_1_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.02094 0.094163" rpy="0 0 0"/>
      <geometry><cylinder length="0.032251" radius="0.064129"/></geometry>
      <material name="kuka_arm_1_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.044522 0.184916" rpy="0 0 0"/>
      <geometry><box size="0.125981 0.107821 0.153255"/></geometry>
      <material name="kuka_arm_1_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.106769 0.19786" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.020675" radius="0.05433"/></geometry>
      <material name="kuka_arm_1_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.005637 0.043745" rpy="0 0 0"/>
      <geometry><cylinder length="0.072586" radius="0.0672"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.02094 0.094163" rpy="0 0 0"/>
      <geometry><cylinder length="0.032251" radius="0.064129"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.044522 0.184916" rpy="0 0 0"/>
      <geometry><box size="0.125981 0.107821 0.153255"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.106769 0.19786" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.020675" radius="0.05433"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_2_link">
    <visual>
      <origin xyz="0 -0.062013 -0.004045" rpy="0 0 0"/>
      <geometry><box size="0.125981 0.109482 0.115024"/></geometry>
      <material name="kuka_arm_2_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -0.038552 0.076687" rpy="0 0 0"/>
      <geometry><cylinder length="0.050439" radius="0.060587"/></geometry>
      <material name="kuka_arm_2_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -0.01415 0.117052" rpy="0 0 0"/>
      <geometry><cylinder length="0.034293" radius="0.066348"/></geometry>
      <material name="kuka_arm_2_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -0.003672 0.170873" rpy="0 0 0"/>
      <geometry><cylinder length="0.07735" radius="0.065271"/></geometry>
      <material name="kuka_arm_2_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.062013 -0.004045" rpy="0 0 0"/>
      <geometry><box size="0.125981 0.109482 0.115024"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.038552 0.076687" rpy="0 0 0"/>
      <geometry><cylinder length="0.050439" radius="0.060587"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.01415 0.117052" rpy="0 0 0"/>
      <geometry><cylinder length="0.034293" radius="0.066348"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.003672 0.170873" rpy="0 0 0"/>
      <geometry><cylinder length="0.07735" radius="0.065271"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_3_link">
    <visual>
      <origin xyz="0 -0.005637 0.043745" rpy="0 0 0"/>
      <geometry><cylinder length="0.072586" radius="0.0672"/></geometry>
      <material name="kuka_arm_3_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -0.02094 0.094163" rpy="0 0 0"/>
      <geometry><cylinder length="0.032251" radius="0.064129"/></geometry>
      <material name="kuka_arm_3_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -0.106769 0.19786" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.020675" radius="0.05433"/></geometry>
      <material name="kuka_arm_3_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -0.044522 0.184916" rpy="0 0 0"/>
      <geometry><box size="0.125981 0.107821 0.153255"/></geometry>
      <material name="kuka_arm_3_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.005637 0.043745" rpy="0 0 0"/>
      <geometry><cylinder length="0.072586" radius="0.0672"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.02094 0.094163" rpy="0 0 0"/>
      <geometry><cylinder length="0.032251" radius="0.064129"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.106769 0.19786" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.020675" radius="0.05433"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.044522 0.184916" rpy="0 0 0"/>
      <geometry><box size="0.125981 0.107821 0.153255"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_4_link">
    <visual>
      <origin xyz="0 0.062367 -0.003991" rpy="0.000796 0 0"/>
      <geometry><box size="0.125981 0.10945 0.115019"/></geometry>
      <material name="kuka_arm_4_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.038764 0.076693" rpy="0 0 0"/>
      <geometry><cylinder length="0.050437" radius="0.06066"/></geometry>
      <material name="kuka_arm_4_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.01428 0.117057" rpy="0 0 0"/>
      <geometry><cylinder length="0.034291" radius="0.066427"/></geometry>
      <material name="kuka_arm_4_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.003747 0.170827" rpy="0.000794 2e-06 0"/>
      <geometry><cylinder length="0.077352" radius="0.065304"/></geometry>
      <material name="kuka_arm_4_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.062367 -0.003991" rpy="0.000796 0 0"/>
      <geometry><box size="0.125981 0.10945 0.115019"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.038764 0.076693" rpy="0 0 0"/>
      <geometry><cylinder length="0.050437" radius="0.06066"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.01428 0.117057" rpy="0 0 0"/>
      <geometry><cylinder length="0.034291" radius="0.066427"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.003747 0.170827" rpy="0.000794 2e-06 0"/>
      <geometry><cylinder length="0.077352" radius="0.065304"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_5_link">
    <visual>
      <origin xyz="0.000259 0.003539 0.042391" rpy="-0.000799 0 0"/>
      <geometry><cylinder length="0.069788" radius="0.065066"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-4e-06 0.014882 0.09076" rpy="0 0 0"/>
      <geometry><cylinder length="0.03105" radius="0.063627"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="1e-05 0.042825 0.119809" rpy="0 0 0"/>
      <geometry><box size="0.120939 0.076116 0.03105"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.064329 0.190382" rpy="-0.08612 0 0"/>
      <geometry><box size="0.12312 0.049708 0.118632"/></geometry>
      <material name="kuka_arm_5_link_colour"><color rgba="0.8 0.5 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.000259 0.003539 0.042391" rpy="-0.000799 0 0"/>
      <geometry><cylinder length="0.069788" radius="0.065066"/></geometry>
    </collision>
    <collision>
      <origin xyz="-4e-06 0.014882 0.09076" rpy="0 0 0"/>
      <geometry><cylinder length="0.03105" radius="0.063627"/></geometry>
    </collision>
    <collision>
      <origin xyz="1e-05 0.042825 0.119809" rpy="0 0 0"/>
      <geometry><box size="0.120939 0.076116 0.03105"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.064329 0.190382" rpy="-0.08612 0 0"/>
      <geometry><box size="0.12312 0.049708 0.118632"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_6_link">
    <visual>
      <origin xyz="-2e-05 -0.07024 0.000792" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.020804" radius="0.04577"/></geometry>
      <material name="kuka_arm_6_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="9e-06 -0.051436 0.001654" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.020804" radius="0.060405"/></geometry>
      <material name="kuka_arm_6_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="5.4e-05 0.00184 0.001415" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.08975" radius="0.073072"/></geometry>
      <material name="kuka_arm_6_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="-2e-05 -0.07024 0.000792" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.020804" radius="0.04577"/></geometry>
    </collision>
    <collision>
      <origin xyz="9e-06 -0.051436 0.001654" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.020804" radius="0.060405"/></geometry>
    </collision>
    <collision>
      <origin xyz="5.4e-05 0.00184 0.001415" rpy="-1.570796 0 0"/>
      <geometry><cylinder length="0.08975" radius="0.073072"/></geometry>
    </collision>
  </link>
  <link name="kuka_arm_7_link">
    <visual>
      <origin xyz="0 -1.6e-05 -0.017525" rpy="0 0 0"/>
      <geometry><cylinder length="0.007014" radius="0.041006"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -2.8e-05 -0.012511" rpy="0 0 0"/>
      <geometry><cylinder length="0.007014" radius="0.038404"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -2.2e-05 -0.007497" rpy="0 0 0"/>
      <geometry><cylinder length="0.007014" radius="0.035785"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -1.7e-05 -0.002483" rpy="0 0 0"/>
      <geometry><cylinder length="0.007014" radius="0.033166"/></geometry>
      <material name="kuka_arm_7_link_colour"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -1.6e-05 -0.017525" rpy="0 0 0"/>
      <geometry><cylinder length="0.007014" radius="0.041006"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -2.8e-05 -0.012511" rpy="0 0 0"/>
      <geometry><cylinder length="0.007014" radius="0.038404"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -2.2e-05 -0.007497" rpy="0 0 0"/>
      <geometry><cylinder length="0.007014" radius="0.035785"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -1.7e-05 -0.002483" rpy="0 0 0"/>
      <geometry><cylinder length="0.007014" radius="0.033166"/></geometry>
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
