// End-to-end: `mbm benchmark` with a sweep, then `mbm report` on its results.db: the page opens
// in headless Chromium with every plot decoded (the test keeps its screenshot); OMPL's own
// reference database and a comparison of two databases report too; bad input is one error line.
#include "cli_runner.h"

#include <mbm/image.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using test::CliRun;
using test::mbmRun;
using test::quote;
using test::haveCommand;
using test::readFile;
using test::shellRun;

const char* const kChromium = "timeout 180 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
                              "--no-first-run --disable-dev-shm-usage --user-data-dir=";

class CliReport : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tmp_ = fs::temp_directory_path() / ("mbm_cli_report_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(tmp_);
  }
  /// "N/M": images decoded / images on the page, as Chromium loads it.
  std::string imagesDecoded(const fs::path& index) {
    std::string html = readFile(index);
    const std::string probe =
        "<script>window.addEventListener('load', () => { const i = [...document.images]; "
        "document.body.setAttribute('data-decoded', i.filter(x => x.complete && x.naturalWidth > 0).length + '/' + "
        "i.length); });</script>";
    html.insert(html.rfind("</body>"), probe);
    const fs::path probe_file = index.parent_path() / "probe.html";
    std::ofstream(probe_file) << html;
    const CliRun r = shellRun(std::string(kChromium) + quote(tmp_ / "chrome") +
                              " --virtual-time-budget=20000 --dump-dom " + quote("file://" + probe_file.string()));
    fs::remove(probe_file);
    const auto at = r.out.find("data-decoded=\"");
    if (at == std::string::npos) return "none: " + r.err.substr(0, 300);
    return r.out.substr(at + 14, r.out.find('"', at + 14) - at - 14);
  }
  fs::path tmp_;
};

TEST_F(CliReport, BenchmarkSweepThenReportInChromium) {
  if (!haveCommand("gnuplot")) GTEST_SKIP() << "gnuplot is absent (scripts/install-deps.sh installs gnuplot-nox)";
  const fs::path b = tmp_ / "b", r = tmp_ / "r";
  const CliRun bench = mbmRun("benchmark " + quote(test::sourceDir() / "datasets/box_panda") +
                              " --planners 'RRTConnect:range=0.5..1.0:0.5,BiEST' --runs 3 --timeout 2 -j 2 --out " +
                              quote(b));
  ASSERT_EQ(bench.status, 0) << bench.err;
  const CliRun rep = mbmRun("report " + quote(b / "results.db") + " --out " + quote(r) +
                            " --flip 'RRTConnect[range=1],BiEST'");
  ASSERT_EQ(rep.status, 0) << rep.err;
  EXPECT_THAT(rep.out, HasSubstr("report: "));
  EXPECT_THAT(rep.out, HasSubstr("ranks ahead of"));  // the --flip finding
  const std::string html = readFile(r / "index.html");
  EXPECT_THAT(html, HasSubstr("RRTConnect[range=0.5]"));
  EXPECT_THAT(html, HasSubstr("Parameter sweeps"));
  EXPECT_THAT(html, HasSubstr("Adversarial problem choice"));
  // Self-contained: no script, stylesheet or image is fetched from anywhere.
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<img src=\"plots/"), std::string::npos);
  for (const char* plot : {"1-box_panda-success", "1-box_panda-time", "1-box_panda-length", "1-box_panda-checks",
                           "sweep-RRTConnect-range-time"})
    for (const char* ext : {".png", ".svg", ".gp", ".dat"})
      EXPECT_TRUE(fs::exists(r / "plots" / (std::string(plot) + ext))) << plot << ext;

  if (!haveCommand("chromium")) GTEST_SKIP() << "chromium is absent (scripts/install-deps.sh installs it)";
  std::size_t plots = 0;
  for (std::size_t at = 0; (at = html.find("<img ", at)) != std::string::npos; ++at) ++plots;
  EXPECT_EQ(imagesDecoded(r / "index.html"), std::to_string(plots) + "/" + std::to_string(plots));
  // The screenshot the docs show.
  const fs::path shots = MBM_TEST_OUTPUT_DIR;
  fs::create_directories(shots);
  const fs::path shot = shots / "report.png";
  fs::remove(shot);
  const CliRun c = shellRun(std::string(kChromium) + quote(tmp_ / "chrome") + " --window-size=1280,2000 --screenshot=" +
                            quote(shot) + " " + quote("file://" + (r / "index.html").string()));
  ASSERT_TRUE(fs::exists(shot)) << c.err;
  const Image img = loadPng(shot);
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 2000);
  // Not a blank page: the header's dark band and the plots' white make many distinct colours.
  std::size_t dark = 0, light = 0;
  for (int y = 0; y < img.height; y += 4)
    for (int x = 0; x < img.width; x += 4) {
      const auto* p = &img.pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) +
                                   static_cast<std::size_t>(x)) * 4];
      const int sum = p[0] + p[1] + p[2];
      dark += sum < 200;
      light += sum > 700;
    }
  EXPECT_GT(dark, 1000u);
  EXPECT_GT(light, 50000u);
}

