// mbm robot fit-primitives' engine: the written robot has the real robot's kinematics and
// semantics, and its primitives enclose every vertex of the real collision meshes.
#include "fixture.h"
#include "robot_compare.h"

#include <mbm/kinematics.h>
#include <mbm/robot_fit.h>
#include <mbm/rng.h>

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
  const RobotFit fit = fitRobotPrimitives(*real, o);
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
  EXPECT_GT(test::compareFitted(*real, *fitted), 1000u);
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

}  // namespace
}  // namespace mbm
