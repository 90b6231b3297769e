// Planning times on the Panda problems of ../shared/problems (box_panda 5, bookshelf_small_panda 3,
// table_pick_panda 3), with mbm's Bullet checker and with the FCL baseline, and the throughput of
// the benchmark runner on one and two threads; see docs/PERFORMANCE.md, "Planning (issue 3)".
//
//   ./build/bench/planning_bench                       # every case, then the ratios (~30 s)
//   ./build/bench/planning_bench --benchmark_filter='Planning/RRTConnect|Planning/Ratios'
//   TMPDIR=/dev/shm ./build/bench/planning_bench --benchmark_filter=Runner
//
// Planning/RRTConnect/{Fcl,Mbm}: OMPL RRTConnect (default range, longest valid segment fraction
// 0.005) in a plain SimpleSetup (fcl_planning.h) that differs only in the validity checker.
// Every problem is planned kRuns times; run k of problem i has the seed deriveSeed(kSeed,
// i * kRuns + k) for its samplers, the same for every case, so both checkers see the same
// samples and (where they agree on every state) grow the same trees. One iteration is one run;
// its time is the time in SimpleSetup::solve with a timed termination condition that needs no
// thread (unsolved runs count with their full time).
// Counters: median, mean and 95th percentile (nearest rank) of those times, the share of runs
// with an exact solution, collision checks per second (all checks in solve over all solve
// time) and per run, and the share of solutions valid at the finer resolution 0.0005 (mbm).
// Planning/RRTConnect/MbmPlan: mbm's plan() with its defaults, for reference (plan time, which
// includes the wait for the evaluation thread of OMPL's solve(double); the wall time adds
// set-up, simplification and re-validation). Planning/Mbm/*: other planners,
// same harness as Planning/RRTConnect/Mbm. Planning/Ratios divides the figures before it.
// Runner/RRTConnect/threads:N: runBenchmark (BenchmarkOptions defaults: simplification,
// re-validation, results.db, logs and CSV in a folder under $TMPDIR) of RRTConnect x the 11
// problems x kRunnerRuns runs; runs per second over the wall time (and over the runs alone,
// without the set-up before them and the logs after). Runner/Speedup divides them.
// With --benchmark_repetitions every ratio uses each case's best repetition (lowest mean time).
// Needs ../shared (or $MBM_SHARED); the cases skip with a message without it.
#include "bench_common.h"
#include "fcl_planning.h"

#include <benchmark/benchmark.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <mbm/benchmark.h>
#include <mbm/error.h>
#include <mbm/paths.h>
#include <mbm/planning.h>
#include <mbm/planning_context.h>
#include <mbm/problem_check.h>
#include <mbm/request.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
namespace ob = ompl::base;

