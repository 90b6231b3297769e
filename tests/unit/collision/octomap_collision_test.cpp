// A scene's octomap as a collision body ("<octomap>"): its occupied leaves must collide exactly
// as boxes of their size would. Reference: the same leaves as box objects of a plain scene,
// checked by the general Bullet path; compared on both paths (primitive fast path and
// general), with and without padding, with the map placed at a turned origin, for contacts,
// the allowed collision matrix and the distance to the world.
#include "fixture.h"

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <octomap/OcTree.h>

#include <cmath>
#include <memory>
#include <string>

namespace mbm {
namespace {

// A map of 5 cm voxels around the Panda: a slab (pruned into larger leaves), a post, and a
// scatter of single cells.
std::shared_ptr<octomap::OcTree> makeTree(std::uint64_t seed, bool far_cell = false) {
  auto tree = std::make_shared<octomap::OcTree>(0.05);
  auto occupy = [&](double x, double y, double z) { tree->updateNode(octomap::point3d(x, y, z), true); };
  for (double x = 0.3; x < 0.7; x += 0.05)
    for (double y = -0.3; y < 0.3; y += 0.05)
      for (double z = 0.2; z < 0.3; z += 0.05) occupy(x + 0.025, y + 0.025, z + 0.025);
  for (double z = 0.0; z < 0.8; z += 0.05) occupy(-0.425, 0.325, z + 0.025);
  Rng rng(seed);
  for (int i = 0; i < 150; ++i) {
    const double x = rng.uniform(-0.8, 0.8), y = rng.uniform(-0.8, 0.8), z = rng.uniform(0.0, 1.2);
    if (std::hypot(x, y) > 0.3) occupy(x, y, z);  // not in the Panda's fixed base
  }
  // A few cells seen free after being occupied: they must not count.
  for (int i = 0; i < 10; ++i) {
    const octomap::point3d p(static_cast<float>(rng.uniform(-0.8, 0.8)), static_cast<float>(rng.uniform(-0.8, 0.8)),
                             static_cast<float>(rng.uniform(0.0, 1.2)));
    tree->updateNode(p, true);
    for (int k = 0; k < 5; ++k) tree->updateNode(p, false);
  }
  // A cell 2.6 km away: the map's bounds hold ~10^11 blocks, kept sparse (only non-empty ones).
  if (far_cell) occupy(1500.0, -1500.0, 1500.0);
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

// The octomap scene, and the same occupied leaves as box objects.
struct MapCase {
  PlanningScene sensed;
  PlanningScene boxes;
  std::size_t leaves = 0, pruned = 0;
};

MapCase makeCase(const Pose& origin, std::uint64_t seed, bool far_cell = false) {
  MapCase c;
  auto tree = makeTree(seed, far_cell);
  OctomapWithPose map;
  map.origin = origin;
  map.tree = tree;
  c.sensed.octomap = map;
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    ++c.leaves;
    if (it.getDepth() < tree->getTreeDepth()) ++c.pruned;
    CollisionObject o;
    o.id = "leaf" + std::to_string(c.leaves);
    Shape box;
    box.type = Shape::Type::Box;
    box.dimensions = {it.getSize(), it.getSize(), it.getSize()};
    o.shapes.push_back(box);
    o.shape_poses.push_back(Pose::Identity());
    o.pose = origin * Pose(Eigen::Translation3d(it.getX(), it.getY(), it.getZ()));
    c.boxes.objects.push_back(o);
  }
  return c;
}

struct Checkers {
  CollisionContext octo_fast, octo_general, reference;
};

Checkers makeCheckers(const RobotModelPtr& model, const MapCase& c, double pad) {
  CollisionOptions fast, general;
  fast.padding = general.padding = pad;
  fast.check_self = general.check_self = false;  // the world only: self collisions would hide it
  general.primitive_fast_path = false;
  return {CollisionContext(CollisionWorld::create(model, c.sensed, fast)),
          CollisionContext(CollisionWorld::create(model, c.sensed, general)),
          CollisionContext(CollisionWorld::create(model, c.boxes, general))};
}

void randomArm(const RobotModel& model, const GroupModel& arm, Rng& rng, KinematicState& s) {
  std::vector<double> q(arm.active_joints.size());
  for (std::size_t d = 0; d < q.size(); ++d) {
    const JointModel& j = model.joint(arm.active_joints[d]);
    q[d] = rng.uniform(j.lower, j.upper);
  }
  s.setGroupPositions(arm, q.data());
}

void expectBoxesAgree(const Pose& origin, std::uint64_t seed, bool far_cell = false) {
  ResourceResolver resolver;
  auto model = loadRobot("panda", resolver);
  const GroupModel& arm = model->group("panda_arm");
  const MapCase c = makeCase(origin, seed, far_cell);
  ASSERT_GT(c.pruned, 0u) << "the slab should be pruned into larger leaves";
  for (double pad : {0.0, 0.01}) {
    Checkers k = makeCheckers(model, c, pad);
    ASSERT_TRUE(k.octo_fast.world().usesPrimitivePath());
    ASSERT_FALSE(k.octo_general.world().usesPrimitivePath());
    EXPECT_GT(k.octo_fast.world().octomapVoxels(), c.leaves);  // pruned leaves count as their cells
    KinematicState s(model);
    Rng rng(seed + 100);
    std::size_t valid = 0, fast_wrong = 0, general_wrong = 0;
    const std::size_t n = 3000;
    for (std::size_t i = 0; i < n; ++i) {
      randomArm(*model, arm, rng, s);
      const bool ref = k.reference.isValid(s);
      valid += ref ? 1 : 0;
      if (k.octo_fast.isValid(s) != ref) ++fast_wrong;
      if (k.octo_general.isValid(s) != ref) ++general_wrong;
    }
    EXPECT_EQ(fast_wrong, 0u) << "padding " << pad;
    EXPECT_EQ(general_wrong, 0u) << "padding " << pad;
    EXPECT_GT(valid, n / 10) << "padding " << pad;
    EXPECT_LT(valid, n * 9 / 10) << "padding " << pad;
  }
}

TEST(OctomapCollision, LeavesCollideAsBoxesOfTheirSize) { expectBoxesAgree(Pose::Identity(), 3); }

TEST(OctomapCollision, AMapAtATurnedOriginToo) {
  const Pose origin = makePose(Vec3(0.05, -0.1, 0.02), Quat(Eigen::AngleAxisd(0.4, Vec3(0.2, 0.3, 1).normalized())));
  expectBoxesAgree(origin, 4);
}

// The built-in Panda's arm at random states against a map (seed), with its three checkers.
struct PandaAtMap {
  PandaAtMap(std::uint64_t seed, bool allow_map = false)
      : model(loadRobot("panda", ResourceResolver())), arm(model->group("panda_arm")),
        c(makeCase(Pose::Identity(), seed)), k(init(allow_map)), s(model), rng(seed + 1) {}
  Checkers init(bool allow_map) {
    if (allow_map) {
      c.sensed.acm.default_names = {kOctomapBody};
      c.sensed.acm.default_values = {true};
    }
    return makeCheckers(model, c, 0.0);
  }
  void next() { randomArm(*model, arm, rng, s); }
  RobotModelPtr model;
  const GroupModel& arm;
  MapCase c;
  Checkers k;
  KinematicState s;
  Rng rng;
};

TEST(OctomapCollision, AVeryLargeMapIsKeptSparse) { expectBoxesAgree(Pose::Identity(), 12, true); }

TEST(OctomapCollision, ContactsNameTheOctomap) {
  PandaAtMap p(5);
  auto& k = p.k;
  auto& s = p.s;
  std::size_t colliding = 0;
  for (int i = 0; i < 300; ++i) {
    p.next();
    const bool valid = k.octo_general.isValid(s);
    std::vector<Contact> contacts;
    k.octo_general.contacts(s, contacts);
    EXPECT_EQ(valid, contacts.empty());
    for (const Contact& ct : contacts) {
      EXPECT_EQ(ct.body_b, kOctomapBody);
      EXPECT_GE(ct.depth, -1e-9);
    }
    colliding += valid ? 0 : 1;
  }
  EXPECT_GT(colliding, 20u);
}

TEST(OctomapCollision, TheAllowedCollisionMatrixCanAllowIt) {
  PandaAtMap p(7, true);
  auto& k = p.k;
  auto& s = p.s;
  for (int i = 0; i < 300; ++i) {
    p.next();
    EXPECT_TRUE(k.octo_fast.isValid(s));
    EXPECT_TRUE(k.octo_general.isValid(s));
  }
}

TEST(OctomapCollision, DistanceToTheMapIsTheDistanceToItsBoxes) {
  PandaAtMap p(9);
  auto& k = p.k;
  auto& s = p.s;
  int apart = 0;
  for (int i = 0; i < 60; ++i) {
    p.next();
    forwardKinematics(*p.model, s);
    const double ref = k.reference.worldDistance(s);
    const double got = k.octo_general.worldDistance(s);
    if (ref > 0) {
      ++apart;
      EXPECT_NEAR(got, ref, 1e-4) << "state " << i;
    } else {
      EXPECT_LE(got, 1e-6) << "state " << i;
    }
  }
  EXPECT_GT(apart, 5);
}

TEST(OctomapCollision, AnEmptyMapIsNoBody) {
  ResourceResolver resolver;
  auto model = loadRobot("panda", resolver);
  PlanningScene scene;
  OctomapWithPose map;
  map.tree = std::make_shared<octomap::OcTree>(0.05);
  scene.octomap = map;
  auto world = CollisionWorld::create(model, scene);
  EXPECT_EQ(world->octomapVoxels(), 0u);
  KinematicState s(model);
  CollisionContext ctx(world);
  EXPECT_TRUE(ctx.isValid(s));
}

}  // namespace
}  // namespace mbm

