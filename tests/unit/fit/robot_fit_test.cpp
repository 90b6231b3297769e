// mbm robot fit-primitives' engine: the written robot has the real robot's kinematics and
// semantics, and its primitives enclose every vertex of the real collision meshes.
#include "fixture.h"
#include "robot_compare.h"

#include <mbm/kinematics.h>
#include <mbm/robot_fit.h>
#include <mbm/rng.h>

#include <cmath>
#include <fstream>
#include <numbers>

namespace mbm {
namespace {

namespace fs = std::filesystem;

TEST(RobotFit, RealPandaBecomesPrimitivesWithTheSameKinematics) {
  MBM_REQUIRE_SHARED();
  const ResourceResolver r = test::sharedResolver();
  const RobotModelPtr real =
      loadRobot((test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml").string(), r);
  RobotFitOptions o;
  o.max_pieces = 2;
  std::vector<std::string> progress;  // "link done/total", one per link with meshes
  const RobotFit fit = fitRobotPrimitives(*real, o, [&](const std::string& link, std::size_t done, std::size_t total) {
    progress.push_back(link + " " + std::to_string(done) + "/" + std::to_string(total));
  });
  std::vector<std::string> expected;
  for (const LinkFit& l : fit.links)
    if (!l.primitives.empty() && !l.kept) expected.push_back(l.link);
  ASSERT_EQ(progress.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(progress[i], expected[i] + " " + std::to_string(i) + "/" + std::to_string(expected.size()));
  const fs::path dir = fs::temp_directory_path() / ("mbm_robot_fit_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path yaml = writeFittedRobot(*real, fit, o, dir, "panda", "test");
  for (const char* f : {"panda.urdf", "panda.srdf", "joint_limits.yaml", "kinematics.yaml", "panda.yaml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  for (const LinkFit& l : fit.links) {
    if (l.primitives.empty()) continue;
    EXPECT_GT(l.volumeRatio(), 1.0) << l.link;  // encloses the hull, so larger
    EXPECT_LT(l.volumeRatio(), 4.0) << l.link;  // but not absurdly
    EXPECT_GT(l.margin, 0.0) << l.link;
    EXPECT_LE(l.primitives.size(), 2u) << l.link;
  }
  const RobotModelPtr fitted = loadRobot(yaml.string(), r);
  EXPECT_GT(test::compareFitted(real, fitted), 1000u);
  // The description's default state is the real one's.
  EXPECT_EQ(fitted->defaultPositions(), real->defaultPositions());
  fs::remove_all(dir);
}

TEST(RobotFit, PrimitiveLinksAreKept) {
  const ResourceResolver r;
  const std::string urdf = R"(<robot name="two">
    <link name="a"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision></link>
    <link name="b"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.5" rpy="0.1 0.2 0.3"/>
      <axis xyz="0 1 0"/><limit lower="-1" upper="2" effort="5" velocity="3"/></joint>
  </robot>)";
  const RobotModelPtr m = RobotModel::fromStrings(urdf, "", r);
  const RobotFit fit = fitRobotPrimitives(*m);
  ASSERT_EQ(fit.links.size(), 2u);
  EXPECT_TRUE(fit.links[0].kept);
  EXPECT_TRUE(fit.links[1].kept);
  const RobotModelPtr back = RobotModel::fromStrings(fittedUrdf(*m, fit, {}, "x -- y"), "", r);
  EXPECT_EQ(back->joint(0).max_effort, 5.0);
  EXPECT_EQ(back->link(0).collision[0].shape.dimensions, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_TRUE(back->joint(0).origin.isApprox(m->joint(0).origin, 1e-15));
  EXPECT_EQ(back->link(0).visual.size(), 1u);  // the primitives, as visuals
}


// An arm link as the UR5's upper arm is: a joint housing (a cylinder about the joint's axis,
// here y) with a tube leaving it along z, joined by a fillet that is wider than the tube. A
// box over housing and fillet sweeps past the housing as the joint turns (its corners meet the
// base plate below); the fit puts a cylinder on the joint's axis line instead, so that below
// the axis nothing reaches farther from it than the housing does.
TEST(RobotFit, JointHousingBecomesACylinderOnTheAxis) {
  const fs::path dir = fs::temp_directory_path() / ("mbm_housing_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream stl(dir / "arm.stl");
  stl << "solid arm\n";
  const auto tri = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    stl << "facet normal 0 0 0\nouter loop\n";
    for (const Vec3& v : {a, b, c}) stl << "vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    stl << "endloop\nendfacet\n";
  };
  constexpr int n = 24;
  const double two_pi = 2 * std::numbers::pi;
  // A closed band between two rings: ring(k, s) for s = 0 and 1.
  const auto band = [&](const auto& ring) {
    for (int k = 0; k < n; ++k) {
      tri(ring(k, 0.0), ring(k + 1, 0.0), ring(k + 1, 1.0));
      tri(ring(k, 0.0), ring(k + 1, 1.0), ring(k, 1.0));
    }
  };
  const double rh = 0.06, hh = 0.065;  // housing radius and half length, about y
  band([&](int k, double s) {
    const double a = two_pi * k / n;
    return Vec3(rh * std::cos(a), -hh + 2 * hh * s, rh * std::sin(a));
  });
  for (double y : {-hh, hh})
    for (int k = 0; k < n; ++k) {
      const double a = two_pi * k / n, b = two_pi * (k + 1) / n;
      tri(Vec3(0, y, 0), Vec3(rh * std::cos(a), y, rh * std::sin(a)), Vec3(rh * std::cos(b), y, rh * std::sin(b)));
    }
  // Fillet: from an ellipse as wide as the housing in y at z = 0.03 to the tube at z = 0.1.
  band([&](int k, double s) {
    const double a = two_pi * k / n, z = 0.03 + 0.07 * s;
    return Vec3((0.052 - 0.002 * s) * std::cos(a), (hh - (hh - 0.05) * s) * std::sin(a), z);
  });
  // Tube of radius 0.05 along z up to 0.4, closed at the top.
  band([&](int k, double s) {
    const double a = two_pi * k / n;
    return Vec3(0.05 * std::cos(a), 0.05 * std::sin(a), 0.1 + 0.3 * s);
  });
  for (int k = 0; k < n; ++k) {
    const double a = two_pi * k / n, b = two_pi * (k + 1) / n;
    tri(Vec3(0, 0, 0.4), Vec3(0.05 * std::cos(a), 0.05 * std::sin(a), 0.4), Vec3(0.05 * std::cos(b), 0.05 * std::sin(b), 0.4));
  }
  stl << "endsolid arm\n";
  stl.close();
  const std::string urdf = R"(<robot name="arm">
    <link name="base"/>
    <link name="arm"><collision><geometry><mesh filename=")" + (dir / "arm.stl").string() + R"("/></geometry></collision></link>
    <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  </robot>)";
  const ResourceResolver r;
  const RobotModelPtr m = RobotModel::fromStrings(urdf, "", r);
  RobotFitOptions o;
  o.joint_weight = 8;
  o.joint_reach = 0.3;
  o.max_pieces = 3;
  const LinkFit fit = fitLinkPrimitives(*m, 1, o);
  ASSERT_FALSE(fit.primitives.empty());
  // Every vertex is enclosed.
  for (const Vec3& v : m->link(1).collision[0].shape.mesh->vertices) {
    bool in = false;
    for (const Primitive& p : fit.primitives) in = in || inside(v, p, 1e-9);
    EXPECT_TRUE(in) << v.transpose();
  }
  // Below the axis, no primitive reaches farther from it than the housing (grown by 1 mm).
  double reach = 0.0;
  for (double x = -0.1; x <= 0.1; x += 0.002)
    for (double y = -0.07; y <= 0.07; y += 0.002)
      for (double z = -0.1; z <= 0.0; z += 0.002) {
        const Vec3 q(x, y, z);
        for (const Primitive& p : fit.primitives)
          if (inside(q, p)) reach = std::max(reach, std::hypot(x, z));
      }
  EXPECT_LE(reach, rh + o.grow + 1e-3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mbm
