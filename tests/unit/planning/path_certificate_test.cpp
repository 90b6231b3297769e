// Continuous-time path certification (path_certificate.h): paths that a discrete check passes
// but that cross or graze an obstacle between checked states are refused, free paths are
// certified with the clearance they have, and every committed dataset's path is certified.
#include "cli_runner.h"

#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/planning.h>
#include <mbm/problem_check.h>

#include <chrono>
#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

// The built-in Panda in a scene of one box (centre, size), its arm's start at `start`.
PlanningProblemPtr boxProblem(const Vec3& centre, const Vec3& size, const VecX& start) {
  const ResourceResolver r = ResourceResolver::fromEnvironment();
  auto model = loadRobot("panda", r, false);
  std::ostringstream scene;
  scene << "name: plate\nrobot_state:\n  joint_state:\n    name: [panda_finger_joint1, panda_finger_joint2]\n"
        << "    position: [0.02, 0.02]\nworld:\n  collision_objects:\n    - id: plate\n"
        << "      header: {frame_id: world}\n      pose: {position: {x: " << centre.x() << ", y: " << centre.y()
        << ", z: " << centre.z() << "}, orientation: {x: 0, y: 0, z: 0, w: 1}}\n"
        << "      primitives:\n        - type: box\n          dimensions: [" << size.x() << ", " << size.y() << ", "
        << size.z() << "]\n      primitive_poses:\n        - position: {x: 0, y: 0, z: 0}\n"
        << "          orientation: {x: 0, y: 0, z: 0, w: 1}\n";
  std::ostringstream request;
  request << "group_name: panda_arm\nstart_state:\n  joint_state:\n    name: [panda_joint1, panda_joint2, panda_joint3, "
             "panda_joint4, panda_joint5, panda_joint6, panda_joint7]\n    position: [";
  for (Eigen::Index i = 0; i < start.size(); ++i) request << (i ? ", " : "") << start[i];
  request << "]\ngoal_constraints:\n  - joint_constraints:\n";
  const char* names[] = {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                         "panda_joint5", "panda_joint6", "panda_joint7"};
  for (Eigen::Index i = 0; i < start.size(); ++i)
    request << "      - {joint_name: " << names[i] << ", position: " << start[i]
            << ", tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}\n";
  return PlanningProblem::create(model, parsePlanningScene(scene.str(), "plate.yaml", r),
                                 parseMotionPlanRequest(request.str(), "plate_request.yaml", r));
}

VecX ready() {
  VecX q(7);
  q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  return q;
}

// Where the hand (the flange link, panda_link8) is at q.
Vec3 handAt(const PlanningProblem& p, const VecX& q) {
  KinematicState s(p.model());
  s.setPositions(p.startState());
  s.setGroupPositions(p.group(), q.data());
  forwardKinematics(*p.model(), s);
  return s.linkPose(p.model()->linkIndex("panda_link8")).translation();
}

// The smallest robot-scene distance over `samples` states of each segment (dense sampling).
double sampledClearance(const PlanningProblem& p, const std::vector<VecX>& path, int samples) {
  CollisionContext ctx(p.world());
  KinematicState s(p.model());
  s.setPositions(p.startState());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    for (int i = 0; i <= samples; ++i) {
      const VecX q = path[k] + (path[k + 1] - path[k]) * (double(i) / samples);
      s.setGroupPositions(p.group(), q.data());
      forwardKinematics(*p.model(), s);
      best = std::min(best, ctx.worldDistance(s));
    }
  return best;
}

// Joint 1 turns the arm from -0.6 to 0.6 rad; at 0 the hand (fingers down) crosses the plane
// y = 0, where the plates below stand.
struct Sweep {
  VecX a = ready(), b = ready();
  Vec3 hand;  // the hand at joint 1 = 0
  Sweep() {
    a[0] = -0.6;
    b[0] = 0.6;
    hand = handAt(*boxProblem(Vec3(5, 5, 5), Vec3(0.1, 0.1, 0.1), ready()), ready());
  }
  // A plate 2 mm thick and 10 cm wide in the plane y = 0, under the hand, its top at `top`.
  PlanningProblemPtr plate(double top, double height = 0.3) const {
    return boxProblem(Vec3(hand.x(), 0.0, top - height / 2), Vec3(0.1, 0.002, height), a);
  }
};