TEST_F(CliReport, DatasetProfileAloneAndInAReport) {
  if (!haveCommand("gnuplot")) GTEST_SKIP() << "gnuplot is absent";
  const fs::path dataset = test::sourceDir() / "datasets/box_panda";
  const CliRun alone = mbmRun("profile " + quote(dataset) + " --out " + quote(tmp_ / "p"));
  ASSERT_EQ(alone.status, 0) << alone.err;
  EXPECT_THAT(alone.out, HasSubstr("box_panda: 2 problems"));
  EXPECT_THAT(alone.out, HasSubstr("straight motion valid"));
  // profile.csv: a row per problem; clearances positive (valid starts and goals), the distance
  // the joint-space distance between the request's start and goal.
  std::istringstream csv(readFile(tmp_ / "p" / "profile-1-box_panda.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "problem,has_goal,start_clearance,goal_clearance,joint_distance,straight_valid,runs,solved,median_time\r");
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 8u) << line;
    EXPECT_EQ(f[0], "box_panda/000" + std::to_string(rows));
    EXPECT_GT(std::stod(f[2]), 0.0);
    EXPECT_GT(std::stod(f[3]), 0.0);
    EXPECT_GT(std::stod(f[4]), 0.1);
    EXPECT_EQ(f[6], "0");  // no results given
  }
  EXPECT_EQ(rows, 2);
  EXPECT_TRUE(fs::exists(tmp_ / "p" / "plots" / "profile-1-box_panda-clearance.svg"));
  EXPECT_THAT(readFile(tmp_ / "p" / "profile.json"), HasSubstr("\"straight motion valid\""));

  // With results: the difficulty of each problem is its runs over every planner.
  const CliRun bench = mbmRun("benchmark " + quote(dataset) + " --planners RRTConnect,BiEST --runs 2 --timeout 2 --out " +
                              quote(tmp_ / "b"));
  ASSERT_EQ(bench.status, 0) << bench.err;
  const CliRun with = mbmRun("profile " + quote(dataset) + " --results " + quote(tmp_ / "b" / "results.db") +
                             " --out " + quote(tmp_ / "p2"));
  ASSERT_EQ(with.status, 0) << with.err;
  EXPECT_THAT(readFile(tmp_ / "p2" / "profile-1-box_panda.csv"), HasSubstr(",4,"));  // 2 planners x 2 runs per problem
  EXPECT_TRUE(fs::exists(tmp_ / "p2" / "plots" / "profile-1-box_panda-time-clearance.svg"));
  // A fixed planner measures the difficulty; against a reference (here the same dataset): every
  // measure alike.
  const CliRun fixed = mbmRun("profile " + quote(dataset) + " --reference " + quote(dataset) +
                              " --planner RRTConnect --runs 2 --timeout 2 --out " + quote(tmp_ / "p4"));
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  EXPECT_THAT(fixed.out, HasSubstr("box_panda: 2 problems (against box_panda)"));
  EXPECT_THAT(fixed.out, HasSubstr("time per run"));
  EXPECT_THAT(fixed.out, HasSubstr("goal panda_joint7"));  // the goals joint by joint
  EXPECT_TRUE(fs::exists(tmp_ / "p4" / "difficulty" / "1-box_panda" / "results.db"));
  // The difficulty runs as a MoveIt-style checker counts them: neither certified nor simplified
  // (their OMPL logs name no such property).
  std::size_t logs = 0;
  for (const auto& e : fs::directory_iterator(tmp_ / "p4" / "difficulty" / "1-box_panda" / "logs")) {
    ++logs;
    const std::string log = readFile(e.path());
    EXPECT_THAT(log, HasSubstr("time REAL")) << e.path();
    EXPECT_THAT(log, Not(HasSubstr("solution certified"))) << e.path();
    EXPECT_THAT(log, Not(HasSubstr("simplification time"))) << e.path();
  }
  EXPECT_EQ(logs, 2u);  // one per problem
  const std::string json = readFile(tmp_ / "p4" / "profile.json");
  EXPECT_THAT(json, HasSubstr("\"reference\""));
  EXPECT_THAT(json, HasSubstr("\"test\": \"Kolmogorov-Smirnov\""));
  EXPECT_THAT(json, HasSubstr("\"runs\": 4"));
  const CliRun rep = mbmRun("report " + quote(tmp_ / "b" / "results.db") + " --profile " + quote(dataset) + " --out " +
                            quote(tmp_ / "r"));
  ASSERT_EQ(rep.status, 0) << rep.err;
  EXPECT_THAT(readFile(tmp_ / "r" / "index.html"), HasSubstr("Profile: box_panda"));
  EXPECT_TRUE(fs::exists(tmp_ / "r" / "profile-box_panda.csv"));

  // Results of other problems, and a folder that is no dataset.
  MBM_REQUIRE_SHARED();
  test::expectCliError(mbmRun("profile " + quote(dataset) + " --results " +
                              quote(test::sharedDir() / "reference" / "reference.db") + " --out " + quote(tmp_ / "p3")),
                       {"reference.db", "box_panda/0001", "found none"});
  test::expectCliError(mbmRun("profile " + quote(tmp_ / "nowhere") + " --robot panda"), {"nowhere", "dataset folder"});
  test::expectCliError(mbmRun("profile " + quote(dataset) + " " + quote(dataset)), {"--out", "several datasets"});
  test::expectCliError(mbmRun("profile " + quote(dataset) + " --planner 'RRTConnect:range=0.5..1:0.5' --out " +
                              quote(tmp_ / "p5")),
                       {"--planner", "one planner"});
}

