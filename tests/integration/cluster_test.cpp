// Past one machine: --shard, mbm merge and mbm slurm. Shards merged equal one machine's run (a
// dataset byte for byte, a benchmark run for run, timings aside); bad shards are refused with one
// clear line; and the whole path runs on a real one-node Slurm (slurm-wlm and munge started by
// scripts/slurm-cluster.sh on this machine, stopped after).
#include "cli_runner.h"

#include <mbm/benchmark_results.h>

#include <chrono>
#include <set>
#include <thread>
#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = (test::sourceDir() / "configs/problems/box_panda.yaml").string();

fs::path tempFolder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mbm_cluster_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void generate(const fs::path& out, int samples, const std::string& extra, int seed = 3) {
  const test::CliRun r = test::mbmRun("generate " + test::quote(kConfig) + " --samples " + std::to_string(samples) +
                                      " --seed " + std::to_string(seed) + " --out " + test::quote(out) + " " + extra);
  ASSERT_EQ(r.status, 0) << r.err;
}

// A run's properties but those that measure time or memory: what the seed decides.
std::string decided(const RunRecord& r) {
  static const std::set<std::string> timing = {"time", "setup time", "memory", "simplification time"};
  std::string s;
  for (const Property& p : r.properties)
    if (!timing.count(p.name)) s += p.name + "=" + p.value + ";";
  return s;
}

// (experiment, planner, run) -> decided properties, for every run of a results.db.
std::map<std::string, std::string> runsOf(const fs::path& db_file) {
  std::map<std::string, std::string> out;
  const ResultsDatabase db(db_file);
  for (const auto& [id, e] : db.experiments())
    for (const PlannerRecord& p : db.loadRuns(id))
      for (const RunRecord& r : p.runs) out[e.name + " " + p.name + " " + std::to_string(r.run_index)] = decided(r);
  return out;
}

std::string benchmarkArgs(const fs::path& dataset) {
  return "benchmark " + test::quote(dataset) + " --planners RRTConnect,BiEST --runs 3 --timeout " +
         std::to_string(20 * test::kSlowdown);
}

TEST(CliMerge, DatasetShardsMergeIntoTheBytesOfOneMachine) {
  const fs::path tmp = tempFolder("dataset");
  generate(tmp / "whole", 7, "-j 2");
  for (int i = 1; i <= 3; ++i)  // 7 problems in 3 shards: 3, 2 and 2
    generate(tmp / ("s" + std::to_string(i)), 7, "-j 1 --shard " + std::to_string(i) + "/3");
  EXPECT_EQ(test::readFile(tmp / "s2/shard.yaml"), "shard: 2/3\n");
  EXPECT_TRUE(fs::exists(tmp / "s2/request0005.yaml"));
  EXPECT_FALSE(fs::exists(tmp / "s2/request0004.yaml"));

  const std::string merge = "merge " + test::quote(tmp / "merged") + " " + test::quote(tmp / "s3") + " " +
                            test::quote(tmp / "s1") + " " + test::quote(tmp / "s2");
  test::CliRun r = test::mbmRun(merge);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("3 shards merged"));
  EXPECT_THAT(r.out, ::testing::HasSubstr("7 problems"));
  EXPECT_EQ(test::folderBytes(tmp / "merged"), test::folderBytes(tmp / "whole"));
  // Idempotent: again, and into the one machine's folder itself, nothing changes.
  r = test::mbmRun(merge);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("0 files written"));
  r = test::mbmRun("merge " + test::quote(tmp / "whole") + " " + test::quote(tmp / "s1") + " " + test::quote(tmp / "s2") +
                   " " + test::quote(tmp / "s3"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::folderBytes(tmp / "merged"), test::folderBytes(tmp / "whole"));
  // A shard run again continues (nothing to do) and stays the same.
  const auto before = test::folderBytes(tmp / "s1");
  generate(tmp / "s1", 7, "--shard 1/3");
  EXPECT_EQ(test::folderBytes(tmp / "s1"), before);
  fs::remove_all(tmp);
}

