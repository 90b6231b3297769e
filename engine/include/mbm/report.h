// Reading benchmark results: `mbm report`. Reads results databases (mbm's results.db, or what
// OMPL's ompl_benchmark_statistics makes of any OMPL log) and writes a self-contained HTML page
// (opens from a file, offline) with plots through gnuplot (one PNG, one SVG and the gnuplot
// script per plot), summary statistics with bootstrap confidence intervals, the best planner per
// dataset with a significance test, parameter sweeps, and side-by-side comparison of several
// databases.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mbm {

/// One run as a report reads it. Values the database does not have are NaN.
struct ReportRun {
  int id = 0;            // runs.id
  int experiment = 0;    // index into ResultsSet::experiments
  int planner = 0;       // index into ResultsSet::planners (by name: configs of one name are one planner)
  bool solved = false;
  double time = 0.0;     // seconds, as recorded (an unsolved run: the time it took)
  double solution_length = 0.0, simplified_length = 0.0;
  double collision_checks = 0.0, planning_attempts = 0.0;
};

/// One experiment row (mbm: one problem of a dataset).
struct ReportExperiment {
  std::string name;     // e.g. "box_panda/0001"
  std::string dataset;  // experiments.dataset when the database has it, else the name
  double time_limit = 0.0;  // seconds
  std::string version, host, date;
};

/// Everything one database holds that a report uses.
struct ResultsSet {
  std::filesystem::path file;
  std::string label;  // the file's name without extension unless given
  std::vector<ReportExperiment> experiments;
  std::vector<std::string> planners;  // in the order first recorded
  std::vector<ReportRun> runs;
  /// Progress samples of runs that have a best cost: run id -> (seconds, best cost), by time.
  std::map<int, std::vector<std::pair<double, double>>> progress;
  /// Run properties the database records (column names of `runs`).
  std::vector<std::string> columns;
};

/// Reads a results database (read-only). Throws InputError naming the file when it is not an
/// SQLite database, lacks OMPL's tables (experiments, plannerConfigs, runs) or the run
/// columns `time` and `solved`, or has no runs.
ResultsSet readResults(const std::filesystem::path& file, const std::string& label = "");

/// One problem of a dataset as `mbm profile` measures it (dataset_profile.h computes the
/// geometry; addDifficulty the rest from results). NaN: not known.
struct ProblemProfile {
  std::string name;  // as mbm benchmark names the experiment: "DATASET/NNNN"
  bool has_goal = true;      // false: a pose goal IK found no state for
  double start_clearance = 0.0, goal_clearance = 0.0;  // m, to the nearest world obstacle (< 0: penetrating)
  double joint_distance = 0.0;  // start to goal in the group's state space (rad / m)
  bool straight_valid = false;  // the straight start-goal motion is collision-free
  /// The goal's value of each of the group's joints (DatasetProfile::joint_names; a continuous
  /// joint's wrapped into [-pi, pi]); empty without a goal state.
  std::vector<double> goal_joints;
  // Difficulty, over every planner's runs in the results (addDifficulty).
  std::size_t runs = 0, solved = 0;
  double median_time = 0.0;  // s, over every run (NaN without runs)
};

struct DatasetProfile {
  std::string dataset;
  std::vector<ProblemProfile> problems;
  /// The planning group's joints, and their units ("rad", "m"), that goal_joints follow (empty:
  /// no per-joint measures).
  std::vector<std::string> joint_names, joint_units;
  // Difficulty (addDifficulty): every run on these problems, and where they come from.
  std::string difficulty_source;  // e.g. the results file
  std::vector<double> run_times;  // s, every run (unsolved ones with the time they took)
  std::size_t runs = 0, unsolved = 0;
};

/// Fills runs, solved and median_time of each problem, and the profile's run_times, runs and
/// unsolved, from the experiments of `results` of the same name (every planner). Returns the
/// number of problems matched.
std::size_t addDifficulty(DatasetProfile& profile, const ResultsSet& results);

