// The editor's document: loading, edits as snapshots on an undo stack, saving what changed.
#include "editor_detail.h"

#include <mbm/editor_document.h>
#include <mbm/error.h>
#include <mbm/paths.h>
#include <mbm/robot_model.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace fs = std::filesystem;

namespace mbm {

using editor::samePose;

namespace {

bool isPackageUri(const std::string& s) { return s.rfind("package://", 0) == 0; }

// How a config written elsewhere names a file the document keeps where it is: a package:// URI
// as written, anything else by its absolute path.
std::string keptReference(const std::string& uri, const fs::path& resolved) {
  if (isPackageUri(uri) || resolved.empty()) return uri;
  return fs::absolute(resolved).lexically_normal().string();
}

std::string number(std::size_t i) { return std::to_string(i); }

void checkPose(const Pose& p, const std::string& where, const std::string& field) {
  if (!p.matrix().allFinite()) throw InputError(where, field, "expected a pose of finite numbers");
}

// Dimensions of a shape type, as shape_msgs/SolidPrimitive has them (a mesh: its scale).
void checkDimensions(Shape::Type type, const std::vector<double>& d, const std::string& where,
                     const std::string& field) {
  std::size_t n = 0;
  switch (type) {
    case Shape::Type::Box: n = 3; break;
    case Shape::Type::Sphere: n = 1; break;
    case Shape::Type::Cylinder:
    case Shape::Type::Cone: n = 2; break;
    case Shape::Type::Mesh: n = 3; break;
    case Shape::Type::Plane: throw InputError(where, field, "a plane has no dimensions");
  }
  if (d.size() != n)
    throw InputError(where, field,
                     to_string(type) + " needs " + number(n) + (n == 1 ? " number" : " numbers") + ", got " +
                         number(d.size()));
  for (double v : d)
    if (!(std::isfinite(v) && v > 0))
      throw InputError(where, field, to_string(type) + " dimensions must be positive, got " + std::to_string(v));
}

void checkShape(const Shape& s, const std::string& where) {
  if (s.type == Shape::Type::Plane) throw InputError(where, "", "expected a box, sphere, cylinder, cone or mesh, got a plane");
  if (s.type == Shape::Type::Mesh) {
    if (!s.mesh) throw InputError(where, "", "a mesh shape needs its triangles (loadMeshFile)");
    checkDimensions(s.type, {s.mesh_scale.x(), s.mesh_scale.y(), s.mesh_scale.z()}, where, "scale");
    return;
  }
  checkDimensions(s.type, s.dimensions, where, "dimensions");
}

void checkTolerance(const Vec3& t, const std::string& where, const std::string& field) {
  for (int k = 0; k < 3; ++k)
    if (!(std::isfinite(t[k]) && t[k] >= 0))
      throw InputError(where, field, "expected tolerances >= 0, got " + std::to_string(t[k]));
}

void checkQuery(const ObjectQuery& q, const std::string& where, const std::string& field) {
  if (q.object.empty()) throw InputError(where, field, "a query needs an object id");
  checkPose(q.offset, where, field + ".offset");
  checkTolerance(q.position_tolerance, where, field + ".position_tol");
  checkTolerance(q.orientation_tolerance, where, field + ".orientation_tol");
}

void checkVariation(const Variation& v, const std::string& where, const std::string& field) {
  if (v.names.empty()) throw InputError(where, field + ".names", "expected at least one object id or \"World\"");
  for (const auto& n : v.names)
    if (n.empty()) throw InputError(where, field + ".names", "an object id must not be empty");
  if (v.isWorld() && v.names.size() > 1)
    throw InputError(where, field + ".names", "\"World\" moves the whole scene and cannot be listed with object ids");
  for (int k = 0; k < 3; ++k) {
    if (!(std::isfinite(v.position[k]) && v.position[k] >= 0))
      throw InputError(where, field + ".position", "expected bounds or deviations >= 0, got " + std::to_string(v.position[k]));
    if (!(std::isfinite(v.orientation[k]) && v.orientation[k] >= 0))
      throw InputError(where, field + ".orientation",
                       "expected bounds or deviations >= 0, got " + std::to_string(v.orientation[k]));
  }
}

bool idTaken(const PlanningScene& s, const std::string& id) {
  if (id == "World" || s.findObject(id)) return true;
  for (const AttachedObject& a : s.robot_state.attached)
    if (a.object.id == id) return true;
  return false;
}

std::string freshId(const PlanningScene& s, std::string base) {
  if (base.empty()) base = "object";
  if (!idTaken(s, base)) return base;
  for (int i = 1;; ++i) {
    const std::string id = base + "_" + std::to_string(i);
    if (!idTaken(s, id)) return id;
  }
}

// "can_2" -> "can": copies of copies are numbered from the same name.
std::string duplicateBase(const std::string& id) {
  const auto us = id.find_last_of('_');
  if (us == std::string::npos || us == 0 || us + 1 == id.size()) return id;
  for (std::size_t i = us + 1; i < id.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(id[i]))) return id;
  return id.substr(0, us);
}

std::size_t objectIndex(const PlanningScene& s, const std::string& id, const std::string& where) {
  for (std::size_t i = 0; i < s.objects.size(); ++i)
    if (s.objects[i].id == id) return i;
  throw InputError(where, "", "no object '" + id + "' in the scene");
}

// Puts objectPose(o) at `pose`, the other shapes where they were relative to the first. Where
// the file keeps the pose in the shape poses (object pose identity, the original's files), the
// first shape pose becomes `pose` bit for bit; otherwise the object pose.
void placeObject(CollisionObject& o, const Pose& pose) {
  const bool shapes_hold_pose = !o.shape_poses.empty() && o.pose.matrix() == Pose::Identity().matrix();
  moveObjectGlobal(o, pose * objectPose(o).inverse());
  if (shapes_hold_pose) o.shape_poses.front() = pose;
  else if (o.shape_poses.empty() || o.shape_poses.front().matrix() == Pose::Identity().matrix()) o.pose = pose;
  else o.pose = pose * o.shape_poses.front().inverse();
}

std::vector<ObjectQuery>& queryList(QuerySet& q, bool goal) { return goal ? q.goal : q.start; }
const char* queryKey(bool goal) { return goal ? "goal_queries" : "start_queries"; }

// A mesh named by a relative path, named by its absolute path instead (the scene moves).
void absoluteMeshes(EditorContents& c, const ResourceResolver& resolver, const fs::path& scene_file) {
  auto fix = [&](CollisionObject& o) {
    for (Shape& s : o.shapes) {
      if (s.type != Shape::Type::Mesh || s.mesh_resource.empty() || isPackageUri(s.mesh_resource)) continue;
      const std::string path = s.mesh_resource.rfind("file://", 0) == 0 ? s.mesh_resource.substr(7) : s.mesh_resource;
      if (fs::path(path).is_absolute()) continue;
      const fs::path file = resolver.tryResolve(s.mesh_resource, scene_file);
      if (!file.empty()) s.mesh_resource = fs::absolute(file).lexically_normal().string();
    }
  };
  for (CollisionObject& o : c.scene.objects) fix(o);
  for (AttachedObject& a : c.scene.robot_state.attached) fix(a.object);
}

// The config's ee_offset as `now` has it; elements as `saved` has them keep the text of `text`.
editor::ConfigBlock eeBlock(const EditorContents& now, const EditorContents& saved, bool list, const std::string& text) {
  std::vector<bool> unchanged;
  for (std::size_t i = 0; i < now.ee_offsets.size(); ++i)
    unchanged.push_back(i < saved.ee_offsets.size() && editor::sameEeOffset(now.ee_offsets[i], saved.ee_offsets[i]));
  return editor::eeOffsetBlock(now.ee_offsets, list, unchanged, text);
}

fs::path folderOf(const fs::path& file) { return fs::absolute(file).lexically_normal().parent_path(); }

// The robot description file a robot string names (a built-in name or a file).
fs::path robotFile(const std::string& robot, const ResourceResolver& resolver) {
  const fs::path builtin = builtinAssetsDir() / "robots" / robot / (robot + ".yaml");
  if (robot.find('/') == std::string::npos && robot.find('.') == std::string::npos && fs::exists(builtin))
    return builtin;
  return resolver.resolve(robot);
}

// A config of mbm's own for the same robot: where a document without a config takes
// ompl_config, sensors, planning_group, samples and ee_offset from.
fs::path templateConfig(const fs::path& robot, const ResourceResolver& resolver) {
  std::error_code ec;
  const fs::path want = fs::weakly_canonical(robot, ec);
  std::vector<fs::path> configs;
  for (const auto& e : fs::directory_iterator(builtinConfigsDir() / "problems", ec))
    if (e.path().extension() == ".yaml") configs.push_back(e.path());
  std::sort(configs.begin(), configs.end());
  for (const fs::path& c : configs) {
    try {
      const YAML::Node doc = YAML::Load(readTextFile(c));
      if (!doc.IsMap() || !doc["robot_description"].IsScalar()) continue;
      const fs::path r = resolver.tryResolve(doc["robot_description"].as<std::string>(), c);
      if (!r.empty() && fs::weakly_canonical(r, ec) == want) return c;
    } catch (const std::exception&) {
      continue;  // not a config this can use
    }
  }
  return {};
}

}  // namespace

