// The Python module `mbm` (pybind11): robots, problems and datasets, collision checks of one state
// or a batch (numpy, the GIL released), planning, generation with progress callbacks, benchmarks
// and their results. A thin front end like the CLI: every call goes to the engine; an InputError
// becomes a ValueError with the same text. docs/PYTHON.md.
#include <mbm/benchmark.h>
#include <mbm/benchmark_results.h>
#include <mbm/collision.h>
#include <mbm/error.h>
#include <mbm/export.h>
#include <mbm/generator.h>
#include <mbm/kinematics.h>
#include <mbm/paths.h>
#include <mbm/planning.h>
#include <mbm/problem_check.h>
#include <mbm/problem_config.h>
#include <mbm/request.h>
#include <mbm/scene.h>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <mutex>
#include <chrono>
#include <thread>

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

using namespace mbm;

// As the CLI's --packages: the folders in front of $MBM_PACKAGE_PATH, the first given first.
ResourceResolver resolverFor(const std::vector<std::string>& packages) {
  ResourceResolver r = ResourceResolver::fromEnvironment();
  for (auto it = packages.rbegin(); it != packages.rend(); ++it) r.addSearchPath(*it);
  return r;
}

struct Robot {
  RobotModelPtr model;
  std::vector<std::string> packages;
};

// Collision contexts (and their scratch states) kept between calls, one per calling thread at a
// time: making one per call cost a sixth of a 1 000-state batch.
struct ContextPool {
  struct Entry {
    CollisionContext ctx;
    KinematicState scratch, rows_state;
    Entry(const PlanningProblem& p) : ctx(p.world()), scratch(p.model()), rows_state(p.model()) {
      scratch.setPositions(p.startState());
      rows_state.setPositions(p.startState());
    }
  };
  std::mutex mutex;
  std::vector<std::unique_ptr<Entry>> free;
  std::unique_ptr<Entry> take(const PlanningProblem& p) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!free.empty()) {
        auto e = std::move(free.back());
        free.pop_back();
        return e;
      }
    }
    return std::make_unique<Entry>(p);
  }
  void give(std::unique_ptr<Entry> e) {
    std::lock_guard<std::mutex> lock(mutex);
    free.push_back(std::move(e));
  }
};

struct Problem {
  PlanningProblemPtr problem;
  std::vector<std::string> joints;
  std::string name;
  std::shared_ptr<ContextPool> pool = std::make_shared<ContextPool>();
};

Problem makeProblem(const RobotModelPtr& model, const PlanningScene& scene, const MotionPlanRequest& request,
                    const std::string& name) {
  Problem p;
  p.problem = PlanningProblem::create(model, scene, request, {}, name);
  p.joints = groupJointNames(*model, p.problem->group());
  p.name = name;
  return p;
}

py::array_t<double> toArray(const VecX& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> toArray(const std::vector<VecX>& rows, std::size_t dof) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(dof)});
  double* out = a.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < dof; ++j) out[i * dof + j] = rows[i][static_cast<Eigen::Index>(j)];
  return a;
}

// Collision verdicts of group states (rows of `states`), the other joints at the start's values:
// 1 free, 0 colliding. The GIL is released while the engine checks.
py::array_t<bool> check(const Problem& p, py::array_t<double, py::array::c_style | py::array::forcecast> states,
                        bool one_at_a_time) {
  const std::size_t dof = p.joints.size();
  const bool one = states.ndim() == 1;
  if ((one && static_cast<std::size_t>(states.shape(0)) != dof) ||
      (!one && (states.ndim() != 2 || static_cast<std::size_t>(states.shape(1)) != dof)))
    throw InputError("check", "states",
                     "expected " + std::to_string(dof) + " joint values per state (" + p.name + "'s group), as an "
                     "array of shape (" + std::to_string(dof) + ",) or (n, " + std::to_string(dof) + ")");
  const std::size_t n = one ? 1 : static_cast<std::size_t>(states.shape(0));
  const double* in = states.data();
  const RobotModel& model = *p.problem->model();
  const std::size_t vars = static_cast<std::size_t>(model.variableCount());
  std::vector<double> rows(n * vars);
  std::vector<std::uint8_t> valid(n, 0);
  {
    py::gil_scoped_release release;
    auto e = p.pool->take(*p.problem);
    KinematicState& s = e->rows_state;
    for (std::size_t i = 0; i < n; ++i) {
      s.setGroupPositions(p.problem->group(), in + i * dof);
      std::copy(s.positions().data(), s.positions().data() + vars, rows.begin() + static_cast<std::ptrdiff_t>(i * vars));
    }
    if (one_at_a_time) {  // as `mbm check` checks a state: isValid, no sphere batches
      for (std::size_t i = 0; i < n; ++i) {
        e->scratch.setPositions(Eigen::Map<const VecX>(rows.data() + i * vars, static_cast<Eigen::Index>(vars)));
        valid[i] = e->ctx.isValid(e->scratch) ? 1 : 0;
      }
    } else {
      e->ctx.validStates(e->scratch, rows.data(), n, vars, valid.data());
    }
    p.pool->give(std::move(e));
  }
  py::array_t<bool> out(static_cast<py::ssize_t>(n));
  for (std::size_t i = 0; i < n; ++i) out.mutable_data()[i] = valid[i] != 0;
  return out;
}

