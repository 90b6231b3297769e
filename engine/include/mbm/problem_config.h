// The original MotionBenchMaker's problem configs (configs/problems/*.yaml): which robot, scene,
// variation, queries and sensors make a dataset, and how the robot stands in the scene.
//
//   ProblemConfig c = loadProblemConfig("box_panda.yaml", resolver);
//   c.scene_file, c.queries_file, ...   // resolved files
#pragma once

#include <mbm/index_set.h>
#include <mbm/math.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mbm {

class ResourceResolver;

/// An end-effector offset: the query pose is where the tip frame times `offset` must be.
struct EeOffset {
  Pose offset = Pose::Identity();
  std::string tip;  // a link; empty: the planning group's tip
};

/// What mbm generate records beside the original's fields, in the manifest's `mbm:` section.
struct GenerationRecord {
  bool present = false;
  std::string version;
  std::string source_config;  // the config the dataset was generated from
  std::string robot;          // the robot as resolved (a file or a built-in name)
  std::string robot_name;
  std::uint64_t seed = 1;
  int samples = 0;
  bool verify = true;
  std::string planner;
  double planner_timeout = 0.0;
  int max_tries = 0;
  /// Generated with sensing (mbm generate --sensed): queries and verification in the scene
  /// and its OctoMap together, so the sensed problems are valid too. Written when true.
  bool sensed = false;
  /// Named splits of the problems (mbm generate --split), "train=80,test=20"; empty: none.
  std::string split;
};

struct ProblemConfig {
  std::filesystem::path file;  // where it was read from

  // Each as written (a package:// URI or a path) and resolved.
  std::string robot_description;
  std::filesystem::path robot_file;
  std::string ompl_config;
  std::filesystem::path ompl_file;
  std::string scene;
  std::filesystem::path scene_file;
  bool scene_is_urdf = false;
  std::string queries;
  std::filesystem::path queries_file;
  std::string variation;
  std::filesystem::path variation_file;
  std::string sensors;  // read and kept (the sensing stage uses it)
  std::filesystem::path sensors_file;

  std::string planning_group;
  int samples = 0;
  /// Moves the whole scene (the original applies it to every object, so that the robot's
  /// base lands where it should stand).
  Pose base_offset = Pose::Identity();
  /// One per end-effector; several (each naming its tip) for multi-tip problems.
  std::vector<EeOffset> ee_offsets;
  bool ee_offset_list = false;  // ee_offset was written as a list (multi-tip)
  /// Multi-tip only: true: every end-effector takes its offset from the same object query
  /// (a hand's fingertips on one object); false: each its own object (both arms).
  bool ee_dependency = false;
  /// mbm's extension (`ik_approximate: D`): several end-effectors accept the closest IK state
  /// within D of the tolerances when none meets them all (GeneratorOptions::multi_tip_approximate;
  /// a command line's --ik-approximate wins). Unset: 0.05, the original's.
  std::optional<double> ik_approximate;
  /// mbm's extension (`compat: original` or `original-code`): generate as the original does where
  /// its choices shape the datasets (ProblemGenerator, docs/FIDELITY.md); empty: mbm's own
  /// behaviour. A command line's --compat wins.
  std::string compat;
  /// Whether `compat` (a config's key or --compat) generates as the original does: "original"
  /// or "original-code".
  static bool originalCompat(const std::string& compat) {
    return compat == "original" || compat == "original-code";
  }

  GenerationRecord generation;  // the manifest's mbm: section, if any
};

/// Reads a problem config. Every file it names must exist (InputError naming the config, the
/// field and every place tried); `robot_override` (a file or built-in robot name, may be
/// empty) replaces robot_description, e.g. a flattened URDF's description where the original
/// names a .xacro. Throws InputError for missing or malformed fields.
ProblemConfig loadProblemConfig(const std::filesystem::path& file, const ResourceResolver& resolver,
                                const std::string& robot_override = "");

/// The config as YAML in the original's layout, with `record` as an `mbm:` section. Relative
/// paths are written absolute, so the text reads the same from any folder.
std::string problemConfigToYaml(const ProblemConfig& config, const GenerationRecord& record);

/// A file as a manifest records it: `package://mbm/...` for mbm's own data (so that a dataset
/// of built-ins reads the same on any machine), else the absolute path.
std::string portablePath(const std::filesystem::path& file);

/// What `mbm benchmark DIR` needs from a dataset's manifest (DIR/config.yaml).
struct DatasetManifest {
  std::filesystem::path file;
  std::string robot;                 // a robot file or built-in name, for loadRobot()
  std::filesystem::path ompl_file;   // empty when the manifest's ompl_config is not found
  std::string planner;               // the verification planner, if any
  int samples = 0;                   // mbm.samples (0: not a generated dataset's manifest)
  Splits split;                      // mbm.split, empty when the dataset has none
};
/// Reads DIR/config.yaml, if there is one. Only robot_description (or mbm.robot) must
/// resolve; an ompl_config that does not is a warning. Throws InputError.
std::optional<DatasetManifest> loadDatasetManifest(const std::filesystem::path& dir,
                                                   const ResourceResolver& resolver);
/// The robot a dataset's problems are for: `given` when not empty, else its manifest's. Throws
/// InputError naming `field` ("--robot") when it has no manifest.
std::string datasetRobot(const std::filesystem::path& dir, const std::string& given, const ResourceResolver& resolver,
                         const std::string& field = "--robot");

}  // namespace mbm
