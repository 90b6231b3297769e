// mbm check: validity of problems' start and goal states, or timing of random checks.
#include "commands.h"

#include <mbm/collision.h>
#include <mbm/error.h>
#include <mbm/limits.h>
#include <mbm/kinematics.h>
#include <mbm/paths.h>
#include <mbm/problem_check.h>
#include <mbm/problem_config.h>
#include <mbm/request.h>
#include <mbm/scene.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace mbm::app {

namespace {

struct CheckOptions {
  std::string robot;
  std::string scene;
  std::string request;
  std::string dataset;
  std::size_t random = 0;
  std::string group;
  std::uint64_t seed = 1;
  double padding = 0.0;
  bool json = false;
  bool sensed = false;
};

nlohmann::json contactsJson(const std::vector<Contact>& contacts) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : contacts)
    out.push_back({{"a", c.body_a}, {"b", c.body_b}, {"depth", c.depth}});
  return out;
}

std::string describeContacts(const std::vector<Contact>& contacts) {
  std::string s;
  for (const auto& c : contacts) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " (depth %.4f m)", c.depth);
    s += (s.empty() ? "" : ", ") + c.body_a + " - " + c.body_b + buf;
  }
  return s;
}

int runProblems(const CheckOptions& o, const ResourceResolver& resolver) {
  const RobotModelPtr model = loadRobot(o.robot, resolver, /*visual_meshes=*/false);
  std::vector<ProblemFiles> files;
  if (!o.dataset.empty()) {
    files = listProblems(o.dataset, o.sensed);
  } else {
    files.push_back({"", o.scene, o.request});
  }
  CollisionOptions copts;
  limits::checkLengthFlag("--padding", o.padding);
  copts.padding = o.padding;
  std::size_t start_valid = 0, goal_valid = 0, goal_checked = 0;
  nlohmann::json invalid = nlohmann::json::array();
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& f : files) {
    const PlanningScene scene = loadPlanningScene(f.scene, resolver);
    validateSceneState(*model, scene, f.scene.string());
    const MotionPlanRequest request = loadMotionPlanRequest(f.request, resolver);
    ProblemCheck pc = checkProblem(model, scene, request, copts, f.request.string());
    start_valid += pc.start.valid ? 1 : 0;
    if (pc.goal.checked) {
      ++goal_checked;
      goal_valid += pc.goal.valid ? 1 : 0;
    }
    const std::string label = f.name.empty() ? f.scene.filename().string() : f.name;
    auto note = [&](const char* which, const StateCheck& s) {
      if (!s.checked || s.valid) return;
      invalid.push_back({{"problem", label}, {"scene", f.scene.string()}, {"state", which},
                         {"pairs", contactsJson(s.contacts)}});
      if (!o.json)
        std::printf("  %s %s: in collision: %s\n", label.c_str(), which,
                    describeContacts(s.contacts).c_str());
    };
    note("start", pc.start);
    note("goal", pc.goal);
    problems.push_back({{"problem", label},
                        {"start_valid", pc.start.valid},
                        {"goal_valid", pc.goal.checked ? nlohmann::json(pc.goal.valid) : nlohmann::json()}});
    if (!o.json && files.size() == 1) {
      std::printf("start: %s\n", pc.start.valid ? "valid" : "in collision");
      std::printf("goal: %s\n", !pc.goal.checked ? "a pose goal (needs IK), not checked"
                                  : pc.goal.valid ? "valid" : "in collision");
    }
  }
  const bool all_valid = start_valid == files.size() && goal_valid == goal_checked;
  if (o.json) {
    nlohmann::json out = {{"robot", model->name()},
                          {"representation", o.sensed ? "sensed" : "geometric"},
                          {"problems", files.size()},
                          {"start_valid", start_valid},
                          {"goal_valid", goal_valid},
                          {"goal_checked", goal_checked},
                          {"invalid", invalid},
                          {"per_problem", problems}};
    std::cout << out.dump(2) << std::endl;
  } else if (files.size() > 1) {
    std::printf("%zu %sproblems: %zu of %zu start states valid, %zu of %zu goal states valid\n",
                files.size(), o.sensed ? "sensed " : "", start_valid, files.size(), goal_valid, goal_checked);
  }
  return all_valid ? 0 : 1;
}

