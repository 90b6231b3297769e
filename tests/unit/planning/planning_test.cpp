// Planning: every original problem solved by RRTConnect, re-validation rejects paths through
// obstacles, planner names and parameters, failure statuses, trajectory files.
#include "cli_runner.h"

#include <mbm/log.h>
#include <mbm/planning.h>
#include <mbm/problem_check.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/SimpleSetup.h>

#include <mbm/planning_context.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

using test::robotFor;

PlanningProblemPtr load(const std::string& dataset, const std::string& number) {
  const ResourceResolver r = test::sharedResolver();
  const fs::path dir = test::sharedDir() / "problems" / dataset;
  setWarningsEnabled(false);
  auto model = loadRobot(robotFor(dataset), r, false);
  auto p = PlanningProblem::create(model, loadPlanningScene(dir / ("scene" + number + ".yaml"), r),
                                   loadMotionPlanRequest(dir / ("request" + number + ".yaml"), r), {},
                                   dataset + "/" + number);
  setWarningsEnabled(true);
  return p;
}

// The original's OMPL config for the robot of a dataset.
PlannerRegistry configFor(const std::string& dataset) {
  std::string robot = "panda";
  for (const char* r : {"fetch", "ur5", "baxter"})
    if (dataset.find(r) != std::string::npos) robot = r;
  setWarningsEnabled(false);
  auto reg = PlannerRegistry::fromYaml(test::sharedDir() / "packages/motion_bench_maker/configs/ompl" /
                                       ("ompl_planning_" + robot + ".yaml"));
  setWarningsEnabled(true);
  return reg;
}

TEST(Planning, RRTConnectSolvesEveryOriginalProblem) {
  MBM_REQUIRE_SHARED();
  PlanningOptions options;
  // Generous: the Baxter's runs take up to 5 s here with some seeds, and a loaded machine
  // (the suite runs two at a time) must not turn them into timeouts.
  options.timeout = 30.0 * test::kSlowdown;
  int problems = 0;
  for (const auto& e : fs::directory_iterator(test::sharedDir() / "problems")) {
    const std::string dataset = e.path().filename().string();
    // RRTConnect as the robot's config sets it up (the Baxter's sets range 0.5).
    const PlannerRegistry reg = configFor(dataset);
    const PlannerConfig rrtc = reg.resolve(reg.knows("RRTConnectkConfigDefault") ? "RRTConnectkConfigDefault" : "RRTConnect");
    ASSERT_EQ(rrtc.type, "RRTConnect");
    for (const auto& f : listProblems(e.path())) {
      auto problem = load(dataset, f.name);
      const PlanResult r = plan(*problem, rrtc, options);
      EXPECT_TRUE(r.solved()) << problem->name() << ": " << to_string(r.status) << " " << r.message;
      if (!r.solved()) continue;
      ++problems;
      EXPECT_LT((r.path.front() - problem->start()).norm(), 1e-9) << problem->name();
      EXPECT_LT((r.path.back() - problem->goal()).norm(), 1e-5) << problem->name();
      EXPECT_TRUE(pathValid(*problem, r.path, 0.0005)) << problem->name();
      EXPECT_GT(r.collision_checks, 0u);
    }
  }
  EXPECT_GE(problems, 19);
}

