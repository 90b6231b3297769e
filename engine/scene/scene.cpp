// PlanningScene YAML (moveit_msgs/PlanningScene as robowflex writes it) and the small
// lookups of scene.h.
#include "msg_yaml.h"

#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/scene.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <set>

namespace mbm {

std::optional<double> RobotStateMsg::position(const std::string& joint) const {
  const auto it = std::find(joint_names.begin(), joint_names.end(), joint);
  if (it == joint_names.end()) return std::nullopt;
  const auto i = static_cast<std::size_t>(it - joint_names.begin());
  if (i >= joint_positions.size()) return std::nullopt;
  return joint_positions[i];
}

std::optional<bool> AllowedCollisionMatrix::allowed(const std::string& a,
                                                    const std::string& b) const {
  const auto ia = std::find(names.begin(), names.end(), a);
  const auto ib = std::find(names.begin(), names.end(), b);
  if (ia != names.end() && ib != names.end()) {
    auto i = static_cast<std::size_t>(ia - names.begin());
    auto j = static_cast<std::size_t>(ib - names.begin());
    // MoveIt builds its matrix from the message's upper triangle; do the same, so that an
    // asymmetric file means what it means there.
    if (i > j) std::swap(i, j);
    if (i < entries.size() && j < entries[i].size()) return entries[i][j];
  }
  std::optional<bool> result;
  for (const std::string* name : {&a, &b}) {
    const auto it = std::find(default_names.begin(), default_names.end(), *name);
    if (it == default_names.end()) continue;
    const auto k = static_cast<std::size_t>(it - default_names.begin());
    if (k < default_values.size()) result = result.value_or(false) || default_values[k];
  }
  return result;
}

const ObjectColor* PlanningScene::findColor(const std::string& id) const {
  for (const auto& c : object_colors)
    if (c.id == id) return &c;
  return nullptr;
}

const CollisionObject* PlanningScene::findObject(const std::string& id) const {
  for (const auto& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

namespace {

AllowedCollisionMatrix readAcm(const Yaml& node) {
  AllowedCollisionMatrix acm;
  if (!node.defined()) return acm;
  if (!node.isMap()) node.failExpected("a map with entry_names and entry_values");
  node.warnUnknownKeys(
      {"entry_names", "entry_values", "default_entry_names", "default_entry_values"});
  if (node["entry_names"].defined()) acm.names = node["entry_names"].asStrings();
  const std::size_t n = acm.names.size();
  const Yaml rows = node["entry_values"];
  if (rows.size() != n)
    rows.fail("expected a square matrix of " + std::to_string(n) +
              " rows (one per entry_names), got " + std::to_string(rows.size()) + " rows");
  for (std::size_t i = 0; i < n; ++i) {
    Yaml row = rows[i];
    if (row.isMap()) {  // moveit_msgs/AllowedCollisionEntry as a message: {enabled: [...]}
      row.warnUnknownKeys({"enabled"});
      row = row.required("enabled", "a list of true/false");
    }
    if (!row.isSequence()) row.failExpected("a list of " + std::to_string(n) + " true/false");
    if (row.size() != n)
      row.fail("expected " + std::to_string(n) + " values (one per entry_names), got " +
               std::to_string(row.size()));
    std::vector<bool> values;
    for (std::size_t j = 0; j < n; ++j) values.push_back(row[j].asBool());
    acm.entries.push_back(std::move(values));
  }
  if (node["default_entry_names"].defined())
    acm.default_names = node["default_entry_names"].asStrings();
  const Yaml defaults = node["default_entry_values"];
  for (std::size_t i = 0; i < defaults.size(); ++i) acm.default_values.push_back(defaults[i].asBool());
  if (acm.default_values.size() != acm.default_names.size())
    defaults.fail("expected " + std::to_string(acm.default_names.size()) +
                  " values (one per default_entry_names), got " +
                  std::to_string(acm.default_values.size()));
  return acm;
}

std::vector<FixedFrameTransform> readFixedFrames(const Yaml& node) {
  std::vector<FixedFrameTransform> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const Yaml t = node[i];
    if (!t.isMap()) t.failExpected("a transform {header, child_frame_id, transform}");
    t.warnUnknownKeys({"header", "child_frame_id", "transform"});
    FixedFrameTransform f;
    f.parent_frame = msg::readFrameId(t);
    f.child_frame = t["child_frame_id"].asString("");
    if (t["transform"].defined()) f.transform = msg::readTransform(t["transform"]);
    out.push_back(std::move(f));
  }
  return out;
}

void warnIgnored(const Yaml& node, const std::string& why) {
  warnOnce(node.file() + "#" + node.field(), node.file() + ": " + node.field() + ": " + why);
}

}  // namespace

PlanningScene parsePlanningScene(const std::string& text, const std::string& name,
                                 const ResourceResolver& resolver) {
  const Yaml root = Yaml::loadString(text, name);
  if (!root.isMap()) root.failExpected("a planning scene (a map)");
  root.warnUnknownKeys({"name", "robot_model_name", "robot_state", "fixed_frame_transforms",
                        "allowed_collision_matrix", "world", "is_diff", "link_padding",
                        "link_scale", "object_colors"});
  const msg::ReadContext ctx{resolver, name};
  PlanningScene scene;
  scene.name = root["name"].asString("");
  scene.robot_model_name = root["robot_model_name"].asString("");
  scene.robot_state = msg::readRobotState(root["robot_state"], ctx);
  scene.fixed_frame_transforms = readFixedFrames(root["fixed_frame_transforms"]);
  scene.acm = readAcm(root["allowed_collision_matrix"]);
  for (const char* key : {"link_padding", "link_scale"})
    if (root[key].size() > 0) warnIgnored(root[key], "not supported yet, ignored");
  // Colours do not change collisions; the renderer draws with them.
  const Yaml colors = root["object_colors"];
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const Yaml c = colors[i];
    c.warnUnknownKeys({"id", "color"});
    ObjectColor oc;
    oc.id = c["id"].asString();
    const Yaml rgba = c["color"];
    if (!rgba.isMap()) rgba.failExpected("a colour {r, g, b, a}");
    rgba.warnUnknownKeys({"r", "g", "b", "a"});
    const char* keys[] = {"r", "g", "b", "a"};
    for (int k = 0; k < 4; ++k) {
      const double v = rgba[keys[k]].asDouble(k == 3 ? 1.0 : 0.0);
      if (!(v >= 0.0 && v <= 1.0)) rgba[keys[k]].failExpected("a number in [0, 1]");
      oc.rgba[static_cast<std::size_t>(k)] = v;
    }
    scene.object_colors.push_back(std::move(oc));
  }

  if (const Yaml world = root["world"]; world.defined()) {
    if (!world.isMap()) world.failExpected("a map with collision_objects and octomap");
    world.warnUnknownKeys({"collision_objects", "octomap"});
    if (const Yaml octomap = world["octomap"]; octomap.defined())
      scene.octomap = msg::readOctomapWithPose(octomap);
    const Yaml objects = world["collision_objects"];
    std::set<std::string> ids;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      CollisionObject o = msg::readCollisionObject(objects[i], ctx);
      if (!ids.insert(o.id).second)
        objects[i]["id"].fail("object '" + o.id + "' appears twice in world.collision_objects");
      scene.objects.push_back(std::move(o));
    }
  }
  scene.is_diff = root["is_diff"].asBool(false);
  return scene;
}

