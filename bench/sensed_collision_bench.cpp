// Time per collision check of the built-in Panda against the built-in box scene
// (assets/scenes/box.yaml) and against the same scene sensed (configs/scenes/box/sensors.yaml:
// 9 depth views, 2.5 cm OctoMap; the scene's objects replaced by the map, as `mbm sense`
// writes scene_sensedNNNN.yaml), for mbm and for the FCL baseline (fcl_checker.h: FCL's
// OcTree against the same octomap::OcTree, as MoveIt's FCL plugin checks octomaps). Issue 14:
// sensed ≤ 3× geometric, FCL ≥ 10× mbm on the sensed scene; see docs/PERFORMANCE.md.
//
//   ./build/bench/sensed_collision_bench                # all cases, then Sensed/Ratios
//   ./build/bench/sensed_collision_bench --benchmark_repetitions=3
//
// Each case checks the same 10 000 states (seed 2; panda_arm uniform within its limits, the
// fingers at the scene's robot_state) kPasses times over, every check timed on its own
// (check_timing.h), forward kinematics included. Two kinds of check: World (robot against the
// world only, check_self off: the part the octomap changes) and Full (self and world, stopping
// at the first hit, as a planner's state validity check). Cases per kind:
//   MbmGeometric      mbm, the box's boxes and cylinder (primitive fast path)
//   MbmSensed         mbm, the octomap (primitive fast path, voxel_map.h)
//   MbmSensedGeneral  mbm, the octomap, primitive_fast_path off (reference)
//   FclSensed         FCL, the octomap as an fcl::OcTree
//   FclGeometric      FCL, the box's primitives (reference)
// RealPanda/* repeat MbmGeometric, MbmSensed and FclSensed (Full) with the real Panda's meshes
// from ../shared (2 000 states once; skipped without it). Sensed/Ratios divides the figures of
// the cases run before it (with repetitions, each case's best); a summary table of those
// figures and the ratios against the targets follows the benchmark's own output.
#include "bench_common.h"
#include "check_timing.h"
#include "fcl_checker.h"
#include "random_states.h"

#include <benchmark/benchmark.h>

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/paths.h>
#include <mbm/render.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>
#include <mbm/sensing.h>

