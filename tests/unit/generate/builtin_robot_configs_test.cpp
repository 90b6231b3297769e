// Problem configs for the built-in UR5, Baxter, ShadowHand and Fetch in the built-in environments
// (configs/problems/*_{ur5,baxter,shadowhand,fetch}.yaml): nothing outside the project, every original
// config of these robots has one here with the original's group and offsets (two ShadowHand
// thumbs excepted), and each of a quick
// subset makes 5 verified, valid problems (every config with MBM_SUITE_ALL=1; CI runs the subset).
#include "fixture.h"

#include <mbm/collision.h>
#include <mbm/generator.h>
#include <mbm/kinematics.h>
#include <mbm/log.h>
#include <mbm/problem_check.h>
#include <mbm/scene.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace mbm {
namespace {

class BuiltinRobotConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinRobotConfig, MakesFiveValidProblems) {
  setWarningsEnabled(false);
  const ResourceResolver r;  // no package path: package://mbm/... only
  const ProblemConfig c = loadProblemConfig(test::sourceDir() / "configs/problems" / (GetParam() + ".yaml"), r);
  GeneratorOptions o;
  o.planner_timeout = 5;
  // The ShadowHand's five-fingertip configs say ik_approximate: 0.5 (configs/README.md).
  const auto g = ProblemGenerator::create(c, r, o);
  for (int i = 1; i <= 5; ++i) {
    const GeneratedProblem p = g->generate(i, 1);
    ASSERT_TRUE(p.ok) << GetParam() << " problem " << i;
    const ProblemCheck check = checkProblem(g->model(), p.scene, p.request);
    EXPECT_TRUE(check.start.valid && check.goal.valid) << GetParam() << " problem " << i;
    EXPECT_GE(p.path.size(), 2u);
  }
  setWarningsEnabled(true);
}

// CI runs a quick subset; MBM_SUITE_ALL=1 at run time makes it every config in configs/problems
// (`MBM_SUITE_ALL=1 build/tests/test_generate --gtest_filter='Configs/*'`, an hour or so).
std::vector<std::string> configsToRun() {
  if (const char* all = std::getenv("MBM_SUITE_ALL"); all && std::string(all) == "1") {
    std::vector<std::string> every;
    for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() / "configs/problems"))
      if (e.path().extension() == ".yaml") every.push_back(e.path().stem().string());
    std::sort(every.begin(), every.end());
    return every;
  }
  return {"bookshelf_small_baxter", "bookshelf_tall_both_arms_baxter", "bookshelf_tall_both_arms_easy_baxter",
          "bookshelf_tall_both_arms_medium_baxter", "box_baxter", "box_shadowhand", "cage_baxter", "kitchen_baxter",
          "kitchen_shadowhand", "table_pick_baxter", "table_under_pick_baxter", "box_ur5", "kitchen_ur5",
          "table_pick_ur5", "table_under_pick_ur5", "box_fetch", "kitchen_fetch", "table_bars_fetch", "table_pick_fetch",
          "table_bars_shadowhand", "table_under_pick_shadowhand"};
}

INSTANTIATE_TEST_SUITE_P(Configs, BuiltinRobotConfig, ::testing::ValuesIn(configsToRun()));

// The ShadowHand configs whose thumb offset is the built-in hand's own (the original's is out
// of the thumb's reach; see the configs' comments), and the posture it comes from.
bool isOwnThumbConfig(const std::string& stem) {
  return stem == "table_bars_shadowhand" || stem == "table_under_pick_shadowhand";
}

TEST(BuiltinRobotConfigs, OwnThumbOffsetIsTheThumbInItsPosture) {
  setWarningsEnabled(false);
  const ResourceResolver r;
  const RobotModelPtr hand = loadRobot("shadowhand", r, false);
  KinematicState s(hand);
  s.setToDefault();
  for (const char* f : {"FF", "MF", "RF", "LF"}) {
    const std::string p(f);
    s.setNamedPositions({p + "J4", p + "J3", p + "J2", p + "J1"}, {0.0, 1.4, 0.3, 0.1});
  }
  s.setNamedPositions({"KTHJ5", "THJ4", "THJ3", "THJ2", "THJ1"}, {-0.89, 1.062, 0.2, -0.45, 1.3});
  PlanningScene empty;
  empty.robot_model_name = hand->name();
  CollisionContext ctx(CollisionWorld::create(hand, empty));
  EXPECT_TRUE(ctx.isValid(s));  // forward kinematics too; the posture is free of self-collision
  const Pose thumb = s.linkPose(hand->linkIndex("thdistal")).inverse() * s.linkPose(hand->linkIndex("ffdistal"));
  for (const char* stem : {"table_bars_shadowhand", "table_under_pick_shadowhand"}) {
    SCOPED_TRACE(stem);
    ASSERT_TRUE(isOwnThumbConfig(stem));
    const ProblemConfig c = loadProblemConfig(test::sourceDir() / "configs/problems" / (std::string(stem) + ".yaml"), r);
    ASSERT_EQ(c.ee_offsets.size(), 5u);
    EXPECT_EQ(c.ee_offsets[4].tip, "thdistal");
    const Pose& o = c.ee_offsets[4].offset;
    EXPECT_LT((o.translation() - thumb.translation()).norm(), 1e-4);  // 4 decimals
    EXPECT_LT(Eigen::AngleAxisd(o.linear().transpose() * thumb.linear()).angle(), 1e-3);
  }
  setWarningsEnabled(true);
}

