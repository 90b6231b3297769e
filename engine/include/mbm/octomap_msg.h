// OctoMaps as MoveIt's PlanningScene message holds them (world.octomap, an
// octomap_msgs/OctomapWithPose) and as robowflex writes them in scene YAML: `data` is the hex
// (upper case) of the zlib-compressed OcTree stream. Also the files a sensed scene is kept in
// besides its YAML: point clouds as PCD, trees as octomap's own .bt.
//
//   OctomapWithPose map;
//   map.tree = tree;                         // a std::shared_ptr<octomap::OcTree>
//   scene.octomap = map;                     // planningSceneToYaml writes it
//   writePcd(points, "scene0001.pcd");
#pragma once

#include <mbm/math.h>

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace octomap {
class OcTree;
}

namespace mbm {

class Yaml;

/// octomap_msgs/OctomapWithPose: an occupancy octree placed in the scene. MoveIt adds it to
/// the world at `origin` in `frame_id`.
struct OctomapWithPose {
  /// header.frame_id: the frame `origin` is relative to; empty means the planning frame.
  std::string frame_id;
  /// The tree's frame in `frame_id`.
  Pose origin = Pose::Identity();
  /// octomap.header.frame_id (MoveIt does not use it); written when not empty.
  std::string map_frame_id;
  /// octomap.id: the tree's class. Always "OcTree": the reader accepts no other (nor does
  /// MoveIt), the writer writes the tree's own.
  std::string id = "OcTree";
  /// octomap.resolution, metres: the size of the smallest voxels. When `tree` is set, the
  /// tree's own resolution is what is written.
  double resolution = 0;
  /// octomap.binary: true, `data` holds occupancy only (free / occupied per leaf: the .bt
  /// stream, OcTree::writeBinaryData; read back, leaves have the clamping log-odds);
  /// false, the full log-odds of every node (OcTree::writeData).
  bool binary = true;
  /// The map; null stands for an empty one.
  std::shared_ptr<const octomap::OcTree> tree;
};

/// `data` of an octomap_msgs/Octomap as robowflex writes it: the tree's stream (writeBinaryData
/// when `binary`, else writeData), zlib-compressed (default level, zlib header) and written as
/// upper-case hex. The same tree gives the same text.
std::string encodeOctomapData(const octomap::OcTree& tree, bool binary = true);

/// The tree that `data` (the node of world.octomap.octomap.data) holds: the hex string of the
/// zlib-compressed stream (either case), or the older list of int8 numbers of the
/// uncompressed stream (what a ROS message dump gives; 0..255 also accepted). An empty string
/// or list is an empty tree. `resolution` in metres; `binary` as OctomapWithPose::binary.
/// The stream is checked before octomap reads it (depth at most 16, no bytes missing or left
/// over). Throws InputError naming the file and the field when it does not decode.
std::shared_ptr<octomap::OcTree> decodeOctomapData(const Yaml& data, double resolution,
                                                   bool binary);

/// Writes points as a PCD v0.7 file (fields x y z, float, WIDTH N, HEIGHT 1, VIEWPOINT at the
/// origin, DATA binary little-endian), atomically. Throws InputError when it cannot write.
void writePcd(const std::vector<Eigen::Vector3f>& points, const std::filesystem::path& file);

/// Reads the x y z of an unorganised or organised PCD file (DATA ascii or binary; fields x, y,
/// z of type F size 4, other fields skipped). Throws InputError naming the file and what is
/// wrong.
std::vector<Eigen::Vector3f> readPcd(const std::filesystem::path& file);

/// Writes the tree as octomap's .bt file (as OcTree::writeBinaryConst: a text header, then the
/// occupancy stream; the tree is not changed, so call toMaxLikelihood and prune first for the
/// smallest file), atomically. octomap::OcTree::readBinary reads it. Throws InputError when it
/// cannot write.
void writeOctomapBt(const octomap::OcTree& tree, const std::filesystem::path& file);

}  // namespace mbm