namespace mbm {
namespace {

constexpr std::uint64_t kSeed = 1;
constexpr int kRuns = 20;         // runs per problem in the Planning cases
constexpr int kRunnerRuns = 20;   // runs per problem in the Runner cases
constexpr double kTimeout = 10.0;  // seconds per run
constexpr double kFraction = 0.005;           // longest valid segment fraction (MoveIt's default)
constexpr double kValidationFraction = 0.0005;  // PlanningOptions' default
const char* const kRobot = "packages/motion_bench_maker/configs/robots/panda.yaml";

/// The robots of the Planning cases: the real Panda (most cases), the real UR5 and Fetch (the
/// tables of "Planning, UR5 and Fetch"), each with its problems of ../shared/problems.
struct RobotSet {
  const char* key;    // "panda", "ur5", "fetch"
  const char* robot;  // under ../shared
  std::vector<const char*> datasets;
};
const RobotSet& robotSet(const std::string& key) {
  static const RobotSet sets[] = {
      {"panda", kRobot, {"box_panda", "bookshelf_small_panda", "table_pick_panda"}},
      {"ur5", "robots/ur5.yaml", {"box_ur5"}},
      {"fetch", "packages/motion_bench_maker/configs/robots/fetch.yaml", {"box_fetch"}},
  };
  for (const RobotSet& r : sets)
    if (key == r.key) return r;
  return sets[0];
}

using bench::sharedDir;

struct Problem {
  std::string name;  // e.g. "box_panda/0001"
  PlanningScene scene;
  PlanningProblemPtr problem;
  PlanningProblemPtr exact;  // the same problem checked without the sphere layer
  std::unique_ptr<FclChecker> fcl;  // built on first use
};

/// The Panda and its problems, loaded on first use (outside any timed loop) and kept.
struct Suite {
  std::string error;  // why the cases are unavailable; empty when loaded
  RobotModelPtr model;
  std::vector<Problem> problems;
};

Suite loadSuite(const RobotSet& set) {
  Suite s;
  const fs::path shared = sharedDir();
  if (!fs::exists(shared / "packages")) {
    s.error = "../shared is absent (" + shared.string() + "); set MBM_SHARED";
    return s;
  }
  try {
    ResourceResolver resolver;
    resolver.addSearchPath(shared / "packages");
    s.model = loadRobot((shared / set.robot).string(), resolver, false);
    for (const char* dataset : set.datasets)
      for (const ProblemFiles& f : listProblems(shared / "problems" / dataset)) {
        Problem p;
        p.name = std::string(dataset) + "/" + f.name;
        p.scene = loadPlanningScene(f.scene, resolver);
        const MotionPlanRequest request = loadMotionPlanRequest(f.request, resolver);
        p.problem = PlanningProblem::create(s.model, p.scene, request, {}, p.name);
        CollisionOptions exact;
        exact.sphere_layer = false;
        p.exact = PlanningProblem::create(s.model, p.scene, request, exact, p.name);
        if (!p.problem->hasGoalState()) throw InputError(f.request.string(), "", "a pose goal: needs IK");
        s.problems.push_back(std::move(p));
      }
  } catch (const std::exception& e) {
    s.error = e.what();
    s.problems.clear();
  }
  return s;
}

Suite& suite(const std::string& robot = "panda") {
  static std::map<std::string, Suite> suites;
  auto it = suites.find(robot);
  if (it == suites.end()) it = suites.emplace(robot, loadSuite(robotSet(robot))).first;
  return it->second;
}

/// Problem and run of iteration `it` of a case over `problems` problems: kRuns runs of each
/// problem in turn, starting over after the last.
std::pair<std::size_t, int> runAt(std::size_t it, std::size_t problems) {
  const std::size_t runs = static_cast<std::size_t>(kRuns);
  return {(it % (problems * runs)) / runs, static_cast<int>(it % runs)};
}

/// Seed of run k of problem i: the same in every case.
std::uint64_t runSeed(std::size_t problem, int run) {
  return deriveSeed(kSeed, problem * static_cast<std::size_t>(kRuns) + static_cast<std::size_t>(run));
}

struct Figures {
  double median_s = 0.0, mean_s = 0.0, p95_s = 0.0;
  double solved = 0.0;          // share of runs with an exact solution
  double checks_per_s = 0.0;    // over all solve time
  double checks_per_run = 0.0;  // mean
};

/// The figures of each case that ran, best repetition (lowest mean) kept.
std::map<std::string, Figures>& figures() {
  static std::map<std::string, Figures> f;
  return f;
}

void keepBest(const std::string& name, const Figures& f) {
  auto [it, inserted] = figures().try_emplace(name, f);
  if (!inserted && f.mean_s < it->second.mean_s) it->second = f;
}

/// Per-run samples of a case and the figures they give.
struct Runs {
  std::vector<double> seconds;
  std::size_t solved = 0, revalidated = 0;
  double checks = 0.0, check_seconds = 0.0;  // checks and the time they were made in

  void add(double s, bool exact, bool valid, std::size_t n, double n_seconds) {
    seconds.push_back(s);
    solved += exact ? 1 : 0;
    revalidated += valid ? 1 : 0;
    checks += static_cast<double>(n);
    check_seconds += n_seconds;
  }

