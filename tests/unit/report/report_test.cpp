// mbm report: reading results databases (mbm's and OMPL's), sweeps, and the report's numbers
// against SQL over the same database.
#include "fixture.h"

#include <mbm/report.h>
#include <mbm/rng.h>
#include <mbm/statistics.h>

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mbm_report_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void exec(sqlite3* db, const std::string& sql) {
  char* err = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "") << "\n" << sql;
}

/// A database in OMPL's schema (the columns a report reads, plus a dataset column as mbm writes),
/// `problems` problems in each of `datasets`, every planner run `runs` times with seeded times.
struct Fixture {
  fs::path file;
  std::vector<std::string> planners;
};

Fixture makeDb(const fs::path& dir, int datasets, int problems, const std::vector<std::string>& planners, int runs,
               std::uint64_t seed) {
  Fixture f{dir / "results.db", planners};
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(f.file.c_str(), &db), SQLITE_OK);
  exec(db,
       "CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL, "
       "timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024), "
       "cpuinfo TEXT, date DATETIME, seed VARCHAR(24), setup TEXT, dataset TEXT);"
       "CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);"
       "CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER, "
       "collision_checks INTEGER, planning_attempts INTEGER, simplified_solution_length REAL, solution_length REAL, "
       "solved BOOLEAN, status ENUM, time REAL);"
       "CREATE TABLE progress (runid INTEGER, time REAL, PRIMARY KEY (runid, time));");
  Rng rng(seed);
  int config = 0;
  exec(db, "BEGIN");
  for (int d = 0; d < datasets; ++d)
    for (int p = 0; p < problems; ++p) {
      const std::string name = "set" + std::to_string(d) + "/" + std::to_string(p + 1);
      exec(db, "INSERT INTO experiments (name, timelimit, version, hostname, date, dataset) VALUES ('" + name +
                   "', 1.0, 'test', 'host', '2026-12-24 10:00:00', 'set" + std::to_string(d) + "')");
      const sqlite3_int64 e = sqlite3_last_insert_rowid(db);
      for (std::size_t k = 0; k < planners.size(); ++k) {
        // A config row per experiment, as mbm and OMPL write them (settings differ).
        exec(db, "INSERT INTO plannerConfigs (name, settings) VALUES ('" + planners[k] + "', 'x=" +
                     std::to_string(config++) + "')");
        const sqlite3_int64 c = sqlite3_last_insert_rowid(db);
        for (int r = 0; r < runs; ++r) {
          const double scale = 0.002 * static_cast<double>(k + 1) * (1.0 + d);
          double t = scale * std::exp(rng.gaussian());
          const bool solved = t < 1.0 && rng.uniform01() > 0.1 * static_cast<double>(k);
          if (!solved) t = 1.0 + 0.001 * rng.uniform01();
          std::ostringstream sql;
          sql.precision(17);
          sql << "INSERT INTO runs (experimentid, plannerid, collision_checks, planning_attempts, "
                 "simplified_solution_length, solution_length, solved, status, time) VALUES ("
              << e << ", " << c << ", " << 100 + static_cast<int>(rng.below(5000)) << ", 1, "
              << (solved ? std::to_string(2.0 + rng.uniform01()) : "NULL") << ", "
              << (solved ? std::to_string(3.0 + rng.uniform01()) : "NULL") << ", " << (solved ? 1 : 0) << ", "
              << (solved ? 6 : 5) << ", " << t << ")";
          exec(db, sql.str());
        }
      }
    }
  exec(db, "COMMIT");
  sqlite3_close(db);
  return f;
}

