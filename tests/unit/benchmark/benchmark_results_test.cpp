// Benchmark outputs: OMPL logs (checked against OMPL 1.5.2's own log and parsed by
// ompl_benchmark_statistics), the PlannerArena database (checked against the database that
// script made of OMPL's log, and against what it makes of ours), and the runs CSV.
#include "fixture.h"

#include <mbm/benchmark_results.h>

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>

namespace mbm {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test.
fs::path tempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() / "mbm_benchmark_test" /
                     (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path referenceDir() { return test::sharedDir() / "reference"; }

#define REQUIRE_REFERENCE()                                                             \
  do {                                                                                  \
    if (!fs::exists(referenceDir() / "reference.log"))                                  \
      GTEST_SKIP() << "OMPL's reference outputs are absent (" << referenceDir() << ")"; \
  } while (0)

bool haveStatisticsTool() {
  return std::system("command -v ompl_benchmark_statistics >/dev/null 2>&1") == 0;
}

#define REQUIRE_STATISTICS_TOOL()                                                        \
  do {                                                                                   \
    if (!haveStatisticsTool())                                                           \
      GTEST_SKIP() << "ompl_benchmark_statistics is absent (Debian package ompl-demos)"; \
  } while (0)

// Runs `ompl_benchmark_statistics LOG -d DB`; returns its exit status and output.
std::pair<int, std::string> runStatistics(const fs::path& log, const fs::path& db) {
  const fs::path out = db.string() + ".out";
  const std::string cmd = "ompl_benchmark_statistics '" + log.string() + "' -d '" + db.string() +
                          "' >'" + out.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return {status, readTextFile(out)};
}

std::vector<std::string> split(const std::string& text, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(sep, start)) != std::string::npos; start = at + sep.size())
    out.push_back(text.substr(start, at - start));
  out.push_back(text.substr(start));
  return out;
}

// The text between the n-th "<<<|\n" and the "|>>>" after it.
std::string block(const std::string& log, int n) {
  std::size_t at = 0;
  for (int i = 0; i <= n; ++i) at = log.find("<<<|\n", at) + 5;
  return log.substr(at, log.find("|>>>", at) - at);
}

// Properties from "name TYPE" strings and a run line of the reference log ("v; v; ...; ").
std::vector<Property> properties(const std::vector<std::string>& keys, const std::string& line) {
  const std::vector<std::string> values = split(line, "; ");
  std::vector<Property> out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::size_t space = keys[i].rfind(' ');
    out.push_back({keys[i].substr(0, space), keys[i].substr(space + 1), values.at(i)});
  }
  return out;
}

