// Robot model loading, forward kinematics against published DH parameters, Jacobians against
// finite differences, and rejected inputs.
#include "alloc_counter.h"
#include "fixture.h"

#include <mbm/kinematics.h>
#include <mbm/log.h>
#include <mbm/robot_model.h>

#include <random>

namespace mbm {
namespace {

using test::sharedDir;

RobotModelPtr loadShared(const std::string& rel) {
  const auto resolver = test::sharedResolver();
  return RobotModel::load(loadRobotDescription(sharedDir() / rel, resolver), resolver);
}

std::vector<std::string> activeNames(const RobotModel& m, const std::string& group) {
  std::vector<std::string> out;
  for (int j : m.group(group).active_joints) out.push_back(m.joint(j).name);
  return out;
}

TEST(RobotModel, LoadsTheRealPanda) {
  MBM_REQUIRE_SHARED();
  auto m = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  EXPECT_EQ(m->name(), "panda");
  EXPECT_THAT(activeNames(*m, "panda_arm"),
              ::testing::ElementsAre("panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                                     "panda_joint5", "panda_joint6", "panda_joint7"));
  EXPECT_THAT(activeNames(*m, "hand"), ::testing::ElementsAre("panda_finger_joint1"));
  EXPECT_EQ(activeNames(*m, "panda_arm_hand").size(), 8u);
  const GroupModel& arm = m->group("panda_arm");
  ASSERT_EQ(arm.tips.size(), 1u);
  EXPECT_EQ(m->link(arm.tips[0]).name, "panda_link8");
  // joint_limits.yaml overrides the URDF's velocity.
  EXPECT_DOUBLE_EQ(m->joint(m->jointIndex("panda_joint1")).max_velocity, 2.175);
  // The safety controller's soft limit within the URDF's hard 2.9671, as MoveIt bounds it.
  EXPECT_DOUBLE_EQ(m->joint(m->jointIndex("panda_joint1")).upper, 2.8973);
  // Mimic finger.
  const JointModel& f2 = m->joint(m->jointIndex("panda_finger_joint2"));
  EXPECT_EQ(f2.mimic_source, m->jointIndex("panda_finger_joint1"));
  EXPECT_TRUE(m->collisionDisabled(m->linkIndex("panda_link0"), m->linkIndex("panda_link1")));
  EXPECT_FALSE(m->collisionDisabled(m->linkIndex("panda_link0"), m->linkIndex("panda_hand")));
  EXPECT_EQ(m->virtualJoint().child_link, "panda_link0");
  // The description's robot_state is the default.
  EXPECT_DOUBLE_EQ(m->defaultPositions()[m->variableIndex("panda_joint4")], -2.356);
  EXPECT_DOUBLE_EQ(m->defaultPositions()[m->variableIndex("panda_finger_joint1")], 0.065);
  ASSERT_FALSE(m->endEffectors().empty());
  EXPECT_EQ(m->endEffectors()[0].parent_link, "panda_link8");
}

TEST(RobotModel, LoadsTheRealFetchUr5AndBaxter) {
  MBM_REQUIRE_SHARED();
  auto fetch = loadShared("packages/motion_bench_maker/configs/robots/fetch.yaml");
  EXPECT_THAT(activeNames(*fetch, "arm"),
              ::testing::ElementsAre("shoulder_pan_joint", "shoulder_lift_joint", "upperarm_roll_joint",
                                     "elbow_flex_joint", "forearm_roll_joint", "wrist_flex_joint",
                                     "wrist_roll_joint"));
  EXPECT_EQ(activeNames(*fetch, "arm_with_torso").size(), 8u);
  EXPECT_EQ(activeNames(*fetch, "arm_with_torso").front(), "torso_lift_joint");

  auto ur5 = loadShared("robots/ur5.yaml");
  EXPECT_THAT(activeNames(*ur5, "manipulator"),
              ::testing::ElementsAre("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                     "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"));

  auto baxter = loadShared("robots/baxter.yaml");
  EXPECT_EQ(activeNames(*baxter, "left_arm").size(), 7u);
  EXPECT_EQ(activeNames(*baxter, "right_arm").size(), 7u);
  EXPECT_EQ(activeNames(*baxter, "both_arms").size(), 14u);
  EXPECT_EQ(baxter->group("both_arms").tips.size(), 2u);
}

TEST(RobotModel, LoadsTheOriginalsShadowHandAndRejectsXacro) {
  MBM_REQUIRE_SHARED();
  auto hand = loadShared("packages/motion_bench_maker/configs/robots/shadowhand.yaml");
  EXPECT_GE(hand->variableCount(), 24);
  EXPECT_FALSE(hand->groups().empty());
  // The original's UR5 description names .xacro files, which need ROS.
  const auto resolver = test::sharedResolver();
  EXPECT_INPUT_ERROR(loadRobotDescription(sharedDir() / "packages/motion_bench_maker/configs/robots/ur5.yaml", resolver),
                     "ur5.yaml", "urdf", "xacro");
}

// Craig's modified DH transform.
Pose mdh(double a, double alpha, double d, double theta) {
  Pose T = Pose::Identity();
  T.rotate(Eigen::AngleAxisd(alpha, Vec3::UnitX()));
  T.translate(Vec3(a, 0, 0));
  T.rotate(Eigen::AngleAxisd(theta, Vec3::UnitZ()));
  T.translate(Vec3(0, 0, d));
  return T;
}

// Standard DH transform.
Pose sdh(double a, double alpha, double d, double theta) {
  Pose T = Pose::Identity();
  T.rotate(Eigen::AngleAxisd(theta, Vec3::UnitZ()));
  T.translate(Vec3(0, 0, d));
  T.translate(Vec3(a, 0, 0));
  T.rotate(Eigen::AngleAxisd(alpha, Vec3::UnitX()));
  return T;
}

TEST(ForwardKinematics, PandaMatchesPublishedDhParameters) {
  MBM_REQUIRE_SHARED();
  auto m = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  // Franka Emika's published modified-DH table (a, d, alpha) and the flange offset.
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  KinematicState state(m);
  const GroupModel& arm = m->group("panda_arm");
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    double q[7];
    for (int i = 0; i < 7; ++i) {
      const JointModel& j = m->joint(arm.active_joints[static_cast<std::size_t>(i)]);
      q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    state.setGroupPositions(arm, q);
    forwardKinematics(*m, state);
    Pose T = Pose::Identity();
    for (int i = 0; i < 7; ++i) T = T * mdh(a[i], alpha[i], d[i], q[i]);
    T = T * mdh(0, 0, 0.107, 0);
    const Pose base = state.linkPose(m->linkIndex("panda_link0"));
    const Pose fk = base.inverse() * state.linkPose(m->linkIndex("panda_link8"));
    EXPECT_LT((fk.translation() - T.translation()).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((fk.linear() - T.linear()).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(ForwardKinematics, Ur5MatchesPublishedDhParameters) {
  MBM_REQUIRE_SHARED();
  auto m = loadShared("robots/ur5.yaml");
  // Universal Robots' published standard-DH table for the UR5.
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  KinematicState state(m);
  const GroupModel& g = m->group("manipulator");
  std::mt19937 rng(11);
  // ROS-Industrial's base_link is the DH base frame turned by pi about z.
  const Mat3 base_turn = Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix();
  for (int trial = 0; trial < 200; ++trial) {
    double q[6];
    for (double& x : q) x = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    state.setGroupPositions(g, q);
    forwardKinematics(*m, state);
    Pose T = Pose::Identity();
    for (int i = 0; i < 6; ++i) T = T * sdh(a[i], alpha[i], d[i], q[i]);
    const Pose fk = state.linkPose(m->linkIndex("base_link")).inverse() *
                    state.linkPose(m->linkIndex("tool0"));
    // The URDF rounds pi/2 to 1.570796325, hence 1e-8 rather than 1e-9.
    EXPECT_LT((fk.translation() - base_turn * T.translation()).norm(), 1e-8) << "trial " << trial;
    EXPECT_LT((fk.linear() - base_turn * T.linear()).norm(), 1e-7) << "trial " << trial;
  }
}

TEST(ForwardKinematics, MimicJointsFollowTheirSource) {
  MBM_REQUIRE_SHARED();
  auto m = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  KinematicState state(m);
  state.setPosition(m->variableIndex("panda_finger_joint1"), 0.02);
  state.setPosition(m->variableIndex("panda_finger_joint2"), 0.0);
  forwardKinematics(*m, state);
  EXPECT_DOUBLE_EQ(state.position(m->variableIndex("panda_finger_joint2")), 0.02);
  const Pose l = state.linkPose(m->linkIndex("panda_leftfinger"));
  const Pose r = state.linkPose(m->linkIndex("panda_rightfinger"));
  EXPECT_NEAR((l.translation() - r.translation()).norm(), 0.04, 1e-12);
}

TEST(Jacobian, MatchesFiniteDifferencesOnEveryRealRobot) {
  MBM_REQUIRE_SHARED();
  struct Case {
    const char* file;
    const char* group;
  };
  for (const Case c : {Case{"packages/motion_bench_maker/configs/robots/panda.yaml", "panda_arm"},
                       Case{"packages/motion_bench_maker/configs/robots/fetch.yaml", "arm_with_torso"},
                       Case{"robots/ur5.yaml", "manipulator"}, Case{"robots/baxter.yaml", "both_arms"}}) {
    auto m = loadShared(c.file);
    const GroupModel& g = m->group(c.group);
    KinematicState state(m);
    const auto n = static_cast<Eigen::Index>(g.variables.size());
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
      VecX q(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        const JointModel& j = m->joint(g.active_joints[static_cast<std::size_t>(i)]);
        q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      }
      state.setGroupPositions(g, q.data());
      forwardKinematics(*m, state);
      const int tip = g.tips.front();
      const Vec3 point(0.01, -0.02, 0.05);
      jacobian(*m, state, g, tip, point, J);
      const Pose T0 = state.linkPose(tip);
      const double h = 1e-6;
      for (Eigen::Index i = 0; i < n; ++i) {
        VecX qh = q;
        qh[i] += h;
        state.setGroupPositions(g, qh.data());
        forwardKinematics(*m, state);
        const Pose T1 = state.linkPose(tip);
        const Vec3 dp = (T1 * point - T0 * point) / h;
        const Eigen::AngleAxisd dR(T1.linear() * T0.linear().transpose());
        const Vec3 w = dR.axis() * dR.angle() / h;
        EXPECT_LT((dp - J.block<3, 1>(0, i)).norm(), 1e-5) << c.file << " column " << i;
        EXPECT_LT((w - J.block<3, 1>(3, i)).norm(), 1e-5) << c.file << " column " << i;
      }
    }
  }
}

TEST(ForwardKinematics, PerformsNoHeapAllocation) {
  MBM_REQUIRE_SHARED();
  if (!test::kCountsAllocations) GTEST_SKIP() << "ThreadSanitizer's runtime owns operator new";
  auto m = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  KinematicState state(m);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  const GroupModel& arm = m->group("panda_arm");
  const long before = test::allocationCount();
  for (int i = 0; i < 100; ++i) {
    state.setPosition(0, 0.01 * i);
    forwardKinematics(*m, state);
    jacobian(*m, state, arm, arm.tips[0], Vec3::Zero(), J);
  }
  EXPECT_EQ(test::allocationCount() - before, 0);
}

// ---- Joint limits as MoveIt reads them ---------------------------------------------------------

// A <safety_controller>'s soft limits bound a joint within its hard limits (MoveIt's
// jointBoundsFromURDF), never beyond them; continuous joints keep [-pi, pi].
TEST(RobotModelLimits, SafetyControllerSoftLimitsWithinTheHardOnes) {
  ResourceResolver r;
  const std::string urdf = R"(<robot name="soft">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="narrow" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
    <safety_controller soft_lower_limit="-1.5" soft_upper_limit="1.25" k_position="100" k_velocity="40"/></joint>
  <joint name="wider" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <safety_controller soft_lower_limit="-3" soft_upper_limit="0.5" k_position="100" k_velocity="40"/></joint>
  <joint name="slide" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.4" effort="1" velocity="1"/>
    <safety_controller soft_lower_limit="0.05" soft_upper_limit="0.35" k_velocity="40"/></joint>
  <joint name="spin" type="continuous"><parent link="c"/><child link="d"/><axis xyz="0 0 1"/>
    <safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_velocity="40"/></joint>
</robot>)";
  const auto m = RobotModel::fromStrings(urdf, "", r, "soft.urdf");
  auto joint = [&](const char* name) -> const JointModel& {
    for (const JointModel& j : m->joints())
      if (j.name == name) return j;
    throw std::runtime_error(name);
  };
  EXPECT_DOUBLE_EQ(joint("narrow").lower, -1.5);
  EXPECT_DOUBLE_EQ(joint("narrow").upper, 1.25);
  EXPECT_DOUBLE_EQ(joint("wider").lower, -1.0);  // the hard limit: soft limits never widen
  EXPECT_DOUBLE_EQ(joint("wider").upper, 0.5);
  EXPECT_DOUBLE_EQ(joint("slide").lower, 0.05);
  EXPECT_DOUBLE_EQ(joint("slide").upper, 0.35);
  EXPECT_DOUBLE_EQ(joint("spin").lower, -M_PI);
  EXPECT_DOUBLE_EQ(joint("spin").upper, M_PI);
}

// The Panda (real and built-in: both URDFs carry the safety controllers) is bounded as MoveIt
// bounds it: joint 2 within +-1.7628, joint 6 from -0.0175, as the original's problems are.
TEST(RobotModelLimits, PandaSoftLimits) {
  const ResourceResolver r;
  const auto builtin = loadRobot("panda", r, false);
  const double lo[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double hi[7] = {2.8973, 1.7628, 2.8973, 0.0175, 2.8973, 3.7525, 2.8973};
  const GroupModel& arm = *builtin->findGroup("panda_arm");
  ASSERT_EQ(arm.active_joints.size(), 7u);
  for (std::size_t k = 0; k < 7; ++k) {
    const JointModel& j = builtin->joints()[static_cast<std::size_t>(arm.active_joints[k])];
    EXPECT_DOUBLE_EQ(j.lower, lo[k]) << j.name;
    EXPECT_DOUBLE_EQ(j.upper, hi[k]) << j.name;
  }
  if (!test::haveShared()) return;
  const auto real =
      loadRobot((test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml").string(),
                test::sharedResolver(), false);
  const GroupModel& real_arm = *real->findGroup("panda_arm");
  for (std::size_t k = 0; k < 7; ++k) {
    const JointModel& j = real->joints()[static_cast<std::size_t>(real_arm.active_joints[k])];
    EXPECT_DOUBLE_EQ(j.lower, lo[k]) << j.name;
    EXPECT_DOUBLE_EQ(j.upper, hi[k]) << j.name;
  }
}

// ---- Rejected input --------------------------------------------------------------------------

const char* kTinyUrdf = R"(<robot name="tiny">
  <link name="base"/>
  <link name="arm"><collision><geometry><box size="0.1 0.1 0.5"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

TEST(RobotModelErrors, MalformedUrdf) {
  ResourceResolver r;
  EXPECT_INPUT_ERROR(RobotModel::fromStrings("<robot name='x'><link>", "", r, "bad.urdf"), "bad.urdf",
                     "malformed URDF");
}

TEST(RobotModelErrors, JointLoopsAreRefusedNamingTheJointOrLink) {
  ResourceResolver r;
  auto urdf = [](const std::string& joints) {
    return "<robot name='l'><link name='a'/><link name='b'/><link name='c'/>" + joints + "</robot>";
  };
  auto joint = [](const std::string& n, const std::string& p, const std::string& c) {
    return "<joint name='" + n + "' type='fixed'><parent link='" + p + "'/><child link='" + c + "'/></joint>";
  };
  EXPECT_INPUT_ERROR(RobotModel::fromStrings(urdf(joint("j", "a", "a")), "", r, "l.urdf"), "l.urdf", "joint 'j'",
                     "parent and child are one link ('a')");
  EXPECT_INPUT_ERROR(RobotModel::fromStrings(urdf(joint("j1", "a", "c") + joint("j2", "b", "c")), "", r, "l.urdf"),
                     "joint 'j2'", "link 'c' is the child of two joints");
  EXPECT_INPUT_ERROR(
      RobotModel::fromStrings(urdf(joint("j1", "a", "b") + joint("j2", "b", "c") + joint("j3", "c", "a")), "", r, "l.urdf"),
      "l.urdf", "the joints form a loop");
  // A tree still loads.
  EXPECT_EQ(RobotModel::fromStrings(urdf(joint("j1", "a", "b") + joint("j2", "b", "c")), "", r, "l.urdf")->links().at(0).name, "a");
}

TEST(RobotModelErrors, MissingCollisionMeshIsAnError) {
  ResourceResolver r;
  const std::string urdf = R"(<robot name="m"><link name="a"><collision><geometry>
    <mesh filename="package://nowhere/meshes/a.stl"/></geometry></collision></link></robot>)";
  EXPECT_INPUT_ERROR(RobotModel::fromStrings(urdf, "", r, "m.urdf"), "m.urdf", "link 'a' collision[0]",
                     "package://nowhere/meshes/a.stl");
}

TEST(RobotModelErrors, MissingVisualMeshIsAWarning) {
  ResourceResolver r;
  const std::string urdf = R"(<robot name="m"><link name="a"><visual><geometry>
    <mesh filename="missing_visual.dae"/></geometry></visual>
    <collision><geometry><sphere radius="0.1"/></geometry></collision></link></robot>)";
  setWarningsEnabled(false);
  const int before = warningCount();
  auto m = RobotModel::fromStrings(urdf, "", r, "/tmp/m.urdf");
  setWarningsEnabled(true);
  EXPECT_GT(warningCount(), before);
  EXPECT_TRUE(m->link(0).visual.empty());
  EXPECT_EQ(m->link(0).collision.size(), 1u);
}

TEST(RobotModelErrors, SrdfNamesUnknownJoint) {
  ResourceResolver r;
  const std::string srdf = R"(<robot name="tiny"><group name="arm"><joint name="nope"/></group></robot>)";
  EXPECT_INPUT_ERROR(RobotModel::fromStrings(kTinyUrdf, srdf, r), "group 'arm'.joint", "unknown joint 'nope'");
}

TEST(RobotModelErrors, UnknownGroupListsKnownOnes) {
  ResourceResolver r;
  const std::string srdf = R"(<robot name="tiny"><group name="arm"><joint name="j1"/></group></robot>)";
  auto m = RobotModel::fromStrings(kTinyUrdf, srdf, r);
  EXPECT_INPUT_ERROR(m->group("legs"), "unknown group 'legs'", "known: arm");
}

class DescriptionFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "mbm_model_test";
    std::filesystem::create_directories(dir);
    const auto p = dir / name;
    writeFileAtomic(p, text);
    return p;
  }
};

TEST_F(DescriptionFile, UnknownJointInRobotState) {
  const auto urdf = write("tiny.urdf", kTinyUrdf);
  const auto yaml = write("tiny.yaml", "urdf: tiny.urdf\nrobot_state:\n  joint_state:\n    name: [j9]\n"
                                       "    position: [0]\n");
  ResourceResolver r;
  EXPECT_INPUT_ERROR(RobotModel::load(loadRobotDescription(yaml, r), r), "tiny.yaml",
                     "robot_state.joint_state.name", "unknown joint 'j9'");
}

TEST_F(DescriptionFile, WrongTypeAndMalformedYaml) {
  write("tiny.urdf", kTinyUrdf);
  ResourceResolver r;
  EXPECT_INPUT_ERROR(loadRobotDescription(write("t2.yaml", "urdf: tiny.urdf\nrobot_state:\n  joint_state:\n"
                                                           "    name: [j1]\n    position: [abc]\n"),
                                          r),
                     "t2.yaml", "robot_state.joint_state.position[0]", "expected a number", "'abc'");
  EXPECT_INPUT_ERROR(loadRobotDescription(write("t3.yaml", "urdf: [tiny.urdf\n"), r), "t3.yaml",
                     "malformed YAML");
  EXPECT_INPUT_ERROR(loadRobotDescription(write("t4.yaml", "srdf: x.srdf\n"), r), "t4.yaml", "urdf",
                     "missing");
}

TEST_F(DescriptionFile, UnknownPackageNamesEveryPlaceTried) {
  const auto yaml = write("t5.yaml", "urdf: package://no_such_pkg/robot.urdf\n");
  ResourceResolver r;
  r.addSearchPath("/tmp/first");
  r.addSearchPath("/tmp/second");
  EXPECT_INPUT_ERROR(loadRobotDescription(yaml, r), "t5.yaml", "urdf", "package://no_such_pkg/robot.urdf",
                     "/tmp/second/no_such_pkg/robot.urdf", "/tmp/first/no_such_pkg/robot.urdf");
}

// A joint outside its limits gets a warning, except at the robot description's own default
// (the built-in Panda keeps its fingers at 0.065 as the original's problems do).
TEST(KinematicState, WarnsOutOfLimitsButNotAtTheDescriptionsDefault) {
  auto resolver = ResourceResolver::fromEnvironment();
  const auto model = RobotModel::load(
      loadRobotDescription(test::sourceDir() / "assets/robots/panda/panda.yaml", resolver), resolver);
  KinematicState state(model);
  const int before = warningCount();
  state.setNamedPositions({"panda_finger_joint1"}, {0.065}, "default.yaml");
  EXPECT_EQ(warningCount(), before);
  setWarningsEnabled(false);
  state.setNamedPositions({"panda_finger_joint1"}, {0.07}, "other.yaml");
  setWarningsEnabled(true);
  EXPECT_EQ(warningCount(), before + 1);
}

}  // namespace
}  // namespace mbm
