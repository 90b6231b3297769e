// The SQLite database PlannerArena reads, built as ompl_benchmark_statistics builds it from a
// log: the same tables, columns (added with ALTER TABLE when first seen, in the same order),
// values and views, so that a database made from writeOmplLog's output by that script and one
// made here hold the same data.
#include <mbm/benchmark_results.h>

#include <nlohmann/json.hpp>
#include <mbm/error.h>

#include "ompl_format.h"

#include <sqlite3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <unordered_map>

namespace mbm {

namespace of = ompl_format;

namespace {

// ompl_benchmark_statistics' schema, character for character (SQLite keeps the text, and
// tools compare it).
constexpr const char* kSchema = R"(CREATE TABLE IF NOT EXISTS experiments
        (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
        totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
        version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
        date DATETIME, seed VARCHAR(24), setup TEXT);
        CREATE TABLE IF NOT EXISTS plannerConfigs
        (id INTEGER PRIMARY KEY AUTOINCREMENT,
        name VARCHAR(512) NOT NULL, settings TEXT);
        CREATE TABLE IF NOT EXISTS enums
        (name VARCHAR(512), value INTEGER, description TEXT,
        PRIMARY KEY (name, value));
        CREATE TABLE IF NOT EXISTS runs
        (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
        FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
        FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
        CREATE TABLE IF NOT EXISTS progress
        (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
        FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE))";

// mbm's own bookkeeping for --resume (PlannerArena reads only the tables above): which run
// index of which planner (by name) each row of runs is.
constexpr const char* kMbmSchema = R"(CREATE TABLE IF NOT EXISTS mbm_runs
        (runid INTEGER PRIMARY KEY, experimentid INTEGER NOT NULL, planner TEXT NOT NULL,
        run_index INTEGER NOT NULL, record TEXT, UNIQUE (experimentid, planner, run_index),
        FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
        CREATE TABLE IF NOT EXISTS mbm_experiments
        (experimentid INTEGER PRIMARY KEY, record TEXT NOT NULL,
        FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE))";

// The views of ompl_benchmark_statistics' computeViews (non-MoveIt logs).
std::string plannerRunsQuery(bool has_simplification_time) {
  return std::string(R"(SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,
            solved, )") +
         (has_simplification_time ? "time + simplification_time" : "time") +
         R"( AS total_time
            FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
            ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid)";
}

std::string perExperimentView(const std::string& s0) {
  const std::string s1 = R"(SELECT plannerid, plannerName, experimentid, AVG(solved) AS avg_solved,
        AVG(total_time) AS avg_total_time
        FROM ()" + s0 + R"() GROUP BY plannerid, experimentid)";
  return R"(SELECT plannerid, experimentid, MIN(avg_solved) AS avg_solved, avg_total_time
        FROM ()" +
         s1 + R"() GROUP BY plannerName, experimentid ORDER BY avg_solved DESC,
        avg_total_time ASC)";
}

std::string overallView(const std::string& s0) {
  const std::string s1 = R"(SELECT plannerid, plannerName, AVG(solved) AS avg_solved,
        AVG(total_time) AS avg_total_time
        FROM ()" + s0 + R"() GROUP BY plannerid)";
  return R"(SELECT plannerid, MIN(avg_solved) AS avg_solved, avg_total_time
        FROM ()" +
         s1 + R"() GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC)";
}

const std::vector<std::string> kExperimentColumns = {
    "id",      "name",     "totaltime", "timelimit", "memorylimit", "runcount",
    "version", "hostname", "cpuinfo",   "date",      "seed",        "setup"};
const std::vector<std::string> kRunColumns = {"id", "experimentid", "plannerid"};
const std::vector<std::string> kProgressColumns = {"runid", "time"};

