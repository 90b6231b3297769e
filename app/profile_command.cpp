// mbm profile: what makes a dataset's problems easy or hard, before and after planners run:
// start and goal clearance, the start-goal distance, whether the straight motion is valid, and
// with results their difficulty (success and median time over every planner).
#include "commands.h"

#include <mbm/dataset_profile.h>
#include <mbm/error.h>
#include <mbm/problem_config.h>
#include <mbm/report.h>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace mbm::app {

namespace fs = std::filesystem;

DatasetProfile profileDatasetFolder(const std::string& dir, const std::string& robot_arg, bool sensed,
                                    const ResourceResolver& resolver) {
  if (!fs::is_directory(dir)) throw InputError(dir, "", "expected a dataset folder, no such folder");
  const auto manifest = loadDatasetManifest(dir, resolver);
  std::string robot = robot_arg;
  if (robot.empty()) {
    if (!manifest) throw InputError("--robot", "", "required: " + dir + " has no config.yaml naming its robot");
    robot = manifest->robot;
  }
  const RobotModelPtr model = loadRobot(robot, resolver, false);
  const auto problems = loadBenchmarkProblems(model, dir, resolver, {}, sensed);
  if (problems.empty()) throw InputError(dir, "", "expected problems (sceneNNNN.yaml with requestNNNN.yaml), found none");
  const fs::path p(dir);
  const std::string dataset = p.filename().empty() ? p.parent_path().filename().string() : p.filename().string();
  return profileProblems(dataset, problems);
}

namespace {

struct ProfileArgs {
  std::string dataset, robot, results, out, gnuplot = "gnuplot";
  bool sensed = false;
};

}  // namespace

CommandRun addProfileCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<ProfileArgs>();
  CLI::App* cmd = app.add_subcommand(
      "profile",
      "Per problem of a dataset: start and goal clearance, start-goal distance, whether the straight motion is\n"
      "valid, and with --results the difficulty (success and median time over every planner)\n"
      "  mbm profile DATASET [--results RESULTS.db] [--out DIR]\n"
      "Writes DIR/index.html (plots and a table) and DIR/profile.csv; mbm report DB --profile DATASET adds the\n"
      "same to a report.");
  cmd->add_option("dataset", o->dataset, "Dataset folder (sceneNNNN.yaml, requestNNNN.yaml, config.yaml)")->required();
  cmd->add_option("--robot", o->robot, "Robot description YAML, URDF, or a built-in name (default: the dataset's config.yaml)");
  cmd->add_option("--results", o->results, "A results database of benchmarks on this dataset (mbm benchmark's results.db)");
  cmd->add_option("--out", o->out, "Output folder (default: DATASET/profile)");
  cmd->add_flag("--sensed", o->sensed, "Profile the sensed scenes (scene_sensedNNNN.yaml)");
  cmd->add_option("--gnuplot", o->gnuplot, "The gnuplot program")->capture_default_str();
  return [o, &global]() {
    DatasetProfile profile = profileDatasetFolder(o->dataset, o->robot, o->sensed, makeResolver(global));
    if (!o->results.empty()) {
      const ResultsSet set = readResults(o->results);
      if (addDifficulty(profile, set) == 0)
        throw InputError(o->results, "experiments",
                         "expected runs on the problems of " + o->dataset + " (e.g. " + profile.problems.front().name +
                             "), found none");
    }
    ReportOptions options;
    options.out = o->out.empty() ? fs::path(o->dataset) / "profile" : fs::path(o->out);
    options.gnuplot = o->gnuplot;
    const ReportOutput out = writeProfileReport(profile, options);
    std::size_t straight = 0;
    for (const ProblemProfile& p : profile.problems) straight += p.straight_valid;
    std::printf("%zu problems of %s: the straight start-goal motion is valid in %zu\n", profile.problems.size(),
                profile.dataset.c_str(), straight);
    std::printf("profile: %s (%s)\n", out.index.c_str(), (options.out / "profile.csv").c_str());
    return 0;
  };
}

}  // namespace mbm::app