// The engine's time for the same checks as check(states) without Python (rows built once, then
// validStates `repeats` times): the baseline of bench/python_checks.py.
double timeChecks(const Problem& p, py::array_t<double, py::array::c_style | py::array::forcecast> states, int repeats) {
  const std::size_t dof = p.joints.size();
  if (states.ndim() != 2 || static_cast<std::size_t>(states.shape(1)) != dof || repeats < 1)
    throw InputError("_time_checks", "states", "expected an array (n, " + std::to_string(dof) + ") and repeats >= 1");
  const std::size_t n = static_cast<std::size_t>(states.shape(0));
  const std::size_t vars = static_cast<std::size_t>(p.problem->model()->variableCount());
  std::vector<double> rows(n * vars);
  KinematicState s(p.problem->model());
  s.setPositions(p.problem->startState());
  for (std::size_t i = 0; i < n; ++i) {
    s.setGroupPositions(p.problem->group(), states.data() + i * dof);
    std::copy(s.positions().data(), s.positions().data() + vars, rows.begin() + static_cast<std::ptrdiff_t>(i * vars));
  }
  std::vector<std::uint8_t> valid(n);
  py::gil_scoped_release release;
  CollisionContext ctx(p.problem->world());
  KinematicState scratch(p.problem->model());
  scratch.setPositions(p.problem->startState());
  ctx.validStates(scratch, rows.data(), n, vars, valid.data());  // warm
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) ctx.validStates(scratch, rows.data(), n, vars, valid.data());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

py::dict planProblem(const Problem& p, const std::string& planner, double timeout, std::uint64_t seed,
                     const std::string& config) {
  const PlannerRegistry registry = config.empty() ? PlannerRegistry() : PlannerRegistry::fromYaml(config);
  const PlannerConfig pc = registry.resolve(planner);
  PlanningOptions o;
  o.timeout = timeout;
  o.seed = seed;
  PlanResult r;
  {
    py::gil_scoped_release release;
    r = plan(*p.problem, pc, o);
  }
  py::dict d;
  d["status"] = to_string(r.status);
  d["solved"] = r.solved();
  d["time"] = r.plan_time;
  d["length"] = r.length;
  d["collision_checks"] = r.collision_checks;
  d["path"] = toArray(r.path, p.joints.size());
  return d;
}

// The robot given, else the dataset's.
RobotModelPtr modelFor(const fs::path& dir, const std::optional<Robot>& robot, const ResourceResolver& resolver) {
  return robot ? robot->model : loadRobot(datasetRobot(dir, "", resolver, "robot"), resolver, false);
}

std::vector<Problem> loadDataset(const fs::path& dir, const std::optional<Robot>& robot,
                                 const std::vector<std::string>& packages, bool sensed) {
  const ResourceResolver resolver = resolverFor(packages);
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "no such folder (expected a dataset folder)");
  const RobotModelPtr model = modelFor(dir, robot, resolver);
  std::vector<Problem> out;
  for (BenchmarkProblem& b : loadBenchmarkProblems(model, dir, resolver, {}, sensed)) {
    Problem p;
    p.problem = b.problem;
    p.joints = groupJointNames(*model, b.problem->group());
    p.name = b.name;
    out.push_back(std::move(p));
  }
  return out;
}

py::dict generate(const fs::path& config_file, const fs::path& out, int samples, std::uint64_t seed, unsigned jobs,
                  bool verify, double timeout, const std::optional<py::function>& progress,
                  const std::vector<std::string>& packages) {
  const ResourceResolver resolver = resolverFor(packages);
  const ProblemConfig config = loadProblemConfig(config_file, resolver);
  GeneratorOptions g;
  g.verify = verify;
  g.planner_timeout = timeout;
  const auto generator = ProblemGenerator::create(config, resolver, g);
  GenerateOptions o;
  o.samples = samples;
  o.seed = seed;
  o.threads = jobs;
  o.out_dir = out;
  o.robot = config.robot_file.empty() ? config.robot_description : config.robot_file.string();
  o.version = versionString();
  std::atomic<bool> stop{false};
  o.stop = &stop;
  if (progress) {
    // Called from the worker threads (one at a time): the GIL taken for the call; an exception
    // in the callback stops the generation.
    const py::function fn = *progress;
    o.on_progress = [fn, &stop](const GenerateProgress& p) {
      py::gil_scoped_acquire acquire;
      try {
        fn(p.done, p.total);
      } catch (py::error_already_set&) {
        stop = true;
      }
    };
  }
  GenerationSummary s;
  {
    py::gil_scoped_release release;
    s = generateDataset(*generator, o, resolver);
  }
  if (progress && stop) throw py::value_error("generation stopped: the progress callback raised");
  py::dict d;
  d["problems"] = s.stats.problems;
  d["skipped"] = s.progress.skipped;
  d["failed"] = s.failed;
  d["attempts"] = s.stats.attempts;
  d["seconds"] = s.seconds;
  d["out"] = out;
  return d;
}

