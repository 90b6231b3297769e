// Reading and writing MotionPlanRequest YAML: the original's requests, a request using every
// part of the format, round trips.
#include "compare.h"
#include "fixture.h"

#include <mbm/paths.h>
#include <mbm/request.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using mbm::test::expectSame;

namespace {

std::vector<fs::path> sharedRequests() {
  std::vector<fs::path> out;
  for (const auto& dataset : fs::directory_iterator(mbm::test::sharedDir() / "problems"))
    for (const auto& f : fs::directory_iterator(dataset.path()))
      if (f.path().filename().string().rfind("request", 0) == 0) out.push_back(f.path());
  std::sort(out.begin(), out.end());
  return out;
}

mbm::MotionPlanRequest roundTrip(const mbm::MotionPlanRequest& request, const std::string& name,
                                 const mbm::ResourceResolver& resolver) {
  const std::string text = mbm::motionPlanRequestToYaml(request);
  mbm::MotionPlanRequest again = mbm::parseMotionPlanRequest(text, name, resolver);
  EXPECT_EQ(mbm::motionPlanRequestToYaml(again), text) << name;
  return again;
}

}  // namespace

TEST(RequestYaml, EverySharedRequestLoadsAndRoundTrips) {
  MBM_REQUIRE_SHARED();
  const auto resolver = mbm::test::sharedResolver();
  const auto files = sharedRequests();
  ASSERT_GE(files.size(), 19u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const auto request = mbm::loadMotionPlanRequest(f, resolver);
    EXPECT_FALSE(request.group_name.empty());
    ASSERT_EQ(request.goal_constraints.size(), 1u);
    EXPECT_FALSE(request.goal_constraints[0].joint_constraints.empty());
    EXPECT_FALSE(request.start_state.empty());
    expectSame(request, roundTrip(request, f.string(), resolver));
  }
}

TEST(RequestYaml, BoxPandaRequest0001Values) {
  MBM_REQUIRE_SHARED();
  const auto r = mbm::loadMotionPlanRequest(
      mbm::test::sharedDir() / "problems/box_panda/request0001.yaml", mbm::test::sharedResolver());
  EXPECT_EQ(r.group_name, "panda_arm");
  EXPECT_EQ(r.planner_id, "BKPIECEGood");
  EXPECT_EQ(r.pipeline_id, "");
  EXPECT_EQ(r.num_planning_attempts, 2);
  EXPECT_EQ(r.allowed_planning_time, 60.0);
  EXPECT_EQ(r.max_velocity_scaling_factor, 0.0);
  EXPECT_EQ(r.max_acceleration_scaling_factor, 0.0);
  EXPECT_EQ(r.workspace.frame_id, "");
  EXPECT_TRUE(r.workspace.min_corner == mbm::Vec3(-1, -1, -1));
  EXPECT_TRUE(r.workspace.max_corner == mbm::Vec3(1, 1, 1));
  EXPECT_EQ(r.start_state.position("panda_finger_joint1"), 0.065);
  EXPECT_EQ(r.start_state.position("panda_finger_joint2"), 0.065);
  EXPECT_EQ(r.start_state.position("panda_joint4"), -2.356);
  ASSERT_EQ(r.goal_constraints.size(), 1u);
  const auto& goal = r.goal_constraints[0];
  ASSERT_EQ(goal.joint_constraints.size(), 7u);
  EXPECT_EQ(goal.joint_constraints[0].joint_name, "panda_joint1");
  EXPECT_EQ(goal.joint_constraints[0].position, 0.4534448383669427);
  EXPECT_EQ(goal.joint_constraints[2].joint_name, "panda_joint3");  // keys in another order
  EXPECT_EQ(goal.joint_constraints[2].position, 0.1941262264518609);
  // Missing tolerances are the message default 0 (MoveIt then uses machine epsilon).
  EXPECT_EQ(goal.joint_constraints[0].tolerance_above, 0.0);
  EXPECT_EQ(goal.joint_constraints[0].tolerance_below, 0.0);
  EXPECT_EQ(goal.joint_constraints[0].weight, 1.0);
  EXPECT_TRUE(goal.position_constraints.empty());
  EXPECT_TRUE(r.path_constraints.empty());
}

TEST(RequestYaml, WrittenLayoutMatchesTheOriginal) {
  MBM_REQUIRE_SHARED();
  const auto r = mbm::loadMotionPlanRequest(
      mbm::test::sharedDir() / "problems/box_panda/request0001.yaml", mbm::test::sharedResolver());
  const std::string text = mbm::motionPlanRequestToYaml(r);
  for (const char* part :
       {"workspace_parameters:\n  min_corner: [-1, -1, -1]\n  max_corner: [1, 1, 1]\n",
        "start_state:\n  joint_state:\n    name: [panda_joint1,",
        "position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]",
        "goal_constraints:\n  - joint_constraints:\n      - joint_name: panda_joint1\n        "
        "position: 0.4534448383669427\n",
        "planner_id: BKPIECEGood\n", "group_name: panda_arm\n", "num_planning_attempts: 2\n",
        "allowed_planning_time: 60\n", "max_velocity_scaling_factor: 0\n",
        "max_acceleration_scaling_factor: 0\n"})
    EXPECT_NE(text.find(part), std::string::npos) << "missing: " << part << "\nin:\n" << text;
  EXPECT_EQ(text.find("tolerance_above"), std::string::npos);
  EXPECT_EQ(text.find("path_constraints"), std::string::npos);
}