// ---- opening --------------------------------------------------------------------------------

EditorDocument EditorDocument::openConfig(const fs::path& config, const ResourceResolver& resolver) {
  EditorDocument d;
  d.resolver_ = resolver;
  ProblemConfig c = loadProblemConfig(config, resolver);
  d.config_text_ = readTextFile(config);
  d.robot_ = c.robot_file.string();
  d.scene_is_urdf_ = c.scene_is_urdf;
  if (!c.scene_is_urdf) d.current_.scene = loadPlanningScene(c.scene_file, resolver);
  d.current_.queries = loadQueries(c.queries_file);
  d.current_.variations = loadVariations(c.variation_file);
  d.current_.base_offset = c.base_offset;
  d.current_.ee_offsets = c.ee_offsets;
  d.scene_file_ = c.scene_file;
  d.queries_file_ = c.queries_file;
  d.variation_file_ = c.variation_file;
  d.config_ = std::move(c);
  d.saved_ = d.current_;
  return d;
}

EditorDocument EditorDocument::openScene(const std::string& robot, const fs::path& scene,
                                         const ResourceResolver& resolver) {
  EditorDocument d;
  d.resolver_ = resolver;
  d.robot_ = robot;
  d.current_.scene = loadPlanningScene(scene, resolver);
  d.scene_file_ = scene;
  d.saved_ = d.current_;
  return d;
}

