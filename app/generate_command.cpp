// mbm generate: a dataset folder from a problem config (the original's configs/problems/*.yaml).
#include "commands.h"
#include "progress.h"

#include <mbm/benchmark.h>
#include <mbm/error.h>
#include <mbm/generator.h>
#include <mbm/log.h>
#include <mbm/sensing.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <optional>
#include <cstdio>
#include <memory>

namespace mbm::app {

namespace {


struct GenerateCli {
  std::string config, out, robot, planner;
  int samples = 0;
  std::uint64_t seed = 1;
  unsigned jobs = 0;
  bool no_verify = false;
  bool no_certify = false;
  double timeout = 10.0;
  int max_tries = 500;
  double ik_approximate = 0.05;
  CLI::Option* ik_approximate_option = nullptr;
  bool json = false;
  bool render = false;
  bool sensed = false, pointcloud = false, no_sensed = false;
  std::string compat;
  std::string shard;
  std::string split;
};

std::string failuresText(const std::map<std::string, std::size_t>& m) {
  if (m.empty()) return "none";
  std::string s;
  for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + k + " " + std::to_string(v);
  return s;
}

}  // namespace

CommandRun addGenerateCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<GenerateCli>();
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Generate a dataset from a problem config (robot, scene, variation, queries).\n"
      "  mbm generate CONFIG.yaml --out DIR [--samples N] [--seed K] [-j J] [--no-verify]\n"
      "Writes DIR/sceneNNNN.yaml, requestNNNN.yaml, pathNNNN.yaml (verified) and DIR/config.yaml, the\n"
      "manifest `mbm benchmark DIR` reads. Problem i depends on the seed and i only: the same seed gives\n"
      "the same files whatever -j. Run again to continue an interrupted dataset (finished problems are kept).");
  cmd->add_option("config", o->config, "Problem config YAML (the original's configs/problems/*.yaml)")->required();
  cmd->add_option("--out", o->out, "Dataset folder")->required();
  cmd->add_option("--samples", o->samples, "Number of problems (default: the config's samples)");
  cmd->add_option("--seed", o->seed, "Seed")->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads (default: one per core)");
  cmd->add_option("--robot", o->robot,
                  "Robot description YAML, URDF or built-in robot name, instead of the config's robot_description "
                  "(e.g. a flattened URDF where the original names a .xacro)");
  cmd->add_flag("--no-verify", o->no_verify, "Do not check that a planner solves each problem");
  cmd->add_flag("--no-certify", o->no_certify,
                "Do not certify verified paths in continuous time (faster on robots of concave meshes; "
                "path files then carry no min_clearance)");
  cmd->add_option("--planner", o->planner,
                  "Verification planner: an OMPL type or a config of the ompl_config (default: its "
                  "RRTConnectkConfigDefault if there is one, else RRTConnect)");
  CLI::Option* timeout =
      cmd->add_option("--timeout", o->timeout, "Seconds per verification (default 10; 60 with --compat original)")
          ->capture_default_str();
  cmd->add_option("--compat", o->compat,
                  "original: generate as the original's published datasets were made where its choices shape "
                  "them (every scene sensed as with --sensed, IK started where the last IK left the robot, aimed at "
                  "poses sampled in the query regions, the first acceptable within 0.05, two 60 s verification "
                  "runs; docs/FIDELITY.md); original-code: the same "
                  "and the variation types swapped, as the original's code does as shipped; mbm: mbm's own "
                  "(default: the config's compat key, else mbm)");
  CLI::Option* max_tries = cmd->add_option("--max-tries", o->max_tries,
                                           "Attempts per problem before giving up on it (default 500; 2000 with --sensed, "
                                           "whose OctoMaps reject more scenes)");
  o->ik_approximate_option =
      cmd->add_option("--ik-approximate", o->ik_approximate,
                      "Several end-effectors: accept IK states this close to the query tolerances (m + rad per tip) "
                      "when none meets them all; 0: exact only (default: the config's ik_approximate, else 0.05)");
  cmd->add_flag("--json", o->json, "Print the per-stage counts as JSON on stdout");
  cmd->add_flag("--render", o->render, "Write sceneNNNN.png (start and goal) beside each problem");
  cmd->add_flag("--sensed", o->sensed,
                "Sensed problems too: each sampled scene is sensed (the config's sensors file) and the queries and "
                "verification avoid its objects and its OctoMap; scene_sensedNNNN.yaml beside each problem");
  cmd->add_flag("--pointcloud", o->pointcloud, "With --sensed: also scene_pcdNNNN.pcd, the depth cameras' cloud");
  cmd->add_flag("--no-sensed", o->no_sensed,
                "With --compat original: do not sense the scenes (the original's published datasets were made "
                "with sensing, their IK and verification avoiding the OctoMap too; without it they see the objects "
                "alone)");
  cmd->add_option("--split", o->split,
                  "Named splits of the problems, in order, by percent: train=80,test=20 makes problems 1-80 the "
                  "training set of 100 (recorded in config.yaml; mbm benchmark --problems train selects them)");
  cmd->add_option("--shard", o->shard,
                  "i/N: make only problems i, i+N, i+2N, ... (a cluster task's share; problem k still depends on "
                  "the seed and k only). `mbm merge OUT SHARD_DIR...` joins the shards into the dataset one machine "
                  "makes; `mbm slurm generate` runs them as a Slurm job array");
  return [o, &global, max_tries, timeout]() {
    const Shard shard = o->shard.empty() ? Shard{} : parseShard(o->shard);
    const std::string split = o->split.empty() ? std::string() : splitsText(parseSplits(o->split, "--split"));
    const ResourceResolver resolver = makeResolver(global);
    const ProblemConfig config = loadProblemConfig(o->config, resolver, o->robot);
    GeneratorOptions gopts;
    gopts.verify = !o->no_verify;
    gopts.certify = !o->no_certify;
    gopts.planner = o->planner;
    if (!o->compat.empty()) gopts.compat = o->compat;
    const bool original = ProblemConfig::originalCompat(o->compat.empty() ? config.compat : o->compat);
    if (original && timeout->count() == 0) o->timeout = 60.0;  // the original's allowed_planning_time
    // The original's published datasets were made with `sensed:=true` (its
    // problems/generate_all_*.sh): every scene sensed, IK and verification avoiding the OctoMap's
    // voxels (the sensors file's resolution, 2 cm in the original's) as well as the objects, which
    // keeps goals and starts off the objects' surfaces.
    if (o->no_sensed && (!original || o->sensed))
      throw InputError("--no-sensed", "", o->sensed ? "--sensed or --no-sensed, not both"
                                                    : "only with --compat original (it turns off the sensing that implies)");
    if (original && !o->no_sensed && !o->sensed) {
      if (!config.sensors_file.empty())
        o->sensed = true;
      else
        warn(config.file.string() + ": no sensors file, so --compat original cannot sense its scenes as the original "
             "did (its goals may come nearer the objects than the original's)");
    }

    gopts.planner_timeout = o->timeout;
    if (o->sensed && max_tries->count() == 0) o->max_tries = 2000;
    gopts.max_tries = o->max_tries;
    if (o->ik_approximate_option->count() > 0) gopts.multi_tip_approximate = o->ik_approximate;
    std::shared_ptr<const ProblemGenerator> generator;
    try {
      generator = ProblemGenerator::create(config, resolver, gopts);
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.find("xacro") == std::string::npos || !o->robot.empty()) throw;
      throw InputError(what + " (or give mbm generate --robot ROBOT.yaml naming flattened files)");
    }
    GenerateOptions opts;
    opts.samples = o->samples;
    if (o->samples < 0) throw InputError("--samples", "", "expected a positive number of problems");
    opts.seed = o->seed;
    opts.threads = o->jobs;
    opts.out_dir = o->out;
    opts.shard = shard;
    opts.split = split;
    if (o->sensed) {
      // The original's generate with `sensed`: every sampled scene is sensed first, and IK and
      // verification see its objects and its OctoMap, so both versions are valid problems.
      if (config.sensors_file.empty())
        throw InputError(config.file.string(), "sensors", "--sensed needs the config's sensors file");
      SensorsConfig sensors = loadSensorsConfig(config.sensors_file, resolver);
      // As the original's cameras: MoveIt's triangles of the primitives (a can as a hexagonal
      // prism) and gl_depth_sim's points at the pixels' corners (docs/SENSING.md), so the voxels
      // beside a can sit where its cameras put them.
      if (original) sensors = originalCameras(std::move(sensors));
      opts.sensor = makeSceneSensor(sensors, o->pointcloud);
    }
    opts.robot = config.robot_file.empty() ? config.robot_description : config.robot_file.string();
    opts.version = versionString();
    ProgressLine line("problems");
    opts.on_progress = [&](const GenerateProgress& p) {
      line.update(p.done, p.total, p.elapsed, p.failed ? std::to_string(p.failed) + " given up" : "");
    };
    std::optional<InterruptGuard> guard(std::in_place);
    opts.stop = guard->flag();
    const GenerationSummary s = generateDataset(*generator, opts, resolver);
    guard.reset();
    const GenerationStats& st = s.stats;
    if (o->json) {
      nlohmann::json j;
      j["problems"] = st.problems;
      j["skipped"] = s.progress.skipped;
      j["failed"] = s.failed;
      j["attempts"] = st.attempts;
      j["scene_failures"] = st.scene_failures;
      j["start_collisions"] = st.start_collisions;
      j["start_ik_failures"] = st.start_ik_failures;
      j["goal_ik_failures"] = st.goal_ik_failures;
      j["planner_failures"] = st.planner_failures;
      j["ik_solves"] = st.ik_solves;
      j["ik_successes"] = st.ik_successes;
      j["ik_only_colliding"] = st.ik_only_colliding;
      j["ik_approximate"] = st.ik_approximate;
      j["ik_seconds"] = st.ik_seconds;
      j["sample_seconds"] = st.sample_seconds;
      j["plan_seconds"] = st.plan_seconds;
      j["sense_seconds"] = st.sense_seconds;
      j["seconds"] = s.seconds;
      j["out"] = o->out;
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("%zu problems made in %s (%zu already there), %zu given up\n", st.problems,
                  formatDuration(s.seconds).c_str(), s.progress.skipped, s.failed.size());
      std::printf("  attempts (scene samples): %zu\n", st.attempts);
      if (st.scene_failures) std::printf("  scenes without a collision-free configuration: %zu\n", st.scene_failures);
      if (st.start_collisions) std::printf("  default start state in collision: %zu\n", st.start_collisions);
      std::printf("  start IK failures: %s\n  goal IK failures: %s\n", failuresText(st.start_ik_failures).c_str(),
                  failuresText(st.goal_ik_failures).c_str());
      if (gopts.verify) std::printf("  planner failures (%s, %gs): %zu\n", generator->planner().name.c_str(), o->timeout, st.planner_failures);
      const double rate = st.ik_solves ? 100.0 * static_cast<double>(st.ik_successes) / static_cast<double>(st.ik_solves) : 0.0;
      std::printf("  IK: %zu solves, %.0f%% solved (%zu approximately), %.1f ms per solve; %zu failures found only "
                  "colliding solutions\n",
                  st.ik_solves, rate, st.ik_approximate,
                  st.ik_solves ? 1000.0 * st.ik_seconds / static_cast<double>(st.ik_solves) : 0.0, st.ik_only_colliding);
      std::printf("  time (all workers): scenes %.1fs, IK %.1fs, verification %.1fs", st.sample_seconds, st.ik_seconds,
                  st.plan_seconds);
      if (o->sensed) std::printf(", sensing %.1fs", st.sense_seconds);
      std::printf("\n");
      std::printf("  dataset: %s\n", o->out.c_str());
    }
    if (s.interrupted) {
      std::fprintf(stderr, "mbm: interrupted; run the same command again to continue\n");
      return 130;
    }
    if (o->sensed && !o->json)
      std::printf("  sensed scenes: scene_sensedNNNN.yaml%s beside each problem (valid in both versions)\n",
                  o->pointcloud ? " and scene_pcdNNNN.pcd" : "");
    if (o->render) {
      const int n = renderDatasetFolder(o->out, opts.robot, resolver);
      if (!o->json) std::printf("  pictures: %d written (sceneNNNN.png%s)\n", n, o->sensed ? ", scene_sensedNNNN.png" : "");
    }
    if (!s.failed.empty()) {
      std::string list;
      for (int i : s.failed) list += (list.empty() ? "" : ", ") + std::to_string(i);
      std::fprintf(stderr, "mbm: gave up on problem(s) %s after %d attempts each (see the failure counts)\n",
                   list.c_str(), o->max_tries);
      return 1;
    }
    return 0;
  };
}

}  // namespace mbm::app
