// Time per full collision check (forward kinematics included) of the Panda at random states
// in box_panda/scene0001, for mbm's Bullet checker and the FCL baseline (fcl_checker.h), with
// the real Panda meshes and with mbm's built-in primitive Panda; see docs/PERFORMANCE.md.
//
//   ./build/bench/collision_bench                       # all cases, then the ratios
//   ./build/bench/collision_bench --benchmark_repetitions=3
//
// Each case checks the same 10 000 pre-drawn states (fixed seed; panda_arm uniform within its
// limits, the other joints at the scene's robot_state) five times over, timing every check;
// counters give the mean, median, 90th percentile and maximum per check, the mean over the checks that
// found the state free (those test every pair) and the share of free states. Fetch (box_fetch,
// arm_with_torso) and UR5 (box_ur5, manipulator) cases check 2 000 states once, for reference.
// BulletMesh is mbm's check as a user gets it (isValid: the sphere layer in front of the exact
// check for a mesh robot); BulletMeshExact the same without the layer (--no-spheres).
// BulletPrimitive takes the primitive fast path (primitive_path.h); BulletPrimitiveGeneral
// checks the same with it turned off. SpheresMesh and SpheresPrimitive check the same states
// in batches (validStates: four at a time through the layer), SphereKernel times the layer's
// kernel alone on the free states, and parts of it. Collision/Kinematics times forward kinematics alone
// (built-in Panda), the part every check shares. The last case, Collision/Ratios, divides the figures of the cases run before it
// (with repetitions, each case's best). Needs
// ../shared (or $MBM_SHARED); the cases skip with a message without it.
#include "bench_common.h"
#include "check_timing.h"
#include "fcl_checker.h"
#include "random_states.h"
#include "sphere_layer.h"
#include "world_impl.h"

