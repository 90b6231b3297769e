// The mbm subcommands. Each registers its options on the CLI app and returns a callback
// run after parsing; main() maps mbm::InputError to exit status 2.
#pragma once

#include <mbm/paths.h>
#include <mbm/report.h>

#include <CLI/CLI.hpp>

#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace mbm::app {

/// Options every subcommand shares.
struct GlobalOptions {
  std::vector<std::string> packages;  // --packages DIR (repeatable)
};

/// "a,b,,c" -> {"a", "b", "", "c"}, as std::getline splits (a trailing comma adds nothing).
inline std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

/// The exit status a command's run function returns.
using CommandRun = std::function<int()>;

CommandRun addCheckCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addPlanCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addBenchmarkCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addGenerateCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addRobotCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addSuiteCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addDemoCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addRenderCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addEditorCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addSenseCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addReportCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addProfileCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addMergeCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addSlurmCommand(CLI::App& app, const GlobalOptions& global);
CommandRun addExportCommand(CLI::App& app, const GlobalOptions& global);

/// The profile of a dataset folder's problems (mbm profile): its robot from `robot` or the
/// dataset's config.yaml. Throws InputError.
DatasetProfile profileDatasetFolder(const std::string& dir, const std::string& robot, bool sensed,
                                    const ResourceResolver& resolver);

/// Writes scene_sensedNNNN.yaml (and .pcd / .bt) beside every problem of a dataset folder that
/// lacks one (`all`: every problem), with the sensors file given (empty: the manifest's), the
/// cameras as `compat` says ("original": the original's, originalCameras(); "mbm": mbm's own;
/// empty: the manifest's compat). Returns the number written.
int senseDatasetFolder(const std::string& dir, const std::string& sensors, bool pointcloud, bool octree, bool all,
                       const ResourceResolver& resolver, const std::string& compat = "");

/// Writes sceneNNNN.png beside every problem of a dataset folder that lacks one (generate and
/// suite generate --render). Returns the number written.
int renderDatasetFolder(const std::string& dir, const std::string& robot, const ResourceResolver& resolver);

/// The resolver for package:// URIs: --packages folders first, then $MBM_PACKAGE_PATH.
ResourceResolver makeResolver(const GlobalOptions& global);

}  // namespace mbm::app
