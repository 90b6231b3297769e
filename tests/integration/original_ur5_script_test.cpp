// scripts/original-ur5.py on small stand-ins for robowflex_resources' Robotiq xacro and VAMP's
// flattened UR5: the pedestal goes under the base, the gripper macro is expanded on
// fts_toolside with its joints fixed, its meshes copied, and mbm loads the result.
#include "cli_runner.h"

#include <mbm/paths.h>
#include <mbm/kinematics.h>
#include <mbm/robot_model.h>

#include <fstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

const char* const kXacro = R"(<?xml version="1.0"?>
<robot name="robotiq_85_gripper" xmlns:xacro="http://ros.org/wiki/xacro">
  <xacro:property name="pi" value="3.14159"/>
  <xacro:macro name="robotiq_85_gripper" params="prefix parent *origin">
    <joint name="${prefix}robotiq_85_base_joint" type="fixed">
      <parent link="${parent}"/>
      <child link="${prefix}robotiq_85_base_link"/>
      <xacro:insert_block name="origin"/>
    </joint>
    <link name="${prefix}robotiq_85_base_link">
      <visual><geometry><mesh filename="package://robowflex_resources/robotiq/85_gripper/meshes/visual/base.dae"/></geometry></visual>
      <collision><geometry><mesh filename="package://robowflex_resources/robotiq/85_gripper/meshes/collision/base.stl"/></geometry></collision>
    </link>
    <joint name="${prefix}robotiq_85_left_knuckle_joint" type="revolute">
      <parent link="${prefix}robotiq_85_base_link"/>
      <child link="${prefix}robotiq_85_left_knuckle_link"/>
      <axis xyz="0 0 1"/>
      <origin rpy="${pi} 0.0 0.0" xyz="0.05 0.03 0.0"/>
      <limit lower="0.0" upper="0.804" velocity="0.5" effort="50"/>
      <mimic joint="${prefix}other"/>
    </joint>
    <gazebo reference="${prefix}robotiq_85_left_knuckle_link"><material>Gazebo/Grey</material></gazebo>
    <link name="${prefix}robotiq_85_left_knuckle_link">
      <collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision>
    </link>
  </xacro:macro>
</robot>
)";

const char* const kArm = R"(<?xml version="1.0"?>
<robot name="ur5_robotiq85">
  <link name="offset_link"/>
 <joint name="offset_joint" type="fixed">
    <parent link="offset_link"/>
    <child link="base_link"/>
    <origin xyz="0.0 0.0 0.9144" rpy="0 0 1.57"/>
 </joint>
  <link name="base_link"><collision><geometry><cylinder length="0.05" radius="0.07"/></geometry></collision></link>
  <joint name="shoulder_joint" type="fixed">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
  </joint>
  <link name="shoulder_link"/>
  <joint name="fts_joint" type="fixed">
    <parent link="base_link"/>
    <child link="fts_toolside"/>
    <origin xyz="0 0 0.5"/>
  </joint>
  <link name="fts_toolside"/>
  <link name="robotiq_85_base_link"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="robotiq_85_base_joint" type="fixed">
    <parent link="fts_toolside"/>
    <child link="robotiq_85_base_link"/>
  </joint>
</robot>
)";

const char* const kStl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.01 0 0\nvertex 0 0.01 0\n"
                         "endloop\nendfacet\nendsolid t\n";

TEST(OriginalUr5Script, AddsThePedestalAndTheOriginalsGripper) {
  const fs::path base = fs::temp_directory_path() / ("mbm_original_ur5_" + std::to_string(::getpid()));
  fs::remove_all(base);
  write(base / "rw/robotiq/85_gripper/urdf/robotiq_85_gripper.urdf.xacro", kXacro);
  write(base / "rw/robotiq/85_gripper/meshes/collision/base.stl", kStl);
  write(base / "vamp/ur5.urdf", kArm);
  write(base / "vamp/ur5.srdf",
        "<robot name=\"ur5_robotiq85\">\n  <disable_collisions link1=\"base_link\" link2=\"fts_toolside\" reason=\"Adjacent\"/>\n</robot>\n");
  const fs::path out = base / "pkgs/ur5_original";
  const std::string script = test::quote(test::sourceDir() / "scripts/original-ur5.py");
  auto r = test::shellRun("python3 " + script + " " + test::quote(base / "rw") + " " + test::quote(base / "vamp") + " " +
                          test::quote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string urdf = test::readFile(out / "ur5.urdf"), srdf = test::readFile(out / "ur5.srdf");
  EXPECT_EQ(urdf.find("xacro"), std::string::npos);
  EXPECT_EQ(urdf.find("gazebo"), std::string::npos);
  EXPECT_EQ(urdf.find("mimic"), std::string::npos);
  EXPECT_NE(urdf.find("package://ur5_original/meshes/base.stl"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "meshes/base.stl"));
  EXPECT_NE(srdf.find("link1=\"box_link\" link2=\"shoulder_link\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "ur5.yaml"));

  ResourceResolver resolver;
  resolver.addSearchPath(base / "pkgs");
  const auto model = RobotModel::fromStrings(urdf, srdf, resolver);
  ASSERT_GE(model->linkIndex("box_link"), 0);
  EXPECT_EQ(model->variableCount(), 0) << "the gripper's joints are fixed (open, at 0)";
  KinematicState state(model);
  forwardKinematics(*model, state);
  const Pose pedestal = state.linkPose(model->linkIndex("box_link"));
  EXPECT_NEAR(pedestal.translation().z(), 0.4572, 1e-9) << "the pedestal's centre, half its height above the floor";
  const Pose gripper = state.linkPose(model->linkIndex("robotiq_85_base_link"));
  EXPECT_NEAR(gripper.translation().z(), 0.9144 + 0.5 - 0.037, 1e-9) << "on fts_toolside, 3.7 cm back";
  EXPECT_EQ(urdf.find("size=\"1 1 1\""), std::string::npos) << "the stand-in's own gripper is gone";

  // Without the xacro: one line naming it, exit status 2.
  r = test::shellRun("python3 " + script + " " + test::quote(base / "nothing") + " " + test::quote(base / "vamp") + " " +
                     test::quote(base / "out2"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, ::testing::HasSubstr("robotiq_85_gripper.urdf.xacro"));
  fs::remove_all(base);
}

}  // namespace
}  // namespace mbm
