// Collision checking: primitive pairs against analytic distances, concave meshes, capsule
// fusion, ACM and SRDF filtering, attached objects, padding, threads, no allocation (the
// general path with the real Panda, the primitive fast path with the built-in one).
#include "alloc_counter.h"
#include "fixture.h"

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>

#include <thread>

namespace mbm {
namespace {

// A robot whose only link is a ball (radius 0.1) that moves along x, y and z.
const char* kBallRobot = R"(<robot name="ball">
  <link name="base"/><link name="lx"/><link name="ly"/>
  <link name="ball"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="x" type="prismatic"><parent link="base"/><child link="lx"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="y" type="prismatic"><parent link="lx"/><child link="ly"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="z" type="prismatic"><parent link="ly"/><child link="ball"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>)";

CollisionObject object(const std::string& id, Shape shape, const Pose& pose = Pose::Identity()) {
  CollisionObject o;
  o.id = id;
  o.shapes.push_back(std::move(shape));
  o.shape_poses.push_back(pose);
  return o;
}

Shape box(double x, double y, double z) { return Shape{Shape::Type::Box, {x, y, z}, nullptr, "", Vec3::Ones(), {}}; }
Shape sphere(double r) { return Shape{Shape::Type::Sphere, {r}, nullptr, "", Vec3::Ones(), {}}; }
Shape cylinder(double h, double r) { return Shape{Shape::Type::Cylinder, {h, r}, nullptr, "", Vec3::Ones(), {}}; }

// An L-shaped (concave) prism: the unit square minus its upper-right quarter, 1 m tall.
Shape lShapeMesh() {
  auto m = std::make_shared<Mesh>();
  const double pts[6][2] = {{0, 0}, {1, 0}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 1}};
  for (double z : {0.0, 1.0})
    for (const auto& p : pts) m->vertices.emplace_back(p[0], p[1], z);
  // Bottom and top faces (fan from vertex 0 works for this star-shaped polygon seen from 0).
  for (std::uint32_t i = 1; i + 1 < 6; ++i) {
    m->triangles.push_back({0, i + 1, i});
    m->triangles.push_back({6, 6 + i, 6 + i + 1});
  }
  for (std::uint32_t i = 0; i < 6; ++i) {
    const std::uint32_t j = (i + 1) % 6;
    m->triangles.push_back({i, j, 6 + j});
    m->triangles.push_back({i, 6 + j, 6 + i});
  }
  Shape s;
  s.type = Shape::Type::Mesh;
  s.mesh = m;
  return s;
}

class BallRobot : public ::testing::Test {
 protected:
  void SetUp() override { model_ = RobotModel::fromStrings(kBallRobot, "", resolver_); }
  bool collides(const PlanningScene& scene, const Vec3& p, double padding = 0.0) {
    CollisionOptions o;
    o.padding = padding;
    CollisionContext ctx(CollisionWorld::create(model_, scene, o));
    KinematicState s(model_);
    s.setPosition(0, p.x());
    s.setPosition(1, p.y());
    s.setPosition(2, p.z());
    return !ctx.isValid(s);
  }
  ResourceResolver resolver_;
  RobotModelPtr model_;
};

double boxDistance(const Vec3& p, const Vec3& half) {  // signed distance to an axis-aligned box
  const Vec3 q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double cylinderDistance(const Vec3& p, double h, double r) {
  const double dr = std::hypot(p.x(), p.y()) - r, dz = std::abs(p.z()) - h / 2;
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
}

TEST_F(BallRobot, PrimitivesAgreeWithAnalyticDistances) {
  const Pose turned = makePose(Vec3(0.2, -0.1, 0.3), Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized())));
  struct Case {
    const char* name;
    Shape shape;
    std::function<double(const Vec3&)> distance;  // in the shape's frame
  };
  const Case cases[] = {
      {"box", box(0.4, 0.6, 0.2), [](const Vec3& p) { return boxDistance(p, Vec3(0.2, 0.3, 0.1)); }},
      {"sphere", sphere(0.25), [](const Vec3& p) { return p.norm() - 0.25; }},
      {"cylinder", cylinder(0.5, 0.15), [](const Vec3& p) { return cylinderDistance(p, 0.5, 0.15); }},
  };
  Rng rng(42);
  for (const auto& c : cases) {
    PlanningScene scene;
    scene.objects.push_back(object("obj", c.shape, turned));
    int hits = 0, misses = 0, checked = 0;
    for (int i = 0; i < 400; ++i) {
      const Vec3 p(rng.uniform(-0.4, 0.8), rng.uniform(-0.6, 0.5), rng.uniform(-0.2, 0.8));
      const double d = c.distance(turned.inverse() * p) - 0.1;  // ball radius
      if (std::abs(d) < 1e-4) continue;                        // too close to call
      ++checked;
      const bool hit = collides(scene, p);
      EXPECT_EQ(hit, d < 0) << c.name << " at " << p.transpose() << ", distance " << d;
      (hit ? hits : misses)++;
    }
    EXPECT_GT(hits, 20) << c.name;
    EXPECT_GT(misses, 20) << c.name;
  }
}

