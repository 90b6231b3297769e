// Sensed scenes: depth-camera points lie on the true surfaces, the OctoMap covers what the
// cameras see and nothing far from it, the same inputs give the same tree, bad sensors files
// are refused with the file and field.
#include "unit/render/render_fixture.h"

#include <mbm/collision.h>
#include <mbm/pictures.h>
#include <mbm/robot_model.h>
#include <mbm/scene_sampler.h>
#include <mbm/sensing.h>

#include <octomap/OcTree.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using test::renderer;

// The built-in box scene in the world frame, and its sensors.
struct BoxFixture {
  ResourceResolver resolver = ResourceResolver::fromEnvironment();
  PlanningScene scene = loadPlanningScene(test::sourceDir() / "assets/scenes/box.yaml", resolver);
  SensorsConfig sensors = loadSensorsConfig(test::sourceDir() / "configs/scenes/box/sensors.yaml", resolver);
};

// Distance from p to the nearest surface of the scene's boxes and cylinders (their solids'
// boundaries), exactly.
double surfaceDistance(const PlanningScene& scene, const Vec3& p) {
  double best = 1e9;
  for (const CollisionObject& o : scene.objects)
    for (std::size_t k = 0; k < o.shapes.size(); ++k) {
      const Pose T = o.pose * o.shape_poses[k];
      const Vec3 q = T.inverse() * p;
      const Shape& s = o.shapes[k];
      double d = 1e9;
      if (s.type == Shape::Type::Box) {
        const Vec3 h(s.dimensions[0] / 2, s.dimensions[1] / 2, s.dimensions[2] / 2);
        const Vec3 e = q.cwiseAbs() - h;
        const double outside = e.cwiseMax(0.0).norm(), inside = std::min(e.maxCoeff(), 0.0);
        d = std::abs(outside + inside);
      } else if (s.type == Shape::Type::Cylinder) {
        const double hh = s.dimensions[0] / 2, r = s.dimensions[1];
        const Eigen::Vector2d e(std::hypot(q.x(), q.y()) - r, std::abs(q.z()) - hh);
        const double outside = e.cwiseMax(0.0).norm(), inside = std::min(e.maxCoeff(), 0.0);
        d = std::abs(outside + inside);
      }
      best = std::min(best, d);
    }
  return best;
}

