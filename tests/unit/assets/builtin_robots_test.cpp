// The built-in UR5 + Robotiq, Baxter, KUKA + ShadowHand and Fetch (assets/robots/, written by
// `mbm robot fit-primitives` from the real descriptions): the real robots' kinematics within
// 1e-9 at random states, the same groups, end-effectors and disabled pairs, primitives that
// enclose every vertex of the real collision meshes, and a collision-free default state.
#include "fixture.h"
#include "robot_compare.h"

#include <mbm/collision.h>

namespace mbm {
namespace {

struct BuiltinCase {
  const char* name;
  const char* real;  // relative to ../shared
};

class BuiltinRobot : public ::testing::TestWithParam<BuiltinCase> {};

TEST_P(BuiltinRobot, MatchesTheRealRobot) {
  const BuiltinCase c = GetParam();
  const RobotModelPtr builtin = loadRobot(c.name, ResourceResolver(), false);
  EXPECT_EQ(builtin->description().source.filename().string(), std::string(c.name) + ".yaml");
  // The default state does not collide with itself.
  KinematicState state(builtin);
  state.setToDefault();
  CollisionContext ctx(CollisionWorld::create(builtin, PlanningScene{}));
  std::vector<Contact> contacts;
  forwardKinematics(*builtin, state);
  ctx.contacts(state, contacts);
  for (const Contact& k : contacts) ADD_FAILURE() << c.name << " default state: " << k.body_a << " touches " << k.body_b;
  MBM_REQUIRE_SHARED();
  const RobotModelPtr real = loadRobot((test::sharedDir() / c.real).string(), test::sharedResolver(), false);
  EXPECT_GT(test::compareFitted(real, builtin), 100u);
}

INSTANTIATE_TEST_SUITE_P(Assets, BuiltinRobot,
                         ::testing::Values(BuiltinCase{"ur5", "robots/ur5.yaml"},
                                           BuiltinCase{"baxter", "robots/baxter.yaml"},
                                           BuiltinCase{"shadowhand",
                                                       "packages/motion_bench_maker/configs/robots/shadowhand.yaml"},
                                           BuiltinCase{"fetch", "packages/motion_bench_maker/configs/robots/fetch.yaml"}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mbm