PlanningScene loadPlanningScene(const std::filesystem::path& file,
                                const ResourceResolver& resolver) {
  return parsePlanningScene(readTextFile(file), file.string(), resolver);
}

std::string planningSceneToYaml(const PlanningScene& scene) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value;
  msg::emitString(out, scene.name);
  out << YAML::Key << "robot_state" << YAML::Value;
  msg::emitRobotState(out, scene.robot_state);
  out << YAML::Key << "robot_model_name" << YAML::Value;
  msg::emitString(out, scene.robot_model_name);
  out << YAML::Key << "fixed_frame_transforms" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : scene.fixed_frame_transforms) {
    out << YAML::BeginMap;
    msg::emitHeader(out, f.parent_frame);
    out << YAML::Key << "child_frame_id" << YAML::Value;
    msg::emitString(out, f.child_frame);
    out << YAML::Key << "transform" << YAML::Value;
    msg::emitTransform(out, f.transform);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  const auto& acm = scene.acm;
  MBM_ASSERT(acm.entries.size() == acm.names.size());
  MBM_ASSERT(acm.default_values.size() == acm.default_names.size());
  out << YAML::Key << "allowed_collision_matrix" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "entry_names" << YAML::Value;
  msg::emitStrings(out, acm.names);
  out << YAML::Key << "entry_values" << YAML::Value << YAML::BeginSeq;
  for (const auto& row : acm.entries) {
    out << YAML::Flow << YAML::BeginSeq;
    for (bool v : row) out << v;
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
  if (!acm.default_names.empty()) {
    out << YAML::Key << "default_entry_names" << YAML::Value;
    msg::emitStrings(out, acm.default_names);
    out << YAML::Key << "default_entry_values" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (bool v : acm.default_values) out << v;
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;

  // As robowflex: collision_objects and octomap each only when there is something in it.
  const bool octomap = scene.octomap && scene.octomap->tree && scene.octomap->tree->size() > 0;
  if (!scene.objects.empty() || octomap) {
    out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
    if (!scene.objects.empty()) {
      out << YAML::Key << "collision_objects" << YAML::Value << YAML::BeginSeq;
      for (const auto& o : scene.objects) msg::emitCollisionObject(out, o);
      out << YAML::EndSeq;
    }
    if (octomap) {
      out << YAML::Key << "octomap" << YAML::Value;
      msg::emitOctomapWithPose(out, *scene.octomap);
    }
    out << YAML::EndMap;
  }
  if (!scene.object_colors.empty()) {
    out << YAML::Key << "object_colors" << YAML::Value << YAML::BeginSeq;
    for (const auto& c : scene.object_colors) {
      out << YAML::BeginMap << YAML::Key << "id" << YAML::Value;
      msg::emitString(out, c.id);
      out << YAML::Key << "color" << YAML::Value << YAML::Flow << YAML::BeginMap;
      const char* keys[] = {"r", "g", "b", "a"};
      for (int k = 0; k < 4; ++k)
      {
        out << YAML::Key << keys[k] << YAML::Value;
        msg::emitDouble(out, c.rgba[static_cast<std::size_t>(k)]);
      }
      out << YAML::EndMap << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (scene.is_diff) out << YAML::Key << "is_diff" << YAML::Value << true;
  out << YAML::EndMap;
  return msg::finish(out);
}

void savePlanningScene(const PlanningScene& scene, const std::filesystem::path& file) {
  writeFileAtomic(file, planningSceneToYaml(scene));
}

}  // namespace mbm