  Figures figures() const {
    Figures f;
    if (seconds.empty()) return f;
    std::vector<double> t = seconds;
    std::sort(t.begin(), t.end());
    const std::size_t n = t.size();
    f.median_s = n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
    double sum = 0.0;
    for (double x : t) sum += x;
    f.mean_s = sum / static_cast<double>(n);
    const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n)));
    f.p95_s = t[std::max<std::size_t>(rank, 1) - 1];
    f.solved = static_cast<double>(solved) / static_cast<double>(n);
    f.checks_per_s = check_seconds > 0.0 ? checks / check_seconds : 0.0;
    f.checks_per_run = checks / static_cast<double>(n);
    return f;
  }

  void report(benchmark::State& st, const std::string& name) const {
    const Figures f = figures();
    keepBest(name, f);
    st.counters["median_ms"] = f.median_s * 1e3;
    st.counters["mean_ms"] = f.mean_s * 1e3;
    st.counters["p95_ms"] = f.p95_s * 1e3;
    st.counters["max_ms"] = seconds.empty() ? 0.0 : *std::max_element(seconds.begin(), seconds.end()) * 1e3;
    st.counters["solved_frac"] = f.solved;
    st.counters["revalidated_frac"] =
        seconds.empty() ? 0.0 : static_cast<double>(revalidated) / static_cast<double>(seconds.size());
    st.counters["checks_per_s"] = f.checks_per_s;
    st.counters["checks_per_run"] = f.checks_per_run;
  }
};

bool unavailable(benchmark::State& st, const std::string& robot = "panda") {
  const Suite& s = suite(robot);
  if (!s.error.empty()) {
    st.SkipWithError(s.error.c_str());
    return true;
  }
  return false;
}

/// Runs per Planning case: problems x kRuns, from the dataset folders' listings (cheap: the
/// suite itself loads only when a case runs); 1 when they are missing (the case skips).
benchmark::IterationCount planningIterations(const std::string& robot = "panda") {
  std::size_t problems = 0;
  try {
    for (const char* dataset : robotSet(robot).datasets) problems += listProblems(sharedDir() / "problems" / dataset).size();
  } catch (const std::exception&) {
    return 1;
  }
  return static_cast<benchmark::IterationCount>(std::max<std::size_t>(problems, 1) * kRuns);
}

enum class Checker { Mbm, Fcl };

/// One iteration per (problem, run), in problem order (planningIterations() of them).
void plainCase(benchmark::State& st, const std::string& name, const std::string& planner, Checker checker,
               const std::string& robot = "panda") {
  if (unavailable(st, robot)) return;
  Suite& s = suite(robot);
  const PlannerConfig config = PlannerRegistry().resolve(planner);
  initOmpl(kSeed);
  Runs runs;
  std::size_t it = 0;
  for (auto _ : st) {
    const auto [i, k] = runAt(it++, s.problems.size());
    Problem& p = s.problems[i];
    const PlanningProblem& problem = *p.problem;
    CheckerFactory make;
    if (checker == Checker::Fcl) {
      if (!p.fcl) p.fcl = std::make_unique<FclChecker>(s.model, p.scene);
      FclChecker& fcl = *p.fcl;
      make = [&](const ob::SpaceInformationPtr& si) { return fclValidityChecker(si, problem, fcl); };
    } else {
      make = [&](const ob::SpaceInformationPtr& si) { return mbmValidityChecker(si, problem); };
    }
    // As plan()'s first attempt seeds its PlanningContext: the same samples.
    PlainSetup setup;
    try {
      setup = makePlainSetup(problem, config, kFraction, deriveSeed(runSeed(i, k), 0), make);
    } catch (const std::exception& e) {  // e.g. the Fetch's continuous joints
      st.SkipWithError(e.what());
      break;
    }
    const std::size_t checks0 = setup.checker->checks();
    const auto t0 = std::chrono::steady_clock::now();
    // A condition without OMPL's evaluation thread (as MoveIt builds it): solve(double) would
    // start one that sleeps in 1 ms slices, and joining it adds up to 1 ms to every run.
    const ob::PlannerStatus status = setup.ss->solve(ob::timedPlannerTerminationCondition(kTimeout));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.SetIterationTime(seconds);
    const std::size_t checks = setup.checker->checks() - checks0;
    const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    bool valid = false;
    if (exact) {
      std::vector<VecX> path;
      for (const ob::State* q : setup.ss->getSolutionPath().getStates()) {
        const double* x = q->as<ob::RealVectorStateSpace::StateType>()->values;
        const auto dims = static_cast<Eigen::Index>(problem.group().active_joints.size());
        path.push_back(Eigen::Map<const VecX>(x, dims));
      }
      valid = pathValid(problem, path, kValidationFraction);
    }
    runs.add(seconds, exact, valid, checks, seconds);
  }
  runs.report(st, name);
}

