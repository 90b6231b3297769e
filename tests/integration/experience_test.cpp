// OMPL's experience planners (issue 20): Thunder and Lightning behind a config's `experience`
// key, trained on part of a dataset (--train), then benchmarked on the rest with that database.
#include "cli_runner.h"

#include <mbm/benchmark_results.h>

#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

std::string property(const RunRecord& r, const std::string& name) {
  for (const Property& p : r.properties)
    if (p.name == name) return p.value;
  return "";
}

TEST(Experience, ThunderAndLightningTrainOnHalfAndSolveTheRest) {
  const fs::path tmp = fs::temp_directory_path() / ("mbm_experience_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  const std::string config = (test::sourceDir() / "configs/problems/box_panda.yaml").string();
  test::CliRun r = test::mbmRun("generate " + test::quote(config) + " --samples 8 --split train=50,test=50 --out " +
                                test::quote(tmp / "d"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string planners = "--planners RRTConnect:experience=thunder,RRTConnect:experience=lightning,RRTConnect";
  r = test::mbmRun("benchmark " + test::quote(tmp / "d") + " " + planners + " --train train --problems test --runs 2 " +
                   "--timeout " + std::to_string(20 * test::kSlowdown) + " --out " + test::quote(tmp / "b"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("SPARSdb"), std::string::npos) << "OMPL's debug output is not mbm's";
  EXPECT_EQ(r.out.find("SPARSdb"), std::string::npos);
  // The databases, and which problems trained them.
  for (const char* name : {"RRTConnect_experience_thunder", "RRTConnect_experience_lightning"}) {
    EXPECT_TRUE(fs::exists(tmp / "b/experience" / (std::string(name) + ".db"))) << name;
    EXPECT_EQ(test::readFile(tmp / "b/experience" / (std::string(name) + ".trained")), "d/0001\nd/0002\nd/0003\nd/0004\n");
  }
  EXPECT_THAT(test::readFile(tmp / "b/benchmark.json"), ::testing::HasSubstr("\"train\""));
  // Every run of the test problems solved, the experience planners with a non-empty database.
  std::size_t runs = 0;
  std::string lightning_paths;  // the trained database's size as Lightning counts it
  const ResultsDatabase db(tmp / "b/results.db");
  for (const auto& [id, e] : db.experiments()) {
    EXPECT_TRUE(e.name == "d/0005" || e.name == "d/0006" || e.name == "d/0007" || e.name == "d/0008") << e.name;
    for (const PlannerRecord& p : db.loadRuns(id)) {
      const bool experience = p.name.find("experience") != std::string::npos;
      if (experience) {
        bool recorded = false;
        for (const auto& [k, v] : p.settings) recorded |= k == "experience training problems" && v == "4";
        EXPECT_TRUE(recorded) << p.name;
      }
      for (const RunRecord& run : p.runs) {
        ++runs;
        EXPECT_EQ(property(run, "solved"), "1") << p.name;
        if (experience) {
          EXPECT_GT(std::stoi(property(run, "experience paths")), 0) << p.name;
        }
        if (p.name.find("lightning") != std::string::npos) {
          // The same database in every run: read only. (How many of the 4 training paths it
          // holds depends on whether recall or planning from scratch won each training run.)
          if (lightning_paths.empty()) lightning_paths = property(run, "experience paths");
          EXPECT_EQ(property(run, "experience paths"), lightning_paths);
        }
      }
    }
  }
  EXPECT_EQ(runs, 4u * 3u * 2u);

  // A trained database reused: no --train, --experience FILE.
  r = test::mbmRun("benchmark " + test::quote(tmp / "d") + " --planners RRTConnect:experience=lightning --problems 5 --runs 1 " +
                   "--timeout 20 --experience " + test::quote(tmp / "b/experience/RRTConnect_experience_lightning.db") +
                   " --out " + test::quote(tmp / "again"));
  ASSERT_EQ(r.status, 0) << r.err;
  const ResultsDatabase again(tmp / "again/results.db");
  for (const auto& [id, e] : again.experiments())
    for (const PlannerRecord& p : again.loadRuns(id))
      for (const RunRecord& run : p.runs) {
        EXPECT_EQ(property(run, "experience paths"), lightning_paths);
      }

  // Bad input.
  test::expectCliError(test::mbmRun("benchmark " + test::quote(tmp / "d") + " --planners RRTConnect --train 1-4 --out " +
                                    test::quote(tmp / "x")),
                       {"--train", "none of --planners is one"});
  test::expectCliError(test::mbmRun("benchmark " + test::quote(tmp / "d") + " --planners RRTConnect:experience=sparse --out " +
                                    test::quote(tmp / "x")),
                       {"experience", "expected thunder or lightning", "sparse"});
  test::expectCliError(test::mbmRun("benchmark " + test::quote(tmp / "d") + " --planners RRTConnect:experience=thunder " +
                                    "--experience " + test::quote(tmp / "no.db") + " --out " + test::quote(tmp / "x")),
                       {"no.db", "no such experience database"});
  fs::remove_all(tmp);
}

// The original's experience configs (ompl_planning_ur5.yaml: ThunderConfig, LightningConfig) as
// they are written.
TEST(Experience, TheOriginalsConfigsRun) {
  MBM_REQUIRE_SHARED();
  const fs::path ompl = test::sharedDir() / "packages/motion_bench_maker/configs/ompl/ompl_planning_ur5.yaml";
  const fs::path tmp = fs::temp_directory_path() / ("mbm_experience_orig_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  const test::CliRun r = test::mbmRun("benchmark " + test::quote(test::sharedDir() / "problems/box_ur5") + " --robot " +
                                      test::quote(test::robotFor("box_ur5")) + " --config " + test::quote(ompl) +
                                      " --planners ThunderConfig,LightningConfig --train 1-2 --problems 3 --runs 1 " +
                                      "--no-certify --timeout " + std::to_string(30 * test::kSlowdown) + " --out " +
                                      test::quote(tmp));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("ThunderConfig"));
  EXPECT_THAT(r.out, ::testing::HasSubstr("LightningConfig"));
  EXPECT_TRUE(fs::exists(tmp / "experience/ThunderConfig.trained"));
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace mbm
