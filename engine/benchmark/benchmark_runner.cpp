#include <mbm/benchmark.h>
#include <mbm/worker_thread.h>
#include <mbm/error.h>
#include <mbm/limits.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/planning_context.h>
#include <mbm/problem_check.h>
#include <mbm/rng.h>

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/config.h>
#include <ompl/geometric/PathSimplifier.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace mbm {

#ifndef MBM_VERSION
#define MBM_VERSION "0.0.0"
#endif
#ifndef MBM_GIT_REVISION
#define MBM_GIT_REVISION "unknown"
#endif

std::string versionString() {
  return "OMPL " + std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION) + ", mbm " + MBM_VERSION + " (git " + MBM_GIT_REVISION + ")";
}

std::vector<BenchmarkProblem> loadBenchmarkProblems(const RobotModelPtr& model, const fs::path& dir,
                                                    const ResourceResolver& resolver,
                                                    const CollisionOptions& collision, bool sensed) {
  std::vector<BenchmarkProblem> out;
  const std::string dataset = dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
  for (const ProblemFiles& f : listProblems(dir, sensed)) {
    const PlanningScene scene = loadPlanningScene(f.scene, resolver);
    const MotionPlanRequest request = loadMotionPlanRequest(f.request, resolver);
    BenchmarkProblem p;
    p.name = dataset + "/" + f.name + (sensed ? " sensed" : "");
    p.problem = PlanningProblem::create(model, scene, request, collision, f.request.string());
    p.parameters.push_back({"problem index", "INTEGER", std::to_string(std::stoull(f.name))});
    p.parameters.push_back({"dataset", "TEXT", dataset});
    p.parameters.push_back({"representation", "TEXT", sensed ? "sensed" : "geometric"});
    out.push_back(std::move(p));
  }
  return out;
}

std::string BenchmarkManifest::json(bool with_shard, bool with_version) const {
  nlohmann::ordered_json j;
  if (with_version) j["mbm_version"] = version;
  j["robot"] = robot;
  j["problems"] = problems;
  j["planners"] = planners;
  if (!train.empty()) j["train"] = train;
  j["runs"] = runs;
  j["timeout"] = timeout;
  j["seed"] = seed;
  j["segment_fraction"] = segment_fraction;
  j["validation_fraction"] = validation_fraction;
  j["simplify"] = simplify;
  j["certify"] = certify;
  if (with_shard && !shard.whole()) j["shard"] = shard.text();
  return j.dump(2) + "\n";
}

std::optional<BenchmarkManifest> loadBenchmarkManifest(const fs::path& dir) {
  const fs::path file = dir / "benchmark.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  const std::string text = readTextFile(file);
  BenchmarkManifest m;
  std::string field;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    auto get = [&](const char* name) -> const nlohmann::json& {
      field = name;
      return j.at(name);
    };
    m.version = get("mbm_version").get<std::string>();
    m.robot = get("robot").get<std::string>();
    m.problems = get("problems").get<std::vector<std::string>>();
    m.planners = get("planners").get<std::vector<std::string>>();
    if (j.contains("train")) m.train = get("train").get<std::vector<std::string>>();
    m.runs = get("runs").get<int>();
    m.timeout = get("timeout").get<double>();
    m.seed = get("seed").get<std::uint64_t>();
    m.segment_fraction = get("segment_fraction").get<double>();
    m.validation_fraction = get("validation_fraction").get<double>();
    m.simplify = get("simplify").get<bool>();
    m.certify = get("certify").get<bool>();
    field.clear();
    if (j.contains("shard")) {
      field = "shard";
      m.shard = parseShard(j.at("shard").get<std::string>(), file.string() + ": shard");
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), field, std::string("expected mbm's benchmark manifest (JSON): ") + e.what());
  }
  if (m.runs < 1) throw InputError(file.string(), "runs", "expected at least 1");
  return m;
}

std::string logFileName(const std::string& experiment) {
  std::string file = experiment;
  for (char& c : file)
    if (c == '/' || c == ' ') c = '_';
  return file + ".log";
}

