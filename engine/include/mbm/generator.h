// Dataset generation: sampled scenes, robot-agnostic queries grounded to a robot through
// collision-aware IK, optional verification by a planner, and the dataset folder.
//
//   ProblemConfig config = loadProblemConfig("box_panda.yaml", resolver);
//   auto gen = ProblemGenerator::create(config, resolver, {});
//   GeneratedProblem p = gen->generate(3, seed);     // problem 3: depends on (seed, 3) only
//   GenerationSummary s = generateDataset(*gen, options);   // the whole folder, in parallel
#pragma once

#include <mbm/ik.h>
#include <mbm/planning.h>
#include <mbm/problem_config.h>
#include <mbm/scene_sampler.h>
#include <mbm/shard.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mbm {

/// One object query of a queries YAML: a pose relative to an object (offset) with tolerances.
struct ObjectQuery {
  std::string object;
  std::string tag;
  Pose offset = Pose::Identity();
  /// Full side lengths (m) of the box, axis-aligned in the world, the tip may end in (the
  /// original's IK region), centred on the offset pose.
  Vec3 position_tolerance = Vec3::Constant(0.01);
  /// Per-axis orientation tolerance (rad).
  Vec3 orientation_tolerance = Vec3::Constant(0.01);
  bool attached = false;  // the object is grasped: it moves with the end-effector afterwards
  std::string field;      // where it was read, e.g. "goal_queries[0].objects[2]" (messages)
  std::string name() const { return object + "_" + tag; }
};

/// The start and goal object queries of a queries YAML (start may be empty: the robot's
/// default state is the start). One entry per object of each `objects` list.
struct QuerySet {
  std::vector<ObjectQuery> start;
  std::vector<ObjectQuery> goal;
};
/// Throws InputError for missing fields, wrong types, negative tolerances.
QuerySet loadQueries(const std::filesystem::path& file);

/// A query for every end-effector at once: element i is end-effector i's object query.
using Query = std::vector<ObjectQuery>;
std::string queryName(const Query& q);

/// Counts per stage, summed over attempts.
struct GenerationStats {
  std::size_t problems = 0;          // problems made
  std::size_t attempts = 0;          // scene samples drawn (one per attempt)
  std::size_t scene_failures = 0;    // articulated scenes with no collision-free configuration
  std::size_t start_collisions = 0;  // the default start state collides in the sampled scene
  std::map<std::string, std::size_t> start_ik_failures;  // by query name
  std::map<std::string, std::size_t> goal_ik_failures;   // by query name
  std::size_t planner_failures = 0;  // verification found no valid path in time
  std::size_t ik_solves = 0, ik_successes = 0;
  std::size_t ik_only_colliding = 0;  // failures where every solution within tolerance collided
  std::size_t ik_approximate = 0;     // multi-tip solutions accepted within multi_tip_approximate
  double ik_seconds = 0.0;      // time in IK
  double sample_seconds = 0.0;  // sampling scenes and building collision worlds
  double plan_seconds = 0.0;    // verification
  double sense_seconds = 0.0;   // sensing scenes (generation with a SceneSensor)
  void add(const GenerationStats& o);
};

struct GeneratorOptions {
  bool verify = true;
  /// Certify each verified path in continuous time (PlanningOptions::certify): a path that is
  /// not certified is planned again; a saved path records its clearance.
  bool certify = true;
  /// A spec for the config's PlannerRegistry; empty: its RRTConnectkConfigDefault if it has
  /// one (the original's choice), else RRTConnect with OMPL's defaults.
  std::string planner;
  double planner_timeout = 10.0;       // seconds per verification
  int max_tries = 500;                 // attempts per problem before giving up on it
  int ik_attempts = 200;               // IK restarts per query (no time budget: determinism)
  /// Queries with several end-effectors accept the closest IK state within this distance of
  /// the tolerances (m + rad per tip, see IkOptions::approximate_distance) when none meets
  /// them all, as the original does (0.05). 0: exact only. Single end-effectors: always exact.
  /// Unset: the config's ik_approximate, else 0.05 (ProblemGenerator::options() has it set).
  std::optional<double> multi_tip_approximate;
  /// "original": generate as the original's published datasets were made, where its choices
  /// shape them (docs/FIDELITY.md): IK seeded as the original's, which starts from whatever its
  /// robot's scratch state holds, the last IK result of the problems before (see
  /// original_chain), so that problem i still depends on the seed and i only; each IK attempt aimed
  /// at a pose sampled in the query's region, the first acceptable one taken, within 0.05 of
  /// the tolerances for every end-effector; two verification runs. "original-code": the same
  /// and the variation types swapped, as the original's code does as shipped (its published
  /// datasets do not show the swap). "mbm" or unset: the config's `compat`, else mbm's own.
  std::optional<std::string> compat;
  /// --compat original: a problem's first IK query starts where a chain of this many earlier
  /// attempts, sampled for it, leaves the original's scratch state (each of them:
  /// a sampled scene and queries, its start query's IK and then its goal's, each from the state
  /// before; a query IK cannot solve leaves a random state, as a failed KDL search leaves
  /// robowflex's). 0: from the default state.
  int original_chain = 12;
};

