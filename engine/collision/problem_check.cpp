#include <mbm/error.h>
#include <mbm/problem_check.h>
#include <mbm/rng.h>

#include <algorithm>
#include <chrono>
#include <regex>

namespace fs = std::filesystem;

namespace mbm {

void validateRequest(const RobotModel& model, const MotionPlanRequest& request, const std::string& source) {
  if (!model.findGroup(request.group_name)) {
    std::string known;
    for (const auto& g : model.groups()) known += (known.empty() ? "" : ", ") + g.name;
    throw InputError(source, "group_name",
                     "unknown group '" + request.group_name + "' for robot '" + model.name() + "' (expected one of: " +
                         (known.empty() ? "none, the robot has no SRDF" : known) + ")");
  }
  if (request.goal_constraints.empty() || request.goal_constraints.front().empty())
    throw InputError(source, "goal_constraints",
                     "expected a goal: joint_constraints, or position_constraints and orientation_constraints");
  for (std::size_t i = 0; i < request.goal_constraints.size(); ++i) {
    const Constraints& c = request.goal_constraints[i];
    const std::string at = "goal_constraints[" + std::to_string(i) + "].";
    for (std::size_t k = 0; k < c.joint_constraints.size(); ++k)
      if (model.variableIndex(c.joint_constraints[k].joint_name) < 0)
        throw InputError(source, at + "joint_constraints[" + std::to_string(k) + "].joint_name",
                         "unknown joint '" + c.joint_constraints[k].joint_name + "' for robot '" + model.name() +
                             "' (expected a moving joint of the robot)");
    for (std::size_t k = 0; k < c.position_constraints.size(); ++k)
      if (model.linkIndex(c.position_constraints[k].link_name) < 0)
        throw InputError(source, at + "position_constraints[" + std::to_string(k) + "].link_name",
                         "unknown link '" + c.position_constraints[k].link_name + "' for robot '" + model.name() + "'");
    for (std::size_t k = 0; k < c.orientation_constraints.size(); ++k)
      if (model.linkIndex(c.orientation_constraints[k].link_name) < 0)
        throw InputError(source, at + "orientation_constraints[" + std::to_string(k) + "].link_name",
                         "unknown link '" + c.orientation_constraints[k].link_name + "' for robot '" + model.name() + "'");
  }
}

void validateSceneState(const RobotModel& model, const PlanningScene& scene, const std::string& source) {
  const auto& names = scene.robot_state.joint_names;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (model.jointIndex(names[i]) < 0)
      throw InputError(source, "robot_state.joint_state.name[" + std::to_string(i) + "]",
                       "unknown joint '" + names[i] + "' for robot '" + model.name() + "'");
}

void applyStartState(const PlanningScene& scene, const MotionPlanRequest& request,
                     KinematicState& state, const std::string& source) {
  state.setToDefault();
  if (!scene.robot_state.empty()) state.apply(scene.robot_state, source + " (scene robot_state)");
  state.apply(request.start_state, source + " start_state");
}

bool applyGoalJoints(const MotionPlanRequest& request, KinematicState& state,
                     const std::string& source) {
  if (request.goal_constraints.empty() || request.goal_constraints.front().joint_constraints.empty())
    return false;
  const auto& jc = request.goal_constraints.front().joint_constraints;
  std::vector<std::string> names;
  std::vector<double> values;
  for (const auto& c : jc) {
    names.push_back(c.joint_name);
    values.push_back(c.position);
  }
  state.setNamedPositions(names, values, source + " goal_constraints[0]");
  return true;
}

namespace {
StateCheck checkState(CollisionContext& ctx, KinematicState& state) {
  StateCheck out;
  out.checked = true;
  out.valid = ctx.isValid(state);
  if (!out.valid) ctx.contacts(state, out.contacts);
  return out;
}
}  // namespace

ProblemCheck checkProblem(const RobotModelPtr& model, const PlanningScene& scene,
                          const MotionPlanRequest& request, const CollisionOptions& options,
                          const std::string& source) {
  validateRequest(*model, request, source);
  ProblemCheck out;
  // Objects the request's start state holds ride on their links (as MoveIt reads it).
  CollisionContext ctx(CollisionWorld::create(model, withStartAttachments(scene, request), options));
  KinematicState state(model);
  applyStartState(scene, request, state, source);
  out.start = checkState(ctx, state);
  if (applyGoalJoints(request, state, source)) out.goal = checkState(ctx, state);
  return out;
}

std::vector<ProblemFiles> listProblems(const fs::path& dir, bool sensed) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string(), "", "not a folder (expected a dataset folder with sceneNNNN.yaml files)");
  static const std::regex scene_re(R"(scene(\d{1,9})\.yaml)");  // more digits: not a problem number
  std::vector<ProblemFiles> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (!std::regex_match(name, m, scene_re)) continue;
    ProblemFiles p{m[1].str(), e.path(), dir / ("request" + m[1].str() + ".yaml")};
    if (!fs::exists(p.request))
      throw InputError(p.scene.string(), "", "has no matching " + p.request.filename().string());
    if (sensed) {
      p.scene = dir / ("scene_sensed" + m[1].str() + ".yaml");
      if (!fs::exists(p.scene))
        throw InputError(p.scene.string(), "", "missing: problem " + m[1].str() +
                                                   " has no sensed scene; make the dataset's sensed scenes with `mbm sense " +
                                                   dir.string() + "`");
    }
    out.push_back(std::move(p));
  }
  if (out.empty()) throw InputError(dir.string(), "", "no sceneNNNN.yaml files in the folder");
  std::sort(out.begin(), out.end(), [](const ProblemFiles& a, const ProblemFiles& b) {
    return std::stoull(a.name) < std::stoull(b.name);
  });
  return out;
}

