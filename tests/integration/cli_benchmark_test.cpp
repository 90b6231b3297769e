// End-to-end: `mbm benchmark` on the original's box_panda problems (the PlannerArena database,
// OMPL logs that ompl_benchmark_statistics reads, the CSV, --resume), a problem whose start
// collides (recorded with its status, no crash), and bad input (one error line, exit status 2).
#include "cli_runner.h"

#include <mbm/problem_check.h>
#include <mbm/request.h>
#include <mbm/scene.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::CliRun;
using test::mbmRun;
using test::quote;
using test::haveCommand;
using test::readFile;
using test::shellRun;

// One value (or one value per line) from a query, through the sqlite3 command-line tool.
std::string sql(const fs::path& db, const std::string& query) {
  const CliRun r = shellRun("sqlite3 -batch -noheader " + quote(db) + " \"" + query + "\"");
  EXPECT_EQ(r.status, 0) << query << ": " << r.err;
  std::string out = r.out;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}
int sqlInt(const fs::path& db, const std::string& query) { return std::atoi(sql(db, query).c_str()); }

std::size_t lineCount(const fs::path& file) {
  std::ifstream in(file);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

fs::path realPanda() { return test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml"; }

// A fresh, empty folder for one test, removed when the test ends.
class CliBenchmark : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tmp_ = fs::temp_directory_path() / ("mbm_cli_benchmark_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(tmp_);
  }

  // The built-in Panda's box scene as a one-problem dataset folder (no ../shared needed).
  fs::path builtinDataset() {
    const fs::path dir = tmp_ / "box_builtin";
    fs::create_directories(dir);
    fs::copy_file(test::sourceDir() / "assets/scenes/box.yaml", dir / "scene0001.yaml");
    fs::copy_file(test::sourceDir() / "assets/scenes/box_request.yaml", dir / "request0001.yaml");
    return dir;
  }

  static void expectError(const CliRun& r, std::initializer_list<const char*> parts) { test::expectCliError(r, parts); }

  fs::path tmp_;
};

TEST_F(CliBenchmark, BoxPandaDatabaseLogsCsvAndResume) {
  MBM_REQUIRE_SHARED();
  if (!haveCommand("sqlite3")) GTEST_SKIP() << "the sqlite3 tool is absent (scripts/install-deps.sh installs it)";
  const fs::path out = tmp_ / "out";
  const std::string common = "benchmark " + quote(test::sharedDir() / "problems/box_panda") + " --robot " +
                             quote(realPanda()) + " --planners RRTConnect,BiEST,BKPIECE --timeout 5 --out " +
                             quote(out) + " -j 2";
  const CliRun r = mbmRun(common + " --runs 2");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("results.db"));

  const fs::path db = out / "results.db";
  ASSERT_TRUE(fs::exists(db));
  EXPECT_EQ(sqlInt(db, "SELECT COUNT(*) FROM experiments"), 5);
  // One configuration per planner name; as in ompl_benchmark_statistics, a row per distinct
  // settings, and the settings hold the projection cell sizes OMPL estimates per problem.
  EXPECT_EQ(sqlInt(db, "SELECT COUNT(DISTINCT name) FROM plannerConfigs"), 3);
  const int planner_rows = sqlInt(db, "SELECT COUNT(*) FROM plannerConfigs");
  EXPECT_GE(planner_rows, 3);
  EXPECT_LE(planner_rows, 15);
  EXPECT_EQ(sqlInt(db, "SELECT COUNT(*) FROM runs"), 30);
  std::istringstream columns(sql(db, "SELECT name FROM pragma_table_info('runs')"));
  std::vector<std::string> names;
  for (std::string c; std::getline(columns, c);) names.push_back(c);
  for (const char* c : {"time", "solved", "approximate_solution", "correct_solution", "solution_length",
                        "solution_clearance", "solution_smoothness", "solution_segments",
                        "simplified_solution_length", "simplification_time", "graph_states", "graph_motions",
                        "valid_segment_fraction", "memory", "status", "collision_checks", "setup_time"})
    EXPECT_THAT(names, ::testing::Contains(std::string(c)));
  // The context's set-up is timed on its own, before the run's clock starts.
  EXPECT_EQ(sqlInt(db, "SELECT COUNT(*) FROM runs WHERE setup_time > 0 AND time > 0"), 30);
  // RRTConnect solves every box_panda problem well within 5 s.
  EXPECT_EQ(sqlInt(db, "SELECT COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                       "WHERE plannerConfigs.name LIKE '%RRTConnect%' AND runs.solved = 1"),
            10);

  std::vector<fs::path> logs;
  for (const auto& e : fs::directory_iterator(out / "logs"))
    if (e.path().extension() == ".log") logs.push_back(e.path());
  EXPECT_EQ(logs.size(), 5u);
  EXPECT_EQ(lineCount(out / "summary.csv"), 31u);

  if (haveCommand("ompl_benchmark_statistics")) {
    const fs::path db2 = tmp_ / "from_logs.db";
    std::string cmd = "ompl_benchmark_statistics";
    for (const auto& l : logs) cmd += " " + quote(l);
    const CliRun s = shellRun(cmd + " -d " + quote(db2) + " >/dev/null");
    ASSERT_EQ(s.status, 0) << s.err;
    EXPECT_EQ(sqlInt(db2, "SELECT COUNT(*) FROM runs"), 30);
    EXPECT_EQ(sqlInt(db2, "SELECT COUNT(*) FROM experiments"), 5);
    EXPECT_EQ(sqlInt(db2, "SELECT COUNT(DISTINCT name) FROM plannerConfigs"), 3);
    EXPECT_EQ(sqlInt(db2, "SELECT COUNT(*) FROM plannerConfigs"), planner_rows);
  } else {
    std::printf("ompl_benchmark_statistics is absent: not reading the logs back (package ompl-demos)\n");
  }

  // An existing database without --resume: an error naming it, the database untouched.
  expectError(mbmRun(common + " --runs 2"), {"results.db", "--resume"});
  EXPECT_EQ(sqlInt(db, "SELECT COUNT(*) FROM runs"), 30);

  // --resume with one more run per problem and planner: 15 new runs, nothing recorded twice.
  const CliRun resumed = mbmRun(common + " --runs 3 --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err << resumed.out;
  EXPECT_EQ(sqlInt(db, "SELECT COUNT(*) FROM runs"), 45);
  EXPECT_EQ(lineCount(out / "summary.csv"), 46u);
}

TEST_F(CliBenchmark, CollidingStartIsRecordedAsInvalidStart) {
  MBM_REQUIRE_SHARED();
  if (!haveCommand("sqlite3")) GTEST_SKIP() << "the sqlite3 tool is absent (scripts/install-deps.sh installs it)";
  const fs::path src = test::sharedDir() / "problems/box_panda";
  const fs::path dir = tmp_ / "colliding_start";
  fs::create_directories(dir);
  fs::copy_file(src / "scene0001.yaml", dir / "scene0001.yaml");
  // The arm folded onto itself: panda_joint2 0.6, panda_joint4 -3.0, panda_joint6 0.2.
  std::string request = readFile(src / "request0001.yaml");
  const std::string start = "position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]";
  const auto at = request.find(start);
  ASSERT_NE(at, std::string::npos) << "request0001.yaml changed: update this test";
  request.replace(at, start.size(), "position: [0, 0.6, 0, -3.0, 0, 0.2, 0.785, 0.065, 0.065]");
  std::ofstream(dir / "request0001.yaml") << request;

  // The start really collides (checked independently of the benchmark runner).
  const ResourceResolver resolver = test::sharedResolver();
  const auto model = loadRobot(realPanda().string(), resolver, false);
  ASSERT_FALSE(checkProblem(model, loadPlanningScene(dir / "scene0001.yaml", resolver),
                            loadMotionPlanRequest(dir / "request0001.yaml", resolver))
                   .start.valid);

  const fs::path out = tmp_ / "out";
  const CliRun r = mbmRun("benchmark " + quote(dir) + " --robot " + quote(realPanda()) +
                          " --planners RRTConnect --runs 1 --timeout 2 --out " + quote(out));
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const fs::path db = out / "results.db";
  EXPECT_EQ(sqlInt(db, "SELECT COUNT(*) FROM runs"), 1);
  EXPECT_EQ(sql(db, "SELECT status, solved FROM runs"), "1|0");  // OMPL's INVALID_START
  EXPECT_EQ(sqlInt(db, "SELECT COUNT(*) FROM enums WHERE name = 'status' AND value = 1 AND "
                       "description = 'Invalid start'"),
            1);
}

TEST_F(CliBenchmark, ParameterSweepsRunOneConfigPerPoint) {
  const fs::path out = tmp_ / "out";
  const std::string dataset = quote(builtinDataset());
  const CliRun r = mbmRun("benchmark " + dataset +
                          " --robot panda --planners 'RRTConnect:range=0.5..1.0:0.5,intermediate_states=0..1:1,BiEST' "
                          "--runs 1 --timeout 5 --out " +
                          quote(out));
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  // The closing table: per config its runs, solved runs and times.
  EXPECT_THAT(r.out, HasSubstr("median time"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("RRTConnect\\[intermediate_states=1,range=1\\] +1 +1 +[0-9.]+ ms"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("BiEST +1 +[01] "));
  const fs::path db = out / "results.db";
  EXPECT_EQ(sql(db, "SELECT DISTINCT name FROM plannerConfigs ORDER BY name"),
            "BiEST\n"
            "RRTConnect[intermediate_states=0,range=0.5]\n"
            "RRTConnect[intermediate_states=0,range=1]\n"
            "RRTConnect[intermediate_states=1,range=0.5]\n"
            "RRTConnect[intermediate_states=1,range=1]");
  expectError(mbmRun("benchmark " + dataset + " --robot panda --planners 'RRTConnect:range=1..0.5:0.1' "
                     "--runs 1 --out " + quote(tmp_ / "bad")),
              {"RRTConnect:range=1..0.5:0.1", "range", "LO..HI:STEP"});
}

TEST_F(CliBenchmark, BuiltinPandaInTheBuiltinScene) {
  const fs::path out = tmp_ / "out";
  const CliRun r = mbmRun("benchmark " + quote(builtinDataset()) +
                          " --robot panda --planners RRTConnect --runs 1 --timeout 5 --out " + quote(out));
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_TRUE(fs::exists(out / "results.db"));
  EXPECT_EQ(lineCount(out / "summary.csv"), 2u);
}

TEST_F(CliBenchmark, BadInput) {
  const std::string dataset = quote(builtinDataset());
  int out_index = 0;  // a fresh --out folder per case
  auto opts = [&] { return " --robot panda --runs 1 --timeout 1 --out " + quote(tmp_ / std::to_string(++out_index)); };

  expectError(mbmRun("benchmark " + dataset + opts() + " --planners RRTConnect,NoSuchPlanner"),
              {"NoSuchPlanner", "RRTConnect", "BKPIECE1", "PRM"});
  expectError(mbmRun("benchmark " + dataset + opts() + " --planners RRTConnect:rnage=1"), {"rnage", "range"});
  // A bad configuration is found before any output exists, so the corrected command just runs.
  EXPECT_FALSE(fs::exists(tmp_ / std::to_string(out_index) / "results.db"));

  const fs::path empty = tmp_ / "empty_dataset";
  fs::create_directories(empty);
  expectError(mbmRun("benchmark " + quote(empty) + opts() + " --planners RRTConnect"), {"empty_dataset"});
  expectError(mbmRun("benchmark " + quote(tmp_ / "no_such_folder") + opts() + " --planners RRTConnect"),
              {"no_such_folder"});
}

}  // namespace
}  // namespace mbm
