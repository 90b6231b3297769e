// End-to-end: `mbm generate` on the original's problem configs, then `mbm check --dataset` and
// `mbm benchmark DIR` (robot, planner config and output folder from the dataset's manifest);
// every original Panda config makes at least 10 problems; bad input is one error line.
#include "cli_runner.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using test::CliRun;
using test::mbmRun;
using test::quote;

fs::path problems() { return test::sharedDir() / "packages/motion_bench_maker/configs/problems"; }
fs::path realPanda() { return test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml"; }

class CliGenerate : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fs::temp_directory_path() / ("mbm_cli_generate_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  void TearDown() override { fs::remove_all(tmp_); }
  fs::path tmp_;
};

nlohmann::json parse(const CliRun& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.out << "\n" << r.err;
    return {};
  }
}

// The "done when": 20 problems of box_panda with seed 1, all valid, all solved.
TEST_F(CliGenerate, BoxPandaThenCheckThenBenchmark) {
  MBM_REQUIRE_SHARED();
  const fs::path g = tmp_ / "g";
  CliRun r = mbmRun("generate " + quote(problems() / "box_panda.yaml") + " --out " + quote(g) + " --samples 20 --seed 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("20 problems made"));
  for (int i = 1; i <= 20; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.yaml", i);
    EXPECT_TRUE(fs::exists(g / ("scene" + std::string(name)))) << name;
    EXPECT_TRUE(fs::exists(g / ("request" + std::string(name)))) << name;
    EXPECT_TRUE(fs::exists(g / ("path" + std::string(name)))) << name;
  }
  ASSERT_TRUE(fs::exists(g / "config.yaml"));

  r = mbmRun("check --robot " + quote(realPanda()) + " --dataset " + quote(g) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parse(r);
  EXPECT_EQ(j["problems"], 20);
  EXPECT_EQ(j["start_valid"], 20);
  EXPECT_EQ(j["goal_valid"], 20);
  EXPECT_TRUE(j["invalid"].empty());

  // No --robot, no --config, no --out: the manifest says which robot and planner configs.
  r = mbmRun("benchmark " + quote(g) + " --planners RRTConnect --runs 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("20 runs done (20 solved)"));
  EXPECT_TRUE(fs::exists(g / "benchmark-1/results.db"));
  // The dataset's verification planner is the default; a second run goes to benchmark-2.
  r = mbmRun("benchmark " + quote(g) + " --runs 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("x 1 planners"));
  EXPECT_TRUE(fs::exists(g / "benchmark-2/summary.csv"));
  std::ifstream csv(g / "benchmark-2/summary.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("RRTConnectkConfigDefault"));
}

TEST_F(CliGenerate, SameSeedSameBytesWhateverTheJobs) {
  MBM_REQUIRE_SHARED();
  const std::string config = quote(problems() / "table_pick_panda.yaml");
  ASSERT_EQ(mbmRun("generate " + config + " --out " + quote(tmp_ / "a") + " --samples 6 -j 1").status, 0);
  const CliRun r = mbmRun("generate " + config + " --out " + quote(tmp_ / "b") + " --samples 6 -j 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const CliRun diff = test::shellRun("diff -r " + quote(tmp_ / "a") + " " + quote(tmp_ / "b"));
  EXPECT_EQ(diff.status, 0) << diff.out;
}

class CliGeneratePanda : public CliGenerate, public ::testing::WithParamInterface<std::string> {};

TEST_P(CliGeneratePanda, MakesTenValidProblems) {
  MBM_REQUIRE_SHARED();
  const fs::path out = tmp_ / GetParam();
  CliRun r = mbmRun("generate " + quote(problems() / (GetParam() + ".yaml")) + " --out " + quote(out) +
                    " --samples 10 -j 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parse(r);
  EXPECT_EQ(j["problems"], 10);
  EXPECT_TRUE(j["failed"].empty());
  r = mbmRun("check --robot " + quote(realPanda()) + " --dataset " + quote(out) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json c = parse(r);
  EXPECT_EQ(c["start_valid"], 10);
  EXPECT_EQ(c["goal_valid"], 10);
}

INSTANTIATE_TEST_SUITE_P(Original, CliGeneratePanda,
                         ::testing::Values("bookshelf_small_panda", "bookshelf_tall_panda", "bookshelf_thin_panda",
                                           "box_panda", "cage_panda", "kitchen_panda", "table_bars_panda",
                                           "table_pick_panda", "table_under_pick_panda"));

TEST_F(CliGenerate, BadInput) {
  MBM_REQUIRE_SHARED();
  const std::string box = quote(problems() / "box_panda.yaml");
  test::expectCliError(mbmRun("generate " + quote(tmp_ / "nope.yaml") + " --out " + quote(tmp_ / "o")),
                       {"nope.yaml"});
  test::expectCliError(mbmRun("generate " + box + " --out " + quote(tmp_ / "o") + " --samples -3"), {"--samples"});
  test::expectCliError(mbmRun("generate " + box + " --out " + quote(tmp_ / "o") + " --planner NoSuchPlanner"),
                       {"NoSuchPlanner"});
  // The original's UR5 description names a .xacro: the error says what to do.
  test::expectCliError(mbmRun("generate " + quote(problems() / "box_ur5.yaml") + " --out " + quote(tmp_ / "u")),
                       {"xacro", "--robot"});
  // A folder generated with another seed is not overwritten.
  ASSERT_EQ(mbmRun("generate " + box + " --out " + quote(tmp_ / "s") + " --samples 1 --seed 1 --no-verify").status, 0);
  test::expectCliError(mbmRun("generate " + box + " --out " + quote(tmp_ / "s") + " --samples 1 --seed 2 --no-verify"),
                       {"config.yaml", "other settings"});
  // A dataset without a manifest needs --robot.
  fs::create_directories(tmp_ / "plain");
  fs::copy(test::sharedDir() / "problems/box_panda/scene0001.yaml", tmp_ / "plain/scene0001.yaml");
  fs::copy(test::sharedDir() / "problems/box_panda/request0001.yaml", tmp_ / "plain/request0001.yaml");
  test::expectCliError(mbmRun("benchmark " + quote(tmp_ / "plain") + " --runs 1"), {"--robot", "config.yaml"});
}

int countFiles(const fs::path& dir, const std::string& stem) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind(stem, 0) == 0;
  return n;
}

TEST_F(CliGenerate, InterruptedRunKeepsFinishedProblemsAndContinues) {
  MBM_REQUIRE_SHARED();
  const fs::path out = tmp_ / "i";
  const std::string cmd = "generate " + quote(problems() / "box_panda.yaml") + " --out " + quote(out) + " -j 2";
  // Ctrl-C after a second: exit 130, every problem begun is finished, none is half-written.
  const CliRun r = test::shellRun("(MBM_PACKAGE_PATH=" + quote(test::sharedDir() / "packages") + " " +
                                  quote(test::cliPath()) + " " + cmd + " --samples 400 & pid=$!; sleep 1.5; "
                                  "kill -INT $pid; wait $pid; echo status=$?)");
  EXPECT_THAT(r.out, HasSubstr("status=130")) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("interrupted"));
  const int done = countFiles(out, "request");
  EXPECT_GT(done, 0);
  EXPECT_LT(done, 400);
  EXPECT_EQ(countFiles(out, "scene"), done);
  EXPECT_EQ(countFiles(out, "path"), done);
  for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().extension(), ".yaml") << e.path();  // no temporaries
  // The same command with a few more samples keeps them and adds the rest.
  const CliRun again = mbmRun(cmd + " --samples " + std::to_string(done + 3) + " --json");
  ASSERT_EQ(again.status, 0) << again.err;
  const nlohmann::json j = parse(again);
  EXPECT_EQ(j["skipped"], done);
  EXPECT_EQ(j["problems"], 3);
  EXPECT_EQ(countFiles(out, "request"), done + 3);
}

// A problem that cannot be made (its goal 5 m out of reach) tries for a long while; Ctrl-C
// (or SIGTERM) must end the run between two attempts, not after them all.
TEST_F(CliGenerate, InterruptStopsAProblemThatCannotBeMade) {
  const fs::path dir = tmp_ / "far";
  fs::create_directories(dir);
  std::ofstream(dir / "queries.yaml") << "goal_queries:\n"
                                          "  - objects: [\"can\"]\n"
                                          "    offset:\n"
                                          "      position: [0, 0, 5]\n"
                                          "      orientation: [0, 0, 0, 1]\n"
                                          "      position_tol: [0.01, 0.01, 0.01]\n"
                                          "      orientation_tol: [0.01, 0.01, 0.01]\n";
  std::ofstream(dir / "far.yaml") << "robot_description: package://mbm/assets/robots/panda/panda.yaml\n"
                                     "ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml\n"
                                     "scene: package://mbm/assets/scenes/box.yaml\n"
                                     "queries: queries.yaml\n"
                                     "variation: package://mbm/configs/scenes/box/variation.yaml\n"
                                     "sensors: package://mbm/configs/scenes/box/sensors.yaml\n"
                                     "planning_group: panda_arm\n"
                                     "samples: 2\n"
                                     "base_offset: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}\n"
                                     "ee_offset: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}\n";
  const CliRun r = test::shellRun("(" + quote(test::cliPath()) + " generate " + quote(dir / "far.yaml") + " --out " +
                                  quote(dir / "out") + " --samples 2 -j 1 & pid=$!; sleep 1; kill -TERM $pid; "
                                  "start=$(date +%s); wait $pid; status=$?; echo status=$status waited=$(( $(date +%s) - start )))");
  EXPECT_THAT(r.out, HasSubstr("status=130")) << r.out << r.err;
  const auto at = r.out.find("waited=");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_LE(std::stod(r.out.substr(at + 7)), 3 * test::kSlowdown) << r.out;  // it stopped, it did not finish
  EXPECT_FALSE(fs::exists(dir / "out" / "request0001.yaml"));
}

TEST_F(CliGenerate, UrFiveWithAFlattenedDescription) {
  MBM_REQUIRE_SHARED();
  const CliRun r = mbmRun("generate " + quote(problems() / "box_ur5.yaml") + " --robot " +
                          quote(test::sharedDir() / "robots/ur5.yaml") + " --out " + quote(tmp_ / "u") +
                          // The real UR5's concave meshes make continuous-time certification take
                          // tens of seconds per path (RELIABILITY.md); this test is about its
                          // flattened description.
                          " --samples 3 --json --no-certify");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(parse(r)["problems"], 3);
  const CliRun c = mbmRun("check --robot " + quote(test::sharedDir() / "robots/ur5.yaml") + " --dataset " +
                          quote(tmp_ / "u") + " --json");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(parse(c)["goal_valid"], 3);
}

}  // namespace
}  // namespace mbm

namespace mbm {
namespace {

class CliSuite : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = std::filesystem::temp_directory_path() /
           ("mbm_cli_suite_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(tmp_);
  }
  void TearDown() override { std::filesystem::remove_all(tmp_); }
  std::filesystem::path tmp_;
};

// No MBM_PACKAGE_PATH anywhere here: built-ins only.
test::CliRun mbmBuiltin(const std::string& args) {
  return test::shellRun("env -u MBM_PACKAGE_PATH " + test::quote(test::cliPath()) + " " + args);
}

TEST_F(CliSuite, ListGenerateSkip) {
  const std::string out = " --out " + test::quote(tmp_);
  test::CliRun r = mbmBuiltin("suite list" + out);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* d : {"box_panda", "kitchen_panda", "cage_baxter", "bookshelf_small_ur5", "kitchen_shadowhand"})
    EXPECT_THAT(r.out, ::testing::HasSubstr(d));
  EXPECT_THAT(r.out, ::testing::HasSubstr("missing"));
  r = mbmBuiltin("suite generate --robots panda,baxter --scenes table_pick --samples 2 -j 2" + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("[2/2] table_pick_panda: generating 2 problems"));
  EXPECT_EQ(test::shellRun("ls " + test::quote(tmp_ / "table_pick_baxter") + " | grep -c request").out, "2\n");
  r = mbmBuiltin("suite list --scenes table_pick --samples 2" + out);
  EXPECT_THAT(r.out, ::testing::ContainsRegex("table_pick_panda +panda +table_pick +7  complete"));
  r = mbmBuiltin("suite generate --robots panda --scenes table_pick --samples 2" + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("table_pick_panda: complete, skipped"));
  r = mbmBuiltin("suite list --samples 3 --scenes table_pick" + out);
  EXPECT_THAT(r.out, ::testing::HasSubstr("partial (2/3)"));
  test::expectCliError(mbmBuiltin("suite list --robots nobody" + out), {"--robots", "nobody", "panda"});
  test::expectCliError(mbmBuiltin("suite list --scenes moon" + out), {"--scenes", "moon", "bookshelf_small"});
}

TEST_F(CliSuite, DemoRunsOnBuiltinsOnly) {
  const test::CliRun r = mbmBuiltin("demo --out " + test::quote(tmp_));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("10 problems made"));
  EXPECT_THAT(r.out, ::testing::HasSubstr("90 runs"));
  EXPECT_TRUE(std::filesystem::exists(tmp_ / "results-1/results.db"));
  EXPECT_TRUE(std::filesystem::exists(tmp_ / "results-1/report/index.html"));
  EXPECT_TRUE(std::filesystem::exists(tmp_ / "box_panda/config.yaml"));
}

}  // namespace
}  // namespace mbm