/// The sensed version of a sampled scene (mbm generate --sensed): the OctoMap-only scene the
/// problem's scene_sensedNNNN.yaml holds, and what else to write beside it (the cloud).
struct SensedVersion {
  PlanningScene scene;
  std::function<void(const std::filesystem::path& dir, int index)> write_extra;  // may be empty
};
/// Senses a geometric scene. Called from generation's worker threads: must be thread-safe,
/// and a function of the scene alone (same scene, same result) for determinism.
struct SceneSensor {
  std::function<SensedVersion(const PlanningScene& geometric)> sense;
  /// The map's cell size (m): an occupied cell lies within a cell diagonal of a surface the
  /// cameras saw, which lets --compat original sense only scenes whose answers it can change.
  /// 0: unknown (such generation senses every scene).
  double resolution = 0.0;
  explicit operator bool() const { return static_cast<bool>(sense); }
  SensedVersion operator()(const PlanningScene& geometric) const { return sense(geometric); }
};

struct GeneratedProblem {
  bool ok = false;
  bool interrupted = false;  // stopped before it was made or given up (not a failure)
  int index = 0;
  PlanningScene scene;
  MotionPlanRequest request;
  std::vector<VecX> path;  // verified path, group values (empty without verification)
  /// The verified path's smallest clearance to the scene (m), from its continuous-time
  /// certificate (PlanResult::min_clearance); NaN without one.
  double path_clearance = std::numeric_limits<double>::quiet_NaN();
  std::optional<SensedVersion> sensed;  // with a SceneSensor
  GenerationStats stats;
};

/// A config ready to generate from: robot, sampler, queries grounded to end-effectors.
/// Immutable; generate() is thread-safe.
class ProblemGenerator {
 public:
  /// Throws InputError for bad configs: unknown group or tip links, query objects the scene
  /// lacks, too few queries for the end-effectors, unknown planner.
  static std::shared_ptr<const ProblemGenerator> create(const ProblemConfig& config,
                                                        const ResourceResolver& resolver,
                                                        const GeneratorOptions& options);
  /// Problem `index`: up to max_tries attempts, attempt t drawing from deriveSeed(seed,
  /// index, t). The same (seed, index) gives the same problem whatever else runs (as long as
  /// verification finishes within its timeout). `stop`, when set, ends the attempts early
  /// (Ctrl-C): the problem is then not ok and `interrupted`.
  /// With `sensor`, every sampled scene is sensed first and the queries' IK and the
  /// verification run in the scene and its OctoMap together (as the original's generate
  /// does): the problem is valid in the geometric and in the sensed scene.
  GeneratedProblem generate(int index, std::uint64_t seed, const std::atomic<bool>* stop = nullptr,
                            const SceneSensor* sensor = nullptr) const;

  const ProblemConfig& config() const { return config_; }
  const GeneratorOptions& options() const { return options_; }
  const RobotModelPtr& model() const { return model_; }
  const GroupModel& group() const { return *group_; }
  const std::vector<int>& tips() const { return tips_; }
  /// The verification planner as resolved.
  const PlannerConfig& planner() const { return planner_; }
  const SceneSampler& sampler() const { return *sampler_; }
  /// Start and goal queries, one ObjectQuery per end-effector each.
  const std::vector<Query>& startQueries() const { return start_queries_; }
  const std::vector<Query>& goalQueries() const { return goal_queries_; }
  /// --compat original: the group positions the first IK query of problem `index` starts from
  /// (GeneratorOptions::original_chain); a pure function of its arguments. Its later attempts
  /// start where the attempt before left the scratch state, as the original's do.
  VecX originalScratch(int index, std::uint64_t seed) const;
  /// The IK targets of a query in a scene (tip i at object pose * offset * ee_offset^-1).
  std::vector<IkTarget> targets(const Query& query, const PlanningScene& scene) const;
  /// A random state of the group's joints, uniform within their limits.
  void randomGroupState(Rng& rng, VecX& q) const;
  /// The robot state every problem without start queries starts from.
  const VecX& defaultState() const { return default_state_; }

