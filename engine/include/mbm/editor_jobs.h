// The editor's background jobs: live IK for the query being edited, a preview of the scene
// variation, dataset generation and benchmarking. No GUI: each job object owns one worker
// thread, reports progress through atomics, can be cancelled, and hands back plain values the
// UI picks up on its next frame (it never waits on IK, planning or generation).
//
//   QueryProbe probe;
//   probe.submit({++ticket, editorProblem(doc, resolver).value(), true, 0});   // every edit
//   if (auto r = probe.take(shown + 1)) { show(*r); shown = r->ticket; }        // every frame
//
//   GenerateJob gen;  gen.start({doc.file(), resolver, ...});                   // after save()
//   gen.progress();  gen.state() == JobState::Finished;  gen.summary();
//
// Every job makes what the CLI makes from the same inputs: QueryProbe and VariationPreview
// ground queries as ProblemGenerator does (same targets, IK options, start state, collision
// world), GenerateJob runs generateDataset as `mbm generate` does, BenchmarkJob runBenchmark
// as `mbm benchmark DATASET` does. Results depend on the inputs and seeds only, never on timing.
// All member functions are thread-safe; destructors cancel and join.
#pragma once

#include <mbm/benchmark.h>
#include <mbm/editor_document.h>
#include <mbm/generator.h>
#include <mbm/ik.h>
#include <mbm/image.h>
#include <mbm/paths.h>
#include <mbm/problem_config.h>
#include <mbm/scene.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mbm {

/// What the jobs need of a document, copied by value: a job never reads the document while
/// the UI edits it.
struct EditorProblem {
  /// The document's config (EditorDocument::config()): robot, planning_group, whether
  /// ee_offset is a list (multi-tip), ee_dependency, ik_approximate, the scene file of a URDF
  /// scene. Its scene, queries, variation and offsets are not read: `contents` has them.
  ProblemConfig config;
  EditorContents contents;   // EditorDocument::contents(): scene, queries, variation, offsets
  ResourceResolver resolver; // robot files, URDF scenes
  /// The robot, if the caller has it loaded (config.robot_file, else robot_description);
  /// null: loaded by the job (and kept for the next request with the same robot).
  RobotModelPtr model;
  /// IK restarts per query and the multi-tip approximation, as ProblemGenerator reads them
  /// (ik_attempts; multi_tip_approximate unset: the config's ik_approximate, else 0.05).
  GeneratorOptions options;
};

/// The document's problem, or nullopt when it has no config (EditorDocument::openScene(),
/// create(): no planning group or end-effector offsets to ground queries with).
std::optional<EditorProblem> editorProblem(const EditorDocument& document, const ResourceResolver& resolver,
                                           RobotModelPtr model = nullptr);

/// Object queries grouped into queries for `tips` end-effectors, as ProblemGenerator groups
/// them (its goalQueries() from queries.goal): sorted by name, duplicates keeping the last;
/// `dependent` (ee_dependency, or one tip): the same object query for every end-effector,
/// else every ordered choice of `tips` distinct ones.
std::vector<Query> groupQueries(const std::vector<ObjectQuery>& object_queries, std::size_t tips, bool dependent);

// ---------------------------------------------------------------------------------------------

