// Simulated depth cameras → point cloud → OctoMap (mbm/sensing.h).
#include <mbm/error.h>
#include <mbm/limits.h>
#include <mbm/octomap_msg.h>
#include <mbm/paths.h>
#include <mbm/scene_sampler.h>
#include <mbm/sensing.h>
#include <mbm/yaml.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <unordered_set>

namespace mbm {

namespace fs = std::filesystem;

SensorsConfig loadSensorsConfig(const fs::path& file, const ResourceResolver& resolver) {
  SensorsConfig s;
  s.file = file;
  const Yaml doc = Yaml::loadFile(file);
  doc.warnUnknownKeys({"camera_config", "look_objects", "cam_points", "resolution"});
  const Yaml cam_uri = doc.required("camera_config", "the camera config file (a path or package:// URI)");
  s.camera_file = resolver.resolve(cam_uri.asString(), file);
  const Yaml cam = Yaml::loadFile(s.camera_file);
  cam.warnUnknownKeys({"focal_length_x", "focal_length_y", "width", "height", "z_near", "z_far"});
  s.camera.focal_length_x = cam.required("focal_length_x", "a focal length in pixels").asDouble();
  s.camera.focal_length_y = cam.required("focal_length_y", "a focal length in pixels").asDouble();
  s.camera.width = cam.required("width", "the image width in pixels").asInt();
  s.camera.height = cam.required("height", "the image height in pixels").asInt();
  s.camera.z_near = cam.required("z_near", "the nearest depth (m)").asDouble();
  s.camera.z_far = cam.required("z_far", "the farthest depth (m)").asDouble();
  const std::string cf = s.camera_file.string();
  if (!(s.camera.focal_length_x > 0) || !(s.camera.focal_length_y > 0))
    throw InputError(cf, "focal_length_x/focal_length_y", "expected focal lengths > 0 (pixels)");
  if (s.camera.width < 1 || s.camera.height < 1 || s.camera.width > kMaxPictureSide || s.camera.height > kMaxPictureSide)
    throw InputError(cf, "width/height", "expected 1 to " + std::to_string(kMaxPictureSide) + " pixels");
  if (!(s.camera.z_near > 0) || !(s.camera.z_far > s.camera.z_near) || !std::isfinite(s.camera.z_far) ||
      !std::isfinite(s.camera.focal_length_x) || !std::isfinite(s.camera.focal_length_y))
    throw InputError(cf, "z_near/z_far", "expected finite numbers with 0 < z_near < z_far (m)");

  const Yaml looks = doc.required("look_objects", "a list of {name, position}");
  if (!looks.isSequence() || looks.size() == 0)
    throw InputError(file.string(), "look_objects", "expected a non-empty list of {name, position}");
  for (std::size_t i = 0; i < looks.size(); ++i) {
    LookObject l;
    l.name = looks[i].required("name", "an object name").asString();
    const Yaml p = looks[i]["position"];
    if (p.defined()) {
      const auto v = p.asDoubles(3);
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(v[k])) p[k].failExpected("a finite number");
      l.position = Vec3(v[0], v[1], v[2]);
    }
    s.look_objects.push_back(std::move(l));
  }
  const Yaml points = doc.required("cam_points", "a list of [x, y, z] camera positions");
  if (!points.isSequence() || points.size() == 0)
    throw InputError(file.string(), "cam_points", "expected a non-empty list of [x, y, z]");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto v = points[i].asDoubles(3);
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(v[k])) points[i][k].failExpected("a finite number");
    s.cam_points.emplace_back(v[0], v[1], v[2]);
  }
  s.resolution = doc.required("resolution", "the OctoMap resolution (m)").asDouble();
  if (!(s.resolution >= limits::kMinOctomapResolution && s.resolution <= limits::kMaxOctomapResolution))
    throw InputError(file.string(), "resolution",
                     "expected a resolution of " + limits::number(limits::kMinOctomapResolution) + " to " +
                         limits::number(limits::kMaxOctomapResolution) + " m (MBM_MIN_OCTOMAP_RESOLUTION), got " +
                         limits::number(s.resolution));
  return s;
}

