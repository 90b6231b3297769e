#include "batch_rrt_connect.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mbm {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

double* values(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
const double* values(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

}  // namespace

BatchRRTConnect::BatchRRTConnect(const ob::SpaceInformationPtr& si) : ob::Planner(si, "mbm::RRTConnect") {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.directed = false;
  Planner::declareParam<double>("range", this, &BatchRRTConnect::setRange, &BatchRRTConnect::getRange,
                                "0.:1.:10000.");
}

BatchRRTConnect::~BatchRRTConnect() { freeStates(); }

void BatchRRTConnect::freeStates() {
  for (ob::State** s : {&a_, &b_, &c_})
    if (*s) {
      si_->freeState(*s);
      *s = nullptr;
    }
}

void BatchRRTConnect::setup() {
  Planner::setup();
  ompl::tools::SelfConfig sc(si_, getName());
  sc.configurePlannerRange(range_);
  dim_ = si_->getStateDimension();
  wraps_ = wrappingDimensions(*si_->getStateSpace());
  wraps_.resize(dim_, 0);
  if (!a_) {
    a_ = si_->allocState();
    b_ = si_->allocState();
    c_ = si_->allocState();
  }
}

void BatchRRTConnect::clear() {
  Planner::clear();
  sampler_.reset();
  start_ = Tree{};
  goal_ = Tree{};
  goal_.start = false;
  connection_ = {-1, -1};
}

double BatchRRTConnect::squaredDistance(const double* a, const double* b, double stop) const {
  double d2 = 0.0;
  for (unsigned i = 0; i < dim_ && d2 < stop; ++i) {
    double d = std::abs(a[i] - b[i]);
    if (wraps_[i]) d = std::min(d, 2 * M_PI - d);
    d2 += d * d;
  }
  return d2;
}

double BatchRRTConnect::distance(const double* a, const double* b) const {
  return std::sqrt(squaredDistance(a, b, std::numeric_limits<double>::infinity()));
}

int BatchRRTConnect::nearest(Tree& t, const double* x) {
  if (t.size() >= kLinearLimit) {
    if (!t.nn) {
      t.nn.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<int>(this));
      Tree* tree = &t;
      t.nn->setDistanceFunction([this, tree](const int& a, const int& b) {
        const double* qa = a < 0 ? query_.data() : tree->q.data() + static_cast<std::size_t>(a) * dim_;
        const double* qb = b < 0 ? query_.data() : tree->q.data() + static_cast<std::size_t>(b) * dim_;
        return distance(qa, qb);
      });
      std::vector<int> all(t.size());
      for (std::size_t v = 0; v < t.size(); ++v) all[v] = static_cast<int>(v);
      t.nn->add(all);
    }
    query_.assign(x, x + dim_);
    return t.nn->nearest(-1);
  }
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  const double* q = t.q.data();
  for (std::size_t v = 0; v < t.size(); ++v, q += dim_) {
    const double d2 = squaredDistance(q, x, best_d2);  // stops once past the best
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<int>(v);
    }
  }
  return best;
}

int BatchRRTConnect::add(Tree& t, const double* x, int parent) const {
  t.q.insert(t.q.end(), x, x + dim_);
  t.parent.push_back(parent);
  const int v = static_cast<int>(t.size()) - 1;
  if (t.nn) t.nn->add(v);
  return v;
}

