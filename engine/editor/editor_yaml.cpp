// The editor's file formats: queries and variation YAML in the original's layout, exact
// comparison of document contents, and field-wise rewriting of problem configs.
#include "editor_detail.h"
#include "msg_yaml.h"

#include <mbm/editor_document.h>
#include <mbm/error.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <set>

namespace mbm {

// ---- queries and variation YAML -----------------------------------------------------------

namespace {

void emitRotation(YAML::Emitter& out, const Mat3& R) {
  const auto q = msg::xyzwForRotation(R);  // reads back (quatFromXYZW) as exactly R where it can
  msg::emitDoubles(out, {q.begin(), q.end()});
}

void emitQuoted(YAML::Emitter& out, const std::string& s) { out << YAML::DoubleQuoted << s; }

void emitQuotedList(YAML::Emitter& out, const std::vector<std::string>& names) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const auto& n : names) emitQuoted(out, n);
  out << YAML::EndSeq;
}

}  // namespace

bool editor::samePose(const Pose& a, const Pose& b) { return a.matrix() == b.matrix(); }

// Everything of a query but its object: entries that share it came from one `objects` list.
bool editor::sameQueryBody(const ObjectQuery& a, const ObjectQuery& b) {
  return a.tag == b.tag && samePose(a.offset, b.offset) && a.position_tolerance == b.position_tolerance &&
         a.orientation_tolerance == b.orientation_tolerance && a.attached == b.attached;
}

namespace {

using editor::samePose;
using editor::sameQueryBody;

// The query of the file an entry was read from ("goal_queries[2]" of
// "goal_queries[2].objects[1]"); empty for entries made in the editor.
std::string sourceQuery(const ObjectQuery& q) {
  const auto dot = q.field.find(".objects");
  return dot == std::string::npos ? q.field : q.field.substr(0, dot);
}

void emitQueryList(YAML::Emitter& out, const char* key, const std::vector<ObjectQuery>& list) {
  out << YAML::Key << key << YAML::Value;
  if (list.empty()) {
    out << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    return;
  }
  out << YAML::BeginSeq;
  for (std::size_t i = 0; i < list.size();) {
    // Consecutive entries of one query of the file (or made alike in the editor) share one
    // `objects` list again, as loadQueries() flattened them.
    std::size_t j = i + 1;
    while (j < list.size() && sameQueryBody(list[i], list[j]) && sourceQuery(list[i]) == sourceQuery(list[j])) ++j;
    const ObjectQuery& q = list[i];
    std::vector<std::string> objects;
    for (std::size_t k = i; k < j; ++k) objects.push_back(list[k].object);
    out << YAML::BeginMap;
    out << YAML::Key << "objects" << YAML::Value;
    emitQuotedList(out, objects);
    out << YAML::Key << "tag" << YAML::Value;
    emitQuoted(out, q.tag);
    out << YAML::Key << "offset" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "position" << YAML::Value;
    msg::emitVec3(out, q.offset.translation());
    out << YAML::Key << "orientation" << YAML::Value;
    emitRotation(out, q.offset.linear());
    out << YAML::Key << "position_tol" << YAML::Value;
    msg::emitVec3(out, q.position_tolerance);
    out << YAML::Key << "orientation_tol" << YAML::Value;
    msg::emitVec3(out, q.orientation_tolerance);
    out << YAML::EndMap;
    out << YAML::Key << "attached" << YAML::Value;
    emitQuoted(out, q.attached ? "True" : "False");  // the original writes strings
    out << YAML::EndMap;
    i = j;
  }
  out << YAML::EndSeq;
}

}  // namespace

std::string queriesToYaml(const QuerySet& queries) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  if (!queries.start.empty()) emitQueryList(out, "start_queries", queries.start);
  emitQueryList(out, "goal_queries", queries.goal);
  out << YAML::EndMap;
  return msg::finish(out);
}