// mbm's own RRTConnect (batch_rrt_connect.h) solves the same problems, with valid paths from
// the start to the goal, the same path for the same seed, and its trees in the planner data.
TEST(Planning, MbmRRTConnectSolvesEveryOriginalProblem) {
  MBM_REQUIRE_SHARED();
  int problems = 0, reseeded_differ = 0;
  for (const auto& e : fs::directory_iterator(test::sharedDir() / "problems")) {
    const std::string dataset = e.path().filename().string();
    for (const auto& f : listProblems(e.path())) {
      auto problem = load(dataset, f.name);
      // The Baxter's config sets range 0.5 (OMPL's RRTConnect does not solve it in 10 s at its
      // default range either).
      const bool baxter = dataset.find("baxter") != std::string::npos;
      // Its defaults, the fastest set-up, OMPL's algorithm (VAMP's choices off) and dynamic
      // domains.
      for (const char* spec : {baxter ? "mbm::RRTConnect:range=0.5" : "mbm::RRTConnect", "mbm::RRTConnect:range=1.0",
                               baxter ? "mbm::RRTConnect:range=0.5,direct=0,balanced=0,halton=0"
                                      : "mbm::RRTConnect:range=1.0,direct=0,balanced=0,halton=0",
                               baxter ? "mbm::RRTConnect:range=0.5,dynamic_domain=4" : "mbm::RRTConnect:range=1.0,dynamic_domain=4"}) {
        PlanningOptions options;
        options.timeout = 10.0 * test::kSlowdown;
        options.seed = 7;
        options.seeded_simplify = true;  // OMPL's simplifier draws from its process-wide seeds
        const PlannerConfig config = PlannerRegistry().resolve(spec);
        const PlanResult r = plan(*problem, config, options);
        ASSERT_TRUE(r.solved()) << problem->name() << " " << spec << ": " << to_string(r.status) << " " << r.message;
        ++problems;
        EXPECT_LT((r.path.front() - problem->start()).norm(), 1e-9) << problem->name();
        EXPECT_LT((r.path.back() - problem->goal()).norm(), 1e-5) << problem->name();
        EXPECT_TRUE(pathValid(*problem, r.path, 0.0005)) << problem->name();
        const PlanResult again = plan(*problem, config, options);
        ASSERT_EQ(again.path.size(), r.path.size()) << problem->name();
        for (std::size_t i = 0; i < r.path.size(); ++i) EXPECT_EQ(again.path[i], r.path[i]) << problem->name();
        // Another seed, other samples (the Halton sequence's shift comes from the seed).
        options.seed = 8;
        const PlanResult other = plan(*problem, config, options);
        ASSERT_TRUE(other.solved()) << problem->name() << " " << spec;
        reseeded_differ += other.path != r.path;
      }
    }
  }
  EXPECT_GE(problems, 76);
  EXPECT_GT(reseeded_differ, problems / 4);
}