// The first t of a..b (of `samples` steps) where the robot collides; 1 when none does.
double firstContact(const PlanningProblem& p, const VecX& a, const VecX& b, int samples) {
  CollisionContext ctx(p.world());
  KinematicState s(p.model());
  s.setPositions(p.startState());
  for (int i = 0; i <= samples; ++i) {
    const VecX q = a + (b - a) * (double(i) / samples);
    s.setGroupPositions(p.group(), q.data());
    forwardKinematics(*p.model(), s);
    if (ctx.worldDistance(s) < 0.0) return double(i) / samples;
  }
  return 1.0;
}

// A plate that the arm sweeps through between two checked states: certification stops just
// before the first contact.
TEST(PathCertificate, RefusesAMotionThroughAPlateBetweenCheckedStates) {
  const Sweep sw;
  const PlanningProblemPtr p = sw.plate(sw.hand.z() + 0.15);
  // Both ends are free, and a check every 0.1 of the space's extent misses the plate.
  EXPECT_TRUE(pathValid(*p, {sw.a}, 0.1));
  EXPECT_TRUE(pathValid(*p, {sw.b}, 0.1));
  EXPECT_TRUE(pathValid(*p, {sw.a, sw.b}, 0.1)) << "the coarse discrete check should miss the plate";
  EXPECT_FALSE(pathValid(*p, {sw.a, sw.b}, 0.0005));
  const double hit = firstContact(*p, sw.a, sw.b, 2000);
  ASSERT_LT(hit, 1.0);
  const PathCertificate c = certifyPath(*p, {sw.a, sw.b});
  EXPECT_FALSE(c.certified) << c.states << " states, clearance " << c.min_clearance;
  EXPECT_EQ(c.segment, 0u);
  EXPECT_LE(c.at, hit);
  EXPECT_GT(c.at, hit - 0.002) << c.message;
  EXPECT_NE(c.message.find("plate"), std::string::npos) << c.message;
}

// The plate lowered until the arm only grazes its top edge, less than 0.1 mm deep, between the
// states a discrete check at the planners' resolution (0.005 of the extent) looks at.
TEST(PathCertificate, RefusesAGrazeBetweenCoarseSamples) {
  const Sweep sw;
  // The highest plate top the motion clears, by bisection on a dense sampling of the motion.
  double free_top = sw.hand.z() - 0.4, hit_top = sw.hand.z() + 0.15;
  ASSERT_GT(sampledClearance(*sw.plate(free_top), {sw.a, sw.b}, 1000), 0.0);
  for (int i = 0; i < 24; ++i) {
    const double mid = 0.5 * (free_top + hit_top);
    (sampledClearance(*sw.plate(mid), {sw.a, sw.b}, 1000) > 0.0 ? free_top : hit_top) = mid;
  }
  // 0.1 mm higher: a graze, found by sampling the motion densely.
  const PlanningProblemPtr p = sw.plate(free_top + 1e-4);
  const double depth = -sampledClearance(*p, {sw.a, sw.b}, 20000);
  EXPECT_GT(depth, 0.0);
  EXPECT_LT(depth, 2e-4);
  EXPECT_TRUE(pathValid(*p, {sw.a, sw.b}, 0.005)) << "the discrete check should miss the graze";
  const PathCertificate c = certifyPath(*p, {sw.a, sw.b});
  EXPECT_FALSE(c.certified) << c.min_clearance;
  EXPECT_NE(c.message.find("plate"), std::string::npos) << c.message;
  // 2 mm lower it is certified, with that clearance.
  const PathCertificate d = certifyPath(*sw.plate(free_top - 0.002), {sw.a, sw.b});
  EXPECT_TRUE(d.certified) << d.message;
  EXPECT_NEAR(d.min_clearance, 0.002, 2e-4);
}