// The experiment of /work/shared/reference/reference.log, from its numbers. Parameters,
// settings and properties are given out of order: the writer must sort them as OMPL does.
ExperimentRecord referenceExperiment() {
  ExperimentRecord e;
  e.name = "reference_2d_wall";
  e.parameters = {{"robot", "TEXT", "point2d"}, {"problem_index", "INTEGER", "1"}};
  e.version = "";  // Debian's OMPL prints none
  e.host = "vm";
  e.start_date = "2026-12-12 22:58:06";
  if (fs::exists(referenceDir() / "reference.log")) {
    const std::string log = readTextFile(referenceDir() / "reference.log");
    e.setup_info = block(log, 0);
    e.cpu_info = block(log, 1);
  }
  e.seed = 42;
  e.time_limit = 0.2;
  e.memory_limit = 1024;
  e.run_count = 3;
  e.total_time = 0.774851;

  PlannerRecord connect;
  connect.name = "geometric_RRTConnect";
  connect.settings = {
      {"valid_segment_count_factor", "1"}, {"range", "0.282843"},
      {"projection.cellsize_factor", "0"}, {"projection.cellsize.1", "0.05"},
      {"projection.cellsize.0", "0.05"},   {"longest_valid_segment_fraction", "0.01"},
      {"intermediate_states", "0"}};
  const std::vector<std::string> connect_keys = {"approx goal distance REAL",
                                                 "approximate solution BOOLEAN",
                                                 "correct solution BOOLEAN",
                                                 "correct solution strict BOOLEAN",
                                                 "graph motions INTEGER",
                                                 "graph states INTEGER",
                                                 "memory REAL",
                                                 "simplification time REAL",
                                                 "simplified correct solution BOOLEAN",
                                                 "simplified correct solution strict BOOLEAN",
                                                 "simplified solution clearance REAL",
                                                 "simplified solution length REAL",
                                                 "simplified solution segments INTEGER",
                                                 "simplified solution smoothness REAL",
                                                 "solution clearance REAL",
                                                 "solution difference REAL",
                                                 "solution length REAL",
                                                 "solution segments INTEGER",
                                                 "solution smoothness REAL",
                                                 "solved BOOLEAN",
                                                 "status ENUM",
                                                 "time REAL",
                                                 "valid segment fraction REAL"};
  const std::vector<std::string> connect_runs = {
      "0; 0; 1; 1; 28; 29; 9.30078; 9.4587e-05; 1; 0; 0; 1.69921; 4; 74.4417; 0; 0; 3.06439; 13; "
      "300.435; 1; 6; 0.00037126; 0.310345",
      "0; 0; 1; 1; 13; 14; 9.60938; 4.8701e-05; 1; 0; 0; 1.67221; 4; 44.1451; 0; 0; 2.31678; 9; "
      "125.645; 1; 6; 7.8918e-05; 0.444444",
      "0; 0; 1; 1; 44; 45; 9.60938; 9.8726e-05; 1; 1; 0; 1.7018; 3; 12.4259; 0; 0; 2.47111; 12; "
      "565.552; 1; 6; 0.000101582; 0.409524"};
  for (int i = 0; i < 3; ++i) {
    RunRecord run;
    run.run_index = i;
    run.properties = properties(connect_keys, connect_runs[i]);
    std::reverse(run.properties.begin(), run.properties.end());
    connect.runs.push_back(run);
  }

  PlannerRecord star;
  star.name = "geometric_RRTstar";
  star.settings = {{"use_k_nearest", "1"},
                   {"delay_collision_checking", "1"},
                   {"focus_search", "0"},
                   {"goal_bias", "0.05"},
                   {"informed_sampling", "0"},
                   {"longest_valid_segment_fraction", "0.01"},
                   {"new_state_rejection", "0"},
                   {"number_sampling_attempts", "100"},
                   {"ordered_sampling", "0"},
                   {"ordering_batch_size", "1"},
                   {"projection.cellsize.0", "0.05"},
                   {"projection.cellsize.1", "0.05"},
                   {"projection.cellsize_factor", "0"},
                   {"prune_threshold", "0.05"},
                   {"pruned_measure", "0"},
                   {"range", "0.282843"},
                   {"rewire_factor", "1.1"},
                   {"sample_rejection", "0"},
                   {"tree_pruning", "0"},
                   {"use_admissible_heuristic", "1"},
                   {"valid_segment_count_factor", "1"}};
  const std::vector<std::string> star_keys = {"approximate solution BOOLEAN",
                                              "best cost REAL",
                                              "correct solution BOOLEAN",
                                              "correct solution strict BOOLEAN",
                                              "graph motions INTEGER",
                                              "graph states INTEGER",
                                              "iterations INTEGER",
                                              "memory REAL",
                                              "simplification time REAL",
                                              "simplified correct solution BOOLEAN",
                                              "simplified correct solution strict BOOLEAN",
                                              "simplified solution clearance REAL",
                                              "simplified solution length REAL",
                                              "simplified solution segments INTEGER",
                                              "simplified solution smoothness REAL",
                                              "solution clearance REAL",
                                              "solution difference REAL",
                                              "solution length REAL",
                                              "solution segments INTEGER",
                                              "solution smoothness REAL",
                                              "solved BOOLEAN",
                                              "status ENUM",
                                              "time REAL",
                                              "valid segment fraction REAL"};
  const std::vector<std::string> star_runs = {
      "0; 1.675995; 1; 0; 4563; 4564; 4986; 10.7344; 0.000114696; 1; 0; 0; 1.67165; 4; 18.0534; 0; "
      "0; 1.676; 15; 236.054; 1; 6; 0.243902; 0.353723",
      "0; 1.672893; 1; 0; 4546; 4547; 4953; 11.8516; 9.8535e-05; 1; 1; 0; 1.68627; 3; 12.3648; 0; "
      "0; 1.67289; 11; 92.3924; 1; 6; 0.258587; 0.328203",
      "0; 1.674494; 1; 0; 4774; 4775; 5218; 12.2266; 0.000130916; 1; 0; 0; 1.66225; 3; 12.6575; 0; "
      "0; 1.67449; 12; 245.429; 1; 6; 0.243656; 0.29718"};
  // Progress as OMPL logged it (best cost, iterations, time), given here as time, best cost,
  // iterations.
  const std::vector<std::string> star_progress = {
      "1.685759,1620,0.0501154,;1.685758,2450,0.100373,;1.685628,3459,0.150527,;1.676375,4375,0."
      "200638,;",
      "1.674814,1355,0.0509242,;1.674718,2292,0.101048,;1.672954,3175,0.151238,;1.672893,4256,0."
      "201331,;1.672893,4953,0.25506,;",
      "1.685276,1461,0.0517149,;1.682302,2490,0.101842,;1.682071,3606,0.151948,;1.674494,4642,0."
      "20204,;"};
  star.progress_properties = {{"time", "REAL"}, {"best cost", "REAL"}, {"iterations", "INTEGER"}};
  for (int i = 0; i < 3; ++i) {
    RunRecord run;
    run.run_index = i;
    run.properties = properties(star_keys, star_runs[i]);
    std::rotate(run.properties.begin(), run.properties.begin() + 5, run.properties.end());
    for (const std::string& sample : split(star_progress[i], ";")) {
      if (sample.empty()) continue;
      const std::vector<std::string> v = split(sample, ",");
      run.progress.push_back({v.at(2), v.at(0), v.at(1)});
    }
    star.runs.push_back(run);
  }
  e.planners = {connect, star};
  return e;
}