TEST(Planning, MbmRRTConnectTreesAreItsPlannerData) {
  MBM_REQUIRE_SHARED();
  auto problem = load("box_panda", "0001");
  PlanningContext ctx(*problem, PlannerRegistry().resolve("mbm::RRTConnect:range=1.0"), 0.005, 3);
  ASSERT_EQ(ctx.simpleSetup().getPlanner()->getName(), "mbm::RRTConnect");
  ASSERT_EQ(ctx.simpleSetup().solve(ompl::base::timedPlannerTerminationCondition(10.0)),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  ompl::base::PlannerData data(ctx.simpleSetup().getSpaceInformation());
  ctx.simpleSetup().getPlanner()->getPlannerData(data);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  EXPECT_GE(data.numVertices(), ctx.simpleSetup().getSolutionPath().getStateCount());
  // Two trees joined by one edge: a tree on V vertices has V - 1 edges.
  EXPECT_EQ(data.numEdges(), data.numVertices() - 1);
  // Every vertex is a valid state.
  for (unsigned i = 0; i < data.numVertices(); ++i)
    EXPECT_TRUE(ctx.simpleSetup().getSpaceInformation()->isValid(data.getVertex(i).getState()));
}

TEST(Planning, RevalidationRejectsAPathThroughAnObstacle) {
  MBM_REQUIRE_SHARED();
  auto problem = load("box_panda", "0001");
  // Straight from start to goal: both ends are valid, the middle passes through the box.
  const std::vector<VecX> straight = {problem->start(), problem->goal()};
  EXPECT_FALSE(pathValid(*problem, straight, 0.0005));
  // A planned path passes.
  const PlanResult r = plan(*problem, PlannerRegistry().resolve("RRTConnect"), PlanningOptions{});
  ASSERT_TRUE(r.solved());
  EXPECT_TRUE(pathValid(*problem, r.path, 0.0005));
}

TEST(Planning, InvalidStartIsAStatusNotACrash) {
  MBM_REQUIRE_SHARED();
  const ResourceResolver res = test::sharedResolver();
  const fs::path dir = test::sharedDir() / "problems/box_panda";
  setWarningsEnabled(false);
  auto model = loadRobot(robotFor("box_panda"), res, false);
  PlanningScene scene = loadPlanningScene(dir / "scene0001.yaml", res);
  MotionPlanRequest request = loadMotionPlanRequest(dir / "request0001.yaml", res);
  setWarningsEnabled(true);
  // Fold the elbow back into the upper arm: the start self-collides.
  for (std::size_t i = 0; i < request.start_state.joint_names.size(); ++i) {
    if (request.start_state.joint_names[i] == "panda_joint4") request.start_state.joint_positions[i] = -3.0;
    if (request.start_state.joint_names[i] == "panda_joint2") request.start_state.joint_positions[i] = 0.6;
    if (request.start_state.joint_names[i] == "panda_joint6") request.start_state.joint_positions[i] = 0.2;
  }
  auto problem = PlanningProblem::create(model, scene, request);
  const PlanResult r = plan(*problem, PlannerRegistry().resolve("RRTConnect"), PlanningOptions{});
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  EXPECT_FALSE(r.solved());
  EXPECT_TRUE(r.path.empty());
}

TEST(Planning, PoseGoalsAreSampledByIk) {
  MBM_REQUIRE_SHARED();
  const ResourceResolver res = test::sharedResolver();
  const fs::path dir = test::sharedDir() / "problems/box_panda";
  setWarningsEnabled(false);
  auto model = loadRobot(robotFor("box_panda"), res, false);
  MotionPlanRequest request = loadMotionPlanRequest(dir / "request0001.yaml", res);
  auto scene = loadPlanningScene(dir / "scene0001.yaml", res);
  setWarningsEnabled(true);
  // The joint goal's hand pose, as position and orientation constraints with tolerances.
  auto joint_goal = PlanningProblem::create(model, scene, request);
  KinematicState s(model);
  s.setPositions(joint_goal->startState());
  s.setGroupPositions(joint_goal->group(), joint_goal->goal().data());
  forwardKinematics(*model, s);
  const Pose hand = s.linkPose(model->linkIndex("panda_link8"));
  request.goal_constraints[0].joint_constraints.clear();
  PositionConstraint pc;
  pc.link_name = "panda_link8";
  pc.region.push_back(Shape{Shape::Type::Box, {0.01, 0.01, 0.01}, nullptr, "", Vec3::Ones(), {}});
  pc.region_poses.push_back(Pose(Eigen::Translation3d(hand.translation())));
  OrientationConstraint oc;
  oc.link_name = "panda_link8";
  oc.orientation = Quat(hand.linear());
  oc.absolute_x_axis_tolerance = oc.absolute_y_axis_tolerance = oc.absolute_z_axis_tolerance = 0.05;
  request.goal_constraints[0].position_constraints.push_back(pc);
  request.goal_constraints[0].orientation_constraints.push_back(oc);
  auto pose_goal = PlanningProblem::create(model, scene, request);
  ASSERT_TRUE(pose_goal->isPoseGoal());
  ASSERT_TRUE(pose_goal->hasGoalState());
  const PlanResult r = plan(*pose_goal, PlannerRegistry().resolve("RRTConnect"), {});
  ASSERT_TRUE(r.solved()) << to_string(r.status);
  s.setGroupPositions(pose_goal->group(), r.path.back().data());
  forwardKinematics(*model, s);
  const Vec3 reached = s.linkPose(model->linkIndex("panda_link8")).translation();
  EXPECT_LE((reached - hand.translation()).cwiseAbs().maxCoeff(), 0.005 + 1e-6);
  // An unreachable pose: no IK solution, a status.
  request.goal_constraints[0].position_constraints[0].region_poses[0] = Pose(Eigen::Translation3d(3, 0, 0));
  auto far = PlanningProblem::create(model, scene, request);
  EXPECT_FALSE(far->hasGoalState());
  EXPECT_EQ(plan(*far, PlannerRegistry().resolve("RRTConnect"), {}).status, PlanStatus::NoIkSolution);
}

TEST(PlannerRegistry, NamesSpecsAndParameters) {
  PlannerRegistry reg;
  EXPECT_EQ(PlannerRegistry::canonicalType("geometric::BKPIECE"), "BKPIECE1");
  EXPECT_EQ(PlannerRegistry::canonicalType("rrtconnect"), "RRTConnect");
  EXPECT_GE(PlannerRegistry::plannerTypes().size(), 30u);
  const PlannerConfig c = reg.resolve("RRTConnect:range=0.5,intermediate_states=1");
  EXPECT_EQ(c.type, "RRTConnect");
  EXPECT_EQ(c.params.at("range"), "0.5");
  EXPECT_EQ(c.name, "RRTConnect:range=0.5,intermediate_states=1");
  EXPECT_INPUT_ERROR(reg.resolve("RRTConect"), "'RRTConect'", "unknown planner", "RRTConnect", "BKPIECE1");
  EXPECT_INPUT_ERROR(reg.resolve("RRTConnect:range"), "expected param=value");
}

TEST(PlannerRegistry, SweepsExpandToOneConfigPerPointNamedByItsValues) {
  PlannerRegistry reg;
  const std::vector<PlannerConfig> one = reg.resolveSweep("RRTConnect:range=0.5");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "RRTConnect:range=0.5");  // no sweep: resolve() as it is
  const std::vector<PlannerConfig> r = reg.resolveSweep("RRTConnect:range=0.1..2.0:0.1");
  ASSERT_EQ(r.size(), 20u);
  EXPECT_EQ(r[0].name, "RRTConnect[range=0.1]");
  EXPECT_EQ(r[2].name, "RRTConnect[range=0.3]");  // 12 digits: not 0.30000000000000004
  EXPECT_EQ(r[2].params.at("range"), "0.3");
  EXPECT_EQ(r[19].params.at("range"), "2");
  EXPECT_EQ(r[19].type, "RRTConnect");
  // A grid, with a fixed parameter kept; the last parameter (by name) turns fastest.
  const std::vector<PlannerConfig> g =
      reg.resolveSweep("mbm::RRTConnect:range=0.5..1.5:0.5,balanced=0..1:1,halton=0");
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g[0].name, "mbm::RRTConnect[balanced=0,halton=0,range=0.5]");
  EXPECT_EQ(g[1].name, "mbm::RRTConnect[balanced=0,halton=0,range=1]");
  EXPECT_EQ(g[3].name, "mbm::RRTConnect[balanced=1,halton=0,range=0.5]");
  EXPECT_EQ(g[5].params.at("range"), "1.5");
  EXPECT_EQ(g[5].params.at("halton"), "0");
  EXPECT_INPUT_ERROR(reg.resolveSweep("RRTConnect:range=2..1:0.1"), "'RRTConnect:range=2..1:0.1'", "range",
                     "LO..HI:STEP");
  EXPECT_INPUT_ERROR(reg.resolveSweep("RRTConnect:range=0.1..1:0"), "STEP > 0");
  EXPECT_INPUT_ERROR(reg.resolveSweep("RRTConnect:range=0.1..1"), "LO..HI:STEP", "'0.1..1'");
  EXPECT_INPUT_ERROR(reg.resolveSweep("RRTConnect:range=a..1:0.1"), "LO..HI:STEP");
  EXPECT_INPUT_ERROR(reg.resolveSweep("RRTConnect:range=0..1:0.00001"), "at most 1000 configs");
  // A grid counts every point: 40 x 40 > 1000.
  EXPECT_INPUT_ERROR(reg.resolveSweep("RRTConnect:range=0.1..4.0:0.1,intermediate_states=0..39:1"), "at most 1000 configs",
                     "1600");
  EXPECT_EQ(reg.resolveSweep("RRTConnect:range=0.001..1.0:0.001").size(), 1000u);
}