 private:
  /// The IK options every query's IK takes (--compat original's when that is on).
  IkOptions queryIk() const;
  /// A sampled start/goal pair of queries (start null without start queries), as the original's
  /// createRandomRequest draws them.
  void pickQueries(Rng& rng, const Query*& start, const Query*& goal) const;
  /// A sampled scene made a problem's: the robot's name, the default state, the SRDF's matrix.
  void completeScene(PlanningScene& scene) const;

  ProblemConfig config_;
  GeneratorOptions options_;
  RobotModelPtr model_;
  const GroupModel* group_ = nullptr;
  std::vector<int> tips_;
  std::unique_ptr<SceneSampler> sampler_;
  std::vector<Query> start_queries_, goal_queries_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;  // (start, goal) with different names
  PlannerConfig planner_;
  VecX default_state_;
  AllowedCollisionMatrix acm_;  // the SRDF's disabled pairs, written into every scene
  std::vector<std::string> touch_links_;  // links an attached object may touch, per tip
};

struct GenerateProgress {
  std::size_t done = 0;     // problems finished this session (made or given up)
  std::size_t total = 0;    // problems to make this session
  std::size_t skipped = 0;  // already in the folder (resume)
  std::size_t failed = 0;   // given up after max_tries
  double elapsed = 0.0;
};

struct GenerateOptions {
  int samples = 0;  // problems 1..samples; 0: the config's samples
  std::uint64_t seed = 1;
  unsigned threads = 0;  // 0: one per core
  std::filesystem::path out_dir;
  std::string robot;    // as resolved, for the manifest
  std::string version;  // mbm's version, for the manifest
  std::function<void(const GenerateProgress&)> on_progress;
  const std::atomic<bool>* stop = nullptr;  // stop early (Ctrl-C): finished problems are kept
  /// When set: sensed problems (see ProblemGenerator::generate), scene_sensedNNNN.yaml
  /// written beside each problem's scene, and the manifest records `sensed: true`.
  SceneSensor sensor;
  /// Named splits recorded in the manifest (mbm generate --split train=80,test=20), as
  /// splitsText() writes them; empty: none. `mbm benchmark --problems train` selects by them.
  std::string split;
  /// Only problems i, i+N, ... of shard i/N (mbm generate --shard): the folder gets the whole
  /// dataset's manifest and a shard.yaml naming the shard; `mbm merge` joins the shards.
  Shard shard;
};

/// The shard a dataset folder holds (its shard.yaml), or the whole dataset (1/1) when it has
/// none. Throws InputError for a malformed shard.yaml.
Shard datasetShard(const std::filesystem::path& dir);

struct GenerationSummary {
  GenerateProgress progress;
  GenerationStats stats;  // this session's problems
  std::vector<int> failed;  // indices given up on
  bool interrupted = false;
  double seconds = 0.0;
  std::filesystem::path manifest;
};

/// Generates problems 1..samples into out_dir: sceneNNNN.yaml, requestNNNN.yaml and (verified)
/// pathNNNN.yaml per problem, each file written atomically, the request last; config.yaml
/// (the manifest) first. Problems already in the folder are kept and skipped when the
/// manifest there matches (same config, robot, seed and verification); a folder generated
/// with other settings, or another shard, is an InputError.
/// `resolver` reads an existing manifest.
GenerationSummary generateDataset(const ProblemGenerator& generator, const GenerateOptions& options,
                                  const ResourceResolver& resolver);

/// A problem's file name in a dataset folder: numbered("scene", 3, ".yaml") = "scene0003.yaml".
std::string numbered(const char* stem, int index, const char* ext);

/// A robot state message of every model variable at `positions` (model order), the virtual
/// joint at identity: how generated problems write their states.
RobotStateMsg stateMessage(const RobotModel& model, const VecX& positions);
/// The SRDF's disabled pairs as an allowed collision matrix over the links with geometry (what
/// MoveIt writes into a scene, and ProblemGenerator into every scene it makes).
AllowedCollisionMatrix srdfMatrix(const RobotModel& model);

/// Writes one problem's files (scene, its sensed scene and extras, path, then request) into
/// `dir`, numbered `index`.
void saveGeneratedProblem(const GeneratedProblem& problem, const ProblemGenerator& generator,
                          const std::filesystem::path& dir);

}  // namespace mbm
