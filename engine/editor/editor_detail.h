// Private to mbm_editor: rewriting a problem config's text field by field, so that saving a
// changed offset keeps everything else the config says (comments, package:// URIs, key order).
#pragma once

#include <mbm/generator.h>
#include <mbm/math.h>
#include <mbm/problem_config.h>
#include <mbm/scene.h>
#include <mbm/scene_sampler.h>

#include <string>
#include <utility>
#include <vector>

namespace mbm::editor {

// Exact comparisons (every number bit for bit), the parts of operator==(EditorContents).
bool samePose(const Pose& a, const Pose& b);
bool sameScene(const PlanningScene& a, const PlanningScene& b);
/// Object, tag, offset, tolerances, attached; not where it was read (ObjectQuery::field).
bool sameQuery(const ObjectQuery& a, const ObjectQuery& b);
/// As sameQuery() without the object.
bool sameQueryBody(const ObjectQuery& a, const ObjectQuery& b);
bool sameQueries(const QuerySet& a, const QuerySet& b);
bool sameVariations(const std::vector<Variation>& a, const std::vector<Variation>& b);
bool sameEeOffset(const EeOffset& a, const EeOffset& b);
bool sameEeOffsets(const std::vector<EeOffset>& a, const std::vector<EeOffset>& b);

/// One top-level key of a config and its new text ("key: value\n" or a block of lines).
struct ConfigBlock {
  std::string key;
  std::string text;
};

/// `key: value`, the value quoted when a YAML reader would take it for something else.
ConfigBlock scalarBlock(const std::string& key, const std::string& value);
/// `base_offset:` with position and orientation (a quaternion that reads back exactly).
ConfigBlock baseOffsetBlock(const Pose& offset);
/// `ee_offset:` as a single pose or a list with ee_tip. Elements whose `unchanged[i]` is true
/// are written as `original_text`'s ee_offset[i] says (numbers as written there).
ConfigBlock eeOffsetBlock(const std::vector<EeOffset>& offsets, bool list, const std::vector<bool>& unchanged,
                          const std::string& original_text);

/// `text` with each block's top-level key replaced by the block (appended when absent); the
/// rest of the text stays byte for byte. Falls back to re-emitting the whole document (comments
/// lost, values kept) when the text's layout defeats a line-wise replacement. `name` names the
/// file in messages (InputError for text that is not a YAML map).
std::string rewriteConfigText(const std::string& text, const std::vector<ConfigBlock>& blocks,
                              const std::string& name);

/// The whole document re-emitted with the blocks set (no comments), e.g. a config made from a
/// template.
std::string emitConfigWith(const std::string& text, const std::vector<ConfigBlock>& blocks, const std::string& name);

}  // namespace mbm::editor