TEST_F(BallRobot, ConcaveMeshesAreExactNotHulls) {
  PlanningScene scene;
  scene.objects.push_back(object("L", lShapeMesh()));
  CollisionContext ctx(CollisionWorld::create(model_, scene));
  // Inside the notch: free (its hull would cover it); inside the material: collides.
  EXPECT_FALSE(collides(scene, Vec3(0.8, 0.8, 0.5)));
  EXPECT_TRUE(collides(scene, Vec3(0.55, 0.45, 0.5)));  // touches the inner corner
  EXPECT_TRUE(collides(scene, Vec3(0.25, 0.25, 1.05)));  // on the top face
  EXPECT_FALSE(collides(scene, Vec3(-0.15, 0.5, 0.5)));
  // Wholly inside the material, touching no face: a closed mesh has an inside.
  EXPECT_TRUE(collides(scene, Vec3(0.25, 0.25, 0.5)));
  EXPECT_TRUE(collides(scene, Vec3(0.25, 0.75, 0.3)));
}

// Rays meet the nearest body: primitives at their analytic distances, a concave mesh through
// its notch, the robot's link where it is, nothing when they miss.
TEST_F(BallRobot, RaysMeetTheNearestBody) {
  PlanningScene scene;
  Pose at = Pose::Identity();
  at.translation() = Vec3(2, 0, 0);
  scene.objects.push_back(object("wall", box(0.2, 2, 2), at));
  at.translation() = Vec3(1, 0, 0);
  scene.objects.push_back(object("ball", sphere(0.25), at));
  at.translation() = Vec3(0, 3, 0);
  scene.objects.push_back(object("L", lShapeMesh(), at));
  const auto world = CollisionWorld::create(model_, scene);
  KinematicState s(model_);
  s.setPosition(0, -1.0);  // the robot's ball at (-1, 0, 0)
  forwardKinematics(*model_, s);
  auto hit = castRay(*world, s, Vec3(0, 0, 0), Vec3(1, 0, 0));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->body, "ball");
  EXPECT_FALSE(hit->robot);
  EXPECT_NEAR(hit->distance, 0.75, 1e-3);
  EXPECT_NEAR(hit->point.x(), 0.75, 1e-3);
  hit = castRay(*world, s, Vec3(0, 0, 0.5), Vec3(1, 0, 0));  // above the ball: the wall
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->body, "wall");
  EXPECT_NEAR(hit->distance, 1.9, 1e-3);
  EXPECT_FALSE(castRay(*world, s, Vec3(0, 0, 0.5), Vec3(1, 0, 0), 1.5)) << "beyond max_distance";
  hit = castRay(*world, s, Vec3(0, 0, 0), Vec3(-1, 0, 0));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->body, "ball") << "the robot's link is named after its link";
  EXPECT_TRUE(hit->robot);
  EXPECT_NEAR(hit->distance, 0.9, 1e-3);
  // Down into the L's notch (x, y in [0.5, 1] of its square) it passes; beside it, it hits the top.
  hit = castRay(*world, s, Vec3(0.75, 3.75, 5), Vec3(0, 0, -1));
  EXPECT_FALSE(hit && hit->body == "L");
  hit = castRay(*world, s, Vec3(0.25, 3.75, 5), Vec3(0, 0, -1));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->body, "L");
  EXPECT_NEAR(hit->distance, 4.0, 1e-6);
  EXPECT_FALSE(castRay(*world, s, Vec3(0, -5, 0), Vec3(0, -1, 0)));
  EXPECT_FALSE(castRay(*world, s, Vec3(0, 0, 0), Vec3(0, 0, 0))) << "no direction";
  // A cylinder (its axis along z) from the side and from above.
  PlanningScene can;
  at.translation() = Vec3(0.6, 0.1, 0.1);
  can.objects.push_back(object("can", cylinder(0.12, 0.033), at));
  const auto can_world = CollisionWorld::create(model_, can);
  hit = castRay(*can_world, s, Vec3(0, 0.1, 0.1), Vec3(1, 0, 0));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->body, "can");
  EXPECT_NEAR(hit->distance, 0.6 - 0.033, 1e-3);
  hit = castRay(*can_world, s, Vec3(0.6, 0.1, 2), Vec3(0, 0, -1));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 2 - 0.16, 1e-3);
  // Obliquely, from far away (the editor's camera), through the can's centre.
  const Vec3 eye(-1.433, -1.419, 1.036);
  hit = castRay(*can_world, s, eye, Vec3(0.6, 0.1, 0.1) - eye);
  ASSERT_TRUE(hit) << "an oblique ray through the centre";
  EXPECT_EQ(hit->body, "can");
  EXPECT_LT(hit->distance, (Vec3(0.6, 0.1, 0.1) - eye).norm());
}