/// Live collision-aware IK for one query of the document in its nominal scene (base offset
/// applied; URDF scenes at their default joints). Newest request wins: a request submitted
/// while another runs replaces the one waiting, and the running one is abandoned (between
/// blocks of IK restarts) and never reported.
class QueryProbe {
 public:
  struct Request {
    std::uint64_t ticket = 0;  // the caller's counter, returned in the result (increase it)
    EditorProblem problem;
    bool goal = true;        // a query of contents.queries.goal, else of .start
    std::size_t index = 0;   // in that list (the document's order)
    /// The first attempt's start (e.g. the robot state shown); joints not named keep the
    /// model's default. Unknown names are ignored. Empty: the default state, as generation.
    std::vector<std::string> seed_names;
    std::vector<double> seed_values;  // same size as seed_names (rad or m)
    std::uint64_t seed = 1;  // the restarts' random stream: the same request gives the same result
  };
  struct Result {
    std::uint64_t ticket = 0;
    bool ok = false;  // a usable IK state (IkResult::usable(): solved, or multi-tip approximate)
    IkStatus status = IkStatus::NoSolution;
    /// The query solved: with several end-effectors the first of groupQueries() whose first
    /// end-effector takes the edited object query (queryName(), e.g. "can_Front").
    std::string query_name;
    /// A full robot state (every model variable, model order): the solution when ok; the
    /// colliding solution when every solution collides; else the seed state.
    std::vector<std::string> joint_names;
    std::vector<double> joint_values;
    std::vector<IkTarget> targets;  // what the tips had to meet (world frame), one per end-effector
    /// Empty when ok; "no IK solution"; "collides with side_front" (the body the colliding
    /// solution hits deepest; "collides with itself (a, b)" for self-collision); or the text of
    /// the InputError a bad query or config gives (unknown object, index out of range).
    std::string reason;
    int attempts = 0;       // IK restarts made
    double seconds = 0.0;   // from the worker taking the request to the result
  };

  QueryProbe();
  ~QueryProbe();
  QueryProbe(const QueryProbe&) = delete;
  QueryProbe& operator=(const QueryProbe&) = delete;

  /// Queues the request, replacing any request still waiting; returns at once.
  void submit(Request request);
  /// The newest finished result if its ticket is >= min_ticket (it stays: pass the last
  /// ticket shown + 1 to see each result once), else nullopt.
  std::optional<Result> take(std::uint64_t min_ticket = 0) const;
  /// Whether a request is waiting or being solved.
  bool busy() const;
  /// Blocks until no request is waiting or running (tests, shutdown).
  void wait() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---------------------------------------------------------------------------------------------

/// Where a background job is.
enum class JobState { Idle, Running, Finished, Cancelled, Failed };
std::string to_string(JobState state);

/// How often the document's queries find IK in scenes drawn from its variation. Sample i
/// (1..n) draws from Rng(deriveSeed(deriveSeed(seed, i), 0)): the scene `mbm generate` with
/// that seed draws first for problem i. In it each query is solved from the robot's default
/// state as ProblemGenerator solves it, restarts drawn from deriveSeed(sample seed, 1 + query
/// number) (start queries first, then goal queries: each on its own, no attachments).
class VariationPreview {
 public:
  struct Sample {
    int index = 0;            // 1..n
    std::uint64_t seed = 0;   // the Rng seed the scene was drawn with
    bool scene_ok = true;     // false: an articulated scene found no collision-free configuration
    PlanningScene scene;      // as generation writes it (robot at the default state)
    std::vector<bool> solved; // per query of Results::queries
  };
  struct QueryCount {
    std::string name;  // queryName()
    bool goal = true;
    std::size_t successes = 0;  // samples where IK found a usable state
  };
  struct Results {
    JobState state = JobState::Idle;
    std::size_t requested = 0;
    std::vector<Sample> samples;     // samples finished, in order (all n when Finished)
    std::vector<QueryCount> queries; // start queries (groupQueries order), then goal queries
    std::string error;               // Failed: the InputError text
    double seconds = 0.0;
  };

  VariationPreview();
  ~VariationPreview();
  VariationPreview(const VariationPreview&) = delete;
  VariationPreview& operator=(const VariationPreview&) = delete;

