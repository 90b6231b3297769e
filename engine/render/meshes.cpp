// Triangles to draw: shapes tessellated, visual mesh files read with their materials.
#include <mbm/error.h>
#include <mbm/render.h>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <meshoptimizer.h>

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>
#include <tuple>

namespace mbm {

namespace {

using V3 = Eigen::Vector3f;

class MeshBuilder {
 public:
  std::uint32_t vertex(const V3& p, const V3& n) {
    out_->positions.push_back(p);
    out_->normals.push_back(n.normalized());
    out_->colours.push_back({1, 1, 1, 1});
    return static_cast<std::uint32_t>(out_->positions.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    out_->indices.insert(out_->indices.end(), {a, b, c});
  }
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  std::shared_ptr<RenderMesh> finish() {
    RenderMesh& m = *out_;
    if (!m.positions.empty()) {
      m.lo = m.hi = m.positions.front();
      for (const auto& p : m.positions) {
        m.lo = m.lo.cwiseMin(p);
        m.hi = m.hi.cwiseMax(p);
      }
    }
    return std::move(out_);
  }
  RenderMesh& mesh() { return *out_; }

 private:
  std::shared_ptr<RenderMesh> out_ = std::make_shared<RenderMesh>();
};

constexpr float kPi = std::numbers::pi_v<float>;

RenderMeshPtr makeBox(const V3& size) {
  MeshBuilder b;
  const V3 h = 0.5f * size;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      V3 n = V3::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::uint32_t idx[4];
      const float us[4] = {-1, 1, 1, -1}, vs[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        V3 p;
        p[axis] = sign * h[axis];
        p[u] = us[k] * h[u];
        p[v] = vs[k] * h[v];
        idx[k] = b.vertex(p, n);
      }
      if (sign > 0) b.quad(idx[0], idx[1], idx[2], idx[3]);
      else b.quad(idx[0], idx[3], idx[2], idx[1]);
    }
  }
  return b.finish();
}

// A ring-by-ring surface of revolution about z: profile points (r, z) with normals (nr, nz).
void addRevolution(MeshBuilder& b, const std::vector<std::array<float, 4>>& profile, int segments) {
  std::vector<std::uint32_t> prev;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto [r, z, nr, nz] = profile[i];
    std::vector<std::uint32_t> ring;
    for (int s = 0; s <= segments; ++s) {
      const float a = 2 * kPi * static_cast<float>(s) / static_cast<float>(segments);
      const float c = std::cos(a), sn = std::sin(a);
      ring.push_back(b.vertex(V3(r * c, r * sn, z), V3(nr * c, nr * sn, nz)));
    }
    if (!prev.empty())
      for (int s = 0; s < segments; ++s) b.quad(prev[s], prev[s + 1], ring[s + 1], ring[s]);
    prev = std::move(ring);
  }
}

void addDisc(MeshBuilder& b, float radius, float z, float normal_z, int segments) {
  const std::uint32_t centre = b.vertex(V3(0, 0, z), V3(0, 0, normal_z));
  std::vector<std::uint32_t> ring;
  for (int s = 0; s <= segments; ++s) {
    const float a = 2 * kPi * static_cast<float>(s) / static_cast<float>(segments);
    ring.push_back(b.vertex(V3(radius * std::cos(a), radius * std::sin(a), z), V3(0, 0, normal_z)));
  }
  for (int s = 0; s < segments; ++s) {
    if (normal_z > 0) b.triangle(centre, ring[s], ring[s + 1]);
    else b.triangle(centre, ring[s + 1], ring[s]);
  }
}

constexpr int kSegments = 48;

RenderMeshPtr makeSphere(float r) {
  MeshBuilder b;
  std::vector<std::array<float, 4>> profile;
  const int rings = 24;
  for (int i = 0; i <= rings; ++i) {
    const float t = -kPi / 2 + kPi * static_cast<float>(i) / rings;
    profile.push_back({r * std::cos(t), r * std::sin(t), std::cos(t), std::sin(t)});
  }
  addRevolution(b, profile, kSegments);
  return b.finish();
}