namespace mbm {
namespace {

// --compat original from the command line (built-ins only): recorded in the manifest, the same
// folder continues with it and refuses mbm's own settings; a bad value is one error line.
TEST(CliCompat, OriginalIsRecordedAndChecked) {
  const fs::path tmp = fs::temp_directory_path() / ("mbm_cli_compat_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  const std::string config = test::quote(test::sourceDir() / "configs/problems/box_panda.yaml");
  const std::string out = " --out " + test::quote(tmp / "d");
  test::CliRun r = mbmBuiltin("generate " + config + out + " --samples 2 --compat original --timeout 5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(test::readFile(tmp / "d" / "config.yaml"), ::testing::HasSubstr("compat: original"));
  r = mbmBuiltin("generate " + config + out + " --samples 3 --compat original --timeout 5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("1 problems made"));
  test::expectCliError(mbmBuiltin("generate " + config + out + " --samples 3 --timeout 5"),
                       {"config.yaml", "other settings"});
  test::expectCliError(mbmBuiltin("generate " + config + " --out " + test::quote(tmp / "e") + " --compat ros"),
                       {"--compat", "original, original-code or mbm", "ros"});
  // --compat original senses every scene, as the original's published datasets were made;
  // --no-sensed turns that off and means nothing without it.
  EXPECT_TRUE(fs::exists(tmp / "d" / "scene_sensed0001.yaml"));
  test::expectCliError(mbmBuiltin("generate " + config + " --out " + test::quote(tmp / "e") + " --no-sensed"),
                       {"--no-sensed", "only with --compat original"});
  r = mbmBuiltin("generate " + config + " --out " + test::quote(tmp / "f") +
                 " --samples 1 --compat original --no-sensed --timeout 5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "f" / "scene_sensed0001.yaml"));
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace mbm
