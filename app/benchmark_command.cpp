// mbm benchmark: every problem of a dataset x planner x run; PlannerArena database, OMPL
// logs and a CSV.
#include "commands.h"
#include "progress.h"

#include <mbm/benchmark.h>
#include <mbm/benchmark_results.h>
#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/problem_config.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace mbm::app {

namespace {

struct BenchmarkCli {
  std::string dataset, robot, planners, config, out;
  int runs = 10;
  double timeout = 10.0;
  unsigned jobs = 0;
  std::uint64_t seed = 1;
  double segment_fraction = 0.005;
  bool resume = false;
  bool no_simplify = false;
  bool no_certify = false;
  bool sensed = false;
  std::string shard;
  std::string problems, train, experience;
};

}  // namespace

CommandRun addBenchmarkCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<BenchmarkCli>();
  CLI::App* cmd = app.add_subcommand(
      "benchmark",
      "Benchmark planners on every problem of a dataset folder (sceneNNNN.yaml + requestNNNN.yaml).\n"
      "  mbm benchmark DATASET --robot R --planners RRTConnect,BiEST:range=0.5 --runs N --timeout T --out DIR\n"
      "  mbm benchmark DATASET --sensed ...   (the sensed scenes, scene_sensedNNNN.yaml)\n"
      "Writes DIR/results.db (PlannerArena), DIR/logs/*.log (OMPL benchmark logs) and DIR/summary.csv.\n"
      "An interrupted benchmark continues with --resume (finished runs are kept and skipped).");
  cmd->add_option("dataset", o->dataset, "Dataset folder")->required();
  cmd->add_option("--robot", o->robot,
                  "Robot description YAML, URDF, or a built-in robot name (default: the dataset's config.yaml)");
  cmd->add_option("--planners", o->planners,
                  "Comma-separated planners: OMPL types, config names from --config, with :param=value; "
                  "param=LO..HI:STEP sweeps a parameter, several make a grid (RRTConnect:range=0.1..2.0:0.1 "
                  "runs RRTConnect[range=0.1] ... RRTConnect[range=2]) "
                  "(default: the dataset's verification planner, else RRTConnect)");
  cmd->add_option("--config", o->config,
                  "MoveIt ompl_planning.yaml with planner_configs (default: the dataset's ompl_config)");
  cmd->add_option("--runs", o->runs, "Runs per problem and planner")->capture_default_str();
  cmd->add_option("--timeout", o->timeout, "Seconds per run")->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads (default: one per core)");
  cmd->add_option("--seed", o->seed, "Seed; each run's seed derives from it and the run's index")->capture_default_str();
  cmd->add_option("--segment-fraction", o->segment_fraction, "Motion checking resolution")->capture_default_str();
  cmd->add_flag("--no-simplify", o->no_simplify, "Skip path simplification");
  cmd->add_flag("--no-certify", o->no_certify,
                "Skip the continuous-time certificate of solutions (then an exact solution valid at the "
                "validation resolution counts as solved, and the results have no \"solution certified\" "
                "or \"solution min clearance\")");
  cmd->add_flag("--sensed", o->sensed,
                "Plan in the problems' sensed scenes (scene_sensedNNNN.yaml: OctoMaps, from mbm sense or "
                "mbm generate --sensed) instead of sceneNNNN.yaml; experiments are named DATASET/NNNN sensed");
  cmd->add_flag("--resume", o->resume, "Continue the benchmark in --out, skipping finished runs");
  cmd->add_option("--problems", o->problems,
                  "Only these problems: numbers and ranges (1-50, 51-100, 1-10,15), or a split the dataset's "
                  "config.yaml records (train, test: mbm generate --split)");
  cmd->add_option("--train", o->train,
                  "Experience planners (configs with experience: thunder or lightning, e.g. the original's "
                  "ThunderConfig): plan these problems first (numbers, ranges or a split, as --problems) to build "
                  "each one's database, OUT/experience/PLANNER.db; the runs then use it");
  cmd->add_option("--experience", o->experience,
                  "Experience planners: start from this database (OUT/experience/PLANNER.db of an earlier benchmark)");
  cmd->add_option("--shard", o->shard,
                  "i/N: run only every N-th (problem, planner, run) task, starting with task i (a cluster task's "
                  "share; each run keeps its seed). `mbm merge OUT SHARD_DIR...` joins the shards' outputs; "
                  "`mbm slurm benchmark` runs them as a Slurm job array");
  cmd->add_option("--out", o->out, "Output folder (default: DATASET/benchmark-N, the first N not taken)");
  return [o, &global]() {
    const Shard shard = o->shard.empty() ? Shard{} : parseShard(o->shard);
    const ResourceResolver resolver = makeResolver(global);
    std::error_code ec;
    if (!std::filesystem::is_directory(o->dataset, ec))
      throw InputError(o->dataset, "", std::filesystem::exists(o->dataset, ec)
                                           ? "not a folder (expected a dataset folder with sceneNNNN.yaml files)"
                                           : "no such folder (expected a dataset folder with sceneNNNN.yaml files)");
    // A generated dataset's manifest gives what the command line leaves out.
    const auto manifest = loadDatasetManifest(o->dataset, resolver);
    std::string robot = o->robot;
    if (robot.empty()) {
      if (!manifest)
        throw InputError("--robot", "", "required: " + o->dataset + " has no config.yaml naming its robot");
      robot = manifest->robot;
    }
    const RobotModelPtr model = loadRobot(robot, resolver, false);
    std::filesystem::path config = o->config.empty() ? std::filesystem::path() : resolver.resolve(o->config);
    if (config.empty() && manifest) config = manifest->ompl_file;
    const PlannerRegistry registry = config.empty() ? PlannerRegistry() : PlannerRegistry::fromYaml(config);
    std::string planners = o->planners;
    if (planners.empty()) planners = manifest && !manifest->planner.empty() ? manifest->planner : "RRTConnect";
    std::filesystem::path out = o->out;
    if (out.empty()) {
      // The first free benchmark-N; with --resume the last one taken.
      auto folder = [&](int n) { return std::filesystem::path(o->dataset) / ("benchmark-" + std::to_string(n)); };
      int n = 1;
      while (std::filesystem::exists(folder(n))) ++n;
      out = folder(o->resume && n > 1 ? n - 1 : n);
    }
    BenchmarkOptions opts;
    for (const std::string& spec : PlannerRegistry::splitSpecs(planners))
      for (PlannerConfig& pc : registry.resolveSweep(spec)) opts.planners.push_back(std::move(pc));
    opts.runs = o->runs;
    opts.timeout = o->timeout;
    opts.threads = o->jobs;
    opts.seed = o->seed;
    opts.segment_fraction = o->segment_fraction;
    opts.simplify = !o->no_simplify;
    opts.certify = !o->no_certify;
    opts.out_dir = out;
    opts.resume = o->resume;
    opts.shard = shard;
    opts.robot_name = model->name();
    const auto all = loadBenchmarkProblems(model, o->dataset, resolver, {}, o->sensed);
    const Splits splits = manifest ? manifest->split : Splits{};
    const int samples = manifest ? manifest->samples : 0;
    const auto problems = o->problems.empty() ? all : selectProblems(all, o->problems, splits, samples, o->dataset);
    if (!o->train.empty()) {
      opts.train = selectProblems(all, o->train, splits, samples, o->dataset);
      if (std::none_of(opts.planners.begin(), opts.planners.end(), [](const PlannerConfig& p) { return !experienceOf(p).empty(); }))
        throw InputError("--train", "", "trains experience planners, and none of --planners is one (a config with "
                                        "experience: thunder or lightning, or PLANNER:experience=thunder)");
    }
    opts.experience = o->experience;
    ProgressLine line("runs");
    opts.on_progress = [&](const BenchmarkProgress& p) {
      line.update(p.done, p.total, p.elapsed, std::to_string(p.solved) + " solved");
    };
    // Ctrl-C: finish cleanly (outputs for the finished runs), so --resume can continue.
    std::optional<InterruptGuard> guard(std::in_place);
    opts.stop = guard->flag();
    const BenchmarkSummary s = runBenchmark(problems, opts);
    guard.reset();
    std::printf("%zu %s problems x %zu planners x %d runs%s: %zu runs done (%zu solved), %zu already recorded\n",
                problems.size(), o->sensed ? "sensed" : "geometric", opts.planners.size(), opts.runs,
                shard.whole() ? "" : (", shard " + shard.text() + " (every " + std::to_string(shard.count) + "th run)").c_str(),
                s.progress.done, s.progress.solved, s.progress.skipped);
    // Per planner, over every run recorded (earlier ones too, after --resume).
    const auto tallies = ResultsDatabase(s.database).plannerTallies();
    std::size_t width = 7;
    for (const auto& t : tallies) width = std::max(width, t.planner.size());
    auto seconds = [](double x) {
      char text[32];
      if (x < 1.0)
        std::snprintf(text, sizeof text, "%.3g ms", x * 1e3);
      else
        std::snprintf(text, sizeof text, "%.3g s", x);
      return std::string(text);
    };
    std::printf("  %-*s  %6s  %6s  %12s  %12s\n", static_cast<int>(width), "planner", "runs", "solved", "median time",
                "mean time");
    for (const auto& t : tallies)
      std::printf("  %-*s  %6zu  %6zu  %12s  %12s\n", static_cast<int>(width), t.planner.c_str(), t.runs, t.solved,
                  seconds(t.median_time).c_str(), seconds(t.mean_time).c_str());
    std::printf("  database: %s\n  logs:     %s\n  csv:      %s\n", s.database.c_str(), s.logs_dir.c_str(),
                s.csv.c_str());
    if (s.interrupted) {
      std::fprintf(stderr, "mbm: interrupted; continue with the same command and --resume\n");
      return 130;
    }
    return 0;
  };
}

}  // namespace mbm::app