std::vector<BenchmarkProblem> selectProblems(std::vector<BenchmarkProblem> problems, const std::string& spec,
                                             const Splits& splits, int samples, const fs::path& dataset) {
  auto indexOf = [](const BenchmarkProblem& p) {
    for (const Property& q : p.parameters)
      if (q.name == "problem index") return std::stoi(q.value);
    return 0;
  };
  std::map<int, std::size_t> by_index;  // problem index -> position
  for (std::size_t i = 0; i < problems.size(); ++i) by_index[indexOf(problems[i])] = i;
  const int last = std::max(samples, by_index.empty() ? 0 : by_index.rbegin()->first);
  std::vector<int> wanted;
  const bool named = !spec.empty() && std::isalpha(static_cast<unsigned char>(spec[0]));
  if (named) {
    const auto it = std::find_if(splits.begin(), splits.end(), [&](const auto& s) { return s.first == spec; });
    if (it == splits.end()) {
      std::string known;
      for (const auto& [name, share] : splits) known += (known.empty() ? "" : ", ") + name;
      throw InputError("--problems", "",
                       "'" + spec + "': " + (splits.empty() ? dataset.string() + " records no splits (mbm generate --split)"
                                                            : "no such split of " + dataset.string() + " (it has: " + known + ")"));
    }
    wanted = splitRanges(splits, samples)[static_cast<std::size_t>(it - splits.begin())];
  } else {
    wanted = parseIndexRanges(spec, "--problems", last);
  }
  std::vector<BenchmarkProblem> out;
  std::vector<int> absent;
  for (int k : wanted) {
    const auto it = by_index.find(k);
    if (it == by_index.end()) absent.push_back(k);
    else out.push_back(std::move(problems[it->second]));
  }
  if (!absent.empty())
    throw InputError("--problems", "", "'" + spec + "': " + dataset.string() + " has no problem(s) " + indexRangesText(absent));
  if (out.empty()) throw InputError("--problems", "", "'" + spec + "': selects no problems");
  return out;
}

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

std::string hostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string cpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  int cores = 0;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      ++cores;
      if (model.empty()) model = line.substr(line.find(':') + 2);
    }
  }
  return "Model name: " + (model.empty() ? std::string("unknown") : model) + "\nCPU(s): " + std::to_string(cores) + "\n";
}

std::string localDate() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

double residentMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // kB -> MB
}

struct Task {
  std::size_t problem = 0;
  std::size_t planner = 0;
  int run = 0;
  std::uint64_t seed = 0;
};

// The settings and progress property names of a planner on a problem (OMPL's "common
// properties"), from a context built once before the runs.
PlannerRecord describePlanner(const PlanningProblem& problem, const PlannerConfig& config, const BenchmarkOptions& o,
                              std::string* setup_info) {
  PlanningContext ctx(problem, config, o.segment_fraction, o.seed);
  PlannerRecord rec;
  rec.name = config.name;
  std::map<std::string, std::string> params;
  ctx.planner()->params().getParams(params);
  ctx.spaceInformation()->params().getParams(params);
  if (const std::string e = experienceOf(config); !e.empty()) {
    params["experience"] = e;
    params["experience training problems"] = std::to_string(o.train.size());
  }
  for (const auto& kv : params) rec.settings.push_back(kv);
  const auto& progress = ctx.planner()->getPlannerProgressProperties();
  if (!progress.empty()) {
    for (const auto& [key, fn] : progress) {
      // OMPL names them "best cost REAL": split off the type.
      const auto space = key.rfind(' ');
      rec.progress_properties.push_back({key.substr(0, space), space == std::string::npos ? "REAL" : key.substr(space + 1)});
    }
    rec.progress_properties.push_back({"time", "REAL"});
  }
  if (setup_info) {
    std::ostringstream s;
    ctx.simpleSetup().print(s);
    *setup_info = s.str();
  }
  return rec;
}

void add(RunRecord& r, const std::string& name, const std::string& type, const std::string& value) {
  r.properties.push_back({name, type, value});
}

