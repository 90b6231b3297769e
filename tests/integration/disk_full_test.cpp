// Full disks and read-only places (issue 18): a small tmpfs mounted by the test fills up under
// mbm generate, then is remounted read-only. Each write that cannot happen gives one clear
// error naming the file, exit 2; every file written before is intact, every problem in the
// folder is complete, and the run continues where it stopped once there is room. Needs root
// (mount); skipped with a message otherwise.
#include "cli_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <sys/mount.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using test::folderBytes;
using test::mbmRun;
using test::quote;

class DiskFull : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs";
    base_ = fs::temp_directory_path() / ("mbm_disk_" + std::to_string(::getpid()));
    mnt_ = base_ / "mnt";
    fs::create_directories(mnt_);
    ASSERT_EQ(::mount("tmpfs", mnt_.c_str(), "tmpfs", 0, "size=200k"), 0) << "mount tmpfs: " << std::strerror(errno);
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount(mnt_.c_str());
    if (!base_.empty()) fs::remove_all(base_);
  }
  void remount(unsigned long flags, const char* options) {
    ASSERT_EQ(::mount("tmpfs", mnt_.c_str(), "tmpfs", MS_REMOUNT | flags, options), 0) << std::strerror(errno);
  }
  std::string generate(const fs::path& out, int samples) const {
    return "generate " + quote(test::sourceDir() / "configs/problems/box_panda.yaml") + " --out " + quote(out) +
           " --samples " + std::to_string(samples) + " --seed 7 -j 2";
  }
  fs::path base_, mnt_;
  bool mounted_ = false;
};

TEST_F(DiskFull, GenerateOntoAFullDiskStopsCleanlyAndContinues) {
  const fs::path reference = base_ / "reference";
  ASSERT_EQ(mbmRun(generate(reference, 40)).status, 0);
  const auto expected = folderBytes(reference);

  const fs::path out = mnt_ / "d";
  test::expectCliError(mbmRun(generate(out, 40)), {out.string().c_str(), "write failed (disk full?)"});
  auto written = folderBytes(out);
  ASSERT_FALSE(written.empty());
  ASSERT_LT(written.size(), expected.size());  // it did fill up
  int problems = 0;
  for (const auto& [name, bytes] : written) {
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
    ASSERT_TRUE(expected.count(name)) << name;
    EXPECT_EQ(bytes, expected.at(name)) << name << " differs from the uninterrupted run's";
    // Whole problems only: a scene with its request and path, or none of them.
    if (name.rfind("scene", 0) == 0) {
      ++problems;
      const std::string n = name.substr(5, 4);
      EXPECT_TRUE(written.count("request" + n + ".yaml")) << name << " without its request";
      EXPECT_TRUE(written.count("path" + n + ".yaml")) << name << " without its path";
    }
  }
  EXPECT_GT(problems, 0);
  // Read-only: one error naming the file, nothing changed.
  remount(MS_RDONLY, "size=200k");
  test::expectCliError(mbmRun(generate(out, 40)), {out.string().c_str(), "read-only"});
  test::expectCliError(mbmRun("benchmark " + quote(reference) + " --planners RRTConnect --runs 1 --out " +
                              quote(mnt_ / "bench")),
                       {(mnt_ / "bench").string().c_str(), "Read-only file system"});
  test::expectCliError(mbmRun("render " + quote(reference) + " --out " + quote(mnt_ / "x.png")),
                       {(mnt_ / "x.png").string().c_str(), "read-only"});
  EXPECT_EQ(folderBytes(out), written);
  // Room again: the same command finishes the dataset as if nothing had happened.
  remount(0, "size=8m");
  const test::CliRun done = mbmRun(generate(out, 40));
  ASSERT_EQ(done.status, 0) << done.err;
  EXPECT_EQ(folderBytes(out), expected);
}

TEST_F(DiskFull, ReportIntoAReadOnlyPlaceIsAnError) {
  const fs::path data = base_ / "data";
  ASSERT_EQ(mbmRun(generate(data, 2)).status, 0);
  ASSERT_EQ(mbmRun("benchmark " + quote(data) + " --planners RRTConnect --runs 2 --out " + quote(base_ / "b")).status, 0);
  remount(MS_RDONLY, "size=200k");
  test::expectCliError(mbmRun("report " + quote(base_ / "b" / "results.db") + " --out " + quote(mnt_ / "report")),
                       {(mnt_ / "report").string().c_str(), "Read-only file system"});
}

}  // namespace
}  // namespace mbm