std::string variationsToYaml(const std::vector<Variation>& variations) {
  YAML::Emitter out;
  if (variations.empty()) {
    out << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    return msg::finish(out);
  }
  out << YAML::BeginSeq;
  for (const Variation& v : variations) {
    out << YAML::BeginMap;
    out << YAML::Key << "names" << YAML::Value;
    emitQuotedList(out, v.names);
    out << YAML::Key << "position" << YAML::Value;
    msg::emitVec3(out, v.position);
    out << YAML::Key << "orientation" << YAML::Value;
    msg::emitVec3(out, v.orientation);
    out << YAML::Key << "type" << YAML::Value;
    emitQuoted(out, v.type == Variation::Type::Gaussian ? "gaussian" : "uniform");
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  return msg::finish(out);
}

// ---- exact comparison -----------------------------------------------------------------------

namespace editor {

namespace {

bool same(const Shape& a, const Shape& b) {
  if (a.type != b.type || a.dimensions != b.dimensions || a.mesh_resource != b.mesh_resource ||
      a.mesh_scale != b.mesh_scale || a.mesh_file != b.mesh_file || a.plane != b.plane)
    return false;
  if (a.mesh == b.mesh) return true;
  if (!a.mesh || !b.mesh) return false;
  return a.mesh->vertices == b.mesh->vertices && a.mesh->triangles == b.mesh->triangles;
}

bool same(const CollisionObject& a, const CollisionObject& b) {
  if (a.id != b.id || a.frame_id != b.frame_id || !samePose(a.pose, b.pose) || a.shapes.size() != b.shapes.size() ||
      a.shape_poses.size() != b.shape_poses.size())
    return false;
  for (std::size_t i = 0; i < a.shapes.size(); ++i)
    if (!same(a.shapes[i], b.shapes[i])) return false;
  for (std::size_t i = 0; i < a.shape_poses.size(); ++i)
    if (!samePose(a.shape_poses[i], b.shape_poses[i])) return false;
  return true;
}

template <class T, class Eq>
bool sameList(const std::vector<T>& a, const std::vector<T>& b, Eq eq) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!eq(a[i], b[i])) return false;
  return true;
}

bool same(const RobotStateMsg& a, const RobotStateMsg& b) {
  return a.joint_names == b.joint_names && a.joint_positions == b.joint_positions &&
         a.multi_dof_names == b.multi_dof_names && a.is_diff == b.is_diff &&
         sameList(a.multi_dof_transforms, b.multi_dof_transforms, samePose) &&
         sameList(a.attached, b.attached, [](const AttachedObject& x, const AttachedObject& y) {
           return x.link_name == y.link_name && x.touch_links == y.touch_links && x.weight == y.weight &&
                  same(x.object, y.object);
         });
}

}  // namespace

bool sameScene(const PlanningScene& a, const PlanningScene& b) {
  return a.name == b.name && a.robot_model_name == b.robot_model_name && a.is_diff == b.is_diff &&
         same(a.robot_state, b.robot_state) &&
         sameList(a.fixed_frame_transforms, b.fixed_frame_transforms,
                  [](const FixedFrameTransform& x, const FixedFrameTransform& y) {
                    return x.parent_frame == y.parent_frame && x.child_frame == y.child_frame &&
                           samePose(x.transform, y.transform);
                  }) &&
         a.acm.names == b.acm.names && a.acm.entries == b.acm.entries && a.acm.default_names == b.acm.default_names &&
         a.acm.default_values == b.acm.default_values &&
         sameList(a.objects, b.objects, [](const CollisionObject& x, const CollisionObject& y) { return same(x, y); }) &&
         sameList(a.object_colors, b.object_colors,
                  [](const ObjectColor& x, const ObjectColor& y) { return x.id == y.id && x.rgba == y.rgba; });
}

bool sameQuery(const ObjectQuery& a, const ObjectQuery& b) { return a.object == b.object && sameQueryBody(a, b); }