// An experiment with what real runs bring: words in names, nan and inf, missing values, a
// repeated progress time, an empty parameter, and a version, host and blocks to clean up.
ExperimentRecord awkwardExperiment(const std::string& name = "box_panda/0003") {
  ExperimentRecord e;
  e.name = name;
  e.parameters = {
      {"robot", "TEXT", "panda"}, {"problem index", "INTEGER", "3"}, {"note", "TEXT", ""}};
  e.version = "OMPL 1.5.2, mbm 0.1.0 (git abc123)";
  e.host = "ci host";
  e.cpu_info = "Architecture: x86_64\nModel name:   AMD EPYC";  // no final newline
  e.setup_info = "Robot panda, scene box\n|>>> not the end\nlast line\n";
  e.start_date = "2026-01-02 03:04:05";
  e.seed = 7;
  e.time_limit = 1.5;
  e.memory_limit = 4096;
  e.run_count = 3;
  e.total_time = 12.3456789;

  PlannerRecord connect;
  connect.name = "geometric_RRTConnect";
  connect.settings = {{"range", "0.5"}, {"intermediate_states", "0"}};
  for (int i = 0; i < 3; ++i) {
    RunRecord run;
    run.run_index = i;
    run.properties = {{"time", "REAL", std::to_string(0.1 * (i + 1))},
                      {"solved", "BOOLEAN", i == 2 ? "0" : "1"},
                      {"status", "ENUM", i == 2 ? "4" : "6"},
                      {"simplification time", "REAL", "0.01"},
                      {"solution length", "REAL", i == 2 ? "inf" : "2.5"},
                      {"approx goal distance", "REAL", "nan"},
                      {"collision checks", "INTEGER", std::to_string(1000 + i)},
                      {"planner note", "TEXT", i == 1 ? "" : "fine"}};
    connect.runs.push_back(run);
  }
  PlannerRecord star;
  star.name = "geometric_RRTstar";
  star.settings = {{"range", "0.5"}, {"goal_bias", "0.05"}};
  star.progress_properties = {{"time", "REAL"}, {"best cost", "REAL"}, {"iterations", "INTEGER"}};
  for (int i = 0; i < 3; ++i) {
    RunRecord run;
    run.run_index = i;
    run.properties = {{"time", "REAL", "1.5"},       {"solved", "BOOLEAN", "1"},
                      {"status", "ENUM", "6"},       {"simplification time", "REAL", "0.02"},
                      {"best cost", "REAL", "3.25"}, {"iterations", "INTEGER", "5000"}};
    run.progress = {
        {"0.5", "inf", "100"}, {"1", "3.5", "2000"}, {"1", "3.4", "2100"}, {"1.5", "3.25", "5000"}};
    star.runs.push_back(run);
  }
  e.planners = {connect, star};
  return e;
}