// A free path's certificate agrees with dense sampling on the clearance it reports.
TEST(PathCertificate, FreePathsAreCertifiedWithTheirClearance) {
  VecX a = ready(), b = ready(), c = ready();
  a[0] = -0.6;
  b[0] = 0.6;
  c[0] = 0.6;
  c[3] = -1.6;
  const PlanningProblemPtr probe = boxProblem(Vec3(5, 5, 5), Vec3(0.1, 0.1, 0.1), a);
  const PlanningProblemPtr p = boxProblem(Vec3(0.5, 0.0, 0.02), Vec3(0.6, 0.6, 0.04), a);  // a low table
  const std::vector<VecX> path = {a, b, c};
  const PathCertificate cert = certifyPath(*p, path);
  ASSERT_TRUE(cert.certified) << cert.message;
  const double dense = sampledClearance(*p, path, 5000);
  EXPECT_GE(cert.min_clearance, dense - 1e-9);
  EXPECT_LT(cert.min_clearance - dense, 5e-3);
  EXPECT_GT(cert.states, 2u);
  EXPECT_TRUE(std::isfinite(cert.min_self_clearance));
}

// A certified path's file carries its clearance (mbm.min_clearance), and reads back the same.
TEST(PathCertificate, PathFilesCarryTheClearance) {
  const fs::path file = fs::temp_directory_path() / ("mbm_path_clearance_" + std::to_string(::getpid()) + ".yaml");
  const std::vector<VecX> path = {ready(), ready() * 0.5};
  saveTrajectory({"a", "b", "c", "d", "e", "f", "g"}, path, file, 0.00125);
  const std::string text = test::readFile(file);
  EXPECT_NE(text.find("mbm:\n  certified: true\n  min_clearance: 0.00125"), std::string::npos) << text;
  const auto [names, back] = loadTrajectory(file);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1], path[1]);
  // Without a certificate, the original's layout alone.
  saveTrajectory({"a", "b", "c", "d", "e", "f", "g"}, path, file);
  EXPECT_EQ(test::readFile(file).find("mbm:"), std::string::npos);
  fs::remove(file);
}

// Every path of the committed datasets (mbm's own, as generated) is certified.
TEST(PathCertificate, EveryCommittedDatasetPathIsCertified) {
  const ResourceResolver r = ResourceResolver::fromEnvironment();
  setWarningsEnabled(false);
  std::size_t paths = 0, states = 0;
  double worst = std::numeric_limits<double>::infinity();
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& e : fs::directory_iterator(test::sourceDir() / "datasets")) {
    if (!e.is_directory()) continue;
    // Built-in datasets are named CONFIG_ROBOT (datasets/README.md).
    const std::string name = e.path().filename().string();
    const RobotModelPtr model = loadRobot(name.substr(name.rfind('_') + 1), r, false);
    for (const auto& f : listProblems(e.path())) {
      const fs::path path_file = e.path() / ("path" + f.name + ".yaml");
      if (!fs::exists(path_file)) continue;
      auto problem = PlanningProblem::create(model, loadPlanningScene(f.scene, r), loadMotionPlanRequest(f.request, r),
                                             {}, e.path().filename().string() + "/" + f.name);
      const auto [names, path] = loadTrajectory(path_file);
      const PathCertificate c = certifyPath(*problem, path);
      EXPECT_TRUE(c.certified) << problem->name() << ": segment " << c.segment << " at " << c.at << ": " << c.message;
      ++paths;
      states += c.states;
      worst = std::min(worst, c.min_clearance);
    }
  }
  setWarningsEnabled(true);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(paths, 50u);
  std::printf("%zu paths, %zu measured states, smallest clearance %.6f m, %.1f s\n", paths, states, worst, secs);
}

}  // namespace
}  // namespace mbm
