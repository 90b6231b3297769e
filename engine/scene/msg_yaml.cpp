#include "msg_yaml.h"

#include <mbm/error.h>
#include <mbm/limits.h>
#include <mbm/log.h>
#include <mbm/paths.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace fs = std::filesystem;

namespace mbm::msg {

namespace {

using Xyzw = std::array<double, 4>;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// ---- exact quaternion round trips -------------------------------------------------------
//
// A Pose keeps a rotation matrix, files keep quaternions, and in floating point
// matrix -> quaternion -> matrix does not always give back the same bits. So that
// read -> write -> read is exact, the writer looks, among the quaternions within a few ulps of
// the matrix's own, for one that reads back as exactly that matrix; and the reader moves a
// file's rotation (by at most a few ulps) to a matrix for which the writer finds one.

Quat normalised(const Xyzw& a) { return quatFromXYZW(a[0], a[1], a[2], a[3]); }
Mat3 rotationOf(const Xyzw& a) { return normalised(a).toRotationMatrix(); }

constexpr int kSearchUlps = 3;

// Tries the quaternions within kSearchUlps ulps of `base` per component, nearest shells
// first; returns the first that `ok` accepts.
template <class Ok>
bool searchNear(const Xyzw& base, Ok ok, Xyzw& found) {
  if (ok(base)) {
    found = base;
    return true;
  }
  constexpr int n = 2 * kSearchUlps + 1;
  std::array<std::array<double, n>, 4> near{};  // near[c][k]: base[c] moved by k - kSearchUlps
  for (int c = 0; c < 4; ++c) {
    near[c][kSearchUlps] = base[c];
    for (int k = 1; k <= kSearchUlps; ++k) {
      near[c][kSearchUlps + k] = std::nextafter(near[c][kSearchUlps + k - 1], HUGE_VAL);
      near[c][kSearchUlps - k] = std::nextafter(near[c][kSearchUlps - k + 1], -HUGE_VAL);
    }
  }
  for (int r = 1; r <= kSearchUlps; ++r)
    for (int i = -r; i <= r; ++i)
      for (int j = -r; j <= r; ++j)
        for (int k = -r; k <= r; ++k)
          for (int l = -r; l <= r; ++l) {
            if (std::max({std::abs(i), std::abs(j), std::abs(k), std::abs(l)}) != r) continue;
            const Xyzw c{near[0][i + kSearchUlps], near[1][j + kSearchUlps],
                         near[2][k + kSearchUlps], near[3][l + kSearchUlps]};
            if (ok(c)) {
              found = c;
              return true;
            }
          }
  return false;
}

Mat3 stableRotation(const Xyzw& a) {
  Mat3 R = rotationOf(a);
  for (int i = 0; i < 4; ++i) {
    const Mat3 again = rotationOf(xyzwForRotation(R));
    if (again == R) break;
    R = again;
  }
  return R;
}

Quat stableQuat(const Xyzw& a) {
  Quat q = normalised(a);
  for (int i = 0; i < 4; ++i) {
    const Quat again = normalised(xyzwForQuat(q));
    if (again.coeffs() == q.coeffs()) break;
    q = again;
  }
  return q;
}

// A quaternion of all zeros (an empty message) means no rotation, as MoveIt reads it; it
// warns, and so does mbm, naming the file and field.
Xyzw zeroIsIdentity(const Yaml& node, const Xyzw& a) {
  if (a[0] == 0 && a[1] == 0 && a[2] == 0 && a[3] == 0) {
    warn(joinParts(node.file(), node.field(), "zero quaternion: read as no rotation (0, 0, 0, 1), as MoveIt does"));
    return {0, 0, 0, 1};
  }
  return a;
}

Xyzw readXyzw(const Yaml& node) {
  if (node.isSequence()) {
    if (node.size() != 4) node.asDoubles(4);  // throws "expected 4 numbers, got N"
    return zeroIsIdentity(node, {readFinite(node[0]), readFinite(node[1]), readFinite(node[2]), readFinite(node[3])});
  }
  if (node.isMap()) {
    node.warnUnknownKeys({"x", "y", "z", "w"});
    return zeroIsIdentity(node, {readFinite(node.required("x", "a number")), readFinite(node.required("y", "a number")),
                                 readFinite(node.required("z", "a number")), readFinite(node.required("w", "a number"))});
  }
  node.failExpected("a quaternion [x, y, z, w]");
}

Pose makeTransform(const Vec3& t, const Mat3& R) {
  Pose p = Pose::Identity();
  p.linear() = R;
  p.translation() = t;
  return p;
}

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// ---- shapes -------------------------------------------------------------------------------

Shape readPrimitive(const Yaml& node) {
  if (!node.isMap()) node.failExpected("a map with type and dimensions");
  node.warnUnknownKeys({"type", "dimensions"});
  Shape s;
  const Yaml type = node.required("type", "box, sphere, cylinder or cone");
  const std::string name = lower(type.asString());
  // shape_msgs/SolidPrimitive also allows the numeric constants BOX=1 ... CONE=4.
  if (name == "box" || name == "1") s.type = Shape::Type::Box;
  else if (name == "sphere" || name == "2") s.type = Shape::Type::Sphere;
  else if (name == "cylinder" || name == "3") s.type = Shape::Type::Cylinder;
  else if (name == "cone" || name == "4") s.type = Shape::Type::Cone;
  else type.failExpected("box, sphere, cylinder or cone");

  static const std::vector<std::string> box{"x size", "y size", "z size"}, sphere{"radius"},
      round{"height", "radius"};
  const std::vector<std::string>& what = s.type == Shape::Type::Box      ? box
                                         : s.type == Shape::Type::Sphere ? sphere
                                                                         : round;
  const Yaml dims = node.required("dimensions", "a list of numbers");
  if (!dims.isSequence()) dims.failExpected("a list of numbers");
  if (dims.size() != what.size())
    dims.fail(to_string(s.type) + " needs " + plural(what.size(), "number") + ", got " +
              std::to_string(dims.size()));
  for (std::size_t i = 0; i < what.size(); ++i) {
    const double v = dims[i].asDouble();
    if (!(std::isfinite(v) && v > 0))
      dims[i].fail(to_string(s.type) + " " + what[i] + " must be positive, got " + formatDouble(v));
    if (v > limits::kMaxLength)
      dims[i].fail(to_string(s.type) + " " + what[i] + " of " + formatDouble(v) + " m: expected at most " +
                   formatDouble(limits::kMaxLength) + " m (MBM_MAX_LENGTH)");
    s.dimensions.push_back(v);
  }
  return s;
}

Shape readMesh(const Yaml& node, const ReadContext& ctx) {
  if (!node.isMap()) node.failExpected("a map with resource, or vertices and triangles");
  node.warnUnknownKeys({"resource", "dimensions", "vertices", "triangles"});
  Shape s;
  s.type = Shape::Type::Mesh;
  if (const Yaml res = node["resource"]; res.defined()) {
    const std::string uri = res.asString();
    if (const Yaml dims = node["dimensions"]; dims.defined()) {
      const auto v = dims.asDoubles(3);
      for (int i = 0; i < 3; ++i)
        if (!(std::isfinite(v[i]) && v[i] > 0))
          dims[i].fail("mesh scale must be positive, got " + formatDouble(v[i]));
      s.mesh_scale = Vec3(v[0], v[1], v[2]);
    }
    std::vector<fs::path> tried;
    const fs::path file = ctx.resolver.tryResolve(uri, ctx.file, &tried);
    if (file.empty()) {
      std::string where;
      for (const auto& p : tried) where += (where.empty() ? "" : ", ") + p.string();
      res.fail("mesh file '" + uri + "' not found (tried: " + (where.empty() ? "nothing" : where) +
               ")");
    }
    try {
      s.mesh = loadMeshFile(file, s.mesh_scale);
    } catch (const InputError& e) {
      res.fail(std::string("cannot load the mesh: ") + e.what());
    }
    s.mesh_resource = uri;
    return s;
  }
  const Yaml vertices = node.required("vertices", "a list of [x, y, z] points (or a resource)");
  const Yaml triangles = node.required("triangles", "a list of [a, b, c] vertex indices");
  limits::checkAtMost(triangles.file(), triangles.field(), triangles.size(), limits::kMaxMeshTriangles, "triangles",
                      "MBM_MAX_MESH_TRIANGLES");
  auto mesh = std::make_shared<Mesh>();
  for (std::size_t i = 0; i < vertices.size(); ++i) mesh->vertices.push_back(readVec3(vertices[i]));
  const auto count = mesh->vertices.size();
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    Yaml idx = triangles[i];
    if (idx.isMap()) {  // shape_msgs/MeshTriangle as a message: {vertex_indices: [a, b, c]}
      idx.warnUnknownKeys({"vertex_indices"});
      idx = idx.required("vertex_indices", "3 vertex indices");
    }
    if (!idx.isSequence()) idx.failExpected("a list of 3 vertex indices");
    if (idx.size() != 3) idx.fail("expected 3 vertex indices, got " + std::to_string(idx.size()));
    std::array<std::uint32_t, 3> tri{};
    for (std::size_t k = 0; k < 3; ++k) {
      const int v = idx[k].asInt();
      if (v < 0 || static_cast<std::size_t>(v) >= count)
        idx[k].fail("vertex index " + std::to_string(v) + " out of range (the mesh has " +
                    plural(count, "vertex") + ")");
      tri[k] = static_cast<std::uint32_t>(v);
    }
    mesh->triangles.push_back(tri);
  }
  if (mesh->triangles.empty()) triangles.fail("a mesh needs at least one triangle");
  s.mesh = std::move(mesh);
  return s;
}

Shape readPlane(const Yaml& node) {
  if (!node.isMap()) node.failExpected("a map with coef");
  node.warnUnknownKeys({"coef"});
  const Yaml coef = node.required("coef", "a list of 4 numbers");
  coef.asDoubles(4);  // checks the count
  Shape s;
  s.type = Shape::Type::Plane;
  for (std::size_t i = 0; i < 4; ++i) s.plane[i] = readFinite(coef[i]);
  if (s.plane[0] == 0 && s.plane[1] == 0 && s.plane[2] == 0)
    coef.fail("the plane normal (a, b, c) must not be zero");
  return s;
}

template <class Reader>
void readShapeList(const Yaml& node, const char* key, const char* poses_key, Reader reader,
                   std::vector<Shape>& shapes, std::vector<Pose>& poses) {
  const Yaml list = node[key];
  const Yaml pose_list = node[poses_key];
  const std::size_t n = list.size(), m = pose_list.size();
  if (n != m) {
    const std::string want = plural(n, "pose") + " (one per entry of " + key + ")";
    if (!pose_list.defined()) pose_list.fail("missing (expected " + want + ")");
    pose_list.fail("expected " + want + ", got " + std::to_string(m));
  }
  for (std::size_t i = 0; i < n; ++i) {
    shapes.push_back(reader(list[i]));
    poses.push_back(readPose(pose_list[i]));
  }
}

}  // namespace