// A REAL value as Db renders it.
std::string real(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "r:%.17g", x);
  return buffer;
}

// A read-only look at a database, values rendered with their storage class.
class Db {
 public:
  explicit Db(const fs::path& file) {
    EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK)
        << file;
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  std::vector<std::vector<std::string>> rows(const std::string& sql) const {
    std::vector<std::vector<std::string>> out;
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
      return out;
    }
    while (sqlite3_step(s) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(s); ++i) {
        switch (sqlite3_column_type(s, i)) {
          case SQLITE_INTEGER:
            row.push_back("i:" + std::to_string(sqlite3_column_int64(s, i)));
            break;
          case SQLITE_FLOAT:
            row.push_back(real(sqlite3_column_double(s, i)));
            break;
          case SQLITE_NULL:
            row.push_back("null");
            break;
          default:
            row.push_back("t:" +
                          std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, i))));
        }
      }
      out.push_back(row);
    }
    sqlite3_finalize(s);
    return out;
  }

  std::string value(const std::string& sql) const {
    const auto r = rows(sql);
    return r.empty() || r[0].empty() ? "(none)" : r[0][0];
  }

  // The tables and views PlannerArena reads: name -> SQL with whitespace runs collapsed.
  std::map<std::string, std::string> schema() const {
    std::map<std::string, std::string> out;
    for (const auto& r : rows("SELECT name, sql FROM sqlite_master WHERE type IN ('table', 'view') "
                              "AND name NOT LIKE 'sqlite%' AND name NOT LIKE 'mbm%'")) {
      std::string sql;
      for (char c : r[1].substr(2)) {
        const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
        if (space && (sql.empty() || sql.back() == ' ')) continue;
        sql += space ? ' ' : c;
      }
      out[r[0].substr(2)] = sql;
    }
    return out;
  }

  // Every row of every table PlannerArena reads.
  std::map<std::string, std::vector<std::vector<std::string>>> contents() const {
    std::map<std::string, std::vector<std::vector<std::string>>> out;
    for (const char* table : {"experiments", "plannerConfigs", "enums", "runs", "progress"})
      out[table] = rows(std::string("SELECT * FROM ") + table + " ORDER BY rowid");
    return out;
  }

  std::vector<std::string> columns(const std::string& table) const {
    std::vector<std::string> out;
    for (const auto& r : rows("PRAGMA table_info(" + table + ")")) out.push_back(r[1].substr(2));
    return out;
  }

 private:
  sqlite3* db_ = nullptr;
};

// Writes every run of `e` through ResultsDatabase, as the benchmark runner does.
void storeExperiment(const fs::path& file, const ExperimentRecord& e) {
  ResultsDatabase db(file);
  const int id = db.addExperiment(e);
  for (const PlannerRecord& planner : e.planners)
    for (const RunRecord& run : planner.runs) db.addRun(id, planner, run);
  db.finishExperiment(id, e.total_time, e.run_count);
}

TEST(OmplLog, StatusNamesAreOmplsPlannerStatus) {
  const std::vector<std::string>& names = plannerStatusNames();
  ASSERT_EQ(names.size(), 9u);
  EXPECT_EQ(names[4], "Timeout");
  EXPECT_EQ(names[6], "Exact solution");
  EXPECT_EQ(names[8], "Unknown status");  // ABORT has no text in OMPL 1.5.2
}