/// mbm's own PlanningContext (its validity checker and its motion validator, which checks the
/// states of a motion several at a time), with or without the sphere layer: only the solve is
/// timed, as in plainCase.
void contextCase(benchmark::State& st, const std::string& name, const std::string& planner, bool spheres,
                 const std::string& robot = "panda") {
  if (unavailable(st, robot)) return;
  Suite& s = suite(robot);
  const PlannerConfig config = PlannerRegistry().resolve(planner);
  initOmpl(kSeed);
  Runs runs;
  std::size_t it = 0;
  for (auto _ : st) {
    const auto [i, k] = runAt(it++, s.problems.size());
    const PlanningProblem& problem = spheres ? *s.problems[i].problem : *s.problems[i].exact;
    PlanningContext ctx(problem, config, kFraction, deriveSeed(runSeed(i, k), 0));
    const std::size_t checks0 = ctx.collisionChecks();
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus status = ctx.simpleSetup().solve(ob::timedPlannerTerminationCondition(kTimeout));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.SetIterationTime(seconds);
    const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    bool valid = false;
    // MBM_BENCH_SKIP_VALIDATION=1: no re-validation after the run (for profiles of the solve).
    if (exact && !std::getenv("MBM_BENCH_SKIP_VALIDATION")) valid = pathValid(problem, ctx.states(ctx.simpleSetup().getSolutionPath()), kValidationFraction);
    runs.add(seconds, exact, valid, ctx.collisionChecks() - checks0, seconds);
  }
  runs.report(st, name);
}

/// mbm's plan() with its default options (simplification, re-validation, up to 4 attempts).
void planCase(benchmark::State& st, const std::string& name) {
  if (unavailable(st)) return;
  const Suite& s = suite();
  const PlannerConfig config = PlannerRegistry().resolve("RRTConnect");
  Runs runs;
  std::vector<double> wall;
  std::size_t it = 0;
  for (auto _ : st) {
    const auto [i, k] = runAt(it++, s.problems.size());
    PlanningOptions o;
    o.timeout = kTimeout;
    o.segment_fraction = kFraction;
    o.seed = runSeed(i, k);
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = plan(*s.problems[i].problem, config, o);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    st.SetIterationTime(r.plan_time);
    // Its check count includes the start, goal and simplification checks.
    runs.add(r.plan_time, r.solved(), r.solved(), r.collision_checks, r.plan_time + r.simplify_time);
  }
  runs.report(st, name);
  std::sort(wall.begin(), wall.end());
  double sum = 0.0;
  for (double x : wall) sum += x;
  if (!wall.empty()) {
    st.counters["wall_median_ms"] = wall[wall.size() / 2] * 1e3;
    st.counters["wall_mean_ms"] = sum / static_cast<double>(wall.size()) * 1e3;
  }
}

