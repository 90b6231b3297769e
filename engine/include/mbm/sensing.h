// Sensed scenes, as the original MotionBenchMaker's "Octomap Generator" makes them: simulated
// depth cameras look at the scene's objects from the sensors file's camera points; their
// depth images (engine/render's depth pass) become one world-frame point cloud and an OctoMap.
//
//   SensorsConfig sensors = loadSensorsConfig(config.sensors_file, resolver);
//   SensedScene sensed = senseScene(renderer, sensors, scene);   // scene: world frame, objects
//   sensed.points, sensed.tree (occupied and free cells), sensed.views
#pragma once

#include <mbm/generator.h>
#include <mbm/math.h>
#include <mbm/render.h>
#include <mbm/scene.h>

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace octomap {
class OcTree;
}

namespace mbm {

class ResourceResolver;

/// The original's camera config (configs/sensors/camera.yaml).
struct CameraConfig {
  double focal_length_x = 0, focal_length_y = 0;  // pixels
  int width = 0, height = 0;                      // pixels
  double z_near = 0, z_far = 0;                   // m
};

/// One `look_objects` entry: the cameras look at the object's pose times `position`.
struct LookObject {
  std::string name;
  Vec3 position = Vec3::Zero();  // in the object's frame
};

/// The original's sensors file (configs/scenes/*/sensors*.yaml).
struct SensorsConfig {
  std::filesystem::path file;
  std::filesystem::path camera_file;
  CameraConfig camera;
  std::vector<LookObject> look_objects;
  std::vector<Vec3> cam_points;  // camera positions in the world
  double resolution = 0;         // OctoMap cell size (m)
  /// How the cameras see curved primitives (not in the file): as they are, or as the
  /// original's cameras saw them, MoveIt's coarse triangles (PrimitiveMeshes::MoveIt: a can of
  /// 3 cm radius as a hexagonal prism). --compat original takes the latter.
  PrimitiveMeshes primitives = PrimitiveMeshes::Smooth;
  /// Where in a pixel its depth is placed when the image becomes points (not in the file):
  /// 0.5, its centre (the ray the renderer drew it on); 0, its top-left corner, as the
  /// original's gl_depth_sim (`toPointCloudXYZ`: x = (u − cx) z / fx) does, which moves every
  /// point by half a pixel (0.9 mm at 1 m for its cameras). --compat original takes 0.
  double pixel_offset = 0.5;
};

/// `sensors` with cameras as the original's saw (--compat original): MoveIt's triangles of
/// the primitives and each pixel's depth at its corner (PrimitiveMeshes::MoveIt, pixel_offset 0).
SensorsConfig originalCameras(SensorsConfig sensors);

/// Reads a sensors file and the camera config it names. Throws InputError naming the file and
/// the field (a missing camera field, resolution <= 0, no look objects or cam points).
SensorsConfig loadSensorsConfig(const std::filesystem::path& file, const ResourceResolver& resolver);

/// The cameras of a sensors config in a scene: for every look object and every cam point
/// (that order), a camera at the cam point looking at the object's pose times the offset, up
/// +z (straight up or down: +y). Throws InputError for a look object the scene lacks (naming
/// the objects it has) or a cam point at its look-at point.
std::vector<DepthCamera> sensorCameras(const SensorsConfig& sensors, const PlanningScene& scene);

/// A scene's objects to draw for the depth cameras (the robot is never sensed), curved
/// primitives made into triangles as `primitives` says.
DrawList sensingDrawList(const PlanningScene& scene, PrimitiveMeshes primitives = PrimitiveMeshes::Smooth);

struct SensedScene {
  std::vector<DepthCamera> views;
  std::vector<Eigen::Vector3f> points;  // world frame: the first point of each resolution/4 cell, views in order
  /// The views update the tree one after another with OctoMap's sensor model, as the
  /// original's OctomapGenerator does: the cells a view's rays pass on their way to a surface
  /// are missed once, the cells it sees surfaces in are hit once; a cell is occupied while its
  /// log-odds stays above 0, so a surface cell that later views' rays pass can be carved free.
  std::shared_ptr<octomap::OcTree> tree;
  std::size_t occupied = 0, free = 0;  // the tree's leaves at the finest resolution, before pruning
};

/// Senses a scene (objects in the world frame, e.g. a generated sceneNNNN.yaml with its object
/// frames resolved). Deterministic: the same scene and sensors give the same points and tree.
/// Without `points` the cloud is left empty (faster: the tree alone).
SensedScene senseScene(Renderer& renderer, const SensorsConfig& sensors, const PlanningScene& scene,
                       bool points = true);

/// The sensed version of a problem's scene, as the original's scene_sensedNNNN.yaml: the robot
/// state, frames and allowed collisions of `geometric`, no collision objects, the OctoMap in
/// the world frame (its entry name in the matrix stays MoveIt's `<octomap>`).
PlanningScene sensedPlanningScene(const PlanningScene& geometric, const SensedScene& sensed);

struct SenseDatasetOptions {
  bool pointcloud = false;  // scene_pcdNNNN.pcd beside each sensed scene (the world cloud)
  bool octree = false;      // scene_sensedNNNN.bt (octomap's own file, for octovis)
  bool all = false;         // sense problems that already have a sensed scene again
  std::function<void(int index, const SensedScene&)> on_problem;  // after each problem written
};

/// Writes scene_sensedNNNN.yaml beside each problem NNNN of a dataset folder (sceneNNNN.yaml +
/// requestNNNN.yaml) that lacks one, each file atomically, so an interrupted run continues
/// where it stopped. Returns the number of problems sensed.
int senseDataset(Renderer& renderer, const std::filesystem::path& dir, const SensorsConfig& sensors,
                 const ResourceResolver& resolver, const SenseDatasetOptions& options = {});

/// A SceneSensor for generation (mbm generate --sensed): senses each scene with `sensors`
/// through one offscreen renderer (made on first use) that the calling threads share one at a
/// time for the depth images (the rays and the tree are each caller's own); the sensed scene
/// as sensedPlanningScene makes it; with `pointcloud`, the cloud is written beside it as
/// scene_pcdNNNN.pcd. Throws RenderError on first use without OSMesa. Its `resolution` is the
/// sensors' cell size.
SceneSensor makeSceneSensor(const SensorsConfig& sensors, bool pointcloud);

}  // namespace mbm