EditorDocument EditorDocument::create(const std::string& robot) {
  EditorDocument d;
  d.robot_ = robot;
  return d;
}

fs::path EditorDocument::file() const { return config_ ? config_->file : scene_file_; }

// ---- edits ----------------------------------------------------------------------------------

void EditorDocument::apply(const std::string& label, const std::string& merge, const EditorContents& next) {
  if (next == current_) return;
  if (!merge.empty() && merge_open_ && !undo_.empty() && undo_.back().merge == merge) {
    Step& step = undo_.back();
    step.after = next;
    current_ = next;
    ++revision_;
    if (step.after == step.before) {  // dragged back to where it started: no step
      undo_.pop_back();
      merge_open_ = false;
    }
    return;
  }
  undo_.push_back({label, merge, current_, next});
  redo_.clear();
  current_ = next;
  merge_open_ = !merge.empty();
  ++revision_;
}

void EditorDocument::requireObjects() const {
  if (scene_is_urdf_)
    throw InputError(scene_file_.string(), "", "the scene is a URDF: its objects and robot state cannot be edited here");
}

void EditorDocument::setObjectPose(const std::string& id, const Pose& pose, const std::string& merge) {
  requireObjects();
  const std::string where = scene_file_.string();
  EditorContents next = current_;
  CollisionObject& o = next.scene.objects[objectIndex(next.scene, id, where)];
  checkPose(pose, where, id);
  if (objectPose(o).matrix() == pose.matrix()) return;
  placeObject(o, pose);
  apply("move " + id, merge, next);
}

void EditorDocument::setShapeDimensions(const std::string& id, std::size_t shape, const std::vector<double>& dimensions,
                                        const std::string& merge) {
  requireObjects();
  const std::string where = scene_file_.string();
  EditorContents next = current_;
  CollisionObject& o = next.scene.objects[objectIndex(next.scene, id, where)];
  if (shape >= o.shapes.size())
    throw InputError(where, id, "no shape " + number(shape) + " (the object has " + number(o.shapes.size()) + ")");
  Shape& s = o.shapes[shape];
  const std::string field = id + ".shapes[" + number(shape) + "]";
  checkDimensions(s.type, dimensions, where, field);
  if (s.type == Shape::Type::Mesh) {
    const Vec3 scale(dimensions[0], dimensions[1], dimensions[2]);
    if (scale == s.mesh_scale) return;
    if (s.mesh_resource.empty()) throw InputError(where, field, "a mesh given by its triangles has no scale to set");
    const fs::path file = resolver_.resolve(s.mesh_resource, scene_file_);
    s.mesh = loadMeshFile(file, scale);
    s.mesh_scale = scale;
  } else {
    s.dimensions = dimensions;
  }
  apply("resize " + id, merge, next);
}