TEST(CliMerge, SuiteShardsMergeIntoTheSuiteOfOneMachine) {
  const fs::path tmp = tempFolder("suite");
  const std::string suite = "suite generate --robots panda --scenes box,table_pick --samples 4 --seed 2 -j 1 --out ";
  test::CliRun r = test::mbmRun(suite + test::quote(tmp / "whole"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (int i = 1; i <= 3; ++i) {
    r = test::mbmRun(suite + test::quote(tmp / ("s" + std::to_string(i))) + " --shard " + std::to_string(i) + "/3");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  r = test::mbmRun("merge " + test::quote(tmp / "merged") + " " + test::quote(tmp / "s1") + " " + test::quote(tmp / "s2") +
                   " " + test::quote(tmp / "s3"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("8 problems in 2 datasets"));
  EXPECT_EQ(test::folderBytes(tmp / "merged"), test::folderBytes(tmp / "whole"));
  fs::remove_all(tmp / "s3/table_pick_panda");
  test::expectCliError(test::mbmRun("merge " + test::quote(tmp / "m") + " " + test::quote(tmp / "s1") + " " +
                                    test::quote(tmp / "s2") + " " + test::quote(tmp / "s3")),
                       {"s3/table_pick_panda", "has not started dataset table_pick_panda"});
  // The Slurm script of a suite runs `mbm suite generate` per task.
  r = test::mbmRun("slurm suite --robots panda --samples 100 --out " + test::quote(tmp / "big") + " --array 8");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr(" suite generate --robots panda --samples 100 --out \"$shard\" --shard \"$SLURM_ARRAY_TASK_ID/8\""));
  fs::remove_all(tmp);
}

TEST(CliMerge, BadShardsAreRefusedNamingThem) {
  const fs::path tmp = tempFolder("bad");
  generate(tmp / "s1", 4, "--shard 1/2");
  generate(tmp / "s2", 4, "--shard 2/2");
  const auto q = [&](const std::string& name) { return test::quote(tmp / name); };
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("s1")), {"shard(s) 2/2 missing"});
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("s1") + " " + q("s1")), {"shard 1/2 given twice"});
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("s1") + " " + q("nothing")), {"nothing", "no such folder"});
  test::expectCliError(test::mbmRun("merge " + q("s1") + " " + q("s1") + " " + q("s2")), {"is the output folder too"});
  // Another seed: the manifests differ, and the line that differs is named.
  const test::CliRun other = test::mbmRun("generate " + test::quote(kConfig) + " --samples 4 --seed 4 --shard 2/2 --out " + q("o2"));
  ASSERT_EQ(other.status, 0) << other.err;
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("s1") + " " + q("o2")),
                       {"o2/config.yaml", "differs from", "seed: 4", "do not merge"});
  // A problem missing from a shard (given up, or the shard not finished).
  fs::copy(tmp / "s2", tmp / "gap", fs::copy_options::recursive);
  fs::remove(tmp / "gap/request0004.yaml");
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("s1") + " " + q("gap")),
                       {"problem(s) 4 (shard 2/2", "missing", "resumes"});
  // A problem in the wrong shard.
  fs::copy(tmp / "s2", tmp / "wrong", fs::copy_options::recursive);
  fs::copy_file(tmp / "s1/scene0001.yaml", tmp / "wrong/scene0001.yaml");
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("s1") + " " + q("wrong")),
                       {"wrong/scene0001.yaml", "problem 1 is not shard 2/2's"});
  // A whole dataset is no shard; an output holding another dataset is refused.
  generate(tmp / "whole", 4, "", 5);
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("s1") + " " + q("whole")), {"whole", "not a shard"});
  test::expectCliError(test::mbmRun("merge " + q("whole") + " " + q("s1") + " " + q("s2")),
                       {"whole/config.yaml", "already exists with other content"});
  EXPECT_FALSE(fs::exists(tmp / "m")) << "nothing written by a refused merge";
  // --shard itself, and a folder of another shard.
  test::expectCliError(test::mbmRun("generate " + test::quote(kConfig) + " --out " + q("x") + " --shard 3/2"),
                       {"--shard", "'3/2'", "i from 1 to N = 2"});
  test::expectCliError(test::mbmRun("generate " + test::quote(kConfig) + " --out " + q("x") + " --shard two"),
                       {"--shard", "expected i/N"});
  test::expectCliError(test::mbmRun("generate " + test::quote(kConfig) + " --samples 4 --seed 3 --out " + q("s1") + " --shard 2/2"),
                       {"s1/shard.yaml", "holds shard 1/2", "not shard 2/2"});
  test::expectCliError(test::mbmRun("generate " + test::quote(kConfig) + " --samples 4 --seed 5 --out " + q("whole") +
                                    " --shard 2/2"),
                       {"holds a whole dataset"});
  fs::remove_all(tmp);
}