RenderMeshPtr makeCylinder(float length, float r, int segments = kSegments) {
  MeshBuilder b;
  addRevolution(b, {{r, -length / 2, 1, 0}, {r, length / 2, 1, 0}}, segments);
  addDisc(b, r, length / 2, 1, segments);
  addDisc(b, r, -length / 2, -1, segments);
  return b.finish();
}

RenderMeshPtr makeCone(float length, float r, int segments = kSegments) {
  MeshBuilder b;
  const float slant = std::hypot(length, r);
  const float nr = length / slant, nz = r / slant;
  addRevolution(b, {{r, -length / 2, nr, nz}, {0, length / 2, nr, nz}}, segments);
  addDisc(b, r, -length / 2, -1, segments);
  return b.finish();
}

// geometric_shapes' counts (PrimitiveMeshes::MoveIt), in its own double arithmetic so that
// the rounding is the same: ceil(100 * 0.07) is 8, not 7.
int moveItCylinderSides(double r) { return static_cast<int>(std::max(6.0, std::ceil(100.0 * r))); }
int moveItConeSides(double r) { return std::max(3, static_cast<int>(static_cast<unsigned>(100.0 * r))); }

// A sphere as geometric_shapes makes it: `rings` circles of latitude at polar angles
// k·π/(rings + 1), k = 1..rings, of `segments` points each, and the two poles.
RenderMeshPtr makeMoveItSphere(double r) {
  const double pi = 3.14159265358979323846;
  const int segments = std::max(6, static_cast<int>(static_cast<unsigned>(0.5 + 2.0 * pi * r / 0.01)));
  const int rings = std::max(6, static_cast<int>(static_cast<unsigned>(2.0 * r / 0.01)));
  std::vector<std::array<float, 4>> profile;  // south pole to north pole
  profile.push_back({0, static_cast<float>(-r), 0, -1});
  for (int k = rings; k >= 1; --k) {
    const double t = pi * k / (rings + 1);
    profile.push_back({static_cast<float>(r * std::sin(t)), static_cast<float>(r * std::cos(t)),
                       static_cast<float>(std::sin(t)), static_cast<float>(std::cos(t))});
  }
  profile.push_back({0, static_cast<float>(r), 0, 1});
  MeshBuilder b;
  addRevolution(b, profile, segments);
  return b.finish();
}

RenderMeshPtr makeCapsule(float length, float r) {
  MeshBuilder b;
  std::vector<std::array<float, 4>> profile;
  const int half_rings = 12;
  for (int i = 0; i <= half_rings; ++i) {  // bottom hemisphere, pole to equator
    const float t = -kPi / 2 + (kPi / 2) * static_cast<float>(i) / half_rings;
    profile.push_back({r * std::cos(t), -length / 2 + r * std::sin(t), std::cos(t), std::sin(t)});
  }
  for (int i = 0; i <= half_rings; ++i) {  // top hemisphere, equator to pole
    const float t = (kPi / 2) * static_cast<float>(i) / half_rings;
    profile.push_back({r * std::cos(t), length / 2 + r * std::sin(t), std::cos(t), std::sin(t)});
  }
  addRevolution(b, profile, kSegments);
  return b.finish();
}

RenderMeshPtr makePlane(const std::array<double, 4>& plane) {
  Vec3 n(plane[0], plane[1], plane[2]);
  const double len = n.norm();
  n = len > 0 ? Vec3(n / len) : Vec3::UnitZ();
  const Vec3 origin = len > 0 ? Vec3(-plane[3] / len * n) : Vec3::Zero();
  const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
  MeshBuilder b;
  std::uint32_t idx[4];
  const double s = 5.0;
  const double us[4] = {-s, s, s, -s}, vs[4] = {-s, -s, s, s};
  for (int k = 0; k < 4; ++k) idx[k] = b.vertex((origin + us[k] * u + vs[k] * v).cast<float>(), n.cast<float>());
  b.quad(idx[0], idx[1], idx[2], idx[3]);
  return b.finish();
}

