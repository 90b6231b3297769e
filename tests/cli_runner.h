// Helpers for tests that run the mbm executable: run a command capturing stdout, stderr and
// the exit status; check the one-line error contract; the real robot of a ../shared dataset.
#pragma once

#include "fixture.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

namespace mbm::test {

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs a shell command, capturing stdout, stderr and the exit status.
inline CliRun shellRun(const std::string& command) {
  static int counter = 0;
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() /
      ("mbm_cli_err_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  CliRun r;
  FILE* p = popen((command + " 2>'" + err_file.string() + "'").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  std::filesystem::remove(err_file);
  return r;
}

/// Runs mbm with `args` (shell-quoted) and MBM_PACKAGE_PATH=../shared/packages.
inline CliRun mbmRun(const std::string& args) {
  return shellRun("MBM_PACKAGE_PATH='" + (sharedDir() / "packages").string() + "' '" + cliPath().string() + "' " +
                  args);
}

inline std::string quote(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// Whether a program is on PATH.
inline bool haveCommand(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

/// A whole file as text ("" when absent).
inline std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Exactly one line on stderr starting "mbm: error:" (warnings may come first), containing
/// every part, and exit status 2.
inline void expectCliError(const CliRun& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.status, 2) << r.err;
  std::size_t errors = 0, pos = 0;
  while ((pos = r.err.find("mbm: error:", pos)) != std::string::npos) ++errors, ++pos;
  ASSERT_EQ(errors, 1u) << r.err;
  const std::string last = r.err.substr(r.err.rfind("mbm: error:"));
  EXPECT_EQ(last.find('\n'), last.size() - 1) << "one line: " << last;
  for (const std::string& p : parts) EXPECT_THAT(last, ::testing::HasSubstr(p));
}

inline void expectCliError(const CliRun& r, std::initializer_list<const char*> parts) {
  expectCliError(r, std::vector<std::string>(parts.begin(), parts.end()));
}

/// Every regular file of a folder (and its subfolders) by relative path, with its bytes.
inline std::map<std::string, std::string> folderBytes(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[std::filesystem::relative(e.path(), dir).string()] = readFile(e.path());
  return out;
}

/// The real robot description of a ../shared/problems dataset, by the robot in its name.
inline std::string robotFor(const std::string& dataset) {
  const std::filesystem::path s = sharedDir();
  if (dataset.find("fetch") != std::string::npos)
    return (s / "packages/motion_bench_maker/configs/robots/fetch.yaml").string();
  if (dataset.find("ur5") != std::string::npos) return (s / "robots/ur5.yaml").string();
  if (dataset.find("baxter") != std::string::npos) return (s / "robots/baxter.yaml").string();
  return (s / "packages/motion_bench_maker/configs/robots/panda.yaml").string();
}

}  // namespace mbm::test
