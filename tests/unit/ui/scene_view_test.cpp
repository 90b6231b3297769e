// The editor's viewport logic without a window: the orbit camera's rays and projections agree
// with the renderer's; the collision worker checks the newest scene off the UI thread.
#include "fixture.h"
#include "scene_view.h"

#include <mbm/render.h>
#include <mbm/robot_model.h>
#include <mbm/scene_sampler.h>

#include <chrono>
#include <thread>

namespace mbm {
namespace {

using ui::OrbitCamera;

TEST(OrbitCamera, RaysPassThroughTheProjectedPoint) {
  OrbitCamera cam;
  cam.target = Vec3(0.5, 0.1, 0.3);
  cam.distance = 2.2;
  cam.yaw = -2.0;
  cam.pitch = 0.5;
  for (bool ortho : {false, true}) {
    cam.orthographic = ortho;
    for (const Vec3& p : {Vec3(0.6, 0.2, 0.3), Vec3(0.2, -0.3, 0.9), Vec3(1.0, 0.5, 0.0)}) {
      double x, y;
      ASSERT_TRUE(cam.project(p, 740, 770, x, y));
      Vec3 o, d;
      cam.ray(x - 0.5, y - 0.5, 740, 770, o, d);  // ray() aims at the pixel's centre
      const double off = ((p - o) - (p - o).dot(d) * d).norm();
      EXPECT_LT(off, 1e-9) << (ortho ? "orthographic " : "perspective ") << p.transpose();
    }
  }
  // The renderer's projection agrees with the camera's.
  cam.orthographic = false;
  const Camera c = cam.camera();
  double x, y;
  ASSERT_TRUE(cam.project(Vec3(0.7, 0.0, 0.4), 640, 360, x, y));
  const auto r = projectToPixel(c, Vec3(0.7, 0.0, 0.4), 640, 360);
  ASSERT_TRUE(r);
  EXPECT_NEAR(x, r->x(), 0.51);
  EXPECT_NEAR(y, r->y(), 0.51);
}

TEST(OrbitCamera, OrbitPanZoomAndFraming) {
  OrbitCamera cam;
  const Vec3 target = cam.target;
  cam.orbit(0.3, 5.0);
  EXPECT_LE(cam.pitch, 1.55) << "pitch stays short of the pole";
  cam.zoom(0.5);
  EXPECT_NEAR((cam.camera().eye - cam.camera().target).norm(), cam.distance, 1e-12);
  cam.pan(0.1, 0.0);
  EXPECT_GT((cam.target - target).norm(), 0.0);
  cam.frame(Vec3(-1, -1, 0), Vec3(1, 1, 1), 1.5);
  EXPECT_TRUE(cam.target.isApprox(Vec3(0, 0, 0.5)));
  EXPECT_GT(cam.distance, 1.5);
}

// A click where an object is drawn selects it: the camera's ray through the object's centre
// meets that object first in the collision world built from the document's world scene.
TEST(SceneView, RayThroughAnObjectsCentreMeetsIt) {
  const ResourceResolver resolver = ResourceResolver::fromEnvironment();
  const EditorDocument doc = EditorDocument::openConfig(test::sourceDir() / "configs/problems/box_panda.yaml", resolver);
  const RobotModelPtr model = loadRobot(doc.robot(), resolver, false);
  const PlanningScene scene = ui::worldScene(doc, model);
  const auto world = CollisionWorld::create(model, scene);
  KinematicState state(model);
  state.apply(scene.robot_state, "scene");
  forwardKinematics(*model, state);
  OrbitCamera cam;
  cam.frame(NamedView::Iso, Vec3(-0.2, -0.4, 0), Vec3(0.9, 0.4, 0.9), 740.0 / 772);
  for (const char* id : {"can", "side_back"}) {
    const Vec3 c = objectPose(*scene.findObject(id)).translation();
    double x, y;
    ASSERT_TRUE(cam.project(c, 740, 772, x, y));
    Vec3 o, d;
    cam.ray(x - 0.5, y - 0.5, 740, 772, o, d);
    const auto hit = castRay(*world, state, o, d);
    ASSERT_TRUE(hit) << id;
    EXPECT_EQ(hit->body, id) << "ray from " << o.transpose() << " along " << d.transpose() << " hits " << hit->body
                             << " at " << hit->point.transpose();
  }
}

}  // namespace
}  // namespace mbm
