// mbm plan: one problem, one planner; prints status, time and length, optionally the path.
#include "commands.h"

#include <mbm/error.h>
#include <mbm/limits.h>
#include <mbm/log.h>
#include <mbm/planning.h>
#include <mbm/problem_check.h>
#include <mbm/problem_config.h>
#include <mbm/request.h>
#include <mbm/scene.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

namespace mbm::app {

namespace {

struct PlanOptionsCli {
  std::string robot, scene, request, planner, config, out;
  double timeout = 10.0;
  double segment_fraction = 0.005;
  std::uint64_t seed = 1;
  bool no_simplify = false;
  bool certify = false;
  unsigned interpolate = 0;
  bool json = false;
};

}  // namespace

CommandRun addPlanCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<PlanOptionsCli>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan one problem with one OMPL planner.\n"
      "  mbm plan --robot R --scene S.yaml --request Q.yaml [--planner P] [--timeout T] [--out path.yaml]\n"
      "P is an OMPL planner (RRTConnect, BKPIECE1, ...) or mbm::RRTConnect, a config name from --config, or either with\n"
      "parameters: RRTConnect:range=0.5. Default: the request's planner_id, else RRTConnect.\n"
      "Exit status: 0 solved, 1 not solved, 2 bad input.");
  cmd->add_option("--robot", o->robot, "Robot description YAML, URDF, or a built-in robot name")->required();
  cmd->add_option("--scene", o->scene, "PlanningScene YAML")->required();
  cmd->add_option("--request", o->request, "MotionPlanRequest YAML")->required();
  cmd->add_option("--planner", o->planner, "Planner or planner config (see above)");
  cmd->add_option("--config", o->config, "MoveIt ompl_planning.yaml with planner_configs");
  cmd->add_option("--timeout", o->timeout, "Planning time in seconds")->capture_default_str();
  cmd->add_option("--segment-fraction", o->segment_fraction,
                  "Motion checking resolution, fraction of the space's extent")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed for the planner's samplers")->capture_default_str();
  cmd->add_flag("--no-simplify", o->no_simplify, "Keep the planner's raw path");
  cmd->add_flag("--certify", o->certify,
                "Certify the path free in continuous time (conservative advancement; a path that is not is "
                "planned again at a finer resolution); prints its smallest clearance");
  cmd->add_option("--interpolate", o->interpolate, "Interpolate the path to at least N states");
  cmd->add_option("--out", o->out, "Write the path as a trajectory YAML (pathNNNN.yaml format)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  return [o, &global]() {
    const ResourceResolver resolver = makeResolver(global);
    const RobotModelPtr model = loadRobot(o->robot, resolver, false);
    const PlanningScene scene = loadPlanningScene(o->scene, resolver);
    validateSceneState(*model, scene, o->scene);
    const MotionPlanRequest request = loadMotionPlanRequest(o->request, resolver);
    // Without --config, a request in a generated dataset's folder resolves its planner_id by
    // the dataset's ompl_config, as mbm benchmark does.
    std::filesystem::path ompl_file = o->config.empty() ? std::filesystem::path() : resolver.resolve(o->config);
    if (ompl_file.empty()) {
      try {
        const auto manifest = loadDatasetManifest(std::filesystem::path(o->request).parent_path(), resolver);
        if (manifest) ompl_file = manifest->ompl_file;
      } catch (const InputError&) {
        // A folder's config.yaml that is no usable manifest: --robot is given, plan without it.
      }
    }
    const PlannerRegistry registry = ompl_file.empty() ? PlannerRegistry() : PlannerRegistry::fromYaml(ompl_file);
    std::string spec = o->planner;
    if (spec.empty()) {
      spec = "RRTConnect";
      if (!request.planner_id.empty() && registry.knows(request.planner_id)) spec = request.planner_id;
      else if (!request.planner_id.empty())
        warn(o->request + ": planner_id '" + request.planner_id + "' is not " +
             (ompl_file.empty() ? "an OMPL planner (pass --config ompl_planning.yaml to resolve configs)"
                                : "defined in " + ompl_file.string()) +
             "; using RRTConnect");
    }
    const PlannerConfig config = registry.resolve(spec);
    auto problem = PlanningProblem::create(model, scene, request, {}, o->request);
    PlanningOptions opts;
    limits::checkSecondsFlag("--timeout", o->timeout);
    opts.timeout = o->timeout;
    opts.segment_fraction = o->segment_fraction;
    opts.seed = o->seed;
    opts.simplify = !o->no_simplify;
    opts.interpolate_states = o->interpolate;
    opts.certify = o->certify;
    const PlanResult r = plan(*problem, config, opts);
    if (r.solved() && !o->out.empty())
      saveTrajectory(groupJointNames(*model, problem->group()), r.path, o->out,
                     r.certified ? r.min_clearance : std::numeric_limits<double>::quiet_NaN());
    if (o->json) {
      nlohmann::json j = {{"planner", config.name},      {"type", config.type},
                          {"status", to_string(r.status)}, {"solved", r.solved()},
                          {"time", r.plan_time},           {"simplify_time", r.simplify_time},
                          {"length", r.length},            {"states", r.path.size()},
                          {"collision_checks", r.collision_checks}};
      if (r.certified) j["min_clearance"] = r.min_clearance;
      if (!r.message.empty()) j["message"] = r.message;
      std::cout << j.dump(2) << std::endl;
    } else {
      std::printf("%s: %s in %.4f s", config.name.c_str(), to_string(r.status).c_str(), r.plan_time);
      if (r.solved()) std::printf(", length %.4f, %zu states", r.length, r.path.size());
      std::printf(" (%zu collision checks)\n", r.collision_checks);
      if (r.certified) std::printf("  certified free in continuous time, smallest clearance %.6f m\n", r.min_clearance);
      if (!r.message.empty()) std::printf("  %s\n", r.message.c_str());
      if (r.solved() && !o->out.empty()) std::printf("  path written to %s\n", o->out.c_str());
    }
    return r.solved() ? 0 : 1;
  };
}

}  // namespace mbm::app
