// mbm report: plots and statistics of benchmark results (results.db of mbm benchmark, or any
// database of OMPL's ompl_benchmark_statistics) as a self-contained HTML page.
#include "commands.h"

#include <mbm/error.h>
#include <mbm/report.h>

#include <chrono>
#include <cstdio>
#include <memory>

namespace mbm::app {

namespace {

struct ReportArgs {
  std::vector<std::string> databases, flips, profiles;
  std::string robot;
  std::string out, labels, gnuplot = "gnuplot";
  std::uint64_t seed = 1;
  int resamples = 2000, jobs = 0;
  bool timing = false;
};

}  // namespace

CommandRun addReportCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Plots and statistics of benchmark results: DIR/index.html (self-contained) and DIR/plots/\n"
      "  mbm report RESULTS.db... --out DIR [--labels A,B] [--flip PLANNER_A,PLANNER_B]\n"
      "Per dataset and planner: success rates, time box plots (log scale, the time limit marked), solution\n"
      "and simplified lengths, collision checks, planning attempts, best cost over time; a table of runs,\n"
      "solved, median / mean / p95 time with bootstrap 95 % intervals, and the best planner with a\n"
      "significance test. Several databases are compared side by side (the first is the baseline);\n"
      "sweeps (planners named BASE[PARAM=VALUE]) are plotted against the parameter. Plots are drawn by\n"
      "gnuplot; each comes with its script and data to restyle for a paper.");
  cmd->add_option("databases", o->databases, "Results databases (mbm benchmark's results.db, OMPL's)")->required();
  cmd->add_option("--out", o->out, "Report folder (created)")->required();
  cmd->add_option("--labels", o->labels, "One label per database, comma-separated (default: file names)");
  cmd->add_option("--flip", o->flips,
                  "A,B: the fewest problems whose removal reverses the ranking of planners A and B by median time "
                  "(the paper's \"wrong hypothesis\"); repeatable");
  cmd->add_option("--profile", o->profiles,
                  "DATASET: add the dataset's profile (clearances, straight motions, difficulty; as mbm profile); "
                  "repeatable");
  cmd->add_option("--robot", o->robot, "The robot of --profile datasets (default: each dataset's config.yaml)");
  cmd->add_option("--seed", o->seed, "Seed of the bootstrap resamples")->capture_default_str();
  cmd->add_option("--resamples", o->resamples, "Bootstrap resamples per interval")->capture_default_str();
  cmd->add_option("--gnuplot", o->gnuplot, "The gnuplot program")->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "gnuplot processes at once (0: one per core)")->capture_default_str();
  cmd->add_flag("--timing", o->timing, "Print the time taken on stderr");
  return [o, &global]() {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> labels;
    if (!o->labels.empty()) {
      labels = splitCommas(o->labels);
      if (labels.size() != o->databases.size())
        throw InputError("--labels", "", "expected one label per database (" + std::to_string(o->databases.size()) +
                                             "), got " + std::to_string(labels.size()));
      for (const std::string& l : labels)
        if (l.empty()) throw InputError("--labels", "", "expected non-empty labels, got '" + o->labels + "'");
    }
    if (o->resamples < 100) throw InputError("--resamples", "", "expected at least 100, got " + std::to_string(o->resamples));
    ReportOptions options;
    options.out = o->out;
    options.seed = o->seed;
    options.resamples = o->resamples;
    options.gnuplot = o->gnuplot;
    options.jobs = o->jobs;
    for (const std::string& f : o->flips) {
      const std::vector<std::string> pair = splitCommas(f);
      if (pair.size() != 2 || pair[0].empty() || pair[1].empty() || pair[0] == pair[1])
        throw InputError("--flip", "", "expected two different planners A,B, got '" + f + "'");
      options.flips.emplace_back(pair[0], pair[1]);
    }
    std::vector<ResultsSet> sets;
    for (std::size_t i = 0; i < o->databases.size(); ++i)
      sets.push_back(readResults(o->databases[i], labels.empty() ? "" : labels[i]));
    if (labels.empty() && sets.size() > 1)
      for (std::size_t i = 0; i < sets.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          if (sets[i].label == sets[j].label)
            throw InputError("--labels", "", "databases " + sets[j].file.string() + " and " + sets[i].file.string() +
                                                 " have the same name: give --labels");
    for (const std::string& d : o->profiles)
      options.profiles.push_back(profileDatasetFolder(d, o->robot, false, makeResolver(global)));
    const ReportOutput out = writeReport(sets, options);
    for (const std::string& line : out.flips) std::printf("%s\n", line.c_str());
    std::printf("report: %s (%zu runs, %zu plots)\n", out.index.string().c_str(), out.runs, out.plots);
    if (o->timing)
      std::fprintf(stderr, "report: %.2f s\n",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
  };
}

}  // namespace mbm::app