// ---- reading ------------------------------------------------------------------------------

double readFinite(const Yaml& node) {
  const double v = node.asDouble();
  if (!std::isfinite(v)) node.failExpected("a finite number");
  return v;
}

Vec3 readVec3(const Yaml& node) {
  if (node.isSequence()) {
    if (node.size() != 3) node.asDoubles(3);  // throws "expected 3 numbers, got N"
    return {readFinite(node[0]), readFinite(node[1]), readFinite(node[2])};
  }
  if (node.isMap()) {
    node.warnUnknownKeys({"x", "y", "z"});
    return {readFinite(node.required("x", "a number")), readFinite(node.required("y", "a number")),
            readFinite(node.required("z", "a number"))};
  }
  node.failExpected("a list of 3 numbers");
}

namespace {
// A position (m) within MBM_MAX_LENGTH of the origin: beyond, Bullet's sums lose all precision.
Vec3 readPosition(const Yaml& node) {
  const Vec3 v = readVec3(node);
  if (v.cwiseAbs().maxCoeff() > limits::kMaxLength)
    node.fail("expected coordinates within " + formatDouble(limits::kMaxLength) + " m (MBM_MAX_LENGTH), got " +
              formatDouble(v.cwiseAbs().maxCoeff()));
  return v;
}
}  // namespace

