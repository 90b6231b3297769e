// The sphere layer changes no answer (issue 15): on 100 000 random states of each built-in and
// real robot (Panda, UR5, Fetch, Baxter), spread over scenes sampled from their problem
// configs, every verdict with the layer is the verdict without it; rows of states along
// straight motions give the same first colliding state; two threads sharing a world answer
// as one. The layer must also certify a good share of the free states (else it only costs).
#include "fixture.h"

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/problem_config.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene_sampler.h>

#include <string>
#include <thread>
#include <vector>

namespace mbm {
namespace {

struct IdentityCase {
  const char* label;
  const char* robot;  // a built-in robot, or a description under ../shared
  bool real;
  const char* robot_name;  // the configs' suffix: box_<name>.yaml
  /// Whether the spheres certify whole states (a tenth of the free ones at least). Neighbouring
  /// links whose spheres always touch (the UR5's base and upper arm, the Panda's link5 and
  /// link7, the Fetch's torso and shoulder) are cleared by configuration-space tables of their
  /// exact geometry; without those no state of these robots was certified whole.
  bool certifies;
};

std::ostream& operator<<(std::ostream& os, const IdentityCase& c) { return os << c.label; }

std::vector<double> groupSample(const RobotModel& m, const GroupModel& g, Rng& rng) {
  std::vector<double> q(g.variables.size());
  for (std::size_t d = 0; d < q.size(); ++d) {
    const JointModel& j = m.joint(g.active_joints[d]);
    q[d] = rng.uniform(j.lower, j.upper);
  }
  return q;
}

class SphereIdentity : public ::testing::TestWithParam<IdentityCase> {};

TEST_P(SphereIdentity, VerdictsAreTheExactChecksOnOneHundredThousandStates) {
  const IdentityCase& c = GetParam();
  if (c.real) MBM_REQUIRE_SHARED();
  const ResourceResolver resolver = c.real ? test::sharedResolver() : ResourceResolver();
  const std::string robot = c.real ? (test::sharedDir() / c.robot).string() : std::string(c.robot);
  const RobotModelPtr model = loadRobot(robot, resolver, false);
  const std::vector<std::string> scenes = {"box", "bookshelf_small", "table_pick"};
  const std::size_t per_scene = 100000 / scenes.size() + 1;
  std::size_t states = 0, valid = 0, certified = 0, rows_valid = 0, proved = 0, checks = 0, free_motions = 0;
  Rng rng(2024);
  for (const std::string& scene_name : scenes) {
    SCOPED_TRACE(scene_name);
    const auto config_file = test::sourceDir() / "configs/problems" / (scene_name + "_" + c.robot_name + ".yaml");
    ASSERT_TRUE(std::filesystem::exists(config_file)) << config_file;
    const ProblemConfig config = loadProblemConfig(config_file, resolver, robot);
    const SceneSampler sampler = SceneSampler::load(config, resolver, model);
    bool ok = false;
    const PlanningScene scene = sampler.sample(rng, ok);
    ASSERT_TRUE(ok);
    const GroupModel& group = model->group(config.planning_group);
    CollisionOptions with, without;
    with.sphere_layer_on_fast_path = true;
    without.sphere_layer = false;
    const auto w_with = CollisionWorld::create(model, scene, with);
    const auto w_without = CollisionWorld::create(model, scene, without);
    ASSERT_TRUE(w_with->usesSphereLayer());
    CollisionContext a(w_with), b(w_without);
    KinematicState s(model), t(model);
    if (!scene.robot_state.empty()) {
      s.apply(scene.robot_state);
      t.apply(scene.robot_state);
    }
    const std::size_t n = static_cast<std::size_t>(model->variableCount());
    std::vector<double> rows;
    std::vector<char> exact;
    std::size_t disagreements = 0;
    for (std::size_t i = 0; i < per_scene; ++i) {
      const std::vector<double> q = groupSample(*model, group, rng);
      s.setGroupPositions(group, q.data());
      t.setGroupPositions(group, q.data());
      const bool va = a.isValid(s), vb = b.isValid(t);
      disagreements += va != vb;
      valid += vb;
      if (rows.size() < 4000 * n) {
        rows.insert(rows.end(), t.positions().data(), t.positions().data() + n);
        exact.push_back(vb);
      }
    }
    EXPECT_EQ(disagreements, 0u);
    states += per_scene;
    // Rows: windows of 9 states, the first colliding one of each.
    for (std::size_t first = 0; first + 9 <= exact.size(); first += 9) {
      std::size_t expected = 9;
      for (std::size_t k = 0; k < 9 && expected == 9; ++k)
        if (!exact[first + k]) expected = k;
      ASSERT_EQ(a.firstCollision(s, rows.data() + first * n, 9, n), expected) << "window at " << first;
      ASSERT_EQ(a.anyCollision(s, rows.data() + first * n, 9, n), expected < 9) << "window at " << first;
    }
    // Every row one at a time too: how many of the free ones the spheres clear whole.
    for (std::size_t i = 0; i < exact.size(); ++i) {
      ASSERT_EQ(a.firstCollision(s, rows.data() + i * n, 1, n) == 1, exact[i] != 0) << "row " << i;
      rows_valid += exact[i];
    }
    certified += a.certifiedCount();
    proved += a.provedCount();
    checks += a.checkCount();
    // The straight motion qa -> qb in `steps` steps into `motion`; returns the exact check's
    // first colliding state (steps + 1 when none).
    std::vector<double> motion(41 * n);
    auto straight = [&](const std::vector<double>& qa, const std::vector<double>& qb, int steps) {
      std::size_t expected = static_cast<std::size_t>(steps) + 1;
      std::vector<double> q(qa.size());
      for (int k = 0; k <= steps; ++k) {
        for (std::size_t d = 0; d < q.size(); ++d) q[d] = qa[d] + (qb[d] - qa[d]) * (k / static_cast<double>(steps));
        t.setGroupPositions(group, q.data());
        std::copy(t.positions().data(), t.positions().data() + n, motion.data() + static_cast<std::size_t>(k) * n);
        if (expected == static_cast<std::size_t>(steps) + 1 && !b.isValid(t)) expected = static_cast<std::size_t>(k);
      }
      return expected;
    };
    // Straight motions between random states, 40 steps each: the first colliding step, and
    // whether any state collides when taken in any order (anyCollision, the planners' motion
    // check).
    for (int m = 0; m < 200; ++m) {
      const std::vector<double> qa = groupSample(*model, group, rng), qb = groupSample(*model, group, rng);
      const std::size_t expected = straight(qa, qb, 40);
      ASSERT_EQ(a.firstCollision(s, motion.data(), 41, n), expected) << "motion " << m;
      ASSERT_EQ(a.anyCollision(s, motion.data(), 41, n), expected < 41) << "motion " << m;
    }
    // Short motions (0.15 rad per joint at most) from free states, many of them free: the same.
    for (int m = 0; m < 300; ++m) {
      std::vector<double> qa = groupSample(*model, group, rng);
      for (int tries = 0; tries < 1000; ++tries) {
        t.setGroupPositions(group, qa.data());
        if (b.isValid(t)) break;
        qa = groupSample(*model, group, rng);
      }
      std::vector<double> qb = qa;
      for (double& x : qb) x += rng.uniform(-0.15, 0.15);
      const std::size_t expected = straight(qa, qb, 10);
      free_motions += expected == 11;
      ASSERT_EQ(a.firstCollision(s, motion.data(), 11, n), expected) << "short motion " << m;
      ASSERT_EQ(a.anyCollision(s, motion.data(), 11, n), expected < 11) << "short motion " << m;
    }
    // Two threads with their own contexts on the shared world answer as one thread did.
    // (single states through isValid, batches through the sphere layer).
    std::vector<char> verdicts[2];
    std::vector<std::uint8_t> batches[2];
    auto work = [&](int k) {
      CollisionContext ctx(w_with);
      KinematicState st(model);
      if (!scene.robot_state.empty()) st.apply(scene.robot_state);
      for (std::size_t i = 0; i < exact.size(); ++i) {
        st.positions() = Eigen::Map<const VecX>(rows.data() + i * n, static_cast<Eigen::Index>(n));
        verdicts[k].push_back(ctx.isValid(st));
      }
      batches[k].resize(exact.size());
      ctx.validStates(st, rows.data(), exact.size(), n, batches[k].data());
    };
    std::thread t0(work, 0), t1(work, 1);
    t0.join();
    t1.join();
    const std::vector<std::uint8_t> expected_batch(exact.begin(), exact.end());
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(verdicts[k], exact);
      EXPECT_EQ(batches[k], expected_batch);
    }
  }
  RecordProperty("valid", static_cast<int>(valid));
  RecordProperty("certified", static_cast<int>(certified));
  RecordProperty("proved", static_cast<int>(proved));
  std::printf("%s: %zu states, %zu valid; rows checked one at a time: %zu free; of %zu checks (isValid, rows, "
              "windows), %zu certified free by the spheres, %zu proved colliding by core spheres; %zu of 900 short "
              "motions free\n",
              c.label, states, valid, rows_valid, checks, certified, proved, free_motions);
  // Spheres inside the links meet the scenes' boxes and each other (the real UR5's concave
  // meshes have none: its few proofs come from its convex links).
  EXPECT_GT(proved, 0u);
  EXPECT_GT(valid, states / 20);
  EXPECT_GT(free_motions, 0u);  // of the short motions: both verdicts were exercised
  // certified counts the rows (and the windows' rows) the spheres cleared whole.
  if (c.certifies) {
    EXPECT_GT(certified, rows_valid / 10) << "the spheres certify too few free states to pay";
  }
  // Every check is certified, proved or exact (isValid takes the layer too for mesh robots).
  EXPECT_LE(certified + proved, checks);
}

INSTANTIATE_TEST_SUITE_P(
    Robots, SphereIdentity,
    ::testing::Values(IdentityCase{"builtin_panda", "panda", false, "panda", true},
                      IdentityCase{"builtin_ur5", "ur5", false, "ur5", true},
                      IdentityCase{"builtin_fetch", "fetch", false, "fetch", true},
                      IdentityCase{"builtin_baxter", "baxter", false, "baxter", true},
                      IdentityCase{"real_panda", "packages/motion_bench_maker/configs/robots/panda.yaml", true, "panda", true},
                      IdentityCase{"real_ur5", "robots/ur5.yaml", true, "ur5", true},
                      IdentityCase{"real_fetch", "packages/motion_bench_maker/configs/robots/fetch.yaml", true, "fetch", true},
                      IdentityCase{"real_baxter", "robots/baxter.yaml", true, "baxter", true}),
    [](const ::testing::TestParamInfo<IdentityCase>& info) { return std::string(info.param.label); });

}  // namespace
}  // namespace mbm
