// mbm suite (list, generate): the prefabricated datasets of the built-in robots and
// environments; mbm demo: a small dataset and a benchmark on built-ins only.
#include "commands.h"
#include "progress.h"

#include <mbm/benchmark.h>
#include <mbm/error.h>
#include <mbm/generator.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/report.h>
#include <mbm/suite.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

namespace mbm::app {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out = splitCommas(s);
  out.erase(std::remove(out.begin(), out.end(), std::string()), out.end());
  return out;
}

std::string stateOf(int present, int samples) {
  if (present == 0) return "missing";
  if (present >= samples) return "complete";
  return "partial (" + std::to_string(present) + "/" + std::to_string(samples) + ")";
}

struct SuiteCli {
  std::string out = "datasets";
  std::string robots, scenes, configs, shard;
  int samples = 0;
  std::uint64_t seed = 1;
  unsigned jobs = 0;
  double timeout = 10.0;
  int max_tries = 500;
  bool render = false;
};

fs::path configsFolder(const SuiteCli& o) {
  return o.configs.empty() ? builtinConfigsDir() / "problems" : fs::path(o.configs);
}

}  // namespace

CommandRun addSuiteCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<SuiteCli>();
  CLI::App* suite = app.add_subcommand(
      "suite",
      "The prefabricated suite: one dataset per built-in problem config (configs/problems/ENV_ROBOT.yaml).\n"
      "  mbm suite list [--out datasets]\n"
      "  mbm suite generate [--robots panda,baxter] [--scenes bookshelf,box] [--samples N] [--seed K] [-j J] "
      "--out datasets");
  suite->require_subcommand(1);
  CLI::App* list = suite->add_subcommand("list", "Every dataset with its robot, scene, dof and state");
  CLI::App* gen = suite->add_subcommand("generate", "Generate the suite or a part of it; complete datasets are skipped");
  for (CLI::App* c : {list, gen}) {
    c->add_option("--out", o->out, "Folder of the datasets")->capture_default_str();
    c->add_option("--robots", o->robots, "Comma-separated robots (default: all)");
    c->add_option("--scenes", o->scenes, "Comma-separated scenes; a prefix selects a family (bookshelf)");
    c->add_option("--configs", o->configs, "Folder of problem configs (default: the built-in configs/problems)");
    c->add_option("--samples", o->samples, "Problems per dataset (default: each config's samples)");
  }
  gen->add_option("--seed", o->seed, "Seed")->capture_default_str();
  gen->add_option("-j,--jobs", o->jobs, "Worker threads (default: one per core)");
  gen->add_option("--timeout", o->timeout, "Seconds per verification")->capture_default_str();
  gen->add_option("--max-tries", o->max_tries, "Attempts per problem before giving up on it")->capture_default_str();
  gen->add_option("--shard", o->shard,
                  "i/N: make only problems i, i+N, ... of every dataset (a cluster task's share); `mbm merge OUT "
                  "SHARD_DIR...` joins the shards, `mbm slurm suite` runs them as a Slurm job array");
  gen->add_flag("--render", o->render, "Write sceneNNNN.png beside each problem (complete datasets too, where missing)");
  return [o, &global, list]() {
    const ResourceResolver resolver = makeResolver(global);
    const auto entries = selectSuite(listSuite(configsFolder(*o), resolver), splitList(o->robots), splitList(o->scenes));
    if (list->parsed()) {
      std::printf("%-34s %-11s %-25s %4s  %s\n", "dataset", "robot", "scene", "dof", "state");
      for (const SuiteEntry& e : entries) {
        const int samples = o->samples > 0 ? o->samples : e.samples;
        std::printf("%-34s %-11s %-25s %4d  %s\n", e.name.c_str(), e.robot.c_str(), e.scene.c_str(), e.dof,
                    stateOf(datasetProblems(fs::path(o->out) / e.name), samples).c_str());
      }
      return 0;
    }
    if (o->samples < 0) throw InputError("--samples", "", "expected a positive number of problems");
    const Shard shard = o->shard.empty() ? Shard{} : parseShard(o->shard);
    std::optional<InterruptGuard> guard(std::in_place);
    int failed = 0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const SuiteEntry& e = entries[i];
      const int samples = o->samples > 0 ? o->samples : e.samples;
      const fs::path dir = fs::path(o->out) / e.name;
      // (A shard's folder holds only its share: generateDataset skips what it has.)
      if (shard.whole() && datasetProblems(dir) >= samples && fs::exists(dir / "config.yaml")) {
        std::printf("[%zu/%zu] %s: complete, skipped\n", i + 1, entries.size(), e.name.c_str());
        if (o->render) {
          const ProblemConfig config = loadProblemConfig(e.config, resolver);
          const int n = renderDatasetFolder(dir.string(), config.robot_file.string(), resolver);
          if (n) std::printf("    %d pictures written\n", n);
        }
        continue;
      }
      std::printf("[%zu/%zu] %s: generating %d problems\n", i + 1, entries.size(), e.name.c_str(), samples);
      std::fflush(stdout);
      const ProblemConfig config = loadProblemConfig(e.config, resolver);
      GeneratorOptions g;
      g.planner_timeout = o->timeout;
      g.max_tries = o->max_tries;
      const auto generator = ProblemGenerator::create(config, resolver, g);
      GenerateOptions opts;
      opts.samples = samples;
      opts.seed = o->seed;
      opts.threads = o->jobs;
      opts.out_dir = dir;
      opts.robot = config.robot_file.string();
      opts.version = versionString();
      opts.stop = guard->flag();
      opts.shard = shard;
      ProgressLine line("problems");
      opts.on_progress = [&](const GenerateProgress& p) { line.update(p.done, p.total, p.elapsed, ""); };
      const GenerationSummary s = generateDataset(*generator, opts, resolver);
      std::printf("    %zu made in %s, %zu attempts, %zu given up\n", s.stats.problems, formatDuration(s.seconds).c_str(),
                  s.stats.attempts, s.failed.size());
      if (!s.failed.empty()) ++failed;
      if (s.interrupted) {
        std::fprintf(stderr, "mbm: interrupted; run the same command again to continue\n");
        return 130;
      }
      if (o->render) std::printf("    %d pictures written\n", renderDatasetFolder(dir.string(), opts.robot, resolver));
    }
    if (failed) {
      std::fprintf(stderr, "mbm: %d dataset(s) have problems that could not be made (see above)\n", failed);
      return 1;
    }
    return 0;
  };
}