// Every problem config of the original for the five built-in robots (not its pregrasp ones) is
// here, and those of the robots other than the Panda keep its planning group, base and
// end-effector offsets (the Panda's are described in docs/ENVIRONMENTS.md), but for the thumbs
// of isOwnThumbConfig.
TEST(BuiltinRobotConfigs, EveryOriginalConfigIsHereWithItsOffsets) {
  MBM_REQUIRE_SHARED();
  setWarningsEnabled(false);
  const ResourceResolver ours_r, original_r = test::sharedResolver();
  const std::filesystem::path ours = test::sourceDir() / "configs/problems",
                              original = test::sharedDir() / "packages/motion_bench_maker/configs/problems";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(original)) {
    const std::string stem = e.path().stem().string(), robot = stem.substr(stem.rfind('_') + 1);
    const bool ours_robot = robot == "panda" || robot == "baxter" || robot == "shadowhand" || robot == "ur5" || robot == "fetch";
    if (stem.rfind("pregrasp", 0) == 0 || !ours_robot) continue;  // table_bars_yumi: no built-in YuMi
    SCOPED_TRACE(stem);
    ASSERT_TRUE(std::filesystem::exists(ours / e.path().filename()));
    ++n;
    if (robot == "panda") continue;
    const ProblemConfig a = loadProblemConfig(ours / e.path().filename(), ours_r);
    const ProblemConfig b = loadProblemConfig(e.path(), original_r);
    EXPECT_EQ(a.planning_group, b.planning_group);
    EXPECT_EQ(a.ee_dependency, b.ee_dependency);
    EXPECT_TRUE(a.base_offset.isApprox(b.base_offset, 1e-9));
    ASSERT_EQ(a.ee_offsets.size(), b.ee_offsets.size());
    for (std::size_t i = 0; i < a.ee_offsets.size(); ++i) {
      const bool own_thumb = a.ee_offsets[i].tip == "thdistal" && isOwnThumbConfig(stem);
      if (!own_thumb) {
        EXPECT_TRUE(a.ee_offsets[i].offset.isApprox(b.ee_offsets[i].offset, 1e-9)) << i;
      }
      EXPECT_EQ(a.ee_offsets[i].tip, b.ee_offsets[i].tip) << i;
    }
  }
  EXPECT_EQ(n, 9 + 12 + 8 + 9 + 9);  // Panda, Baxter, ShadowHand, UR5, Fetch
  setWarningsEnabled(true);
}

// The committed sample (datasets/): every folder's manifest names a built-in robot through
// package://mbm/... and every problem's start and goal are valid with it.
TEST(CommittedDatasets, AreValidWithTheirManifestsRobot) {
  setWarningsEnabled(false);
  const ResourceResolver r;
  int datasets = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() / "datasets")) {
    if (!e.is_directory()) continue;
    SCOPED_TRACE(e.path().filename().string());
    const auto manifest = loadDatasetManifest(e.path(), r);
    ASSERT_TRUE(manifest.has_value());
    EXPECT_FALSE(manifest->ompl_file.empty());
    const RobotModelPtr model = loadRobot(manifest->robot, r, false);
    for (const ProblemFiles& f : listProblems(e.path())) {
      const ProblemCheck c =
          checkProblem(model, loadPlanningScene(f.scene, r), loadMotionPlanRequest(f.request, r));
      EXPECT_TRUE(c.start.valid && c.goal.valid) << f.name;
    }
    ++datasets;
  }
  EXPECT_GE(datasets, 47);
  setWarningsEnabled(true);
}

}  // namespace
}  // namespace mbm