Quat readQuat(const Yaml& node) { return stableQuat(readXyzw(node)); }

Pose readPose(const Yaml& node) {
  if (!node.isMap()) node.failExpected("a pose {position, orientation}");
  node.warnUnknownKeys({"position", "orientation"});
  const Yaml p = node["position"], o = node["orientation"];
  return makeTransform(p.defined() ? readPosition(p) : Vec3::Zero(),
                       o.defined() ? stableRotation(readXyzw(o)) : Mat3::Identity());
}

Pose readTransform(const Yaml& node) {
  if (!node.isMap()) node.failExpected("a transform {translation, rotation}");
  node.warnUnknownKeys({"translation", "rotation"});
  const Yaml t = node["translation"], r = node["rotation"];
  return makeTransform(t.defined() ? readPosition(t) : Vec3::Zero(),
                       r.defined() ? stableRotation(readXyzw(r)) : Mat3::Identity());
}

std::string readFrameId(const Yaml& parent) {
  const Yaml header = parent["header"];
  if (!header.defined()) return "";
  if (!header.isMap()) header.failExpected("a map {frame_id}");
  header.warnUnknownKeys({"frame_id", "seq", "stamp"});
  return header["frame_id"].asString("");
}

void readShapes(const Yaml& node, const ReadContext& ctx, bool planes, std::vector<Shape>& shapes,
                std::vector<Pose>& poses) {
  readShapeList(node, "primitives", "primitive_poses", readPrimitive, shapes, poses);
  readShapeList(
      node, "meshes", "mesh_poses", [&](const Yaml& n) { return readMesh(n, ctx); }, shapes, poses);
  if (planes) readShapeList(node, "planes", "plane_poses", readPlane, shapes, poses);
}

