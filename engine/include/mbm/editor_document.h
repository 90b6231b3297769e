// What the editor edits: a problem config and the nominal scene, queries and variation it
// names, with an undo stack. Plain classes, no GUI: the editor's panels change the document
// only through these calls, and tests drive them without a window.
//
//   EditorDocument doc = EditorDocument::openConfig("configs/problems/box_panda.yaml", resolver);
//   doc.setObjectPose("can", pose, "drag can");   // one undo step per drag (merge key)
//   doc.undo();
//   doc.save();                                    // only the files that changed are written
#pragma once

#include <mbm/generator.h>
#include <mbm/paths.h>
#include <mbm/problem_config.h>
#include <mbm/scene.h>
#include <mbm/scene_sampler.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mbm {

/// The queries YAML text of a query set, in the original's layout (goal_queries / start_queries
/// lists of {objects, tag, offset {position, orientation, position_tol, orientation_tol},
/// attached}); loadQueries() of it gives the same set back.
std::string queriesToYaml(const QuerySet& queries);
/// The variation YAML text (a list of {names, position, orientation, type}); loadVariations()
/// of it gives the same variations back.
std::string variationsToYaml(const std::vector<Variation>& variations);

/// Everything an edit can change. Compared and copied whole: an undo step holds two of them.
struct EditorContents {
  PlanningScene scene;                // the nominal scene as in its file (no base offset)
  QuerySet queries;
  std::vector<Variation> variations;
  Pose base_offset = Pose::Identity();
  std::vector<EeOffset> ee_offsets;   // the config's; may be empty (loose files)
};
/// Exact equality (every number bit for bit; meshes by identity or contents). ObjectQuery::field
/// (where a query was read, for messages) is not compared.
bool operator==(const EditorContents& a, const EditorContents& b);

class EditorDocument {
 public:
  /// A problem config and its scene, queries and variation (each must exist, as for
  /// loadProblemConfig()). URDF scenes (the kitchen) are opened read-only as far as objects go
  /// (sceneIsUrdf()). Throws InputError as the CLI.
  static EditorDocument openConfig(const std::filesystem::path& config, const ResourceResolver& resolver);
  /// A robot and a scene YAML, no config (save() writes the scene only; saveAs() makes a config).
  static EditorDocument openScene(const std::string& robot, const std::filesystem::path& scene,
                                  const ResourceResolver& resolver);
  /// A robot and an empty scene, not yet saved anywhere.
  static EditorDocument create(const std::string& robot);

  const EditorContents& contents() const { return current_; }
  const PlanningScene& scene() const { return current_.scene; }
  const QuerySet& queries() const { return current_.queries; }
  const std::vector<Variation>& variations() const { return current_.variations; }
  /// The config as loaded (files resolved), if the document has one.
  const std::optional<ProblemConfig>& config() const { return config_; }
  const std::string& robot() const { return robot_; }  // for loadRobot()
  bool sceneIsUrdf() const { return scene_is_urdf_; }
  /// The file save() writes first: the config, else the scene; empty for a new document.
  std::filesystem::path file() const;

  // --- Edits: each is one undo step; an edit that changes nothing adds none. Consecutive
  // edits with the same non-empty `merge` key (a drag, a slider) make one step (none if they
  // end where they began). Object ids that do not exist, indices out of range, bad values
  // (non-finite poses, non-positive dimensions, negative tolerances): InputError, and nothing
  // changes. With a URDF scene, object and robot-state edits are InputErrors.

  /// Object pose in the scene file's frame (objectPose(): the object pose times its first shape's).
  void setObjectPose(const std::string& id, const Pose& pose, const std::string& merge = "");
  /// Dimensions of one shape of an object (box: x y z; sphere: r; cylinder, cone: height r; a
  /// mesh file: its scale x y z, the mesh loaded again).
  void setShapeDimensions(const std::string& id, std::size_t shape, const std::vector<double>& dimensions,
                          const std::string& merge = "");
  /// A new object of one primitive (box, sphere, cylinder, cone) or a mesh (Shape::mesh loaded,
  /// e.g. with loadMeshFile), with a fresh id made from `base_name` ("box", "box_1", ...). The
  /// shape pose is `pose`, in the frame_id of the scene's first object. Returns the id.
  std::string addObject(const Shape& shape, const Pose& pose, const std::string& base_name);
  /// A copy next to the original (moved 10 cm along world x), with a fresh id ("can" -> "can_1",
  /// "can_1" -> "can_2") and the original's colour, after it in the object list. Returns the id.
  std::string duplicateObject(const std::string& id);
  /// Removes the object, its colour, and its name from variations (entries left empty go).
  /// Queries that name it stay (they would fail to generate: the caller warns).
  void deleteObject(const std::string& id);
  /// Renames an object everywhere: scene, colours, allowed collision matrix, queries,
  /// variations. InputError when the new id is empty, taken or "World".
  void renameObject(const std::string& id, const std::string& new_id);