/// Rows of a SELECT as text.
std::vector<std::vector<std::string>> query(const fs::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::vector<std::vector<std::string>> rows;
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  while (sqlite3_step(st) == SQLITE_ROW) {
    std::vector<std::string> row;
    for (int i = 0; i < sqlite3_column_count(st); ++i) {
      const unsigned char* t = sqlite3_column_text(st, i);
      row.push_back(t ? reinterpret_cast<const char*>(t) : "");
    }
    rows.push_back(row);
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
  return rows;
}

std::string readText(const fs::path& f) {
  std::ifstream in(f);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// summary.csv as rows of fields (no quoted commas in these names).
std::vector<std::vector<std::string>> readCsv(const fs::path& f) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readText(f));
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> row;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

TEST(ReportRead, TheSharedOmplReferenceDatabase) {
  MBM_REQUIRE_SHARED();
  const fs::path file = test::sharedDir() / "reference" / "reference.db";
  const ResultsSet set = readResults(file);
  EXPECT_EQ(set.label, "reference");
  ASSERT_EQ(set.planners.size(), 2u);
  EXPECT_EQ(set.planners[0], "geometric_RRTConnect");
  EXPECT_EQ(set.planners[1], "geometric_RRTstar");
  EXPECT_EQ(std::to_string(set.runs.size()), query(file, "SELECT COUNT(*) FROM runs")[0][0]);
  ASSERT_EQ(set.experiments.size(), 1u);
  EXPECT_EQ(set.experiments[0].dataset, set.experiments[0].name);  // OMPL's schema has no dataset column
  EXPECT_DOUBLE_EQ(set.experiments[0].time_limit, 0.2);
  std::size_t samples = 0;
  for (const auto& [run, curve] : set.progress) samples += curve.size();
  EXPECT_EQ(std::to_string(samples), query(file, "SELECT COUNT(*) FROM progress WHERE best_cost IS NOT NULL")[0][0]);
  EXPECT_GT(samples, 0u);
}

TEST(ReportRead, RejectsWhatIsNotAResultsDatabase) {
  const fs::path dir = scratchDir("bad");
  EXPECT_INPUT_ERROR(readResults(dir / "missing.db"), "missing.db", "no such file");
  {
    std::ofstream(dir / "text.db") << "this is not a database, it is text long enough to have a header......\n";
  }
  EXPECT_INPUT_ERROR(readResults(dir / "text.db"), "text.db", "results database");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "other.db").c_str(), &db), SQLITE_OK);
  exec(db, "CREATE TABLE foo (x INTEGER)");
  sqlite3_close(db);
  EXPECT_INPUT_ERROR(readResults(dir / "other.db"), "other.db", "experiments", "OMPL's benchmark schema");
  const Fixture f = makeDb(dir, 1, 1, {"A"}, 0, 1);
  EXPECT_INPUT_ERROR(readResults(f.file), "results.db", "runs", "has none");
}

TEST(ReportSweeps, GroupsConfigsThatVaryOneParameter) {
  const std::vector<std::string> names{"RRTConnect[range=0.7]", "BiEST", "RRTConnect[range=0.1]",
                                       "RRTConnect[range=0.4]", "PRM[max_nearest_neighbors=5]",
                                       "KPIECE1[range=1,border_fraction=0.5]", "RRT[range=abc]"};
  const std::vector<SweepSeries> sweeps = findSweeps(names);
  ASSERT_EQ(sweeps.size(), 1u);  // PRM has one point; the grid point and "abc" are no sweep
  EXPECT_EQ(sweeps[0].base, "RRTConnect");
  EXPECT_EQ(sweeps[0].parameter, "range");
  ASSERT_EQ(sweeps[0].points.size(), 3u);
  EXPECT_EQ(sweeps[0].points[0], (std::pair<int, double>{2, 0.1}));
  EXPECT_EQ(sweeps[0].points[1], (std::pair<int, double>{3, 0.4}));
  EXPECT_EQ(sweeps[0].points[2], (std::pair<int, double>{0, 0.7}));
}

class ReportWrite : public ::testing::Test {
 protected:
  static bool haveGnuplot() { return std::system("gnuplot --version >/dev/null 2>&1") == 0; }
};