/// runBenchmark over all problems with `threads` workers; the figures' mean is seconds per run.
void runnerCase(benchmark::State& st, const std::string& name, unsigned threads) {
  if (unavailable(st)) return;
  const Suite& s = suite();
  std::vector<BenchmarkProblem> problems;
  for (const Problem& p : s.problems) {
    BenchmarkProblem b;
    b.name = p.name;
    b.problem = p.problem;
    const std::string index = p.name.substr(p.name.find('/') + 1);  // "0003"
    b.parameters.push_back({"problem index", "INTEGER", std::to_string(std::stoull(index))});
    problems.push_back(std::move(b));
  }
  BenchmarkOptions o;
  o.planners = {PlannerRegistry().resolve("RRTConnect")};
  o.runs = kRunnerRuns;
  o.timeout = kTimeout;
  o.threads = threads;
  o.seed = kSeed;
  o.segment_fraction = kFraction;
  o.dataset_name = "panda";
  const fs::path out = fs::temp_directory_path() /
                       ("mbm_planning_bench_" + std::to_string(getpid()) + "_" + std::to_string(threads));
  double wall = 0.0, runs_seconds = 0.0;
  std::size_t tasks = 0, solved = 0;
  for (auto _ : st) {
    std::error_code ec;
    fs::remove_all(out, ec);
    o.out_dir = out;
    const auto t0 = std::chrono::steady_clock::now();
    const BenchmarkSummary r = runBenchmark(problems, o);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.SetIterationTime(wall);
    runs_seconds = r.progress.elapsed;
    tasks = r.progress.done;
    solved = r.progress.solved;
    fs::remove_all(out, ec);
  }
  if (tasks == 0) return;
  Figures f;
  f.mean_s = wall / static_cast<double>(tasks);
  f.solved = static_cast<double>(solved) / static_cast<double>(tasks);
  keepBest(name, f);
  st.counters["runs"] = static_cast<double>(tasks);
  st.counters["runs_per_s"] = static_cast<double>(tasks) / wall;
  st.counters["runs_per_s_in_runs"] = static_cast<double>(tasks) / runs_seconds;  // without set-up and logs
  st.counters["solved_frac"] = f.solved;
}

bool need(benchmark::State& st, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (!figures().count(n)) {
      const std::string msg = std::string(n) + " did not run; the ratios need it";
      st.SkipWithError(msg.c_str());
      return false;
    }
  return true;
}

void planningRatios(benchmark::State& st) {
  if (!need(st, {"Planning/RRTConnect/Fcl", "Planning/RRTConnect/Mbm"})) return;
  for (auto _ : st) benchmark::DoNotOptimize(figures().size());
  const Figures& fcl = figures().at("Planning/RRTConnect/Fcl");
  const Figures& mbm = figures().at("Planning/RRTConnect/Mbm");
  st.counters["fcl_over_mbm_median"] = fcl.median_s / mbm.median_s;
  st.counters["fcl_over_mbm_mean"] = fcl.mean_s / mbm.mean_s;
  st.counters["fcl_over_mbm_p95"] = fcl.p95_s / mbm.p95_s;
  st.counters["mbm_over_fcl_checks_per_s"] = mbm.checks_per_s / fcl.checks_per_s;
  st.counters["fcl_over_mbm_checks_per_run"] = fcl.checks_per_run / mbm.checks_per_run;
}

void runnerSpeedup(benchmark::State& st) {
  if (!need(st, {"Runner/RRTConnect/threads:1", "Runner/RRTConnect/threads:2"})) return;
  for (auto _ : st) benchmark::DoNotOptimize(figures().size());
  st.counters["threads2_over_threads1_runs_per_s"] =
      figures().at("Runner/RRTConnect/threads:1").mean_s / figures().at("Runner/RRTConnect/threads:2").mean_s;
}

