// End-to-end: `mbm check` on the original's problems and on the built-in robot, the states of
// every real problem, and bad input (one error line, exit status 2, no crash).
#include "cli_runner.h"

#include <mbm/problem_check.h>
#include <mbm/request.h>
#include <mbm/scene.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <sys/wait.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::mbmRun;
using test::robotFor;

TEST(CliCheck, EveryOriginalProblemIsValidWithItsRobot) {
  MBM_REQUIRE_SHARED();
  int folders = 0;
  for (const auto& e : fs::directory_iterator(test::sharedDir() / "problems")) {
    const std::string name = e.path().filename().string();
    const CliRun r = mbmRun("check --robot '" + robotFor(name) + "' --dataset '" + e.path().string() + "' --json");
    ASSERT_EQ(r.status, 0) << name << ": " << r.err << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_GT(j["problems"].get<int>(), 0) << name;
    EXPECT_EQ(j["start_valid"], j["problems"]) << name;
    EXPECT_EQ(j["goal_valid"], j["problems"]) << name;
    EXPECT_TRUE(j["invalid"].empty()) << name << ": " << j["invalid"].dump();
    ++folders;
  }
  EXPECT_GE(folders, 6);
}

TEST(CliCheck, StateCollidesOnceAnObjectIsMovedOntoALink) {
  MBM_REQUIRE_SHARED();
  ResourceResolver resolver = test::sharedResolver();
  const fs::path dir = test::sharedDir() / "problems";
  struct Case {
    std::string dataset;
    std::string link;
  };
  for (const Case& c : {Case{"box_panda", "panda_hand"}, Case{"box_ur5", "forearm_link"},
                        Case{"box_fetch", "wrist_flex_link"}, Case{"bookshelf_small_panda", "panda_link4"}}) {
    auto model = loadRobot(robotFor(c.dataset), resolver, false);
    for (const auto& p : listProblems(dir / c.dataset)) {
      PlanningScene scene = loadPlanningScene(p.scene, resolver);
      const MotionPlanRequest request = loadMotionPlanRequest(p.request, resolver);
      ASSERT_TRUE(checkProblem(model, scene, request).start.valid) << p.scene;
      // Put a small box of the scene's first object's id... a new object, at the link origin.
      KinematicState state(model);
      applyStartState(scene, request, state);
      forwardKinematics(*model, state);
      CollisionObject o;
      o.id = "intruder";
      o.shapes.push_back(Shape{Shape::Type::Box, {0.03, 0.03, 0.03}, nullptr, "", Vec3::Ones(), {}});
      o.shape_poses.push_back(Pose(Eigen::Translation3d(state.linkPose(model->requireLink(c.link)).translation())));
      scene.objects.push_back(o);
      const ProblemCheck moved = checkProblem(model, scene, request);
      EXPECT_FALSE(moved.start.valid) << p.scene << " with an object on " << c.link;
      bool names_intruder = false;
      for (const auto& contact : moved.start.contacts) names_intruder |= contact.body_b == "intruder";
      EXPECT_TRUE(names_intruder) << p.scene;
    }
  }
}

TEST(CliCheck, RandomModeReportsCountsAndTimes) {
  MBM_REQUIRE_SHARED();
  const CliRun r = mbmRun("check --robot '" + robotFor("box_panda") + "' --scene '" +
                       (test::sharedDir() / "problems/box_panda/scene0001.yaml").string() +
                       "' --random 2000 --seed 3 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["checks"], 2000);
  EXPECT_GT(j["valid"].get<int>(), 100);
  EXPECT_LT(j["valid"].get<int>(), 1900);
  EXPECT_GT(j["mean_ns"].get<double>(), 0);
  EXPECT_GT(j["median_ns"].get<double>(), 0);
  // The real Panda's meshes take the sphere layer: it settles most of the states it sees alone
  // (the first 128 at least, before a context times the other way), and the same states as one
  // batch get the same verdicts.
  EXPECT_TRUE(j["sphere_layer"].get<bool>());
  EXPECT_GT(j["sphere_certified"].get<int>() + j["sphere_proved"].get<int>(), 64);
  EXPECT_EQ(j["batch_valid"], j["valid"]);
  EXPECT_GT(j["batch_mean_ns"].get<double>(), 0);
  // Same seed, same states, same count.
  const CliRun again = mbmRun("check --robot '" + robotFor("box_panda") + "' --scene '" +
                           (test::sharedDir() / "problems/box_panda/scene0001.yaml").string() +
                           "' --random 2000 --seed 3 --json");
  EXPECT_EQ(nlohmann::json::parse(again.out)["valid"], j["valid"]);
}

TEST(CliCheck, BuiltinPandaInTheBuiltinScene) {
  const fs::path scenes = test::sourceDir() / "assets/scenes";
  const CliRun r = mbmRun("check --robot panda --scene '" + (scenes / "box.yaml").string() + "' --request '" +
                       (scenes / "box_request.yaml").string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["start_valid"], 1);
  EXPECT_EQ(j["goal_valid"], 1);
}

// ---- Bad input ------------------------------------------------------------------------------

class CliErrors : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path dir = fs::temp_directory_path() / "mbm_cli_errors";
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  void expectError(const CliRun& r, std::initializer_list<const char*> parts) { test::expectCliError(r, parts); }
};