#include <benchmark/benchmark.h>

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/paths.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace mbm {
namespace {

constexpr std::uint64_t kSeed = 2;
constexpr std::size_t kStates = 10000;
constexpr std::size_t kPasses = 5;  // each Panda case checks every state this many times
const char* const kScene = "problems/box_panda/scene0001.yaml";
const char* const kRealPanda = "packages/motion_bench_maker/configs/robots/panda.yaml";
const char* const kGroup = "panda_arm";
// Reference cases with the other real robots (fewer states: the UR5's meshes are slow).
constexpr std::size_t kOtherStates = 2000;
const char* const kFetch = "packages/motion_bench_maker/configs/robots/fetch.yaml";
const char* const kFetchScene = "problems/box_fetch/scene0001.yaml";
const char* const kUr5 = "robots/ur5.yaml";
const char* const kUr5Scene = "problems/box_ur5/scene0001.yaml";

using bench::sharedDir;

/// One robot in a scene with its pre-drawn states.
struct RobotCase {
  std::string error;  // why this case is unavailable; empty when loaded
  RobotModelPtr model;
  PlanningScene scene;
  std::vector<VecX> states;
  CollisionWorldPtr world;
};

/// Loads `robot` (a built-in name, or a description YAML under ../shared) in `scene` (under
/// ../shared) and draws `n` states of `group`: uniform within its limits, the other joints at
/// the scene's robot_state.
RobotCase loadCase(const std::string& robot, const char* scene, const char* group, std::size_t n) {
  RobotCase c;
  const fs::path shared = sharedDir();
  if (!fs::exists(shared / "packages")) {
    c.error = "../shared is absent (" + shared.string() + "); set MBM_SHARED";
    return c;
  }
  try {
    ResourceResolver resolver;
    resolver.addSearchPath(shared / "packages");
    c.scene = loadPlanningScene(shared / scene, resolver);
    const bool builtin = robot.find('/') == std::string::npos;
    c.model = loadRobot(builtin ? robot : (shared / robot).string(), resolver);
    KinematicState state(c.model);
    state.setToDefault();
    if (!c.scene.robot_state.empty()) state.apply(c.scene.robot_state, "scene robot_state");
    Rng rng(kSeed);
    c.states = bench::randomGroupStates(state, c.model->group(group), rng, n);
    c.world = CollisionWorld::create(c.model, c.scene);
  } catch (const std::exception& e) {
    c.error = e.what();
    c.model = nullptr;
  }
  return c;
}

// Each case is loaded on first use (outside the timed loop) and kept.
const RobotCase& realPanda() {
  static const RobotCase c = loadCase(kRealPanda, kScene, kGroup, kStates);
  return c;
}
const RobotCase& builtinPanda() {
  static const RobotCase c = loadCase("panda", kScene, kGroup, kStates);
  return c;
}
const RobotCase& fetch() {
  static const RobotCase c = loadCase(kFetch, kFetchScene, "arm_with_torso", kOtherStates);
  return c;
}
const RobotCase& ur5() {
  static const RobotCase c = loadCase(kUr5, kUr5Scene, "manipulator", kOtherStates);
  return c;
}

using bench::Figures;
using bench::figures;

/// Times `check` (FK + collision check of a state; true when valid) at every pre-drawn state.
void timeChecks(benchmark::State& st, const std::string& name, const RobotCase& robot,
                const std::function<bool(KinematicState&)>& check) {
  bench::timeChecks(st, name, robot.model, robot.states, check);
}

bool unavailable(benchmark::State& st, const RobotCase& robot) {
  if (!robot.error.empty()) {
    st.SkipWithError(robot.error.c_str());
    return true;
  }
  return false;
}

void bulletCase(benchmark::State& st, const std::string& name, const RobotCase& robot) {
  if (unavailable(st, robot)) return;
  CollisionContext ctx(robot.world);
  timeChecks(st, name, robot, [&](KinematicState& s) { return ctx.isValid(s); });
}

// The same robot and scene in a world made with `options`.
void bulletOptionsCase(benchmark::State& st, const std::string& name, const RobotCase& robot,
                       const CollisionOptions& options) {
  if (unavailable(st, robot)) return;
  CollisionContext ctx(CollisionWorld::create(robot.model, robot.scene, options));
  timeChecks(st, name, robot, [&](KinematicState& s) { return ctx.isValid(s); });
}

// The primitive fast path turned off: Bullet for every pair.
void bulletGeneralCase(benchmark::State& st, const std::string& name, const RobotCase& robot) {
  CollisionOptions options;
  options.primitive_fast_path = false;
  bulletOptionsCase(st, name, robot, options);
}

// Without the sphere layer (--no-spheres): every state exactly.
void bulletExactCase(benchmark::State& st, const std::string& name, const RobotCase& robot) {
  CollisionOptions options;
  options.sphere_layer = false;
  bulletOptionsCase(st, name, robot, options);
}

void fclCase(benchmark::State& st, const std::string& name, const RobotCase& robot) {
  if (unavailable(st, robot)) return;
  FclChecker fcl(robot.model, robot.scene);
  timeChecks(st, name, robot, [&](KinematicState& s) { return fcl.isValid(s); });
}

// Forward kinematics alone (the part of every check that does not depend on the shapes).
void kinematicsCase(benchmark::State& st, const std::string& name, const RobotCase& robot) {
  if (unavailable(st, robot)) return;
  timeChecks(st, name, robot, [&](KinematicState& s) {
    forwardKinematics(*robot.model, s);
    return true;
  });
}

// The sphere layer with the exact check behind it, states taken in batches (validStates): per
// state over all states, and over the free ones alone (checked as a batch of their own).
void sphereBatchCase(benchmark::State& st, const std::string& name, const RobotCase& robot) {
  if (unavailable(st, robot)) return;
  CollisionOptions options;
  options.sphere_layer_on_fast_path = true;  // the built-in robot's world takes the layer too
  const CollisionWorldPtr world = CollisionWorld::create(robot.model, robot.scene, options);
  CollisionContext ctx(world);
  if (!world->usesSphereLayer()) {
    st.SkipWithError("this world has no sphere layer");
    return;
  }
  const std::size_t n = robot.model->variableCount();
  std::vector<double> all, free;
  KinematicState state(robot.model);
  for (const VecX& q : robot.states) {
    all.insert(all.end(), q.data(), q.data() + n);
    state.setPositions(q);
    if (ctx.isValid(state)) free.insert(free.end(), q.data(), q.data() + n);
  }
  const std::size_t nall = robot.states.size(), nfree = free.size() / n;
  std::vector<std::uint8_t> valid(nall);
  using clock = std::chrono::steady_clock;
  double all_ns = 0.0, free_ns = 0.0;
  std::size_t nvalid = 0, passes = 0;
  const std::size_t certified0 = ctx.certifiedCount(), checks0 = ctx.checkCount();
  for (auto _ : st) {
    const auto t0 = clock::now();
    nvalid += ctx.validStates(state, all.data(), nall, n, valid.data());
    const auto t1 = clock::now();
    benchmark::DoNotOptimize(ctx.validStates(state, free.data(), nfree, n, valid.data()));
    const auto t2 = clock::now();
    all_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
    free_ns += std::chrono::duration<double, std::nano>(t2 - t1).count();
    ++passes;
  }
  Figures f;
  f.mean_ns = all_ns / static_cast<double>(passes * nall);
  f.free_mean_ns = nfree ? free_ns / static_cast<double>(passes * nfree) : 0.0;
  f.valid_frac = static_cast<double>(nvalid) / static_cast<double>(passes * nall);
  auto it = figures().find(name);
  if (it == figures().end() || f.mean_ns < it->second.mean_ns) figures()[name] = f;
  st.counters["mean_ns"] = f.mean_ns;
  st.counters["free_mean_ns"] = f.free_mean_ns;
  st.counters["valid_frac"] = f.valid_frac;
  st.counters["certified_frac"] = static_cast<double>(ctx.certifiedCount() - certified0) /
                                  static_cast<double>(ctx.checkCount() - checks0);
  st.counters["lanes"] = world->batchLanes();
}

// The sphere layer's kernel alone (no exact check behind it) on the free states, a batch of its
// lanes at a time: what a state costs when the spheres clear it, and how many they clear.
void sphereKernelCase(benchmark::State& st, const RobotCase& robot) {
  if (unavailable(st, robot)) return;
  const detail::SphereLayer* layer = robot.world->impl().sphere_layer.get();
  if (!layer) {
    st.SkipWithError("this world has no sphere layer");
    return;
  }
  CollisionContext ctx(robot.world);
  KinematicState state(robot.model);
  std::vector<VecX> free;
  for (const VecX& q : robot.states) {
    state.setPositions(q);
    if (ctx.isValid(state)) free.push_back(q);
  }
  detail::SphereReference ref;
  layer->remember(ref, free.front().data(), state.rootPose());
  std::vector<double> scratch(layer->scratchDoubles());
  const int lanes = layer->lanes();
  const double* q[detail::kMaxSphereLanes];
  std::size_t certified = 0, states = 0;
  double ns = 0.0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < free.size(); i += static_cast<std::size_t>(lanes)) {
      const int m = static_cast<int>(std::min(free.size() - i, static_cast<std::size_t>(lanes)));
      for (int j = 0; j < m; ++j) q[j] = free[i + static_cast<std::size_t>(j)].data();
      const std::uint32_t bits = layer->certify(q, m, state.rootPose(), scratch.data(), &ref);
      certified += static_cast<std::size_t>(__builtin_popcount(bits));
    }
    ns += std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    states += free.size();
  }
  // Where a state's time goes: the same kernel without the self pairs, then without the world
  // too (forward kinematics and the bodies' bounding spheres are left).
  const detail::SphereProgram& full = layer->program();
  auto partTime = [&](const detail::SphereProgram& prog) {
    std::vector<double> root(12, 0.0);
    root[0] = root[4] = root[8] = 1.0;
    const double* first[detail::kMaxSphereLanes];
    for (int j = 0; j < lanes; ++j) first[j] = free.front().data();
    const double margin = layer->kernel().exact_poses ? 0.0 : layer->roundingMargin(Pose::Identity(), first, lanes);
    const auto t0 = std::chrono::steady_clock::now();
    std::uint32_t sink = 0;
    for (int rep = 0; rep < 20; ++rep)
      for (std::size_t i = 0; i + static_cast<std::size_t>(lanes) <= free.size(); i += static_cast<std::size_t>(lanes)) {
        for (int j = 0; j < lanes; ++j) q[j] = free[i + static_cast<std::size_t>(j)].data();
        sink ^= layer->kernel().run(prog, q, lanes, root.data(), scratch.data(), true, nullptr, nullptr, nullptr, 0,
                                    margin);
      }
    benchmark::DoNotOptimize(sink);
    const double n = 20.0 * static_cast<double>(free.size() / static_cast<std::size_t>(lanes) * static_cast<std::size_t>(lanes));
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / n;
  };
  detail::SphereProgram no_self = full;
  no_self.npairs = 0;
  const std::vector<int> no_obstacles(static_cast<std::size_t>(full.nbodies) + 1, 0);
  detail::SphereProgram fk_only = no_self;
  fk_only.node_first = no_obstacles.data();
  fk_only.node_last = no_obstacles.data();
  st.counters["ns_kernel_alone"] = partTime(full);
  st.counters["ns_without_self"] = partTime(no_self);
  st.counters["ns_fk_and_bounds"] = partTime(fk_only);
  st.counters["ns_per_state"] = ns / static_cast<double>(states);
  st.counters["certified_frac"] = static_cast<double>(certified) / static_cast<double>(states);
  st.counters["spheres"] = static_cast<double>(layer->sphereCount());
  st.counters["self_pairs"] = layer->program().npairs;
}

