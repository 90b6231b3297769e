// mbm export: a dataset as arrays (docs/EXPORT.md), written as NPZ (libzip) or HDF5 (libhdf5).
#include <mbm/export.h>

#include <mbm/error.h>
#include <mbm/index_set.h>
#include <mbm/octomap_msg.h>
#include <mbm/paths.h>
#include <mbm/planning.h>
#include <mbm/problem_check.h>
#include <mbm/problem_config.h>
#include <mbm/request.h>
#include <mbm/scene.h>
#include <mbm/scene_sampler.h>

#include <hdf5.h>
#include <octomap/OcTree.h>
#include <zip.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

namespace fs = std::filesystem;

namespace mbm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class T>
ExportArray numeric(const std::string& name, const std::string& dtype, std::vector<std::size_t> shape,
                    const std::vector<T>& values) {
  ExportArray a{name, dtype, std::move(shape), {}};
  a.bytes.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  return a;
}

// Strings as NumPy's '<U' (UTF-32; ASCII and the BMP as mbm's names are).
ExportArray strings(const std::string& name, std::vector<std::size_t> shape, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size());
  ExportArray a{name, "<U" + std::to_string(width), std::move(shape), {}};
  a.bytes.assign(values.size() * width * 4, 0);
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t c = 0; c < values[i].size(); ++c) a.bytes[(i * width + c) * 4] = static_cast<std::uint8_t>(values[i][c]);
  return a;
}

// A path resampled to n states evenly spaced along its joint-space length (linear between its
// states).
std::vector<VecX> resample(const std::vector<VecX>& path, int n) {
  std::vector<double> at(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) at[i] = at[i - 1] + (path[i] - path[i - 1]).norm();
  std::vector<VecX> out;
  const double total = at.back();
  std::size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double s = total * k / (n - 1);
    while (seg + 2 < path.size() && at[seg + 1] < s) ++seg;
    if (path.size() == 1 || total == 0.0) {
      out.push_back(path.front());
      continue;
    }
    const double len = at[seg + 1] - at[seg];
    const double t = len > 0 ? std::clamp((s - at[seg]) / len, 0.0, 1.0) : 0.0;
    out.push_back(path[seg] + t * (path[seg + 1] - path[seg]));
  }
  out.back() = path.back();
  return out;
}

struct Obstacle {
  std::int8_t type = -1;
  Vec3 dims = Vec3::Zero();
  Pose pose = Pose::Identity();
  std::string object;
};

std::vector<Obstacle> obstaclesOf(const PlanningScene& scene) {
  std::vector<Obstacle> out;
  for (const CollisionObject& o : scene.objects) {
    const Pose base = objectPose(o);
    for (std::size_t s = 0; s < o.shapes.size(); ++s) {
      const Shape& shape = o.shapes[s];
      Obstacle ob;
      ob.object = o.id;
      ob.pose = base * (s < o.shape_poses.size() ? o.shape_poses[s] : Pose::Identity());
      const auto& d = shape.dimensions;
      switch (shape.type) {
        case Shape::Type::Box:
          ob.type = 0;
          ob.dims = Vec3(d.size() > 0 ? d[0] : 0, d.size() > 1 ? d[1] : 0, d.size() > 2 ? d[2] : 0);
          break;
        case Shape::Type::Sphere:
          ob.type = 1;
          ob.dims = Vec3(d.empty() ? 0 : d[0], 0, 0);
          break;
        case Shape::Type::Cylinder:
        case Shape::Type::Cone:
          ob.type = shape.type == Shape::Type::Cylinder ? 2 : 3;
          ob.dims = Vec3(d.size() > 0 ? d[0] : 0, d.size() > 1 ? d[1] : 0, 0);
          break;
        case Shape::Type::Mesh: {  // its bounding box, posed at the box's centre
          ob.type = 4;
          const auto [lo, hi] = meshBounds(*shape.mesh);
          ob.dims = hi - lo;
          ob.pose = ob.pose * Pose(Eigen::Translation3d((lo + hi) / 2));
          break;
        }
        case Shape::Type::Plane:
          ob.type = 5;
          ob.dims = Vec3(shape.plane[0], shape.plane[1], shape.plane[2]);
          ob.pose = Pose(Eigen::Translation3d(0, 0, -shape.plane[3]));
          break;
      }
      out.push_back(ob);
    }
  }
  return out;
}