// Triangles over shared positions, per-triangle colours: vertices split so that each corner's
// normal averages only the faces around it within `crease` of its own face.
std::shared_ptr<RenderMesh> smoothTriangles(const std::vector<V3>& positions,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::vector<std::array<float, 4>>* triangle_colours) {
  const float crease_cos = std::cos(30.0f * kPi / 180.0f);
  std::vector<V3> face_normal(triangles.size());
  std::vector<float> face_area(triangles.size());
  std::vector<std::vector<std::uint32_t>> around(positions.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const V3 c = (positions[tri[1]] - positions[tri[0]]).cross(positions[tri[2]] - positions[tri[0]]);
    face_area[t] = c.norm();
    face_normal[t] = face_area[t] > 0 ? V3(c / face_area[t]) : V3::UnitZ();
    for (auto v : tri) around[v].push_back(static_cast<std::uint32_t>(t));
  }
  MeshBuilder b;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    std::uint32_t idx[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = triangles[t][static_cast<std::size_t>(k)];
      V3 n = V3::Zero();
      for (auto f : around[v])
        if (face_normal[f].dot(face_normal[t]) >= crease_cos) n += face_area[f] * face_normal[f];
      if (n.squaredNorm() == 0) n = face_normal[t];
      idx[k] = b.vertex(positions[v], n);
      if (triangle_colours) b.mesh().colours.back() = (*triangle_colours)[t];
    }
    b.triangle(idx[0], idx[1], idx[2]);
  }
  b.mesh().has_colours = triangle_colours != nullptr;
  return b.finish();
}

// Meshes with fewer triangles are drawn as they are.
constexpr std::size_t kDetailMinTriangles = 2000;

// Triangles ready for meshoptimizer: one vertex per (position, colour), so that regions of
// different materials meet along seams that simplification keeps.
struct SimplifyInput {
  std::vector<float> xyz;              // three per vertex
  std::vector<std::uint32_t> origin;   // the position each vertex came from
  std::vector<std::uint32_t> group;    // its colour, an index into palette
  std::vector<std::array<float, 4>> palette;
  std::vector<std::uint32_t> indices;  // three per triangle
};

SimplifyInput simplifyInput(const std::vector<V3>& positions, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                            const std::vector<std::array<float, 4>>* colours) {
  SimplifyInput in;
  std::vector<std::uint32_t> triangle_group(triangles.size(), 0);
  if (colours) {
    std::map<std::array<float, 4>, std::uint32_t> group_of;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      auto [it, inserted] = group_of.emplace((*colours)[t], static_cast<std::uint32_t>(in.palette.size()));
      if (inserted) in.palette.push_back((*colours)[t]);
      triangle_group[t] = it->second;
    }
  }
  // split[v]: the vertices made of position v so far, one per colour (usually one).
  std::vector<std::vector<std::uint32_t>> split(positions.size());
  in.indices.reserve(triangles.size() * 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::uint32_t v : triangles[t]) {
      std::uint32_t id = UINT32_MAX;
      for (std::uint32_t s : split[v])
        if (in.group[s] == triangle_group[t]) id = s;
      if (id == UINT32_MAX) {
        id = static_cast<std::uint32_t>(in.origin.size());
        split[v].push_back(id);
        in.origin.push_back(v);
        in.group.push_back(triangle_group[t]);
        in.xyz.insert(in.xyz.end(), {positions[v].x(), positions[v].y(), positions[v].z()});
      }
      in.indices.push_back(id);
    }
  return in;
}