void registerAll() {
  const auto n = planningIterations();
  auto plain = [n](const std::string& name, const std::string& planner, Checker checker) {
    benchmark::RegisterBenchmark(name.c_str(),
                                 [=](benchmark::State& st) { plainCase(st, name, planner, checker); })
        ->Iterations(n)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  };
  plain("Planning/RRTConnect/Fcl", "RRTConnect", Checker::Fcl);
  plain("Planning/RRTConnect/Mbm", "RRTConnect", Checker::Mbm);
  plain("Planning/RRTConnect:range=1/Fcl", "RRTConnect:range=1.0", Checker::Fcl);
  benchmark::RegisterBenchmark("Planning/RRTConnect/MbmPlan", [](benchmark::State& st) {
    planCase(st, "Planning/RRTConnect/MbmPlan");
  })->Iterations(n)->UseManualTime()->Unit(benchmark::kMillisecond);
  auto context = [n](const std::string& name, const std::string& planner, bool spheres) {
    benchmark::RegisterBenchmark(name.c_str(),
                                 [=](benchmark::State& st) { contextCase(st, name, planner, spheres); })
        ->Iterations(n)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  };
  context("Planning/RRTConnect/MbmContextExact", "RRTConnect", false);
  context("Planning/RRTConnect/MbmContext", "RRTConnect", true);
  context("Planning/RRTConnect:range=1/MbmContextExact", "RRTConnect:range=1.0", false);
  context("Planning/RRTConnect:range=1/MbmContext", "RRTConnect:range=1.0", true);
  context("Planning/mbm::RRTConnect/MbmContext", "mbm::RRTConnect", true);
  context("Planning/mbm::RRTConnect:range=1/MbmContext", "mbm::RRTConnect:range=1.0", true);
  // MBM_BENCH_PLANNER=SPEC: one more case, that planner with the sphere layer (parameter sweeps).
  if (const char* spec = std::getenv("MBM_BENCH_PLANNER"))
    context(std::string("Planning/") + spec + "/MbmContext", spec, true);
  // mbm::RRTConnect as OMPL's RRTConnect (VAMP's choices off).
  context("Planning/mbm::RRTConnect:range=1,plain/MbmContext",
          "mbm::RRTConnect:range=1.0,direct=0,balanced=0,dynamic_domain=0,halton=0", true);
  // The real UR5 and Fetch (their meshes), the same cases.
  for (const char* robot : {"ur5", "fetch"}) {
    const auto m = planningIterations(robot);
    const std::string r = robot == std::string("ur5") ? "Ur5" : "Fetch";
    auto add = [&](const std::string& name, const std::string& planner, bool fcl, bool spheres) {
      const std::string full = "Planning/" + r + "/" + name;
      const std::string key = robot;
      benchmark::RegisterBenchmark(full.c_str(),
                                   [=](benchmark::State& st) {
                                     if (fcl)
                                       plainCase(st, full, planner, Checker::Fcl, key);
                                     else
                                       contextCase(st, full, planner, spheres, key);
                                   })
          ->Iterations(m)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    };
    add("RRTConnect/Fcl", "RRTConnect", true, false);
    add("RRTConnect/MbmContextExact", "RRTConnect", false, false);
    add("RRTConnect/MbmContext", "RRTConnect", false, true);
    add("RRTConnect:range=1/MbmContext", "RRTConnect:range=1.0", false, true);
    add("mbm::RRTConnect:range=1/MbmContext", "mbm::RRTConnect:range=1.0", false, true);
  }
  plain("Planning/Mbm/RRTConnect:range=0.5", "RRTConnect:range=0.5", Checker::Mbm);
  plain("Planning/Mbm/BiEST", "BiEST", Checker::Mbm);
  plain("Planning/Mbm/BKPIECE1", "BKPIECE1", Checker::Mbm);
  benchmark::RegisterBenchmark("Planning/Ratios", planningRatios)->Iterations(1);
  for (unsigned threads : {1u, 2u}) {
    const std::string name = "Runner/RRTConnect/threads:" + std::to_string(threads);
    benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { runnerCase(st, name, threads); })
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("Runner/Speedup", runnerSpeedup)->Iterations(1);
}

}  // namespace
}  // namespace mbm

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  mbm::bench::addCommonContext();
  benchmark::AddCustomContext("ompl", mbm::versionString());
  benchmark::AddCustomContext("robot", mbm::kRobot);
  benchmark::AddCustomContext("problems", "box_panda, bookshelf_small_panda, table_pick_panda");
  benchmark::AddCustomContext("seed", std::to_string(mbm::kSeed));
  benchmark::AddCustomContext("runs", std::to_string(mbm::kRuns) + " per problem (Planning), " +
                                          std::to_string(mbm::kRunnerRuns) + " (Runner)");
  benchmark::AddCustomContext("timeout_s", std::to_string(mbm::kTimeout));
  benchmark::AddCustomContext("segment_fraction", std::to_string(mbm::kFraction));
  mbm::registerAll();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
