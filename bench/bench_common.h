// Small helpers shared by the benchmark programs: where ../shared is, and machine facts for
// the figures' context.
#pragma once

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace mbm::bench {

/// ../shared beside the source tree, or $MBM_SHARED.
inline std::filesystem::path sharedDir() {
  if (const char* env = std::getenv("MBM_SHARED"); env && *env) return env;
  return std::filesystem::path(MBM_SOURCE_DIR).parent_path() / "shared";
}

/// The CPU model from /proc/cpuinfo ("unknown" elsewhere).
inline std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

inline std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return name;
}

/// The context lines every benchmark program records: mbm's version, revision and build type
/// (compile definitions from bench/CMakeLists.txt), the host and the CPU.
inline void addCommonContext() {
  benchmark::AddCustomContext("mbm_version", MBM_VERSION);
  benchmark::AddCustomContext("mbm_git_revision", MBM_GIT_REVISION);
  benchmark::AddCustomContext("mbm_build_type", MBM_BUILD_TYPE);
  benchmark::AddCustomContext("host", hostName());
  benchmark::AddCustomContext("cpu_model", cpuModel());
}

/// Google Benchmark's start-up and the common context lines; false (exit with status 1) when
/// the command line holds arguments it does not know.
inline bool start(int* argc, char** argv) {
  benchmark::Initialize(argc, argv);
  if (benchmark::ReportUnrecognizedArguments(*argc, argv)) return false;
  addCommonContext();
  return true;
}

}  // namespace mbm::bench
