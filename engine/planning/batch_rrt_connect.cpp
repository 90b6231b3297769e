#include "batch_rrt_connect.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

namespace mbm {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

double* values(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
const double* values(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

// The first n primes (the Halton sequence's bases, one per dimension).
std::vector<unsigned> primes(unsigned n) {
  std::vector<unsigned> out;
  for (unsigned c = 2; out.size() < n; ++c) {
    bool prime = true;
    for (unsigned p : out) {
      if (p * p > c) break;
      if (c % p == 0) {
        prime = false;
        break;
      }
    }
    if (prime) out.push_back(c);
  }
  return out;
}

}  // namespace

namespace detail {

// The radical inverse in base b (index i's digits reflected about the radix point: the Halton
// sequence's coordinate), a chunk of digits at a time: table[k] is the radical inverse of k for
// k < size = the largest power of b up to 4096 (b itself when b is larger).
struct RadicalInverse {
  std::uint64_t size = 1;
  double scale = 1.0;  // 1 / size
  std::vector<double> table;
  explicit RadicalInverse(unsigned b) {
    while (size * b <= 4096 || size == 1) size *= b;
    scale = 1.0 / static_cast<double>(size);
    table.resize(size);
    const double inv = 1.0 / b;
    for (std::uint64_t k = 0; k < size; ++k) {
      double f = inv, r = 0.0;
      for (std::uint64_t i = k; i > 0; i /= b, f *= inv) r += f * static_cast<double>(i % b);
      table[k] = r;
    }
  }
  double operator()(std::uint64_t i) const {
    double r = 0.0, f = 1.0;
    for (; i > 0; i /= size, f *= scale) r += f * table[i % size];
    return r;
  }
};

// The tables of the first `n` primes, made once for the program.
const std::vector<RadicalInverse>& radicalInverses(unsigned n) {
  static std::mutex mutex;
  static std::vector<std::unique_ptr<const std::vector<RadicalInverse>>> made;  // by count
  std::lock_guard<std::mutex> lock(mutex);
  if (made.size() <= n) made.resize(n + 1);
  if (!made[n]) {
    auto t = std::make_unique<std::vector<RadicalInverse>>();
    for (unsigned p : primes(n)) t->emplace_back(p);
    made[n] = std::move(t);
  }
  return *made[n];
}

}  // namespace detail

BatchRRTConnect::BatchRRTConnect(const ob::SpaceInformationPtr& si) : ob::Planner(si, "mbm::RRTConnect") {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.directed = false;
  Planner::declareParam<double>("range", this, &BatchRRTConnect::setRange, &BatchRRTConnect::getRange,
                                "0.:1.:10000.");
  Planner::declareParam<bool>("direct", this, &BatchRRTConnect::setDirect, &BatchRRTConnect::getDirect, "0,1");
  Planner::declareParam<bool>("balanced", this, &BatchRRTConnect::setBalanced, &BatchRRTConnect::getBalanced,
                              "0,1");
  Planner::declareParam<double>("dynamic_domain", this, &BatchRRTConnect::setDynamicDomain,
                                &BatchRRTConnect::getDynamicDomain, "0.:0.5:100.");
  Planner::declareParam<bool>("halton", this, &BatchRRTConnect::setHalton, &BatchRRTConnect::getHalton, "0,1");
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
  const auto& bounds = si_->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
  lo_.assign(bounds.low.begin(), bounds.low.end());
  width_.resize(dim_);
  finite_bounds_ = true;
  for (unsigned i = 0; i < dim_; ++i) {
    width_[i] = bounds.high[i] - bounds.low[i];
    finite_bounds_ = finite_bounds_ && std::isfinite(width_[i]) && std::isfinite(lo_[i]);
  }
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
  shift_.clear();
  halton_index_ = 0;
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
        const double* qa = a < 0 ? query_.data() : at(*tree, a);
        const double* qb = b < 0 ? query_.data() : at(*tree, b);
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
  t.radius.push_back(std::numeric_limits<double>::infinity());
  const int v = static_cast<int>(t.size()) - 1;
  if (t.nn) t.nn->add(v);
  return v;
}

void BatchRRTConnect::sample(double* out) {
  if (!use_halton_ || !finite_bounds_) {  // OMPL's sampler (also for unbounded dimensions)
    sampler_->sampleUniform(c_);
    std::copy(values(c_), values(c_) + dim_, out);
    return;
  }
  if (shift_.empty()) {  // the sequence's random offset, from the seeded sampler
    sampler_->sampleUniform(c_);
    shift_.resize(dim_);
    for (unsigned i = 0; i < dim_; ++i) shift_[i] = width_[i] > 0.0 ? (values(c_)[i] - lo_[i]) / width_[i] : 0.0;
    halton_ = &detail::radicalInverses(dim_);
  }
  ++halton_index_;
  for (unsigned i = 0; i < dim_; ++i) {
    double u = (*halton_)[i](halton_index_) + shift_[i];
    if (u >= 1.0) u -= 1.0;
    out[i] = std::min(lo_[i] + width_[i] * u, lo_[i] + width_[i]);
  }
}

bool BatchRRTConnect::finish(int in_start, int in_goal, const ob::GoalSampleableRegion& goal, bool same) {
  auto root = [](const Tree& t, int v) {
    while (t.parent[static_cast<std::size_t>(v)] >= 0) v = t.parent[static_cast<std::size_t>(v)];
    return v;
  };
  auto load = [&](ob::State* s, const Tree& t, int v) { std::copy(at(t, v), at(t, v) + dim_, values(s)); };
  load(a_, start_, root(start_, in_start));
  load(b_, goal_, root(goal_, in_goal));
  if (!goal.isStartGoalPairValid(b_, a_)) return false;
  connection_ = {in_start, in_goal};
  auto path = std::make_shared<og::PathGeometric>(si_);
  std::vector<int> chain;
  for (int v = in_start; v >= 0; v = start_.parent[static_cast<std::size_t>(v)]) chain.push_back(v);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    load(c_, start_, *it);
    path->append(c_);
  }
  // When the two ends are the same state, the goal tree's is skipped.
  for (int v = same ? goal_.parent[static_cast<std::size_t>(in_goal)] : in_goal; v >= 0;
       v = goal_.parent[static_cast<std::size_t>(v)]) {
    load(c_, goal_, v);
    path->append(c_);
  }
  pdef_->addSolutionPath(path, false, 0.0, getName());
  return true;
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
  const bool dynamic = dd_radius_ > 0.0;
  std::vector<double> x(dim_);
  bool grow_start = true;
  connection_ = {-1, -1};

  auto load = [&](ob::State* s, const double* q) { std::copy(q, q + dim_, values(s)); };
  bool tried_direct = !direct_;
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
    if (!tried_direct) {  // the straight motion from the start to the first goal
      tried_direct = true;
      load(a_, at(start_, 0));
      load(b_, at(goal_, 0));
      if (si_->checkMotion(a_, b_) && finish(0, 0, *goal, false)) return ob::PlannerStatus::EXACT_SOLUTION;
    }
    // Extend one tree toward a sample by at most `range`: the motion from its nearest vertex to
    // the new state, the new state included.
    sample(x.data());
    if (balanced_ && start_.size() != goal_.size()) grow_start = start_.size() < goal_.size();
    Tree& tree = grow_start ? start_ : goal_;
    Tree& other = grow_start ? goal_ : start_;
    const int near = nearest(tree, x.data());
    const double d = distance(at(tree, near), x.data());
    double& domain = tree.radius[static_cast<std::size_t>(near)];
    if (dynamic && d > domain) continue;  // outside the nearest vertex's domain: sample again
    const bool tree_is_start = grow_start;
    grow_start = !grow_start;
    load(a_, at(tree, near));
    load(c_, x.data());
    if (d > range_) space.interpolate(a_, c_, range_ / d, c_);
    if (!si_->checkMotion(a_, c_)) {
      if (dynamic)
        tree.radius[static_cast<std::size_t>(near)] =
            std::isinf(domain) ? dd_radius_ : std::max(domain * (1.0 - kDdAlpha), kDdMinRadius);
      continue;
    }
    if (dynamic && !std::isinf(domain)) domain *= 1.0 + kDdAlpha;
    std::copy(values(c_), values(c_) + dim_, x.begin());  // the target of the connect step
    const int added = add(tree, x.data(), near);  // (invalidates `domain`)

    // Connect `other` to it: the whole line from other's nearest vertex, checked in order up to
    // the first colliding state; a vertex every `range` along the free part.
    const int from = nearest(other, x.data());
    load(a_, at(other, from));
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
    const bool done = tree_is_start ? finish(added, joined, *goal, true) : finish(joined, added, *goal, true);
    if (done) return ob::PlannerStatus::EXACT_SOLUTION;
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