ob::PlannerStatus BatchRRTConnect::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
  if (!goal) {
    OMPL_ERROR("%s: unknown type of goal", getName().c_str());
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  goal_.start = false;
  while (const ob::State* st = pis_.nextStart()) add(start_, values(st), -1);
  if (start_.size() == 0) {
    OMPL_ERROR("%s: motion planning start tree could not be initialized", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  if (!goal->couldSample()) {
    OMPL_ERROR("%s: insufficient states in sampleable goal region", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }
  if (!sampler_) sampler_ = si_->allocStateSampler();
  const ob::StateSpace& space = *si_->getStateSpace();
  std::vector<double> x(dim_);
  bool grow_start = true;
  connection_ = {-1, -1};

  auto load = [&](ob::State* s, const double* q) { std::copy(q, q + dim_, values(s)); };
  while (!ptc) {
    // Goal states as OMPL's RRTConnect takes them: one at first, more as the goal tree grows.
    if (goal_.size() == 0 || pis_.getSampledGoalsCount() < goal_.size() / 2) {
      const ob::State* st = goal_.size() == 0 ? pis_.nextGoal(ptc) : pis_.nextGoal();
      if (st) add(goal_, values(st), -1);
      if (goal_.size() == 0) {
        OMPL_ERROR("%s: unable to sample any valid states for goal tree", getName().c_str());
        break;
      }
    }
    Tree& tree = grow_start ? start_ : goal_;
    Tree& other = grow_start ? goal_ : start_;
    grow_start = !grow_start;

    // Extend `tree` toward a random state by at most `range`: the motion from its nearest
    // vertex to the new state, the new state included.
    sampler_->sampleUniform(c_);
    const int near = nearest(tree, values(c_));
    load(a_, tree.q.data() + static_cast<std::size_t>(near) * dim_);
    const double d = distance(values(a_), values(c_));
    if (d > range_) space.interpolate(a_, c_, range_ / d, c_);
    if (!si_->checkMotion(a_, c_)) continue;
    const int added = add(tree, values(c_), near);
    std::copy(values(c_), values(c_) + dim_, x.begin());  // the target of the connect step

    // Connect `other` to it: the whole line from other's nearest vertex, checked in order up to
    // the first colliding state; a vertex every `range` along the free part.
    const int from = nearest(other, x.data());
    load(a_, other.q.data() + static_cast<std::size_t>(from) * dim_);
    load(b_, x.data());
    const double dc = distance(values(a_), x.data());
    std::pair<ob::State*, double> last{nullptr, 0.0};
    const bool reached = si_->checkMotion(a_, b_, last);
    const double reach = reached ? 1.0 : last.second;  // the free fraction of the line
    int parent = from;
    const int steps = dc > range_ ? static_cast<int>(std::ceil(dc / range_)) : 1;
    for (int k = 1; k < steps; ++k) {
      const double t = range_ * k / dc;
      if (t > reach) break;
      space.interpolate(a_, b_, t, c_);
      parent = add(other, values(c_), parent);
    }
    if (!reached) continue;
    const int joined = add(other, x.data(), parent);
    // grow_start was flipped above: when it is now false, `tree` was the start tree.
    connection_ = grow_start ? std::make_pair(joined, added) : std::make_pair(added, joined);
    const int s_root = [&] {
      int v = connection_.first;
      while (start_.parent[static_cast<std::size_t>(v)] >= 0) v = start_.parent[static_cast<std::size_t>(v)];
      return v;
    }();
    const int g_root = [&] {
      int v = connection_.second;
      while (goal_.parent[static_cast<std::size_t>(v)] >= 0) v = goal_.parent[static_cast<std::size_t>(v)];
      return v;
    }();
    load(a_, start_.q.data() + static_cast<std::size_t>(s_root) * dim_);
    load(b_, goal_.q.data() + static_cast<std::size_t>(g_root) * dim_);
    if (!goal->isStartGoalPairValid(b_, a_)) {
      connection_ = {-1, -1};
      continue;
    }
    auto path = std::make_shared<og::PathGeometric>(si_);
    std::vector<int> chain;
    for (int v = connection_.first; v >= 0; v = start_.parent[static_cast<std::size_t>(v)]) chain.push_back(v);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      load(c_, start_.q.data() + static_cast<std::size_t>(*it) * dim_);
      path->append(c_);
    }
    // The start tree's end and the goal tree's end are the same state: skip the second.
    for (int v = goal_.parent[static_cast<std::size_t>(connection_.second)]; v >= 0;
         v = goal_.parent[static_cast<std::size_t>(v)]) {
      load(c_, goal_.q.data() + static_cast<std::size_t>(v) * dim_);
      path->append(c_);
    }
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  return ob::PlannerStatus::TIMEOUT;
}

void BatchRRTConnect::getPlannerData(ob::PlannerData& data) const {
  Planner::getPlannerData(data);
  // PlannerData tells vertices apart by their state's address: a state per vertex, copied into
  // the data (decoupleFromPlanner) and freed here.
  std::vector<ob::State*> owned;
  auto states = [&](const Tree& t) {
    std::vector<ob::State*> out(t.size());
    for (std::size_t v = 0; v < t.size(); ++v) {
      out[v] = si_->allocState();
      std::copy(t.q.begin() + static_cast<std::ptrdiff_t>(v * dim_),
                t.q.begin() + static_cast<std::ptrdiff_t>((v + 1) * dim_), values(out[v]));
      owned.push_back(out[v]);
    }
    return out;
  };
  const std::vector<ob::State*> s = states(start_), g = states(goal_);
  for (std::size_t v = 0; v < s.size(); ++v) {
    const int up = start_.parent[v];
    if (up < 0)
      data.addStartVertex(ob::PlannerDataVertex(s[v], 1));
    else  // start tree edges point away from the start (as OMPL's RRTConnect)
      data.addEdge(ob::PlannerDataVertex(s[static_cast<std::size_t>(up)], 1), ob::PlannerDataVertex(s[v], 1));
  }
  for (std::size_t v = 0; v < g.size(); ++v) {
    const int up = goal_.parent[v];
    if (up < 0)
      data.addGoalVertex(ob::PlannerDataVertex(g[v], 2));
    else  // goal tree edges point toward the goal
      data.addEdge(ob::PlannerDataVertex(g[v], 2), ob::PlannerDataVertex(g[static_cast<std::size_t>(up)], 2));
  }
  if (connection_.first >= 0)
    data.addEdge(ob::PlannerDataVertex(s[static_cast<std::size_t>(connection_.first)], 1),
                 ob::PlannerDataVertex(g[static_cast<std::size_t>(connection_.second)], 2));
  data.decoupleFromPlanner();
  for (ob::State* x : owned) si_->freeState(x);
}

}  // namespace mbm