TEST(Sensing, PointsLieOnTheSurfaces) {
  BoxFixture f;
  const auto t0 = std::chrono::steady_clock::now();
  const SensedScene s = senseScene(renderer(), f.sensors, f.scene);
  std::printf("sensed the box: %zu views, %zu points, %zu occupied and %zu free cells, %.2f s\n", s.views.size(),
              s.points.size(), s.occupied, s.free,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_EQ(s.views.size(), f.sensors.look_objects.size() * f.sensors.cam_points.size());
  ASSERT_GT(s.points.size(), 5000u);
  double sum = 0, worst = 0;
  for (const auto& p : s.points) {
    const double d = surfaceDistance(f.scene, p.cast<double>());
    sum += d;
    worst = std::max(worst, d);
  }
  EXPECT_LT(worst, 2e-3) << "every point within depth precision of a surface";
  EXPECT_LT(sum / s.points.size(), f.sensors.resolution / 4);
}

// A scene of one object at the origin, "Thing", and the original's camera 1 m along +x looking at it.
PlanningScene oneObject(Shape::Type type, std::vector<double> dimensions) {
  PlanningScene scene;
  CollisionObject o;
  o.id = "Thing";
  Shape shape;
  shape.type = type;
  shape.dimensions = std::move(dimensions);
  o.shapes.push_back(shape);
  o.shape_poses.push_back(Pose::Identity());
  scene.objects.push_back(o);
  return scene;
}
SensorsConfig oneCamera(int width, int height, double resolution) {
  SensorsConfig sensors;
  sensors.camera = {550, 550, width, height, 0.01, 10};
  sensors.look_objects.push_back({"Thing", Vec3::Zero()});
  sensors.cam_points.push_back(Vec3(1, 0, 0));
  sensors.resolution = resolution;
  return sensors;
}

// One camera 1 m along +x from a can (3 cm radius) looks at it: with MoveIt's triangles (the
// original's cameras) the can is a hexagonal prism with corners at 0, 60, ... degrees, so seen
// along x its outline spans y = ±r sin 60°; smooth, ±r.
TEST(Sensing, MoveItPrimitivesSeeACanAsAHexagonalPrism) {
  const PlanningScene scene = oneObject(Shape::Type::Cylinder, {0.12, 0.03});
  SensorsConfig sensors = oneCamera(640, 480, 0.005);
  auto half_width = [&](PrimitiveMeshes style) {
    sensors.primitives = style;
    double w = 0;
    for (const auto& p : senseScene(renderer(), sensors, scene).points) w = std::max(w, std::abs(double(p.y())));
    return w;
  };
  const double smooth = half_width(PrimitiveMeshes::Smooth), moveit = half_width(PrimitiveMeshes::MoveIt);
  // A pixel at 1 m is 1.8 mm; points are the first of each quarter cell (1.25 mm).
  EXPECT_NEAR(smooth, 0.03, 0.003);
  EXPECT_NEAR(moveit, 0.03 * std::sin(M_PI / 3), 0.003);
  EXPECT_GT(smooth - moveit, 0.002);
}

// pixel_offset 0 (the original's gl_depth_sim: a pixel's depth at its corner) moves every
// point half a pixel up and left in the image: a wall 0.99 m in front of the camera comes back
// 0.99 / (2 * 550) m = 0.9 mm along the camera's -x (world -y) and -y (world +z).
TEST(Sensing, PixelOffsetZeroMovesPointsHalfAPixel) {
  const PlanningScene scene = oneObject(Shape::Type::Box, {0.02, 3, 3});  // a wall facing the camera
  SensorsConfig sensors = oneCamera(160, 120, 0.004);  // points kept per millimetre cell: every pixel (1.8 mm apart)
  auto mean = [&](double offset) {
    sensors.pixel_offset = offset;
    const SensedScene s = senseScene(renderer(), sensors, scene);
    Vec3 sum = Vec3::Zero();
    for (const auto& p : s.points) sum += p.cast<double>();
    EXPECT_EQ(s.points.size(), 160u * 120u);
    return Vec3(sum / static_cast<double>(s.points.size()));
  };
  const Vec3 shift = mean(0.0) - mean(0.5);
  const double half = 0.99 / (2 * 550);
  EXPECT_NEAR(shift.x(), 0.0, 1e-6);
  EXPECT_NEAR(shift.y(), -half, 2e-5);
  EXPECT_NEAR(shift.z(), half, 2e-5);
  EXPECT_EQ(originalCameras(SensorsConfig{}).pixel_offset, 0.0);
  EXPECT_EQ(originalCameras(SensorsConfig{}).primitives, PrimitiveMeshes::MoveIt);
}

TEST(Sensing, OctomapCoversWhatTheCamerasSeeAndNothingElse) {
  BoxFixture f;
  const SensedScene s = senseScene(renderer(), f.sensors, f.scene);
  const octomap::OcTree& tree = *s.tree;
  const double res = f.sensors.resolution;
  // No occupied leaf farther than one cell diagonal from a surface.
  std::size_t occupied = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    ++occupied;
    const Vec3 c(it.getX(), it.getY(), it.getZ());
    ASSERT_LT(surfaceDistance(f.scene, c), std::sqrt(3.0) * it.getSize()) << c.transpose();
  }
  EXPECT_GT(occupied, 100u);
  // Surface points the cameras can see (sampled on the objects, visible when the ray from a
  // camera to them meets that object first) fall in occupied cells.
  auto model = RobotModel::fromStrings(
      R"(<robot name="probe"><link name="base"><collision><origin xyz="50 50 50"/><geometry><sphere radius="0.01"/></geometry></collision></link></robot>)",
      "", f.resolver);
  PlanningScene objects = f.scene;
  objects.robot_state = RobotStateMsg{};  // the probe robot has none of the Panda's joints
  const auto world = CollisionWorld::create(model, objects);
  KinematicState state(model);
  forwardKinematics(*model, state);
  std::mt19937 rng(7);
  std::size_t visible = 0, covered = 0;
  for (const CollisionObject& o : f.scene.objects)
    for (std::size_t k = 0; k < o.shapes.size(); ++k) {
      const Shape& sh = o.shapes[k];
      if (sh.type != Shape::Type::Box) continue;
      const Pose T = o.pose * o.shape_poses[k];
      const Vec3 h(sh.dimensions[0] / 2, sh.dimensions[1] / 2, sh.dimensions[2] / 2);
      std::uniform_real_distribution<double> u(-1, 1);
      for (int n = 0; n < 300; ++n) {
        Vec3 q(u(rng) * h.x(), u(rng) * h.y(), u(rng) * h.z());
        const int axis = static_cast<int>(rng() % 3);
        q[axis] = (rng() % 2 ? 1 : -1) * h[axis];  // on a face
        const Vec3 p = T * q;
        bool seen = false;
        for (const DepthCamera& cam : s.views) {
          const Vec3 d = p - cam.pose.translation();
          const Vec3 z = cam.pose.linear().col(2);
          const double depth = d.dot(z);
          if (depth <= 0) continue;
          const Vec3 local = cam.pose.inverse() * p;
          const double px = local.x() / local.z() * cam.fx + cam.width / 2.0, py = local.y() / local.z() * cam.fy + cam.height / 2.0;
          if (px < 1 || py < 1 || px > cam.width - 1 || py > cam.height - 1) continue;
          const auto hit = castRay(*world, state, cam.pose.translation(), d);
          // Visible: nothing nearer than 1 mm in front of the point, and the face is not seen edge-on.
          if (hit && hit->distance > d.norm() - 1e-3 && std::abs((T.linear().col(axis)).dot(d.normalized())) > 0.2) {
            seen = true;
            break;
          }
        }
        if (!seen) continue;
        ++visible;
        const octomap::OcTreeNode* node = tree.search(p.x(), p.y(), p.z());
        bool in = node && tree.isNodeOccupied(node);
        if (!in) {  // a point exactly on a cell face belongs to either neighbour
          for (int a = 0; a < 3 && !in; ++a)
            for (double sgn : {-1.0, 1.0}) {
              Vec3 pp = p;
              pp[a] += sgn * 1e-4;
              const auto* n2 = tree.search(pp.x(), pp.y(), pp.z());
              if (n2 && tree.isNodeOccupied(n2)) in = true;
            }
        }
        covered += in ? 1 : 0;
      }
    }
  ASSERT_GT(visible, 300u);
  EXPECT_GE(static_cast<double>(covered) / visible, 0.99) << covered << " of " << visible << " visible points";
  (void)res;
}