std::string lower(const std::string& s) {
  std::string out = s;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A column name as SQL: bare like the script writes it, quoted only where bare would fail.
std::string sqlName(const std::string& name) {
  const bool bare =
      !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
      std::all_of(name.begin(), name.end(),
                  [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }) &&
      sqlite3_keyword_check(name.data(), static_cast<int>(name.size())) == 0;
  if (bare) return name;
  std::string out = "\"";
  for (char c : name) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A double as the script stores it: parsed back from the log's 6-digit text.
double asLogged(double x) { return std::stod(of::formatNumber(x)); }

std::string placeholders(std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += i ? ",?" : "?";
  return out;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? "," : "") + sqlName(names[i]);
  return out;
}

std::string trimRight(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

}  // namespace

struct ResultsDatabase::Impl {
  std::filesystem::path file;
  sqlite3* db = nullptr;
  // Column names of the tables that grow, in table order.
  std::vector<std::string> experiment_columns, run_columns, progress_columns;

  ~Impl() {
    if (db) sqlite3_close_v2(db);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file.string(), "", what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
  }

  // A prepared statement that finalizes itself.
  class Statement {
   public:
    Statement(const Impl& owner, const std::string& sql) : owner_(owner) {
      if (sqlite3_prepare_v2(owner.db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
        owner.fail("results database");
    }
    ~Statement() { sqlite3_finalize(stmt_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& text(const std::string& value) {
      check(sqlite3_bind_text(stmt_, ++bound_, value.c_str(), static_cast<int>(value.size()),
                              SQLITE_TRANSIENT));
      return *this;
    }
    // A measurement: NULL where the script stores None (empty, nan, inf).
    Statement& value(const std::string& v) { return of::isNullValue(v) ? null() : text(v); }
    Statement& real(double v) {
      check(sqlite3_bind_double(stmt_, ++bound_, v));
      return *this;
    }
    Statement& integer(std::int64_t v) {
      check(sqlite3_bind_int64(stmt_, ++bound_, v));
      return *this;
    }
    Statement& null() {
      check(sqlite3_bind_null(stmt_, ++bound_));
      return *this;
    }

    /// Steps once: true when a row is available.
    bool step() {
      const int rc = sqlite3_step(stmt_);
      if (rc == SQLITE_ROW) return true;
      if (rc != SQLITE_DONE) owner_.fail("results database");
      return false;
    }
    std::int64_t columnInt(int i) const { return sqlite3_column_int64(stmt_, i); }
    std::string columnText(int i) const {
      const unsigned char* t = sqlite3_column_text(stmt_, i);
      return t ? reinterpret_cast<const char*>(t) : "";
    }

   private:
    void check(int rc) const {
      if (rc != SQLITE_OK) owner_.fail("results database");
    }
    const Impl& owner_;
    sqlite3_stmt* stmt_ = nullptr;
    int bound_ = 0;
  };

  void exec(const std::string& sql) const {
    char* message = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string text = message ? message : sqlite3_errmsg(db);
      sqlite3_free(message);
      throw InputError(file.string(), "", "results database: " + text);
    }
  }

  /// Runs `body` as one transaction. BEGIN IMMEDIATE takes the write lock up front, so a
  /// reader (PlannerArena on the same file) never makes the commit fail half-way.
  void transaction(const std::function<void()>& body) {
    exec("BEGIN IMMEDIATE");
    try {
      body();
      exec("COMMIT");
    } catch (...) {
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      try {
        loadColumns();  // columns added inside the rolled-back transaction are gone
      } catch (...) {
      }
      throw;
    }
  }

  std::vector<std::string> columnsOf(const std::string& table) const {
    Statement s(*this, "PRAGMA table_info(" + table + ")");
    std::vector<std::string> names;
    while (s.step()) names.push_back(s.columnText(1));
    return names;
  }

  void loadColumns() {
    experiment_columns = columnsOf("experiments");
    run_columns = columnsOf("runs");
    progress_columns = columnsOf("progress");
  }

  static bool has(const std::vector<std::string>& columns, const std::string& name) {
    // SQLite column names are case-insensitive.
    const std::string key = lower(name);
    return std::any_of(columns.begin(), columns.end(),
                       [&](const std::string& c) { return lower(c) == key; });
  }

  /// Adds `name TYPE` to `table` unless present (the script's ALTER TABLE, same text).
  bool addColumn(const std::string& table, std::vector<std::string>& columns,
                 const std::string& name, const std::string& type) {
    if (has(columns, name)) return false;
    exec("ALTER TABLE " + table + " ADD " + sqlName(name) + " " + type);
    columns.push_back(name);
    return true;
  }

  void checkLayout(const std::string& table, const std::vector<std::string>& columns,
                   const std::vector<std::string>& expected) const {
    bool ok = columns.size() >= expected.size();
    for (std::size_t i = 0; ok && i < expected.size(); ++i) ok = lower(columns[i]) == expected[i];
    if (ok) return;
    std::string found;
    for (std::size_t i = 0; i < std::min(columns.size(), expected.size()); ++i)
      found += (i ? ", " : "") + columns[i];
    std::string wanted;
    for (std::size_t i = 0; i < expected.size(); ++i) wanted += (i ? ", " : "") + expected[i];
    throw InputError(
        file.string(), table,
        "not an OMPL benchmark database: expected columns (" + wanted + "), got (" + found + ")");
  }

  /// ompl_benchmark_statistics' computeViews: total time includes simplification time when
  /// runs have that column, so the views follow the columns.
  void computeViews() {
    const std::string s0 = plannerRunsQuery(has(run_columns, "simplification_time"));
    exec("DROP VIEW IF EXISTS bestPlannerConfigsPerExperiment");
    exec("CREATE VIEW IF NOT EXISTS bestPlannerConfigsPerExperiment AS " + perExperimentView(s0));
    exec("DROP VIEW IF EXISTS bestPlannerConfigs");
    exec("CREATE VIEW IF NOT EXISTS bestPlannerConfigs AS " + overallView(s0));
  }

  void open(const std::filesystem::path& path) {
    file = path;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK)
      fail("cannot open the results database");
    if (sqlite3_db_readonly(db, "main") == 1)
      throw InputError(file.string(), "", "cannot write the results database (read-only)");
    sqlite3_busy_timeout(db, 5000);
    // Rollback journal (DELETE) with synchronous=FULL rather than WAL: every commit is
    // complete inside this one file, so after a kill -9 the file alone (copied, uploaded,
    // opened read-only by PlannerArena) holds every finished run; a transaction cut short
    // leaves a hot journal beside it that the next open rolls back. WAL would keep committed
    // runs in a -wal file until a checkpoint, and readers need the -shm file writable.
    // synchronous=OFF: no fsync per commit. Planning runs of a few milliseconds made the
    // fsyncs the bottleneck (two workers queued on them). A killed process (Ctrl-C, kill -9)
    // still leaves a consistent file holding every committed run: its writes are in the OS's
    // cache and the journal makes each transaction atomic; only a power loss or an OS crash
    // during the benchmark could lose or damage recent runs.
    exec("PRAGMA journal_mode = DELETE");  // also the first read: fails on a non-database
    exec("PRAGMA synchronous = OFF");
    exec("PRAGMA foreign_keys = ON");
    transaction([&] {
      exec(kSchema);
      exec(kMbmSchema);
      Statement find(*this, "SELECT 1 FROM enums WHERE name = 'status'");
      if (!find.step()) {
        const std::vector<std::string>& names = plannerStatusNames();
        for (std::size_t i = 0; i < names.size(); ++i)
          Statement(*this, "INSERT INTO enums VALUES (?,?,?)")
              .text("status")
              .integer(static_cast<std::int64_t>(i))
              .text(names[i])
              .step();
      }
      loadColumns();
      checkLayout("experiments", experiment_columns, kExperimentColumns);
      checkLayout("runs", run_columns, kRunColumns);
      checkLayout("progress", progress_columns, kProgressColumns);
      computeViews();
    });
  }

  bool hasRun(std::int64_t experiment_id, const std::string& planner, int run_index) const {
    Statement s(*this,
                "SELECT 1 FROM mbm_runs WHERE experimentid = ? AND planner = ? AND run_index = ?");
    return s.integer(experiment_id).text(of::oneLine(planner)).integer(run_index).step();
  }

  std::int64_t plannerId(const PlannerRecord& planner) {
    const std::string name = of::oneLine(planner.name);
    const std::string settings = of::settingsText(planner);
    Statement find(*this, "SELECT id FROM plannerConfigs WHERE (name=? AND settings=?)");
    if (find.text(name).text(settings).step()) return find.columnInt(0);
    Statement(*this, "INSERT INTO plannerConfigs VALUES (?,?,?)")
        .null()
        .text(name)
        .text(settings)
        .step();
    return sqlite3_last_insert_rowid(db);
  }
};

namespace {
// A run as mbm recorded it (the runs table keeps OMPL's columns only), for loadRuns().
// An experiment as added (without its planners), for mbm merge.
std::string experimentJson(const ExperimentRecord& e) {
  nlohmann::json j;
  j["name"] = e.name;
  j["parameters"] = nlohmann::json::array();
  for (const Property& p : e.parameters) j["parameters"].push_back({p.name, p.type, p.value});
  j["version"] = e.version;
  j["host"] = e.host;
  j["cpu_info"] = e.cpu_info;
  j["start_date"] = e.start_date;
  j["seed"] = e.seed;
  j["time_limit"] = e.time_limit;
  j["memory_limit"] = e.memory_limit;
  j["setup_info"] = e.setup_info;
  return j.dump();
}

std::string recordJson(const PlannerRecord& planner, const RunRecord& run) {
  nlohmann::json j;
  j["planner"] = planner.name;
  j["settings"] = nlohmann::json::array();
  for (const auto& [k, v] : planner.settings) j["settings"].push_back({k, v});
  j["progress_properties"] = nlohmann::json::array();
  for (const auto& [n, t] : planner.progress_properties) j["progress_properties"].push_back({n, t});
  j["run_index"] = run.run_index;
  j["properties"] = nlohmann::json::array();
  for (const Property& p : run.properties) j["properties"].push_back({p.name, p.type, p.value});
  j["progress"] = run.progress;
  return j.dump();
}
}  // namespace

ResultsDatabase::ResultsDatabase(const std::filesystem::path& file)
    : impl_(std::make_unique<Impl>()) {
  impl_->open(file);
}

ResultsDatabase::~ResultsDatabase() = default;

int ResultsDatabase::addExperiment(const ExperimentRecord& e) {
  Impl& d = *impl_;
  using Statement = Impl::Statement;
  const std::string name = e.name.empty() ? "NO_NAME" : of::oneWord(e.name);
  std::int64_t id = 0;
  d.transaction([&] {
    Statement find(d, "SELECT id FROM experiments WHERE name = ? ORDER BY id LIMIT 1");
    if (find.text(name).step()) {
      id = find.columnInt(0);
      return;
    }
    std::vector<std::string> columns = {"name",     "totaltime", "timelimit", "memorylimit",
                                        "runcount", "version",   "hostname",  "cpuinfo",
                                        "date",     "seed",      "setup"};
    // Parameters as the log lists them, columns named and typed as the script reads them,
    // added in sorted column-name order as the script does. A parameter whose column would
    // repeat one (e.g. "name") is left out.
    std::vector<std::pair<std::string, const Property*>> params;  // column name, parameter
    for (std::size_t i : of::loggedParameters(e)) {
      const Property& p = e.parameters[i];
      const std::string column = of::parameterColumnName(of::oneLine(p.name));
      if (Impl::has(columns, column) || lower(column) == "id") continue;
      columns.push_back(column);
      params.push_back({column, &p});
    }
    std::vector<std::pair<std::string, const Property*>> by_name = params;
    std::sort(by_name.begin(), by_name.end());
    for (const auto& [column, p] : by_name)
      d.addColumn("experiments", d.experiment_columns, column, p->type);

    Statement insert(d, "INSERT INTO experiments (" + joinNames(columns) + ") VALUES (" +
                            placeholders(columns.size()) + ")");
    insert.text(name)
        .real(asLogged(e.total_time))
        .real(asLogged(e.time_limit))
        .real(asLogged(e.memory_limit))
        .integer(e.run_count)
        .text(of::databaseVersion(e.version))
        .text(e.host.empty() ? "UNKNOWN" : of::oneWord(e.host))
        .text(of::logBlock(e.cpu_info))
        .text(of::singleSpaced(of::oneLine(e.start_date)))  // the script re-joins the words
        .text(std::to_string(e.seed))
        .text(of::logBlock(e.setup_info));
    for (const auto& param : params) {
      // The script keeps the text between the first and a second " = " of the stripped line.
      std::string value = trimRight(of::oneLine(param.second->value));
      value = value.substr(0, value.find(" = "));
      insert.text(value);
    }
    insert.step();
    id = sqlite3_last_insert_rowid(d.db);
    Statement(d, "INSERT INTO mbm_experiments (experimentid, record) VALUES (?,?)").integer(id).text(experimentJson(e)).step();
  });
  return static_cast<int>(id);
}

void ResultsDatabase::addRun(int experiment_id, const PlannerRecord& planner,
                             const RunRecord& run) {
  Impl& d = *impl_;
  using Statement = Impl::Statement;
  d.transaction([&] {
    if (d.hasRun(experiment_id, planner.name, run.run_index)) return;  // already recorded
    const std::int64_t planner_id = d.plannerId(planner);

    // This run's properties in the log's order; words joined by '_' make the column name.
    PlannerRecord one;
    one.runs.push_back(run);
    std::vector<std::string> columns = {"experimentid", "plannerid"};
    std::vector<const Property*> values;
    bool added = false;
    for (const of::PropertyColumn& c : of::runPropertyColumns(one)) {
      const std::string column = of::runColumnName(c.name);
      if (Impl::has(columns, column) || lower(column) == "id") continue;  // never the row id
      added |= d.addColumn("runs", d.run_columns, column, c.type);
      columns.push_back(column);
      values.push_back(
          &*std::find_if(run.properties.begin(), run.properties.end(),
                         [&](const Property& p) { return p.name == c.name && p.type == c.type; }));
    }
    Statement insert(d, "INSERT INTO runs (" + joinNames(columns) + ") VALUES (" +
                            placeholders(columns.size()) + ")");
    insert.integer(experiment_id).integer(planner_id);
    for (const Property* p : values) insert.value(p->value);
    insert.step();
    const std::int64_t run_id = sqlite3_last_insert_rowid(d.db);

    const auto progress = of::progressColumns(planner);
    if (!progress.empty()) {
      std::vector<std::string> pcolumns = {"runid"};
      std::vector<std::size_t> indices;
      for (const auto& [c, index] : progress) {
        const std::string column = of::runColumnName(c.name);
        if (Impl::has(pcolumns, column)) continue;
        d.addColumn("progress", d.progress_columns, column, c.type);
        pcolumns.push_back(column);
        indices.push_back(index);
      }
      // A repeated time is dropped, as the script does ("Ignoring duplicate progress data").
      const std::string sql = "INSERT OR IGNORE INTO progress (" + joinNames(pcolumns) +
                              ") VALUES (" + placeholders(pcolumns.size()) + ")";
      for (const std::vector<std::string>& sample : run.progress) {
        Statement s(d, sql);
        s.integer(run_id);
        for (std::size_t index : indices) s.value(index < sample.size() ? sample[index] : "");
        s.step();
      }
    }

    Statement(d, "INSERT INTO mbm_runs (runid, experimentid, planner, run_index, record) VALUES (?,?,?,?,?)")
        .integer(run_id)
        .integer(experiment_id)
        .text(of::oneLine(planner.name))
        .integer(run.run_index)
        .text(recordJson(planner, run))
        .step();
    if (added) d.computeViews();
  });
}

bool ResultsDatabase::hasRun(int experiment_id, const std::string& planner_name,
                             int run_index) const {
  return impl_->hasRun(experiment_id, planner_name, run_index);
}

void ResultsDatabase::finishExperiment(int experiment_id, double total_time, int run_count) {
  Impl& d = *impl_;
  d.transaction([&] {
    Impl::Statement(d, "UPDATE experiments SET totaltime = ?, runcount = ? WHERE id = ?")
        .real(asLogged(total_time))
        .integer(run_count)
        .integer(experiment_id)
        .step();
  });
}

std::vector<PlannerRecord> ResultsDatabase::loadRuns(int experiment_id) const {
  std::vector<PlannerRecord> out;
  Impl::Statement s(*impl_, "SELECT record FROM mbm_runs WHERE experimentid = ? ORDER BY runid");
  s.integer(experiment_id);
  while (s.step()) try {
    const nlohmann::json j = nlohmann::json::parse(s.columnText(0));
    const std::string name = j.at("planner").get<std::string>();
    auto it = std::find_if(out.begin(), out.end(), [&](const PlannerRecord& p) { return p.name == name; });
    if (it == out.end()) {
      PlannerRecord p;
      p.name = name;
      for (const auto& kv : j.at("settings")) p.settings.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
      for (const auto& kv : j.at("progress_properties"))
        p.progress_properties.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
      out.push_back(std::move(p));
      it = out.end() - 1;
    }
    RunRecord r;
    r.run_index = j.at("run_index").get<int>();
    for (const auto& p : j.at("properties"))
      r.properties.push_back({p.at(0).get<std::string>(), p.at(1).get<std::string>(), p.at(2).get<std::string>()});
    r.progress = j.at("progress").get<std::vector<std::vector<std::string>>>();
    it->runs.push_back(std::move(r));
  } catch (const nlohmann::json::exception& e) {  // a corrupt database: bad input, not a bug
    throw InputError(impl_->file.string(), "mbm_runs.record", std::string("expected a run record (JSON): ") + e.what());
  }
  return out;
}

std::vector<std::pair<int, ExperimentRecord>> ResultsDatabase::experiments() const {
  std::vector<std::pair<int, ExperimentRecord>> out;
  Impl::Statement s(*impl_,
                    "SELECT experiments.id, mbm_experiments.record, experiments.totaltime, experiments.runcount FROM "
                    "experiments JOIN mbm_experiments ON mbm_experiments.experimentid = experiments.id ORDER BY "
                    "experiments.id");
  while (s.step()) try {
    const nlohmann::json j = nlohmann::json::parse(s.columnText(1));
    ExperimentRecord e;
    e.name = j.at("name").get<std::string>();
    for (const auto& p : j.at("parameters"))
      e.parameters.push_back({p.at(0).get<std::string>(), p.at(1).get<std::string>(), p.at(2).get<std::string>()});
    e.version = j.at("version").get<std::string>();
    e.host = j.at("host").get<std::string>();
    e.cpu_info = j.at("cpu_info").get<std::string>();
    e.start_date = j.at("start_date").get<std::string>();
    e.seed = j.at("seed").get<std::uint64_t>();
    e.time_limit = j.at("time_limit").get<double>();
    e.memory_limit = j.at("memory_limit").get<double>();
    e.setup_info = j.at("setup_info").get<std::string>();
    char* end = nullptr;
    const std::string total = s.columnText(2);
    e.total_time = std::strtod(total.c_str(), &end);
    e.run_count = static_cast<int>(s.columnInt(3));
    out.emplace_back(static_cast<int>(s.columnInt(0)), std::move(e));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(impl_->file.string(), "mbm_experiments.record",
                     std::string("expected an experiment record (JSON): ") + e.what());
  }
  return out;
}

std::vector<ResultsDatabase::PlannerTally> ResultsDatabase::plannerTallies() const {
  std::vector<PlannerTally> out;
  std::vector<std::vector<double>> times, solved_times;  // per tally
  std::unordered_map<std::string, std::size_t> index;
  Impl::Statement s(*impl_,
                    "SELECT plannerConfigs.name, runs.time, runs.solved FROM runs JOIN plannerConfigs ON "
                    "runs.plannerid = plannerConfigs.id ORDER BY runs.id");
  while (s.step()) {
    const auto [it, added] = index.try_emplace(s.columnText(0), out.size());
    if (added) {
      out.push_back({it->first});
      times.emplace_back();
      solved_times.emplace_back();
    }
    PlannerTally& t = out[it->second];
    const bool solved = s.columnInt(2) != 0;
    ++t.runs;
    t.solved += solved ? 1 : 0;
    const std::string time = s.columnText(1);
    char* end = nullptr;
    const double seconds = std::strtod(time.c_str(), &end);
    if (time.empty() || end != time.c_str() + time.size() || !std::isfinite(seconds)) continue;  // no time recorded
    times[it->second].push_back(seconds);
    if (solved) solved_times[it->second].push_back(seconds);
  }
  auto median = [](std::vector<double>& v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
  };
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].median_solved_time = median(solved_times[k]);
    if (times[k].empty()) continue;
    out[k].median_time = median(times[k]);
    double sum = 0.0;
    for (double x : times[k]) sum += x;
    out[k].mean_time = sum / static_cast<double>(times[k].size());
  }
  return out;
}

std::size_t ResultsDatabase::runCount() const {
  Impl::Statement s(*impl_, "SELECT count(*) FROM runs");
  s.step();
  return static_cast<std::size_t>(s.columnInt(0));
}

}  // namespace mbm