TEST_F(BallRobot, ConvexMeshBecomesAHull) {
  // A closed box mesh is convex: it becomes a hull and behaves like the box.
  auto m = std::make_shared<Mesh>();
  for (int i = 0; i < 8; ++i) m->vertices.emplace_back(i & 1 ? 0.2 : -0.2, i & 2 ? 0.2 : -0.2, i & 4 ? 0.2 : -0.2);
  const std::uint32_t f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                  {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m->triangles.push_back({t[0], t[1], t[2]});
  Shape s;
  s.type = Shape::Type::Mesh;
  s.mesh = m;
  PlanningScene scene;
  scene.objects.push_back(object("cube", s));
  EXPECT_TRUE(collides(scene, Vec3(0.29, 0, 0)));
  EXPECT_FALSE(collides(scene, Vec3(0.31, 0, 0)));
  EXPECT_TRUE(collides(scene, Vec3(0, 0, 0)));  // deep inside: a hull knows
}

TEST_F(BallRobot, PaddingGrowsTheClearanceNeeded) {
  PlanningScene scene;
  scene.objects.push_back(object("b", box(0.2, 0.2, 0.2)));
  EXPECT_FALSE(collides(scene, Vec3(0.25, 0, 0)));
  EXPECT_TRUE(collides(scene, Vec3(0.25, 0, 0), 0.06));
  EXPECT_FALSE(collides(scene, Vec3(0.25, 0, 0), 0.04));
}

TEST_F(BallRobot, AllowedCollisionMatrixSkipsPairs) {
  PlanningScene scene;
  scene.objects.push_back(object("b", box(0.2, 0.2, 0.2)));
  EXPECT_TRUE(collides(scene, Vec3(0, 0, 0)));
  scene.acm.names = {"ball", "b"};
  scene.acm.entries = {{false, true}, {true, false}};
  EXPECT_FALSE(collides(scene, Vec3(0, 0, 0)));
}

TEST_F(BallRobot, ContactsNameTheBodiesAndDepth) {
  PlanningScene scene;
  scene.objects.push_back(object("wall", box(0.2, 2, 2)));
  CollisionContext ctx(CollisionWorld::create(model_, scene));
  KinematicState s(model_);
  s.setPosition(0, 0.15);  // ball spans [0.05, 0.25]; wall x in [-0.1, 0.1]: 5 cm deep
  forwardKinematics(*model_, s);
  std::vector<Contact> contacts;
  ASSERT_EQ(ctx.contacts(s, contacts), 1u);
  EXPECT_EQ(contacts[0].body_a, "ball");
  EXPECT_EQ(contacts[0].body_b, "wall");
  EXPECT_NEAR(contacts[0].depth, 0.05, 1e-6);
}

TEST(Collision, CylinderWithEndSpheresIsFusedIntoACapsule) {
  const std::string urdf = R"(<robot name="c"><link name="a">
    <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
    <collision><origin xyz="0 0 0.4"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="1 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link></robot>)";
  ResourceResolver r;
  auto model = RobotModel::fromStrings(urdf, "", r);
  auto world = CollisionWorld::create(model, PlanningScene{});
  ASSERT_EQ(world->describeShapes().size(), 1u);
  EXPECT_EQ(world->describeShapes()[0], "a: capsule, sphere");
}

TEST(Collision, AttachedToUnknownLinkIsAnInputError) {
  ResourceResolver r;
  auto model = RobotModel::fromStrings(kBallRobot, "", r);
  PlanningScene scene;
  AttachedObject a;
  a.link_name = "gripper";
  a.object = object("tool", box(0.1, 0.1, 0.1));
  scene.robot_state.attached.push_back(a);
  EXPECT_INPUT_ERROR(CollisionWorld::create(model, scene), "attached", "unknown link 'gripper'");
}

TEST(Collision, AttachedObjectsMoveWithTheirLink) {
  ResourceResolver r;
  auto model = RobotModel::fromStrings(kBallRobot, "", r);
  PlanningScene scene;
  AttachedObject a;
  a.link_name = "ball";
  a.object = object("stick", box(0.6, 0.02, 0.02), makePose(Vec3(0.3, 0, 0), Quat::Identity()));
  scene.robot_state.attached.push_back(a);
  scene.objects.push_back(object("post", cylinder(1.0, 0.05), makePose(Vec3(1.0, 0, 0), Quat::Identity())));
  CollisionContext ctx(CollisionWorld::create(model, scene));
  KinematicState s(model);
  EXPECT_TRUE(ctx.isValid(s));  // stick reaches x = 0.6, post starts at 0.95
  s.setPosition(0, 0.4);        // stick now reaches 1.0
  EXPECT_FALSE(ctx.isValid(s));
  std::vector<Contact> c;
  ctx.contacts(s, c);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].body_a, "stick");
  EXPECT_EQ(c[0].body_b, "post");
}