// Pictures of the sensed box: the OctoMap's cells coloured by height, and the cloud
// (build/test-pictures/sensing/); the picture has the cells' colours.
TEST(Sensing, PicturesOfTheSensedBox) {
  BoxFixture f;
  const SensedScene s = senseScene(renderer(), f.sensors, f.scene);
  // As mbm render --sensed draws them (engine/pictures).
  const auto model = loadRobot("panda", f.resolver);
  const auto look = makeSensedLook(model, sensedPlanningScene(f.scene, s));
  const auto cloud_look = makeSensedLook(model, PlanningScene{}, s.points);
  ASSERT_TRUE(look->cells && cloud_look->points);
  auto listOf = [](const RenderMeshPtr& mesh) {
    DrawList list;
    DrawItem item;
    item.mesh = mesh;
    item.mesh_colours = true;
    list.items.push_back(item);
    return list;
  };
  const DrawList cells = listOf(look->cells);
  const DrawList cloud = listOf(cloud_look->points);
  Camera cam;
  cam.eye = Vec3(-0.6, -1.2, 1.3);
  cam.target = Vec3(0.6, 0.0, 0.15);
  std::filesystem::create_directories(test::picturePath("sensing"));
  const Image a = renderer().render(cells, cam, {960, 540, 4});
  const Image b = renderer().render(cloud, cam, {960, 540, 4});
  test::keepPicture(a, "sensing/box_octomap.png");
  test::keepPicture(b, "sensing/box_cloud.png");
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4)
    colours.insert(a.pixels[i] | (a.pixels[i + 1] << 8) | (a.pixels[i + 2] << 16));
  EXPECT_GT(colours.size(), 200u);
  EXPECT_GT(look->cell_count, 100u);
  EXPECT_LE(look->cell_count, s.occupied);  // pruned leaves drawn as one cell
}

// Arm states of the built-in Panda (world checks only) that the geometric box scene and the
// sensed one are asked about.
struct SensedBoxChecks {
  SensedBoxChecks() {
    const SensedScene sensed = senseScene(renderer(), f.sensors, f.scene);
    resolution = sensed.tree->getResolution();
    CollisionOptions world_only;
    world_only.check_self = false;
    geometric = std::make_unique<CollisionContext>(CollisionWorld::create(model, f.scene, world_only));
    sensed_ctx = std::make_unique<CollisionContext>(
        CollisionWorld::create(model, sensedPlanningScene(f.scene, sensed), world_only));
  }
  BoxFixture f;
  RobotModelPtr model = loadRobot("panda", f.resolver);
  double resolution = 0;
  std::unique_ptr<CollisionContext> geometric, sensed_ctx;
};