RandomCheckStats checkRandomStates(const CollisionWorldPtr& world, const GroupModel& group,
                                   KinematicState& state, std::size_t n, std::uint64_t seed) {
  const RobotModel& model = world->model();
  CollisionContext ctx(world);
  Rng rng(seed);
  const std::size_t dof = group.active_joints.size();
  // Draw all states first so that timing covers only the checks.
  std::vector<double> samples(n * dof);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d = 0; d < dof; ++d) {
      const JointModel& j = model.joint(group.active_joints[d]);
      samples[i * dof + d] = rng.uniform(j.lower, j.upper);
    }
  std::vector<double> ns(n);
  RandomCheckStats stats;
  stats.checks = n;
  using clock = std::chrono::steady_clock;
  for (std::size_t i = 0; i < n; ++i) {
    state.setGroupPositions(group, samples.data() + i * dof);
    const auto t0 = clock::now();
    const bool valid = ctx.isValid(state);
    const auto t1 = clock::now();
    ns[i] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    stats.valid += valid ? 1 : 0;
  }
  if (n > 0) {
    double sum = 0;
    for (double x : ns) sum += x;
    stats.mean_ns = sum / static_cast<double>(n);
    std::nth_element(ns.begin(), ns.begin() + static_cast<std::ptrdiff_t>(n / 2), ns.end());
    stats.median_ns = ns[n / 2];
  }
  stats.certified = ctx.certifiedCount();
  stats.proved = ctx.provedCount();
  // The same states as one batch, in a fresh context (the sphere layer takes them 4 at a time).
  CollisionContext batch(world);
  const std::size_t nv = static_cast<std::size_t>(model.variableCount());
  std::vector<double> rows(n * nv);
  for (std::size_t i = 0; i < n; ++i) {
    state.setGroupPositions(group, samples.data() + i * dof);
    std::copy(state.positions().data(), state.positions().data() + nv, rows.data() + i * nv);
  }
  std::vector<std::uint8_t> verdicts(n);
  const auto t0 = clock::now();
  stats.batch_valid = batch.validStates(state, rows.data(), n, nv, verdicts.data());
  if (n > 0) stats.batch_mean_ns = std::chrono::duration<double, std::nano>(clock::now() - t0).count() / static_cast<double>(n);
  return stats;
}

}  // namespace mbm