TEST_F(ReportWrite, NumbersEqualSqlOverTheDatabase) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is absent (scripts/install-deps.sh installs gnuplot-nox)";
  const fs::path dir = scratchDir("numbers");
  const Fixture f = makeDb(dir, 2, 3, {"RRTConnect[range=0.5]", "RRTConnect[range=1]", "BiEST"}, 9, 7);
  ReportOptions o;
  o.out = dir / "report";
  const ReportOutput out = writeReport({readResults(f.file)}, o);
  EXPECT_EQ(out.runs, 2u * 3u * 3u * 9u);
  const std::string html = readText(out.index);
  const auto csv = readCsv(o.out / "summary.csv");
  ASSERT_EQ(csv.size(), 1u + 2u * 3u);
  const std::vector<std::string>& head = csv[0];
  auto column = [&](const char* name) {
    const auto it = std::find(head.begin(), head.end(), name);
    EXPECT_NE(it, head.end()) << name;
    return static_cast<std::size_t>(it - head.begin());
  };
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const auto& row = csv[i];
    const std::string where = "FROM runs JOIN experiments ON experiments.id = runs.experimentid JOIN plannerConfigs "
                              "ON plannerConfigs.id = runs.plannerid WHERE experiments.dataset = '" +
                              row[column("dataset")] + "' AND plannerConfigs.name = '" + row[column("planner")] + "'";
    const auto counts = query(f.file, "SELECT COUNT(*), SUM(solved) " + where);
    EXPECT_EQ(row[column("runs")], counts[0][0]);
    EXPECT_EQ(row[column("solved")], counts[0][1]);
    // The median of every run's time, and the mean, from SQL.
    const auto times = query(f.file, "SELECT time " + where + " ORDER BY time");
    const std::size_t n = times.size();
    const double med = n % 2 ? std::stod(times[n / 2][0])
                             : 0.5 * (std::stod(times[n / 2 - 1][0]) + std::stod(times[n / 2][0]));
    EXPECT_NEAR(std::stod(row[column("median_time")]), med, 1e-12 * med);
    const double avg = std::stod(query(f.file, "SELECT AVG(time) " + where)[0][0]);
    EXPECT_NEAR(std::stod(row[column("mean_time")]), avg, 1e-9 * avg);
    EXPECT_LE(std::stod(row[column("median_time_lo")]), med);
    EXPECT_GE(std::stod(row[column("median_time_hi")]), med);
    EXPECT_NEAR(std::stod(row[column("success")]), std::stod(counts[0][1]) / std::stod(counts[0][0]), 1e-12);
    // The page shows the same counts in the dataset's table.
    EXPECT_NE(html.find("<td>" + row[column("planner")] + "</td><td>" + counts[0][0] + "</td><td>" + counts[0][1] +
                        "</td>"),
              std::string::npos)
        << row[column("planner")];
  }
  // Every plot is drawn (PNG, SVG, its script and data) and embedded.
  std::size_t embedded = 0;
  for (std::size_t at = 0; (at = html.find("data:image/svg+xml;base64,", at)) != std::string::npos; ++at) ++embedded;
  EXPECT_EQ(embedded, out.plots);
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(o.out / "plots")) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, out.plots);
  // Per dataset: success, time, length, simplified, checks, attempts; the overview's two; the sweep's two.
  EXPECT_EQ(out.plots, 2u * 6u + 2u + 2u);
  EXPECT_NE(html.find("Parameter sweeps"), std::string::npos);
  EXPECT_NE(html.find("Best: "), std::string::npos);
  // No temporary file is left.
  for (const auto& e : fs::directory_iterator(o.out)) EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);
}

TEST_F(ReportWrite, SameSeedSameBytes) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is absent";
  const fs::path dir = scratchDir("seed");
  const Fixture f = makeDb(dir, 1, 2, {"A", "B"}, 7, 3);
  ReportOptions o;
  o.out = dir / "r1";
  writeReport({readResults(f.file)}, o);
  o.out = dir / "r2";
  o.jobs = 1;
  writeReport({readResults(f.file)}, o);
  EXPECT_EQ(readText(dir / "r1" / "summary.csv"), readText(dir / "r2" / "summary.csv"));
  o.out = dir / "r3";
  o.seed = 2;
  writeReport({readResults(f.file)}, o);
  EXPECT_NE(readText(dir / "r1" / "summary.csv"), readText(dir / "r3" / "summary.csv"));
}

