// mbm profile: what makes a dataset's problems easy or hard, before and after planners run:
// start and goal clearance, the start-goal distance, whether the straight motion is valid, and
// with results their difficulty (success and median time over every planner).
#include "commands.h"

#include <mbm/benchmark.h>
#include <mbm/dataset_profile.h>
#include <mbm/error.h>
#include <mbm/planning.h>
#include <mbm/problem_config.h>
#include <mbm/report.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace mbm::app {

namespace fs = std::filesystem;

namespace {

/// A dataset folder's robot (from `robot_arg`, else its manifest) and problems, loaded once for
/// its profile and for the runs that measure its difficulty.
struct LoadedDataset {
  std::string name;
  std::optional<DatasetManifest> manifest;
  RobotModelPtr model;
  std::vector<BenchmarkProblem> problems;
};

LoadedDataset loadDatasetFolder(const std::string& dir, const std::string& robot_arg, bool sensed,
                                const ResourceResolver& resolver) {
  if (!fs::is_directory(dir)) throw InputError(dir, "", "expected a dataset folder, no such folder");
  LoadedDataset d;
  d.manifest = loadDatasetManifest(dir, resolver);
  std::string robot = robot_arg;
  if (robot.empty()) {
    if (!d.manifest) throw InputError("--robot", "", "required: " + dir + " has no config.yaml naming its robot");
    robot = d.manifest->robot;
  }
  d.model = loadRobot(robot, resolver, false);
  d.problems = loadBenchmarkProblems(d.model, dir, resolver, {}, sensed);
  if (d.problems.empty()) throw InputError(dir, "", "expected problems (sceneNNNN.yaml with requestNNNN.yaml), found none");
  const fs::path p(dir);
  d.name = p.filename().empty() ? p.parent_path().filename().string() : p.filename().string();
  return d;
}

}  // namespace

DatasetProfile profileDatasetFolder(const std::string& dir, const std::string& robot_arg, bool sensed,
                                    const ResourceResolver& resolver) {
  const LoadedDataset d = loadDatasetFolder(dir, robot_arg, sensed, resolver);
  return profileProblems(d.name, d.problems);
}

namespace {

struct ProfileArgs {
  std::vector<std::string> datasets;
  std::string reference, robot, reference_robot, results, out, gnuplot = "gnuplot", planner;
  int runs = 3;
  double timeout = 10.0;
  unsigned jobs = 0;
  std::uint64_t seed = 1;
  bool sensed = false;
};

/// Difficulty by one planner: `runs` runs of it on every problem (mbm benchmark into `out`,
/// resumed when run before with the same settings).
void measureDifficulty(DatasetProfile& profile, const LoadedDataset& d, const ProfileArgs& o, const fs::path& out) {
  const fs::path config = d.manifest ? d.manifest->ompl_file : fs::path();
  const PlannerRegistry registry = config.empty() ? PlannerRegistry() : PlannerRegistry::fromYaml(config);
  BenchmarkOptions b;
  b.planners = registry.resolveSweep(o.planner);
  if (b.planners.size() != 1) throw InputError("--planner", "", "expected one planner, not a sweep: '" + o.planner + "'");
  b.runs = o.runs;
  b.timeout = o.timeout;
  b.threads = o.jobs;
  b.seed = o.seed;
  b.out_dir = out;
  b.resume = true;
  // Difficulty is the time to a path valid at the validation resolution, as a MoveIt-style
  // checker (and the original) counts it: no continuous-time certificate (its distance queries
  // take minutes a path on concave meshes, the real UR5's) and no simplification, which are
  // timed apart and change no run's time.
  b.certify = false;
  b.simplify = false;
  b.robot_name = d.model->name();
  std::printf("  %s: %s x %d runs per problem (%.3g s each at most) -> %s\n", profile.dataset.c_str(), o.planner.c_str(),
              o.runs, o.timeout, out.c_str());
  std::fflush(stdout);
  const BenchmarkSummary s = runBenchmark(d.problems, b);
  if (s.interrupted) throw InputError("mbm profile", "", "interrupted; run the same command again to continue");
  addDifficulty(profile, readResults(s.database));
}

void printTable(const DatasetProfile& p, const DatasetProfile* ref) {
  std::printf("%s: %zu problems%s\n", p.dataset.c_str(), p.problems.size(),
              ref ? (" (against " + ref->dataset + ")").c_str() : "");
  std::printf("  %-24s %6s %12s", "measure", "n", "median");
  if (ref) std::printf(" %6s %12s %9s %8s", "ref n", "ref median", "D / diff", "p");
  std::printf("\n");
  for (const ProfileMeasure& m : profileMeasures(p, ref)) {
    auto v = [&](double x) {
      char t[32];
      if (std::isnan(x)) return std::string("-");
      if (m.unit == "s") std::snprintf(t, sizeof t, "%.3g ms", x * 1e3);
      else std::snprintf(t, sizeof t, "%.3g %s", x, m.unit.c_str());
      return std::string(t);
    };
    std::printf("  %-24s %6zu %12s", m.name.c_str(), m.n, v(m.median).c_str());
    if (ref) std::printf(" %6zu %12s %9.3g %8.3g", m.ref_n, v(m.ref_median).c_str(), m.d, m.p);
    std::printf("\n");
  }
}

}  // namespace

