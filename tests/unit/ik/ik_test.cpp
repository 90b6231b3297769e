// IK: FK(IK(x)) = x on random reachable targets, tolerances, collision awareness, two tips.
#include "fixture.h"

#include <mbm/ik.h>
#include <mbm/log.h>

#include <cstdio>

namespace mbm {
namespace {

RobotModelPtr loadShared(const std::string& rel) {
  const auto resolver = test::sharedResolver();
  setWarningsEnabled(false);
  auto m = RobotModel::load(loadRobotDescription(test::sharedDir() / rel, resolver), resolver, false);
  setWarningsEnabled(true);
  return m;
}

VecX randomGroupState(const RobotModel& m, const GroupModel& g, Rng& rng) {
  VecX q(static_cast<Eigen::Index>(g.active_joints.size()));
  for (std::size_t i = 0; i < g.active_joints.size(); ++i) {
    const JointModel& j = m.joint(g.active_joints[i]);
    q[static_cast<Eigen::Index>(i)] = rng.uniform(j.lower, j.upper);
  }
  return q;
}

// A pose the arm reaches: the tip (at `offset` on the tip link) of a random state, which
// `state` is left in.
IkTarget reachableTarget(const RobotModel& m, const GroupModel& g, KinematicState& state, Rng& rng,
                         const Pose& offset = Pose::Identity()) {
  const VecX truth = randomGroupState(m, g, rng);
  state.setGroupPositions(g, truth.data());
  forwardKinematics(m, state);
  IkTarget target;
  target.link = g.tips.front();
  target.offset = offset;
  target.pose = tipPose(state, target);
  return target;
}

// The real arms of ../shared and their IK groups.
struct ArmCase {
  const char* file;
  const char* group;
};
const ArmCase kRealArms[] = {{"packages/motion_bench_maker/configs/robots/panda.yaml", "panda_arm"},
                             {"robots/ur5.yaml", "manipulator"},
                             {"packages/motion_bench_maker/configs/robots/fetch.yaml", "arm_with_torso"}};

TEST(Ik, ReachesRandomReachablePosesOfEveryRealArm) {
  MBM_REQUIRE_SHARED();
  for (const ArmCase& c : kRealArms) {
    auto model = loadShared(c.file);
    const GroupModel& g = model->group(c.group);
    KinematicState state(model);
    Rng rng(17);
    int solved = 0;
    const int trials = 100;
    for (int t = 0; t < trials; ++t) {
      const IkTarget target = reachableTarget(*model, g, state, rng, makePose(Vec3(0, 0, 0.1), Quat::Identity()));
      // Start from somewhere else.
      const VecX start = randomGroupState(*model, g, rng);
      state.setGroupPositions(g, start.data());
      IkOptions o;
      o.check_collisions = false;
      o.timeout = 0.2;
      const IkResult r = solveIk(*model, g, state, {target}, nullptr, rng, o);
      if (!r.solved()) continue;
      ++solved;
      // FK(IK(x)) = x within tolerance.
      forwardKinematics(*model, state);
      const Pose tip = tipPose(state, target);
      // Tolerances are per axis of the target frame.
      const Vec3 d = target.pose.linear().transpose() * (tip.translation() - target.pose.translation());
      EXPECT_LE(d.cwiseAbs().maxCoeff(), 1e-4 + 1e-12) << c.file;
      EXPECT_LT(Eigen::AngleAxisd(tip.linear().transpose() * target.pose.linear()).angle(), 2e-3) << c.file;
      EXPECT_TRUE(withinBounds(*model, g, state.positions()));
    }
    EXPECT_GE(solved, trials * 95 / 100) << c.file << " solved " << solved << " of " << trials;
  }
}

// kdl_steps (--compat original: MoveIt's KDL plugin's steps) reaches random reachable poses of
// every real arm too, to KDL's 1e-5, within joint limits; the result is a function of the seed.
TEST(Ik, KdlStepsReachRandomReachablePosesOfEveryRealArm) {
  MBM_REQUIRE_SHARED();
  for (const ArmCase& c : kRealArms) {
    auto model = loadShared(c.file);
    const GroupModel& g = model->group(c.group);
    KinematicState state(model);
    Rng rng(23);
    int solved = 0, iterations = 0;
    const int trials = 60;
    for (int t = 0; t < trials; ++t) {
      IkTarget target = reachableTarget(*model, g, state, rng);
      target.position_tolerance = Vec3::Constant(1e-5);
      target.orientation_tolerance = Vec3::Constant(1e-5);
      const VecX start = randomGroupState(*model, g, rng);
      IkOptions o;
      o.check_collisions = false;
      o.timeout = 1e9;
      o.max_attempts = 50;
      o.max_iterations = 500;
      o.kdl_steps = true;
      auto run = [&](std::uint64_t seed) {
        state.setGroupPositions(g, start.data());
        Rng r(seed);
        return solveIk(*model, g, state, {target}, nullptr, r, o);
      };
      const IkResult r = run(static_cast<std::uint64_t>(t));
      if (!r.solved()) continue;
      ++solved;
      iterations += r.iterations;
      forwardKinematics(*model, state);
      const Pose tip = tipPose(state, target);
      const Vec3 d = target.pose.linear().transpose() * (tip.translation() - target.pose.translation());
      EXPECT_LE(d.cwiseAbs().maxCoeff(), 1e-5 + 1e-12) << c.file;  // per axis of the target frame
      EXPECT_TRUE(withinBounds(*model, g, state.positions())) << c.file;
      const IkResult again = run(static_cast<std::uint64_t>(t));
      EXPECT_EQ(again.q, r.q) << c.file;
    }
    std::printf("%s: kdl_steps solved %d of %d, %.0f iterations per solve\n", c.file, solved, trials,
                solved ? static_cast<double>(iterations) / solved : 0.0);
    EXPECT_GE(solved, trials * 9 / 10) << c.file << " solved " << solved << " of " << trials;
  }
}

// original_validation judges a state as robowflex validates an IK result: MoveIt's constraint
// distance from the region's centre (position, plus half the Euler angles), not the
// tolerances. A tip inside a large region but 8 cm from its centre is refused; one near the
// centre is taken.
TEST(Ik, OriginalValidationMeasuresFromTheRegionsCentre) {
  MBM_REQUIRE_SHARED();
  auto model = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  const GroupModel& g = model->group("panda_arm");
  KinematicState state(model);
  forwardKinematics(*model, state);
  const VecX seed = state.groupPositions(g);
  IkTarget t;
  t.link = g.tips.front();
  const Pose tip = tipPose(state, t);
  // The distance itself: 3 cm off and turned 0.04 rad about x gives 0.03 + 0.04 / 2.
  t.pose = tip * makePose(Vec3(0.03, 0, 0), Quat(Eigen::AngleAxisd(0.04, Vec3::UnitX())));
  EXPECT_NEAR(originalQueryDistance(state, {t}), 0.05, 1e-9);
  // Two tips weigh 1/2 each: the same target twice gives the same distance.
  EXPECT_NEAR(originalQueryDistance(state, {t, t}), 0.05, 1e-9);
  // A 20 cm box whose centre lies 8 cm from the tip: the seed is within its tolerances.
  t.pose = tip * makePose(Vec3(0.08, 0, 0), Quat::Identity());
  t.position_tolerance = Vec3::Constant(0.1);
  t.position_axes = Mat3::Identity();
  IkOptions o;
  o.check_collisions = false;
  o.timeout = 1e9;
  o.max_attempts = 200;  // 6.5 % of the box lies within 5 cm of its centre
  o.max_iterations = 500;
  o.kdl_steps = true;
  Rng rng(3);
  const IkResult plain = solveIk(*model, g, state, {t}, nullptr, rng, o);
  ASSERT_TRUE(plain.solved());
  EXPECT_EQ(plain.attempts, 1);
  EXPECT_TRUE(plain.q.isApprox(seed));  // within the box already: taken as it is
  o.sample_targets = true;
  o.original_validation = true;
  for (int i = 0; i < 10; ++i) {
    state.setGroupPositions(g, seed.data());
    forwardKinematics(*model, state);
    const IkResult r = solveIk(*model, g, state, {t}, nullptr, rng, o);
    ASSERT_TRUE(r.solved()) << i;
    EXPECT_LE(originalQueryDistance(state, {t}), 0.05 + 1e-12) << i;
    EXPECT_FALSE(r.q.isApprox(seed)) << i;
  }
}

TEST(Ik, ToleranceIsHonouredAndUnreachableIsAStatus) {
  MBM_REQUIRE_SHARED();
  auto model = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  const GroupModel& g = model->group("panda_arm");
  KinematicState state(model);
  Rng rng(3);
  IkTarget far;
  far.link = g.tips.front();
  far.pose = makePose(Vec3(3.0, 0, 0.5), Quat::Identity());  // beyond reach
  IkOptions o;
  o.check_collisions = false;
  o.timeout = 0.02;
  const VecX before = state.groupPositions(g);
  const IkResult r = solveIk(*model, g, state, {far}, nullptr, rng, o);
  EXPECT_EQ(r.status, IkStatus::NoSolution);
  EXPECT_GT(r.attempts, 1);
  EXPECT_EQ(state.groupPositions(g), before);  // state left as it was
  // A loose tolerance is met with errors up to it, not beyond.
  forwardKinematics(*model, state);
  IkTarget loose;
  loose.link = g.tips.front();
  loose.pose = state.linkPose(loose.link) * makePose(Vec3(0.05, 0, 0), Quat::Identity());
  loose.position_tolerance = Vec3(0.04, 0.01, 0.01);
  loose.orientation_tolerance = Vec3::Constant(0.1);
  const IkResult lr = solveIk(*model, g, state, {loose}, nullptr, rng, o);
  ASSERT_TRUE(lr.solved());
  forwardKinematics(*model, state);
  const Vec3 d = loose.pose.linear().transpose() * (tipPose(state, loose).translation() - loose.pose.translation());
  EXPECT_LE(std::abs(d.x()), 0.04 + 1e-9);
  EXPECT_GE(std::abs(d.x()), 0.009);  // it stopped at the tolerance, not at the centre
}

TEST(Ik, FirstAcceptableTakesTheFirstApproximationAsTheOriginalDoes) {
  MBM_REQUIRE_SHARED();
  auto model = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  const GroupModel& g = model->group("panda_arm");
  KinematicState state(model);
  forwardKinematics(*model, state);
  const VecX seed = state.groupPositions(g);
  IkTarget near;  // 1 cm from where the seed puts the tip: within 0.05 beyond tolerance
  near.link = g.tips.front();
  near.pose = state.linkPose(near.link) * makePose(Vec3(0.01, 0, 0), Quat::Identity());
  IkOptions o;
  o.check_collisions = false;
  o.timeout = 1e9;
  o.max_attempts = 20;
  o.max_iterations = 1;  // an attempt ends where it starts: never within tolerance
  o.approximate_distance = 0.05;
  Rng rng(5);
  const IkResult best = solveIk(*model, g, state, {near}, nullptr, rng, o);
  EXPECT_EQ(best.status, IkStatus::Approximate);
  EXPECT_EQ(best.attempts, 20);  // searched every attempt for a solution within tolerance
  state.setGroupPositions(g, seed.data());
  o.first_acceptable = true;
  const IkResult first = solveIk(*model, g, state, {near}, nullptr, rng, o);
  EXPECT_EQ(first.status, IkStatus::Approximate);
  EXPECT_EQ(first.attempts, 1);  // the seed's attempt ended within 0.05: taken
  EXPECT_TRUE(first.q.isApprox(seed));
  EXPECT_NEAR(first.position_error, 0.01, 1e-3);
}

// continue_stalled (the original's robowflex + KDL): an attempt that ends collision-free without
// converging hands its last iterate to the next attempt, which goes on from there. With the
// same deterministic steps, five attempts of 10 iterations then walk exactly the path one
// attempt of 50 walks; with restarts from random states they do not. A stalled state in
// collision makes the next attempt start from a random state (KDL's own restart).
TEST(Ik, ContinueStalledGoesOnWhereTheLastAttemptEnded) {
  MBM_REQUIRE_SHARED();
  auto model = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  const GroupModel& g = model->group("panda_arm");
  Rng pick(11);
  int checked = 0;
  for (int trial = 0; trial < 20 && checked < 3; ++trial) {
    // A reachable pose far (in joint space) from the default state.
    KinematicState goal(model);
    const IkTarget t = reachableTarget(*model, g, goal, pick);
    IkOptions o;
    o.check_collisions = false;
    o.timeout = 1e9;
    o.max_attempts = 1;
    o.max_iterations = 50;
    KinematicState one(model);
    Rng r1(2);
    const IkResult single = solveIk(*model, g, one, {t}, nullptr, r1, o);
    if (!single.solved() || single.iterations <= 12) continue;  // it must need several attempts
    ++checked;
    o.max_attempts = 5;
    o.max_iterations = 10;
    o.continue_stalled = true;
    KinematicState five(model);
    Rng r5(2);
    const IkResult chained = solveIk(*model, g, five, {t}, nullptr, r5, o);
    ASSERT_TRUE(chained.solved()) << trial;
    EXPECT_EQ(chained.q, single.q) << trial;  // the same iterates, bit for bit
    EXPECT_EQ(chained.iterations, single.iterations) << trial;
    EXPECT_GT(chained.attempts, 1) << trial;
    o.continue_stalled = false;  // restarts from random states: another path
    KinematicState restarted(model);
    Rng rr(2);
    const IkResult random = solveIk(*model, g, restarted, {t}, nullptr, rr, o);
    EXPECT_FALSE(random.solved() && random.q == single.q) << trial;
  }
  EXPECT_EQ(checked, 3);
}

// With sample_targets each attempt aims at a pose drawn inside the region (robowflex's
// IKQuery), so the tips of solutions from one seed spread over the whole tolerance box; aimed
// at the region itself, the solver stops where it first enters it (the side facing the seed).
TEST(Ik, SampledTargetsSpreadOverTheRegionAsTheOriginalDoes) {
  MBM_REQUIRE_SHARED();
  auto model = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  const GroupModel& g = model->group("panda_arm");
  KinematicState state(model);
  forwardKinematics(*model, state);
  const VecX seed = state.groupPositions(g);
  IkTarget region;  // a 10 cm box 20 cm ahead of the tip (half extents 5 cm), orientation +-0.2 about z
  region.link = g.tips.front();
  region.pose = state.linkPose(region.link) * makePose(Vec3(0.2, 0, 0), Quat::Identity());
  region.position_tolerance = Vec3::Constant(0.05);
  region.position_axes = Mat3::Identity();
  region.orientation_tolerance = Vec3(1e-3, 1e-3, 0.2);
  auto offsets = [&](bool sample) {
    std::vector<double> along;  // the tip's offset from the region's centre along the approach
    const Vec3 approach = (region.pose.translation() - state.linkPose(region.link).translation()).normalized();
    Rng rng(21);
    for (int i = 0; i < 60; ++i) {
      state.setGroupPositions(g, seed.data());
      forwardKinematics(*model, state);
      IkOptions o;
      o.check_collisions = false;
      o.timeout = 1e9;
      o.sample_targets = sample;
      o.approximate_distance = sample ? 0.05 : 0.0;
      const IkResult r = solveIk(*model, g, state, {region}, nullptr, rng, o);
      EXPECT_TRUE(r.usable()) << i;
      if (!r.usable()) continue;
      EXPECT_LE(r.position_error + r.orientation_error, 0.05) << i;
      along.push_back((tipPose(state, region).translation() - region.pose.translation()).dot(approach));
    }
    return along;
  };
  const std::vector<double> plain = offsets(false), sampled = offsets(true);
  auto spread = [](const std::vector<double>& v) {
    double m = 0, s = 0;
    for (double x : v) m += x / v.size();
    for (double x : v) s += (x - m) * (x - m) / v.size();
    return std::sqrt(s);
  };
  auto mean = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x / v.size();
    return m;
  };
  // From one seed, aimed at the region: always the same near face (offset about -2.5 cm, the
  // half-shrunk box), no spread. Sampled: centred, spread like a uniform of +-5 cm (2.9 cm).
  EXPECT_LT(spread(plain), 0.002);
  EXPECT_LT(mean(plain), -0.02);
  EXPECT_GT(spread(sampled), 0.02);
  EXPECT_NEAR(mean(sampled), 0.0, 0.012);
}

TEST(Ik, CollisionAwareSolutionsAreFree) {
  MBM_REQUIRE_SHARED();
  auto model = loadShared("packages/motion_bench_maker/configs/robots/panda.yaml");
  const GroupModel& g = model->group("panda_arm");
  const auto resolver = test::sharedResolver();
  const PlanningScene scene = loadPlanningScene(test::sharedDir() / "problems/box_panda/scene0001.yaml", resolver);
  CollisionContext ctx(CollisionWorld::create(model, scene));
  KinematicState state(model);
  Rng rng(9);
  int solved = 0;
  for (int t = 0; t < 40; ++t) {
    VecX truth;
    do {  // a random collision-free state as the target
      truth = randomGroupState(*model, g, rng);
      state.setGroupPositions(g, truth.data());
    } while (!ctx.isValid(state));
    IkTarget target;
    target.link = g.tips.front();
    target.pose = tipPose(state, target);
    const VecX start = randomGroupState(*model, g, rng);
    state.setGroupPositions(g, start.data());
    IkOptions o;
    o.timeout = 0.2;
    const IkResult r = solveIk(*model, g, state, {target}, &ctx, rng, o);
    if (!r.solved()) continue;
    ++solved;
    EXPECT_TRUE(ctx.isValid(state));
  }
  EXPECT_GE(solved, 36);
}

TEST(Ik, BothBaxterArmsAtOnce) {
  MBM_REQUIRE_SHARED();
  auto model = loadShared("robots/baxter.yaml");
  const GroupModel& g = model->group("both_arms");
  ASSERT_EQ(g.tips.size(), 2u);
  KinematicState state(model);
  Rng rng(5);
  int solved = 0;
  for (int t = 0; t < 30; ++t) {
    const VecX truth = randomGroupState(*model, g, rng);
    state.setGroupPositions(g, truth.data());
    forwardKinematics(*model, state);
    std::vector<IkTarget> targets(2);
    for (int k = 0; k < 2; ++k) {
      targets[static_cast<std::size_t>(k)].link = g.tips[static_cast<std::size_t>(k)];
      targets[static_cast<std::size_t>(k)].pose = tipPose(state, targets[static_cast<std::size_t>(k)]);
    }
    const VecX start = randomGroupState(*model, g, rng);
    state.setGroupPositions(g, start.data());
    IkOptions o;
    o.check_collisions = false;
    o.timeout = 0.3;
    if (!solveIk(*model, g, state, targets, nullptr, rng, o).solved()) continue;
    ++solved;
    forwardKinematics(*model, state);
    for (const auto& tg : targets) EXPECT_TRUE(withinTolerance(tipPose(state, tg), tg));
  }
  EXPECT_GE(solved, 27);
}

}  // namespace
}  // namespace mbm
