// Geometric shapes shared by robot links, scene objects and constraint regions.
#pragma once

#include <mbm/math.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace mbm {

/// A triangle mesh in its own frame (metres), scale already applied.
struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// One geometric shape. Dimensions follow shape_msgs/SolidPrimitive:
///   box: [x, y, z] full side lengths; sphere: [radius];
///   cylinder and cone: [height, radius], axis along local z, centred at the origin.
struct Shape {
  enum class Type { Box, Sphere, Cylinder, Cone, Mesh, Plane };
  Type type = Type::Box;
  std::vector<double> dimensions;
  /// For Type::Mesh: the triangles (never null for a mesh).
  std::shared_ptr<const Mesh> mesh;
  /// For meshes loaded from a file: the URI as written, and the scale; kept for writing back.
  std::string mesh_resource;
  Vec3 mesh_scale = Vec3::Ones();
  /// For meshes loaded from a file: the file it resolved to (the renderer reads its materials).
  std::filesystem::path mesh_file;
  /// For Type::Plane: coefficients a, b, c, d of a*x + b*y + c*z + d = 0.
  std::array<double, 4> plane{0, 0, 1, 0};
};

std::string to_string(Shape::Type type);

/// Loads a mesh file (STL, DAE, OBJ, ... through assimp) with a scale per axis. A DAE's units
/// are honoured, its up axis is not (ROS meshes are Z-up whatever the file says). Vertices at
/// the same position are merged. Results are cached per (file, scale), so loading the same
/// mesh twice shares it. Thread-safe. Throws InputError naming the file.
std::shared_ptr<const Mesh> loadMeshFile(const std::filesystem::path& file,
                                         const Vec3& scale = Vec3::Ones());

/// Axis-aligned bounds of the vertices (min, max); both zero for an empty mesh.
std::pair<Vec3, Vec3> meshBounds(const Mesh& mesh);

}  // namespace mbm