TEST(CliMerge, BenchmarkShardsMergeIntoTheRunsOfOneMachine) {
  const fs::path tmp = tempFolder("benchmark");
  generate(tmp / "d", 3, "");
  test::CliRun r = test::mbmRun(benchmarkArgs(tmp / "d") + " -j 2 --out " + test::quote(tmp / "whole"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (int i = 1; i <= 4; ++i) {  // 18 runs in 4 shards
    r = test::mbmRun(benchmarkArgs(tmp / "d") + " -j 1 --shard " + std::to_string(i) + "/4 --out " +
                     test::quote(tmp / ("b" + std::to_string(i))));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, ::testing::HasSubstr("shard " + std::to_string(i) + "/4"));
  }
  EXPECT_EQ(runsOf(tmp / "b2/results.db").size(), 5u);  // tasks 1, 5, 9, 13, 17
  const std::string merge = "merge " + test::quote(tmp / "merged") + " " + test::quote(tmp / "b1") + " " +
                            test::quote(tmp / "b2") + " " + test::quote(tmp / "b3") + " " + test::quote(tmp / "b4");
  r = test::mbmRun(merge);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("18 runs"));
  const auto whole = runsOf(tmp / "whole/results.db");
  ASSERT_EQ(whole.size(), 18u);
  EXPECT_EQ(runsOf(tmp / "merged/results.db"), whole);
  EXPECT_EQ(test::readFile(tmp / "merged/benchmark.json"), test::readFile(tmp / "whole/benchmark.json"));
  for (const char* log : {"logs/d_0001.log", "logs/d_0002.log", "logs/d_0003.log", "summary.csv"})
    EXPECT_TRUE(fs::exists(tmp / "merged" / log)) << log;
  // The merged database reads as any other: mbm report, and PlannerArena's views.
  r = test::mbmRun("report " + test::quote(tmp / "merged/results.db") + " --out " + test::quote(tmp / "report"));
  EXPECT_EQ(r.status, 0) << r.err;
  // Idempotent; and the refusals.
  r = test::mbmRun(merge);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(runsOf(tmp / "merged/results.db"), whole);
  const auto q = [&](const std::string& name) { return test::quote(tmp / name); };
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("b1") + " " + q("b2") + " " + q("b4")), {"shard(s) 3/4 missing"});
  r = test::mbmRun("benchmark " + test::quote(tmp / "d") + " --planners RRTConnect --runs 3 --timeout 20 --shard 3/4 --out " + q("other"));
  ASSERT_EQ(r.status, 0) << r.err;
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("b1") + " " + q("b2") + " " + q("other") + " " + q("b4")),
                       {"other/benchmark.json", "differs from", "do not merge"});
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("b1") + " " + q("whole")), {"whole/benchmark.json", "not a shard"});
  test::expectCliError(test::mbmRun("merge " + q("m") + " " + q("b1") + " " + q("d")), {"is a dataset shard"});
  test::expectCliError(test::mbmRun(benchmarkArgs(tmp / "d") + " --shard 2/4 --resume --out " + q("b1")),
                       {"b1/benchmark.json", "holds shard 1/4, not shard 2/4"});
  test::expectCliError(test::mbmRun("benchmark " + test::quote(tmp / "d") + " --planners RRTConnect --runs 3 --resume --out " + q("whole")),
                       {"whole/benchmark.json", "other settings"});
  fs::remove_all(tmp);
}

