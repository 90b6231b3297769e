// What each libFuzzer harness parses, by name: shared by the harnesses (fuzz_NAME.cpp) and the
// regression test that replays every finding kept in tests/data/fuzz/NAME/.
#pragma once

#include "fuzz_common.h"

#include <mbm/generator.h>
#include <mbm/planning.h>
#include <mbm/problem_config.h>
#include <mbm/report.h>
#include <mbm/request.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>
#include <mbm/scene_sampler.h>
#include <mbm/sensing.h>

#include <functional>
#include <map>

namespace mbm::fuzz {

using Target = std::function<void(const std::uint8_t*, std::size_t)>;

/// Every harness's parser; each may throw InputError for bad input and nothing else.
inline const std::map<std::string, Target>& targets() {
  static const std::map<std::string, Target> t = {
      {"scene", [](const std::uint8_t* d, std::size_t n) { parsePlanningScene(asText(d, n), "fuzz_scene.yaml", resolver()); }},
      {"request",
       [](const std::uint8_t* d, std::size_t n) { parseMotionPlanRequest(asText(d, n), "fuzz_request.yaml", resolver()); }},
      {"robot_description",
       [](const std::uint8_t* d, std::size_t n) { loadRobotDescription(asFile(d, n, ".yaml"), resolver()); }},
      {"urdf",  // the URDF, then a NUL byte and the SRDF
       [](const std::uint8_t* d, std::size_t n) {
         const std::string text = asText(d, n);
         const auto nul = text.find('\0');
         RobotModel::fromStrings(text.substr(0, nul), nul == std::string::npos ? std::string() : text.substr(nul + 1),
                                 resolver(), "fuzz.urdf");
       }},
      {"problem_config", [](const std::uint8_t* d, std::size_t n) { loadProblemConfig(asFile(d, n, ".yaml"), resolver()); }},
      {"variation", [](const std::uint8_t* d, std::size_t n) { loadVariations(asFile(d, n, ".yaml")); }},
      {"queries", [](const std::uint8_t* d, std::size_t n) { loadQueries(asFile(d, n, ".yaml")); }},
      {"sensors", [](const std::uint8_t* d, std::size_t n) { loadSensorsConfig(asFile(d, n, ".yaml"), resolver()); }},
      {"ompl_planning", [](const std::uint8_t* d, std::size_t n) { PlannerRegistry::fromYaml(asFile(d, n, ".yaml")); }},
      {"trajectory", [](const std::uint8_t* d, std::size_t n) { loadTrajectory(asFile(d, n, ".yaml")); }},
      {"results", [](const std::uint8_t* d, std::size_t n) { readResults(asFile(d, n, ".db")); }},
  };
  return t;
}

}  // namespace mbm::fuzz

/// A harness: `MBM_FUZZ_HARNESS(scene)` in fuzz_scene.cpp.
#define MBM_FUZZ_HARNESS(NAME)                                                          \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {   \
    static const mbm::fuzz::Target& target = mbm::fuzz::targets().at(#NAME);            \
    return mbm::fuzz::run([&] { target(data, size); });                                 \
  }