TEST(OmplLog, ReproducesOmplsOwnLog) {
  REQUIRE_REFERENCE();
  const fs::path log = tempDir() / "reference.log";
  writeOmplLog(referenceExperiment(), log);
  // Host, date and CPU block are the reference's own here, so the whole text must match.
  const std::vector<std::string> ours = split(readTextFile(log), "\n");
  const std::vector<std::string> theirs =
      split(readTextFile(referenceDir() / "reference.log"), "\n");
  ASSERT_EQ(ours.size(), theirs.size());
  for (std::size_t i = 0; i < ours.size(); ++i) EXPECT_EQ(ours[i], theirs[i]) << "line " << i + 1;
}

TEST(OmplLog, ParsedByOmplBenchmarkStatistics) {
  REQUIRE_STATISTICS_TOOL();
  const fs::path dir = tempDir();
  const ExperimentRecord e = awkwardExperiment();
  writeOmplLog(e, dir / "awkward.log");
  const auto [status, output] = runStatistics(dir / "awkward.log", dir / "script.db");
  ASSERT_EQ(status, 0) << output;

  Db db(dir / "script.db");
  EXPECT_EQ(db.value("SELECT count(*) FROM runs"), "i:6");
  EXPECT_EQ(db.value("SELECT count(*) FROM progress"), "i:9");  // 4 samples a run, 1 repeated time
  EXPECT_EQ(db.value("SELECT name FROM experiments"), "t:box_panda/0003");
  EXPECT_EQ(db.value("SELECT version FROM experiments"), "t:OMPL 1.5.2,_mbm_0.1.0_(git_abc123)");
  EXPECT_EQ(db.value("SELECT hostname FROM experiments"), "t:ci_host");
  EXPECT_EQ(db.value("SELECT problemindex FROM experiments"), "i:3");
  EXPECT_EQ(db.value("SELECT cpuinfo FROM experiments"),
            "t:Architecture: x86_64\nModel name:   AMD EPYC\n");
  EXPECT_EQ(db.value("SELECT setup FROM experiments"),
            "t:Robot panda, scene box\n |>>> not the end\nlast line\n");
  EXPECT_EQ(db.value("SELECT totaltime FROM experiments"), real(12.3457));  // as logged: 6 digits
  EXPECT_EQ(db.value("SELECT seed FROM experiments"), "t:7");
  EXPECT_EQ(db.value("SELECT collision_checks FROM runs WHERE id = 2"), "i:1001");
  EXPECT_EQ(db.value("SELECT solution_length FROM runs WHERE id = 3"), "null");       // inf
  EXPECT_EQ(db.value("SELECT approx_goal_distance FROM runs WHERE id = 1"), "null");  // nan
  EXPECT_EQ(db.value("SELECT planner_note FROM runs WHERE id = 2"), "null");          // empty
  EXPECT_EQ(db.value("SELECT best_cost FROM progress WHERE runid = 4 AND time = 0.5"), "null");
  EXPECT_EQ(db.value("SELECT settings FROM plannerConfigs WHERE id = 2"),
            "t:goal_bias = 0.05\n;range = 0.5\n;");
  EXPECT_EQ(db.value("SELECT count(*) FROM bestPlannerConfigs"), "i:2");

  // ResultsDatabase, fed the same runs, makes the same database.
  storeExperiment(dir / "ours.db", e);
  Db ours(dir / "ours.db");
  EXPECT_EQ(ours.schema(), db.schema());
  EXPECT_EQ(ours.contents(), db.contents());
}

TEST(OmplLog, BadPathNamesTheFile) {
  const fs::path dir = tempDir();
  std::ofstream(dir / "plain.txt") << "x";
  EXPECT_INPUT_ERROR(writeOmplLog(referenceExperiment(), dir / "plain.txt" / "sub" / "out.log"),
                     "out.log", "cannot write");
}

