// Cross-check of mbm's Bullet collision checker against an independent one: the MoveIt-style
// FCL checker of bench/fcl_checker.h (exact triangle meshes under OBBRSS trees). At random
// states of real robots in the original's scenes the two must agree on validity, except where
// the disagreement is within 1 mm: the checker that reports a collision reports every pair
// shallower than 1 mm, or the other one finds those pairs closer than 1 mm. (FCL's
// penetration_depth between two triangle meshes is a per-triangle estimate that can read
// ~1 mm for a graze of a few micrometres, so FCL-only collisions are mostly settled by mbm's
// distance.)
#include "fixture.h"

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#ifdef MBM_HAVE_FCL_BASELINE
#include "fcl_checker.h"
#endif

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace mbm {
namespace {

constexpr std::uint64_t kSeed = 7;
constexpr double kTolerance = 1e-3;  // m
constexpr std::size_t kShown = 5;    // disagreements listed in a failure

struct Case {
  const char* robot;  // description YAML under ../shared
  const char* group;
  const char* scene;  // under ../shared/problems
  std::size_t states;
  std::uint64_t index;  // seed index
};

#ifdef MBM_HAVE_FCL_BASELINE

using Pair = std::pair<std::string, std::string>;
Pair unordered(const std::string& a, const std::string& b) {
  return a < b ? Pair{a, b} : Pair{b, a};
}

std::string mm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f mm", m * 1e3);
  return buf;
}

std::string describeState(const KinematicState& state, const GroupModel& group) {
  std::ostringstream out;
  out << "[";
  const VecX q = state.groupPositions(group);
  for (Eigen::Index i = 0; i < q.size(); ++i) out << (i ? ", " : "") << q[i];
  out << "]";
  return out.str();
}

struct Summary {
  std::size_t checked = 0;
  std::size_t colliding = 0;  // both say collision
  std::size_t free = 0;       // both say free
  std::size_t tolerated = 0;  // disagreements within kTolerance
  std::size_t real = 0;       // disagreements beyond it
  double worst_tolerated = 0.0;  // deepest penetration the colliding side saw among them
  std::vector<std::string> shown;
  std::vector<std::string> tolerated_shown;
};

void crossCheck(const Case& c) {
  const auto resolver = test::sharedResolver();
  const auto model = RobotModel::load(
      loadRobotDescription(test::sharedDir() / c.robot, resolver), resolver);
  const PlanningScene scene =
      loadPlanningScene(test::sharedDir() / "problems" / c.scene, resolver);
  CollisionContext mbm(CollisionWorld::create(model, scene));
  CollisionOptions padded_options;
  padded_options.padding = kTolerance;
  CollisionContext mbm_padded(CollisionWorld::create(model, scene, padded_options));
  FclChecker fcl(model, scene);

  const GroupModel& group = model->group(c.group);
  KinematicState state(model);
  state.setToDefault();
  if (!scene.robot_state.empty()) state.apply(scene.robot_state, c.scene);
  Rng rng(deriveSeed(kSeed, c.index));
  std::vector<double> values(group.active_joints.size());
  std::vector<Contact> found;

  Summary s;
  for (std::size_t i = 0; i < c.states; ++i) {
    for (std::size_t d = 0; d < values.size(); ++d) {
      const JointModel& j = model->joint(group.active_joints[d]);
      values[d] = rng.uniform(j.lower, j.upper);
    }
    state.setGroupPositions(group, values.data());
    forwardKinematics(*model, state);
    const bool mbm_hit = mbm.inCollision(state);
    const bool fcl_hit = fcl.inCollision(state);
    ++s.checked;
    if (mbm_hit == fcl_hit) {
      ++(mbm_hit ? s.colliding : s.free);
      continue;
    }
    // A disagreement: every pair the colliding side reports must be within the tolerance,
    // by its own depth or by the other side's distance.
    bool within = true;
    double deepest = 0.0;  // the colliding side's deepest pair
    std::ostringstream why;
    if (mbm_hit) {
      found.clear();
      mbm.contacts(state, found);
      within = !found.empty();
      for (const Contact& k : found) {
        const double dist = fcl.pairDistance(state, k.body_a, k.body_b);
        within = within && (k.depth < kTolerance || dist < kTolerance);
        deepest = std::max(deepest, k.depth);
        why << " " << k.body_a << "/" << k.body_b << ": mbm depth " << mm(k.depth)
            << ", FCL distance " << mm(dist) << ";";
      }
    } else {
      const auto fcl_contacts = fcl.contacts(state);
      // Pairs mbm finds closer than kTolerance, with mbm's signed distance (-depth).
      found.clear();
      mbm_padded.contacts(state, found);
      std::map<Pair, double> near;
      for (const Contact& k : found) near[unordered(k.body_a, k.body_b)] = -k.depth;
      within = !fcl_contacts.empty();
      for (const FclContact& k : fcl_contacts) {
        const auto it = near.find(unordered(k.body_a, k.body_b));
        within = within && (k.depth < kTolerance || it != near.end());
        deepest = std::max(deepest, k.depth);
        why << " " << k.body_a << "/" << k.body_b << ": FCL depth " << mm(k.depth) << ", mbm distance "
            << (it != near.end() ? mm(it->second) : "> 1 mm") << ";";
      }
    }
    const std::string line = "state " + std::to_string(i) + " " + describeState(state, group) + ": " +
                             (mbm_hit ? "mbm collides, FCL free:" : "FCL collides, mbm free:") +
                             why.str();
    if (within) {
      ++s.tolerated;
      s.worst_tolerated = std::max(s.worst_tolerated, deepest);
      if (s.tolerated_shown.size() < kShown) s.tolerated_shown.push_back(line);
      continue;
    }
    ++s.real;
    if (s.shown.size() < kShown) s.shown.push_back(line);
  }

  std::printf("%s (%s, %s): %zu states: %zu colliding, %zu free, %zu disagreements within 1 mm "
              "(deepest reported %s), %zu beyond\n",
              c.scene, c.robot, c.group, s.checked, s.colliding, s.free, s.tolerated,
              mm(s.worst_tolerated).c_str(), s.real);
  for (const auto& d : s.tolerated_shown) std::printf("  within 1 mm: %s\n", d.c_str());
  std::string listed;
  for (const auto& d : s.shown) listed += "\n  " + d;
  EXPECT_EQ(s.real, 0u) << s.real << " of " << s.checked
                        << " states disagree by more than 1 mm; the first:" << listed;
  // Both outcomes must be exercised.
  const double n = static_cast<double>(s.checked);
  EXPECT_GE(static_cast<double>(s.colliding), 0.05 * n) << "too few colliding states";
  EXPECT_GE(static_cast<double>(s.free), 0.05 * n) << "too few free states";
}

#define MBM_CROSS_CHECK(c) crossCheck(c)
#else
#define MBM_CROSS_CHECK(c) \
  GTEST_SKIP() << "the FCL baseline is not built (configure with -DMBM_BUILD_BENCH=ON)"
#endif

const char* const kPanda = "packages/motion_bench_maker/configs/robots/panda.yaml";

TEST(BulletVsFcl, PandaInBox) {
  MBM_REQUIRE_SHARED();
  MBM_CROSS_CHECK((Case{kPanda, "panda_arm", "box_panda/scene0001.yaml", 10000, 0}));
}

TEST(BulletVsFcl, PandaInBookshelf) {
  MBM_REQUIRE_SHARED();
  MBM_CROSS_CHECK((Case{kPanda, "panda_arm", "bookshelf_small_panda/scene0001.yaml", 10000, 1}));
}

TEST(BulletVsFcl, FetchInBox) {
  MBM_REQUIRE_SHARED();
  MBM_CROSS_CHECK((Case{"packages/motion_bench_maker/configs/robots/fetch.yaml", "arm_with_torso",
                        "box_fetch/scene0001.yaml", 10000, 2}));
}

TEST(BulletVsFcl, Ur5InBox) {
  MBM_REQUIRE_SHARED();
  MBM_CROSS_CHECK((Case{"robots/ur5.yaml", "manipulator", "box_ur5/scene0001.yaml", 3000, 3}));
}

}  // namespace
}  // namespace mbm