bool sameQueries(const QuerySet& a, const QuerySet& b) {
  return sameList(a.start, b.start, sameQuery) && sameList(a.goal, b.goal, sameQuery);
}

bool sameVariation(const Variation& a, const Variation& b) {
  return a.names == b.names && a.position == b.position && a.orientation == b.orientation && a.type == b.type;
}

bool sameVariations(const std::vector<Variation>& a, const std::vector<Variation>& b) {
  return sameList(a, b, sameVariation);
}

bool sameEeOffset(const EeOffset& a, const EeOffset& b) { return a.tip == b.tip && samePose(a.offset, b.offset); }

bool sameEeOffsets(const std::vector<EeOffset>& a, const std::vector<EeOffset>& b) {
  return sameList(a, b, sameEeOffset);
}

}  // namespace editor

bool operator==(const EditorContents& a, const EditorContents& b) {
  using namespace editor;
  return samePose(a.base_offset, b.base_offset) && sameEeOffsets(a.ee_offsets, b.ee_offsets) &&
         sameQueries(a.queries, b.queries) && sameVariations(a.variations, b.variations) && sameScene(a.scene, b.scene);
}

// ---- problem configs, field by field -------------------------------------------------------

namespace editor {

namespace {

void emitConfigPose(YAML::Emitter& out, const Pose& p) {
  out << YAML::Key << "position" << YAML::Value;
  msg::emitVec3(out, p.translation());
  out << YAML::Key << "orientation" << YAML::Value;
  emitRotation(out, p.linear());  // w >= 0, as the configs write it
}

YAML::Node parse(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, "", std::string("malformed YAML: ") + e.msg);
  }
}

struct Line {
  std::size_t begin, end;  // [begin, end) of the text, the newline included
};

std::vector<Line> splitLines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t b = 0;
  while (b < text.size()) {
    const auto nl = text.find('\n', b);
    const std::size_t e = nl == std::string::npos ? text.size() : nl + 1;
    lines.push_back({b, e});
    b = e;
  }
  return lines;
}

bool isKeyLine(const std::string& line, const std::string& key) {
  if (line.compare(0, key.size(), key) != 0) return false;
  std::size_t i = key.size();
  while (i < line.size() && line[i] == ' ') ++i;
  if (i >= line.size() || line[i] != ':') return false;
  return i + 1 == line.size() || line[i + 1] == ' ' || line[i + 1] == '\n' || line[i + 1] == '\r';
}

bool isBlankOrComment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r\n");
  return first == std::string::npos || line[first] == '#';
}

// A line that starts the next top-level entry (a key at column 0), not the current one's
// continuation (indented lines, comments, a list at column 0).
bool startsTopLevel(const std::string& line) {
  if (line.empty() || line[0] == ' ' || line[0] == '\t' || line[0] == '#' || line[0] == '\n' || line[0] == '\r')
    return false;
  if (line[0] == '-' && line.rfind("---", 0) != 0) return false;
  return true;
}

// Replaces the lines of top-level `key` (its line to the last line before the next top-level
// key, trailing blank and comment lines left to what follows); appends when absent. nullopt
// when the key appears more than once.
std::optional<std::string> splice(const std::string& text, const ConfigBlock& block) {
  const auto lines = splitLines(text);
  auto line = [&](std::size_t i) { return text.substr(lines[i].begin, lines[i].end - lines[i].begin); };
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (isKeyLine(line(i), block.key)) at.push_back(i);
  if (at.size() > 1) return std::nullopt;
  if (at.empty()) {
    std::string out = text;
    if (!out.empty() && out.back() != '\n') out += '\n';
    return out + block.text;
  }
  const std::size_t first = at.front();
  std::size_t end = first + 1;
  while (end < lines.size() && !startsTopLevel(line(end))) ++end;
  while (end > first + 1 && isBlankOrComment(line(end - 1))) --end;
  const std::size_t from = lines[first].begin;
  const std::size_t to = end < lines.size() ? lines[end].begin : text.size();
  std::string replacement = block.text;
  if (to == text.size() && !text.empty() && text.back() != '\n' && !replacement.empty() && replacement.back() == '\n')
    replacement.pop_back();  // the file had no final newline: keep it that way
  return text.substr(0, from) + replacement + text.substr(to);
}