std::string EditorDocument::addObject(const Shape& shape, const Pose& pose, const std::string& base_name) {
  requireObjects();
  const std::string where = scene_file_.string();
  checkShape(shape, where);
  checkPose(pose, where, base_name);
  EditorContents next = current_;
  CollisionObject o;
  o.id = freshId(next.scene, base_name);
  // In the frame the scene's objects share (the original's files say base_link or world).
  if (!next.scene.objects.empty()) o.frame_id = next.scene.objects.front().frame_id;
  o.shapes = {shape};
  o.shape_poses = {pose};
  const std::string id = o.id;
  next.scene.objects.push_back(std::move(o));
  apply("add " + id, "", next);
  return id;
}

std::string EditorDocument::duplicateObject(const std::string& id) {
  requireObjects();
  EditorContents next = current_;
  const std::size_t i = objectIndex(next.scene, id, scene_file_.string());
  CollisionObject copy = next.scene.objects[i];
  copy.id = freshId(next.scene, duplicateBase(id));
  Pose step = Pose::Identity();
  step.translation() = Vec3(0.1, 0, 0);
  moveObjectGlobal(copy, step);
  if (const ObjectColor* c = next.scene.findColor(id)) {
    ObjectColor cc = *c;
    cc.id = copy.id;
    next.scene.object_colors.push_back(cc);
  }
  const std::string new_id = copy.id;
  next.scene.objects.insert(next.scene.objects.begin() + static_cast<std::ptrdiff_t>(i) + 1, std::move(copy));
  apply("duplicate " + id, "", next);
  return new_id;
}

void EditorDocument::deleteObject(const std::string& id) {
  requireObjects();
  EditorContents next = current_;
  PlanningScene& s = next.scene;
  s.objects.erase(s.objects.begin() + static_cast<std::ptrdiff_t>(objectIndex(s, id, scene_file_.string())));
  std::erase_if(s.object_colors, [&](const ObjectColor& c) { return c.id == id; });
  std::vector<Variation> kept;
  for (Variation v : next.variations) {
    const bool named = std::erase(v.names, id) > 0;
    if (!(named && v.names.empty())) kept.push_back(std::move(v));
  }
  next.variations = std::move(kept);
  apply("delete " + id, "", next);
}

void EditorDocument::renameObject(const std::string& id, const std::string& new_id) {
  requireObjects();
  const std::string where = scene_file_.string();
  EditorContents next = current_;
  PlanningScene& s = next.scene;
  CollisionObject& o = s.objects[objectIndex(s, id, where)];
  if (new_id == id) return;
  if (new_id.empty()) throw InputError(where, id, "the new id must not be empty");
  if (new_id == "World") throw InputError(where, id, "\"World\" names the whole scene in variations; choose another id");
  if (idTaken(s, new_id)) throw InputError(where, id, "the id '" + new_id + "' is taken");
  o.id = new_id;
  for (ObjectColor& c : s.object_colors)
    if (c.id == id) c.id = new_id;
  for (auto& n : s.acm.names)
    if (n == id) n = new_id;
  for (auto& n : s.acm.default_names)
    if (n == id) n = new_id;
  for (auto* list : {&next.queries.start, &next.queries.goal})
    for (ObjectQuery& q : *list)
      if (q.object == id) q.object = new_id;
  for (Variation& v : next.variations)
    for (auto& n : v.names)
      if (n == id) n = new_id;
  apply("rename " + id + " to " + new_id, "", next);
}

void EditorDocument::setQuery(bool goal, std::size_t index, const ObjectQuery& query, const std::string& merge) {
  const std::string where = queries_file_.string();
  EditorContents next = current_;
  auto& list = queryList(next.queries, goal);
  if (index >= list.size())
    throw InputError(where, queryKey(goal), "no query " + number(index) + " (there are " + number(list.size()) + ")");
  checkQuery(query, where, std::string(queryKey(goal)) + "[" + number(index) + "]");
  list[index] = query;
  apply(std::string("edit ") + (goal ? "goal" : "start") + " query " + query.name(), merge, next);
}