TEST(PlannerRegistry, SplitSpecsKeepsEachPlannersParameters) {
  EXPECT_EQ(PlannerRegistry::splitSpecs("RRTConnect, BiEST"), (std::vector<std::string>{"RRTConnect", "BiEST"}));
  EXPECT_EQ(PlannerRegistry::splitSpecs("RRTConnect:range=0.5,intermediate_states=1,BiEST:range=1,,"),
            (std::vector<std::string>{"RRTConnect:range=0.5,intermediate_states=1", "BiEST:range=1"}));
  EXPECT_EQ(PlannerRegistry::splitSpecs("mbm::RRTConnect:range=0.5..1.5:0.5,balanced=0..1:1,geometric::PRM"),
            (std::vector<std::string>{"mbm::RRTConnect:range=0.5..1.5:0.5,balanced=0..1:1", "geometric::PRM"}));
}

TEST(PlannerRegistry, UnknownParameterListsTheKnownOnes) {
  MBM_REQUIRE_SHARED();
  auto problem = load("box_panda", "0001");
  EXPECT_INPUT_ERROR(plan(*problem, PlannerRegistry().resolve("RRTConnect:rnage=0.5"), {}),
                     "unknown parameter 'rnage'", "range");
  // A parameter is really applied to the planner.
  const PlannerConfig c = PlannerRegistry().resolve("RRTConnect:range=0.05");
  auto planner = allocatePlanner(c, std::make_shared<ompl::base::SpaceInformation>(
                                        std::make_shared<ompl::base::RealVectorStateSpace>(2)));
  std::string range;
  ASSERT_TRUE(planner->params().getParam("range", range));
  EXPECT_EQ(std::stod(range), 0.05);
  EXPECT_TRUE(plan(*problem, c, PlanningOptions{}).solved());
}

