// MotionPlanRequest YAML (moveit_msgs/MotionPlanRequest as robowflex writes it).
#include "msg_yaml.h"

#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/request.h>

#include <algorithm>

namespace mbm {

namespace {

void warnIgnored(const Yaml& node, const std::string& why) {
  warnOnce(node.file() + "#" + node.field(), node.file() + ": " + node.field() + ": " + why);
}

double readWeight(const Yaml& node) { return node.defined() ? msg::readFinite(node) : 1.0; }
double readOptional(const Yaml& node) { return node.defined() ? msg::readFinite(node) : 0.0; }

JointConstraint readJointConstraint(const Yaml& node) {
  if (!node.isMap()) node.failExpected("a joint constraint (a map with joint_name and position)");
  node.warnUnknownKeys({"joint_name", "position", "tolerance_above", "tolerance_below", "weight"});
  JointConstraint c;
  c.joint_name = node.required("joint_name", "a joint name").asString();
  c.position = msg::readFinite(node.required("position", "a number"));
  // A missing tolerance is 0, the message default; MoveIt then checks with machine epsilon.
  c.tolerance_above = readOptional(node["tolerance_above"]);
  c.tolerance_below = readOptional(node["tolerance_below"]);
  for (const char* key : {"tolerance_above", "tolerance_below"})
    if (readOptional(node[key]) < 0) node[key].failExpected("a tolerance >= 0");
  c.weight = readWeight(node["weight"]);
  return c;
}

PositionConstraint readPositionConstraint(const Yaml& node, const msg::ReadContext& ctx) {
  if (!node.isMap()) node.failExpected("a position constraint (a map)");
  node.warnUnknownKeys(
      {"header", "link_name", "target_point_offset", "constraint_region", "weight"});
  PositionConstraint c;
  c.frame_id = msg::readFrameId(node);
  c.link_name = node["link_name"].asString("");
  if (node["target_point_offset"].defined())
    c.target_point_offset = msg::readVec3(node["target_point_offset"]);
  if (const Yaml region = node["constraint_region"]; region.defined()) {
    if (!region.isMap()) region.failExpected("a bounding volume (a map with primitives)");
    region.warnUnknownKeys({"primitives", "primitive_poses", "meshes", "mesh_poses"});
    msg::readShapes(region, ctx, false, c.region, c.region_poses);
  }
  c.weight = readWeight(node["weight"]);
  return c;
}

OrientationConstraint readOrientationConstraint(const Yaml& node) {
  if (!node.isMap()) node.failExpected("an orientation constraint (a map)");
  node.warnUnknownKeys({"header", "orientation", "link_name", "absolute_x_axis_tolerance",
                        "absolute_y_axis_tolerance", "absolute_z_axis_tolerance",
                        "parameterization", "weight"});
  OrientationConstraint c;
  c.frame_id = msg::readFrameId(node);
  c.link_name = node["link_name"].asString("");
  if (node["orientation"].defined()) c.orientation = msg::readQuat(node["orientation"]);
  c.absolute_x_axis_tolerance = readOptional(node["absolute_x_axis_tolerance"]);
  c.absolute_y_axis_tolerance = readOptional(node["absolute_y_axis_tolerance"]);
  c.absolute_z_axis_tolerance = readOptional(node["absolute_z_axis_tolerance"]);
  if (const Yaml p = node["parameterization"]; p.defined()) {
    c.parameterization = p.asInt();
    if (c.parameterization != 0 && c.parameterization != 1)
      p.failExpected("0 (XYZ Euler angles) or 1 (rotation vector)");
  }
  c.weight = readWeight(node["weight"]);
  return c;
}

Constraints readConstraints(const Yaml& node, const msg::ReadContext& ctx) {
  Constraints c;
  if (!node.defined()) return c;
  if (!node.isMap()) node.failExpected("constraints (a map)");
  node.warnUnknownKeys({"name", "joint_constraints", "position_constraints",
                        "orientation_constraints", "visibility_constraints"});
  c.name = node["name"].asString("");
  const Yaml joints = node["joint_constraints"];
  for (std::size_t i = 0; i < joints.size(); ++i)
    c.joint_constraints.push_back(readJointConstraint(joints[i]));
  const Yaml positions = node["position_constraints"];
  for (std::size_t i = 0; i < positions.size(); ++i)
    c.position_constraints.push_back(readPositionConstraint(positions[i], ctx));
  const Yaml orientations = node["orientation_constraints"];
  for (std::size_t i = 0; i < orientations.size(); ++i)
    c.orientation_constraints.push_back(readOrientationConstraint(orientations[i]));
  if (node["visibility_constraints"].size() > 0)
    warnIgnored(node["visibility_constraints"], "visibility constraints are not supported, ignored");
  return c;
}

void emitConstraints(YAML::Emitter& out, const Constraints& c) {
  out << YAML::BeginMap;
  if (!c.name.empty()) {
    out << YAML::Key << "name" << YAML::Value;
    msg::emitString(out, c.name);
  }
  // Optional fields are written when they differ from the message default, as robowflex does.
  if (!c.joint_constraints.empty()) {
    out << YAML::Key << "joint_constraints" << YAML::Value << YAML::BeginSeq;
    for (const auto& j : c.joint_constraints) {
      out << YAML::BeginMap;
      out << YAML::Key << "joint_name" << YAML::Value;
      msg::emitString(out, j.joint_name);
      out << YAML::Key << "position" << YAML::Value;
      msg::emitDouble(out, j.position);
      if (j.tolerance_above != 0) {
        out << YAML::Key << "tolerance_above" << YAML::Value;
        msg::emitDouble(out, j.tolerance_above);
      }
      if (j.tolerance_below != 0) {
        out << YAML::Key << "tolerance_below" << YAML::Value;
        msg::emitDouble(out, j.tolerance_below);
      }
      if (j.weight != 1) {
        out << YAML::Key << "weight" << YAML::Value;
        msg::emitDouble(out, j.weight);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!c.position_constraints.empty()) {
    out << YAML::Key << "position_constraints" << YAML::Value << YAML::BeginSeq;
    for (const auto& p : c.position_constraints) {
      out << YAML::BeginMap;
      msg::emitHeader(out, p.frame_id);
      out << YAML::Key << "link_name" << YAML::Value;
      msg::emitString(out, p.link_name);
      if (p.target_point_offset != Vec3::Zero()) {
        out << YAML::Key << "target_point_offset" << YAML::Value;
        msg::emitVec3(out, p.target_point_offset);
      }
      // robowflex requires constraint_region, so it is written even when empty.
      out << YAML::Key << "constraint_region" << YAML::Value << YAML::BeginMap;
      msg::emitShapes(out, p.region, p.region_poses);
      out << YAML::EndMap;
      if (p.weight != 1) {
        out << YAML::Key << "weight" << YAML::Value;
        msg::emitDouble(out, p.weight);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!c.orientation_constraints.empty()) {
    out << YAML::Key << "orientation_constraints" << YAML::Value << YAML::BeginSeq;
    for (const auto& o : c.orientation_constraints) {
      out << YAML::BeginMap;
      msg::emitHeader(out, o.frame_id);
      out << YAML::Key << "orientation" << YAML::Value;
      msg::emitQuat(out, o.orientation);
      out << YAML::Key << "link_name" << YAML::Value;
      msg::emitString(out, o.link_name);
      out << YAML::Key << "absolute_x_axis_tolerance" << YAML::Value;
      msg::emitDouble(out, o.absolute_x_axis_tolerance);
      out << YAML::Key << "absolute_y_axis_tolerance" << YAML::Value;
      msg::emitDouble(out, o.absolute_y_axis_tolerance);
      out << YAML::Key << "absolute_z_axis_tolerance" << YAML::Value;
      msg::emitDouble(out, o.absolute_z_axis_tolerance);
      if (o.parameterization != 0)
        out << YAML::Key << "parameterization" << YAML::Value << o.parameterization;
      if (o.weight != 1) {
        out << YAML::Key << "weight" << YAML::Value;
        msg::emitDouble(out, o.weight);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

}  // namespace

MotionPlanRequest parseMotionPlanRequest(const std::string& text, const std::string& name,
                                         const ResourceResolver& resolver) {
  const Yaml root = Yaml::loadString(text, name);
  if (!root.isMap()) root.failExpected("a motion plan request (a map)");
  root.warnUnknownKeys({"workspace_parameters", "start_state", "goal_constraints",
                        "path_constraints", "trajectory_constraints", "reference_trajectories",
                        "pipeline_id", "planner_id", "group_name", "num_planning_attempts",
                        "allowed_planning_time", "max_velocity_scaling_factor",
                        "max_acceleration_scaling_factor"});
  const msg::ReadContext ctx{resolver, name};
  MotionPlanRequest r;

  if (const Yaml ws = root["workspace_parameters"]; ws.defined()) {
    if (!ws.isMap()) ws.failExpected("a map with min_corner and max_corner");
    ws.warnUnknownKeys({"header", "min_corner", "max_corner"});
    r.workspace.frame_id = msg::readFrameId(ws);
    if (ws["min_corner"].defined()) r.workspace.min_corner = msg::readVec3(ws["min_corner"]);
    if (ws["max_corner"].defined()) r.workspace.max_corner = msg::readVec3(ws["max_corner"]);
  }
  r.start_state = msg::readRobotState(root["start_state"], ctx);
  const Yaml goals = root["goal_constraints"];
  for (std::size_t i = 0; i < goals.size(); ++i)
    r.goal_constraints.push_back(readConstraints(goals[i], ctx));
  r.path_constraints = readConstraints(root["path_constraints"], ctx);
  if (const Yaml tc = root["trajectory_constraints"]; tc.defined()) {
    if (!tc.isMap()) tc.failExpected("a map with constraints");
    if (tc["constraints"].size() > 0)
      warnIgnored(tc, "trajectory constraints are not supported, ignored");
  }
  if (root["reference_trajectories"].size() > 0)
    warnIgnored(root["reference_trajectories"], "reference trajectories are not supported, ignored");

  r.pipeline_id = root["pipeline_id"].asString("");
  r.planner_id = root["planner_id"].asString("");
  const Yaml group = root.required("group_name", "a planning group name");
  r.group_name = group.asString();
  if (r.group_name.empty()) group.fail("must not be empty");
  if (const Yaml n = root["num_planning_attempts"]; n.defined()) {
    r.num_planning_attempts = n.asInt();
    if (r.num_planning_attempts < 0) n.failExpected("a count of at least 0");
  }
  if (const Yaml t = root["allowed_planning_time"]; t.defined()) {
    r.allowed_planning_time = msg::readFinite(t);
    if (r.allowed_planning_time < 0) t.failExpected("a time of at least 0 seconds");
  }
  if (const Yaml v = root["max_velocity_scaling_factor"]; v.defined())
    r.max_velocity_scaling_factor = msg::readFinite(v);
  if (const Yaml a = root["max_acceleration_scaling_factor"]; a.defined())
    r.max_acceleration_scaling_factor = msg::readFinite(a);
  return r;
}

MotionPlanRequest loadMotionPlanRequest(const std::filesystem::path& file,
                                        const ResourceResolver& resolver) {
  return parseMotionPlanRequest(readTextFile(file), file.string(), resolver);
}

std::string motionPlanRequestToYaml(const MotionPlanRequest& request) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "workspace_parameters" << YAML::Value << YAML::BeginMap;
  msg::emitHeader(out, request.workspace.frame_id);
  out << YAML::Key << "min_corner" << YAML::Value;
  msg::emitVec3(out, request.workspace.min_corner);
  out << YAML::Key << "max_corner" << YAML::Value;
  msg::emitVec3(out, request.workspace.max_corner);
  out << YAML::EndMap;

  out << YAML::Key << "start_state" << YAML::Value;
  msg::emitRobotState(out, request.start_state);
  if (!request.goal_constraints.empty()) {
    out << YAML::Key << "goal_constraints" << YAML::Value << YAML::BeginSeq;
    for (const auto& g : request.goal_constraints) emitConstraints(out, g);
    out << YAML::EndSeq;
  }
  if (!request.path_constraints.empty() || !request.path_constraints.name.empty()) {
    out << YAML::Key << "path_constraints" << YAML::Value;
    emitConstraints(out, request.path_constraints);
  }
  if (!request.pipeline_id.empty()) {
    out << YAML::Key << "pipeline_id" << YAML::Value;
    msg::emitString(out, request.pipeline_id);
  }
  if (!request.planner_id.empty()) {
    out << YAML::Key << "planner_id" << YAML::Value;
    msg::emitString(out, request.planner_id);
  }
  out << YAML::Key << "group_name" << YAML::Value;
  msg::emitString(out, request.group_name);
  out << YAML::Key << "num_planning_attempts" << YAML::Value << request.num_planning_attempts;
  out << YAML::Key << "allowed_planning_time" << YAML::Value;
  msg::emitDouble(out, request.allowed_planning_time);
  out << YAML::Key << "max_velocity_scaling_factor" << YAML::Value;
  msg::emitDouble(out, request.max_velocity_scaling_factor);
  out << YAML::Key << "max_acceleration_scaling_factor" << YAML::Value;
  msg::emitDouble(out, request.max_acceleration_scaling_factor);
  out << YAML::EndMap;
  return msg::finish(out);
}

void saveMotionPlanRequest(const MotionPlanRequest& request, const std::filesystem::path& file) {
  writeFileAtomic(file, motionPlanRequestToYaml(request));
}

PlanningScene withStartAttachments(const PlanningScene& scene, const MotionPlanRequest& request) {
  if (request.start_state.attached.empty()) return scene;
  PlanningScene out = scene;
  for (const AttachedObject& a : request.start_state.attached) {
    AttachedObject att = a;
    auto it = std::find_if(out.objects.begin(), out.objects.end(),
                           [&](const CollisionObject& o) { return o.id == a.object.id; });
    if (it != out.objects.end()) {
      // As MoveIt does: an attached object without shapes takes the world object's.
      if (att.object.shapes.empty()) att.object = *it;
      out.objects.erase(it);
    }
    auto& list = out.robot_state.attached;
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](const AttachedObject& o) { return o.object.id == a.object.id; }),
               list.end());
    list.push_back(std::move(att));
  }
  return out;
}

}  // namespace mbm