void EditorDocument::addQuery(bool goal, const ObjectQuery& query) {
  EditorContents next = current_;
  auto& list = queryList(next.queries, goal);
  checkQuery(query, queries_file_.string(), std::string(queryKey(goal)) + "[" + number(list.size()) + "]");
  list.push_back(query);
  apply(std::string("add ") + (goal ? "goal" : "start") + " query " + query.name(), "", next);
}

void EditorDocument::deleteQuery(bool goal, std::size_t index) {
  EditorContents next = current_;
  auto& list = queryList(next.queries, goal);
  if (index >= list.size())
    throw InputError(queries_file_.string(), queryKey(goal),
                     "no query " + number(index) + " (there are " + number(list.size()) + ")");
  const std::string name = list[index].name();
  list.erase(list.begin() + static_cast<std::ptrdiff_t>(index));
  apply(std::string("delete ") + (goal ? "goal" : "start") + " query " + name, "", next);
}

void EditorDocument::setVariation(std::size_t index, const Variation& variation, const std::string& merge) {
  const std::string where = variation_file_.string();
  EditorContents next = current_;
  if (index >= next.variations.size())
    throw InputError(where, "", "no variation " + number(index) + " (there are " + number(next.variations.size()) + ")");
  checkVariation(variation, where, "[" + number(index) + "]");
  next.variations[index] = variation;
  apply("edit variation " + number(index), merge, next);
}

void EditorDocument::addVariation(const Variation& variation) {
  EditorContents next = current_;
  checkVariation(variation, variation_file_.string(), "[" + number(next.variations.size()) + "]");
  next.variations.push_back(variation);
  apply("add variation", "", next);
}

void EditorDocument::deleteVariation(std::size_t index) {
  EditorContents next = current_;
  if (index >= next.variations.size())
    throw InputError(variation_file_.string(), "",
                     "no variation " + number(index) + " (there are " + number(next.variations.size()) + ")");
  next.variations.erase(next.variations.begin() + static_cast<std::ptrdiff_t>(index));
  apply("delete variation " + number(index), "", next);
}

void EditorDocument::setBaseOffset(const Pose& offset, const std::string& merge) {
  checkPose(offset, file().string(), "base_offset");
  EditorContents next = current_;
  next.base_offset = offset;
  apply("move base offset", merge, next);
}

void EditorDocument::setEeOffset(std::size_t index, const EeOffset& offset, const std::string& merge) {
  const std::string where = file().string();
  EditorContents next = current_;
  if (index >= next.ee_offsets.size())
    throw InputError(where, "ee_offset",
                     "no end-effector offset " + number(index) + " (there are " + number(next.ee_offsets.size()) + ")");
  checkPose(offset.offset, where, "ee_offset");
  const bool list = config_ && config_->ee_offset_list;
  if (!list && !offset.tip.empty())
    throw InputError(where, "ee_offset", "a single end-effector offset names no ee_tip, got '" + offset.tip + "'");
  if (list && offset.tip.empty())
    throw InputError(where, "ee_offset[" + number(index) + "].ee_tip", "expected the tip link of this end-effector");
  next.ee_offsets[index] = offset;
  apply("set end-effector offset " + number(index), merge, next);
}

void EditorDocument::setRobotJoints(const std::vector<std::string>& names, const std::vector<double>& values,
                                    const std::string& merge) {
  requireObjects();
  const std::string where = scene_file_.string();
  if (names.size() != values.size())
    throw InputError(where, "robot_state.joint_state",
                     number(names.size()) + " joint names but " + number(values.size()) + " values");
  EditorContents next = current_;
  RobotStateMsg& state = next.scene.robot_state;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) throw InputError(where, "robot_state.joint_state", "a joint name must not be empty");
    if (!std::isfinite(values[i]))
      throw InputError(where, "robot_state.joint_state", names[i] + ": expected a finite value");
    const auto it = std::find(state.joint_names.begin(), state.joint_names.end(), names[i]);
    if (it == state.joint_names.end()) {
      state.joint_names.push_back(names[i]);
      state.joint_positions.push_back(values[i]);
    } else {
      state.joint_positions[static_cast<std::size_t>(it - state.joint_names.begin())] = values[i];
    }
  }
  apply("move robot joints", merge, next);
}

