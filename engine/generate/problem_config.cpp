#include "msg_yaml.h"

#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/problem_config.h>
#include <mbm/robot_model.h>
#include <mbm/yaml.h>

#include <yaml-cpp/yaml.h>

namespace mbm {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A pose written {position: [x, y, z], orientation: [x, y, z, w]}.
Pose readConfigPose(const Yaml& node) {
  if (!node.isMap()) node.failExpected("a pose {position: [x, y, z], orientation: [x, y, z, w]}");
  node.warnUnknownKeys({"position", "orientation", "ee_tip"});
  Pose p = Pose::Identity();
  const Yaml pos = node["position"], ori = node["orientation"];
  if (pos.defined()) {
    const auto v = pos.asDoubles(3);
    p.translation() = Vec3(v[0], v[1], v[2]);
  }
  if (ori.defined()) {
    const auto q = ori.asDoubles(4);
    if (q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0)  // the original's box_shadowhand.yaml has one
      warn(ori.file() + ": " + ori.field() + ": a zero quaternion; taken as the identity rotation");
    p.linear() = quatFromXYZW(q[0], q[1], q[2], q[3]).toRotationMatrix();
  }
  return p;
}

void emitConfigPose(YAML::Emitter& out, const Pose& p) {
  out << YAML::BeginMap;
  out << YAML::Key << "position" << YAML::Value;
  msg::emitVec3(out, p.translation());
  out << YAML::Key << "orientation" << YAML::Value;
  Quat q(p.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // the same rotation, written as the configs do
  msg::emitQuat(out, q);
}

// A file named by the config, as written and resolved.
void resolveField(const Yaml& doc, const char* key, const ResourceResolver& resolver, const std::filesystem::path& file,
                  std::string& uri, std::filesystem::path& resolved) {
  const Yaml node = doc.required(key, "a file path or package:// URI");
  uri = node.asString();
  std::vector<std::filesystem::path> tried;
  resolved = resolver.tryResolve(uri, file, &tried);
  if (resolved.empty()) {
    std::string places;
    for (const auto& t : tried) places += (places.empty() ? "" : ", ") + t.string();
    node.fail("cannot find '" + uri + "'" + (places.empty() ? "" : " (tried " + places + ")"));
  }
}

// A path as the manifest writes it: URIs kept, other paths as portablePath().
std::string portable(const std::string& uri, const std::filesystem::path& resolved) {
  if (uri.rfind("package://", 0) == 0 || uri.rfind("file://", 0) == 0) return uri;
  if (resolved.empty()) return uri;  // a built-in robot name
  return portablePath(resolved);
}

}  // namespace

std::string portablePath(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const fs::path abs = fs::absolute(file).lexically_normal();
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(builtinAssetsDir().parent_path(), ec);
  const fs::path real = fs::weakly_canonical(abs, ec);
  if (!root.empty() && !real.empty()) {
    const fs::path rel = real.lexically_relative(root);
    if (!rel.empty() && *rel.begin() != ".." && (*rel.begin() == "assets" || *rel.begin() == "configs"))
      return "package://mbm/" + rel.generic_string();
  }
  return abs.string();
}

ProblemConfig loadProblemConfig(const std::filesystem::path& file, const ResourceResolver& resolver,
                                const std::string& robot_override) {
  const Yaml doc = Yaml::loadFile(file);
  if (!doc.isMap()) doc.failExpected("a problem config (a map with robot_description, scene, queries, ...)");
  doc.warnUnknownKeys({"robot_description", "ompl_config", "scene", "queries", "variation", "sensors",
                       "planning_group", "samples", "base_offset", "ee_offset", "ee_dependency", "ik_approximate",
                       "compat", "mbm"});
  ProblemConfig c;
  c.file = file;
  if (!robot_override.empty()) {
    c.robot_description = robot_override;
    const std::filesystem::path p(robot_override);
    const auto builtin = builtinRobots();
    const bool is_builtin = std::find(builtin.begin(), builtin.end(), robot_override) != builtin.end();
    if (!is_builtin) c.robot_file = resolver.resolve(robot_override);
  } else {
    resolveField(doc, "robot_description", resolver, file, c.robot_description, c.robot_file);
  }
  resolveField(doc, "ompl_config", resolver, file, c.ompl_config, c.ompl_file);
  resolveField(doc, "scene", resolver, file, c.scene, c.scene_file);
  if (endsWith(c.scene, ".urdf")) c.scene_is_urdf = true;
  else if (!endsWith(c.scene, ".yaml") && !endsWith(c.scene, ".yml"))
    doc["scene"].fail("expected a scene .yaml or a scene .urdf, got '" + c.scene + "'");
  resolveField(doc, "queries", resolver, file, c.queries, c.queries_file);
  resolveField(doc, "variation", resolver, file, c.variation, c.variation_file);
  resolveField(doc, "sensors", resolver, file, c.sensors, c.sensors_file);
  Yaml::loadFile(c.sensors_file);  // read and kept: it must at least parse

  c.planning_group = doc.required("planning_group", "a group name").asString();
  const Yaml samples = doc.required("samples", "a number of problems");
  c.samples = samples.asInt();
  if (c.samples <= 0) samples.fail("expected a positive number of problems, got " + std::to_string(c.samples));
  c.base_offset = readConfigPose(doc.required("base_offset", "a pose {position, orientation}"));

  const Yaml ee = doc.required("ee_offset", "a pose, or a list of poses with ee_tip");
  if (ee.isSequence()) {
    c.ee_offset_list = true;
    if (ee.size() == 0) ee.fail("expected at least one end-effector offset");
    for (std::size_t i = 0; i < ee.size(); ++i) {
      EeOffset o;
      o.offset = readConfigPose(ee[i]);
      o.tip = ee[i].required("ee_tip", "the tip link of this end-effector").asString();
      c.ee_offsets.push_back(o);
    }
    c.ee_dependency = doc.required("ee_dependency", "true or false (ee_offset is a list)").asBool();
  } else {
    c.ee_offsets.push_back({readConfigPose(ee), ""});
    c.ee_dependency = doc["ee_dependency"].asBool(false);
  }

  if (const Yaml a = doc["ik_approximate"]; a.defined()) {
    c.ik_approximate = a.asDouble();
    if (!(*c.ik_approximate >= 0)) a.fail("expected a distance >= 0 (m + rad per end-effector)");
  }

  if (const Yaml a = doc["compat"]; a.defined()) {
    c.compat = a.asString();
    if (c.compat == "mbm") c.compat.clear();
    else if (c.compat != "original" && c.compat != "original-code")
      a.fail("expected \"original\", \"original-code\" or \"mbm\", got '" + c.compat + "'");
  }

  const Yaml m = doc["mbm"];
  if (m.defined()) {
    m.warnUnknownKeys({"version", "source_config", "robot", "robot_name", "seed", "samples", "verify", "planner",
                       "planner_timeout", "max_tries", "sensed", "split"});
    GenerationRecord& r = c.generation;
    r.present = true;
    r.version = m["version"].asString("");
    r.source_config = m["source_config"].asString("");
    r.robot = m["robot"].asString("");
    r.robot_name = m["robot_name"].asString("");
    r.seed = m.required("seed", "the generation seed").asUInt64();
    r.samples = m["samples"].asInt(0);
    r.verify = m["verify"].asBool(true);
    r.planner = m["planner"].asString("");
    r.planner_timeout = m["planner_timeout"].asDouble(0.0);
    r.max_tries = m["max_tries"].asInt(0);
    r.sensed = m["sensed"].asBool(false);
    if (m["split"].defined()) r.split = splitsText(parseSplits(m["split"].asString(), file.string() + ": mbm.split"));
  }
  return c;
}

std::string problemConfigToYaml(const ProblemConfig& c, const GenerationRecord& r) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  auto field = [&](const char* key, const std::string& uri, const std::filesystem::path& resolved) {
    out << YAML::Key << key << YAML::Value;
    msg::emitString(out, portable(uri, resolved));
  };
  field("robot_description", c.robot_description, c.robot_file);
  field("ompl_config", c.ompl_config, c.ompl_file);
  field("scene", c.scene, c.scene_file);
  field("queries", c.queries, c.queries_file);
  field("variation", c.variation, c.variation_file);
  field("sensors", c.sensors, c.sensors_file);
  out << YAML::Key << "planning_group" << YAML::Value;
  msg::emitString(out, c.planning_group);
  out << YAML::Key << "samples" << YAML::Value << c.samples;
  out << YAML::Key << "base_offset" << YAML::Value;
  emitConfigPose(out, c.base_offset);
  out << YAML::EndMap;
  out << YAML::Key << "ee_offset" << YAML::Value;
  if (c.ee_offset_list) {
    out << YAML::BeginSeq;
    for (const EeOffset& o : c.ee_offsets) {
      emitConfigPose(out, o.offset);
      out << YAML::Key << "ee_tip" << YAML::Value;
      msg::emitString(out, o.tip);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  } else {
    emitConfigPose(out, c.ee_offsets.front().offset);
    out << YAML::EndMap;
  }
  out << YAML::Key << "ee_dependency" << YAML::Value << c.ee_dependency;
  if (c.ik_approximate) {
    out << YAML::Key << "ik_approximate" << YAML::Value;
    msg::emitDouble(out, *c.ik_approximate);
  }
  if (!c.compat.empty()) {
    out << YAML::Key << "compat" << YAML::Value;
    msg::emitString(out, c.compat);
  }
  out << YAML::Key << "mbm" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "version" << YAML::Value;
  msg::emitString(out, r.version);
  out << YAML::Key << "source_config" << YAML::Value;
  msg::emitString(out, r.source_config);
  out << YAML::Key << "robot" << YAML::Value;
  msg::emitString(out, r.robot);
  out << YAML::Key << "robot_name" << YAML::Value;
  msg::emitString(out, r.robot_name);
  out << YAML::Key << "seed" << YAML::Value << r.seed;
  out << YAML::Key << "samples" << YAML::Value << r.samples;
  out << YAML::Key << "verify" << YAML::Value << r.verify;
  out << YAML::Key << "planner" << YAML::Value;
  msg::emitString(out, r.planner);
  out << YAML::Key << "planner_timeout" << YAML::Value;
  msg::emitDouble(out, r.planner_timeout);
  out << YAML::Key << "max_tries" << YAML::Value << r.max_tries;
  if (r.sensed) out << YAML::Key << "sensed" << YAML::Value << true;
  if (!r.split.empty()) {
    out << YAML::Key << "split" << YAML::Value;
    msg::emitString(out, r.split);
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  return msg::finish(out);
}

std::string datasetRobot(const std::filesystem::path& dir, const std::string& given, const ResourceResolver& resolver,
                         const std::string& field) {
  if (!given.empty()) return given;
  const auto m = loadDatasetManifest(dir, resolver);
  if (!m) throw InputError(field, "", "required: " + dir.string() + " has no config.yaml naming its robot");
  return m->robot;
}

std::optional<DatasetManifest> loadDatasetManifest(const std::filesystem::path& dir, const ResourceResolver& resolver) {
  const std::filesystem::path file = dir / "config.yaml";
  if (!std::filesystem::exists(file)) return std::nullopt;
  const Yaml doc = Yaml::loadFile(file);
  if (!doc.isMap()) doc.failExpected("a dataset manifest (a problem config)");
  DatasetManifest m;
  m.file = file;
  const Yaml robot = doc["mbm"].defined() ? doc["mbm"]["robot"] : Yaml();
  if (robot.defined() && !robot.asString().empty()) {
    m.robot = robot.asString();
    if (m.robot.find("://") != std::string::npos) m.robot = resolver.resolve(m.robot, file).string();
  } else {
    const std::string uri = doc.required("robot_description", "a robot description file").asString();
    m.robot = resolver.resolve(uri, file).string();
  }
  if (doc["ompl_config"].defined()) {
    m.ompl_file = resolver.tryResolve(doc["ompl_config"].asString(), file);
    if (m.ompl_file.empty())
      warn(file.string() + ": ompl_config: cannot find '" + doc["ompl_config"].asString() +
           "'; planner configs of the dataset are not available");
  }
  if (doc["mbm"].defined()) {
    m.planner = doc["mbm"]["planner"].asString("");
    m.samples = doc["mbm"]["samples"].asInt(0);
    if (doc["mbm"]["split"].defined())
      m.split = parseSplits(doc["mbm"]["split"].asString(), file.string() + ": mbm.split");
  }
  return m;
}

}  // namespace mbm
