// The primitive fast path (engine/collision/primitive_path.h) against the general Bullet path:
// every pair of sphere, capsule, box and cylinder at random poses and at hand-made gaps
// (touching, 1e-4 apart, 1e-4 deep, with and without padding), then the built-in Panda in box
// scenes at random states; and the forward kinematics it relies on against a plain reference.
#include "fixture.h"

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace mbm {
namespace {

constexpr double kPi = std::numbers::pi;

// Shape kinds as URDF collision elements centred on the link frame (capsules: a cylinder with
// a sphere on each end cap, fused into a capsule), and their half extent along x and along z.
struct Kind {
  const char* name;
  std::string urdf;
  double half_x, half_z;
};

const Kind kKinds[] = {
    {"sphere", "<collision><geometry><sphere radius=\"0.1\"/></geometry></collision>", 0.1, 0.1},
    {"capsule",
     "<collision><geometry><cylinder length=\"0.3\" radius=\"0.06\"/></geometry></collision>"
     "<collision><origin xyz=\"0 0 0.15\"/><geometry><sphere radius=\"0.06\"/></geometry></collision>"
     "<collision><origin xyz=\"0 0 -0.15\"/><geometry><sphere radius=\"0.06\"/></geometry></collision>",
     0.06, 0.21},
    {"box", "<collision><geometry><box size=\"0.2 0.12 0.34\"/></geometry></collision>", 0.1, 0.17},
    {"cylinder", "<collision><geometry><cylinder length=\"0.08\" radius=\"0.13\"/></geometry></collision>", 0.13,
     0.04},
    {"long cylinder", "<collision><geometry><cylinder length=\"0.4\" radius=\"0.05\"/></geometry></collision>",
     0.05, 0.2},
};

// A fixed link with shape `anchor` and a link with shape `mover` that translates along x, y, z
// and turns about x, y, z: their pair is a self pair of the robot.
std::string pairRobot(const Kind& anchor, const Kind& mover) {
  std::string u = "<robot name=\"pair\"><link name=\"base\"/><link name=\"anchor\">" + anchor.urdf + "</link>";
  const char* names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int i = 0; i < 5; ++i) u += std::string("<link name=\"l") + names[i] + "\"/>";
  u += "<link name=\"mover\">" + mover.urdf + "</link>";
  u += "<joint name=\"fix\" type=\"fixed\"><parent link=\"base\"/><child link=\"anchor\"/></joint>";
  const char* axes[] = {"1 0 0", "0 1 0", "0 0 1", "1 0 0", "0 1 0", "0 0 1"};
  std::string parent = "base";
  for (int i = 0; i < 6; ++i) {
    const std::string child = i < 5 ? std::string("l") + names[i] : "mover";
    u += std::string("<joint name=\"") + names[i] + "\" type=\"" + (i < 3 ? "prismatic" : "continuous") +
         "\"><parent link=\"" + parent + "\"/><child link=\"" + child + "\"/><axis xyz=\"" + axes[i] +
         "\"/><limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/></joint>";
    parent = child;
  }
  return u + "</robot>";
}

// The same robot checked by the fast path and by Bullet, at several paddings.
class PairChecker {
 public:
  PairChecker(const Kind& anchor, const Kind& mover, const PlanningScene& scene = {})
      : model_(RobotModel::fromStrings(pairRobot(anchor, mover), "", resolver_)), state_(model_) {
    for (double pad : {0.0, 0.01}) {
      CollisionOptions fast, general;
      fast.padding = general.padding = pad;
      general.primitive_fast_path = false;
      fast_.emplace_back(CollisionWorld::create(model_, scene, fast));
      general_.emplace_back(CollisionWorld::create(model_, scene, general));
    }
  }
  bool fastPathUsed() const { return fast_[0].world().usesPrimitivePath() && !general_[0].world().usesPrimitivePath(); }
  void set(const Vec3& p, const Vec3& rpy) {
    for (int i = 0; i < 3; ++i) {
      state_.setPosition(i, p[i]);
      state_.setPosition(3 + i, rpy[i]);
    }
    forwardKinematics(*model_, state_);
  }
  // pad_index 0: no padding, 1: 0.01 m.
  bool fast(int pad_index) { return fast_[static_cast<std::size_t>(pad_index)].inCollision(state_); }
  bool general(int pad_index) { return general_[static_cast<std::size_t>(pad_index)].inCollision(state_); }
  // Whether the general path's answer changes when the padding moves by 1e-6: the pair is then
  // within rounding of the threshold and either answer is right.
  bool nearThreshold(double pad) {
    bool answers[2];
    for (int k = 0; k < 2; ++k) {
      CollisionOptions o;
      o.padding = std::max(pad + (k ? 1e-6 : -1e-6), 0.0);
      o.primitive_fast_path = false;
      CollisionContext ctx(CollisionWorld::create(model_, PlanningScene{}, o));
      answers[k] = ctx.inCollision(state_);
    }
    return answers[0] != answers[1];
  }

 private:
  ResourceResolver resolver_;
  RobotModelPtr model_;
  KinematicState state_;
  std::vector<CollisionContext> fast_, general_;
};

TEST(PrimitivePath, AgreesWithBulletForEveryPairAtRandomPoses) {
  Rng rng(17);
  for (const Kind& a : kKinds)
    for (const Kind& b : kKinds) {
      PairChecker c(a, b);
      ASSERT_TRUE(c.fastPathUsed()) << a.name << " / " << b.name;
      int hits = 0, misses = 0, near = 0;
      for (int i = 0; i < 3000; ++i) {
        const double reach = std::max(a.half_x, a.half_z) + std::max(b.half_x, b.half_z) + 0.02;
        c.set(Vec3(rng.uniform(-reach, reach), rng.uniform(-reach, reach), rng.uniform(-reach, reach)),
              Vec3(rng.uniform(-kPi, kPi), rng.uniform(-kPi, kPi), rng.uniform(-kPi, kPi)));
        for (int pad = 0; pad < 2; ++pad) {
          const bool general = c.general(pad);
          if (c.fast(pad) == general) {
            (general ? hits : misses) += 1;
            continue;
          }
          ++near;
          EXPECT_TRUE(c.nearThreshold(pad ? 0.01 : 0.0))
              << a.name << " / " << b.name << " state " << i << " padding " << (pad ? 0.01 : 0.0)
              << ": fast path says " << (general ? "free" : "colliding") << ", Bullet the opposite";
        }
      }
      // The poses cover both answers, so the comparison means something.
      EXPECT_GT(hits, 300) << a.name << " / " << b.name;
      EXPECT_GT(misses, 300) << a.name << " / " << b.name;
      EXPECT_LE(near, 3) << a.name << " / " << b.name;
    }
}

TEST(PrimitivePath, HandMadeGapsAlongTheAxes) {
  // Side by side along x, end to end along z, and side by side with the mover turned a quarter
  // about x (its z extent then lies along y); each at gaps of 1e-4, 0 and -1e-4 beyond the
  // padding.
  for (const Kind& a : kKinds)
    for (const Kind& b : kKinds) {
      PairChecker c(a, b);
      for (int pad = 0; pad < 2; ++pad) {
        const double padding = pad ? 0.01 : 0.0;
        for (double gap : {1e-4, 0.0, -1e-4}) {
          struct Placement {
            const char* what;
            Vec3 p, rpy;
          };
          const double g = padding + gap;
          const Placement placements[] = {
              {"along x", Vec3(a.half_x + b.half_x + g, 0, 0), Vec3::Zero()},
              {"along z", Vec3(0, 0, a.half_z + b.half_z + g), Vec3::Zero()},
              {"along -x, turned", Vec3(-(a.half_x + b.half_x + g), 0, 0), Vec3(kPi / 2, 0, 0)},
          };
          for (const Placement& pl : placements) {
            c.set(pl.p, pl.rpy);
            const std::string where = std::string(a.name) + " / " + b.name + " " + pl.what + ", padding " +
                                      std::to_string(padding) + ", gap " + std::to_string(gap);
            const bool fast = c.fast(pad);
            if (gap != 0) {
              EXPECT_EQ(fast, gap < 0) << where;
              EXPECT_EQ(fast, c.general(pad)) << where;
            }
          }
        }
      }
    }
}

TEST(PrimitivePath, WorldObjectsOfEveryKind) {
  // A sphere, a box and a cylinder in the world (turned), against each robot shape.
  PlanningScene scene;
  const Pose turned = makePose(Vec3(0.05, -0.02, 0.03), Quat(Eigen::AngleAxisd(0.6, Vec3(1, 2, 3).normalized())));
  const Shape shapes[] = {Shape{Shape::Type::Sphere, {0.08}, nullptr, "", Vec3::Ones(), {}},
                          Shape{Shape::Type::Box, {0.3, 0.1, 0.2}, nullptr, "", Vec3::Ones(), {}},
                          Shape{Shape::Type::Cylinder, {0.25, 0.07}, nullptr, "", Vec3::Ones(), {}}};
  Rng rng(23);
  for (const Shape& shape : shapes)
    for (const Kind& mover : kKinds) {
      CollisionObject o;
      o.id = "thing";
      o.shapes = {shape};
      o.shape_poses = {turned};
      scene.objects = {o};
      // The anchor (a tiny sphere far away) never touches anything.
      const Kind far{"far", "<collision><origin xyz=\"5 5 5\"/><geometry><sphere radius=\"0.01\"/></geometry></collision>",
                     0, 0};
      PairChecker c(far, mover, scene);
      ASSERT_TRUE(c.fastPathUsed());
      int disagreements = 0, hits = 0;
      for (int i = 0; i < 2000; ++i) {
        const double reach = 0.35;
        c.set(Vec3(rng.uniform(-reach, reach), rng.uniform(-reach, reach), rng.uniform(-reach, reach)),
              Vec3(rng.uniform(-kPi, kPi), rng.uniform(-kPi, kPi), rng.uniform(-kPi, kPi)));
        for (int pad = 0; pad < 2; ++pad) {
          const bool general = c.general(pad);
          hits += general ? 1 : 0;
          if (c.fast(pad) != general) ++disagreements;
        }
      }
      EXPECT_LE(disagreements, 2) << mover.name;
      EXPECT_GT(hits, 200) << mover.name;
    }
}

// ---- The built-in Panda ------------------------------------------------------------------------

struct PandaCase {
  RobotModelPtr model;
  PlanningScene scene;
};

void crossCheckPanda(const PandaCase& pc, std::size_t states, std::uint64_t seed) {
  const GroupModel& arm = pc.model->group("panda_arm");
  // The built-in Panda's neighbouring links sit closer than a centimetre: a small padding.
  for (double pad : {0.0, 0.002}) {
    CollisionOptions fast, general;
    fast.padding = general.padding = pad;
    general.primitive_fast_path = false;
    CollisionContext f(CollisionWorld::create(pc.model, pc.scene, fast));
    CollisionContext g(CollisionWorld::create(pc.model, pc.scene, general));
    ASSERT_TRUE(f.world().usesPrimitivePath());
    KinematicState s(pc.model);
    if (!pc.scene.robot_state.empty()) s.apply(pc.scene.robot_state);
    Rng rng(seed);
    std::vector<double> q(arm.active_joints.size());
    std::size_t valid = 0, disagreements = 0;
    for (std::size_t i = 0; i < states; ++i) {
      for (std::size_t d = 0; d < q.size(); ++d) {
        const JointModel& j = pc.model->joint(arm.active_joints[d]);
        q[d] = rng.uniform(j.lower, j.upper);
      }
      s.setGroupPositions(arm, q.data());
      const bool fast_valid = f.isValid(s);
      const bool general_valid = g.isValid(s);
      valid += general_valid ? 1 : 0;
      if (fast_valid != general_valid) ++disagreements;
    }
    EXPECT_EQ(disagreements, 0u) << "padding " << pad;
    EXPECT_GT(valid, states / 10) << "padding " << pad;
    EXPECT_LT(valid, states * 9 / 10) << "padding " << pad;
  }
}

TEST(PrimitivePath, BuiltinPandaInTheBuiltinBoxAgreesWithBullet) {
  ResourceResolver resolver;
  PandaCase pc{loadRobot("panda", resolver), loadPlanningScene(test::sourceDir() / "assets/scenes/box.yaml", resolver)};
  crossCheckPanda(pc, 20000, 3);
}

TEST(PrimitivePath, BuiltinPandaInBoxPandaScene0001AgreesWithBullet) {
  MBM_REQUIRE_SHARED();
  const ResourceResolver resolver = test::sharedResolver();
  PandaCase pc{loadRobot("panda", resolver),
               loadPlanningScene(test::sharedDir() / "problems/box_panda/scene0001.yaml", resolver)};
  crossCheckPanda(pc, 20000, 4);
}

TEST(PrimitivePath, MeshesKeepTheGeneralPath) {
  MBM_REQUIRE_SHARED();
  const ResourceResolver resolver = test::sharedResolver();
  auto model = RobotModel::load(
      loadRobotDescription(test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml", resolver),
      resolver);
  EXPECT_FALSE(CollisionWorld::create(model, PlanningScene{})->usesPrimitivePath());
}

// ---- Forward kinematics ------------------------------------------------------------------------

// Link poses by the textbook product parent * origin * joint motion, with std::sin/std::cos.
std::vector<Pose> referencePoses(const RobotModel& m, const KinematicState& s) {
  std::vector<Pose> poses(m.links().size(), Pose::Identity());
  poses[0] = s.rootPose();
  for (const JointModel& j : m.joints()) {
    double q = j.variable >= 0 ? s.position(j.variable) : 0.0;
    if (j.mimic_source >= 0) q = j.mimic_multiplier * s.position(m.joint(j.mimic_source).variable) + j.mimic_offset;
    Pose motion = Pose::Identity();
    if (j.type == JointModel::Type::Revolute || j.type == JointModel::Type::Continuous)
      motion.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
    else if (j.type == JointModel::Type::Prismatic)
      motion.translation() = j.axis * q;
    poses[static_cast<std::size_t>(j.child_link)] = poses[static_cast<std::size_t>(j.parent_link)] * j.origin * motion;
  }
  return poses;
}

void expectSamePoses(const RobotModelPtr& model, Rng& rng, double spread) {
  KinematicState s(model);
  for (int i = 0; i < 500; ++i) {
    for (int v = 0; v < static_cast<int>(model->variableCount()); ++v) s.setPosition(v, rng.uniform(-spread, spread));
    s.setRootPose(makePose(Vec3(rng.uniform(-1, 1), 0.2, 0.1), Quat(Eigen::AngleAxisd(rng.uniform(-3, 3), Vec3(1, 1, 0).normalized()))));
    forwardKinematics(*model, s);
    const auto ref = referencePoses(*model, s);
    for (std::size_t l = 0; l < ref.size(); ++l) {
      ASSERT_LT((s.linkPose(static_cast<int>(l)).matrix() - ref[l].matrix()).cwiseAbs().maxCoeff(), 1e-12 * (1 + spread))
          << model->links()[l].name << " at state " << i << " (angles up to " << spread << ")";
    }
  }
}

TEST(KinematicsForCollision, MatchesTheTextbookProduct) {
  ResourceResolver resolver;
  auto panda = loadRobot("panda", resolver);
  Rng rng(8);
  expectSamePoses(panda, rng, 3.0);
  expectSamePoses(panda, rng, 2000.0);  // many turns: the reduction of the angle
  expectSamePoses(panda, rng, 3e5);     // beyond the fast reduction: libm
  auto pair = RobotModel::fromStrings(pairRobot(kKinds[1], kKinds[2]), "", resolver);
  expectSamePoses(pair, rng, 3.0);
}

}  // namespace
}  // namespace mbm