// Per problem a list of float vectors of C components, as NAME (n x most x C, NaN-padded) and
// NAME_count (n).
template <int C>
void padded(std::vector<ExportArray>& out, const std::string& name,
            const std::vector<std::vector<Eigen::Matrix<float, C, 1>>>& lists) {
  const std::size_t n = lists.size();
  std::size_t most = 1;
  for (const auto& l : lists) most = std::max(most, l.size());
  std::vector<float> values(n * most * C, std::numeric_limits<float>::quiet_NaN());
  std::vector<std::int32_t> count(n);
  for (std::size_t i = 0; i < n; ++i) {
    count[i] = static_cast<std::int32_t>(lists[i].size());
    for (std::size_t k = 0; k < lists[i].size(); ++k)
      for (int c = 0; c < C; ++c) values[(i * most + k) * C + static_cast<std::size_t>(c)] = lists[i][k][c];
  }
  out.push_back(numeric(name, "<f4", {n, most, static_cast<std::size_t>(C)}, values));
  out.push_back(numeric(name + "_count", "<i4", {n}, count));
}

}  // namespace

std::vector<ExportArray> datasetArrays(const RobotModelPtr& model, const fs::path& dir, const ExportOptions& options,
                                       const ResourceResolver& resolver) {
  if (options.waypoints < 2 || options.waypoints > 100000)
    throw InputError("--waypoints", "", "expected 2 to 100000 states per path");
  const std::vector<ProblemFiles> files = listProblems(dir);
  if (files.empty()) throw InputError(dir.string(), "", "no problems (sceneNNNN.yaml + requestNNNN.yaml)");
  const auto manifest = loadDatasetManifest(dir, resolver);
  const std::size_t n = files.size();
  const int w = options.waypoints;

  std::vector<std::int32_t> index(n);
  std::vector<std::vector<Obstacle>> obstacles(n);
  std::vector<VecX> starts(n), goals(n);
  std::vector<std::optional<std::vector<VecX>>> paths(n);
  std::vector<std::vector<Eigen::Vector3f>> clouds(n);
  std::vector<std::vector<Eigen::Vector4f>> voxels(n);
  std::vector<double> resolution(n, kNaN);
  std::vector<std::string> joints;
  bool any_cloud = false, any_voxels = false;
  for (std::size_t i = 0; i < n; ++i) {
    const ProblemFiles& f = files[i];
    index[i] = static_cast<std::int32_t>(std::stoi(f.name));
    const PlanningScene scene = loadPlanningScene(f.scene, resolver);
    const MotionPlanRequest request = loadMotionPlanRequest(f.request, resolver);
    const PlanningProblemPtr problem = PlanningProblem::create(model, scene, request, {}, f.request.string());
    if (!problem->hasGoalState())
      throw InputError(f.request.string(), "goal_constraints", "a pose goal IK found no collision-free state for");
    if (joints.empty()) joints = groupJointNames(*model, problem->group());
    else if (joints != groupJointNames(*model, problem->group()))
      throw InputError(f.request.string(), "group_name", "another planning group than the dataset's first problem");
    starts[i] = problem->start();
    goals[i] = problem->goal();
    obstacles[i] = obstaclesOf(scene);
    const fs::path path_file = dir / ("path" + f.name + ".yaml");
    if (fs::exists(path_file)) {
      auto [names, states] = loadTrajectory(path_file);
      if (names != joints) throw InputError(path_file.string(), "joint_names", "expected the group's joints, in order");
      if (!states.empty()) paths[i] = resample(states, w);
    }
    const fs::path pcd = dir / ("scene_pcd" + f.name + ".pcd");
    if (fs::exists(pcd)) {
      clouds[i] = readPcd(pcd);
      any_cloud = true;
    }
    const fs::path sensed = dir / ("scene_sensed" + f.name + ".yaml");
    if (fs::exists(sensed)) {
      const PlanningScene s = loadPlanningScene(sensed, resolver);
      any_voxels = true;
      if (s.octomap && s.octomap->tree) {
        const octomap::OcTree& tree = *s.octomap->tree;
        resolution[i] = tree.getResolution();
        const Pose& origin = s.octomap->origin;
        for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
          if (tree.isNodeOccupied(*it)) {
            const Vec3 c = origin * Vec3(it.getX(), it.getY(), it.getZ());
            voxels[i].emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()),
                                   static_cast<float>(it.getSize()));
          }
      }
    }
  }
  const std::size_t dof = joints.size();
  std::size_t m = 1;
  for (const auto& o : obstacles) m = std::max(m, o.size());

  std::vector<ExportArray> out;
  out.push_back(strings("joint_names", {dof}, joints));
  out.push_back(numeric("problem_index", "<i4", {n}, index));
  std::vector<double> start(n * dof), goal(n * dof), path(n * static_cast<std::size_t>(w) * dof, kNaN);
  std::vector<std::uint8_t> has_path(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < dof; ++j) {
      start[i * dof + j] = starts[i][static_cast<Eigen::Index>(j)];
      goal[i * dof + j] = goals[i][static_cast<Eigen::Index>(j)];
    }
    if (!paths[i]) continue;
    has_path[i] = 1;
    for (int k = 0; k < w; ++k)
      for (std::size_t j = 0; j < dof; ++j)
        path[(i * static_cast<std::size_t>(w) + static_cast<std::size_t>(k)) * dof + j] =
            (*paths[i])[static_cast<std::size_t>(k)][static_cast<Eigen::Index>(j)];
  }
  out.push_back(numeric("start", "<f8", {n, dof}, start));
  out.push_back(numeric("goal", "<f8", {n, dof}, goal));
  out.push_back(numeric("path", "<f8", {n, static_cast<std::size_t>(w), dof}, path));
  out.push_back(numeric("has_path", "|b1", {n}, has_path));

  std::vector<std::int32_t> count(n);
  std::vector<std::int8_t> type(n * m, -1);
  std::vector<double> dims(n * m * 3, 0.0), pose(n * m * 7, 0.0);
  std::vector<std::string> object(n * m);
  for (std::size_t i = 0; i < n; ++i) {
    count[i] = static_cast<std::int32_t>(obstacles[i].size());
    for (std::size_t k = 0; k < obstacles[i].size(); ++k) {
      const Obstacle& o = obstacles[i][k];
      const std::size_t at = i * m + k;
      type[at] = o.type;
      object[at] = o.object;
      for (int c = 0; c < 3; ++c) dims[at * 3 + static_cast<std::size_t>(c)] = o.dims[c];
      const Eigen::Quaterniond q(o.pose.rotation());
      const double p[7] = {o.pose.translation().x(), o.pose.translation().y(), o.pose.translation().z(), q.x(), q.y(), q.z(), q.w()};
      std::copy(p, p + 7, pose.begin() + static_cast<std::ptrdiff_t>(at * 7));
    }
  }
  out.push_back(numeric("obstacle_count", "<i4", {n}, count));
  out.push_back(numeric("obstacle_type", "|i1", {n, m}, type));
  out.push_back(numeric("obstacle_dimensions", "<f8", {n, m, 3}, dims));
  out.push_back(numeric("obstacle_pose", "<f8", {n, m, 7}, pose));
  out.push_back(strings("obstacle_object", {n, m}, object));

  // Splits: each problem's split as an index into split_names (-1: none).
  std::vector<std::string> split_names;
  std::vector<std::int8_t> split(n, -1);
  if (manifest && !manifest->split.empty()) {
    const auto ranges = splitRanges(manifest->split, manifest->samples);
    for (std::size_t s = 0; s < manifest->split.size(); ++s) {
      split_names.push_back(manifest->split[s].first);
      for (std::size_t i = 0; i < n; ++i)
        if (std::binary_search(ranges[s].begin(), ranges[s].end(), index[i])) split[i] = static_cast<std::int8_t>(s);
    }
  }
  out.push_back(strings("split_names", {split_names.size()}, split_names));
  out.push_back(numeric("split", "|i1", {n}, split));

  if (any_cloud) padded(out, "cloud", clouds);
  if (any_voxels) {
    padded(out, "occupied", voxels);
    out.push_back(numeric("occupied_resolution", "<f8", {n}, resolution));
  }
  return out;
}

