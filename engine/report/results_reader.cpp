// Reads a results database in OMPL's benchmark schema (mbm's results.db, or one made by
// ompl_benchmark_statistics) for a report.
#include <mbm/error.h>
#include <mbm/report.h>

#include <sqlite3.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace mbm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class Db {
 public:
  explicit Db(const std::filesystem::path& file) : file_(file.string()) {
    if (!std::filesystem::is_regular_file(file))
      throw InputError(file_, "", "expected a results database (SQLite), no such file");
    if (sqlite3_open_v2(file_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      const std::string why = db_ ? sqlite3_errmsg(db_) : "cannot open";
      sqlite3_close(db_);
      db_ = nullptr;
      throw InputError(file_, "", "expected a results database (SQLite): " + why);
    }
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  /// Runs `sql`, calling row(stmt) per result row.
  template <class F>
  void query(const std::string& sql, F&& row) const {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
      const std::string why = sqlite3_errmsg(db_);
      throw InputError(file_, "", "expected a results database (OMPL's benchmark schema): " + why);
    }
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) row(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE)
      throw InputError(file_, "", std::string("expected a readable results database: ") + sqlite3_errmsg(db_));
  }

  std::vector<std::string> columns(const std::string& table) const {
    std::vector<std::string> out;
    query("PRAGMA table_info(" + table + ")", [&](sqlite3_stmt* st) { out.push_back(text(st, 1)); });
    return out;
  }

  static std::string text(sqlite3_stmt* st, int col) {
    const unsigned char* t = sqlite3_column_text(st, col);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  static double real(sqlite3_stmt* st, int col) {
    if (sqlite3_column_type(st, col) == SQLITE_NULL) return kNaN;
    return sqlite3_column_double(st, col);
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  sqlite3* db_ = nullptr;
};

bool has(const std::vector<std::string>& v, const std::string& x) {
  for (const auto& s : v)
    if (s == x) return true;
  return false;
}

}  // namespace

ResultsSet readResults(const std::filesystem::path& file, const std::string& label) {
  Db db(file);
  ResultsSet set;
  set.file = file;
  set.label = label.empty() ? file.stem().string() : label;
  // sqlite opens any file lazily: the first query tells whether it is a database at all.
  std::set<std::string> tables;
  db.query("SELECT name FROM sqlite_master WHERE type = 'table'",
           [&](sqlite3_stmt* st) { tables.insert(Db::text(st, 0)); });
  for (const char* t : {"experiments", "plannerConfigs", "runs"})
    if (!tables.count(t))
      throw InputError(db.file(), t, "expected a results database in OMPL's benchmark schema, this table is missing");
  set.columns = db.columns("runs");
  for (const char* c : {"time", "solved", "experimentid", "plannerid"})
    if (!has(set.columns, c)) throw InputError(db.file(), std::string("runs.") + c, "expected this column, missing");

  const std::vector<std::string> ecols = db.columns("experiments");
  const bool has_dataset = has(ecols, "dataset");
  std::map<int, int> experiment_index;
  const std::string esql = std::string("SELECT id, name, ") + (has(ecols, "timelimit") ? "timelimit" : "0") + ", " +
                           (has(ecols, "version") ? "version" : "''") + ", " +
                           (has(ecols, "hostname") ? "hostname" : "''") + ", " + (has(ecols, "date") ? "date" : "''") +
                           ", " + (has_dataset ? "dataset" : "''") + " FROM experiments ORDER BY id";
  db.query(esql, [&](sqlite3_stmt* st) {
    ReportExperiment e;
    e.name = Db::text(st, 1);
    e.time_limit = Db::real(st, 2);
    if (std::isnan(e.time_limit)) e.time_limit = 0.0;
    e.version = Db::text(st, 3);
    e.host = Db::text(st, 4);
    e.date = Db::text(st, 5);
    e.dataset = Db::text(st, 6);
    if (e.dataset.empty()) e.dataset = e.name;
    experiment_index[sqlite3_column_int(st, 0)] = static_cast<int>(set.experiments.size());
    set.experiments.push_back(std::move(e));
  });

  // Configs of one name are one planner (mbm and OMPL write a config row per distinct settings).
  std::map<int, int> planner_index;
  std::map<std::string, int> by_name;
  db.query("SELECT id, name FROM plannerConfigs ORDER BY id", [&](sqlite3_stmt* st) {
    const std::string name = Db::text(st, 1);
    auto [it, added] = by_name.emplace(name, static_cast<int>(set.planners.size()));
    if (added) set.planners.push_back(name);
    planner_index[sqlite3_column_int(st, 0)] = it->second;
  });

  auto col = [&](const char* c) { return has(set.columns, c) ? std::string(c) : std::string("NULL"); };
  const std::string rsql = "SELECT id, experimentid, plannerid, solved, time, " + col("solution_length") + ", " +
                           col("simplified_solution_length") + ", " + col("collision_checks") + ", " +
                           col("planning_attempts") + " FROM runs ORDER BY id";
  db.query(rsql, [&](sqlite3_stmt* st) {
    ReportRun r;
    r.id = sqlite3_column_int(st, 0);
    const auto e = experiment_index.find(sqlite3_column_int(st, 1));
    const auto p = planner_index.find(sqlite3_column_int(st, 2));
    if (e == experiment_index.end() || p == planner_index.end()) return;  // an orphan row: no report of it
    r.experiment = e->second;
    r.planner = p->second;
    r.solved = sqlite3_column_type(st, 3) != SQLITE_NULL && sqlite3_column_int(st, 3) != 0;
    r.time = Db::real(st, 4);
    if (std::isnan(r.time)) return;  // a run without a time says nothing a report shows
    r.solution_length = Db::real(st, 5);
    r.simplified_length = Db::real(st, 6);
    r.collision_checks = Db::real(st, 7);
    r.planning_attempts = Db::real(st, 8);
    set.runs.push_back(r);
  });
  if (set.runs.empty()) throw InputError(db.file(), "runs", "expected benchmark runs, the database has none");

  if (tables.count("progress") && has(db.columns("progress"), "best_cost")) {
    db.query("SELECT runid, time, best_cost FROM progress WHERE best_cost IS NOT NULL ORDER BY runid, time",
             [&](sqlite3_stmt* st) {
               const double t = Db::real(st, 1), c = Db::real(st, 2);
               if (std::isfinite(t) && std::isfinite(c)) set.progress[sqlite3_column_int(st, 0)].emplace_back(t, c);
             });
  }
  return set;
}

}  // namespace mbm