// One run, as OMPL's Benchmark records it, plus mbm's re-validation and collision counts.
RunRecord runOnce(const PlanningProblem& problem, const PlannerConfig& config, const BenchmarkOptions& o,
                  const Task& task, const fs::path& experience_file, bool& solved_out) {
  RunRecord rec;
  rec.run_index = task.run;
  solved_out = false;
  using clock = std::chrono::steady_clock;
  // The run's clock starts once the first attempt's context is made (as OMPL's Benchmark times
  // solve() alone): that set-up (state space, checker, planner) is recorded on its own as
  // `setup time`. Later attempts count wholly.
  const auto setup0 = clock::now();
  auto t0 = setup0;
  double setup_time = 0.0;
  auto seconds = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  double next_sample = o.progress_interval;
  const ob::Planner::PlannerProgressProperties* progress_fns = nullptr;
  auto sample = [&](double at) {
    std::vector<std::string> values;
    for (const auto& [key, fn] : *progress_fns) values.push_back(fn());
    values.push_back(num(at));
    rec.progress.push_back(std::move(values));
  };
  // The planner evaluates the termination condition every iteration, in its own thread:
  // sampling progress there needs no second thread and no locking.
  ob::PlannerTerminationCondition ptc([&] {
    const double now = seconds();
    if (!progress_fns->empty() && now >= next_sample) {
      sample(now);
      next_sample += o.progress_interval;
    }
    return now >= o.timeout || (o.stop && o.stop->load());
  });

  // As `mbm plan` does: a path that fails re-validation came from motions checked too
  // coarsely, so the run plans again at half the resolution with the time it has left. The
  // run's time is the time to a valid path; the other properties describe the last attempt.
  std::unique_ptr<PlanningContext> ctx_ptr;
  ob::PlannerStatus status = ob::PlannerStatus::UNKNOWN;
  double time = 0.0;
  double fraction = o.segment_fraction;
  std::size_t earlier_checks = 0;
  unsigned attempts = 0;
  std::size_t experience_paths = 0;
  bool revalidated = false;
  for (;;) {
    if (ctx_ptr) earlier_checks += ctx_ptr->collisionChecks();
    ctx_ptr = std::make_unique<PlanningContext>(problem, config, fraction,
                                                attempts == 0 ? task.seed : deriveSeed(task.seed, attempts), experience_file);
    ++attempts;
    PlanningContext& c = *ctx_ptr;
    // An experience planner plans on several threads at once, each evaluating the termination
    // condition: no progress samples there.
    static const ob::Planner::PlannerProgressProperties none;
    progress_fns = c.experience() ? &none : &c.planner()->getPlannerProgressProperties();
    if (attempts == 1) {
      experience_paths = c.experiences();  // before this run's solve adds to it (Lightning)
      t0 = clock::now();
      setup_time = std::chrono::duration<double>(t0 - setup0).count();
    }
    if (!c.startValid()) {
      status = ob::PlannerStatus::INVALID_START;
      break;
    }
    if (!c.goalValid()) {
      status = ob::PlannerStatus::INVALID_GOAL;
      break;
    }
    try {
      status = c.simpleSetup().solve(ptc);
    } catch (const std::exception& e) {
      status = ob::PlannerStatus::CRASH;
      warn("planner " + config.name + " crashed on " + problem.name() + ": " + e.what());
    }
    time = seconds();
    og::SimpleSetup& s = c.simpleSetup();
    revalidated = s.haveExactSolutionPath() &&
                  pathValid(problem, c.states(s.getSolutionPath()), o.validation_fraction);
    if (!s.haveExactSolutionPath() || revalidated || fraction <= o.validation_fraction || time >= o.timeout ||
        (o.stop && o.stop->load()))
      break;
    fraction = std::max(fraction / 2, o.validation_fraction);
  }
  PlanningContext& ctx = *ctx_ptr;
  og::SimpleSetup& ss = ctx.simpleSetup();
  const ob::PlannerPtr& planner = ctx.planner();
  const bool exact = ss.haveExactSolutionPath();
  bool certified = true;  // unless certification (o.certify) says otherwise
  add(rec, "time", "REAL", num(time));
  add(rec, "setup time", "REAL", num(setup_time));
  add(rec, "memory", "REAL", num(residentMb()));
  add(rec, "status", "ENUM", std::to_string(static_cast<int>(static_cast<ob::PlannerStatus::StatusType>(status))));
  add(rec, "valid segment fraction", "REAL",
      num(ctx.spaceInformation()->getMotionValidator()->getValidMotionFraction()));
  add(rec, "planning attempts", "INTEGER", std::to_string(attempts));
  if (ctx.experience()) add(rec, "experience paths", "INTEGER", std::to_string(experience_paths));
  if (ss.haveSolutionPath()) {
    og::PathGeometric& path = ss.getSolutionPath();
    auto strictCheck = [&] {
      const unsigned factor = ss.getStateSpace()->getValidSegmentCountFactor();
      ss.getStateSpace()->setValidSegmentCountFactor(factor * 4);
      const bool ok = path.check();
      ss.getStateSpace()->setValidSegmentCountFactor(factor);
      return ok;
    };
    add(rec, "approximate solution", "BOOLEAN", ss.getProblemDefinition()->hasApproximateSolution() ? "1" : "0");
    add(rec, "solution difference", "REAL", num(ss.getProblemDefinition()->getSolutionDifference()));
    add(rec, "solution length", "REAL", num(path.length()));
    add(rec, "solution smoothness", "REAL", num(path.smoothness()));
    add(rec, "solution clearance", "REAL", num(path.clearance()));
    add(rec, "solution segments", "INTEGER", std::to_string(path.getStateCount() - 1));
    add(rec, "correct solution", "BOOLEAN", path.check() ? "1" : "0");
    add(rec, "correct solution strict", "BOOLEAN", strictCheck() ? "1" : "0");
    // Free in continuous time (exact solutions: an approximate one ends elsewhere).
    auto certifyInto = [&](const std::string& prefix) {
      if (!o.certify || !exact) return true;
      const PathCertificate c = certifyPath(problem, ctx.states(path));
      add(rec, prefix + "solution certified", "BOOLEAN", c.certified ? "1" : "0");
      if (c.certified) add(rec, prefix + "solution min clearance", "REAL", num(c.min_clearance));
      return c.certified;
    };
    certified = certifyInto("");
    if (o.simplify) {
      const auto s0 = clock::now();
      ss.getPathSimplifier()->simplify(path, 1.0);
      add(rec, "simplification time", "REAL", num(std::chrono::duration<double>(clock::now() - s0).count()));
      add(rec, "simplified solution length", "REAL", num(path.length()));
      add(rec, "simplified solution smoothness", "REAL", num(path.smoothness()));
      add(rec, "simplified solution clearance", "REAL", num(path.clearance()));
      add(rec, "simplified solution segments", "INTEGER", std::to_string(path.getStateCount() - 1));
      add(rec, "simplified correct solution", "BOOLEAN", path.check() ? "1" : "0");
      add(rec, "simplified correct solution strict", "BOOLEAN", strictCheck() ? "1" : "0");
      certifyInto("simplified ");
    }
  }
  // "solved" counts only exact solutions that are also valid at the finer resolution, and
  // (unless turned off) free in continuous time.
  solved_out = exact && revalidated && certified;
  add(rec, "solved", "BOOLEAN", solved_out ? "1" : "0");
  add(rec, "solution revalidated", "BOOLEAN", revalidated ? "1" : "0");
  ob::PlannerData pd(ctx.spaceInformation());
  planner->getPlannerData(pd);
  add(rec, "graph states", "INTEGER", std::to_string(pd.numVertices()));
  add(rec, "graph motions", "INTEGER", std::to_string(pd.numEdges()));
  for (const auto& [key, value] : pd.properties) {
    const auto space = key.rfind(' ');
    if (space == std::string::npos) continue;
    add(rec, key.substr(0, space), key.substr(space + 1), value);
  }
  add(rec, "collision checks", "INTEGER", std::to_string(earlier_checks + ctx.collisionChecks()));
  return rec;
}

