// Cross-check of mbm's octomap collision checks (engine/collision/voxel_map.h: occupied leaves
// as boxes, on the primitive fast path and on the general path) against an independent one:
// FCL's OcTree collision (fcl::OcTreed over the same octomap::OcTree, in the MoveIt-style
// baseline of bench/fcl_checker.h), on sensed scenes as `mbm sense` makes them.
//
// Robot against the world only (check_self off: self collisions would hide the world). At
// random states of the arm the verdicts must agree; a state where they differ is tolerated only
// when mbm's signed distance to the map is within a hair of zero (0.1 mm for primitives: both
// sides test the same boxes, FCL's GJK to ~1e-6 m; 1 mm for meshes, whose exact triangles in
// FCL and hulls in mbm differ as in bullet_vs_fcl_test), and only a few may be tolerated.
// Where both collide, the robot links each reports against "<octomap>" must be the same up to
// that tolerance (by mbm's depth, or mbm's contacts with that padding). On free states mbm's
// distance to the map must equal FCL's (GST_INDEP; libccd's are off by up to 0.4 mm) within it.
// Both outcomes must be common (valid share in [10 %, 90 %]), and some states must come within
// a voxel of the map. Measured (2026-12-23): no disagreement at all, on either path, in 9 000
// states (7-12 % of them within a voxel of the boundary); distances within 0.04 mm (mbm's
// Bullet distances run up to 0.04 mm long: its padded yes/no checks agree with FCL to 2 um).
// With the octomap shifted by 3 mm in FCL's copy, the verdict, link and distance checks fail.
#include "fixture.h"
#include "unit/render/render_fixture.h"

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>
#include <mbm/sensing.h>

#include <octomap/OcTree.h>

