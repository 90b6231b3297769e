// Kill -9 anywhere (issue 18): mbm generate, mbm suite generate and mbm benchmark are killed with
// SIGKILL at random moments (delays drawn from seeded generators), then run again until they
// finish. The dataset must equal an uninterrupted run's byte for byte; results.db must pass
// PRAGMA integrity_check with every run exactly once; no temporary file may be left behind.
#include "cli_runner.h"

#include <mbm/rng.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <map>
#include <spawn.h>
#include <thread>

extern char** environ;

namespace mbm {
namespace {

namespace fs = std::filesystem;
using test::folderBytes;

// Runs mbm with `args`; kills it with SIGKILL after `kill_after` seconds unless it ends first.
// Returns true when it ran to the end (exit status 0) before the kill.
bool runOrKill(const std::vector<std::string>& args, double kill_after, int* status_out = nullptr) {
  std::vector<std::string> all = {test::cliPath().string()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
    ADD_FAILURE() << "cannot start " << argv[0];
    return false;
  }
  posix_spawn_file_actions_destroy(&actions);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kill_after);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      if (status_out) *status_out = status;
      return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  if (status_out) *status_out = status;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Kills the command at random moments until a run finishes; returns the number of kills.
int killUntilDone(const std::vector<std::string>& args, std::uint64_t seed, double max_delay) {
  Rng rng(seed);
  int kills = 0;
  for (int attempt = 0; attempt < 200; ++attempt) {
    // Early deaths (while loading) as often as late ones; the budget grows so that it ends.
    const double delay = (rng.uniform(0.0, max_delay) + 0.02 * attempt) * test::kSlowdown;
    int status = 0;
    if (runOrKill(args, delay, &status)) return kills;
    if (WIFEXITED(status)) {
      ADD_FAILURE() << "exit status " << WEXITSTATUS(status) << " (not killed)";
      return kills;
    }
    ++kills;
  }
  ADD_FAILURE() << "never finished";
  return kills;
}

std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) out.push_back(e.path().string());
  return out;
}

class KillResume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mbm_kill_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> generateArgs(const fs::path& out) const {
    return {"generate", (test::sourceDir() / "configs/problems/box_panda.yaml").string(), "--out", out.string(),
            "--samples", "40", "--seed", "7", "-j", "2"};
  }
  fs::path dir_;
};

TEST_F(KillResume, GenerateKilledAnywhereEqualsAnUninterruptedRun) {
  const fs::path reference = dir_ / "reference";
  ASSERT_TRUE(runOrKill(generateArgs(reference), 600));
  const auto expected = folderBytes(reference);
  ASSERT_EQ(expected.size(), 1u + 3u * 40u);  // config.yaml, then scene, request and path per problem
  int kills = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const fs::path out = dir_ / ("killed" + std::to_string(seed));
    kills += killUntilDone(generateArgs(out), seed, 1.2);
    EXPECT_EQ(folderBytes(out), expected) << "seed " << seed;
    EXPECT_THAT(temporaries(out), ::testing::IsEmpty());
  }
  EXPECT_GE(kills, 3);
  std::printf("generate: %d kills survived\n", kills);
}

TEST_F(KillResume, SuiteGenerateKilledAnywhereEqualsAnUninterruptedRun) {
  auto args = [](const fs::path& out) {
    return std::vector<std::string>{"suite", "generate", "--robots", "panda", "--scenes", "box,table_pick",
                                    "--samples", "12", "--seed", "3", "-j", "2", "--out", out.string()};
  };
  const fs::path reference = dir_ / "reference";
  ASSERT_TRUE(runOrKill(args(reference), 900));
  const auto expected = folderBytes(reference);
  ASSERT_GE(expected.size(), 2u * (1u + 3u * 12u));
  const fs::path out = dir_ / "killed";
  const int kills = killUntilDone(args(out), 11, 2.0);
  EXPECT_EQ(folderBytes(out), expected);
  EXPECT_THAT(temporaries(out), ::testing::IsEmpty());
  EXPECT_GE(kills, 1);
  std::printf("suite generate: %d kills survived\n", kills);
}

std::string sqlOne(const fs::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  std::string out;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(h, sql.c_str(), -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
      out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
  }
  sqlite3_close(h);
  return out;
}

TEST_F(KillResume, BenchmarkKilledAnywhereKeepsEveryRunOnce) {
  const fs::path data = dir_ / "data";
  ASSERT_TRUE(runOrKill({"generate", (test::sourceDir() / "configs/problems/box_panda.yaml").string(), "--out",
                         data.string(), "--samples", "6", "--seed", "5"},
                        600));
  int kills = 0;
  for (std::uint64_t seed : {1, 2}) {
    const fs::path out = dir_ / ("bench" + std::to_string(seed));
    const std::vector<std::string> args = {"benchmark", data.string(), "--planners", "RRTConnect,BiEST",
                                           "--runs", "15", "--timeout", "1", "-j", "2", "--resume", "--out",
                                           out.string()};
    kills += killUntilDone(args, 100 + seed, 1.0);
    const fs::path db = out / "results.db";
    EXPECT_EQ(sqlOne(db, "PRAGMA integrity_check"), "ok");
    EXPECT_EQ(sqlOne(db, "SELECT COUNT(*) FROM runs"), "180");  // 6 problems x 2 planners x 15 runs
    EXPECT_EQ(sqlOne(db, "SELECT COUNT(*) FROM (SELECT DISTINCT experimentid, planner, run_index FROM mbm_runs)"), "180");
    EXPECT_EQ(sqlOne(db, "SELECT COUNT(*) FROM mbm_runs"), "180");
    EXPECT_THAT(temporaries(out), ::testing::IsEmpty());
  }
  EXPECT_GE(kills, 2);
  std::printf("benchmark: %d kills survived\n", kills);
}

}  // namespace
}  // namespace mbm