namespace mbm {
namespace {

// The sphere layer against the octomap (through its distance field) changes no verdict.
void expectSphereLayerAgrees(const RobotModelPtr& model) {
  Pose origin = Pose::Identity();
  origin.translate(Vec3(0.02, -0.03, 0.01));
  origin.rotate(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const MapCase c = makeCase(origin, 5);
  CollisionOptions without;
  without.sphere_layer = false;
  CollisionOptions with;
  with.sphere_layer_on_fast_path = true;
  const auto w_with = CollisionWorld::create(model, c.sensed, with);
  const auto w_without = CollisionWorld::create(model, c.sensed, without);
  ASSERT_TRUE(w_with->usesSphereLayer());
  CollisionContext a(w_with), b(w_without);
  KinematicState s(model), t(model);
  const GroupModel& arm = model->group("panda_arm");
  Rng rng(9);
  std::size_t valid = 0, disagreements = 0;
  std::vector<double> q(arm.variables.size());
  for (int i = 0; i < 5000; ++i) {
    for (std::size_t d = 0; d < q.size(); ++d) {
      const JointModel& j = model->joint(arm.active_joints[d]);
      q[d] = rng.uniform(j.lower, j.upper);
    }
    s.setGroupPositions(arm, q.data());
    t.setGroupPositions(arm, q.data());
    const bool vb = b.isValid(t);
    disagreements += (a.firstCollision(s, t.positions().data(), 1, t.positions().size()) == 1) != vb;
    valid += vb;
  }
  EXPECT_EQ(disagreements, 0u);
  EXPECT_GT(valid, 500u);
  EXPECT_LT(valid, 4500u);
}

TEST(OctomapCollision, TheSphereLayerAnswersAsTheExactCheck) {
  expectSphereLayerAgrees(loadRobot("panda", ResourceResolver(), false));
}

TEST(OctomapCollision, TheSphereLayerAnswersAsTheExactCheckWithRealMeshes) {
  MBM_REQUIRE_SHARED();
  expectSphereLayerAgrees(loadRobot(
      (test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml").string(), test::sharedResolver(), false));
}

}  // namespace
}  // namespace mbm