#ifdef MBM_HAVE_FCL_BASELINE
#include "fcl_checker.h"
#include "random_states.h"
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace mbm {
namespace {

constexpr std::uint64_t kSeed = 14;
constexpr std::size_t kShown = 5;  // disagreements listed in a failure

#ifdef MBM_HAVE_FCL_BASELINE

namespace fs = std::filesystem;

struct Case {
  std::string name;
  RobotModelPtr model;
  std::string group;
  PlanningScene sensed;     // octomap only
  std::size_t states = 0;
  double tolerance = 0.0;   // m: a disagreement must be closer than this to the boundary
  std::size_t max_tolerated = 0;
  std::size_t distance_states = 0;  // free states whose distance is compared with FCL's
  std::uint64_t index = 0;          // seed index
};

std::string mm(double m) { return std::to_string(m * 1e3) + " mm"; }

// The group's joint values, for a failure message.
std::string describeState(const KinematicState& state, const GroupModel& group) {
  static const Eigen::IOFormat row(Eigen::FullPrecision, Eigen::DontAlignCols, ", ", ", ", "", "", "[", "]");
  std::ostringstream out;
  out << state.groupPositions(group).transpose().format(row);
  return out.str();
}

/// Robot links in contact with the octomap, from mbm's (Contact) or FCL's (FclContact) pairs.
template <class Pairs>
std::set<std::string> mapLinks(const Pairs& contacts) {
  std::set<std::string> out;
  for (const auto& c : contacts) {
    if (c.body_b == kOctomapBody) out.insert(c.body_a);
    if (c.body_a == kOctomapBody) out.insert(c.body_b);
  }
  return out;
}

/// Senses `geometric` with `sensors` and returns its sensed scene (the octomap, no objects).
PlanningScene sense(const PlanningScene& geometric, const SensorsConfig& sensors) {
  const SensedScene s = senseScene(test::renderer(), sensors, geometric);
  EXPECT_GT(s.occupied, 100u);
  return sensedPlanningScene(geometric, s);
}

struct Summary {
  std::size_t checked = 0, colliding = 0, free = 0;
  std::size_t near_voxel = 0;       // states with |mbm distance| < one voxel (the hard band)
  std::size_t fast_vs_general = 0;  // mbm's two paths disagree
  std::size_t tolerated = 0, real = 0;
  double closest_tolerated = 0.0;    // largest |distance| among tolerated disagreements
  std::size_t link_sets = 0, link_tolerated = 0, link_real = 0;
  std::size_t distances = 0;
  double worst_distance_gap = 0.0;
  std::vector<std::string> shown, tolerated_shown, link_shown, distance_shown;
};

void crossCheck(const Case& c) {
  ASSERT_TRUE(c.sensed.octomap && c.sensed.octomap->tree);
  ASSERT_TRUE(c.sensed.objects.empty());
  const double res = c.sensed.octomap->tree->getResolution();
  CollisionOptions world_only;
  world_only.check_self = false;
  const auto fast_world = CollisionWorld::create(c.model, c.sensed, world_only);
  CollisionOptions general_options = world_only;
  general_options.primitive_fast_path = false;
  CollisionContext mbm_general(CollisionWorld::create(c.model, c.sensed, general_options));
  CollisionContext mbm(fast_world);
  CollisionOptions padded_options = general_options;
  padded_options.padding = c.tolerance;
  CollisionContext mbm_padded(CollisionWorld::create(c.model, c.sensed, padded_options));
  FclOptions fcl_options;
  fcl_options.check_self = false;
  fcl_options.indep_distance = true;  // libccd's distances are off by up to 0.4 mm here
  FclChecker fcl(c.model, c.sensed, fcl_options);
  ASSERT_TRUE(fcl.hasOctomap());
  ASSERT_GT(fast_world->octomapVoxels(), 100u);

  const GroupModel& group = c.model->group(c.group);
  KinematicState state(c.model);
  state.setToDefault();
  if (!c.sensed.robot_state.empty()) state.apply(c.sensed.robot_state, c.name);
  Rng rng(deriveSeed(kSeed, c.index));
  std::vector<Contact> found;

  Summary s;
  for (std::size_t i = 0; i < c.states; ++i) {
    bench::drawGroupState(*c.model, group, rng, state);
    forwardKinematics(*c.model, state);
    const bool mbm_hit = mbm.inCollision(state);
    const bool general_hit = mbm_general.inCollision(state);
    const bool fcl_hit = fcl.inCollision(state);
    const double dist = mbm_general.worldDistance(state);
    ++s.checked;
    if (std::abs(dist) < res) ++s.near_voxel;
    const std::string where = "state " + std::to_string(i) + " " + describeState(state, group);

    if (mbm_hit != general_hit) ++s.fast_vs_general;
    const bool hits[2] = {mbm_hit, general_hit};
    const char* const paths[2] = {"fast path", "general path"};
    for (int p = 0; p < 2; ++p) {
      if (hits[p] == fcl_hit) continue;
      const std::string line = where + ": mbm " + paths[p] + (hits[p] ? " collides, FCL free" : " free, FCL collides") +
                               "; mbm distance " + mm(dist);
      if (std::abs(dist) < c.tolerance) {
        ++s.tolerated;
        s.closest_tolerated = std::max(s.closest_tolerated, std::abs(dist));
        if (s.tolerated_shown.size() < kShown) s.tolerated_shown.push_back(line);
      } else {
        ++s.real;
        if (s.shown.size() < kShown) s.shown.push_back(line);
      }
    }

    if (general_hit && fcl_hit) {
      // The same links against the map: a link only one side reports must be within the
      // tolerance, by mbm's depth or by mbm's padded contacts.
      ++s.link_sets;
      found.clear();
      mbm_general.contacts(state, found);
      const std::set<std::string> ours = mapLinks(found);
      const std::set<std::string> theirs = mapLinks(fcl.contacts(state));
      if (ours != theirs) {
        std::vector<Contact> padded;
        mbm_padded.contacts(state, padded);
        const std::set<std::string> near = mapLinks(padded);
        bool within = true;
        std::ostringstream why;
        for (const std::string& l : ours)
          if (!theirs.count(l)) {
            double depth = 0;
            for (const Contact& k : found)
              if (k.body_a == l || k.body_b == l) depth = std::max(depth, k.depth);
            within = within && depth < c.tolerance;
            why << " " << l << " only mbm (depth " << mm(depth) << ");";
          }
        for (const std::string& l : theirs)
          if (!ours.count(l)) {
            within = within && near.count(l) > 0;
            why << " " << l << " only FCL (mbm: " << (near.count(l) ? "within " : "beyond ") << mm(c.tolerance) << ");";
          }
        if (within) {
          ++s.link_tolerated;
        } else {
          ++s.link_real;
          if (s.link_shown.size() < kShown) s.link_shown.push_back(where + ":" + why.str());
        }
      }
    }
    if (!mbm_hit && !fcl_hit && s.distances < c.distance_states) {
      ++s.distances;
      const double theirs = fcl.worldDistance(state);
      const double gap = std::abs(theirs - dist);
      s.worst_distance_gap = std::max(s.worst_distance_gap, gap);
      if (gap > c.tolerance && s.distance_shown.size() < kShown)
        s.distance_shown.push_back(where + ": mbm " + mm(dist) + ", FCL " + mm(theirs));
    }
    ++(mbm_hit ? s.colliding : s.free);
  }

  std::printf("%s: %zu states (%zu occupied voxels of %.3f m): %zu colliding, %zu free (mbm, %s); "
              "%zu within a voxel of the boundary; disagreements with FCL: %zu within %s (largest |distance| %s), "
              "%zu beyond; fast vs general path: %zu; link sets compared %zu: %zu differ within, %zu beyond; "
              "distances compared %zu, largest gap %s\n",
              c.name.c_str(), s.checked, fast_world->octomapVoxels(), res, s.colliding, s.free,
              fast_world->usesPrimitivePath() ? "fast path" : "general path", s.near_voxel,
              s.tolerated, mm(c.tolerance).c_str(), mm(s.closest_tolerated).c_str(), s.real, s.fast_vs_general,
              s.link_sets, s.link_tolerated, s.link_real, s.distances, mm(s.worst_distance_gap).c_str());
  for (const auto& d : s.tolerated_shown) std::printf("  tolerated: %s\n", d.c_str());
  auto listed = [](const std::vector<std::string>& v) {
    std::string out;
    for (const auto& d : v) out += "\n  " + d;
    return out;
  };
  EXPECT_EQ(s.real, 0u) << "verdicts differ beyond " << mm(c.tolerance) << " of the boundary:" << listed(s.shown);
  EXPECT_LE(s.tolerated, c.max_tolerated) << "too many states on the boundary disagree:" << listed(s.tolerated_shown);
  EXPECT_EQ(s.fast_vs_general, 0u) << "mbm's fast and general paths disagree";
  EXPECT_EQ(s.link_real, 0u) << "the links in contact with the map differ:" << listed(s.link_shown);
  EXPECT_LE(s.worst_distance_gap, c.tolerance) << "distances to the map differ:" << listed(s.distance_shown);
  EXPECT_GE(s.distances, std::min<std::size_t>(c.distance_states, 10));
  const double valid = static_cast<double>(s.free) / static_cast<double>(s.checked);
  EXPECT_GE(valid, 0.10) << "too few free states to say anything";
  EXPECT_LE(valid, 0.90) << "too few colliding states to say anything";
  EXPECT_GT(s.near_voxel, 0u) << "no state came within a voxel of the map";
}

/// The built-in box scene (assets/scenes/box.yaml) sensed with its sensors file, the built-in
/// Panda: every geometry a primitive, so mbm takes its fast path.
Case boxPanda(const std::string& name, const Pose& origin, std::uint64_t index) {
  const ResourceResolver resolver = ResourceResolver::fromEnvironment();
  const PlanningScene geometric = loadPlanningScene(test::sourceDir() / "assets/scenes/box.yaml", resolver);
  const SensorsConfig sensors = loadSensorsConfig(test::sourceDir() / "configs/scenes/box/sensors.yaml", resolver);
  Case c;
  c.name = name;
  c.model = loadRobot("panda", resolver);
  c.group = "panda_arm";
  c.sensed = sense(geometric, sensors);
  c.sensed.octomap->origin = origin;
  c.states = 4000;
  c.tolerance = 1e-4;
  c.max_tolerated = 2;
  c.distance_states = 300;
  c.index = index;
  return c;
}

void expectFastPath(const Case& c) {
  CollisionOptions o;
  o.check_self = false;
  EXPECT_TRUE(CollisionWorld::create(c.model, c.sensed, o)->usesPrimitivePath());
}

#define MBM_FCL_ONLY()
#else
#define MBM_FCL_ONLY() GTEST_SKIP() << "the FCL baseline is not built (configure with -DMBM_BUILD_BENCH=ON)"
#endif

TEST(OctomapVsFcl, BuiltinPandaInSensedBox) {
  MBM_FCL_ONLY();
#ifdef MBM_HAVE_FCL_BASELINE
  const Case c = boxPanda("sensed box, built-in Panda", Pose::Identity(), 0);
  expectFastPath(c);
  crossCheck(c);
#endif
}

// The same map placed at a turned and shifted origin: both checkers must place it alike.
TEST(OctomapVsFcl, BuiltinPandaInSensedBoxTurnedOrigin) {
  MBM_FCL_ONLY();
#ifdef MBM_HAVE_FCL_BASELINE
  Pose origin = Pose::Identity();
  origin.linear() = (Eigen::AngleAxisd(0.35, Vec3::UnitZ()) * Eigen::AngleAxisd(0.1, Vec3::UnitX())).toRotationMatrix();
  origin.translation() = Vec3(0.05, -0.12, 0.03);
  const Case c = boxPanda("sensed box at a turned origin, built-in Panda", origin, 1);
  expectFastPath(c);
  crossCheck(c);
#endif
}

// The real Fetch (meshes: FCL's OBBRSS trees of the triangles against mbm's hulls and mesh
// trees) in the original's box_fetch/scene0001 sensed with the original's sensors_box.yaml.
TEST(OctomapVsFcl, RealFetchInSensedBox) {
  MBM_REQUIRE_SHARED();
  MBM_FCL_ONLY();
#ifdef MBM_HAVE_FCL_BASELINE
  const ResourceResolver resolver = test::sharedResolver();
  const fs::path mbm_dir = test::sharedDir() / "packages/motion_bench_maker";
  const PlanningScene geometric = loadPlanningScene(test::sharedDir() / "problems/box_fetch/scene0001.yaml", resolver);
  const SensorsConfig sensors = loadSensorsConfig(mbm_dir / "configs/scenes/box/sensors_box.yaml", resolver);
  Case c;
  c.name = "sensed box_fetch/scene0001, real Fetch";
  c.model = loadRobot((mbm_dir / "configs/robots/fetch.yaml").string(), resolver);
  c.group = "arm_with_torso";
  c.sensed = sense(geometric, sensors);
  c.states = 1000;
  c.tolerance = 1e-3;
  c.max_tolerated = 5;
  c.distance_states = 20;  // FCL's mesh-octree distance takes about 0.3 s
  c.index = 2;
  crossCheck(c);
#endif
}

}  // namespace
}  // namespace mbm