int runRandom(const CheckOptions& o, const ResourceResolver& resolver) {
  const RobotModelPtr model = loadRobot(o.robot, resolver, /*visual_meshes=*/false);
  const PlanningScene scene = loadPlanningScene(o.scene, resolver);
  validateSceneState(*model, scene, o.scene);
  if (model->groups().empty())
    throw InputError("--robot", "", "robot '" + model->name() + "' has no planning groups (no SRDF)");
  const GroupModel& group = o.group.empty() ? model->groups().front() : model->group(o.group);
  CollisionOptions copts;
  limits::checkLengthFlag("--padding", o.padding);
  copts.padding = o.padding;
  auto world = CollisionWorld::create(model, scene, copts);
  KinematicState state(model);
  if (!scene.robot_state.empty()) state.apply(scene.robot_state, o.scene + " robot_state");
  const RandomCheckStats s = checkRandomStates(world, group, state, o.random, o.seed);
  if (o.json) {
    nlohmann::json out = {{"robot", model->name()}, {"group", group.name}, {"seed", o.seed},
                          {"checks", s.checks},     {"valid", s.valid},     {"mean_ns", s.mean_ns},
                          {"median_ns", s.median_ns}, {"sphere_certified", s.certified},
                          {"sphere_proved", s.proved}, {"batch_mean_ns", s.batch_mean_ns},
                          {"batch_valid", s.batch_valid},
                          {"sphere_layer", world->usesSphereLayer()}};
    std::cout << out.dump(2) << std::endl;
  } else {
    std::printf("%zu random states of %s: %zu valid; %.0f ns mean, %.0f ns median per check\n",
                s.checks, group.name.c_str(), s.valid, s.mean_ns, s.median_ns);
    if (world->usesSphereLayer())
      std::printf("sphere layer (%s): %zu certified free and %zu proved colliding without the exact check; "
                  "as one batch %.0f ns per state\n",
                  world->sphereKernel().c_str(), s.certified, s.proved, s.batch_mean_ns);
  }
  return 0;
}

}  // namespace

ResourceResolver makeResolver(const GlobalOptions& g) {
  ResourceResolver r = ResourceResolver::fromEnvironment();
  for (auto it = g.packages.rbegin(); it != g.packages.rend(); ++it) r.addSearchPath(*it);
  return r;
}

CommandRun addCheckCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Check start and goal states of problems for collisions, or time collision checks at "
      "random states.\n"
      "  mbm check --robot R --scene S.yaml --request Q.yaml\n"
      "  mbm check [--robot R] --dataset DIR [--sensed] --json   (robot: the dataset's config.yaml by default)\n"
      "  mbm check --robot R --scene S.yaml --random N [--group G] [--seed K] --json\n"
      "Exit status: 0 all checked states valid, 1 some in collision, 2 bad input.");
  cmd->add_option("--robot", o->robot,
                  "Robot description YAML, URDF, or the name of a built-in robot (panda); with --dataset, "
                  "the dataset's config.yaml names it by default");
  auto* scene = cmd->add_option("--scene", o->scene, "PlanningScene YAML (sceneNNNN.yaml)");
  auto* request = cmd->add_option("--request", o->request, "MotionPlanRequest YAML");
  auto* dataset = cmd->add_option("--dataset", o->dataset,
                                  "Folder of sceneNNNN.yaml / requestNNNN.yaml pairs");
  auto* random = cmd->add_option("--random", o->random,
                                 "Time N checks at states uniform within the group's limits");
  cmd->add_option("--group", o->group, "Planning group for --random (default: the first)");
  cmd->add_option("--seed", o->seed, "Seed for --random")->capture_default_str();
  cmd->add_option("--padding", o->padding, "Collision padding in metres")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  auto* sensed = cmd->add_flag("--sensed", o->sensed,
                               "With --dataset: the problems' sensed scenes (scene_sensedNNNN.yaml, OctoMaps) instead of "
                               "sceneNNNN.yaml");
  sensed->needs(dataset);
  dataset->excludes(scene)->excludes(request)->excludes(random);
  request->excludes(random);
  return [o, &global, scene, request, dataset, random]() {
    const ResourceResolver resolver = makeResolver(global);
    if (random->count() > 0) {
      if (o->scene.empty()) throw InputError("--random", "", "needs --scene");
      return runRandom(*o, resolver);
    }
    if (dataset->count() == 0 && (scene->count() == 0 || request->count() == 0))
      throw InputError("mbm check", "", "give --dataset DIR, or --scene and --request, or --scene and --random N");
    if (o->robot.empty() && dataset->count() > 0) {
      std::error_code ec;
      if (!std::filesystem::is_directory(o->dataset, ec))
        throw InputError(o->dataset, "", "not a folder (expected a dataset folder with sceneNNNN.yaml files)");
      if (const auto manifest = loadDatasetManifest(o->dataset, resolver)) o->robot = manifest->robot;
      else throw InputError("--robot", "", "required: " + o->dataset + " has no config.yaml naming its robot");
    }
    if (o->robot.empty()) throw InputError("--robot", "", "required: the robot the scene and request are for");
    return runProblems(*o, resolver);
  };
}

}  // namespace mbm::app