std::string dump(const YAML::Node& n) { return YAML::Dump(n); }

}  // namespace

ConfigBlock scalarBlock(const std::string& key, const std::string& value) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << key << YAML::Value;
  msg::emitString(out, value);
  out << YAML::EndMap;
  return {key, msg::finish(out)};
}

ConfigBlock baseOffsetBlock(const Pose& offset) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "base_offset" << YAML::Value << YAML::BeginMap;
  emitConfigPose(out, offset);
  out << YAML::EndMap << YAML::EndMap;
  return {"base_offset", msg::finish(out)};
}

ConfigBlock eeOffsetBlock(const std::vector<EeOffset>& offsets, bool list, const std::vector<bool>& unchanged,
                          const std::string& original_text) {
  MBM_ASSERT(!offsets.empty());
  YAML::Node original;
  try {
    original = YAML::Load(original_text)["ee_offset"];
  } catch (const YAML::Exception&) {
    original = YAML::Node();
  }
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "ee_offset" << YAML::Value;
  if (!list) {
    out << YAML::BeginMap;
    emitConfigPose(out, offsets.front().offset);
    out << YAML::EndMap;
  } else {
    out << YAML::BeginSeq;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      out << YAML::BeginMap;
      const bool keep = i < unchanged.size() && unchanged[i] && original.IsSequence() && i < original.size() &&
                        original[i].IsMap();
      if (keep) {
        for (const auto& kv : original[i]) out << YAML::Key << kv.first << YAML::Value << kv.second;
      } else {
        emitConfigPose(out, offsets[i].offset);
        out << YAML::Key << "ee_tip" << YAML::Value;
        msg::emitString(out, offsets[i].tip);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  return {"ee_offset", msg::finish(out)};
}

std::string emitConfigWith(const std::string& text, const std::vector<ConfigBlock>& blocks, const std::string& name) {
  YAML::Node doc = parse(text, name);
  if (!doc.IsMap()) throw InputError(name, "", "expected a problem config (a map)");
  for (const ConfigBlock& b : blocks) doc[b.key] = parse(b.text, name)[b.key];
  YAML::Emitter out;
  out << doc;
  return msg::finish(out);
}

std::string rewriteConfigText(const std::string& text, const std::vector<ConfigBlock>& blocks, const std::string& name) {
  const YAML::Node before = parse(text, name);
  if (!before.IsMap()) throw InputError(name, "", "expected a problem config (a map)");
  std::string out = text;
  bool ok = true;
  for (const ConfigBlock& b : blocks) {
    auto next = splice(out, b);
    if (!next) {
      ok = false;
      break;
    }
    out = std::move(*next);
  }
  // The line-wise replacement must have changed exactly the blocks' keys.
  if (ok) {
    try {
      const YAML::Node after = YAML::Load(out);  // const: lookups add no keys
      std::set<std::string> replaced;
      for (const ConfigBlock& b : blocks) replaced.insert(b.key);
      ok = after.IsMap();
      std::size_t expected = 0;
      for (const auto& kv : before) {
        const std::string key = kv.first.as<std::string>();
        ++expected;
        if (!replaced.count(key) && !(after[key].IsDefined() && dump(after[key]) == dump(kv.second))) ok = false;
      }
      for (const ConfigBlock& b : blocks) {
        if (!before[b.key].IsDefined()) ++expected;
        if (!(after[b.key].IsDefined() && dump(after[b.key]) == dump(YAML::Load(b.text)[b.key]))) ok = false;
      }
      if (ok && after.size() != expected) ok = false;
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  return ok ? out : emitConfigWith(text, blocks, name);
}

}  // namespace editor

}  // namespace mbm
