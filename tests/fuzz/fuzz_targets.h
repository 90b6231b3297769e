// What each libFuzzer harness parses, by name: shared by the harnesses (fuzz_NAME.cpp) and the
// regression test that replays every finding kept in tests/data/fuzz/NAME/.
#pragma once

#include "fuzz_common.h"

#include <mbm/benchmark_results.h>
#include <mbm/generator.h>
#include <mbm/octomap_msg.h>
#include <mbm/planning.h>
#include <mbm/problem_config.h>
#include <mbm/report.h>
#include <mbm/request.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>
#include <mbm/scene_sampler.h>
#include <mbm/sensing.h>
#include <mbm/yaml.h>

#include <functional>
#include <map>

namespace mbm::fuzz {

using Target = std::function<void(const std::uint8_t*, std::size_t)>;

/// A results database, read as `mbm report` reads it, then as `mbm benchmark --resume` does:
/// the experiment of the seed's benchmark (`d/0001`, a one-problem dataset folder `d`) found
/// or added, its runs looked up and loaded, the per-planner tallies the CLI prints.
inline void readResultsAsReportsAndResumeDo(const std::uint8_t* d, std::size_t n) {
  const auto file = asFile(d, n, ".db");
  try {
    readResults(file);
  } catch (const InputError&) {
  }
  ResultsDatabase db(file);
  ExperimentRecord e;
  e.name = "d/0001";
  e.run_count = 2;
  e.time_limit = 1.0;
  const int id = db.addExperiment(e);
  for (int k = 0; k < 2; ++k) db.hasRun(id, "RRTConnect", k);
  db.loadRuns(id);
  db.plannerTallies();
  db.runCount();
}

/// The OctoMap message's data field (world.octomap.octomap.data), as a sensed scene holds it.
/// The first byte chooses the form: bit 0 set, octomap's binary stream (else the full one with
/// log-odds); bit 1 set, the rest is the zlib-compressed stream, given as its hex (the form mbm
/// and robowflex write), else the rest is the stream itself, given as a list of bytes (a ROS
/// message dump).
inline void decodeOctomapMessage(const std::uint8_t* d, std::size_t n) {
  if (n == 0) return;
  const bool binary = d[0] & 1u, hex = d[0] & 2u;
  YAML::Node data;
  if (hex) {
    static const char* digits = "0123456789abcdef";
    std::string text;
    text.reserve(2 * (n - 1));
    for (std::size_t i = 1; i < n; ++i) {
      text += digits[d[i] >> 4];
      text += digits[d[i] & 15u];
    }
    data = YAML::Node(text);
  } else {
    data = YAML::Node(YAML::NodeType::Sequence);
    for (std::size_t i = 1; i < n; ++i) data.push_back(static_cast<int>(static_cast<std::int8_t>(d[i])));
  }
  decodeOctomapData(Yaml(data, "fuzz_scene.yaml", "world.octomap.octomap.data"), 0.05, binary);
}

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
      {"results", readResultsAsReportsAndResumeDo},
      {"octomap", decodeOctomapMessage},
      {"pcd", [](const std::uint8_t* d, std::size_t n) { readPcd(asFile(d, n, ".pcd")); }},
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