void ratios(benchmark::State& st) {
  const auto& f = figures();
  const char* needed[] = {"BulletMesh", "BulletPrimitive", "FclMesh"};
  for (const char* n : needed)
    if (!f.count(n)) {
      const std::string msg = std::string("Collision/") + n + " did not run; ratios need it";
      st.SkipWithError(msg.c_str());
      return;
    }
  for (auto _ : st) benchmark::DoNotOptimize(f.size());
  const Figures& bm = f.at("BulletMesh");
  const Figures& bp = f.at("BulletPrimitive");
  const Figures& fm = f.at("FclMesh");
  st.counters["fcl_over_bullet_mesh_mean"] = fm.mean_ns / bm.mean_ns;
  st.counters["fcl_over_bullet_mesh_median"] = fm.median_ns / bm.median_ns;
  st.counters["mesh_over_primitive_mean"] = bm.mean_ns / bp.mean_ns;
  st.counters["mesh_over_primitive_median"] = bm.median_ns / bp.median_ns;
  st.counters["fcl_over_bullet_primitive_mean"] = fm.mean_ns / bp.mean_ns;
  // Free states test every pair: the same work whatever the share of colliding states.
  st.counters["fcl_over_bullet_mesh_free_mean"] = fm.free_mean_ns / bm.free_mean_ns;
  st.counters["mesh_over_primitive_free_mean"] = bm.free_mean_ns / bp.free_mean_ns;
  if (f.count("FclPrimitive"))
    st.counters["fcl_prim_over_bullet_prim_mean"] = f.at("FclPrimitive").mean_ns / bp.mean_ns;
  if (f.count("BulletMeshExact")) {
    const Figures& ex = f.at("BulletMeshExact");
    st.counters["exact_free_over_mesh_free"] = ex.free_mean_ns / bm.free_mean_ns;  // one state at a time
    st.counters["exact_over_mesh_mean"] = ex.mean_ns / bm.mean_ns;
  }
  st.counters["mesh_free_over_builtin_free"] = bm.free_mean_ns / bp.free_mean_ns;
  if (f.count("SpheresMesh") && f.count("BulletMeshExact")) {
    const Figures& sm = f.at("SpheresMesh");
    const Figures& ex = f.at("BulletMeshExact");
    st.counters["exact_free_over_spheres_mesh_free"] = ex.free_mean_ns / sm.free_mean_ns;  // batches
    st.counters["exact_over_spheres_mesh_mean"] = ex.mean_ns / sm.mean_ns;
    if (f.count("SpheresPrimitive"))
      st.counters["spheres_mesh_over_spheres_primitive_free"] = sm.free_mean_ns / f.at("SpheresPrimitive").free_mean_ns;
  }
  for (const char* robot : {"Fetch", "Ur5"}) {
    const std::string b = std::string(robot) + "/BulletMesh", c = std::string(robot) + "/FclMesh";
    if (f.count(b) && f.count(c))
      st.counters[std::string(robot) + "_fcl_over_bullet_mean"] = f.at(c).mean_ns / f.at(b).mean_ns;
  }
}