std::vector<DepthCamera> sensorCameras(const SensorsConfig& sensors, const PlanningScene& scene) {
  std::vector<DepthCamera> out;
  for (const LookObject& look : sensors.look_objects) {
    const CollisionObject* o = scene.findObject(look.name);
    if (!o) {
      std::string known;
      for (const CollisionObject& k : scene.objects) known += (known.empty() ? "" : ", ") + k.id;
      throw InputError(sensors.file.string(), "look_objects", "no object '" + look.name + "' in the scene (it has: " + known + ")");
    }
    const Vec3 target = objectPose(*o) * look.position;
    for (const Vec3& eye : sensors.cam_points) {
      const Vec3 forward = target - eye;
      if (forward.norm() < 1e-9)
        throw InputError(sensors.file.string(), "cam_points",
                         "a camera point is at the point it looks at (" + look.name + ")");
      const Vec3 z = forward.normalized();
      Vec3 up = Vec3::UnitZ();
      if (std::abs(z.dot(up)) > 0.999) up = Vec3::UnitY();
      const Vec3 x = z.cross(up).normalized();  // image right
      const Vec3 y = z.cross(x);                // image down
      DepthCamera c;
      c.pose.linear().col(0) = x;
      c.pose.linear().col(1) = y;
      c.pose.linear().col(2) = z;
      c.pose.translation() = eye;
      c.fx = sensors.camera.focal_length_x;
      c.fy = sensors.camera.focal_length_y;
      c.width = sensors.camera.width;
      c.height = sensors.camera.height;
      c.z_near = sensors.camera.z_near;
      c.z_far = sensors.camera.z_far;
      out.push_back(c);
    }
  }
  return out;
}

SensorsConfig originalCameras(SensorsConfig sensors) {
  sensors.primitives = PrimitiveMeshes::MoveIt;
  sensors.pixel_offset = 0.0;
  return sensors;
}

DrawList sensingDrawList(const PlanningScene& scene, PrimitiveMeshes primitives) {
  DrawList list;
  list.grid = false;
  for (const CollisionObject& o : scene.objects)
    for (std::size_t k = 0; k < o.shapes.size(); ++k) {
      if (o.shapes[k].type == Shape::Type::Plane) continue;  // an infinite plane sees no camera ray end
      DrawItem item;
      item.mesh = meshForShape(o.shapes[k], primitives);
      item.pose = o.pose * o.shape_poses[k];
      list.items.push_back(item);
    }
  return list;
}

namespace {

/// Each view's depth image (the renderer's current context; the only part that needs it).
std::vector<std::vector<float>> renderViews(Renderer& renderer, const std::vector<DepthCamera>& views,
                                            const DrawList& list) {
  std::vector<std::vector<float>> out;
  out.reserve(views.size());
  for (const DepthCamera& cam : views) out.push_back(renderer.renderDepth(list, cam));
  return out;
}

/// The views' depth images into the cloud and the tree.
SensedScene fuseViews(const SensorsConfig& sensors, std::vector<DepthCamera> views,
                      const std::vector<std::vector<float>>& depths, bool points) {
  SensedScene out;
  out.views = std::move(views);
  auto tree = std::make_shared<octomap::OcTree>(sensors.resolution);
  // Each view updates the tree in turn, as OctoMap's sensor model and the original's
  // OctomapGenerator::updateOctoMap do: the cells its rays pass are missed once (log-odds
  // -0.41), except the cells this view sees a surface in, which are hit once (+0.85). A surface
  // cell that later views' rays pass through is thus carved again (three misses undo a hit); a
  // cell stays occupied while its log-odds is above 0 (probability 0.5). A view updates each
  // cell once, so the tree does not depend on the order within a view.
  octomap::KeyRay ray;
  // The cloud is kept at a quarter of the resolution (the first point of each small cell, in
  // view and pixel order): a 640 x 480 view gives 300,000 points, most of them redundant.
  const double cell = sensors.resolution / 4;
  std::unordered_set<std::uint64_t> kept;
  const auto cellKey = [&](const Vec3& p) {
    const auto q = [&](double x) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x / cell)) + (1 << 20)) & 0x1FFFFF; };
    return q(p.x()) | (q(p.y()) << 21) | (q(p.z()) << 42);
  };
  for (std::size_t view = 0; view < out.views.size(); ++view) {
    const DepthCamera& cam = out.views[view];
    const std::vector<float>& depth = depths[view];
    const octomap::point3d origin(static_cast<float>(cam.pose.translation().x()),
                                  static_cast<float>(cam.pose.translation().y()),
                                  static_cast<float>(cam.pose.translation().z()));
    const double cx = cam.width / 2.0 - sensors.pixel_offset, cy = cam.height / 2.0 - sensors.pixel_offset;
    // This view's surface cells; rays are cast once per cell, to its centre (as octomap's
    // discretized insertPointCloud and the original), not once per pixel. Neighbouring pixels
    // mostly fall in the cell of the one before: those are skipped before any hashing.
    octomap::KeySet ends;
    octomap::OcTreeKey last_key;
    bool have_last = false;
    std::uint64_t last_cell = 0;
    bool have_cell = false;
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const float z = depth[static_cast<std::size_t>(v) * cam.width + u];
        if (!(z > 0)) continue;
        const Vec3 local((u - cx) * z / cam.fx, (v - cy) * z / cam.fy, z);
        const Vec3 p = cam.pose * local;
        if (points) {
          const std::uint64_t c = cellKey(p);
          if (!have_cell || c != last_cell) {
            if (kept.insert(c).second) out.points.emplace_back(p.cast<float>());
            last_cell = c;
            have_cell = true;
          }
        }
        octomap::OcTreeKey key;
        if (tree->coordToKeyChecked(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                                     static_cast<float>(p.z())),
                                    key) &&
            (!have_last || key != last_key)) {
          ends.insert(key);
          last_key = key;
          have_last = true;
        }
      }
    octomap::KeySet passed;
    for (const octomap::OcTreeKey& key : ends)
      if (tree->computeRayKeys(origin, tree->keyToCoord(key), ray)) passed.insert(ray.begin(), ray.end());
    for (const octomap::OcTreeKey& key : ends) passed.erase(key);  // this view sees them occupied
    for (const auto& k : passed) tree->updateNode(k, false, true);
    for (const auto& k : ends) tree->updateNode(k, true, true);
  }
  tree->updateInnerOccupancy();
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
    ++(tree->isNodeOccupied(*it) ? out.occupied : out.free);
  tree->prune();
  out.tree = std::move(tree);
  return out;
}

}  // namespace