TEST(CliSlurm, WritesTheArrayAndMergeScripts) {
  const fs::path tmp = tempFolder("scripts");
  const test::CliRun r = test::mbmRun("slurm generate " + test::quote(kConfig) + " --samples 10 --seed 2 --out " +
                                      test::quote(tmp / "out") + " --array 4 --partition short --time 1:00:00 --mem 2G "
                                      "--cpus-per-task 2");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* part : {"#SBATCH --array=1-4", "#SBATCH --cpus-per-task=2", "#SBATCH --partition=short",
                           "#SBATCH --time=1:00:00", "#SBATCH --mem=2G", "#SBATCH --requeue", " generate ",
                           "--samples 10 --seed 2", "--shard \"$SLURM_ARRAY_TASK_ID/4\"", "-j \"${SLURM_CPUS_PER_TASK:-1}\""})
    EXPECT_THAT(r.out, ::testing::HasSubstr(part));
  EXPECT_EQ(test::readFile(tmp / "out.slurm/array.sbatch"), r.out);
  EXPECT_THAT(test::readFile(tmp / "out.slurm/merge.sbatch"),
              ::testing::HasSubstr(" merge " + (tmp / "out").string() + " " + (tmp / "out.slurm/shard-").string() + "*"));
  // Nothing ran yet: every shard pending, exit 1.
  const test::CliRun st = test::mbmRun("slurm status " + test::quote(tmp / "out"));
  EXPECT_EQ(st.status, 1) << st.err;
  EXPECT_THAT(st.out, ::testing::HasSubstr("0 of 4 shards done; merge not done"));
  EXPECT_THAT(st.out, ::testing::HasSubstr("not started: 1,2,3,4"));
  // The scripts run without Slurm too (as Slurm would run them): task 2, then its progress.
  const test::CliRun task = test::shellRun("SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=1 bash " +
                                           test::quote(tmp / "out.slurm/array.sbatch") + " >/dev/null");
  ASSERT_EQ(task.status, 0) << task.err;
  const test::CliRun st2 = test::mbmRun("slurm status " + test::quote(tmp / "out.slurm"));
  EXPECT_THAT(st2.out, ::testing::HasSubstr("      2  done       3/3"));  // problems 2, 6, 10
  // Bad input: one line, exit 2.
  test::expectCliError(test::mbmRun("slurm generate " + test::quote(kConfig) + " --out " + test::quote(tmp / "x") +
                                    " --array 2 --shard 1/2"),
                       {"--shard", "set by mbm slurm itself"});
  test::expectCliError(test::mbmRun("slurm generate " + test::quote(tmp / "no_such.yaml") + " --out " +
                                    test::quote(tmp / "x") + " --array 2"),
                       {"no_such.yaml", "no such problem config"});
  test::expectCliError(test::mbmRun("slurm generate " + test::quote(kConfig) + " --out " + test::quote(tmp / "x") +
                                    " --array 0"),
                       {"--array", "from 1 to"});
  test::expectCliError(test::shellRun("PATH=/nonexistent '" + test::cliPath().string() + "' slurm generate " +
                                      test::quote(kConfig) + " --out " + test::quote(tmp / "x") + " --array 2 --submit"),
                       {"sbatch", "not found on PATH"});
  test::expectCliError(test::mbmRun("slurm status " + test::quote(tmp)), {"no slurm.json"});
  fs::remove_all(tmp);
}