void registerAll() {
  const auto panda = static_cast<benchmark::IterationCount>(kStates * kPasses);
  const auto other = static_cast<benchmark::IterationCount>(kOtherStates);
  benchmark::RegisterBenchmark("Collision/BulletMesh", [](benchmark::State& st) {
    bulletCase(st, "BulletMesh", realPanda());
  })->Iterations(panda);
  benchmark::RegisterBenchmark("Collision/BulletMeshExact", [](benchmark::State& st) {
    bulletExactCase(st, "BulletMeshExact", realPanda());
  })->Iterations(panda);
  benchmark::RegisterBenchmark("Collision/BulletPrimitive", [](benchmark::State& st) {
    bulletCase(st, "BulletPrimitive", builtinPanda());
  })->Iterations(panda);
  benchmark::RegisterBenchmark("Collision/BulletPrimitiveGeneral", [](benchmark::State& st) {
    bulletGeneralCase(st, "BulletPrimitiveGeneral", builtinPanda());
  })->Iterations(panda);
  benchmark::RegisterBenchmark("Collision/Kinematics", [](benchmark::State& st) {
    kinematicsCase(st, "Kinematics", builtinPanda());
  })->Iterations(panda);
  benchmark::RegisterBenchmark("Collision/SpheresMesh", [](benchmark::State& st) {
    sphereBatchCase(st, "SpheresMesh", realPanda());
  })->Iterations(kPasses);
  benchmark::RegisterBenchmark("Collision/SpheresPrimitive", [](benchmark::State& st) {
    sphereBatchCase(st, "SpheresPrimitive", builtinPanda());
  })->Iterations(kPasses);
  benchmark::RegisterBenchmark("Collision/SphereKernel", [](benchmark::State& st) {
    sphereKernelCase(st, realPanda());
  })->Iterations(100);
  benchmark::RegisterBenchmark("Collision/FclMesh", [](benchmark::State& st) {
    fclCase(st, "FclMesh", realPanda());
  })->Iterations(panda);
  benchmark::RegisterBenchmark("Collision/FclPrimitive", [](benchmark::State& st) {
    fclCase(st, "FclPrimitive", builtinPanda());
  })->Iterations(panda);
  benchmark::RegisterBenchmark("Collision/Fetch/BulletMesh", [](benchmark::State& st) {
    bulletCase(st, "Fetch/BulletMesh", fetch());
  })->Iterations(other);
  benchmark::RegisterBenchmark("Collision/Fetch/FclMesh", [](benchmark::State& st) {
    fclCase(st, "Fetch/FclMesh", fetch());
  })->Iterations(other);
  benchmark::RegisterBenchmark("Collision/Ur5/BulletMesh", [](benchmark::State& st) {
    bulletCase(st, "Ur5/BulletMesh", ur5());
  })->Iterations(other);
  benchmark::RegisterBenchmark("Collision/Ur5/FclMesh", [](benchmark::State& st) {
    fclCase(st, "Ur5/FclMesh", ur5());
  })->Iterations(other);
  benchmark::RegisterBenchmark("Collision/Ratios", ratios)->Iterations(1);
}

}  // namespace
}  // namespace mbm

int main(int argc, char** argv) {
  if (!mbm::bench::start(&argc, argv)) return 1;
  benchmark::AddCustomContext("scene", mbm::kScene);
  benchmark::AddCustomContext("group", mbm::kGroup);
  benchmark::AddCustomContext("seed", std::to_string(mbm::kSeed));
  benchmark::AddCustomContext("states", std::to_string(mbm::kStates) + " x " +
                                            std::to_string(mbm::kPasses) + " passes");
  mbm::registerAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