// ---- undo -----------------------------------------------------------------------------------

bool EditorDocument::canUndo() const { return !undo_.empty(); }
bool EditorDocument::canRedo() const { return !redo_.empty(); }

void EditorDocument::undo() {
  if (undo_.empty()) return;
  Step step = std::move(undo_.back());
  undo_.pop_back();
  current_ = step.before;
  redo_.push_back(std::move(step));
  merge_open_ = false;
  ++revision_;
}

void EditorDocument::redo() {
  if (redo_.empty()) return;
  Step step = std::move(redo_.back());
  redo_.pop_back();
  current_ = step.after;
  undo_.push_back(std::move(step));
  merge_open_ = false;
  ++revision_;
}

std::string EditorDocument::undoLabel() const { return undo_.empty() ? std::string() : undo_.back().label; }
std::string EditorDocument::redoLabel() const { return redo_.empty() ? std::string() : redo_.back().label; }
void EditorDocument::endMerge() { merge_open_ = false; }

// ---- saving ---------------------------------------------------------------------------------

bool EditorDocument::dirty() const { return !(current_ == saved_); }

void EditorDocument::save() {
  if (!config_) {
    if (scene_file_.empty())
      throw InputError("", "", "the document has no file yet: save it as a problem config (Save As)");
    const bool rest_changed = !editor::sameQueries(current_.queries, saved_.queries) ||
                              !editor::sameVariations(current_.variations, saved_.variations) ||
                              !samePose(current_.base_offset, saved_.base_offset) ||
                              !editor::sameEeOffsets(current_.ee_offsets, saved_.ee_offsets);
    if (rest_changed)
      throw InputError(scene_file_.string(), "",
                       "queries, variations and offsets live in a problem config: save as a config (Save As) to keep them");
    if (!editor::sameScene(current_.scene, saved_.scene)) {
      savePlanningScene(current_.scene, scene_file_);
      saved_.scene = current_.scene;
      ++revision_;
    }
    return;
  }
  // Each file as it is written: a failure later leaves the ones before it saved, the rest dirty.
  bool wrote = false;
  if (!scene_is_urdf_ && !editor::sameScene(current_.scene, saved_.scene)) {
    savePlanningScene(current_.scene, scene_file_);
    saved_.scene = current_.scene;
    wrote = true;
  }
  if (!editor::sameQueries(current_.queries, saved_.queries)) {
    writeFileAtomic(queries_file_, queriesToYaml(current_.queries));
    saved_.queries = current_.queries;
    wrote = true;
  }
  if (!editor::sameVariations(current_.variations, saved_.variations)) {
    writeFileAtomic(variation_file_, variationsToYaml(current_.variations));
    saved_.variations = current_.variations;
    wrote = true;
  }
  const bool base_changed = !samePose(current_.base_offset, saved_.base_offset);
  const bool ee_changed = !editor::sameEeOffsets(current_.ee_offsets, saved_.ee_offsets);
  if (base_changed || ee_changed) {
    std::vector<editor::ConfigBlock> blocks;
    if (base_changed) blocks.push_back(editor::baseOffsetBlock(current_.base_offset));
    if (ee_changed) blocks.push_back(eeBlock(current_, saved_, config_->ee_offset_list, config_text_));
    const std::string text = editor::rewriteConfigText(config_text_, blocks, config_->file.string());
    writeFileAtomic(config_->file, text);
    config_text_ = text;
    config_->base_offset = current_.base_offset;
    config_->ee_offsets = current_.ee_offsets;
    saved_.base_offset = current_.base_offset;
    saved_.ee_offsets = current_.ee_offsets;
    wrote = true;
  }
  if (wrote) ++revision_;
}