/// One measure of a profile, and against a reference profile: a two-sample Kolmogorov-Smirnov
/// test of the per-problem values (of the runs, for run times); for shares (straight motions
/// valid, unsolved runs) Fisher's exact test, with d the difference of the shares.
struct ProfileMeasure {
  std::string name;        // e.g. "start-goal distance"
  std::string unit;        // e.g. "rad", "mm", "%", "s"
  double median = 0.0;     // the profile's median (shares: the share, in %)
  double ref_median = 0.0; // the reference's (NaN without one)
  double d = 0.0, p = 1.0; // the test (NaN without a reference or without data)
  std::size_t n = 0, ref_n = 0;
};
/// The measures: start-goal distance, start and goal clearance, straight motions valid, with
/// difficulty the median time per problem, every run's time and the unsolved runs, and then the
/// goals' value of each joint of the group ("goal NAME"; against the reference's joint of that
/// name).
std::vector<ProfileMeasure> profileMeasures(const DatasetProfile& profile, const DatasetProfile* reference);

/// The profiles (and the reference's, with the measures against it) as JSON.
std::string profileJson(const std::vector<DatasetProfile>& profiles, const DatasetProfile* reference);

struct ReportOptions {
  std::filesystem::path out;  // the report's folder (created)
  std::uint64_t seed = 1;     // the bootstrap's resamples
  int resamples = 2000;
  std::string gnuplot = "gnuplot";  // the program that draws the plots
  int jobs = 0;                     // gnuplot processes at once (0: one per core, at most 4)
  /// Planners to rank by the "wrong hypothesis" search (report --flip A,B); empty: none.
  std::vector<std::pair<std::string, std::string>> flips;
  /// Dataset profiles to add to the report (report --profile DATASET), with their difficulty.
  std::vector<DatasetProfile> profiles;
};

/// What a report wrote.
struct ReportOutput {
  std::filesystem::path index;  // DIR/index.html
  std::size_t plots = 0;        // plots drawn (each a PNG and an SVG)
  std::size_t runs = 0;         // runs read
  std::vector<std::string> flips;  // per --flip pair and set: the finding in one sentence
  /// Every plot in the page's order: its title and PNG (a GUI shows them).
  struct PlotFile {
    std::string title;
    std::filesystem::path png;
  };
  std::vector<PlotFile> plot_files;
};

/// Writes DIR/index.html and DIR/plots/ (NAME.png, NAME.svg, NAME.gp, NAME.dat) for `sets`
/// (one set: a report of it; several: side by side, the first the baseline). Every file is
/// written under a temporary name and renamed. Throws InputError for a --flip planner that no
/// set has, and when gnuplot cannot be run (naming the program) or fails (its message).
ReportOutput writeReport(const std::vector<ResultsSet>& sets, const ReportOptions& options);

/// Writes DIR/index.html, DIR/profile.json, DIR/profile-DATASET.csv per profile and DIR/plots/
/// (no results needed): per dataset a row per problem; plots of the clearances, and with
/// difficulty (addDifficulty) median time against clearance and against the start-goal
/// distance; with a reference, each measure against it. Throws InputError as writeReport does.
ReportOutput writeProfileReport(const std::vector<DatasetProfile>& profiles, const DatasetProfile* reference,
                                const ReportOptions& options);

/// A parameter sweep's configs: planner names of the form "BASE[PARAM=VALUE]" (what
/// `--planners "BASE:PARAM=LO..HI:STEP"` names them), grouped by BASE and PARAM when at least
/// two configs vary only PARAM. Each point: the planner's index and the value.
struct SweepSeries {
  std::string base, parameter;
  std::vector<std::pair<int, double>> points;  // by value
};
std::vector<SweepSeries> findSweeps(const std::vector<std::string>& planners);

}  // namespace mbm
