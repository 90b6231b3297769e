// Spheres inside the links' geometry (core_spheres.h): every point of every core sphere lies in
// its geometry, and the convex links have some.
#include "fixture.h"
#include "core_spheres.h"
#include "shapes.h"
#include "world_impl.h"

#include <mbm/collision.h>
#include <mbm/log.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <string>

namespace mbm {
namespace {

// Whether point p (in the geometry's link frame) lies in geometry g: a sphere of 1 nm there
// touches it.
bool inside(const detail::Geom& g, const Vec3& p) {
  Shape dot;
  dot.type = Shape::Type::Sphere;
  dot.dimensions = {1e-9};
  const auto probe = detail::makeGeom(dot, Pose::Identity());
  Pose at = Pose::Identity();
  at.translation() = p;
  return detail::testPair(*probe, detail::toBt(at), g, detail::toBt(g.local), 0.0, false).hit;
}

// Core spheres of every link geometry of `model` with points on and in them checked; returns
// how many convex geometries have at least one.
int checkModel(const RobotModelPtr& model, std::size_t& geometries, std::size_t& spheres) {
  const auto world = CollisionWorld::create(model, PlanningScene{});
  const auto& w = world->impl();
  Rng rng(5);
  int with = 0;
  for (const auto& ref : w.robot_geoms) {
    const detail::Geom& g = *ref.geom;
    const auto cores = detail::coreSpheres(g);
    if (g.kind == detail::Geom::Kind::Convex) ++geometries;
    if (g.kind != detail::Geom::Kind::Convex) {
      EXPECT_TRUE(cores.empty()) << g.description << ": a concave mesh has no core spheres";
      continue;
    }
    with += cores.empty() ? 0 : 1;
    for (const auto& s : cores) {
      ++spheres;
      EXPECT_GT(s.radius, 0.0);
      EXPECT_TRUE(inside(g, s.centre)) << g.description << ": centre outside";
      for (int k = 0; k < 200; ++k) {
        Vec3 d(rng.gaussian(), rng.gaussian(), rng.gaussian());
        d.normalize();
        const Vec3 p = s.centre + s.radius * d;
        if (!inside(g, p)) {
          ADD_FAILURE() << model->name() << " " << g.description << ": a point of a core sphere (r " << s.radius
                        << ") lies outside the geometry";
          return with;
        }
      }
    }
  }
  return with;
}

TEST(CoreSpheres, LieInsideEveryBuiltinRobotsGeometry) {
  ResourceResolver resolver;
  for (const char* robot : {"panda", "ur5", "fetch", "baxter", "shadowhand"}) {
    std::size_t geometries = 0, spheres = 0;
    const int with = checkModel(loadRobot(robot, resolver, false), geometries, spheres);
    EXPECT_EQ(static_cast<std::size_t>(with), geometries) << robot << ": every primitive has core spheres";
    EXPECT_GE(spheres, geometries) << robot;
  }
}

TEST(CoreSpheres, LieInsideTheRealPandasHulls) {
  MBM_REQUIRE_SHARED();
  const RobotModelPtr model = test::loadRealPanda();
  std::size_t geometries = 0, spheres = 0;
  const int with = checkModel(model, geometries, spheres);
  EXPECT_GE(with, 10);  // the arm's hulls, the hand and the fingers
  EXPECT_GE(spheres, 20u);
}

}  // namespace
}  // namespace mbm