  /// Query `index` of the goal (or start) list.
  void setQuery(bool goal, std::size_t index, const ObjectQuery& query, const std::string& merge = "");
  void addQuery(bool goal, const ObjectQuery& query);
  void deleteQuery(bool goal, std::size_t index);

  void setVariation(std::size_t index, const Variation& variation, const std::string& merge = "");
  void addVariation(const Variation& variation);
  void deleteVariation(std::size_t index);

  void setBaseOffset(const Pose& offset, const std::string& merge = "");
  /// End-effector `index` of contents().ee_offsets; `tip` must name a link for a config's
  /// ee_offset list and be empty for a single ee_offset.
  void setEeOffset(std::size_t index, const EeOffset& offset, const std::string& merge = "");

  /// Joint values of the scene's robot state (robot_state.joint_state), e.g. from the robot
  /// panel's sliders: a scene edit like any other. Joints the state lacks are added.
  void setRobotJoints(const std::vector<std::string>& names, const std::vector<double>& values,
                      const std::string& merge = "");

  // --- Undo ---
  bool canUndo() const;
  bool canRedo() const;
  void undo();
  void redo();
  /// The label of the step undo() (redo()) would take back (e.g. "move can"); empty if none.
  std::string undoLabel() const;
  std::string redoLabel() const;
  /// Ends the current merge: the next edit starts a new step even with the same key (a drag
  /// released, then grabbed again).
  void endMerge();
  /// Increases with every change, undo and redo included, and when save() or saveAs() writes
  /// (dirty(), file() change): views redraw when it moves.
  std::uint64_t revision() const { return revision_; }

  // --- Saving ---
  /// Whether any file would change on save().
  bool dirty() const;
  /// Writes the files whose contents changed since they were loaded or saved, in place and
  /// atomically; a file that did not change is not written (its bytes stay). A changed offset
  /// rewrites only that field of the config (the rest of its text stays as written).
  /// Throws InputError naming the file when it cannot be written: the contents are unchanged
  /// and the document stays dirty (files written before the failing one count as saved).
  /// Without a config (openScene()) only the scene can be saved: changed queries, variations
  /// or offsets are an InputError (use saveAs()); a new document (create()) needs saveAs().
  void save();
  /// Writes everything under a new config file CONFIG (NAME.yaml) with its scene, queries and
  /// variation beside it (NAME_scene.yaml, NAME_queries.yaml, NAME_variation.yaml; files the
  /// document had unchanged, e.g. URDF scenes, mesh files, the OMPL config, the sensors file,
  /// are referred to where they are: package:// URIs as the old config wrote them, other files
  /// by absolute path). The document then lives there. A document without a config takes
  /// ompl_config, sensors, planning_group, samples and ee_offset from mbm's first config
  /// (configs/problems) for the same robot; InputError when there is none. Throws InputError
  /// when a file cannot be written or the written config does not load.
  void saveAs(const std::filesystem::path& config);

 private:
  struct Step {
    std::string label, merge;
    EditorContents before, after;
  };
  void apply(const std::string& label, const std::string& merge, const EditorContents& next);
  void requireObjects() const;  // InputError for URDF scenes

  EditorContents current_, saved_;
  std::vector<Step> undo_, redo_;
  bool merge_open_ = false;
  std::uint64_t revision_ = 0;
  std::optional<ProblemConfig> config_;
  std::string config_text_;  // the config as read, for rewriting only the fields that changed
  std::string robot_;
  bool scene_is_urdf_ = false;
  std::filesystem::path scene_file_, queries_file_, variation_file_;
  ResourceResolver resolver_;  // as opened with: mesh files, saveAs()'s config
};

}  // namespace mbm