// ---- The real Panda --------------------------------------------------------------------------

class RealPanda : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::haveShared()) GTEST_SKIP() << "../shared is absent";
    resolver_ = test::sharedResolver();
    model_ = RobotModel::load(
        loadRobotDescription(test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml", resolver_),
        resolver_);
  }
  ResourceResolver resolver_;
  RobotModelPtr model_;
};

TEST_F(RealPanda, FoldedPoseSelfCollides) {
  CollisionContext ctx(CollisionWorld::create(model_, PlanningScene{}));
  KinematicState s(model_);
  EXPECT_TRUE(ctx.isValid(s));  // the description's ready pose
  // Elbow folded fully back with the wrist turned in: the hand hits the upper arm.
  const double folded[7] = {0, 0.6, 0, -3.0, 0, 0.2, 0.785};
  s.setGroupPositions(model_->group("panda_arm"), folded);
  EXPECT_FALSE(ctx.isValid(s));
  std::vector<Contact> contacts;
  ctx.contacts(s, contacts);
  ASSERT_FALSE(contacts.empty());
  for (const auto& c : contacts) {
    EXPECT_GE(model_->linkIndex(c.body_a), 0) << c.body_a;
    EXPECT_GE(model_->linkIndex(c.body_b), 0) << c.body_b;
  }
}

// 2000 random panda_arm states: checked without allocating, and with the same answers on two
// threads at once.
void expectChecksAllocateNothingAndThreadsAgree(const RobotModelPtr& model, const CollisionWorldPtr& world,
                                                std::uint64_t seed) {
  const GroupModel& arm = model->group("panda_arm");
  std::vector<std::vector<double>> states;
  Rng rng(seed);
  for (int i = 0; i < 2000; ++i) {
    std::vector<double> q;
    for (int j : arm.active_joints) q.push_back(rng.uniform(model->joint(j).lower, model->joint(j).upper));
    states.push_back(q);
  }
  auto run = [&](std::vector<char>& out) {
    CollisionContext c(world);
    KinematicState s(model);
    out.reserve(states.size());
    const long before = test::allocationCount();
    for (const auto& q : states) {
      s.setGroupPositions(arm, q.data());
      out.push_back(c.isValid(s) ? 1 : 0);
    }
    return test::allocationCount() - before;
  };
  std::vector<char> single, t1, t2;
  const long allocations = run(single);
  if (test::kCountsAllocations) {
    EXPECT_EQ(allocations, 0) << "collision checks allocated";
  }
  std::thread a([&] { run(t1); }), b([&] { run(t2); });
  a.join();
  b.join();
  EXPECT_EQ(single, t1);
  EXPECT_EQ(single, t2);
  const auto valid = std::count(single.begin(), single.end(), 1);
  EXPECT_GT(valid, 100);
  EXPECT_LT(valid, 1900);
}

TEST_F(RealPanda, ChecksAllocateNothingAndThreadsAgree) {
  expectChecksAllocateNothingAndThreadsAgree(model_, CollisionWorld::create(model_, PlanningScene{}), 5);
}

TEST(BuiltinPanda, FastPathChecksAllocateNothingAndThreadsAgree) {
  ResourceResolver resolver;
  auto model = loadRobot("panda", resolver);
  auto world = CollisionWorld::create(model, loadPlanningScene(test::sourceDir() / "assets/scenes/box.yaml", resolver));
  ASSERT_TRUE(world->usesPrimitivePath());
  expectChecksAllocateNothingAndThreadsAgree(model, world, 6);
}

}  // namespace
}  // namespace mbm