py::dict benchmark(const fs::path& dataset, const std::string& planners, int runs, double timeout, const fs::path& out,
                   unsigned jobs, std::uint64_t seed, const std::optional<Robot>& robot, const std::string& config,
                   const std::string& problems, const std::string& train, const std::string& experience,
                   const std::vector<std::string>& packages) {
  const ResourceResolver resolver = resolverFor(packages);
  const auto manifest = loadDatasetManifest(dataset, resolver);
  const RobotModelPtr model = modelFor(dataset, robot, resolver);
  fs::path ompl = config.empty() ? fs::path() : resolver.resolve(config);
  if (ompl.empty() && manifest) ompl = manifest->ompl_file;
  const PlannerRegistry registry = ompl.empty() ? PlannerRegistry() : PlannerRegistry::fromYaml(ompl);
  BenchmarkOptions o;
  for (const std::string& spec : PlannerRegistry::splitSpecs(planners))
    for (PlannerConfig& pc : registry.resolveSweep(spec)) o.planners.push_back(std::move(pc));
  o.runs = runs;
  o.timeout = timeout;
  o.threads = jobs;
  o.seed = seed;
  o.out_dir = out;
  o.robot_name = model->name();
  const auto every = loadBenchmarkProblems(model, dataset, resolver);
  const Splits splits = manifest ? manifest->split : Splits{};
  const int samples = manifest ? manifest->samples : 0;
  const auto all = problems.empty() ? every : selectProblems(every, problems, splits, samples, dataset);
  if (!train.empty()) o.train = selectProblems(every, train, splits, samples, dataset);
  o.experience = experience;  // (a string: pathlib turns an empty path into ".")
  BenchmarkSummary s;
  {
    py::gil_scoped_release release;
    s = runBenchmark(all, o);
  }
  py::dict d;
  d["runs"] = s.progress.done;
  d["solved"] = s.progress.solved;
  d["database"] = s.database;
  d["logs"] = s.logs_dir;
  d["csv"] = s.csv;
  return d;
}

// Every run of a results.db: one dict per run, its properties by name (numbers as floats or
// ints, booleans as bool, the rest as text).
py::list readResults(const fs::path& file) {
  if (!fs::exists(file)) throw InputError(file.string(), "", "no such results database");
  const ResultsDatabase db(file);
  py::list out;
  for (const auto& [id, e] : db.experiments())
    for (const PlannerRecord& p : db.loadRuns(id))
      for (const RunRecord& r : p.runs) {
        py::dict d;
        d["experiment"] = e.name;
        d["planner"] = p.name;
        d["run"] = r.run_index;
        for (const Property& q : r.properties) {
          try {
            if (q.type == "BOOLEAN") d[q.name.c_str()] = q.value == "1";
            else if (q.type == "INTEGER" || q.type == "ENUM") d[q.name.c_str()] = std::stoll(q.value);
            else if (q.type == "REAL") d[q.name.c_str()] = std::stod(q.value);
            else d[q.name.c_str()] = q.value;
          } catch (const std::exception&) {
            d[q.name.c_str()] = q.value;  // "nan", "" and the like as written
          }
        }
        out.append(d);
      }
  return out;
}

}  // namespace

