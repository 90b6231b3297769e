// The robot model: URDF kinematics and geometry, SRDF semantics (groups, end-effectors,
// disabled collisions, virtual joint), joint limits. Immutable once loaded; share it as
// std::shared_ptr<const RobotModel> between threads. Per-thread mutable data lives in
// KinematicState (kinematics.h).
#pragma once

#include <mbm/geometry.h>
#include <mbm/math.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace mbm {

class ResourceResolver;

/// A joint of the kinematic tree. Joint i's child is link i + 1 when links are ordered
/// topologically (the root link has no parent joint); see RobotModel.
struct JointModel {
  enum class Type { Fixed, Revolute, Continuous, Prismatic };
  std::string name;
  Type type = Type::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Pose origin = Pose::Identity();  // child-joint frame in the parent link frame, at q = 0
  Vec3 axis = Vec3::UnitZ();       // unit axis in the joint frame
  /// Position bounds (rad or m). Continuous joints have [-pi, pi] and wrap.
  double lower = 0.0;
  double upper = 0.0;
  double max_velocity = 0.0;      // rad/s or m/s; 0 when unknown
  double max_effort = 0.0;        // N m or N, the URDF's <limit effort>; 0 when unknown
  double max_acceleration = 0.0;  // 0 when unknown
  /// Index of this joint's value in KinematicState::positions(), -1 for fixed joints.
  int variable = -1;
  /// Mimic: value = multiplier * value(mimic_source) + offset. -1 when not a mimic joint.
  int mimic_source = -1;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;
  /// Marked passive in the SRDF: never planned for.
  bool passive = false;
  /// 0, 1 or 2 when the axis is exactly +-x, +-y or +-z (forward kinematics takes a shortcut
  /// then); -1 otherwise. axis_sign is that axis's sign.
  int axis_index = -1;
  double axis_sign = 1.0;

  bool isActive() const { return variable >= 0 && mimic_source < 0 && !passive; }
  bool wraps() const { return type == Type::Continuous; }
};

std::string to_string(JointModel::Type type);

/// A geometry element of a link, posed in the link frame.
struct LinkGeometry {
  Shape shape;
  Pose origin = Pose::Identity();
  std::string name;  // the URDF <collision name="..."> / <visual name="...">, may be empty
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.0f};  // visual colour (visuals only)
  bool has_colour = false;  // the URDF gave the visual a material colour (else: the mesh's own)
};

struct LinkModel {
  std::string name;
  int parent_joint = -1;  // -1 for the root link
  int parent_link = -1;
  std::vector<int> child_joints;
  std::vector<LinkGeometry> collision;
  std::vector<LinkGeometry> visual;
};

/// A planning group from the SRDF.
struct GroupModel {
  std::string name;
  std::vector<int> joints;           // all joints of the group, in model order
  std::vector<int> active_joints;    // joints planned for (not fixed, mimic or passive)
  std::vector<int> variables;        // variable index of each active joint
  std::vector<int> links;            // links of the group, in model order
  std::vector<std::string> subgroups;
  /// The group's end links: a chain's tip, or the links of the group none of whose
  /// descendants belong to the group. Several for composite groups (both arms).
  std::vector<int> tips;
  std::string chain_base;  // for chains: the base link; empty otherwise
};

struct GroupState {
  std::string name;
  std::string group;
  std::map<std::string, double> values;
};

struct EndEffector {
  std::string name;
  std::string group;
  std::string parent_link;
  std::string parent_group;
};

/// The joint connecting the robot's root link to the world, from the SRDF.
struct VirtualJoint {
  std::string name = "virtual_joint";
  std::string type = "fixed";  // fixed, floating or planar
  std::string parent_frame = "world";
  std::string child_link;
};

/// What a robot description YAML names (the original's configs/robots/*.yaml).
struct RobotDescription {
  std::filesystem::path urdf;
  std::filesystem::path srdf;        // may be empty
  std::filesystem::path kinematics;  // may be empty; read and kept
  std::filesystem::path limits;      // may be empty
  /// Default joint values (robot_state.joint_state), applied over the model's defaults.
  std::vector<std::pair<std::string, double>> default_state;
  std::filesystem::path source;  // the YAML file, if any
};