CollisionObject readCollisionObject(const Yaml& node, const ReadContext& ctx) {
  if (!node.isMap()) node.failExpected("a collision object (a map with id and shapes)");
  node.warnUnknownKeys({"header", "id", "pose", "type", "primitives", "primitive_poses", "meshes",
                        "mesh_poses", "planes", "plane_poses", "operation"});
  CollisionObject o;
  const Yaml id = node.required("id", "a string");
  o.id = id.asString();
  if (o.id.empty()) id.fail("must not be empty");
  o.frame_id = readFrameId(node);
  if (const Yaml pose = node["pose"]; pose.defined()) o.pose = readPose(pose);
  // `type` (object recognition key and db) and `operation` (add, append, ...) do not change
  // what the scene holds: read for their types, otherwise ignored.
  if (const Yaml type = node["type"]; type.defined() && !type.isMap()) type.failExpected("a map");
  if (const Yaml op = node["operation"]; op.defined()) op.asString();
  readShapes(node, ctx, true, o.shapes, o.shape_poses);
  return o;
}

RobotStateMsg readRobotState(const Yaml& node, const ReadContext& ctx) {
  RobotStateMsg s;
  if (!node.defined()) return s;
  if (!node.isMap()) node.failExpected("a robot state (a map)");
  node.warnUnknownKeys({"joint_state", "multi_dof_joint_state", "attached_collision_objects",
                        "is_diff"});

  if (const Yaml js = node["joint_state"]; js.defined()) {
    if (!js.isMap()) js.failExpected("a map with name and position");
    js.warnUnknownKeys({"header", "name", "position", "velocity", "effort"});
    readFrameId(js);
    if (js["name"].defined()) s.joint_names = js["name"].asStrings();
    const Yaml pos = js["position"];
    for (std::size_t i = 0; i < pos.size(); ++i) s.joint_positions.push_back(readFinite(pos[i]));
    if (s.joint_positions.size() != s.joint_names.size())
      pos.fail("expected " + plural(s.joint_names.size(), "number") +
               " (one per joint_state.name), got " + std::to_string(s.joint_positions.size()));
    for (const char* ignored : {"velocity", "effort"})
      if (js[ignored].defined()) js[ignored].asDoubles();
  }

  if (const Yaml md = node["multi_dof_joint_state"]; md.defined()) {
    if (!md.isMap()) md.failExpected("a map with joint_names and transforms");
    md.warnUnknownKeys({"header", "joint_names", "transforms", "twist", "wrench"});
    readFrameId(md);
    if (md["joint_names"].defined()) s.multi_dof_names = md["joint_names"].asStrings();
    const Yaml tfs = md["transforms"];
    for (std::size_t i = 0; i < tfs.size(); ++i) s.multi_dof_transforms.push_back(readTransform(tfs[i]));
    if (s.multi_dof_transforms.size() != s.multi_dof_names.size())
      tfs.fail("expected " + plural(s.multi_dof_names.size(), "transform") +
               " (one per joint_names), got " + std::to_string(s.multi_dof_transforms.size()));
    md["twist"].size();  // velocities are not part of a state to check; only the type matters
    md["wrench"].size();
  }

  const Yaml attached = node["attached_collision_objects"];
  for (std::size_t i = 0; i < attached.size(); ++i) {
    const Yaml a = attached[i];
    if (!a.isMap()) a.failExpected("an attached collision object (a map)");
    a.warnUnknownKeys({"link_name", "object", "touch_links", "detach_posture", "weight"});
    AttachedObject obj;
    obj.link_name = a["link_name"].asString("");
    obj.object = readCollisionObject(a.required("object", "a collision object"), ctx);
    if (a["touch_links"].defined()) obj.touch_links = a["touch_links"].asStrings();
    if (a["weight"].defined()) obj.weight = readFinite(a["weight"]);
    s.attached.push_back(std::move(obj));
  }
  s.is_diff = node["is_diff"].asBool(false);
  return s;
}

