// Helpers shared by the tests: where test data and ../shared live, and error matchers.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/robot_model.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace mbm::test {

/// How much slower code runs in this build: 1, or 10 under the sanitizers (MBM_SANITIZE,
/// MBM_SANITIZE_THREAD). Tests that give work a time budget (a planner's timeout, a wait)
/// scale it by this; nothing asserts a speed.
#ifdef MBM_SANITIZED
inline constexpr double kSlowdown = 10.0;
#else
inline constexpr double kSlowdown = 1.0;
#endif

/// tests/data in the source tree.
inline std::filesystem::path dataDir() { return MBM_TEST_DATA_DIR; }

/// The project's source root.
inline std::filesystem::path sourceDir() { return MBM_SOURCE_DIR; }

/// ../shared beside the project (the real robots and the original's problems), or $MBM_SHARED.
inline std::filesystem::path sharedDir() {
  if (const char* env = std::getenv("MBM_SHARED"); env && *env) return env;
  return sourceDir().parent_path() / "shared";
}

/// True when ../shared is present; tests that need it call MBM_REQUIRE_SHARED() first.
inline bool haveShared() { return std::filesystem::exists(sharedDir() / "packages"); }

/// A resolver that finds package:// URIs in ../shared/packages.
inline ResourceResolver sharedResolver() {
  ResourceResolver r;
  r.addSearchPath(sharedDir() / "packages");
  return r;
}

/// The real Panda of ../shared (the original's description, its meshes through package://),
/// loaded without the fitting's warnings; call MBM_REQUIRE_SHARED() first.
inline RobotModelPtr loadRealPanda() {
  setWarningsEnabled(false);
  RobotModelPtr model =
      loadRobot((sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml").string(), sharedResolver(), false);
  setWarningsEnabled(true);
  return model;
}

/// Path of the built mbm executable.
inline std::filesystem::path cliPath() { return MBM_CLI_PATH; }

}  // namespace mbm::test

#define MBM_REQUIRE_SHARED()                                                          \
  do {                                                                                \
    if (!::mbm::test::haveShared())                                                   \
      GTEST_SKIP() << "../shared is absent (" << ::mbm::test::sharedDir() << ")";  \
  } while (0)

/// Expects `statement` to throw mbm::InputError whose message contains every substring given.
#define EXPECT_INPUT_ERROR(statement, ...)                                              \
  do {                                                                                  \
    try {                                                                               \
      statement;                                                                        \
      ADD_FAILURE() << "expected mbm::InputError from " #statement;                    \
    } catch (const ::mbm::InputError& e) {                                              \
      for (const char* part : {__VA_ARGS__})                                            \
        EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr(part));                 \
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";     \
    }                                                                                   \
  } while (0)
