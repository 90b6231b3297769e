// Bad input that mbm once accepted, or refused without naming the file and field (issue 18's
// defects found as a new user would): each gives one "mbm: error:" line naming file, field and
// what was expected, and exit status 2. Built-in data only.
#include "cli_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::mbmRun;
using test::quote;

class InputDefects : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mbm_input_defects_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    dataset_ = test::sourceDir() / "datasets/box_panda";
    request_ = test::readFile(dataset_ / "request0001.yaml");
    ASSERT_FALSE(request_.empty());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // The built-in request with one line's text replaced.
  fs::path requestWith(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = request_;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return write(name, text);
  }
  std::string problem(const fs::path& request) const {
    return "--robot panda --scene " + quote(dataset_ / "scene0001.yaml") + " --request " + quote(request);
  }
  fs::path dir_, dataset_;
  std::string request_;
};

TEST_F(InputDefects, RequestGroupTheRobotLacks) {
  const fs::path r = requestWith("group.yaml", "group_name: panda_arm", "group_name: tentacle");
  for (const char* cmd : {"check ", "plan "})
    test::expectCliError(mbmRun(cmd + problem(r)), {"group.yaml", "group_name", "unknown group 'tentacle'", "panda_arm"});
}

TEST_F(InputDefects, RequestWithoutGoal) {
  // Everything from goal_constraints up to the next top-level key goes.
  std::string text = request_;
  const auto from = text.find("goal_constraints:");
  ASSERT_NE(from, std::string::npos);
  auto to = from + 1;
  while ((to = text.find('\n', to)) != std::string::npos && to + 1 < text.size() && (text[to + 1] == ' ' || text[to + 1] == '-'))
    ++to;
  text.erase(from, to == std::string::npos ? std::string::npos : to + 1 - from);
  const fs::path r = write("nogoal.yaml", text);
  for (const char* cmd : {"check ", "plan "})
    test::expectCliError(mbmRun(cmd + problem(r)), {"nogoal.yaml", "goal_constraints", "expected a goal"});
}

TEST_F(InputDefects, UnknownGoalJointNamesFileAndField) {
  const fs::path r = requestWith("joint.yaml", "joint_name: panda_joint3", "joint_name: panda_joint99");
  for (const char* cmd : {"check ", "plan "})
    test::expectCliError(mbmRun(cmd + problem(r)), {"joint.yaml", "goal_constraints[0].joint_constraints[", "joint_name",
                                                    "unknown joint 'panda_joint99'"});
}

TEST_F(InputDefects, PlannerParametersMustBeFiniteAndInRange) {
  const fs::path r = dataset_ / "request0001.yaml";
  for (const char* bad : {"range=abc", "range=nan", "range=1e400", "range=inf"})
    test::expectCliError(mbmRun("plan " + problem(r) + " --planner RRTConnect:" + bad),
                         {"planner 'RRTConnect:", "range", "expected a finite number"});
  test::expectCliError(mbmRun("plan " + problem(r) + " --planner RRTConnect:range=-1"), {"range", "expected a number >= 0"});
  test::expectCliError(mbmRun("plan " + problem(r) + " --planner RRT:goal_bias=1.5"), {"goal_bias", "in [0, 1]"});
  test::expectCliError(mbmRun("benchmark " + quote(dataset_) + " --planners RRTConnect:range=nan --runs 1 --out " +
                              quote(dir_ / "bench")),
                       {"range", "expected a finite number"});
  EXPECT_EQ(mbmRun("plan " + problem(r) + " --planner RRTConnect:range=0.5").status, 0);
}

TEST_F(InputDefects, BenchmarkOfAMissingFolderSaysSo) {
  test::expectCliError(mbmRun("benchmark /no/such/folder --planners RRTConnect"), {"/no/such/folder", "no such folder"});
}

TEST_F(InputDefects, OwnDataPlansWithoutWarnings) {
  // The built-in dataset's planner_id is a config of its manifest's ompl_config.
  const CliRun run = mbmRun("plan " + problem(dataset_ / "request0001.yaml"));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_THAT(run.out, ::testing::HasSubstr("RRTConnectkConfigDefault: solved"));
  const CliRun check = mbmRun("check --robot panda --dataset " + quote(dataset_));
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_EQ(check.err, "");
}

TEST_F(InputDefects, ZeroQuaternionIsNoRotationWithAWarning) {
  const std::string scene = test::readFile(dataset_ / "scene0001.yaml");
  // The first object pose's orientation set to all zeros.
  std::string text = scene;
  const auto at = text.find("orientation:");
  ASSERT_NE(at, std::string::npos);
  const auto end = text.find('\n', at);
  text.replace(at, end - at, "orientation: [0, 0, 0, 0]");
  const fs::path s = write("zeroq.yaml", text);
  const CliRun r = mbmRun("check --robot panda --scene " + quote(s) + " --random 5");
  EXPECT_EQ(r.status == 0 || r.status == 1, true) << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr("zeroq.yaml"));
  EXPECT_THAT(r.err, ::testing::HasSubstr("zero quaternion: read as no rotation"));
  EXPECT_EQ(r.err.find("mbm: error"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mbm