// The experience database of planner `config` in o.out_dir/experience/, trained on o.train
// (once: a finished training is recorded beside it and not repeated on --resume).
fs::path trainExperience(const PlannerConfig& config, const BenchmarkOptions& o) {
  std::string name = logFileName(config.name);
  name = name.substr(0, name.size() - 4);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  const fs::path dir = o.out_dir / "experience";
  const fs::path file = dir / (name + ".db"), marker = dir / (name + ".trained");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "", "cannot create the folder: " + ec.message());
  std::string trained;
  for (const BenchmarkProblem& p : o.train) trained += p.name + "\n";
  trained += o.experience.empty() ? "" : "from " + o.experience.string() + "\n";
  if (fs::exists(marker, ec) && readTextFile(marker) == trained && (o.train.empty() || fs::exists(file, ec)))
    return file;  // trained before (--resume)
  fs::remove(file, ec);  // a training cut short starts again
  if (!o.experience.empty()) {
    if (!fs::exists(o.experience, ec))
      throw InputError(o.experience.string(), "", "no such experience database (expected a file a benchmark with "
                                                  "--train wrote, OUT/experience/PLANNER.db)");
    fs::copy_file(o.experience, file, fs::copy_options::overwrite_existing, ec);
    if (ec) throw InputError(file.string(), "", "cannot copy the experience database: " + ec.message());
  }
  for (std::size_t k = 0; k < o.train.size(); ++k) {
    if (o.stop && o.stop->load()) throw InputError(file.string(), "", "training interrupted");
    const PlanningProblem& problem = *o.train[k].problem;
    if (!problem.hasGoalState()) continue;
    PlanningContext ctx(problem, config, o.segment_fraction, deriveSeed(o.seed, 0x747261696e000000ULL + k), file);
    if (!ctx.startValid() || !ctx.goalValid()) continue;
    const auto t0 = std::chrono::steady_clock::now();
    ob::PlannerTerminationCondition ptc([&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= o.timeout ||
             (o.stop && o.stop->load());
    });
    ctx.simpleSetup().solve(ptc);
    og::SimpleSetup& ss = ctx.simpleSetup();
    if (ss.haveExactSolutionPath() && pathValid(problem, ctx.states(ss.getSolutionPath()), o.validation_fraction) &&
        !ctx.recordExperience())
      throw InputError(file.string(), "", "cannot write the experience database");
  }
  writeFileAtomic(marker, trained);
  return file;
}

}  // namespace