  /// Starts n samples on the worker thread (a preview still running is cancelled first).
  void start(EditorProblem problem, std::size_t n, std::uint64_t seed);
  /// Stops after the current IK restart block; the samples finished stay in results().
  void cancel();
  JobState state() const;
  std::size_t done() const;   // samples finished
  std::size_t total() const;  // samples asked for
  /// A copy of what is there so far.
  Results results() const;
  void wait() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---------------------------------------------------------------------------------------------

/// `mbm generate CONFIG --out DIR` on a background thread: the saved config (the editor
/// saves before generating), the same generator, manifest, robot and version fields.
class GenerateJob {
 public:
  struct Request {
    std::filesystem::path config;  // a problem config file
    ResourceResolver resolver;
    std::string robot;             // as --robot (a file or built-in name); empty: the config's
    GeneratorOptions generator;    // verify, planner, planner_timeout, max_tries, ik options
    int samples = 0;               // 0: the config's samples
    std::uint64_t seed = 1;
    unsigned threads = 0;          // 0: one per core
    std::filesystem::path out_dir;
  };

  GenerateJob();
  ~GenerateJob();
  GenerateJob(const GenerateJob&) = delete;
  GenerateJob& operator=(const GenerateJob&) = delete;

  /// Starts (a job still running is cancelled and joined first). Bad input shows as Failed.
  void start(Request request);
  /// The stop flag: problems in flight are abandoned, finished problems stay in the folder
  /// (run the same request again to continue, as the CLI).
  void cancel();
  JobState state() const;
  GenerateProgress progress() const;
  /// When Finished or Cancelled: what generateDataset returned.
  std::optional<GenerationSummary> summary() const;
  std::string error() const;  // Failed: the InputError (or other exception) text
  void wait() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---------------------------------------------------------------------------------------------

/// `mbm benchmark DATASET` on a background thread: the dataset's manifest names the robot,
/// the OMPL config and the default planner as the CLI reads them.
class BenchmarkJob {
 public:
  struct Request {
    std::filesystem::path dataset;    // a folder of sceneNNNN.yaml + requestNNNN.yaml
    ResourceResolver resolver;
    std::string robot;                // empty: the manifest's (an InputError without one)
    std::filesystem::path ompl_config;  // empty: the manifest's ompl_config
    /// Planner specs, each as one --planners entry ("RRTConnect", "BiEST:range=0.5", a config
    /// name, a sweep "RRTConnect:range=0.5..1.5:0.5"); empty: the manifest's verification
    /// planner, else RRTConnect.
    std::vector<std::string> planners;
    int runs = 10;
    double timeout = 10.0;  // seconds per run
    unsigned threads = 0;   // 0: one per core
    std::uint64_t seed = 1;
    std::filesystem::path out_dir;  // empty: DATASET/benchmark-N, the first N not taken
  };
  /// One planner over every problem and run recorded in the results database.
  struct PlannerRow {
    std::string planner;  // as recorded (PlannerConfig::name)
    std::size_t runs = 0;
    std::size_t successes = 0;  // runs with "solved" (exact and revalidated)
    /// Median "time" (s) of the successful runs; NaN when none succeeded.
    double median_time = 0.0;
  };
  /// A plot of the report made of the results (mbm report's PNG, decoded off the UI thread).
  struct PlotPicture {
    std::string title;
    std::shared_ptr<const Image> image;
  };
  struct Outcome {
    BenchmarkSummary summary;
    std::filesystem::path out_dir;
    std::size_t problems = 0;
    std::vector<PlannerRow> table;  // in the order of the request's planners (sweeps expanded)
    /// The report of the results (as `mbm report OUT/results.db --out OUT/report`), once the
    /// benchmark finished; report_error says why there is none (e.g. no gnuplot).
    std::filesystem::path report;
    std::string report_error;
    std::vector<PlotPicture> plots;
  };

  BenchmarkJob();
  ~BenchmarkJob();
  BenchmarkJob(const BenchmarkJob&) = delete;
  BenchmarkJob& operator=(const BenchmarkJob&) = delete;

  /// Starts (a job still running is cancelled and joined first). Bad input shows as Failed.
  void start(Request request);
  /// Runs in flight stop and are not recorded; the outputs are written for finished runs.
  void cancel();
  JobState state() const;
  BenchmarkProgress progress() const;
  /// When Finished or Cancelled.
  std::optional<Outcome> outcome() const;
  std::string error() const;
  void wait() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mbm
