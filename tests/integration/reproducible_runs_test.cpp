// A benchmark's runs depend on --seed only, not on the number of worker threads: OMPL 1.5's
// planners seed their RNGs from one global sequence as they are built, which made a run's
// random choices depend on which thread built its planner first (72 of 96 runs of the planners
// below differed between -j 1 and -j 2 before PlanningContext built each run from its own seed).
#include "cli_runner.h"

#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

// summary.csv as (experiment, planner, run) -> the columns that random choices decide.
std::map<std::string, std::string> runsOf(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) header.push_back(c);
  }
  const std::vector<std::string> keep = {"status", "solution length", "solution segments", "graph states",
                                         "collision checks", "simplified solution length", "solution certified",
                                         "solution min clearance", "solved"};
  std::map<std::string, std::string> out;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream ss(line);
    std::size_t i = 0;
    for (std::string c; std::getline(ss, c, ',') && i < header.size(); ++i) row[header[i]] = c;
    std::string value;
    for (const std::string& k : keep) value += k + "=" + row[k] + " ";
    out[row["experiment"] + " " + row["planner"] + " " + row["run"]] = value;
  }
  return out;
}

TEST(ReproducibleRuns, SameSeedSameRunsAtOneAndTwoThreads) {
  const fs::path tmp = fs::temp_directory_path() / ("mbm_reproducible_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp / "d");
  fs::copy_file(test::sourceDir() / "assets/scenes/box.yaml", tmp / "d/scene0001.yaml");
  fs::copy_file(test::sourceDir() / "assets/scenes/box_request.yaml", tmp / "d/request0001.yaml");
  // Planners that stop at their first solution (an optimizing planner's runs end at the
  // timeout, where the work done depends on the machine's speed), each drawing from its own RNG.
  auto bench = [&](const std::string& out, int jobs, int seed) {
    const test::CliRun r = test::mbmRun("benchmark " + test::quote(tmp / "d") + " --robot panda --planners RRT,KPIECE,BiEST,SBL,LBKPIECE,RRTConnect" +
                            " --runs 6 --timeout " + std::to_string(60 * test::kSlowdown) + " -j " + std::to_string(jobs) +
                            " --seed " + std::to_string(seed) + " --out " + test::quote(tmp / out));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("Random number generation"), std::string::npos) << r.err;
    return runsOf(tmp / out / "summary.csv");
  };
  const auto one = bench("j1", 1, 7);
  const auto two = bench("j2", 2, 7);
  ASSERT_EQ(one.size(), 36u);
  for (const auto& [run, values] : one) {
    EXPECT_NE(values.find("status=6 "), std::string::npos) << run << ": " << values;  // exact
    // ... and free in continuous time (path_certificate.h), so solved.
    EXPECT_NE(values.find("solution certified=1 "), std::string::npos) << run << ": " << values;
    EXPECT_NE(values.find("solved=1 "), std::string::npos) << run << ": " << values;
    ASSERT_TRUE(two.count(run)) << run;
    EXPECT_EQ(values, two.at(run)) << run;
  }
  // Another seed gives other runs (so the comparison above compares random choices).
  const auto other = bench("j2_seed8", 2, 8);
  std::size_t same = 0;
  for (const auto& [run, values] : one) same += other.count(run) && other.at(run) == values;
  EXPECT_LT(same, 6u);
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace mbm