PYBIND11_MODULE(mbm, m) {
  m.doc() = "mbm: generate motion-planning datasets and benchmark planners on them (docs/PYTHON.md)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<Robot>(m, "Robot", "A robot model (immutable; shared by threads)")
      .def_property_readonly("name", [](const Robot& r) { return r.model->name(); })
      .def_property_readonly("groups",
                             [](const Robot& r) {
                               std::vector<std::string> g;
                               for (const GroupModel& gm : r.model->groups()) g.push_back(gm.name);
                               return g;
                             })
      .def("joint_names",
           [](const Robot& r, const std::string& group) {
             const GroupModel* g = r.model->findGroup(group);
             if (!g) throw InputError("group", "", "unknown group '" + group + "' of robot " + r.model->name());
             return groupJointNames(*r.model, *g);
           },
           py::arg("group"))
      .def("__repr__", [](const Robot& r) { return "<mbm.Robot " + r.model->name() + ">"; });

  m.def("load_robot",
        [](const std::string& spec, const std::vector<std::string>& packages) {
          const ResourceResolver resolver = resolverFor(packages);
          return Robot{loadRobot(spec, resolver, false), packages};
        },
        py::arg("robot"), py::arg("packages") = std::vector<std::string>{},
        "A built-in robot by name (panda, ur5, fetch, baxter, shadowhand), a robot description YAML or a URDF. "
        "packages: folders for package:// URIs (before $MBM_PACKAGE_PATH).");

  py::class_<Problem>(m, "Problem", "A planning problem: scene, start, goal (immutable)")
      .def_readonly("name", &Problem::name)
      .def_readonly("joint_names", &Problem::joints)
      .def_property_readonly("start", [](const Problem& p) { return toArray(p.problem->start()); })
      .def_property_readonly("goal", [](const Problem& p) { return toArray(p.problem->goal()); })
      .def_property_readonly("group", [](const Problem& p) { return p.problem->group().name; })
      .def("check", &check, py::arg("states"), py::arg("one_at_a_time") = false,
           "Collision verdicts of group states: an array (dof,) or (n, dof) -> bool array (n,), True when free. "
           "The other joints keep the start's values. Releases the GIL. one_at_a_time: each state as `mbm check` "
           "checks one (the same verdicts, slower).")
      .def("_time_checks", &timeChecks, py::arg("states"), py::arg("repeats"),
           "Seconds the engine takes for `repeats` batch checks of these states, without Python (a benchmark's "
           "baseline).")
      .def("plan", &planProblem, py::arg("planner") = "RRTConnect", py::arg("timeout") = 10.0, py::arg("seed") = 1,
           py::arg("config") = "",
           "Plans with an OMPL planner spec (RRTConnect:range=0.5, mbm::RRTConnect, ...; config: an ompl_planning.yaml "
           "for its config names). Returns status, solved, time, length, collision_checks, path (n, dof).")
      .def("__repr__", [](const Problem& p) { return "<mbm.Problem " + p.name + ">"; });

  m.def("load_problem",
        [](const Robot& robot, const fs::path& scene, const fs::path& request) {
          const ResourceResolver resolver = resolverFor(robot.packages);
          return makeProblem(robot.model, loadPlanningScene(scene, resolver), loadMotionPlanRequest(request, resolver),
                             request.string());
        },
        py::arg("robot"), py::arg("scene"), py::arg("request"), "A problem from a scene YAML and a request YAML.");
  m.def("load_dataset", &loadDataset, py::arg("dataset"), py::arg("robot") = std::nullopt,
        py::arg("packages") = std::vector<std::string>{}, py::arg("sensed") = false,
        "Every problem of a dataset folder (its robot from config.yaml unless given).");
  m.def("generate", &generate, py::arg("config"), py::arg("out"), py::arg("samples") = 0, py::arg("seed") = 1,
        py::arg("jobs") = 0, py::arg("verify") = true, py::arg("timeout") = 10.0, py::arg("progress") = std::nullopt,
        py::arg("packages") = std::vector<std::string>{},
        "mbm generate: a dataset folder from a problem config. progress(done, total) is called as problems finish "
        "(from worker threads, with the GIL). Returns the counts.");
  m.def("benchmark", &benchmark, py::arg("dataset"), py::arg("planners") = "RRTConnect", py::arg("runs") = 10,
        py::arg("timeout") = 10.0, py::arg("out"), py::arg("jobs") = 0, py::arg("seed") = 1,
        py::arg("robot") = std::nullopt, py::arg("config") = "", py::arg("problems") = "", py::arg("train") = "",
        py::arg("experience") = "", py::arg("packages") = std::vector<std::string>{},
        "mbm benchmark: every problem x planner x run on worker threads (the GIL released); problems and train as "
        "--problems and --train (experience planners). Returns the outputs' paths.");
  m.def("read_results", &readResults, py::arg("database"),
        "Every run of a results.db as a dict: experiment, planner, run and each property by name.");
  m.def("export", [](const fs::path& dataset, const fs::path& out, int waypoints, const std::optional<Robot>& robot,
                     const std::vector<std::string>& packages) {
          const ResourceResolver resolver = resolverFor(packages);
          const RobotModelPtr model = modelFor(dataset, robot, resolver);
          ExportOptions o;
          o.format = out.extension() == ".npz" ? "npz" : "hdf5";
          o.waypoints = waypoints;
          py::gil_scoped_release release;
          return exportDataset(model, dataset, out, o, resolver).problems;
        },
        py::arg("dataset"), py::arg("out"), py::arg("waypoints") = 32, py::arg("robot") = std::nullopt,
        py::arg("packages") = std::vector<std::string>{}, "mbm export: FILE.npz or FILE.h5 (docs/EXPORT.md).");
  m.attr("__version__") = versionString();
}