CommandRun addProfileCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<ProfileArgs>();
  CLI::App* cmd = app.add_subcommand(
      "profile",
      "Per problem of datasets: start and goal clearance, start-goal distance, whether the straight motion is\n"
      "valid, and the difficulty (time quantiles, unsolved runs) by a fixed planner or from results\n"
      "  mbm profile DATASET... [--reference DATASET] [--planner P --runs N --timeout T] [--results DB] [--out DIR]\n"
      "With --reference, every measure is compared (Kolmogorov-Smirnov for distributions, Fisher for shares).\n"
      "Writes DIR/index.html (plots and tables), DIR/profile.json and a CSV per dataset; prints the table.\n"
      "mbm report DB --profile DATASET adds a profile to a report.");
  cmd->add_option("datasets", o->datasets, "Dataset folders (sceneNNNN.yaml, requestNNNN.yaml, config.yaml)")->required();
  cmd->add_option("--reference", o->reference, "A dataset to compare with (e.g. the original's)");
  cmd->add_option("--robot", o->robot, "Robot description YAML, URDF, or a built-in name (default: each dataset's config.yaml)");
  cmd->add_option("--reference-robot", o->reference_robot, "The reference's robot (default: --robot, else its config.yaml)");
  cmd->add_option("--planner", o->planner,
                  "Measure difficulty with this planner (as mbm benchmark --planners takes one: RRTConnect, "
                  "RRTConnect:range=0.5, a config of the dataset's ompl_planning.yaml)");
  cmd->add_option("--runs", o->runs, "Runs per problem with --planner")->capture_default_str();
  cmd->add_option("--timeout", o->timeout, "Seconds per run with --planner")->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads with --planner (default: one per core)");
  cmd->add_option("--seed", o->seed, "Seed of the --planner runs")->capture_default_str();
  cmd->add_option("--results", o->results, "Difficulty from a results database of benchmarks on these datasets instead");
  cmd->add_option("--out", o->out, "Output folder (default: DATASET/profile for one dataset; required for several)");
  cmd->add_flag("--sensed", o->sensed, "Profile the sensed scenes (scene_sensedNNNN.yaml)");
  cmd->add_option("--gnuplot", o->gnuplot, "The gnuplot program")->capture_default_str();
  return [o, &global]() {
    const ResourceResolver resolver = makeResolver(global);
    if (!o->planner.empty() && !o->results.empty())
      throw InputError("--results", "", "expected --planner or --results, not both");
    if (o->runs < 1) throw InputError("--runs", "", "expected at least 1, got " + std::to_string(o->runs));
    if (!(o->timeout > 0)) throw InputError("--timeout", "", "expected a positive number of seconds");
    if (o->out.empty() && o->datasets.size() > 1) throw InputError("--out", "", "required with several datasets");
    const fs::path out = o->out.empty() ? fs::path(o->datasets.front()) / "profile" : fs::path(o->out);
    std::vector<LoadedDataset> loaded;
    std::vector<DatasetProfile> profiles;
    for (const std::string& d : o->datasets) {
      loaded.push_back(loadDatasetFolder(d, o->robot, o->sensed, resolver));
      profiles.push_back(profileProblems(loaded.back().name, loaded.back().problems));
    }
    std::optional<LoadedDataset> loaded_reference;
    std::optional<DatasetProfile> reference;
    const std::string ref_robot = o->reference_robot.empty() ? o->robot : o->reference_robot;
    if (!o->reference.empty()) {
      loaded_reference = loadDatasetFolder(o->reference, ref_robot, o->sensed, resolver);
      reference = profileProblems(loaded_reference->name, loaded_reference->problems);
    }
    if (!o->results.empty()) {
      const ResultsSet set = readResults(o->results);
      std::size_t matched = 0;
      for (DatasetProfile& p : profiles) matched += addDifficulty(p, set);
      if (reference) matched += addDifficulty(*reference, set);
      if (matched == 0)
        throw InputError(o->results, "experiments",
                         "expected runs on the problems of " + o->datasets.front() + " (e.g. " +
                             profiles.front().problems.front().name + "), found none");
    }
    if (!o->planner.empty()) {
      for (std::size_t i = 0; i < profiles.size(); ++i)
        measureDifficulty(profiles[i], loaded[i], *o, out / "difficulty" / (std::to_string(i + 1) + "-" + loaded[i].name));
      if (reference)
        measureDifficulty(*reference, *loaded_reference, *o, out / "difficulty" / ("reference-" + loaded_reference->name));
    }
    ReportOptions options;
    options.out = out;
    options.gnuplot = o->gnuplot;
    const ReportOutput r = writeProfileReport(profiles, reference ? &*reference : nullptr, options);
    for (const DatasetProfile& p : profiles) printTable(p, reference ? &*reference : nullptr);
    if (reference) printTable(*reference, nullptr);
    std::printf("profile: %s (%s)\n", r.index.c_str(), (out / "profile.json").c_str());
    return 0;
  };
}

}  // namespace mbm::app