BenchmarkSummary runBenchmark(const std::vector<BenchmarkProblem>& problems, const BenchmarkOptions& o) {
  if (o.planners.empty()) throw InputError("--planners", "", "no planners to benchmark");
  if (problems.empty()) throw InputError("benchmark", "", "no problems to benchmark");
  if (o.runs < 1) throw InputError("--runs", "", "expected at least 1 run");
  if (!(o.timeout > 0)) throw InputError("--timeout", "", "expected a positive number of seconds");
  limits::checkBenchmarkFlags(o.runs, o.threads, o.timeout);
  initOmpl(o.seed);

  BenchmarkSummary summary;
  summary.database = o.out_dir / "results.db";
  summary.logs_dir = o.out_dir / "logs";
  summary.csv = o.out_dir / "summary.csv";
  std::error_code ec;
  if (!o.resume && fs::exists(summary.database, ec))
    throw InputError(summary.database.string(), "",
                     "already exists: pass --resume to continue it, or choose another --out folder");
  // Describe every planner on every problem first: bad configurations fail here, before any
  // file is written.
  std::vector<ExperimentRecord> experiments(problems.size());
  std::vector<int> experiment_ids(problems.size());
  std::vector<std::vector<PlannerRecord>> planner_records(problems.size());
  const std::string host = hostName(), cpu = cpuInfo(), date = localDate(), version = versionString();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    ExperimentRecord& e = experiments[i];
    e.name = problems[i].name;
    e.parameters = problems[i].parameters;
    if (!o.robot_name.empty()) e.parameters.push_back({"robot", "TEXT", o.robot_name});
    e.parameters.push_back({"planning_group", "TEXT", problems[i].problem->group().name});
    e.version = version;
    e.host = host;
    e.cpu_info = cpu;
    e.start_date = date;
    e.seed = o.seed;
    e.time_limit = o.timeout;
    e.memory_limit = 0.0;
    e.run_count = o.runs;
    for (std::size_t j = 0; j < o.planners.size(); ++j) {
      if (!problems[i].problem->hasGoalState())
        throw InputError(problems[i].name, "goal_constraints",
                         "IK found no collision-free state for this pose goal");
      planner_records[i].push_back(describePlanner(*problems[i].problem, o.planners[j], o, j == 0 ? &e.setup_info : nullptr));
    }
  }
  // The settings, for --resume and mbm merge: a folder continues only the benchmark it holds.
  BenchmarkManifest manifest;
  manifest.version = version;
  manifest.robot = o.robot_name;
  for (const BenchmarkProblem& p : problems) manifest.problems.push_back(p.name);
  for (const PlannerRecord& p : planner_records.front()) manifest.planners.push_back(p.name);
  manifest.runs = o.runs;
  manifest.timeout = o.timeout;
  manifest.seed = o.seed;
  manifest.segment_fraction = o.segment_fraction;
  manifest.validation_fraction = o.validation_fraction;
  manifest.simplify = o.simplify;
  manifest.certify = o.certify;
  manifest.shard = o.shard;
  for (const BenchmarkProblem& p : o.train) manifest.train.push_back(p.name);
  if (auto old = loadBenchmarkManifest(o.out_dir)) {
    old->runs = manifest.runs;  // --resume may add runs per problem and planner
    if (old->json(false, false) != manifest.json(false, false))
      throw InputError((o.out_dir / "benchmark.json").string(), "",
                       "the folder holds a benchmark with other settings (problems, planners, timeout, seed or "
                       "checking): choose another --out folder");
    if (!(old->shard == o.shard))
      throw InputError((o.out_dir / "benchmark.json").string(), "shard",
                       "the folder holds " + (old->shard.whole() ? std::string("a whole benchmark") : "shard " + old->shard.text()) +
                           ", not " + (o.shard.whole() ? std::string("the whole benchmark") : "shard " + o.shard.text()));
  } else if (fs::exists(summary.database, ec) && !o.shard.whole()) {
    throw InputError(summary.database.string(), "", "holds a benchmark that is not shard " + o.shard.text() +
                                                        ": choose another --out folder");
  }
  fs::create_directories(summary.logs_dir, ec);
  if (ec) throw InputError(o.out_dir.string(), "", "cannot create the folder: " + ec.message());
  writeFileAtomic(o.out_dir / "benchmark.json", manifest.json());
  ResultsDatabase db(summary.database);
  for (std::size_t i = 0; i < problems.size(); ++i) experiment_ids[i] = db.addExperiment(experiments[i]);

  // Experience planners: a database each, trained on o.train before the runs.
  std::vector<fs::path> experience_files(o.planners.size());
  for (std::size_t j = 0; j < o.planners.size(); ++j)
    if (!experienceOf(o.planners[j]).empty()) experience_files[j] = trainExperience(o.planners[j], o);

  std::vector<Task> tasks;
  BenchmarkProgress progress;
  for (std::size_t i = 0; i < problems.size(); ++i)
    for (std::size_t j = 0; j < o.planners.size(); ++j)
      for (int k = 0; k < o.runs; ++k) {
        const std::uint64_t index = (i * o.planners.size() + j) * static_cast<std::uint64_t>(o.runs) + static_cast<std::uint64_t>(k);
        if (!o.shard.owns(index)) continue;  // another shard's
        if (db.hasRun(experiment_ids[i], planner_records[i][j].name, k)) {
          ++progress.skipped;
          continue;
        }
        tasks.push_back({i, j, k, deriveSeed(o.seed, index)});
      }
  progress.total = tasks.size();
  const auto t0 = std::chrono::steady_clock::now();
  std::mutex sink;
  if (o.on_progress) o.on_progress(progress);

  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  auto worker = [&] {
    while (true) {
      const std::size_t t = next++;
      if (t >= tasks.size()) return;
      const Task& task = tasks[t];
      if (o.stop && o.stop->load()) return;
      try {
        bool solved = false;
        RunRecord rec =
            runOnce(*problems[task.problem].problem, o.planners[task.planner], o, task, experience_files[task.planner], solved);
        if (o.stop && o.stop->load()) return;  // cut short: not a real run, not recorded
        std::lock_guard<std::mutex> lock(sink);
        db.addRun(experiment_ids[task.problem], planner_records[task.problem][task.planner], rec);
        ++progress.done;
        progress.solved += solved ? 1 : 0;
        progress.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (o.on_progress) o.on_progress(progress);
      } catch (...) {
        std::lock_guard<std::mutex> lock(sink);
        if (!failure) failure = std::current_exception();
        next = tasks.size();  // stop the others after their current run
        return;
      }
    }
  };
  unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, tasks.size())));
  std::vector<WorkerThread> pool;  // deep stacks: OMPL's planners recurse
  for (unsigned w = 0; w < threads; ++w) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);

  // Logs and CSV from everything recorded, resumed runs included.
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    ExperimentRecord& e = experiments[i];
    e.total_time = total;
    db.finishExperiment(experiment_ids[i], total, o.runs);
    e.planners = db.loadRuns(experiment_ids[i]);
    writeOmplLog(e, summary.logs_dir / logFileName(e.name));
  }
  writeRunsCsv(experiments, summary.csv);
  summary.progress = progress;
  summary.interrupted = o.stop && o.stop->load();
  return summary;
}

}  // namespace mbm