void EditorDocument::saveAs(const fs::path& config) {
  const std::string name = config.stem().string();
  if (name.empty() || config.extension().empty())
    throw InputError(config.string(), "", "expected a config file name NAME.yaml");
  const fs::path dir = config.parent_path();
  const std::string scene_name = name + "_scene.yaml", queries_name = name + "_queries.yaml",
                    variation_name = name + "_variation.yaml";

  // Meshes named relative to the old scene file are named by their absolute paths from the new one.
  const bool moves = !scene_is_urdf_ && (scene_file_.empty() || folderOf(scene_file_) != folderOf(dir / scene_name));
  EditorContents contents = current_;
  if (moves) absoluteMeshes(contents, resolver_, scene_file_);

  std::vector<editor::ConfigBlock> blocks;
  std::string text;
  if (config_) {
    const ProblemConfig& c = *config_;
    blocks.push_back(editor::scalarBlock("robot_description", keptReference(c.robot_description, c.robot_file)));
    blocks.push_back(editor::scalarBlock("ompl_config", keptReference(c.ompl_config, c.ompl_file)));
    blocks.push_back(editor::scalarBlock("scene", scene_is_urdf_ ? keptReference(c.scene, c.scene_file) : scene_name));
    blocks.push_back(editor::scalarBlock("queries", queries_name));
    blocks.push_back(editor::scalarBlock("variation", variation_name));
    blocks.push_back(editor::scalarBlock("sensors", keptReference(c.sensors, c.sensors_file)));
    if (!samePose(current_.base_offset, saved_.base_offset))
      blocks.push_back(editor::baseOffsetBlock(current_.base_offset));
    if (!editor::sameEeOffsets(current_.ee_offsets, saved_.ee_offsets))
      blocks.push_back(eeBlock(current_, saved_, c.ee_offset_list, config_text_));
    text = editor::rewriteConfigText(config_text_, blocks, config.string());
  } else {
    // No config yet: what the scene, queries and variation do not say comes from one of mbm's
    // configs for the same robot.
    const fs::path robot = robotFile(robot_, resolver_);
    const fs::path tmpl = templateConfig(robot, resolver_);
    if (tmpl.empty())
      throw InputError(config.string(), "",
                       "cannot make a problem config for robot '" + robot_ +
                           "': no problem config in " + (builtinConfigsDir() / "problems").string() +
                           " uses it to take ompl_config, sensors, planning_group and ee_offset from; open a "
                           "problem config for it instead");
    const std::string tmpl_text = readTextFile(tmpl);
    const YAML::Node t = YAML::Load(tmpl_text);
    auto kept = [&](const char* key) {
      if (!t[key].IsScalar()) throw InputError(tmpl.string(), key, "missing (expected a file path or package:// URI)");
      const std::string uri = t[key].as<std::string>();
      return keptReference(uri, resolver_.tryResolve(uri, tmpl));
    };
    blocks.push_back(editor::scalarBlock("robot_description", portablePath(robot)));
    blocks.push_back(editor::scalarBlock("ompl_config", kept("ompl_config")));
    blocks.push_back(editor::scalarBlock("scene", scene_name));
    blocks.push_back(editor::scalarBlock("queries", queries_name));
    blocks.push_back(editor::scalarBlock("variation", variation_name));
    blocks.push_back(editor::scalarBlock("sensors", kept("sensors")));
    blocks.push_back(editor::baseOffsetBlock(current_.base_offset));
    text = "# Made by mbm's editor; ompl_config, sensors, planning_group, samples and ee_offset are those of\n# " +
           portablePath(tmpl) + ".\n" + editor::emitConfigWith(tmpl_text, blocks, tmpl.string());
  }

  if (!scene_is_urdf_) savePlanningScene(contents.scene, dir / scene_name);
  writeFileAtomic(dir / queries_name, queriesToYaml(contents.queries));
  writeFileAtomic(dir / variation_name, variationsToYaml(contents.variations));
  writeFileAtomic(config, text);
  ProblemConfig loaded = loadProblemConfig(config, resolver_);

  // The document now lives there.
  auto relocate = [&](EditorContents& c) {
    if (moves) absoluteMeshes(c, resolver_, scene_file_);
    if (c.ee_offsets.empty()) c.ee_offsets = loaded.ee_offsets;  // a new config's, from its template
  };
  relocate(current_);
  for (auto* steps : {&undo_, &redo_})
    for (Step& s : *steps) {
      relocate(s.before);
      relocate(s.after);
    }
  if (!scene_is_urdf_) scene_file_ = loaded.scene_file;
  queries_file_ = loaded.queries_file;
  variation_file_ = loaded.variation_file;
  config_ = std::move(loaded);
  config_text_ = text;
  saved_ = current_;
  ++revision_;
}

}  // namespace mbm