TEST(Sensing, DeepPenetrationsOfTheBoxCollideWithTheSensedBox) {
  // A state that goes into a geometric object by more than a voxel crosses its surface where
  // the cameras saw it: the sensed scene must say it collides.
  SensedBoxChecks c;
  const GroupModel& arm = c.model->group("panda_arm");
  KinematicState s(c.model);
  std::mt19937_64 rng(11);
  std::size_t deep = 0, missed = 0, geometric_free = 0, sensed_only = 0;
  std::vector<double> q(arm.active_joints.size());
  for (int i = 0; i < 4000; ++i) {
    for (std::size_t d = 0; d < q.size(); ++d) {
      const JointModel& j = c.model->joint(arm.active_joints[d]);
      q[d] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    s.setGroupPositions(arm, q.data());
    forwardKinematics(*c.model, s);
    std::vector<Contact> contacts;
    c.geometric->contacts(s, contacts);
    double depth = 0;
    for (const Contact& ct : contacts) depth = std::max(depth, ct.depth);
    const bool sensed_hit = c.sensed_ctx->inCollision(s);
    if (contacts.empty()) {
      ++geometric_free;
      sensed_only += sensed_hit ? 1 : 0;
    }
    if (depth > c.resolution) {
      ++deep;
      missed += sensed_hit ? 0 : 1;
    }
  }
  std::printf("%zu states deeper than a voxel (%zu not seen by the sensed scene); %zu geometric-free states, "
              "%zu of them touching the sensed scene\n",
              deep, missed, geometric_free, sensed_only);
  EXPECT_GT(deep, 200u);
  EXPECT_EQ(missed, 0u);
  // The sensed scene over-approximates by at most about a voxel: most free states stay free.
  EXPECT_LT(sensed_only, geometric_free / 4);
}

TEST(Sensing, SameSceneSameTree) {
  BoxFixture f;
  const SensedScene a = senseScene(renderer(), f.sensors, f.scene);
  const SensedScene b = senseScene(renderer(), f.sensors, f.scene);
  std::ostringstream sa, sb;
  a.tree->writeBinaryConst(sa);
  b.tree->writeBinaryConst(sb);
  EXPECT_EQ(sa.str(), sb.str());
  EXPECT_EQ(a.points.size(), b.points.size());
}

TEST(Sensing, BadSensorsFilesNameTheFileAndField) {
  BoxFixture f;
  const fs::path dir = fs::temp_directory_path() / ("mbm_sensing_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const std::string camera = (test::sourceDir() / "configs/sensors/camera.yaml").string();
  EXPECT_INPUT_ERROR(loadSensorsConfig(write("r.yaml", "camera_config: " + camera +
                                                           "\nlook_objects: [{name: can}]\ncam_points: [[0, 0, 1]]\nresolution: 0\n"),
                                       f.resolver),
                     "r.yaml", "resolution", "0.001 to 10 m", "MBM_MIN_OCTOMAP_RESOLUTION");
  write("cam.yaml", "focal_length_x: 500\nwidth: 64\nheight: 48\nz_near: 0.01\nz_far: 5\n");
  EXPECT_INPUT_ERROR(loadSensorsConfig(write("c.yaml", "camera_config: cam.yaml\nlook_objects: [{name: can}]\n"
                                                       "cam_points: [[0, 0, 1]]\nresolution: 0.02\n"),
                                       f.resolver),
                     "cam.yaml", "focal_length_y");
  const SensorsConfig unknown = loadSensorsConfig(
      write("u.yaml", "camera_config: " + camera + "\nlook_objects: [{name: teapot}]\ncam_points: [[0, 0, 1]]\nresolution: 0.02\n"),
      f.resolver);
  EXPECT_INPUT_ERROR(sensorCameras(unknown, f.scene), "u.yaml", "look_objects", "teapot", "can");
  const Vec3 can = objectPose(*f.scene.findObject("can")).translation();
  std::ostringstream at;
  at << "camera_config: " << camera << "\nlook_objects: [{name: can}]\ncam_points: [[" << can.x() << ", " << can.y() << ", "
     << can.z() << "]]\nresolution: 0.02\n";
  EXPECT_INPUT_ERROR(sensorCameras(loadSensorsConfig(write("a.yaml", at.str()), f.resolver), f.scene), "a.yaml",
                     "cam_points");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mbm
