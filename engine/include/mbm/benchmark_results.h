// Benchmark results as OMPL's Benchmark class records them, and the three files mbm writes
// from them: OMPL benchmark logs (the text format `ompl_benchmark_statistics` parses), the
// SQLite database PlannerArena reads (the schema `ompl_benchmark_statistics` creates), and a
// CSV with one row per run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mbm {

/// A named, typed value: name as OMPL spells it ("solution length"), type one of REAL,
/// INTEGER, BOOLEAN, ENUM, TEXT (OMPL's property type suffixes), value as text.
struct Property {
  std::string name;
  std::string type;
  std::string value;
};

/// One run of one planner on one problem.
struct RunRecord {
  int run_index = 0;                 // 0-based run number of this planner on this problem
  std::vector<Property> properties;  // OMPL's run properties, plus mbm's (e.g. collision checks)
  /// Progress samples (e.g. best cost over time): each sample lists values for the planner's
  /// progress property names, in order.
  std::vector<std::vector<std::string>> progress;
};

/// One planner configuration's runs on one problem.
struct PlannerRecord {
  std::string name;  // as OMPL names it in logs, e.g. "geometric_RRTConnect" or a config name
  /// The planner's settings ("name = value" pairs, OMPL's "common properties").
  std::vector<std::pair<std::string, std::string>> settings;
  /// Progress property names and types, e.g. {"best cost", "REAL"}; empty when none. Include
  /// {"time", "REAL"} (seconds since the run started) as OMPL does: the database keys
  /// progress samples by (run, time).
  std::vector<std::pair<std::string, std::string>> progress_properties;
  std::vector<RunRecord> runs;
};

/// One experiment: the runs of every planner on one problem.
struct ExperimentRecord {
  std::string name;  // e.g. "box_panda/0003"
  /// Experiment parameters (PlannerArena filters on them): name, type, value.
  std::vector<Property> parameters;
  /// e.g. "OMPL 1.5.2, mbm 0.1.0 (git abc123)". OMPL's parser keeps only the last word of
  /// the log's "OMPL version ..." line, so logs and the database carry it as one word: a
  /// leading "OMPL " dropped, whitespace as '_' ("OMPL 1.5.2,_mbm_0.1.0_(git_abc123)").
  /// Names and host are written as one word for the same reason.
  std::string version;
  std::string host;
  std::string cpu_info;  // free text (lscpu output)
  std::string start_date;  // "YYYY-MM-DD HH:MM:SS", local time like OMPL
  std::uint64_t seed = 0;
  double time_limit = 0.0;    // seconds per run
  double memory_limit = 0.0;  // MB per run
  int run_count = 0;          // runs per planner
  double total_time = 0.0;    // seconds spent collecting the data
  std::string setup_info;     // free text: the state space and problem description
  std::vector<PlannerRecord> planners;
};

/// OMPL's status enum as it appears in logs and the database's enums table.
const std::vector<std::string>& plannerStatusNames();

/// Writes an experiment in OMPL's benchmark log format (as ompl::tools::Benchmark's
/// saveResultsToStream does), atomically. Throws InputError when the file can't be written.
/// Parameters, settings and properties are sorted as OMPL's std::maps sort them (by
/// "name TYPE"), so any order in the record gives OMPL's text. Where OMPL would write a log
/// its own parser misreads, the text is made readable: parameters with an empty value are
/// left out, a final newline is added to the setup and CPU blocks, separators inside values
/// (';' in run values, ',' and ';' in progress values, line breaks anywhere) are replaced.
void writeOmplLog(const ExperimentRecord& experiment, const std::filesystem::path& file);

/// The SQLite database PlannerArena reads, in the schema of OMPL's ompl_benchmark_statistics
/// (tables experiments, plannerConfigs, enums, runs, progress, and its views). Opening an
/// existing file continues it (for --resume). Every add is one transaction, so a kill never
/// leaves a half-written run. Not thread-safe: one writer (the benchmark runner's sink).
/// What it stores is what ompl_benchmark_statistics stores when it reads writeOmplLog's
/// output (same columns, column order, values and NULLs), except that values keep the
/// separators the log has to replace, and nan/inf of any sign and case are NULL.
/// Resume and merge bookkeeping are the extra tables mbm_runs(runid, experimentid, planner,
/// run_index, record) and mbm_experiments(experimentid, record).
class ResultsDatabase {
 public:
  /// Opens or creates. Throws InputError naming the file on failure.
  explicit ResultsDatabase(const std::filesystem::path& file);
  ~ResultsDatabase();
  ResultsDatabase(const ResultsDatabase&) = delete;
  ResultsDatabase& operator=(const ResultsDatabase&) = delete;

  /// Adds the experiment row (its runs none yet, or some) and returns its id; an experiment
  /// with the same name is reused (resume).
  int addExperiment(const ExperimentRecord& experiment);
  /// Adds one run of `planner` (config row created on first use) with its progress samples.
  /// A run already recorded (same experiment, planner name and run index) is left as it is.
  void addRun(int experiment_id, const PlannerRecord& planner, const RunRecord& run);
  /// Whether a run of this planner with this index is already recorded for the experiment.
  bool hasRun(int experiment_id, const std::string& planner_name, int run_index) const;
  /// Updates an experiment's total time and run count at the end.
  void finishExperiment(int experiment_id, double total_time, int run_count);

  std::size_t runCount() const;

  /// Per planner config name (in the order first recorded), over every experiment: runs,
  /// solved runs, and the median and mean of `time` over all its runs (seconds; an unsolved
  /// run counts with the time it took, as PlannerArena's time plots count it), and the median
  /// over its solved runs (NaN when none).
  struct PlannerTally {
    std::string planner;
    std::size_t runs = 0, solved = 0;
    double median_time = 0.0, mean_time = 0.0, median_solved_time = 0.0;
  };
  std::vector<PlannerTally> plannerTallies() const;

  /// Every run recorded for an experiment, grouped by planner (in the order first recorded),
  /// as they were added: for writing logs and CSV after a resumed benchmark.
  std::vector<PlannerRecord> loadRuns(int experiment_id) const;
  /// Every experiment (id, record without planners; total time and run count as finished) in
  /// the order added. Experiments added by an mbm older than this reader are left out.
  std::vector<std::pair<int, ExperimentRecord>> experiments() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes every run of every experiment as one CSV row (experiment, planner, run, then each
/// property by name; the header is the union of property names in the order first seen),
/// atomically. RFC 4180: CRLF line ends; a field with a comma, quote, CR or LF is quoted,
/// its quotes doubled. Throws InputError when the file can't be written.
void writeRunsCsv(const std::vector<ExperimentRecord>& experiments, const std::filesystem::path& file);

}  // namespace mbm