TEST(ResultsDatabase, MatchesTheDatabaseOmplsToolsMade) {
  REQUIRE_REFERENCE();
  const fs::path file = tempDir() / "results.db";
  storeExperiment(file, referenceExperiment());
  Db ours(file);
  Db reference(referenceDir() / "reference.db");
  const auto our_schema = ours.schema();
  const auto reference_schema = reference.schema();
  EXPECT_EQ(our_schema, reference_schema);
  for (const auto& [name, sql] : reference_schema) EXPECT_EQ(our_schema.count(name), 1u) << name;
  EXPECT_EQ(ours.contents(), reference.contents());
  EXPECT_EQ(ours.columns("experiments").size(), 14u);
  EXPECT_EQ(ours.columns("runs").at(3), "approx_goal_distance");
  // PlannerArena's entry points.
  EXPECT_EQ(ours.rows("SELECT * FROM bestPlannerConfigs"),
            reference.rows("SELECT * FROM bestPlannerConfigs"));
  EXPECT_EQ(ours.rows("SELECT * FROM bestPlannerConfigsPerExperiment"),
            reference.rows("SELECT * FROM bestPlannerConfigsPerExperiment"));
}

TEST(ResultsDatabase, ResumesAfterReopening) {
  const fs::path file = tempDir() / "results.db";
  const ExperimentRecord e = awkwardExperiment();
  int id = 0;
  {
    ResultsDatabase db(file);
    id = db.addExperiment(e);
    db.addRun(id, e.planners[0], e.planners[0].runs[0]);
    db.addRun(id, e.planners[0], e.planners[0].runs[1]);
    db.addRun(id, e.planners[1], e.planners[1].runs[0]);
    EXPECT_EQ(db.runCount(), 3u);
  }
  ResultsDatabase db(file);
  EXPECT_EQ(db.runCount(), 3u);
  EXPECT_EQ(db.addExperiment(e), id);  // same name: the same experiment
  EXPECT_TRUE(db.hasRun(id, "geometric_RRTConnect", 0));
  EXPECT_TRUE(db.hasRun(id, "geometric_RRTConnect", 1));
  EXPECT_FALSE(db.hasRun(id, "geometric_RRTConnect", 2));
  EXPECT_TRUE(db.hasRun(id, "geometric_RRTstar", 0));
  EXPECT_FALSE(db.hasRun(id, "geometric_RRTstar", 1));
  EXPECT_FALSE(db.hasRun(id + 1, "geometric_RRTConnect", 0));
  db.addRun(id, e.planners[0], e.planners[0].runs[1]);  // already there: nothing changes
  EXPECT_EQ(db.runCount(), 3u);
  for (const PlannerRecord& planner : e.planners)
    for (const RunRecord& run : planner.runs)
      if (!db.hasRun(id, planner.name, run.run_index)) db.addRun(id, planner, run);
  db.finishExperiment(id, 99.5, 3);
  EXPECT_EQ(db.runCount(), 6u);

  Db check(file);
  EXPECT_EQ(check.value("SELECT count(*) FROM experiments"), "i:1");
  EXPECT_EQ(check.value("SELECT count(*) FROM plannerConfigs"), "i:2");
  EXPECT_EQ(check.value("SELECT totaltime FROM experiments"), "r:99.5");
  EXPECT_EQ(check.value("SELECT count(*) FROM progress"), "i:9");
  EXPECT_EQ(check.value("SELECT count(*) FROM mbm_runs"), "i:6");
}

TEST(ResultsDatabase, NewParametersAndPropertiesAddColumns) {
  const fs::path file = tempDir() / "results.db";
  ResultsDatabase db(file);
  const ExperimentRecord first = awkwardExperiment("first");
  const int a = db.addExperiment(first);
  db.addRun(a, first.planners[0], first.planners[0].runs[0]);

  ExperimentRecord second = awkwardExperiment("second");
  second.parameters.push_back({"clutter-level", "REAL", "0.5"});
  second.planners[0].runs[0].properties.push_back({"ik attempts", "INTEGER", "12"});
  const int b = db.addExperiment(second);
  EXPECT_NE(a, b);
  db.addRun(b, second.planners[0], second.planners[0].runs[0]);

  Db check(file);
  const std::vector<std::string> experiments = check.columns("experiments");
  EXPECT_EQ(experiments.back(), "clutter_level");
  const std::vector<std::string> runs = check.columns("runs");
  EXPECT_EQ(runs.back(), "ik_attempts");
  EXPECT_EQ(check.value("SELECT clutter_level FROM experiments WHERE name = 'first'"), "null");
  EXPECT_EQ(check.value("SELECT clutter_level FROM experiments WHERE name = 'second'"), "r:0.5");
  EXPECT_EQ(check.value("SELECT ik_attempts FROM runs WHERE experimentid = " + std::to_string(b)),
            "i:12");
  EXPECT_EQ(check.value("SELECT ik_attempts FROM runs WHERE experimentid = " + std::to_string(a)),
            "null");
  // The same planner configuration is one plannerConfigs row across experiments.
  EXPECT_EQ(check.value("SELECT count(*) FROM plannerConfigs"), "i:1");
}

