// The benchmark runner: every problem x planner configuration x run, on worker threads, with
// results in the formats OMPL's tools and PlannerArena read (benchmark_results.h).
//
//   std::vector<BenchmarkProblem> problems = loadBenchmarkProblems(model, "datasets/box_panda", resolver);
//   BenchmarkOptions o;  o.planners = {registry.resolve("RRTConnect")};  o.out_dir = "results";
//   BenchmarkSummary s = runBenchmark(problems, o);
#pragma once

#include <mbm/benchmark_results.h>
#include <mbm/index_set.h>
#include <mbm/planning.h>
#include <mbm/shard.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mbm {

/// A problem to benchmark on: its name (the experiment's name) and parameters.
struct BenchmarkProblem {
  std::string name;  // e.g. "box_panda/0003"
  PlanningProblemPtr problem;
  std::vector<Property> parameters;  // experiment parameters, e.g. {"problem index", "INTEGER", "3"}
};

/// The problems of a dataset folder (sceneNNNN.yaml + requestNNNN.yaml). With `sensed`, the
/// scenes are the problems' scene_sensedNNNN.yaml (OctoMaps): experiments are named
/// "DATASET/NNNN sensed", and every experiment records its "representation" (geometric or
/// sensed) as a parameter. Throws InputError.
std::vector<BenchmarkProblem> loadBenchmarkProblems(const RobotModelPtr& model, const std::filesystem::path& dir,
                                                    const ResourceResolver& resolver,
                                                    const CollisionOptions& collision = {}, bool sensed = false);

/// The problems `spec` names: numbers and ranges ("1-50", "1-10,15") of their problem index, or
/// the name of one of `splits` (of a dataset of `samples` problems). Throws InputError naming
/// --problems for a spec that is malformed, names numbers past the last problem or problems the
/// folder lacks, or an unknown split (listing the dataset's).
std::vector<BenchmarkProblem> selectProblems(std::vector<BenchmarkProblem> problems, const std::string& spec,
                                             const Splits& splits, int samples, const std::filesystem::path& dataset);

/// Progress of a running benchmark, for a progress bar.
struct BenchmarkProgress {
  std::size_t done = 0;     // tasks finished (this session)
  std::size_t total = 0;    // tasks to run (this session)
  std::size_t skipped = 0;  // tasks already recorded (resume)
  std::size_t solved = 0;
  double elapsed = 0.0;  // seconds
};

struct BenchmarkOptions {
  std::vector<PlannerConfig> planners;
  int runs = 10;            // per problem and planner
  double timeout = 10.0;    // seconds per run
  unsigned threads = 0;     // worker threads; 0: one per core
  std::uint64_t seed = 1;   // run k of planner j on problem i gets a seed derived from (seed, task index)
  double segment_fraction = 0.005;      // motion checking resolution (fraction of the extent)
  double validation_fraction = 0.0005;  // a solution counts as solved only if valid at this
  bool simplify = true;                 // simplify solutions (OMPL's "simplified ..." properties)
  /// Certify each exact solution (and its simplification) in continuous time
  /// (path_certificate.h): "solution certified" and "solution min clearance" in the results; a
  /// solution counts as solved only when certified. Off: those properties are left out.
  bool certify = true;
  double progress_interval = 0.05;      // seconds between progress samples of optimizing planners
  std::filesystem::path out_dir;        // results.db, logs/, summary.csv
  bool resume = false;                  // skip runs already in out_dir/results.db
  std::string dataset_name;             // recorded as an experiment parameter
  std::string robot_name;               // recorded as an experiment parameter
  /// Called from the sink thread after every finished task (and once at the start).
  std::function<void(const BenchmarkProgress&)> on_progress;
  /// When set and it becomes true (e.g. from a SIGINT handler), runs in flight stop and are
  /// not recorded, no new runs start, and the outputs are written for the runs finished.
  const std::atomic<bool>* stop = nullptr;
  /// Experience planners (configs with `experience: thunder|lightning`): each trains a database,
  /// out_dir/experience/PLANNER.db, by planning these problems once each in order (paths found
  /// are added), before the runs; every run then plans with that database, read only. Empty:
  /// no training (the database is `experience`'s copy, or starts empty).
  std::vector<BenchmarkProblem> train;
  /// A database to start from (copied to out_dir/experience/PLANNER.db when that is missing).
  std::filesystem::path experience;
  /// Only the tasks t (0-based, in problem, planner, run order) with t mod N = i - 1 of shard
  /// i/N (mbm benchmark --shard); each keeps its seed. `mbm merge` joins the shards' outputs.
  Shard shard;
};

/// The settings a benchmark's outputs were made with, out_dir/benchmark.json: what --resume and
/// `mbm merge` compare (everything but mbm's version and the shard; --resume may change the
/// number of runs, to add runs).
struct BenchmarkManifest {
  std::string version;
  std::string robot;
  std::vector<std::string> problems;  // experiment names, in task order
  std::vector<std::string> planners;  // planner names as recorded, in task order
  std::vector<std::string> train;     // problems experience planners trained on (names), in order
  int runs = 0;
  double timeout = 0.0;
  std::uint64_t seed = 0;
  double segment_fraction = 0.0, validation_fraction = 0.0;
  bool simplify = true, certify = true;
  Shard shard;
  /// The JSON text (without the shard when `with_shard` is false, without the version when
  /// `with_version` is false).
  std::string json(bool with_shard = true, bool with_version = true) const;
  /// Total tasks (problems x planners x runs) of the whole benchmark.
  std::uint64_t tasks() const { return problems.size() * planners.size() * static_cast<std::uint64_t>(runs); }
};
/// Reads DIR/benchmark.json; nullopt when the folder has none. Throws InputError when malformed.
std::optional<BenchmarkManifest> loadBenchmarkManifest(const std::filesystem::path& dir);
/// The file name of an experiment's OMPL log in logs/ ("box_panda/0003" -> "box_panda_0003.log").
std::string logFileName(const std::string& experiment);

struct BenchmarkSummary {
  BenchmarkProgress progress;
  bool interrupted = false;  // stopped through BenchmarkOptions::stop
  std::filesystem::path database, logs_dir, csv;
};

/// Runs the benchmark and writes out_dir/results.db (run by run, one transaction each),
/// out_dir/logs/<problem>.log and out_dir/summary.csv (at the end, atomically). Throws
/// InputError for bad options (no planners, unknown planner types or parameters, an existing
/// results.db without `resume`). Planning failures are recorded as runs with their status.
BenchmarkSummary runBenchmark(const std::vector<BenchmarkProblem>& problems, const BenchmarkOptions& options);

/// "OMPL 1.5.2, mbm 0.1.0 (git REV)": the version recorded in outputs.
std::string versionString();

}  // namespace mbm