CommandRun addDemoCommand(CLI::App& app, const GlobalOptions& global) {
  auto out = std::make_shared<std::string>("mbm-demo");
  auto jobs = std::make_shared<unsigned>(0);
  CLI::App* demo = app.add_subcommand(
      "demo",
      "Built-ins only, end to end: generates 10 problems of the built-in Panda in the built-in box,\n"
      "benchmarks three planners on them (3 runs each), reports the results (HTML, plots) and prints\n"
      "where they are.");
  demo->add_option("--out", *out, "Folder for the dataset and the results")->capture_default_str();
  demo->add_option("-j,--jobs", *jobs, "Worker threads (default: one per core)");
  return [out, jobs, &global]() {
    const ResourceResolver resolver = makeResolver(global);
    const fs::path config_file = builtinConfigsDir() / "problems/box_panda.yaml";
    const fs::path dataset = fs::path(*out) / "box_panda";
    std::printf("== 1/3 mbm generate %s --out %s --samples 10 --seed 1\n", config_file.c_str(), dataset.c_str());
    std::fflush(stdout);
    const ProblemConfig config = loadProblemConfig(config_file, resolver);
    const auto generator = ProblemGenerator::create(config, resolver, {});
    GenerateOptions g;
    g.samples = 10;
    g.seed = 1;
    g.threads = *jobs;
    g.out_dir = dataset;
    g.robot = config.robot_file.string();
    g.version = versionString();
    ProgressLine gl("problems");
    g.on_progress = [&](const GenerateProgress& p) { gl.update(p.done, p.total, p.elapsed, ""); };
    const GenerationSummary gs = generateDataset(*generator, g, resolver);
    std::printf("   %zu problems made (%zu there already) in %s\n", gs.stats.problems, gs.progress.skipped,
                formatDuration(gs.seconds).c_str());

    const PlannerRegistry registry = PlannerRegistry::fromYaml(config.ompl_file);
    BenchmarkOptions b;
    for (const char* p : {"RRTConnectkConfigDefault", "BiESTkConfigDefault", "KPIECEkConfigDefault"})
      b.planners.push_back(registry.resolve(p));
    b.runs = 3;
    b.timeout = 5;
    b.threads = *jobs;
    int n = 1;
    while (fs::exists(fs::path(*out) / ("results-" + std::to_string(n)))) ++n;
    b.out_dir = fs::path(*out) / ("results-" + std::to_string(n));
    b.dataset_name = "box_panda";
    b.robot_name = generator->model()->name();
    std::printf("== 2/3 mbm benchmark %s --planners RRTConnectkConfigDefault,BiESTkConfigDefault,KPIECEkConfigDefault "
                "--runs 3 --timeout 5 --out %s\n",
                dataset.c_str(), b.out_dir.c_str());
    std::fflush(stdout);
    ProgressLine bl("runs");
    b.on_progress = [&](const BenchmarkProgress& p) { bl.update(p.done, p.total, p.elapsed, std::to_string(p.solved) + " solved"); };
    std::optional<InterruptGuard> guard(std::in_place);
    b.stop = guard->flag();
    const BenchmarkSummary bs = runBenchmark(loadBenchmarkProblems(generator->model(), dataset, resolver), b);
    guard.reset();
    std::printf("   %zu runs, %zu solved\n", bs.progress.done, bs.progress.solved);
    if (bs.interrupted) return 130;
    ReportOptions r;
    r.out = b.out_dir / "report";
    std::printf("== 3/3 mbm report %s --out %s\n", bs.database.c_str(), r.out.c_str());
    std::fflush(stdout);
    const ReportOutput ro = writeReport({readResults(bs.database)}, r);
    std::printf("== results\n   dataset:    %s\n   report:     %s (open it in a browser)\n   PlannerArena database: %s\n"
                "   OMPL logs:  %s\n   CSV:        %s\n",
                dataset.c_str(), ro.index.c_str(), bs.database.c_str(), bs.logs_dir.c_str(), bs.csv.c_str());
    return 0;
  };
}

}  // namespace mbm::app