TEST(ResultsDatabase, AKillLeavesEveryFinishedRun) {
  const fs::path file = tempDir() / "results.db";
  const ExperimentRecord e = awkwardExperiment();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Two runs through ResultsDatabase, then a third row left uncommitted, then kill -9:
    // no destructor, no finishExperiment.
    try {
      ResultsDatabase db(file);
      const int id = db.addExperiment(e);
      db.addRun(id, e.planners[0], e.planners[0].runs[0]);
      db.addRun(id, e.planners[0], e.planners[0].runs[1]);
      sqlite3* raw = nullptr;
      sqlite3_open(file.c_str(), &raw);
      sqlite3_exec(raw,
                   "BEGIN IMMEDIATE; INSERT INTO runs (experimentid, plannerid) VALUES (1, 1);",
                   nullptr, nullptr, nullptr);
      ::kill(::getpid(), SIGKILL);
    } catch (...) {
    }
    ::_exit(1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child status " << status;

  ResultsDatabase db(file);
  EXPECT_EQ(db.runCount(), 2u);
  const int id = db.addExperiment(e);
  EXPECT_TRUE(db.hasRun(id, "geometric_RRTConnect", 1));
  EXPECT_FALSE(db.hasRun(id, "geometric_RRTConnect", 2));
  Db check(file);
  EXPECT_EQ(check.value("PRAGMA integrity_check"), "t:ok");
  EXPECT_EQ(check.value("SELECT runcount FROM experiments"), "i:3");
  EXPECT_EQ(check.value("PRAGMA journal_mode"), "t:delete");
}

TEST(ResultsDatabase, BadFilesNameTheFile) {
  const fs::path dir = tempDir();
  EXPECT_INPUT_ERROR(ResultsDatabase(dir / "absent" / "results.db"), "results.db",
                     "cannot open the results database");
  std::ofstream(dir / "notes.db") << "these are notes, not a database\n";
  EXPECT_INPUT_ERROR(ResultsDatabase(dir / "notes.db"), "notes.db", "not a database");
  {
    sqlite3* raw = nullptr;
    sqlite3_open((dir / "other.db").c_str(), &raw);
    sqlite3_exec(raw, "CREATE TABLE runs (name TEXT, score REAL)", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
  }
  EXPECT_INPUT_ERROR(ResultsDatabase(dir / "other.db"), "other.db", "runs",
                     "not an OMPL benchmark database",
                     "expected columns (id, experimentid, plannerid)");
}

TEST(RunsCsv, QuotesAsRfc4180) {
  ExperimentRecord e;
  e.name = "box, \"hard\"";
  PlannerRecord p;
  p.name = "RRTConnect";
  RunRecord r0;
  r0.run_index = 0;
  r0.properties = {{"time", "REAL", "0.5"}, {"note", "TEXT", "two\nlines"}};
  RunRecord r1;
  r1.run_index = 1;
  r1.properties = {
      {"solved", "BOOLEAN", "1"}, {"time", "REAL", "0.25"}, {"note", "TEXT", "a \"quote\""}};
  p.runs = {r0, r1};
  e.planners = {p};
  const fs::path file = tempDir() / "runs.csv";
  writeRunsCsv({e}, file);
  EXPECT_EQ(readTextFile(file),
            "experiment,planner,run,time,note,solved\r\n"
            "\"box, \"\"hard\"\"\",RRTConnect,0,0.5,\"two\nlines\",\r\n"
            "\"box, \"\"hard\"\"\",RRTConnect,1,0.25,\"a \"\"quote\"\"\",1\r\n");
  EXPECT_INPUT_ERROR(writeRunsCsv({e}, file / "sub.csv"), "sub.csv");
}

}  // namespace
}  // namespace mbm