// The mesh with its normals, plus coarser versions at growing errors (each simplified from
// the one before, so an error bounds the sum of the steps) while each still cuts the triangles
// of the one before to 60 % or fewer.
RenderMeshPtr meshWithDetails(const std::vector<V3>& positions, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::vector<std::array<float, 4>>* colours) {
  std::shared_ptr<RenderMesh> full = smoothTriangles(positions, triangles, colours);
  if (triangles.size() < kDetailMinTriangles) return full;
  const SimplifyInput in = simplifyInput(positions, triangles, colours);
  const std::size_t vertices = in.origin.size();
  const float scale = meshopt_simplifyScale(in.xyz.data(), vertices, sizeof(float) * 3);
  if (!(scale > 0)) return full;
  std::vector<std::uint32_t> current = in.indices, next(in.indices.size());
  float done = 0;
  for (const float error : {0.0004f, 0.0015f, 0.006f}) {
    next.resize(current.size());
    next.resize(meshopt_simplify(next.data(), current.data(), current.size(), in.xyz.data(), vertices,
                                 sizeof(float) * 3, 0, (error - done) / scale, 0, nullptr));
    if (next.empty() || next.size() > current.size() * 6 / 10) continue;
    done = error;
    current.swap(next);
    std::vector<std::array<std::uint32_t, 3>> fewer;
    std::vector<std::array<float, 4>> fewer_colours;
    for (std::size_t i = 0; i + 2 < current.size(); i += 3) {
      fewer.push_back({in.origin[current[i]], in.origin[current[i + 1]], in.origin[current[i + 2]]});
      if (colours) fewer_colours.push_back(in.palette[in.group[current[i]]]);
    }
    full->coarser.push_back({error, smoothTriangles(positions, fewer, colours ? &fewer_colours : nullptr)});
  }
  return full;
}

template <class Make>
RenderMeshPtr cached(const std::string& key, Make make) {
  static std::mutex mutex;
  static std::map<std::string, RenderMeshPtr> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  RenderMeshPtr mesh = make();
  std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(mesh)).first->second;
}

std::string numbersKey(const char* kind, std::initializer_list<double> values) {
  std::ostringstream s;
  s.precision(17);
  s << kind;
  for (double v : values) s << ' ' << v;
  return s.str();
}

double dim(const Shape& shape, std::size_t i) {
  return i < shape.dimensions.size() ? shape.dimensions[i] : 0.0;
}

}  // namespace

RenderMeshPtr meshDetailFor(const RenderMeshPtr& mesh, double pixels_per_metre) {
  const RenderMeshPtr* best = &mesh;
  for (const RenderMesh::Detail& d : mesh->coarser)
    if (d.error * pixels_per_metre <= 0.5) best = &d.mesh;
  return *best;
}

RenderMeshPtr capsuleMesh(double length, double radius) {
  return cached(numbersKey("capsule", {length, radius}),
                [&] { return makeCapsule(static_cast<float>(length), static_cast<float>(radius)); });
}