/// Reads a robot description YAML; URIs in it resolve through `resolver`. Throws InputError.
RobotDescription loadRobotDescription(const std::filesystem::path& file,
                                      const ResourceResolver& resolver);

class RobotModel {
 public:
  /// Loads URDF + SRDF + limits of a description. Collision meshes are loaded (a missing one
  /// is an InputError); a missing visual mesh is a warning and the visual is dropped. With
  /// `visual_meshes` false, visual meshes are only located, not read (their Shape::mesh stays
  /// null): batch jobs that never draw start faster.
  static std::shared_ptr<const RobotModel> load(const RobotDescription& description,
                                                const ResourceResolver& resolver,
                                                bool visual_meshes = true);
  /// From URDF/SRDF text (tests); `urdf_name` stands for the file in messages and relative
  /// mesh paths.
  static std::shared_ptr<const RobotModel> fromStrings(const std::string& urdf,
                                                       const std::string& srdf,
                                                       const ResourceResolver& resolver,
                                                       const std::string& urdf_name = "robot.urdf");

  const std::string& name() const { return name_; }
  const std::vector<LinkModel>& links() const { return links_; }
  const std::vector<JointModel>& joints() const { return joints_; }
  const LinkModel& link(int i) const { return links_[static_cast<std::size_t>(i)]; }
  const JointModel& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  /// Index of a link/joint by name, -1 when unknown.
  int linkIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;
  /// Throws InputError("robot NAME: unknown link 'x'") when unknown.
  int requireLink(const std::string& name) const;

  /// Number of variables (one per non-fixed joint, mimic joints included).
  int variableCount() const { return static_cast<int>(variable_joints_.size()); }
  /// The joint owning variable v.
  int variableJoint(int v) const { return variable_joints_[static_cast<std::size_t>(v)]; }
  const std::string& variableName(int v) const { return joint(variableJoint(v)).name; }
  /// Variable index of a joint name, -1 when unknown or fixed.
  int variableIndex(const std::string& joint_name) const;
  /// Default positions: 0 where within bounds, else the middle; then the SRDF's and the
  /// description's defaults.
  const std::vector<double>& defaultPositions() const { return default_positions_; }

  const std::vector<GroupModel>& groups() const { return groups_; }
  /// nullptr when unknown.
  const GroupModel* findGroup(const std::string& name) const;
  /// Throws InputError listing the known groups when unknown.
  const GroupModel& group(const std::string& name) const;
  const std::vector<GroupState>& groupStates() const { return group_states_; }
  const std::vector<EndEffector>& endEffectors() const { return end_effectors_; }
  const VirtualJoint& virtualJoint() const { return virtual_joint_; }

  /// True when the SRDF disables collision checking between the two links.
  bool collisionDisabled(int link_a, int link_b) const;
  const std::set<std::pair<int, int>>& disabledCollisions() const { return disabled_; }

  /// Kinematics solver settings per group, as read (kept for writing manifests).
  const std::map<std::string, std::map<std::string, std::string>>& kinematicsConfig() const {
    return kinematics_;
  }
  const RobotDescription& description() const { return description_; }

 private:
  RobotModel() = default;
  friend class RobotModelBuilder;

  std::string name_;
  std::vector<LinkModel> links_;    // topological order: parents first, root at 0
  std::vector<JointModel> joints_;  // joint i has child link i + 1
  std::vector<int> variable_joints_;
  std::vector<double> default_positions_;
  std::map<std::string, int> link_index_;
  std::map<std::string, int> joint_index_;
  std::vector<GroupModel> groups_;
  std::vector<GroupState> group_states_;
  std::vector<EndEffector> end_effectors_;
  VirtualJoint virtual_joint_;
  std::set<std::pair<int, int>> disabled_;  // (min, max) link index pairs
  std::map<std::string, std::map<std::string, std::string>> kinematics_;
  RobotDescription description_;
};

using RobotModelPtr = std::shared_ptr<const RobotModel>;

/// Loads a robot by the name of a built-in robot (`panda`), a robot description YAML, or a
/// URDF file (with an SRDF of the same stem beside it, if any). Throws InputError.
RobotModelPtr loadRobot(const std::string& robot, const ResourceResolver& resolver,
                        bool visual_meshes = true);

/// Names of the built-in robots (folders of assets/robots with a ROBOT.yaml).
std::vector<std::string> builtinRobots();

}  // namespace mbm