SensedScene senseScene(Renderer& renderer, const SensorsConfig& sensors, const PlanningScene& scene, bool points) {
  std::vector<DepthCamera> views = sensorCameras(sensors, scene);
  const std::vector<std::vector<float>> depths = renderViews(renderer, views, sensingDrawList(scene, sensors.primitives));
  return fuseViews(sensors, std::move(views), depths, points);
}

PlanningScene sensedPlanningScene(const PlanningScene& geometric, const SensedScene& sensed) {
  PlanningScene out = geometric;
  out.objects.clear();
  out.object_colors.clear();
  OctomapWithPose map;
  map.tree = sensed.tree;
  map.resolution = sensed.tree ? sensed.tree->getResolution() : 0;
  out.octomap = map;
  return out;
}

int senseDataset(Renderer& renderer, const fs::path& dir, const SensorsConfig& sensors, const ResourceResolver& resolver,
                 const SenseDatasetOptions& options) {
  std::vector<int> indices;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() == 14 && n.rfind("scene", 0) == 0 && e.path().extension() == ".yaml" &&
        std::all_of(n.begin() + 5, n.begin() + 9, [](char c) { return c >= '0' && c <= '9'; }) &&
        fs::exists(dir / ("request" + n.substr(5))))
      indices.push_back(std::stoi(n.substr(5, 4)));
  }
  if (ec) throw InputError(dir.string(), "", "cannot read the folder: " + ec.message());
  if (indices.empty()) throw InputError(dir.string(), "", "holds no problems (sceneNNNN.yaml with requestNNNN.yaml)");
  std::sort(indices.begin(), indices.end());
  int done = 0;
  for (int i : indices) {
    const fs::path out = dir / numbered("scene_sensed", i, ".yaml");
    if (!options.all && fs::exists(out)) continue;
    const PlanningScene scene = loadPlanningScene(dir / numbered("scene", i, ".yaml"), resolver);
    const SensedScene sensed = senseScene(renderer, sensors, scene, options.pointcloud || static_cast<bool>(options.on_problem));
    // The cloud and the tree first, the YAML last: a sensed scene that exists is complete.
    if (options.pointcloud) writePcd(sensed.points, dir / numbered("scene_pcd", i, ".pcd"));
    if (options.octree) writeOctomapBt(*sensed.tree, dir / numbered("scene_sensed", i, ".bt"));
    savePlanningScene(sensedPlanningScene(scene, sensed), out);
    ++done;
    if (options.on_problem) options.on_problem(i, sensed);
  }
  return done;
}

SceneSensor makeSceneSensor(const SensorsConfig& sensors, bool pointcloud) {
  struct Shared {
    std::mutex mutex;
    std::unique_ptr<OffscreenContext> context;
    std::unique_ptr<Renderer> renderer;
  };
  auto shared = std::make_shared<Shared>();
  SceneSensor sensor;
  sensor.resolution = sensors.resolution;
  sensor.sense = [shared, sensors, pointcloud](const PlanningScene& geometric) {
    // The renderer one thread at a time; the rays and the tree in the calling thread.
    std::vector<DepthCamera> views = sensorCameras(sensors, geometric);
    std::vector<std::vector<float>> depths;
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      if (!shared->context) {
        shared->context = OffscreenContext::create();
        shared->renderer = std::make_unique<Renderer>(shared->context->procLoader());
      }
      shared->context->makeCurrent();  // this thread's turn
      depths = renderViews(*shared->renderer, views, sensingDrawList(geometric, sensors.primitives));
    }
    SensedScene sensed = fuseViews(sensors, std::move(views), depths, pointcloud);
    SensedVersion out;
    out.scene = sensedPlanningScene(geometric, sensed);
    if (pointcloud) {
      auto points = std::make_shared<const std::vector<Eigen::Vector3f>>(std::move(sensed.points));
      out.write_extra = [points](const fs::path& dir, int index) {
        writePcd(*points, dir / numbered("scene_pcd", index, ".pcd"));
      };
    }
    return out;
  };
  return sensor;
}

}  // namespace mbm
