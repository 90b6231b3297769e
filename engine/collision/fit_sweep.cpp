// Pairs only a fit touches: sweep the joints between two links in both models (fit_sweep.h).
#include <mbm/collision.h>
#include <mbm/fit_sweep.h>

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace mbm {
namespace {

using LinkPair = std::pair<int, int>;  // (min, max) link indices

// Variables that move b relative to a: the joints on the tree path between them (a mimic
// joint's source variable in its place), sorted.
std::vector<int> pathVariables(const RobotModel& m, int a, int b) {
  std::vector<int> up_a;
  for (int l = a; l >= 0; l = m.link(l).parent_link) up_a.push_back(l);
  std::vector<int> up_b;
  int common = -1;
  for (int l = b; l >= 0; l = m.link(l).parent_link) {
    if (std::find(up_a.begin(), up_a.end(), l) != up_a.end()) {
      common = l;
      break;
    }
    up_b.push_back(l);
  }
  std::set<int> vars;
  const auto add = [&](int link) {
    const JointModel& j = m.joint(m.link(link).parent_joint);
    if (j.type == JointModel::Type::Fixed) return;
    vars.insert(j.mimic_source >= 0 ? m.joint(j.mimic_source).variable : j.variable);
  };
  for (int l : up_a) {
    if (l == common) break;
    add(l);
  }
  for (int l : up_b) add(l);
  return {vars.begin(), vars.end()};
}

// Every pair of `pairs` that touches in `world` at some grid value of `vars`.
std::set<LinkPair> touchingInSweep(const CollisionWorldPtr& world, const std::vector<int>& vars,
                                   const std::set<LinkPair>& pairs, const SweepOptions& options) {
  const RobotModel& m = world->model();
  CollisionContext ctx(world);
  KinematicState state(world->modelPtr());
  const VecX defaults = VecX::Map(m.defaultPositions().data(), static_cast<Eigen::Index>(m.defaultPositions().size()));
  const int steps = vars.size() <= 1 ? options.steps_one : options.steps_two;
  const auto value = [&](int var, int i) {
    const JointModel& j = m.joint(m.variableJoint(var));
    return steps <= 1 ? 0.5 * (j.lower + j.upper) : j.lower + (j.upper - j.lower) * i / (steps - 1);
  };
  std::set<LinkPair> found;
  std::vector<Contact> contacts;
  const int n0 = vars.empty() ? 1 : steps, n1 = vars.size() == 2 ? steps : 1;
  for (int i = 0; i < n0 && found.size() < pairs.size(); ++i) {
    for (int k = 0; k < n1 && found.size() < pairs.size(); ++k) {
      state.setPositions(defaults);
      if (!vars.empty()) state.setPosition(vars[0], value(vars[0], i));
      if (vars.size() == 2) state.setPosition(vars[1], value(vars[1], k));
      forwardKinematics(m, state);
      contacts.clear();
      ctx.contacts(state, contacts);
      for (const Contact& c : contacts) {
        const int a = m.linkIndex(c.body_a), b = m.linkIndex(c.body_b);
        if (a < 0 || b < 0) continue;
        const LinkPair p{std::min(a, b), std::max(a, b)};
        if (pairs.count(p)) found.insert(p);
      }
    }
  }
  return found;
}

}  // namespace

std::vector<SweptPair> pairsOnlyTheFitTouches(const RobotModelPtr& reference, const RobotModelPtr& fitted,
                                              const SweepOptions& options) {
  const RobotModel& m = *fitted;
  std::map<std::vector<int>, std::set<LinkPair>> by_joints;  // pairs grouped by the variables to sweep
  const int links = static_cast<int>(m.links().size());
  for (int a = 0; a < links; ++a) {
    if (m.link(a).collision.empty()) continue;
    for (int b = a + 1; b < links; ++b) {
      if (m.link(b).collision.empty() || m.disabledCollisions().count({a, b})) continue;
      std::vector<int> vars = pathVariables(m, a, b);
      if (vars.size() <= 2) by_joints[std::move(vars)].insert({a, b});
    }
  }
  CollisionOptions self;
  self.check_world = false;
  const CollisionWorldPtr fit_world = CollisionWorld::create(fitted, PlanningScene{}, self);
  const CollisionWorldPtr ref_world = CollisionWorld::create(reference, PlanningScene{}, self);
  std::set<LinkPair> only_fit;
  for (const auto& [vars, pairs] : by_joints) {
    const std::set<LinkPair> fit_touch = touchingInSweep(fit_world, vars, pairs, options);
    if (fit_touch.empty()) continue;
    const std::set<LinkPair> ref_touch = touchingInSweep(ref_world, vars, fit_touch, options);
    for (const LinkPair& p : fit_touch)
      if (!ref_touch.count(p)) only_fit.insert(p);
  }
  std::vector<SweptPair> out;
  for (const auto& [a, b] : only_fit) {
    SweptPair s;
    s.link_a = m.link(a).name;
    s.link_b = m.link(b).name;
    s.adjacent = m.link(a).parent_link == b || m.link(b).parent_link == a;
    s.joints = static_cast<int>(pathVariables(m, a, b).size());
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<bool> touchesOverJointsBetween(const RobotModelPtr& model, const std::string& link_a,
                                             const std::string& link_b, const SweepOptions& options) {
  const int a = model->requireLink(link_a), b = model->requireLink(link_b);
  const std::vector<int> vars = pathVariables(*model, a, b);
  if (vars.size() > 2) return std::nullopt;
  CollisionOptions self;
  self.check_world = false;
  const LinkPair p{std::min(a, b), std::max(a, b)};
  return !touchingInSweep(CollisionWorld::create(model, PlanningScene{}, self), vars, {p}, options).empty();
}

}  // namespace mbm
