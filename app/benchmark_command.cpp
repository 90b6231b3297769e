// mbm benchmark: every problem of a dataset x planner x run; PlannerArena database, OMPL
// logs and a CSV.
#include "commands.h"

#include <mbm/benchmark.h>
#include <mbm/error.h>
#include <mbm/log.h>

#include <unistd.h>

#include <atomic>
#include <csignal>

#include <cstdio>
#include <memory>

namespace mbm::app {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onInterrupt(int) { g_stop = true; }

struct BenchmarkCli {
  std::string dataset, robot, planners, config, out;
  int runs = 10;
  double timeout = 10.0;
  unsigned jobs = 0;
  std::uint64_t seed = 1;
  double segment_fraction = 0.005;
  bool resume = false;
  bool no_simplify = false;
};

std::vector<std::string> splitPlanners(const std::string& s) {
  // Commas separate planners, except inside one planner's ":param=value,param=value" list:
  // a piece without ':' that contains '=' continues the previous planner's parameters.
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    std::size_t comma = s.find(',', start);
    std::string piece = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!piece.empty()) {
      if (!out.empty() && piece.find('=') != std::string::npos && piece.find(':') == std::string::npos &&
          out.back().find(':') != std::string::npos)
        out.back() += "," + piece;
      else
        out.push_back(piece);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string formatDuration(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, (static_cast<int>(s) % 3600) / 60);
  return buf;
}

}  // namespace

CommandRun addBenchmarkCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<BenchmarkCli>();
  CLI::App* cmd = app.add_subcommand(
      "benchmark",
      "Benchmark planners on every problem of a dataset folder (sceneNNNN.yaml + requestNNNN.yaml).\n"
      "  mbm benchmark DATASET --robot R --planners RRTConnect,BiEST:range=0.5 --runs N --timeout T --out DIR\n"
      "Writes DIR/results.db (PlannerArena), DIR/logs/*.log (OMPL benchmark logs) and DIR/summary.csv.\n"
      "An interrupted benchmark continues with --resume (finished runs are kept and skipped).");
  cmd->add_option("dataset", o->dataset, "Dataset folder")->required();
  cmd->add_option("--robot", o->robot, "Robot description YAML, URDF, or a built-in robot name")->required();
  cmd->add_option("--planners", o->planners,
                  "Comma-separated planners: OMPL types, config names from --config, with :param=value")
      ->required();
  cmd->add_option("--config", o->config, "MoveIt ompl_planning.yaml with planner_configs");
  cmd->add_option("--runs", o->runs, "Runs per problem and planner")->capture_default_str();
  cmd->add_option("--timeout", o->timeout, "Seconds per run")->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads (default: one per core)");
  cmd->add_option("--seed", o->seed, "Seed; each run's seed derives from it and the run's index")->capture_default_str();
  cmd->add_option("--segment-fraction", o->segment_fraction, "Motion checking resolution")->capture_default_str();
  cmd->add_flag("--no-simplify", o->no_simplify, "Skip path simplification");
  cmd->add_flag("--resume", o->resume, "Continue the benchmark in --out, skipping finished runs");
  cmd->add_option("--out", o->out, "Output folder")->required();
  return [o, &global]() {
    const ResourceResolver resolver = makeResolver(global);
    const RobotModelPtr model = loadRobot(o->robot, resolver, false);
    const PlannerRegistry registry =
        o->config.empty() ? PlannerRegistry() : PlannerRegistry::fromYaml(resolver.resolve(o->config));
    BenchmarkOptions opts;
    for (const std::string& spec : splitPlanners(o->planners)) opts.planners.push_back(registry.resolve(spec));
    opts.runs = o->runs;
    opts.timeout = o->timeout;
    opts.threads = o->jobs;
    opts.seed = o->seed;
    opts.segment_fraction = o->segment_fraction;
    opts.simplify = !o->no_simplify;
    opts.out_dir = o->out;
    opts.resume = o->resume;
    opts.robot_name = model->name();
    const auto problems = loadBenchmarkProblems(model, o->dataset, resolver);
    const bool tty = isatty(fileno(stderr));
    std::size_t last_line = 0;
    opts.on_progress = [&](const BenchmarkProgress& p) {
      const double frac = p.total ? static_cast<double>(p.done) / static_cast<double>(p.total) : 1.0;
      const double eta = p.done ? p.elapsed / static_cast<double>(p.done) * static_cast<double>(p.total - p.done) : 0.0;
      if (tty) {
        const int width = 30, filled = static_cast<int>(frac * width);
        std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu runs, %zu solved, ETA %s   ", filled,
                     "##############################", width - filled, "", p.done, p.total, p.solved,
                     formatDuration(eta).c_str());
        if (p.done == p.total) std::fprintf(stderr, "\n");
      } else if (p.done == p.total || p.done >= last_line + std::max<std::size_t>(1, p.total / 20)) {
        last_line = p.done;
        std::fprintf(stderr, "%zu/%zu runs, %zu solved, elapsed %s, ETA %s\n", p.done, p.total, p.solved,
                     formatDuration(p.elapsed).c_str(), formatDuration(eta).c_str());
      }
    };
    opts.stop = &g_stop;
    // Ctrl-C: finish cleanly (outputs for the finished runs), so --resume can continue.
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    const BenchmarkSummary s = runBenchmark(problems, opts);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    std::printf("%zu problems x %zu planners x %d runs: %zu runs done (%zu solved), %zu already recorded\n",
                problems.size(), opts.planners.size(), opts.runs, s.progress.done, s.progress.solved,
                s.progress.skipped);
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
