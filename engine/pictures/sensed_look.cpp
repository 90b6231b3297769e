// Sensed scenes as pictures draw them: the OctoMap's occupied cells as voxels coloured by
// height, the point cloud as points, each one mesh in the world frame.
#include <mbm/collision.h>
#include <mbm/pictures.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

namespace mbm {

namespace {

using Rgba = std::array<float, 4>;

// Appends a box of half-sides `h` centred at `c` in one colour, flat shaded (24 vertices).
void appendBox(RenderMesh& m, const Eigen::Vector3f& c, const Eigen::Vector3f& h, const Rgba& colour) {
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      // Two axes across the face, ordered so that the triangles wind counter-clockwise seen
      // from outside.
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3f du = Eigen::Vector3f::Zero(), dv = Eigen::Vector3f::Zero();
      du[u] = h[u];
      dv[v] = h[v] * static_cast<float>(sign);
      const Eigen::Vector3f centre = c + n.cwiseProduct(h);
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      const Eigen::Vector3f corners[4] = {centre - du - dv, centre + du - dv, centre + du + dv, centre - du + dv};
      for (const Eigen::Vector3f& corner : corners) {
        m.positions.push_back(corner);
        m.normals.push_back(n);
        m.colours.push_back(colour);
      }
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
}

// Appends an octahedron of radius `r` at `c` with smooth normals (6 vertices), white (the
// picture gives the ink): a point that shades like a small bead at a quarter of a box's vertices.
void appendBead(RenderMesh& m, const Eigen::Vector3f& c, float r) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      m.positions.push_back(c + r * n);
      m.normals.push_back(n);
      m.colours.push_back({1.0f, 1.0f, 1.0f, 1.0f});
    }
  // Vertices: 0 -x, 1 +x, 2 -y, 3 +y, 4 -z, 5 +z; one triangle per octant, counter-clockwise
  // from outside.
  static constexpr std::uint32_t faces[8][3] = {{1, 3, 5}, {3, 0, 5}, {0, 2, 5}, {2, 1, 5},
                                                {3, 1, 4}, {0, 3, 4}, {2, 0, 4}, {1, 2, 4}};
  for (const auto& f : faces) m.indices.insert(m.indices.end(), {base + f[0], base + f[1], base + f[2]});
}

void finish(RenderMesh& m) {
  m.has_colours = true;
  m.lo = Eigen::Vector3f::Constant(1e30f);
  m.hi = Eigen::Vector3f::Constant(-1e30f);
  for (const auto& p : m.positions) {
    m.lo = m.lo.cwiseMin(p);
    m.hi = m.hi.cwiseMax(p);
  }
}

}  // namespace

std::array<float, 4> heightColour(double t) {
  // Stops of matplotlib's "plasma", its dark end lifted so that low cells stay readable
  // under the shading.
  static constexpr Rgba stops[] = {{0.20f, 0.16f, 0.62f, 1.0f}, {0.50f, 0.10f, 0.66f, 1.0f}, {0.78f, 0.25f, 0.50f, 1.0f},
                                   {0.95f, 0.52f, 0.28f, 1.0f}, {0.97f, 0.86f, 0.20f, 1.0f}};
  constexpr int last = static_cast<int>(std::size(stops)) - 1;
  const double x = std::clamp(std::isfinite(t) ? t : 0.5, 0.0, 1.0) * last;
  const int i = std::min(last - 1, static_cast<int>(x));
  const float f = static_cast<float>(x - i);
  Rgba c;
  for (int k = 0; k < 4; ++k) c[k] = stops[i][k] + f * (stops[i + 1][k] - stops[i][k]);
  return c;
}

std::shared_ptr<const SensedLook> makeSensedLook(const RobotModelPtr& model, const PlanningScene& scene,
                                                 const std::vector<Eigen::Vector3f>& cloud) {
  auto look = std::make_shared<SensedLook>();
  if (scene.octomap && scene.octomap->tree) {
    const octomap::OcTree& tree = *scene.octomap->tree;
    look->resolution = tree.getResolution();
    KinematicState state(model);
    if (!scene.robot_state.empty()) state.apply(scene.robot_state, "scene robot_state");
    forwardKinematics(*model, state);
    const Pose map_pose = sceneFramePose(scene.octomap->frame_id, *model, state, scene) * scene.octomap->origin;
    struct Cell {
      Eigen::Vector3f centre;
      float size;
    };
    std::vector<Cell> cells;
    for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
      if (tree.isNodeOccupied(*it))
        cells.push_back({(map_pose * Vec3(it.getX(), it.getY(), it.getZ())).cast<float>(), static_cast<float>(it.getSize())});
    if (!cells.empty()) {
      float lo = 1e30f, hi = -1e30f;
      for (const Cell& c : cells) {
        lo = std::min(lo, c.centre.z());
        hi = std::max(hi, c.centre.z());
      }
      look->z_low = lo;
      look->z_high = hi;
      auto mesh = std::make_shared<RenderMesh>();
      mesh->positions.reserve(cells.size() * 24);
      mesh->normals.reserve(cells.size() * 24);
      mesh->colours.reserve(cells.size() * 24);
      mesh->indices.reserve(cells.size() * 36);
      const Mat3 R = map_pose.linear();
      for (const Cell& c : cells) {
        const double t = hi > lo ? (c.centre.z() - lo) / (hi - lo) : 0.5;
        // Boxes along the map's own axes (a map turned by its origin keeps them), 0.9 of the
        // cell: a little apart, so that the cells read as cells.
        const Eigen::Vector3f h = Eigen::Vector3f::Constant(0.45f * c.size);
        const auto first = mesh->positions.size();
        appendBox(*mesh, Eigen::Vector3f::Zero(), h, heightColour(t));
        for (auto k = first; k < mesh->positions.size(); ++k) {
          mesh->positions[k] = (R * mesh->positions[k].cast<double>()).cast<float>() + c.centre;
          mesh->normals[k] = (R * mesh->normals[k].cast<double>()).cast<float>();
        }
      }
      finish(*mesh);
      look->cells = std::move(mesh);
      look->cell_count = cells.size();
    }
  }
  if (!cloud.empty()) {
    // Beads a tenth of a cell across (2.5 mm at 2.5 cm cells: two fifths of the cloud's
    // spacing, a quarter of a cell), at least 2 mm; 4 mm without a map.
    const float r = static_cast<float>(std::max(0.001, look->resolution > 0 ? look->resolution * 0.05 : 0.002));
    auto mesh = std::make_shared<RenderMesh>();
    mesh->positions.reserve(cloud.size() * 6);
    mesh->normals.reserve(cloud.size() * 6);
    mesh->colours.reserve(cloud.size() * 6);
    mesh->indices.reserve(cloud.size() * 24);
    for (const Eigen::Vector3f& p : cloud)
      if (p.allFinite()) appendBead(*mesh, p, r);
    if (!mesh->positions.empty()) {
      finish(*mesh);
      look->point_count = mesh->positions.size() / 6;
      look->points = std::move(mesh);
      look->translucent = look->cells != nullptr;
    }
  }
  return look;
}

}  // namespace mbm