TEST_F(CliReport, OmplReferenceAndAComparison) {
  MBM_REQUIRE_SHARED();
  if (!haveCommand("gnuplot")) GTEST_SKIP() << "gnuplot is absent";
  const fs::path ref = test::sharedDir() / "reference" / "reference.db";
  const CliRun one = mbmRun("report " + quote(ref) + " --out " + quote(tmp_ / "ref"));
  ASSERT_EQ(one.status, 0) << one.err;
  const std::string html = readFile(tmp_ / "ref" / "index.html");
  EXPECT_THAT(html, HasSubstr("geometric_RRTstar"));
  EXPECT_THAT(html, HasSubstr("best cost over time"));  // RRT* records its progress
  EXPECT_TRUE(fs::exists(tmp_ / "ref" / "plots" / "1-reference_2d_wall-progress.svg"));
  // The same database twice, labelled: side by side, and nothing significantly changed.
  const CliRun two = mbmRun("report " + quote(ref) + " " + quote(ref) + " --labels before,after --out " +
                            quote(tmp_ / "cmp"));
  ASSERT_EQ(two.status, 0) << two.err;
  const std::string cmp = readFile(tmp_ / "cmp" / "index.html");
  EXPECT_THAT(cmp, HasSubstr("before: geometric_RRTConnect"));
  EXPECT_THAT(cmp, HasSubstr("after: geometric_RRTConnect"));
  EXPECT_THAT(cmp, HasSubstr("Nothing got significantly slower or less reliable than before"));
}

TEST_F(CliReport, BadInput) {
  const fs::path text = tmp_ / "notes.db";
  std::ofstream(text) << "not a database, just text that is long enough to look like a file header\n";
  test::expectCliError(mbmRun("report " + quote(text) + " --out " + quote(tmp_ / "r")), {"notes.db", "results database"});
  test::expectCliError(mbmRun("report " + quote(tmp_ / "absent.db") + " --out " + quote(tmp_ / "r")),
                       {"absent.db", "no such file"});
  MBM_REQUIRE_SHARED();
  const fs::path ref = test::sharedDir() / "reference" / "reference.db";
  test::expectCliError(mbmRun("report " + quote(ref) + " --labels a,b --out " + quote(tmp_ / "r")),
                       {"--labels", "one label per database (1), got 2"});
  test::expectCliError(mbmRun("report " + quote(ref) + " " + quote(ref) + " --out " + quote(tmp_ / "r")),
                       {"--labels", "same name"});
  test::expectCliError(mbmRun("report " + quote(ref) + " --flip A --out " + quote(tmp_ / "r")), {"--flip", "A,B"});
  test::expectCliError(mbmRun("report " + quote(ref) + " --flip geometric_RRTstar,RRT --out " + quote(tmp_ / "r")),
                       {"--flip", "RRT", "no run of it"});
  EXPECT_FALSE(fs::exists(tmp_ / "r" / "index.html"));
}

}  // namespace
}  // namespace mbm