TEST(PlannerRegistry, ReadsTheOriginalsMoveItConfigs) {
  MBM_REQUIRE_SHARED();
  const fs::path dir = test::sharedDir() / "packages/motion_bench_maker/configs/ompl";
  for (const auto& e : fs::directory_iterator(dir)) {
    setWarningsEnabled(false);
    const PlannerRegistry reg = PlannerRegistry::fromYaml(e.path());
    setWarningsEnabled(true);
    EXPECT_FALSE(reg.configs().empty()) << e.path();
  }
  const PlannerRegistry panda = PlannerRegistry::fromYaml(dir / "ompl_planning_panda.yaml");
  const PlannerConfig bk = panda.resolve("BKPIECEkConfigDefault");
  EXPECT_EQ(bk.type, "BKPIECE1");
  EXPECT_EQ(bk.params.at("border_fraction"), "0.9");
  EXPECT_FALSE(panda.group("panda_arm").planner_configs.empty());
  // A request's planner_id resolves through a config that defines it, and that planner plans.
  auto problem = load("box_panda", "0001");
  EXPECT_EQ(problem->request().planner_id, "BKPIECEGood");
  EXPECT_FALSE(panda.knows("BKPIECEGood"));  // only the Baxter's config defines it
  const PlannerRegistry baxter = PlannerRegistry::fromYaml(dir / "ompl_planning_baxter.yaml");
  const PlannerConfig good = baxter.resolve(problem->request().planner_id);
  EXPECT_EQ(good.type, "BKPIECE1");
  EXPECT_EQ(good.params.at("range"), "0.256");
  const PlanResult r = plan(*problem, good, PlanningOptions{});
  EXPECT_TRUE(r.solved()) << to_string(r.status);
  // Configs of planners OMPL 1.5 lacks load, and fail when used.
  EXPECT_INPUT_ERROR(panda.resolve("TrajOptDefault"), "TrajOpt", "not one of OMPL 1.5");
}

TEST(Trajectory, WritesAndReadsBack) {
  const std::vector<std::string> names = {"a", "b"};
  const std::vector<VecX> path = {VecX::Constant(2, 0.1), VecX::Constant(2, -1.0 / 3.0)};
  const fs::path f = fs::temp_directory_path() / "mbm_traj_test.yaml";
  saveTrajectory(names, path, f);
  const auto [n, p] = loadTrajectory(f);
  EXPECT_EQ(n, names);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1][0], -1.0 / 3.0);  // exact: 17 significant digits
  EXPECT_INPUT_ERROR(loadTrajectory(fs::temp_directory_path() / "mbm_no_such_traj.yaml"), "cannot read");
}

}  // namespace
}  // namespace mbm
