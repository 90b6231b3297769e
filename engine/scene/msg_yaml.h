// Private to mbm_scene: the MoveIt message pieces that PlanningScene and MotionPlanRequest
// YAML share (headers, poses, shapes, collision objects, robot states), in the layout
// robowflex reads and writes. Readers throw InputError naming the file and the field.
#pragma once

#include <mbm/geometry.h>
#include <mbm/math.h>
#include <mbm/scene.h>
#include <mbm/yaml.h>

#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mbm {
class ResourceResolver;
}

namespace mbm::msg {

/// What a reader needs besides the node: where mesh resources resolve from.
struct ReadContext {
  const ResourceResolver& resolver;
  std::filesystem::path file;  // the YAML file; relative mesh paths resolve against its folder
};

// ---- reading ------------------------------------------------------------------------------

/// A finite number.
double readFinite(const Yaml& node);
/// [x, y, z] or {x: , y: , z: }.
Vec3 readVec3(const Yaml& node);
/// [x, y, z, w] or {x: , y: , z: , w: }, normalised (a zero quaternion is the identity).
/// Nudged by at most a few ulps so that writing it back and reading again gives the same bits.
Quat readQuat(const Yaml& node);
/// {position, orientation}; absent parts are zero / identity.
Pose readPose(const Yaml& node);
/// {translation, rotation}; absent parts are zero / identity.
Pose readTransform(const Yaml& node);
/// header.frame_id of `parent` ("" when there is no header).
std::string readFrameId(const Yaml& parent);
/// primitives + primitive_poses, meshes + mesh_poses and (when `planes`) planes + plane_poses
/// of `node`, appended in that order.
void readShapes(const Yaml& node, const ReadContext& ctx, bool planes, std::vector<Shape>& shapes,
                std::vector<Pose>& poses);
CollisionObject readCollisionObject(const Yaml& node, const ReadContext& ctx);
/// world.octomap (octomap_msgs/OctomapWithPose); nullopt when it holds no map (no data, or an
/// empty tree: what a message dump of a scene without one has). Only OcTree maps are read.
std::optional<OctomapWithPose> readOctomapWithPose(const Yaml& node);
/// An undefined node gives an empty state.
RobotStateMsg readRobotState(const Yaml& node, const ReadContext& ctx);

// ---- writing ------------------------------------------------------------------------------

/// Shortest text that reads back as exactly `v` (".inf", "-.inf", ".nan" for non-finite).
std::string formatDouble(double v);
/// [x, y, z, w] that reads back (normalised, as a rotation matrix) as exactly `R`, when such a
/// quaternion lies within a few ulps of R's; otherwise R's quaternion.
std::array<double, 4> xyzwForRotation(const Mat3& R);
/// [x, y, z, w] that reads back as exactly the quaternion `q` where possible.
std::array<double, 4> xyzwForQuat(const Quat& q);

/// A string, quoted when a YAML reader would otherwise take it for null, a bool or a number.
void emitString(YAML::Emitter& out, const std::string& s);
void emitDouble(YAML::Emitter& out, double v);
void emitDoubles(YAML::Emitter& out, const std::vector<double>& v);  // flow list
void emitStrings(YAML::Emitter& out, const std::vector<std::string>& v);  // flow list
void emitVec3(YAML::Emitter& out, const Vec3& v);  // flow [x, y, z]
void emitQuat(YAML::Emitter& out, const Quat& q);  // flow [x, y, z, w]
void emitPose(YAML::Emitter& out, const Pose& pose);  // {position, orientation}
void emitTransform(YAML::Emitter& out, const Pose& pose);  // {translation, rotation}
/// `header: {frame_id: ...}` as a key and value of the current map, when frame_id is not empty.
void emitHeader(YAML::Emitter& out, const std::string& frame_id);
/// Keys primitives/primitive_poses, meshes/mesh_poses, planes/plane_poses of the current map.
void emitShapes(YAML::Emitter& out, const std::vector<Shape>& shapes,
                const std::vector<Pose>& poses);
void emitCollisionObject(YAML::Emitter& out, const CollisionObject& object);
void emitRobotState(YAML::Emitter& out, const RobotStateMsg& state);
/// {header, origin, octomap: {header, binary, id, resolution, data}} in robowflex's key order;
/// data as encodeOctomapData writes it. `map.tree` must be set.
void emitOctomapWithPose(YAML::Emitter& out, const OctomapWithPose& map);

/// The emitter's text with a final newline; asserts the emitter is in a good state.
std::string finish(const YAML::Emitter& out);

}  // namespace mbm::msg