namespace {

// NumPy's .npy format 1.0: magic, a header dict padded to 64 bytes, the data.
std::string npy(const ExportArray& a) {
  std::string shape;  // Python's tuple: "()", "(3,)", "(3, 4)"
  for (std::size_t d : a.shape) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
  shape = "(" + shape + (a.shape.size() == 1 ? ",)" : ")");
  std::string header = "{'descr': '" + a.dtype + "', 'fortran_order': False, 'shape': " + shape + ", }";
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>((header.size() >> 8) & 0xff);
  out += header;
  out.append(reinterpret_cast<const char*>(a.bytes.data()), a.bytes.size());
  return out;
}

void writeNpz(const std::vector<ExportArray>& arrays, const fs::path& file) {
  int error = 0;
  zip_t* z = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (!z) throw InputError(file.string(), "", "cannot create the NPZ file (libzip error " + std::to_string(error) + ")");
  std::vector<std::string> contents;
  contents.reserve(arrays.size());
  for (const ExportArray& a : arrays) {
    contents.push_back(npy(a));
    zip_source_t* src = zip_source_buffer(z, contents.back().data(), contents.back().size(), 0);
    const zip_int64_t at = src ? zip_file_add(z, (a.name + ".npy").c_str(), src, ZIP_FL_OVERWRITE) : -1;
    // Stored, as numpy.savez writes them: no time spent deflating floating-point data.
    if (at < 0 || zip_set_file_compression(z, static_cast<zip_uint64_t>(at), ZIP_CM_STORE, 0) != 0) {
      if (src && at < 0) zip_source_free(src);
      const std::string why = zip_strerror(z);
      zip_discard(z);
      throw InputError(file.string(), a.name, "cannot add the array: " + why);
    }
  }
  if (zip_close(z) != 0) {
    const std::string why = zip_strerror(z);
    zip_discard(z);
    throw InputError(file.string(), "", "cannot write the NPZ file: " + why);
  }
}

void writeHdf5(const std::vector<ExportArray>& arrays, const fs::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors as exceptions below, not printed
  const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw InputError(file.string(), "", "cannot create the HDF5 file");
  auto fail = [&](const std::string& name) {
    H5Fclose(f);
    throw InputError(file.string(), name, "cannot write the dataset");
  };
  for (const ExportArray& a : arrays) {
    std::vector<hsize_t> dims(a.shape.begin(), a.shape.end());
    const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t type = -1;
    bool own_type = false;
    std::vector<char> ascii;  // '<U' strings written as fixed-length ASCII
    const void* data = a.bytes.data();
    if (a.dtype == "<f8") type = H5T_IEEE_F64LE;
    else if (a.dtype == "<f4") type = H5T_IEEE_F32LE;
    else if (a.dtype == "<i4") type = H5T_STD_I32LE;
    else if (a.dtype == "|i1") type = H5T_STD_I8LE;
    else if (a.dtype == "|b1") type = H5T_STD_U8LE;
    else if (a.dtype.rfind("<U", 0) == 0) {
      const std::size_t width = std::stoul(a.dtype.substr(2));
      type = H5Tcopy(H5T_C_S1);
      own_type = true;
      H5Tset_size(type, width);
      H5Tset_strpad(type, H5T_STR_NULLPAD);
      ascii.resize(a.bytes.size() / 4);
      for (std::size_t i = 0; i < ascii.size(); ++i) ascii[i] = static_cast<char>(a.bytes[i * 4]);
      data = ascii.data();
    }
    const hid_t set = H5Dcreate2(f, a.name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const bool ok = set >= 0 && (a.bytes.empty() || H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0);
    if (set >= 0) H5Dclose(set);
    if (own_type) H5Tclose(type);
    H5Sclose(space);
    if (!ok) fail(a.name);
  }
  if (H5Fclose(f) < 0) throw InputError(file.string(), "", "cannot write the HDF5 file");
}

}  // namespace

void writeArrays(const std::vector<ExportArray>& arrays, const std::string& format, const fs::path& file) {
  if (format != "npz" && format != "hdf5")
    throw InputError("--format", "", "'" + format + "': expected npz or hdf5");
  const fs::path tmp = file.string() + ".tmp";
  std::error_code ec;
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
  fs::remove(tmp, ec);
  try {
    if (format == "npz") writeNpz(arrays, tmp);
    else writeHdf5(arrays, tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(file.string(), "", "cannot write: " + ec.message());
  }
}

ExportSummary exportDataset(const RobotModelPtr& model, const fs::path& dir, const fs::path& file,
                            const ExportOptions& options, const ResourceResolver& resolver) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.format != "npz" && options.format != "hdf5")
    throw InputError("--format", "", "'" + options.format + "': expected npz or hdf5");
  const std::vector<ExportArray> arrays = datasetArrays(model, dir, options, resolver);
  writeArrays(arrays, options.format, file);
  ExportSummary s;
  for (const ExportArray& a : arrays) {
    if (a.name == "problem_index") s.problems = a.shape[0];
    s.bytes += a.bytes.size();
  }
  s.arrays = arrays.size();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace mbm
