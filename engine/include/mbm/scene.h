// The planning scene as MoveIt's PlanningScene message describes it (and the original
// MotionBenchMaker writes it as YAML): world collision objects, the robot state, objects
// attached to robot links, the allowed collision matrix, fixed frame transforms and an
// OctoMap. Plain data: built by the loader, then shared read-only.
#pragma once

#include <mbm/geometry.h>
#include <mbm/math.h>
#include <mbm/octomap_msg.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mbm {

class ResourceResolver;

/// A collision object: shapes with poses relative to `frame_id` (empty or the planning frame
/// means the world; a robot link name means relative to that link).
struct CollisionObject {
  std::string id;
  std::string frame_id;
  /// The object's own pose (newer MoveIt messages); shape poses are relative to it.
  Pose pose = Pose::Identity();
  std::vector<Shape> shapes;
  std::vector<Pose> shape_poses;  // same size as shapes
};

/// An object attached to a robot link; it moves with the link. Shape poses are relative to
/// the link when object.frame_id is empty or the link name; otherwise relative to that frame
/// at the scene's robot state (converted to the link frame by the collision world).
struct AttachedObject {
  std::string link_name;
  CollisionObject object;
  std::vector<std::string> touch_links;  // links the object may touch
  double weight = 0.0;
};

/// A robot state as moveit_msgs/RobotState: named joint positions and multi-DOF joints.
struct RobotStateMsg {
  std::vector<std::string> joint_names;
  std::vector<double> joint_positions;  // same size as joint_names
  std::vector<std::string> multi_dof_names;
  std::vector<Pose> multi_dof_transforms;  // same size as multi_dof_names
  std::vector<AttachedObject> attached;
  bool is_diff = false;
  bool empty() const { return joint_names.empty() && multi_dof_names.empty(); }
  /// Position of a joint, if named.
  std::optional<double> position(const std::string& joint) const;
};

/// The allowed collision matrix: entries[i][j] true means links/objects names[i] and
/// names[j] may touch. Pairs not in the matrix fall back to the default entries, then to
/// "not allowed".
struct AllowedCollisionMatrix {
  std::vector<std::string> names;
  std::vector<std::vector<bool>> entries;
  std::vector<std::string> default_names;
  std::vector<bool> default_values;
  bool empty() const { return names.empty() && default_names.empty(); }
  /// Whether the pair is allowed to touch: a value if the matrix decides, nullopt if not.
  /// The pair entry when both are in `names` (upper triangle, as MoveIt reads the message);
  /// otherwise the default entries of a and b (allowed if either allows); otherwise nullopt.
  std::optional<bool> allowed(const std::string& a, const std::string& b) const;
};

struct FixedFrameTransform {
  std::string parent_frame;  // header.frame_id
  std::string child_frame;
  Pose transform = Pose::Identity();
};

/// moveit_msgs/ObjectColor: how a viewer draws an object (collisions ignore it).
struct ObjectColor {
  std::string id;
  std::array<double, 4> rgba{0.5, 0.5, 0.5, 1.0};
};

/// moveit_msgs/PlanningScene, the fields mbm uses.
struct PlanningScene {
  std::string name;
  std::string robot_model_name;
  RobotStateMsg robot_state;
  std::vector<FixedFrameTransform> fixed_frame_transforms;
  AllowedCollisionMatrix acm;
  std::vector<CollisionObject> objects;
  /// world.octomap: a sensed occupancy map, if any (a map with an empty tree is written as none).
  std::optional<OctomapWithPose> octomap;
  std::vector<ObjectColor> object_colors;  // written back only when there are some
  bool is_diff = false;

  const CollisionObject* findObject(const std::string& id) const;
  /// The colour the scene gives an object, if any.
  const ObjectColor* findColor(const std::string& id) const;
};

/// Reads a PlanningScene YAML file (the original's sceneNNNN.yaml and configs/scenes/*.yaml).
/// Mesh resources resolve through `resolver` relative to the file; a missing mesh file is an
/// error. Unknown keys are warnings. Rotations may differ from the file's quaternions by a
/// few ulps, chosen so that writing the scene and reading it again gives the same bits.
/// Throws InputError naming the file and the field.
PlanningScene loadPlanningScene(const std::filesystem::path& file,
                                const ResourceResolver& resolver);
/// Same, from text; `name` stands for the file name in messages and relative paths.
PlanningScene parsePlanningScene(const std::string& text, const std::string& name,
                                 const ResourceResolver& resolver);
/// YAML text of a scene, in the layout the original writes (numbers in their shortest exact
/// form; mesh resources as resource + dimensions (the scale), other meshes inline; an octomap
/// as robowflex writes it, its data the hex of the zlib-compressed tree stream).
std::string planningSceneToYaml(const PlanningScene& scene);
/// Writes atomically (temporary file, then rename).
void savePlanningScene(const PlanningScene& scene, const std::filesystem::path& file);

}  // namespace mbm