TEST_F(ReportWrite, ComparesTwoDatabases) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is absent";
  const fs::path dir = scratchDir("compare");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  // The same planners; in b, B takes twice as long (other seeds: other samples).
  const Fixture a = makeDb(dir / "a", 1, 2, {"A", "B"}, 30, 1);
  const Fixture b = makeDb(dir / "b", 1, 2, {"A", "B", "B"}, 30, 2);  // B's configs: two rows, one planner
  ResultsSet before = readResults(a.file, "before"), after = readResults(b.file, "after");
  for (ReportRun& r : after.runs)
    if (after.planners[static_cast<std::size_t>(r.planner)] == "B" && r.solved) r.time *= 6.0;
  ReportOptions o;
  o.out = dir / "report";
  const ReportOutput out = writeReport({before, after}, o);
  const std::string html = readText(out.index);
  EXPECT_NE(html.find("Comparison against before"), std::string::npos);
  EXPECT_NE(html.find("before: A"), std::string::npos);
  EXPECT_NE(html.find("after: B"), std::string::npos);
  const auto list = html.find("Significantly slower or less reliable");
  ASSERT_NE(list, std::string::npos);
  EXPECT_NE(html.find("set0, B (after): slower", list), std::string::npos);
  EXPECT_EQ(html.find("set0, A (after): slower", list), std::string::npos);
}

TEST_F(ReportWrite, FlipNamesTheProblemsToLeaveOut) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is absent";
  const fs::path dir = scratchDir("flip");
  const Fixture f = makeDb(dir, 1, 4, {"A", "B"}, 5, 11);
  ResultsSet set = readResults(f.file);
  // A is a little faster on problems 1-3, B much faster on problem 4: pooled, A leads; leaving
  // out... computed by flipRemoval on the same times.
  std::vector<std::vector<double>> ta(4), tb(4);
  for (ReportRun& r : set.runs) {
    const int p = r.experiment;
    const bool is_a = set.planners[static_cast<std::size_t>(r.planner)] == "A";
    r.time = p < 3 ? (is_a ? 1.0 : 1.1) + 0.01 * r.id : (is_a ? 3.0 : 0.5) + 0.01 * r.id;
    (is_a ? ta : tb)[static_cast<std::size_t>(p)].push_back(r.time);
  }
  const FlipResult expect = flipRemoval(ta, tb);
  ASSERT_TRUE(expect.found);
  ReportOptions o;
  o.out = dir / "report";
  o.flips = {{"A", "B"}};
  const ReportOutput out = writeReport({set}, o);
  ASSERT_EQ(out.flips.size(), 1u);
  std::string names;
  for (int k : expect.removed) names += (names.empty() ? "" : ", ") + set.experiments[static_cast<std::size_t>(k)].name;
  EXPECT_NE(out.flips[0].find(names + "."), std::string::npos) << out.flips[0];
  EXPECT_NE(out.flips[0].find("Leaving out " + std::to_string(expect.removed.size())), std::string::npos);
  o.flips = {{"A", "C"}};
  EXPECT_INPUT_ERROR(writeReport({set}, o), "--flip", "C");
}

TEST_F(ReportWrite, MissingGnuplotIsOneClearError) {
  const fs::path dir = scratchDir("nognuplot");
  const Fixture f = makeDb(dir, 1, 1, {"A"}, 3, 1);
  ReportOptions o;
  o.out = dir / "report";
  o.gnuplot = "/nonexistent/gnuplot";
  EXPECT_INPUT_ERROR(writeReport({readResults(f.file)}, o), "/nonexistent/gnuplot", "gnuplot-nox");
  EXPECT_FALSE(fs::exists(o.out / "index.html"));
}

}  // namespace
}  // namespace mbm