#include <octomap/OcTree.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace mbm {
namespace {

constexpr std::uint64_t kSeed = 2;
constexpr std::size_t kStates = 10000;
constexpr std::size_t kPasses = 3;
constexpr std::size_t kRealStates = 2000;
const char* const kScene = "assets/scenes/box.yaml";
const char* const kSensors = "configs/scenes/box/sensors.yaml";
const char* const kRealPanda = "packages/motion_bench_maker/configs/robots/panda.yaml";
const char* const kGroup = "panda_arm";

/// The geometric box scene and its sensed version (sensed once, on first use).
struct Scenes {
  PlanningScene geometric;
  PlanningScene sensed;
  std::size_t occupied = 0;
  double resolution = 0.0;
  double sense_seconds = 0.0;
};

const Scenes& scenes() {
  static const Scenes s = [] {
    Scenes out;
    const fs::path src = MBM_SOURCE_DIR;
    const ResourceResolver resolver = ResourceResolver::fromEnvironment();
    out.geometric = loadPlanningScene(src / kScene, resolver);
    const SensorsConfig sensors = loadSensorsConfig(src / kSensors, resolver);
    auto context = OffscreenContext::create();
    Renderer renderer(context->procLoader());
    const auto t0 = std::chrono::steady_clock::now();
    const SensedScene sensed = senseScene(renderer, sensors, out.geometric);
    out.sense_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.sensed = sensedPlanningScene(out.geometric, sensed);
    out.occupied = sensed.occupied;
    out.resolution = sensors.resolution;
    return out;
  }();
  return s;
}

/// A robot with its pre-drawn states.
struct Robot {
  std::string error;  // why unavailable; empty when loaded
  RobotModelPtr model;
  std::vector<VecX> states;
};

Robot loadRobotCase(const std::string& robot, const ResourceResolver& resolver, std::size_t n) {
  Robot r;
  try {
    r.model = loadRobot(robot, resolver);
    KinematicState state(r.model);
    state.setToDefault();
    state.apply(scenes().geometric.robot_state, "scene robot_state");
    Rng rng(kSeed);
    r.states = bench::randomGroupStates(state, r.model->group(kGroup), rng, n);
  } catch (const std::exception& e) {
    r.error = e.what();
    r.model = nullptr;
  }
  return r;
}

const Robot& builtinPanda() {
  static const Robot r = loadRobotCase("panda", ResourceResolver::fromEnvironment(), kStates);
  return r;
}

const Robot& realPanda() {
  static const Robot r = [] {
    const fs::path shared = bench::sharedDir();
    if (!fs::exists(shared / "packages")) {
      Robot none;
      none.error = "../shared is absent (" + shared.string() + "); set MBM_SHARED";
      return none;
    }
    ResourceResolver resolver;
    resolver.addSearchPath(shared / "packages");
    return loadRobotCase((shared / kRealPanda).string(), resolver, kRealStates);
  }();
  return r;
}

enum class Checker { Mbm, MbmGeneral, Fcl };

/// Times one checker on one scene; `self` turns the robot's self check on (Full) or off (World).
void checkCase(benchmark::State& st, const std::string& name, const Robot& robot, bool sensed, Checker checker,
               bool self) {
  if (!robot.error.empty()) {
    st.SkipWithError(robot.error.c_str());
    return;
  }
  const PlanningScene& scene = sensed ? scenes().sensed : scenes().geometric;
  if (checker == Checker::Fcl) {
    FclOptions options;
    options.check_self = self;
    FclChecker fcl(robot.model, scene, options);
    st.counters["robot_objects"] = static_cast<double>(fcl.robotObjectCount());
    st.counters["world_objects"] = static_cast<double>(fcl.worldObjectCount());
    bench::timeChecks(st, name, robot.model, robot.states, [&](KinematicState& s) { return fcl.isValid(s); });
    return;
  }
  CollisionOptions options;
  options.check_self = self;
  options.primitive_fast_path = checker == Checker::Mbm;
  const auto world = CollisionWorld::create(robot.model, scene, options);
  st.counters["fast_path"] = world->usesPrimitivePath() ? 1 : 0;
  if (sensed) st.counters["voxels"] = static_cast<double>(world->octomapVoxels());
  CollisionContext ctx(world);
  bench::timeChecks(st, name, robot.model, robot.states, [&](KinematicState& s) { return ctx.isValid(s); });
}

void ratios(benchmark::State& st) {
  const auto& f = bench::figures();
  for (const char* kind : {"World", "Full"})
    for (const char* n : {"MbmGeometric", "MbmSensed", "FclSensed"}) {
      const std::string name = std::string(kind) + "/" + n;
      if (!f.count(name)) {
        const std::string msg = "Sensed/" + name + " did not run; ratios need it";
        st.SkipWithError(msg.c_str());
        return;
      }
    }
  for (auto _ : st) benchmark::DoNotOptimize(f.size());
  auto put = [&](const std::string& label, const std::string& a, const std::string& b) {
    const bench::Figures& x = f.at(a);
    const bench::Figures& y = f.at(b);
    st.counters[label + "_mean"] = x.mean_ns / y.mean_ns;
    st.counters[label + "_median"] = x.median_ns / y.median_ns;
    if (x.free_mean_ns > 0 && y.free_mean_ns > 0) st.counters[label + "_free_mean"] = x.free_mean_ns / y.free_mean_ns;
  };
  for (const std::string kind : {"World", "Full"}) {
    put(kind + "_sensed_over_geometric", kind + "/MbmSensed", kind + "/MbmGeometric");
    put(kind + "_fcl_over_mbm_sensed", kind + "/FclSensed", kind + "/MbmSensed");
    if (f.count(kind + "/MbmSensedGeneral"))
      put(kind + "_general_over_fast_sensed", kind + "/MbmSensedGeneral", kind + "/MbmSensed");
    if (f.count(kind + "/FclGeometric"))
      put(kind + "_fcl_sensed_over_fcl_geometric", kind + "/FclSensed", kind + "/FclGeometric");
  }
  if (f.count("RealPanda/MbmSensed") && f.count("RealPanda/MbmGeometric") && f.count("RealPanda/FclSensed")) {
    put("Real_sensed_over_geometric", "RealPanda/MbmSensed", "RealPanda/MbmGeometric");
    put("Real_fcl_over_mbm_sensed", "RealPanda/FclSensed", "RealPanda/MbmSensed");
  }
}

void registerAll() {
  const auto panda = static_cast<benchmark::IterationCount>(kStates * kPasses);
  const auto real = static_cast<benchmark::IterationCount>(kRealStates);
  struct Spec {
    const char* name;
    bool sensed;
    Checker checker;
  };
  const Spec specs[] = {{"MbmGeometric", false, Checker::Mbm},
                        {"MbmSensed", true, Checker::Mbm},
                        {"MbmSensedGeneral", true, Checker::MbmGeneral},
                        {"FclSensed", true, Checker::Fcl},
                        {"FclGeometric", false, Checker::Fcl}};
  for (const bool self : {false, true})
    for (const Spec& s : specs) {
      const std::string name = std::string(self ? "Full/" : "World/") + s.name;
      benchmark::RegisterBenchmark(("Sensed/" + name).c_str(), [=](benchmark::State& st) {
        checkCase(st, name, builtinPanda(), s.sensed, s.checker, self);
      })->Iterations(panda);
    }
  for (const Spec& s : specs) {
    if (s.checker == Checker::MbmGeneral || std::string(s.name) == "FclGeometric") continue;
    const std::string name = std::string("RealPanda/") + s.name;
    benchmark::RegisterBenchmark(("Sensed/" + name).c_str(), [=](benchmark::State& st) {
      checkCase(st, name, realPanda(), s.sensed, s.checker, true);
    })->Iterations(real);
  }
  benchmark::RegisterBenchmark("Sensed/Ratios", ratios)->Iterations(1);
}

/// The figures the ratios use (each case's best repetition), as a table, and the two targets.
void printSummary() {
  const auto& f = bench::figures();
  if (f.empty()) return;
  std::printf("\nbest repetition per case (us): mean / median / p90 / free mean / free states\n");
  for (const auto& [name, x] : f)
    std::printf("  %-24s %8.3f %8.3f %8.3f %8.3f %6.1f %%\n", name.c_str(), x.mean_ns * 1e-3, x.median_ns * 1e-3,
                x.p90_ns * 1e-3, x.free_mean_ns * 1e-3, 100 * x.valid_frac);
  auto ratio = [&](const char* what, const std::string& a, const std::string& b, const char* target) {
    if (!f.count(a) || !f.count(b)) return;
    const bench::Figures &x = f.at(a), &y = f.at(b);
    std::printf("  %-40s mean %6.2f  median %6.2f  free mean %6.2f  (target %s)\n", what, x.mean_ns / y.mean_ns,
                x.median_ns / y.median_ns, x.free_mean_ns / y.free_mean_ns, target);
  };
  ratio("World: mbm sensed / geometric", "World/MbmSensed", "World/MbmGeometric", "<= 3");
  ratio("Full:  mbm sensed / geometric", "Full/MbmSensed", "Full/MbmGeometric", "<= 3");
  ratio("World: FCL sensed / mbm sensed", "World/FclSensed", "World/MbmSensed", ">= 10");
  ratio("Full:  FCL sensed / mbm sensed", "Full/FclSensed", "Full/MbmSensed", ">= 10");
  ratio("Real Panda: mbm sensed / geometric", "RealPanda/MbmSensed", "RealPanda/MbmGeometric", "<= 3");
  ratio("Real Panda: FCL sensed / mbm sensed", "RealPanda/FclSensed", "RealPanda/MbmSensed", ">= 10");
}

}  // namespace
}  // namespace mbm

int main(int argc, char** argv) {
  if (!mbm::bench::start(&argc, argv)) return 1;
  const mbm::Scenes& s = mbm::scenes();  // sensed before any timing
  char sensed[160];
  std::snprintf(sensed, sizeof(sensed), "%s sensed with %s: %zu occupied cells of %.3f m in %.2f s", mbm::kScene,
                mbm::kSensors, s.occupied, s.resolution, s.sense_seconds);
  benchmark::AddCustomContext("scene", sensed);
  benchmark::AddCustomContext("group", mbm::kGroup);
  benchmark::AddCustomContext("seed", std::to_string(mbm::kSeed));
  benchmark::AddCustomContext("states", std::to_string(mbm::kStates) + " x " + std::to_string(mbm::kPasses) +
                                            " passes (RealPanda: " + std::to_string(mbm::kRealStates) + " once)");
  mbm::registerAll();
  benchmark::RunSpecifiedBenchmarks();
  mbm::printSummary();
  benchmark::Shutdown();
  return 0;
}