// ---- writing ------------------------------------------------------------------------------

std::string formatDouble(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact representation
  MBM_ASSERT(res.ec == std::errc());
  return std::string(buf, res.ptr);
}

std::array<double, 4> xyzwForRotation(const Mat3& R) {
  Quat q(R);
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // same rotation (bit for bit); w >= 0 reads better
  const Xyzw base = toXYZW(q);
  Xyzw found;
  if (searchNear(base, [&](const Xyzw& c) { return rotationOf(c) == R; }, found)) return found;
  return base;
}

std::array<double, 4> xyzwForQuat(const Quat& q) {
  const Xyzw base = toXYZW(q);
  Xyzw found;
  if (searchNear(base, [&](const Xyzw& c) { return normalised(c).coeffs() == q.coeffs(); }, found))
    return found;
  return base;
}

void emitString(YAML::Emitter& out, const std::string& s) {
  static const char* special[] = {"~", "null", "true", "false", "yes", "no", "on", "off", "y", "n"};
  const std::string l = lower(s);
  bool quote = s.empty() ||
               std::any_of(std::begin(special), std::end(special), [&](const char* w) { return l == w; });
  if (!quote) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    quote = end == s.c_str() + s.size();
  }
  if (quote) out << YAML::DoubleQuoted;
  out << s;
}

void emitDouble(YAML::Emitter& out, double v) { out << formatDouble(v); }

void emitDoubles(YAML::Emitter& out, const std::vector<double>& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double x : v) emitDouble(out, x);
  out << YAML::EndSeq;
}

void emitStrings(YAML::Emitter& out, const std::vector<std::string>& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const auto& s : v) emitString(out, s);
  out << YAML::EndSeq;
}

void emitVec3(YAML::Emitter& out, const Vec3& v) { emitDoubles(out, {v.x(), v.y(), v.z()}); }

void emitQuat(YAML::Emitter& out, const Quat& q) {
  const auto a = xyzwForQuat(q);
  emitDoubles(out, {a.begin(), a.end()});
}

namespace {
void emitRotation(YAML::Emitter& out, const Mat3& R) {
  const auto a = xyzwForRotation(R);
  emitDoubles(out, {a.begin(), a.end()});
}
}  // namespace

void emitPose(YAML::Emitter& out, const Pose& pose) {
  out << YAML::BeginMap;
  out << YAML::Key << "position" << YAML::Value;
  emitVec3(out, pose.translation());
  out << YAML::Key << "orientation" << YAML::Value;
  emitRotation(out, pose.linear());
  out << YAML::EndMap;
}

void emitTransform(YAML::Emitter& out, const Pose& pose) {
  out << YAML::BeginMap;
  out << YAML::Key << "translation" << YAML::Value;
  emitVec3(out, pose.translation());
  out << YAML::Key << "rotation" << YAML::Value;
  emitRotation(out, pose.linear());
  out << YAML::EndMap;
}

void emitHeader(YAML::Emitter& out, const std::string& frame_id) {
  if (frame_id.empty()) return;
  out << YAML::Key << "header" << YAML::Value << YAML::BeginMap << YAML::Key << "frame_id"
      << YAML::Value;
  emitString(out, frame_id);
  out << YAML::EndMap;
}

