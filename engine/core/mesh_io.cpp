#include <mbm/error.h>
#include <mbm/geometry.h>
#include <mbm/limits.h>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <tuple>

namespace mbm {

std::string to_string(Shape::Type type) {
  switch (type) {
    case Shape::Type::Box: return "box";
    case Shape::Type::Sphere: return "sphere";
    case Shape::Type::Cylinder: return "cylinder";
    case Shape::Type::Cone: return "cone";
    case Shape::Type::Mesh: return "mesh";
    case Shape::Type::Plane: return "plane";
  }
  return "unknown";
}

namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, Mesh& out) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = T * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no volume
      out.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], T, out);
}

// Merges vertices at exactly the same position. Formats like STL repeat each vertex per
// triangle (and assimp keeps copies that differ only in their normals); welding makes the
// mesh's topology visible, so that closed meshes are seen to be closed.
void weldVertices(Mesh& mesh) {
  std::map<std::tuple<double, double, double>, std::uint32_t> index;
  std::vector<Vec3> unique;
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    auto [it, inserted] = index.emplace(std::make_tuple(v.x(), v.y(), v.z()),
                                        static_cast<std::uint32_t>(unique.size()));
    if (inserted) unique.push_back(v);
    remap[i] = it->second;
  }
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) triangles.push_back(r);  // drop degenerate
  }
  mesh.vertices = std::move(unique);
  mesh.triangles = std::move(triangles);
}

// Refuses a mesh file too big for assimp before assimp reads it: by its size, and a binary
// STL by the triangle count of its header (assimp allocates what the header claims).
void checkMeshFileSize(const std::filesystem::path& file) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(file, ec);
  if (ec) return;  // assimp says why it cannot read it
  limits::checkAtMost(file.string(), "", bytes, limits::kMaxMeshFileBytes, "bytes", "MBM_MAX_MESH_FILE_BYTES");
  std::ifstream in(file, std::ios::binary);
  char header[84] = {};
  if (!in.read(header, sizeof header) || std::strncmp(header, "solid", 5) == 0) return;  // not binary STL
  std::uint32_t triangles = 0;
  std::memcpy(&triangles, header + 80, 4);
  const std::string ext = file.extension().string();
  if (ext == ".stl" || ext == ".STL")
    limits::checkAtMost(file.string(), "", triangles, limits::kMaxMeshTriangles, "triangles", "MBM_MAX_MESH_TRIANGLES");
}

// The faces collect() would copy: each mesh as often as the nodes place it.
std::uint64_t countTriangles(const aiScene* scene, const aiNode* node) {
  std::uint64_t n = 0;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) n += scene->mMeshes[node->mMeshes[m]]->mNumFaces;
  for (unsigned c = 0; c < node->mNumChildren; ++c) n += countTriangles(scene, node->mChildren[c]);
  return n;
}

}  // namespace

std::shared_ptr<const Mesh> loadMeshFile(const std::filesystem::path& file, const Vec3& scale) {
  static std::mutex mutex;
  static std::map<std::tuple<std::string, double, double, double>, std::shared_ptr<const Mesh>>
      cache;
  const auto key = std::make_tuple(file.string(), scale.x(), scale.y(), scale.z());
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  checkMeshFileSize(file);
  Assimp::Importer importer;
  // ROS meshes keep their Z-up axes: don't let assimp turn Collada files to Y-up (MoveIt's
  // geometric_shapes undoes that rotation too). Units (<unit meter=...>) are still applied.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Keep the file's own vertex order; only triangulate and merge duplicates.
  const aiScene* scene = importer.ReadFile(
      file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw InputError(file.string(), "", std::string("cannot load mesh: ") +
                                            importer.GetErrorString());
  limits::checkAtMost(file.string(), "", countTriangles(scene, scene->mRootNode), limits::kMaxMeshTriangles, "triangles",
                      "MBM_MAX_MESH_TRIANGLES");
  auto mesh = std::make_shared<Mesh>();
  aiMatrix4x4 root;  // identity; Collada unit and up-axis live in the root node's transform
  collect(scene, scene->mRootNode, root, *mesh);
  if (mesh->triangles.empty())
    throw InputError(file.string(), "", "mesh has no triangles");
  for (auto& v : mesh->vertices) v = v.cwiseProduct(scale);
  weldVertices(*mesh);
  std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(mesh)).first->second;
}

std::pair<Vec3, Vec3> meshBounds(const Mesh& mesh) {
  if (mesh.vertices.empty()) return {Vec3::Zero(), Vec3::Zero()};
  Vec3 lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

}  // namespace mbm