// The real thing: a one-node Slurm on this machine, a sharded generation and a sharded benchmark
// submitted with mbm slurm --submit, the merge job after the array; the merged outputs equal the
// local runs.
class RealSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::haveCommand("slurmctld") || !test::haveCommand("munged"))
      GTEST_SKIP() << "slurm-wlm and munge are not installed (scripts/install-deps.sh installs them)";
    if (::geteuid() != 0) GTEST_SKIP() << "the one-node cluster runs its daemons as root (CI does)";
    dir_ = tempFolder("slurm");
    const test::CliRun r = test::shellRun("MBM_SLURM_PORT=" + std::to_string(17000 + ::getpid() % 1000 * 2) + " " +
                                          test::quote(test::sourceDir() / "scripts/slurm-cluster.sh") + " start " +
                                          test::quote(dir_ / "cluster"));
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    started_ = true;
    conf_ = "SLURM_CONF=" + test::quote(dir_ / "cluster/slurm.conf") + " ";
  }
  void TearDown() override {
    if (started_)
      test::shellRun(test::quote(test::sourceDir() / "scripts/slurm-cluster.sh") + " stop " + test::quote(dir_ / "cluster"));
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  // mbm under this cluster's SLURM_CONF.
  test::CliRun mbm(const std::string& args) {
    return test::shellRun(conf_ + "MBM_PACKAGE_PATH=" + test::quote(test::sharedDir() / "packages") + " " +
                          test::quote(test::cliPath()) + " " + args);
  }
  // Waits for `mbm slurm status` to say every shard and the merge are done.
  void waitFor(const fs::path& out) {
    const auto t0 = std::chrono::steady_clock::now();
    test::CliRun st;
    while (std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(300 * test::kSlowdown)) {
      st = mbm("slurm status " + test::quote(out));
      if (st.status == 0) return;
      if (st.out.find("failed") != std::string::npos && st.out.find("failed shards") != std::string::npos) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    ADD_FAILURE() << "the job did not finish: " << st.out << st.err << "\n" << test::readFile(dir_ / "cluster/log/slurmctld.log");
  }
  fs::path dir_;
  bool started_ = false;
  std::string conf_;
};

TEST_F(RealSlurm, ShardedGenerationAndBenchmarkMergeIntoTheLocalRuns) {
  generate(dir_ / "local", 6, "-j 2");
  test::CliRun r = mbm("slurm generate " + test::quote(kConfig) + " --samples 6 --seed 3 --out " + test::quote(dir_ / "gen") +
                       " --array 3 --submit");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("submitted array job"));
  waitFor(dir_ / "gen");
  EXPECT_EQ(test::folderBytes(dir_ / "gen"), test::folderBytes(dir_ / "local"));
  EXPECT_THAT(test::readFile(dir_ / "gen.slurm/logs/merge.log"), ::testing::HasSubstr("3 shards merged"));

  r = mbm(benchmarkArgs(dir_ / "local") + " -j 2 --out " + test::quote(dir_ / "bench_local"));
  ASSERT_EQ(r.status, 0) << r.err;
  r = mbm("slurm " + benchmarkArgs(dir_ / "local") + " --out " + test::quote(dir_ / "bench") + " --array 4 --submit");
  ASSERT_EQ(r.status, 0) << r.err;
  waitFor(dir_ / "bench");
  const auto local = runsOf(dir_ / "bench_local/results.db");
  ASSERT_EQ(local.size(), 36u);
  EXPECT_EQ(runsOf(dir_ / "bench/results.db"), local);
  const test::CliRun st = mbm("slurm status " + test::quote(dir_ / "bench"));
  EXPECT_THAT(st.out, ::testing::HasSubstr("4 of 4 shards done; merge done"));

  // A submission Slurm refuses: its message, one line, exit 2.
  test::expectCliError(mbm("slurm generate " + test::quote(kConfig) + " --out " + test::quote(dir_ / "x") +
                           " --array 2 --partition no_such_partition --submit"),
                       {"sbatch refused the job", "partition"});
}

}  // namespace
}  // namespace mbm