void emitShapes(YAML::Emitter& out, const std::vector<Shape>& shapes,
                const std::vector<Pose>& poses) {
  MBM_ASSERT(shapes.size() == poses.size());
  auto group = [&](const char* key, const char* poses_key, auto pick, auto emit) {
    bool any = false;
    for (const auto& s : shapes) any = any || pick(s);
    if (!any) return;
    out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const auto& s : shapes)
      if (pick(s)) emit(s);
    out << YAML::EndSeq;
    out << YAML::Key << poses_key << YAML::Value << YAML::BeginSeq;
    for (std::size_t i = 0; i < shapes.size(); ++i)
      if (pick(shapes[i])) emitPose(out, poses[i]);
    out << YAML::EndSeq;
  };
  const auto isPrimitive = [](const Shape& s) {
    return s.type != Shape::Type::Mesh && s.type != Shape::Type::Plane;
  };
  const auto isMesh = [](const Shape& s) { return s.type == Shape::Type::Mesh; };
  const auto isPlane = [](const Shape& s) { return s.type == Shape::Type::Plane; };

  group("primitives", "primitive_poses", isPrimitive, [&](const Shape& s) {
    out << YAML::BeginMap << YAML::Key << "type" << YAML::Value << to_string(s.type);
    out << YAML::Key << "dimensions" << YAML::Value;
    emitDoubles(out, s.dimensions);
    out << YAML::EndMap;
  });
  group("meshes", "mesh_poses", isMesh, [&](const Shape& s) {
    out << YAML::BeginMap;
    if (!s.mesh_resource.empty()) {
      out << YAML::Key << "resource" << YAML::Value;
      emitString(out, s.mesh_resource);
      out << YAML::Key << "dimensions" << YAML::Value;  // the scale
      emitVec3(out, s.mesh_scale);
    } else {
      MBM_ASSERT(s.mesh != nullptr);
      out << YAML::Key << "triangles" << YAML::Value << YAML::BeginSeq;
      for (const auto& t : s.mesh->triangles)
        out << YAML::Flow << YAML::BeginSeq << t[0] << t[1] << t[2] << YAML::EndSeq;
      out << YAML::EndSeq;
      out << YAML::Key << "vertices" << YAML::Value << YAML::BeginSeq;
      for (const auto& v : s.mesh->vertices) emitVec3(out, v);
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  });
  group("planes", "plane_poses", isPlane, [&](const Shape& s) {
    out << YAML::BeginMap << YAML::Key << "coef" << YAML::Value;
    emitDoubles(out, {s.plane.begin(), s.plane.end()});
    out << YAML::EndMap;
  });
}

void emitCollisionObject(YAML::Emitter& out, const CollisionObject& object) {
  out << YAML::BeginMap;
  emitHeader(out, object.frame_id);
  out << YAML::Key << "id" << YAML::Value;
  emitString(out, object.id);
  // Older MoveIt has no object pose; writing it only when it is not the identity keeps such
  // files readable there.
  if (!(object.pose.matrix() == Pose::Identity().matrix())) {
    out << YAML::Key << "pose" << YAML::Value;
    emitPose(out, object.pose);
  }
  emitShapes(out, object.shapes, object.shape_poses);
  out << YAML::EndMap;
}

void emitRobotState(YAML::Emitter& out, const RobotStateMsg& state) {
  MBM_ASSERT(state.joint_names.size() == state.joint_positions.size());
  MBM_ASSERT(state.multi_dof_names.size() == state.multi_dof_transforms.size());
  out << YAML::BeginMap;
  if (!state.joint_names.empty()) {
    out << YAML::Key << "joint_state" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value;
    emitStrings(out, state.joint_names);
    out << YAML::Key << "position" << YAML::Value;
    emitDoubles(out, state.joint_positions);
    out << YAML::EndMap;
  }
  if (!state.multi_dof_names.empty()) {
    out << YAML::Key << "multi_dof_joint_state" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "joint_names" << YAML::Value;
    emitStrings(out, state.multi_dof_names);
    out << YAML::Key << "transforms" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& t : state.multi_dof_transforms) emitTransform(out, t);
    out << YAML::EndSeq;
    out << YAML::Key << "twist" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    out << YAML::Key << "wrench" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    out << YAML::EndMap;
  }
  if (!state.attached.empty()) {
    out << YAML::Key << "attached_collision_objects" << YAML::Value << YAML::BeginSeq;
    for (const auto& a : state.attached) {
      out << YAML::BeginMap;
      out << YAML::Key << "link_name" << YAML::Value;
      emitString(out, a.link_name);
      out << YAML::Key << "object" << YAML::Value;
      emitCollisionObject(out, a.object);
      if (!a.touch_links.empty()) {
        out << YAML::Key << "touch_links" << YAML::Value;
        emitStrings(out, a.touch_links);
      }
      out << YAML::Key << "weight" << YAML::Value;
      emitDouble(out, a.weight);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (state.is_diff) out << YAML::Key << "is_diff" << YAML::Value << true;
  out << YAML::EndMap;
}

std::string finish(const YAML::Emitter& out) {
  MBM_ASSERT(out.good());
  return std::string(out.c_str()) + "\n";
}

}  // namespace mbm::msg