TEST(RequestYaml, FullTestRequestValues) {
  const auto resolver = mbm::test::sharedResolver();
  const auto r =
      mbm::loadMotionPlanRequest(mbm::test::dataDir() / "scene/full_request.yaml", resolver);
  EXPECT_EQ(r.workspace.frame_id, "panda_link0");
  EXPECT_TRUE(r.workspace.min_corner == mbm::Vec3(-2, -2, -0.5));
  EXPECT_EQ(r.pipeline_id, "ompl");
  EXPECT_EQ(r.planner_id, "RRTConnectkConfigDefault");
  EXPECT_EQ(r.num_planning_attempts, 4);
  EXPECT_EQ(r.allowed_planning_time, 12.5);
  EXPECT_EQ(r.max_velocity_scaling_factor, 0.5);
  EXPECT_EQ(r.max_acceleration_scaling_factor, 0.25);

  ASSERT_EQ(r.start_state.attached.size(), 1u);
  EXPECT_EQ(r.start_state.attached[0].object.shapes[0].mesh_resource, "meshes/tetra.obj");
  EXPECT_EQ(r.start_state.attached[0].weight, 0.0);

  ASSERT_EQ(r.goal_constraints.size(), 2u);
  const auto& g = r.goal_constraints[0];
  EXPECT_EQ(g.name, "pose goal");
  ASSERT_EQ(g.joint_constraints.size(), 2u);
  EXPECT_EQ(g.joint_constraints[0].tolerance_above, 0.01);
  EXPECT_EQ(g.joint_constraints[0].tolerance_below, 0.02);
  EXPECT_EQ(g.joint_constraints[0].weight, 0.5);
  EXPECT_EQ(g.joint_constraints[1].weight, 1.0);

  ASSERT_EQ(g.position_constraints.size(), 1u);
  const auto& pc = g.position_constraints[0];
  EXPECT_EQ(pc.frame_id, "panda_link0");
  EXPECT_EQ(pc.link_name, "panda_hand");
  EXPECT_TRUE(pc.target_point_offset == mbm::Vec3(0, 0, 0.1));
  ASSERT_EQ(pc.region.size(), 3u);
  EXPECT_EQ(pc.region[0].type, mbm::Shape::Type::Box);
  EXPECT_EQ(pc.region[1].type, mbm::Shape::Type::Sphere);
  EXPECT_EQ(pc.region[2].type, mbm::Shape::Type::Mesh);
  EXPECT_TRUE(pc.region_poses[1].translation() == mbm::Vec3(0.5, 0.1, 0.4));

  ASSERT_EQ(g.orientation_constraints.size(), 1u);
  const auto& oc = g.orientation_constraints[0];
  EXPECT_EQ(oc.link_name, "panda_hand");
  EXPECT_TRUE(oc.orientation.coeffs() == mbm::Quat(0, 1, 0, 0).coeffs());  // [x,y,z,w] = [1,0,0,0]
  EXPECT_EQ(oc.absolute_z_axis_tolerance, 3.14159);
  EXPECT_EQ(oc.parameterization, 1);
  EXPECT_EQ(oc.weight, 1.0);

  EXPECT_EQ(r.path_constraints.name, "keep level");
  ASSERT_EQ(r.path_constraints.orientation_constraints.size(), 1u);
  EXPECT_EQ(r.path_constraints.orientation_constraints[0].weight, 0.75);
  EXPECT_NEAR(r.path_constraints.orientation_constraints[0].orientation.angularDistance(
                  mbm::Quat(0, 1, 1, 0).normalized()),
              0, 1e-15);
}

TEST(RequestYaml, FullTestRequestRoundTrips) {
  const auto resolver = mbm::test::sharedResolver();
  const fs::path file = mbm::test::dataDir() / "scene/full_request.yaml";
  const auto r = mbm::loadMotionPlanRequest(file, resolver);
  expectSame(r, roundTrip(r, file.string(), resolver));
  const std::string text = mbm::motionPlanRequestToYaml(r);
  EXPECT_NE(text.find("header:\n    frame_id: panda_link0"), std::string::npos) << text;
  EXPECT_NE(text.find("target_point_offset: [0, 0, 0.1]"), std::string::npos) << text;
  EXPECT_NE(text.find("parameterization: 1"), std::string::npos) << text;
  EXPECT_NE(text.find("pipeline_id: ompl"), std::string::npos) << text;
}

TEST(RequestYaml, SaveAndLoadAgain) {
  MBM_REQUIRE_SHARED();
  const auto resolver = mbm::test::sharedResolver();
  const auto r = mbm::loadMotionPlanRequest(
      mbm::test::sharedDir() / "problems/box_fetch/request0002.yaml", resolver);
  const fs::path dir =
      fs::temp_directory_path() / ("mbm_test_request_save_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path out = dir / "request0002.yaml";
  mbm::saveMotionPlanRequest(r, out);
  expectSame(r, mbm::loadMotionPlanRequest(out, resolver));
  fs::remove_all(dir);
}

TEST(RequestYaml, DefaultsWhenFieldsAreAbsent) {
  const mbm::ResourceResolver resolver;
  const auto r = mbm::parseMotionPlanRequest("group_name: arm\n", "minimal.yaml", resolver);
  const mbm::MotionPlanRequest defaults;
  EXPECT_EQ(r.group_name, "arm");
  EXPECT_EQ(r.num_planning_attempts, defaults.num_planning_attempts);
  EXPECT_EQ(r.allowed_planning_time, defaults.allowed_planning_time);
  EXPECT_TRUE(r.workspace.min_corner == defaults.workspace.min_corner);
  EXPECT_TRUE(r.start_state.empty());
  EXPECT_TRUE(r.goal_constraints.empty());
  expectSame(r, roundTrip(r, "minimal.yaml", resolver));
}
