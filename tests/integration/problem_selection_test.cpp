// Benchmarks on part of a dataset (issue 20): --problems as numbers and ranges (the original's
// start/end), and named splits recorded by mbm generate --split.
#include "cli_runner.h"

#include <mbm/benchmark_results.h>

#include <set>
#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

// The problem index of every experiment of a results.db.
std::set<std::string> experimentsOf(const fs::path& db_file) {
  std::set<std::string> out;
  for (const auto& [id, e] : ResultsDatabase(db_file).experiments()) out.insert(e.name);
  return out;
}

TEST(ProblemSelection, RangesAndSplitsSelectExactlyThoseProblems) {
  const fs::path tmp = fs::temp_directory_path() / ("mbm_selection_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  const std::string config = (test::sourceDir() / "configs/problems/box_panda.yaml").string();
  test::CliRun r = test::mbmRun("generate " + test::quote(config) + " --samples 10 --split train=70,test=30 --out " +
                                test::quote(tmp / "d"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(test::readFile(tmp / "d/config.yaml"), ::testing::HasSubstr("split: train=70,test=30"));
  const std::string bench = "benchmark " + test::quote(tmp / "d") + " --planners RRTConnect --runs 1 --timeout 20 ";

  r = test::mbmRun(bench + "--problems test --out " + test::quote(tmp / "test"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(experimentsOf(tmp / "test/results.db"), (std::set<std::string>{"d/0008", "d/0009", "d/0010"}));
  r = test::mbmRun(bench + "--problems train --out " + test::quote(tmp / "train"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(experimentsOf(tmp / "train/results.db").size(), 7u);
  EXPECT_EQ(experimentsOf(tmp / "train/results.db").count("d/0007"), 1u);
  r = test::mbmRun(bench + "--problems 2-3,9 --out " + test::quote(tmp / "list"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(experimentsOf(tmp / "list/results.db"), (std::set<std::string>{"d/0002", "d/0003", "d/0009"}));

  // Bad input: one line naming --problems or --split.
  test::expectCliError(test::mbmRun(bench + "--problems val --out " + test::quote(tmp / "x")),
                       {"--problems", "'val'", "no such split", "train, test"});
  test::expectCliError(test::mbmRun(bench + "--problems 5-12 --out " + test::quote(tmp / "x")),
                       {"--problems", "12 is past the dataset's last problem (10)"});
  fs::remove(tmp / "d/request0004.yaml");
  fs::remove(tmp / "d/scene0004.yaml");
  test::expectCliError(test::mbmRun(bench + "--problems 3-5 --out " + test::quote(tmp / "x")),
                       {"--problems", "has no problem(s) 4"});
  test::expectCliError(test::mbmRun("generate " + test::quote(config) + " --samples 10 --split train=70,test=20 --out " +
                                    test::quote(tmp / "y")),
                       {"--split", "sum to 90, expected 100"});
  // A dataset's split is one of its settings: generating on without it is refused.
  test::expectCliError(test::mbmRun("generate " + test::quote(config) + " --samples 10 --out " + test::quote(tmp / "d")),
                       {"config.yaml", "other settings"});
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace mbm
