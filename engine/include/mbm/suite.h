// The prefabricated suite: every built-in problem config (configs/problems/ENV_ROBOT.yaml) as a
// dataset folder OUT/ENV_ROBOT, for `mbm suite list` and `mbm suite generate`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mbm {

class ResourceResolver;

struct SuiteEntry {
  std::string name;   // e.g. "bookshelf_small_baxter"
  std::string robot;  // the robot part of the name, e.g. "baxter"
  std::string scene;  // the environment part, e.g. "bookshelf_small"
  std::filesystem::path config;
  int dof = 0;        // active joints of the planning group
  int samples = 0;    // the config's number of problems
};

/// The suite's datasets, by name, from the problem configs in `configs_dir` (normally
/// builtinConfigsDir() / "problems"). Loading a robot model per robot gives the dof.
std::vector<SuiteEntry> listSuite(const std::filesystem::path& configs_dir, const ResourceResolver& resolver);

/// Keeps the entries whose robot is in `robots` and whose scene is in `scenes` or starts with
/// one of them followed by '_' ("bookshelf" selects bookshelf_small, _tall and _thin); empty
/// lists select everything. Throws InputError for a name that selects nothing.
std::vector<SuiteEntry> selectSuite(const std::vector<SuiteEntry>& all, const std::vector<std::string>& robots,
                                    const std::vector<std::string>& scenes);

/// Problems present in a dataset folder (requestNNNN.yaml files; 0 when it does not exist).
int datasetProblems(const std::filesystem::path& dir);

}  // namespace mbm
