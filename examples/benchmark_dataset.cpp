// Benchmarks planners on a dataset folder with mbm's C++ API: what `mbm benchmark` does, in the
// shape of the original MotionBenchMaker's C++ Setup example.
//
//   benchmark_dataset ROBOT DATASET OUT [RUNS] [TIMEOUT]
//
// ROBOT is a robot description YAML, a URDF or a built-in robot (`panda`); DATASET a folder of
// sceneNNNN.yaml + requestNNNN.yaml. package:// URIs resolve through $MBM_PACKAGE_PATH.
#include <mbm/benchmark.h>
#include <mbm/error.h>
#include <mbm/paths.h>
#include <mbm/robot_model.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  const int runs = argc > 4 ? std::atoi(argv[4]) : 10;
  const double timeout = argc > 5 ? std::atof(argv[5]) : 10.0;  // seconds per run
  if (argc < 4 || runs < 1 || timeout <= 0.0) {
    std::fprintf(stderr, "usage: %s ROBOT DATASET OUT [RUNS] [TIMEOUT]\n", argv[0]);
    return 2;
  }
  try {
    const mbm::ResourceResolver resolver = mbm::ResourceResolver::fromEnvironment();
    // The robot and every problem of the dataset (each builds its collision world once).
    const mbm::RobotModelPtr robot = mbm::loadRobot(argv[1], resolver, /*visual_meshes=*/false);
    const std::vector<mbm::BenchmarkProblem> problems = mbm::loadBenchmarkProblems(robot, argv[2], resolver);

    // Planners by OMPL type, optionally with parameters ("RRTConnect:range=0.5"), or by the
    // config names of a MoveIt ompl_planning.yaml (mbm::PlannerRegistry::fromYaml).
    const mbm::PlannerRegistry registry;
    mbm::BenchmarkOptions options;
    options.planners = {registry.resolve("RRTConnect"), registry.resolve("BKPIECE")};
    options.runs = runs;
    options.timeout = timeout;
    options.out_dir = argv[3];
    options.robot_name = robot->name();
    options.on_progress = [](const mbm::BenchmarkProgress& p) {
      if (p.done == p.total) std::printf("%zu runs, %zu solved, %.1f s\n", p.done, p.solved, p.elapsed);
    };

    const mbm::BenchmarkSummary summary = mbm::runBenchmark(problems, options);
    std::printf("PlannerArena database: %s\nOMPL logs: %s\nCSV: %s\n", summary.database.c_str(),
                summary.logs_dir.c_str(), summary.csv.c_str());
    return 0;
  } catch (const mbm::InputError& e) {  // a bad file, robot or planner: one line naming it
    std::fprintf(stderr, "benchmark_dataset: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "benchmark_dataset: internal error: %s\n", e.what());
    return 3;
  }
}