TEST_F(CliErrors, MalformedSceneYaml) {
  const auto scene = write("bad_scene.yaml", "world:\n  collision_objects: [\n");
  expectError(mbmRun("check --robot panda --scene '" + scene.string() + "' --random 10"),
              {"bad_scene.yaml", "malformed YAML"});
}

TEST_F(CliErrors, WrongTypeInRequest) {
  MBM_REQUIRE_SHARED();
  const auto req = write("bad_request.yaml",
                         "group_name: panda_arm\ngoal_constraints:\n  - joint_constraints:\n"
                         "      - joint_name: panda_joint1\n        position: abc\n");
  expectError(mbmRun("check --robot panda --scene '" +
                     (test::sharedDir() / "problems/box_panda/scene0001.yaml").string() + "' --request '" +
                     req.string() + "'"),
              {"bad_request.yaml", "goal_constraints[0].joint_constraints[0].position", "expected a number"});
}

TEST_F(CliErrors, UnknownJointInRequest) {
  MBM_REQUIRE_SHARED();
  const auto req = write("unknown_joint.yaml",
                         "group_name: panda_arm\ngoal_constraints:\n  - joint_constraints:\n"
                         "      - joint_name: elbow_of_doom\n        position: 0.1\n");
  expectError(mbmRun("check --robot panda --scene '" +
                     (test::sharedDir() / "problems/box_panda/scene0001.yaml").string() + "' --request '" +
                     req.string() + "'"),
              {"unknown joint 'elbow_of_doom'"});
}

TEST_F(CliErrors, UnknownPackage) {
  const auto robot = write("robot_unknown_pkg.yaml", "urdf: package://not_a_package/robot.urdf\n");
  const auto scene = write("empty_scene.yaml", "world:\n  collision_objects: []\n");
  expectError(mbmRun("check --robot '" + robot.string() + "' --scene '" + scene.string() + "' --random 1"),
              {"robot_unknown_pkg.yaml", "urdf", "package://not_a_package/robot.urdf", "tried"});
}

TEST_F(CliErrors, MissingCollisionMesh) {
  const auto urdf = write("missing_mesh.urdf", R"(<robot name="m"><link name="a"><collision><geometry>
    <mesh filename="meshes/nothing_here.stl"/></geometry></collision></link></robot>)");
  const auto scene = write("empty_scene2.yaml", "world:\n  collision_objects: []\n");
  expectError(mbmRun("check --robot '" + urdf.string() + "' --scene '" + scene.string() + "' --random 1"),
              {"missing_mesh.urdf", "link 'a' collision[0]", "nothing_here.stl"});
}

TEST_F(CliErrors, UnknownBuiltinRobotAndMissingDataset) {
  expectError(mbmRun("check --robot r2d2 --dataset /nonexistent"), {"r2d2", "built-in"});
  expectError(mbmRun("check --robot panda --dataset /nonexistent/folder"), {"/nonexistent/folder", "not a folder"});
  const fs::path empty = fs::temp_directory_path() / "mbm_empty_dataset";
  fs::create_directories(empty);
  expectError(mbmRun("check --robot panda --dataset '" + empty.string() + "'"), {"no sceneNNNN.yaml"});
}

TEST_F(CliErrors, BadFlags) {
  EXPECT_EQ(mbmRun("check --robot panda --random notanumber").status, 2);
  EXPECT_EQ(mbmRun("frobnicate").status, 2);
  EXPECT_EQ(mbmRun("check").status, 2);
  const CliRun help = mbmRun("check --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, ::testing::HasSubstr("--dataset"));
}

}  // namespace
}  // namespace mbm