RenderMeshPtr meshForShape(const Shape& shape, PrimitiveMeshes style) {
  const bool moveit = style == PrimitiveMeshes::MoveIt;
  switch (shape.type) {
    case Shape::Type::Box:
      return cached(numbersKey("box", {dim(shape, 0), dim(shape, 1), dim(shape, 2)}), [&] {
        return makeBox(V3(static_cast<float>(dim(shape, 0)), static_cast<float>(dim(shape, 1)),
                          static_cast<float>(dim(shape, 2))));
      });
    case Shape::Type::Sphere:
      if (moveit)
        return cached(numbersKey("moveit sphere", {dim(shape, 0)}), [&] { return makeMoveItSphere(dim(shape, 0)); });
      return cached(numbersKey("sphere", {dim(shape, 0)}), [&] { return makeSphere(static_cast<float>(dim(shape, 0))); });
    case Shape::Type::Cylinder: {
      const int sides = moveit ? moveItCylinderSides(dim(shape, 1)) : kSegments;
      return cached(numbersKey("cylinder", {dim(shape, 0), dim(shape, 1), double(sides)}), [&] {
        return makeCylinder(static_cast<float>(dim(shape, 0)), static_cast<float>(dim(shape, 1)), sides);
      });
    }
    case Shape::Type::Cone: {
      const int sides = moveit ? moveItConeSides(dim(shape, 1)) : kSegments;
      return cached(numbersKey("cone", {dim(shape, 0), dim(shape, 1), double(sides)}), [&] {
        return makeCone(static_cast<float>(dim(shape, 0)), static_cast<float>(dim(shape, 1)), sides);
      });
    }
    case Shape::Type::Plane:
      return cached(numbersKey("plane", {shape.plane[0], shape.plane[1], shape.plane[2], shape.plane[3]}),
                    [&] { return makePlane(shape.plane); });
    case Shape::Type::Mesh: {
      MBM_ASSERT(shape.mesh != nullptr);
      std::ostringstream key;
      key << "mesh " << shape.mesh.get();
      return cached(key.str(), [&] {
        std::vector<V3> positions;
        positions.reserve(shape.mesh->vertices.size());
        for (const auto& v : shape.mesh->vertices) positions.push_back(v.cast<float>());
        return meshWithDetails(positions, shape.mesh->triangles, nullptr);
      });
    }
  }
  return nullptr;
}

namespace {

struct Collected {
  std::vector<V3> positions;
  std::map<std::tuple<float, float, float>, std::uint32_t> index;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::array<float, 4>> colours;
  bool any_material_colour = false;
};

std::array<float, 4> materialColour(const aiScene* scene, unsigned material, bool& found) {
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.0f};
  if (material >= scene->mNumMaterials) return rgba;
  const aiMaterial* m = scene->mMaterials[material];
  aiColor4D c;
  if (m->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
    rgba = {c.r, c.g, c.b, 1.0f};
    found = true;
    float opacity = 1.0f;
    if (m->Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity > 0.05f) rgba[3] = opacity;
  }
  return rgba;
}

void collectNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const Vec3& scale,
                 Collected& out) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    std::array<float, 4> colour = materialColour(scene, mesh->mMaterialIndex, out.any_material_colour);
    std::vector<std::uint32_t> remap(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = T * mesh->mVertices[v];
      const V3 q(static_cast<float>(p.x * scale.x()), static_cast<float>(p.y * scale.y()),
                 static_cast<float>(p.z * scale.z()));
      auto [it, inserted] = out.index.emplace(std::make_tuple(q.x(), q.y(), q.z()),
                                              static_cast<std::uint32_t>(out.positions.size()));
      if (inserted) out.positions.push_back(q);
      remap[v] = it->second;
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      const std::array<std::uint32_t, 3> t{remap[face.mIndices[0]], remap[face.mIndices[1]], remap[face.mIndices[2]]};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      out.triangles.push_back(t);
      out.colours.push_back(colour);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collectNode(scene, node->mChildren[c], T, scale, out);
}

}  // namespace

RenderMeshPtr loadVisualMesh(const std::filesystem::path& file, const Vec3& scale) {
  return cached(numbersKey(("file " + file.string()).c_str(), {scale.x(), scale.y(), scale.z()}), [&] {
    Assimp::Importer importer;
    // As for collision meshes (mesh_io.cpp): ROS meshes are Z-up whatever a Collada file says.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
      throw InputError(file.string(), "", std::string("cannot load mesh: ") + importer.GetErrorString());
    Collected c;
    collectNode(scene, scene->mRootNode, aiMatrix4x4(), scale, c);
    if (c.triangles.empty()) throw InputError(file.string(), "", "mesh has no triangles");
    // Formats without materials (STL) give no colours: the draw item's colour alone then.
    return meshWithDetails(c.positions, c.triangles, c.any_material_colour ? &c.colours : nullptr);
  });
}

}  // namespace mbm
