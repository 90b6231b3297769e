#include <mbm/error.h>
#include <mbm/ik.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/planning.h>
#include <mbm/planning_context.h>
#include <mbm/problem_check.h>
#include <mbm/rng.h>
#include <mbm/yaml.h>

#include "batch_rrt_connect.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/lightning/Lightning.h>
#include <ompl/tools/thunder/Thunder.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <ompl/util/Time.h>

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <sstream>
#include <thread>
#include <unordered_map>

namespace mbm {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::string to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::Approximate: return "approximate solution";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::InvalidStart: return "invalid start";
    case PlanStatus::InvalidGoal: return "invalid goal";
    case PlanStatus::NoIkSolution: return "no IK solution for the pose goal";
    case PlanStatus::InvalidPath: return "path failed re-validation";
    case PlanStatus::Crash: return "crash";
  }
  return "unknown";
}

std::vector<std::string> groupJointNames(const RobotModel& model, const GroupModel& group) {
  std::vector<std::string> out;
  for (int j : group.active_joints) out.push_back(model.joint(j).name);
  return out;
}

// ---- PlanningProblem ------------------------------------------------------------------------

namespace {

// IK targets of a request's first goal: one per link named by its position constraints, with
// the orientation constraint of the same link when there is one.
std::vector<IkTarget> poseTargets(const RobotModel& model, const MotionPlanRequest& request,
                                  const KinematicState& state) {
  const Constraints& c = request.goal_constraints.front();
  auto frame = [&](const std::string& id) {
    const int l = id.empty() ? -1 : model.linkIndex(id);
    return l >= 0 ? state.linkPose(l) : Pose::Identity();
  };
  std::vector<IkTarget> out;
  for (const PositionConstraint& pc : c.position_constraints) {
    IkTarget t;
    t.link = model.requireLink(pc.link_name);
    t.offset = makePose(pc.target_point_offset, Quat::Identity());
    Pose region = pc.region_poses.empty() ? Pose::Identity() : pc.region_poses.front();
    t.pose = frame(pc.frame_id) * region;
    t.position_axes = t.pose.linear();  // the region box's axes, whatever the orientation goal
    t.position_tolerance = Vec3::Constant(1e-4);
    if (!pc.region.empty()) {
      const Shape& r = pc.region.front();
      if (r.type == Shape::Type::Box && r.dimensions.size() == 3)
        t.position_tolerance = Vec3(r.dimensions[0], r.dimensions[1], r.dimensions[2]) / 2;
      else if (r.type == Shape::Type::Sphere && !r.dimensions.empty())
        t.position_tolerance = Vec3::Constant(r.dimensions[0] / std::sqrt(3.0));  // the cube inside
    }
    t.position_only = true;
    for (const OrientationConstraint& oc : c.orientation_constraints) {
      if (oc.link_name != pc.link_name) continue;
      t.position_only = false;
      t.pose.linear() = (frame(oc.frame_id).linear() * oc.orientation.toRotationMatrix());
      t.orientation_tolerance = Vec3(std::max(oc.absolute_x_axis_tolerance, 1e-3), std::max(oc.absolute_y_axis_tolerance, 1e-3),
                                     std::max(oc.absolute_z_axis_tolerance, 1e-3));
    }
    out.push_back(t);
  }
  if (out.empty() && !c.orientation_constraints.empty())
    throw InputError("request", "goal_constraints[0].orientation_constraints",
                     "an orientation constraint needs a position constraint on the same link");
  return out;
}

// A few collision-free goal states for pose targets, deterministic for a problem.
std::vector<VecX> sampleGoalStates(const RobotModel& model, const GroupModel& group, const CollisionWorldPtr& world,
                                   const KinematicState& start, const std::vector<IkTarget>& targets) {
  std::vector<VecX> goals;
  if (targets.empty()) return goals;
  CollisionContext ctx(world);
  KinematicState state = start;
  Rng rng(0x6d626d2d696bULL);
  IkOptions options;
  options.timeout = 0.2;
  for (int k = 0; k < 12 && goals.size() < 4; ++k) {
    const IkResult r = solveIk(model, group, state, targets, &ctx, rng, options);
    if (!r.solved()) continue;
    bool distinct = true;
    for (const VecX& g : goals) distinct &= (g - r.q).norm() > 1e-3;
    if (distinct) goals.push_back(r.q);
    state.setPositions(start.positions());  // next search from the start again (random restarts)
  }
  return goals;
}

}  // namespace

std::shared_ptr<const PlanningProblem> PlanningProblem::create(RobotModelPtr model, const PlanningScene& scene,
                                                               const MotionPlanRequest& request,
                                                               const CollisionOptions& options,
                                                               const std::string& name) {
  auto p = std::shared_ptr<PlanningProblem>(new PlanningProblem());
  p->name_ = name;
  p->model_ = model;
  p->request_ = request;
  validateRequest(*model, request, name.empty() ? "request" : name);
  p->group_ = &model->group(request.group_name);
  p->world_ = CollisionWorld::create(model, withStartAttachments(scene, request), options);
  KinematicState state(model);
  applyStartState(scene, request, state, name.empty() ? "request" : name);
  p->start_ = state.positions();
  p->start_group_ = state.groupPositions(*p->group_);
  p->has_goal_ = applyGoalJoints(request, state, name.empty() ? "request" : name);
  p->goal_group_ = state.groupPositions(*p->group_);
  if (!p->has_goal_ && !request.goal_constraints.empty()) {
    p->pose_goal_ = true;
    p->goals_ = sampleGoalStates(*model, *p->group_, p->world_, state, poseTargets(*model, request, state));
    p->has_goal_ = !p->goals_.empty();
    if (p->has_goal_) p->goal_group_ = p->goals_.front();
  } else if (p->has_goal_) {
    p->goals_ = {p->goal_group_};
  }
  if (p->has_goal_ && !p->pose_goal_) {
    double tol = 0.0;
    for (const auto& c : request.goal_constraints.front().joint_constraints)
      tol = std::max({tol, c.tolerance_above, c.tolerance_below});
    p->goal_tolerance_ = std::max(tol, 1e-6);
  }
  return p;
}

namespace {

// ---- State space ----------------------------------------------------------------------------

// The group's joints as a real vector space; continuous joints wrap around (distance and
// interpolation take the short way, values stay in [-pi, pi]).
class GroupStateSpace : public ob::RealVectorStateSpace {
 public:
  GroupStateSpace(const RobotModel& model, const GroupModel& group)
      : ob::RealVectorStateSpace(static_cast<unsigned>(group.active_joints.size())) {
    ob::RealVectorBounds bounds(static_cast<unsigned>(group.active_joints.size()));
    for (std::size_t i = 0; i < group.active_joints.size(); ++i) {
      const JointModel& j = model.joint(group.active_joints[i]);
      bounds.setLow(static_cast<unsigned>(i), j.lower);
      bounds.setHigh(static_cast<unsigned>(i), j.upper);
      wraps_.push_back(j.wraps());
      any_wrap_ = any_wrap_ || j.wraps();
      setDimensionName(static_cast<unsigned>(i), j.name);
    }
    setBounds(bounds);
    setName(group.name);
  }

  double distance(const ob::State* a, const ob::State* b) const override {
    if (!any_wrap_) return ob::RealVectorStateSpace::distance(a, b);
    const double* x = a->as<StateType>()->values;
    const double* y = b->as<StateType>()->values;
    double d2 = 0.0;
    for (std::size_t i = 0; i < wraps_.size(); ++i) {
      double d = std::abs(x[i] - y[i]);
      if (wraps_[i]) d = std::min(d, 2 * M_PI - d);
      d2 += d * d;
    }
    return std::sqrt(d2);
  }

  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* out) const override {
    if (!any_wrap_) return ob::RealVectorStateSpace::interpolate(from, to, t, out);
    const double* x = from->as<StateType>()->values;
    const double* y = to->as<StateType>()->values;
    double* z = out->as<StateType>()->values;
    for (std::size_t i = 0; i < wraps_.size(); ++i) {
      double d = y[i] - x[i];
      if (wraps_[i]) {
        if (d > M_PI) d -= 2 * M_PI;
        if (d < -M_PI) d += 2 * M_PI;
        z[i] = wrap(x[i] + t * d);
      } else {
        z[i] = x[i] + t * d;
      }
    }
  }

  void enforceBounds(ob::State* s) const override {
    ob::RealVectorStateSpace::enforceBounds(s);  // wrapping dims hold [-pi, pi] bounds too
  }

  bool satisfiesBounds(const ob::State* s) const override {
    const double* x = s->as<StateType>()->values;
    for (std::size_t i = 0; i < wraps_.size(); ++i) {
      if (wraps_[i]) continue;
      if (x[i] < bounds_.low[i] - 1e-9 || x[i] > bounds_.high[i] + 1e-9) return false;
    }
    return true;
  }

  std::vector<char> wraps() const { return {wraps_.begin(), wraps_.end()}; }

  static double wrap(double a) {
    a = std::fmod(a + M_PI, 2 * M_PI);
    if (a < 0) a += 2 * M_PI;
    return a - M_PI;
  }

 private:
  std::vector<bool> wraps_;
  bool any_wrap_ = false;
};

// A uniform sampler with its own seed, so that a run's samples depend on its seed only.
}  // namespace

std::vector<char> wrappingDimensions(const ob::StateSpace& space) {
  if (const auto* g = dynamic_cast<const GroupStateSpace*>(&space)) return g->wraps();
  return std::vector<char>(space.getDimension(), 0);
}

namespace {

// OMPL 1.5's planners, samplers and simplifiers take their RNGs' seeds from one global
// sequence as they are constructed, so with runs on several threads a run's seeds would depend
// on which thread constructed first. A context is built under this lock right after the
// sequence is reset from the run's seed, and samplers (which planners also allocate while they
// solve) are made under it too: nothing draws from the sequence while a run is built, and a
// run's random choices depend on its seed only. Recursive: setup() allocates samplers.
std::recursive_mutex g_ompl_rng_mutex;

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed == 0 ? 1 : seed);
  }
};

}  // namespace

// ---- Validity checking ----------------------------------------------------------------------

// Collision checking of group states: the other joints keep the start state's values. Each
// thread that calls it gets its own kinematic state and collision context (OMPL's parallel
// planners call it from several threads); the creating thread's is found without a lock.
class GroupValidityChecker : public ob::StateValidityChecker {
 public:
  GroupValidityChecker(const ob::SpaceInformationPtr& si, const PlanningProblem& problem)
      : ob::StateValidityChecker(si), problem_(problem), owner_(std::this_thread::get_id()),
        own_(makeContext()) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }

  bool isValid(const ob::State* s) const override {
    Context& c = context();
    const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
    c.state.setGroupPositions(problem_.group(), x);
    return si_->satisfiesBounds(s) && c.collision.isValid(c.state);
  }

  double clearance(const ob::State* s) const override {
    Context& c = context();
    const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
    c.state.setGroupPositions(problem_.group(), x);
    forwardKinematics(*problem_.model(), c.state);
    return c.collision.worldDistance(c.state);
  }

  std::size_t checks() const {
    std::size_t n = own_->collision.checkCount();
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, c] : others_) n += c->collision.checkCount();
    return n;
  }

  /// Whether the motion from s1 to s2 is valid: s2 and the interpolated states at j / nd,
  /// j = 1 .. nd - 1 (nd = the space's valid segment count), as OMPL's
  /// DiscreteMotionValidator checks them, in the same bisection order, a batch of the sphere
  /// layer at a time (CollisionContext::anyCollision: the first collision found in any order
  /// decides). With `last_valid`, the states are checked from s1 on, s2 last
  /// (CollisionContext::firstCollision), and it receives the last valid state and its
  /// fraction, as OMPL's.
  bool motionValid(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>* last_valid) const {
    Context& c = context();
    const ob::StateSpace& space = *si_->getStateSpace();
    const int nd = static_cast<int>(space.validSegmentCount(s1, s2));
    c.order.clear();
    if (last_valid) {
      for (int j = 1; j < nd; ++j) c.order.push_back(j);
      c.order.push_back(nd);
    } else {
      c.order.push_back(nd);  // s2 first
      if (nd >= 2) {
        // OMPL's queue of intervals: the middle of each, then its two halves.
        std::size_t head = c.intervals.size();
        c.intervals.emplace_back(1, nd - 1);
        while (head < c.intervals.size()) {
          const auto [a, b] = c.intervals[head++];
          const int mid = (a + b) / 2;
          c.order.push_back(mid);
          if (a < mid) c.intervals.emplace_back(a, mid - 1);
          if (b > mid) c.intervals.emplace_back(mid + 1, b);
        }
        c.intervals.clear();
      }
    }
    const std::size_t n = static_cast<std::size_t>(problem_.model()->variableCount());
    const std::size_t count = c.order.size();
    const GroupModel& group = problem_.group();
    const double* base = c.state.positions().data();
    // Between two states within the bounds every interpolated state is within them (a box;
    // wrapping joints have none), up to rounding far below the bounds' tolerance.
    const bool inside = si_->satisfiesBounds(s1) && si_->satisfiesBounds(s2);
    // The states a batch of the sphere layer at a time: a motion that collides early is spared
    // the interpolation of the rest.
    const std::size_t chunk = static_cast<std::size_t>(std::max(1, c.collision.world().batchLanes()));
    c.rows.resize(chunk * n);
    std::size_t first = count;  // the first invalid state, in checking order
    for (std::size_t k0 = 0; k0 < count && first == count; k0 += chunk) {
      const std::size_t m = std::min(chunk, count - k0);
      std::size_t limit = m;  // the first state outside the bounds
      for (std::size_t k = 0; k < m; ++k) {
        const int j = c.order[k0 + k];
        const ob::State* x = s2;
        if (j < nd) {
          space.interpolate(s1, s2, static_cast<double>(j) / static_cast<double>(nd), c.scratch);
          x = c.scratch;
        }
        if (!inside && !si_->satisfiesBounds(x)) {
          limit = k;
          break;
        }
        double* row = c.rows.data() + k * n;
        std::copy(base, base + n, row);
        const double* v = x->as<ob::RealVectorStateSpace::StateType>()->values;
        for (std::size_t i = 0; i < group.variables.size(); ++i) row[group.variables[i]] = v[i];
      }
      if (!last_valid) {  // any colliding state decides
        if (limit < m || c.collision.anyCollision(c.state, c.rows.data(), m, n)) return false;
        continue;
      }
      const std::size_t hit = std::min(limit, c.collision.firstCollision(c.state, c.rows.data(), limit, n));
      if (hit < m) first = k0 + hit;
    }
    if (first == count) return true;
    if (last_valid) {
      const int j = c.order[first];  // the first invalid state: j / nd
      last_valid->second = static_cast<double>(j - 1) / static_cast<double>(nd);
      if (last_valid->first) space.interpolate(s1, s2, last_valid->second, last_valid->first);
    }
    return false;
  }

 private:
  struct Context {
    KinematicState state;
    CollisionContext collision;
    ob::State* scratch = nullptr;  // an interpolated state
    const ob::SpaceInformation* si = nullptr;
    std::vector<int> order;
    std::vector<std::pair<int, int>> intervals;
    std::vector<double> rows;
    Context(KinematicState s, CollisionContext c, const ob::SpaceInformation* info)
        : state(std::move(s)), collision(std::move(c)), scratch(info->allocState()), si(info) {}
    ~Context() { si->freeState(scratch); }
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
  };

  std::unique_ptr<Context> makeContext() const {
    KinematicState st(problem_.model());
    st.setPositions(problem_.startState());
    return std::make_unique<Context>(std::move(st), CollisionContext(problem_.world()), si_);
  }

  Context& context() const {
    if (std::this_thread::get_id() == owner_) return *own_;
    std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = others_[std::this_thread::get_id()];
    if (!slot) slot = makeContext();
    return *slot;
  }

  const PlanningProblem& problem_;
  std::thread::id owner_;
  std::unique_ptr<Context> own_;
  mutable std::mutex mutex_;
  mutable std::unordered_map<std::thread::id, std::unique_ptr<Context>> others_;
};

// OMPL's discrete motion checking with the same states and verdicts, several states checked at
// a time through the sphere layer.
class GroupMotionValidator : public ob::MotionValidator {
 public:
  GroupMotionValidator(const ob::SpaceInformationPtr& si, std::shared_ptr<const GroupValidityChecker> checker)
      : ob::MotionValidator(si), checker_(std::move(checker)) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = checker_->motionValid(s1, s2, nullptr);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const bool ok = checker_->motionValid(s1, s2, &last_valid);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

 private:
  std::shared_ptr<const GroupValidityChecker> checker_;
};

namespace {

void toState(const VecX& q, ob::State* s) {
  double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
  for (Eigen::Index i = 0; i < q.size(); ++i) x[i] = q[i];
}

VecX fromState(const ob::State* s, std::size_t n) {
  const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
  VecX q(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) q[static_cast<Eigen::Index>(i)] = x[i];
  return q;
}

std::once_flag g_ompl_setup;

// OMPL's messages on stderr as before, less the error OMPL prints each time PlanningContext
// resets the seed sequence (on purpose: see g_ompl_rng_mutex), and the experience planners'
// recall, which logs as errors what is its normal course (a stored path that no longer fits:
// SPARSdb "Unable to find path from start to goal", the repair planners' attempts).
class OmplOutput : public ompl::msg::OutputHandlerSTD {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* filename, int line) override {
    if (text.find("Random number generation already started") != std::string::npos) return;
    const std::string file = filename ? filename : "";
    if (file.find("SPARSdb.cpp") != std::string::npos || file.find("RetrieveRepair.cpp") != std::string::npos) return;
    // An experience planner without a database file (mbm plan; a benchmark's planner description)
    // plans with an empty one in memory, as meant.
    if (text.find("No file path has been specified") != std::string::npos) return;
    ompl::msg::OutputHandlerSTD::log(text, level, filename, line);
  }
};

}  // namespace

void initOmpl(std::uint64_t seed) {
  std::call_once(g_ompl_setup, [&] {
    static OmplOutput output;
    ompl::msg::useOutputHandler(&output);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed == 0 ? 1 : seed));
  });
}

PlanningContext::PlanningContext(const PlanningProblem& problem, const PlannerConfig& config,
                                 double segment_fraction, std::uint64_t seed, const std::filesystem::path& experience_file)
    : problem_(problem) {
  MBM_ASSERT(problem.hasGoalState());
  initOmpl(seed);
  std::lock_guard<std::recursive_mutex> lock(g_ompl_rng_mutex);
  // The sequence's generator takes any seed from 1; OMPL reports "random number generation
  // already started" on every reset, which the output handler (initOmpl) drops.
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(deriveSeed(seed, 0x726e67ULL) % 4000000000ULL) + 1);
  auto space = std::make_shared<GroupStateSpace>(*problem.model(), problem.group());
  const std::string experience = experienceOf(config);
  if (experience == "thunder") {
    auto t = std::make_unique<ompl::tools::Thunder>(space);
    experience_ = t.get();
    ss_ = std::move(t);
  } else if (experience == "lightning") {
    auto l = std::make_unique<ompl::tools::Lightning>(space);
    experience_ = l.get();
    ss_ = std::move(l);
  } else {
    ss_ = std::make_unique<og::SimpleSetup>(space);
  }
  const ob::SpaceInformationPtr si = ss_->getSpaceInformation();
  checker_ = std::make_shared<GroupValidityChecker>(si, problem);
  ss_->setStateValidityChecker(checker_);
  si->setMotionValidator(std::make_shared<GroupMotionValidator>(si, checker_));
  space->setLongestValidSegmentFraction(segment_fraction);
  auto counter = std::make_shared<std::atomic<std::uint64_t>>(0);
  space->setStateSamplerAllocator([counter, seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    std::lock_guard<std::recursive_mutex> lock(g_ompl_rng_mutex);
    return std::make_shared<SeededSampler>(s, static_cast<std::uint32_t>(deriveSeed(seed, (*counter)++)));
  });
  start_ = std::make_unique<ob::ScopedState<>>(space);
  goal_ = std::make_unique<ob::ScopedState<>>(space);
  toState(problem.start(), start_->get());
  toState(problem.goal(), goal_->get());
  ss_->setStartState(*start_);
  if (problem.goals().size() > 1) {
    auto goals = std::make_shared<ob::GoalStates>(si);
    ob::ScopedState<> g(space);
    for (const VecX& q : problem.goals()) {
      toState(q, g.get());
      goals->addState(g);
    }
    goals->setThreshold(problem.goalTolerance());
    ss_->setGoal(goals);
  } else {
    auto goal_state = std::make_shared<ob::GoalState>(si);
    goal_state->setState(*goal_);
    goal_state->setThreshold(problem.goalTolerance());
    ss_->setGoal(goal_state);
  }
  planner_ = allocatePlanner(config, si);  // InputError for bad configs
  ss_->setPlanner(planner_);
  if (experience_) {
    // Thunder plans from scratch on a second thread too: the same planner config.
    auto allocate = [config](const ob::SpaceInformationPtr& s) { return allocatePlanner(config, s); };
    if (auto* t = dynamic_cast<ompl::tools::Thunder*>(experience_)) t->setPlannerAllocator(allocate);
    if (auto* l = dynamic_cast<ompl::tools::Lightning*>(experience_)) l->setPlannerAllocator(allocate);
    // An empty path keeps the database in memory only; a missing file starts an empty one.
    if (!experience_file.empty()) experience_->setFilePath(experience_file.string());
  }
  // OMPL 1.5's SPARSdb (Thunder) prints its settings to std::cout while it sets up: not mbm's
  // output. (Under g_ompl_rng_mutex, held here; mbm writes to std::cout only from the main thread
  // after planning.)
  struct Silence {
    struct Null : std::streambuf {
      int overflow(int c) override { return c; }
    } null;
    std::streambuf* out = nullptr;
    explicit Silence(bool on) : out(on ? std::cout.rdbuf(&null) : nullptr) {}
    ~Silence() {
      if (out) std::cout.rdbuf(out);
    }
  } silence(experience_ != nullptr);
  ss_->setup();
}

std::size_t PlanningContext::experiences() const { return experience_ ? experience_->getExperiencesCount() : 0; }

bool PlanningContext::recordExperience() {
  if (!experience_) return false;
  experience_->doPostProcessing();
  return experience_->getFilePath().empty() ? true : experience_->save();
}

PlanningContext::~PlanningContext() = default;

bool PlanningContext::startValid() const { return checker_->isValid(start_->get()); }
bool PlanningContext::goalValid() const { return checker_->isValid(goal_->get()); }
std::size_t PlanningContext::collisionChecks() const { return checker_->checks(); }

std::vector<VecX> PlanningContext::states(const og::PathGeometric& path) const {
  std::vector<VecX> out;
  // PathGeometric::getStates() is not const in OMPL 1.5; it only returns a reference.
  for (const ob::State* s : const_cast<og::PathGeometric&>(path).getStates())
    out.push_back(fromState(s, problem_.group().active_joints.size()));
  return out;
}

// ---- Planning -------------------------------------------------------------------------------

namespace {

// One planner run at one motion-checking resolution.
PlanResult planOnce(const PlanningProblem& problem, const PlannerConfig& config, const PlanningOptions& options,
                    double segment_fraction, double timeout, std::uint64_t seed) {
  PlanResult result;
  PlanningContext ctx(problem, config, segment_fraction, seed);  // InputError for bad configs
  og::SimpleSetup& ss = ctx.simpleSetup();
  try {
    if (!ctx.startValid()) {
      result.status = PlanStatus::InvalidStart;
      result.message = "the start state is in collision or outside the joint limits";
      result.collision_checks = ctx.collisionChecks();
      return result;
    }
    if (!ctx.goalValid()) {
      result.status = PlanStatus::InvalidGoal;
      result.message = "the goal state is in collision or outside the joint limits";
      result.collision_checks = ctx.collisionChecks();
      return result;
    }
    // A condition checked when the planner asks (OMPL's solve(double) polls from a second
    // thread and can lose up to a millisecond per run).
    const ob::PlannerStatus st = ss.solve(ob::timedPlannerTerminationCondition(timeout));
    result.plan_time = ss.getLastPlanComputationTime();
    if (st == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
      result.status = PlanStatus::Approximate;
    } else if (st != ob::PlannerStatus::EXACT_SOLUTION) {
      result.status = st == ob::PlannerStatus::INVALID_START ? PlanStatus::InvalidStart
                      : st == ob::PlannerStatus::INVALID_GOAL ? PlanStatus::InvalidGoal
                      : st == ob::PlannerStatus::CRASH        ? PlanStatus::Crash
                                                              : PlanStatus::Timeout;
    } else {
      og::PathGeometric& path = ss.getSolutionPath();
      og::PathGeometric raw(path);
      if (options.simplify && options.seeded_simplify) {
        const ompl::time::point t0 = ompl::time::now();
        Rng rng(deriveSeed(seed, 0x73696d70ULL));
        const std::vector<VecX> shorter = shortcutPath(problem, ctx.states(path), segment_fraction, rng);
        path.clear();
        ob::ScopedState<> s(ctx.spaceInformation());
        for (const VecX& q : shorter) {
          toState(q, s.get());
          path.append(s.get());
        }
        result.simplify_time = ompl::time::seconds(ompl::time::now() - t0);
      } else if (options.simplify) {
        const ompl::time::point t0 = ompl::time::now();
        ss.getPathSimplifier()->simplify(path, options.simplify_timeout);
        result.simplify_time = ompl::time::seconds(ompl::time::now() - t0);
      }
      // Shortcuts are checked at the planner's resolution too: fall back to the raw path.
      if (options.simplify && !pathValid(problem, ctx.states(path), options.validation_fraction)) path = raw;
      if (!pathValid(problem, ctx.states(path), options.validation_fraction)) {
        result.status = PlanStatus::InvalidPath;
        result.message = "the path collides between its states at the validation resolution";
      } else {
        PathCertificate cert;
        if (options.certify) cert = certifyPath(problem, ctx.states(path));
        if (options.certify && !cert.certified) {
          result.status = PlanStatus::InvalidPath;
          result.message = "the path is not free in continuous time (segment " + std::to_string(cert.segment) +
                           "): " + cert.message;
        } else {
          if (options.interpolate_states > 0) path.interpolate(options.interpolate_states);
          result.status = PlanStatus::Solved;
          result.length = path.length();
          result.path = ctx.states(path);
          result.certified = cert.certified;
          if (options.certify) result.min_clearance = cert.min_clearance;
        }
      }
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    result.status = PlanStatus::Crash;
    result.message = e.what();
  }
  result.collision_checks = ctx.collisionChecks();
  return result;
}

}  // namespace

PlanResult plan(const PlanningProblem& problem, const PlannerConfig& config, const PlanningOptions& options) {
  initOmpl(options.seed);
  if (!problem.hasGoalState()) {
    PlanResult result;
    result.status = PlanStatus::NoIkSolution;
    result.message = "IK found no collision-free state for the pose goal";
    return result;
  }
  // A path that fails re-validation came from motions checked too coarsely: plan again at a
  // finer resolution with the time left, as long as attempts remain.
  PlanResult total;
  double fraction = options.segment_fraction;
  double left = options.timeout;
  for (unsigned attempt = 0; attempt < std::max(1u, options.max_attempts); ++attempt) {
    PlanResult r = planOnce(problem, config, options, fraction, left, deriveSeed(options.seed, attempt));
    r.plan_time += total.plan_time;
    r.simplify_time += total.simplify_time;
    r.collision_checks += total.collision_checks;
    r.attempts = attempt + 1;
    total = std::move(r);
    left = options.timeout - total.plan_time - total.simplify_time;
    if (total.status != PlanStatus::InvalidPath || left <= 0.0) break;
    fraction = std::max(fraction / 2.0, options.validation_fraction);
  }
  return total;
}

namespace {

// Validity of group states and of the straight motions between them (interpolated at a
// fraction of the space's extent, continuous joints the short way round).
class PathChecker {
 public:
  PathChecker(const PlanningProblem& problem, double fraction)
      : problem_(problem), space_(*problem.model(), problem.group()), ctx_(problem.world()),
        state_(problem.model()), step_(std::max(fraction * space_.getMaximumExtent(), 1e-6)),
        sa_(space_.allocState()), sb_(space_.allocState()), sm_(space_.allocState()),
        q_(static_cast<Eigen::Index>(problem.group().active_joints.size())) {
    state_.setPositions(problem.startState());
  }
  ~PathChecker() {
    space_.freeState(sa_);
    space_.freeState(sb_);
    space_.freeState(sm_);
  }
  PathChecker(const PathChecker&) = delete;
  PathChecker& operator=(const PathChecker&) = delete;

  bool valid(const VecX& q) {
    state_.setGroupPositions(problem_.group(), q.data());
    return withinBounds(*problem_.model(), problem_.group(), state_.positions(), 1e-6) && ctx_.isValid(state_);
  }
  double distance(const VecX& a, const VecX& b) {
    toState(a, sa_);
    toState(b, sb_);
    return space_.distance(sa_, sb_);
  }
  VecX interpolate(const VecX& a, const VecX& b, double t) {
    toState(a, sa_);
    toState(b, sb_);
    space_.interpolate(sa_, sb_, t, sm_);
    return fromState(sm_, static_cast<std::size_t>(q_.size()));
  }
  /// The motion from a to b, a excluded (its validity is the caller's).
  bool motionValid(const VecX& a, const VecX& b) {
    toState(a, sa_);
    toState(b, sb_);
    const int n = static_cast<int>(std::ceil(space_.distance(sa_, sb_) / step_));
    if (n == 0) return valid(b);
    // Every state, then the collision checks several at a time (CollisionContext::firstCollision).
    const GroupModel& group = problem_.group();
    const std::size_t nv = static_cast<std::size_t>(problem_.model()->variableCount());
    rows_.resize(static_cast<std::size_t>(n) * nv);
    for (int i = 1; i <= n; ++i) {
      space_.interpolate(sa_, sb_, static_cast<double>(i) / n, sm_);
      state_.setGroupPositions(group, sm_->as<ob::RealVectorStateSpace::StateType>()->values);
      if (!withinBounds(*problem_.model(), group, state_.positions(), 1e-6)) return false;
      std::copy(state_.positions().data(), state_.positions().data() + nv, rows_.data() + static_cast<std::size_t>(i - 1) * nv);
    }
    const auto count = static_cast<std::size_t>(n);
    return ctx_.firstCollision(state_, rows_.data(), count, nv) == count;
  }

 private:
  const PlanningProblem& problem_;
  GroupStateSpace space_;
  CollisionContext ctx_;
  KinematicState state_;
  double step_;
  ob::State *sa_, *sb_, *sm_;
  VecX q_;
  std::vector<double> rows_;
};

double pathLength(PathChecker& checker, const std::vector<VecX>& path) {
  double l = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) l += checker.distance(path[k - 1], path[k]);
  return l;
}

// Drops states that a straight motion can skip: from each kept state, go on to later states
// while the direct motion to them is valid (one failing check per kept state, so linear in
// the path's length). Deterministic.
std::vector<VecX> reduceVertices(PathChecker& checker, const std::vector<VecX>& path) {
  if (path.size() <= 2) return path;
  std::vector<VecX> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = i + 1;
    while (j + 1 < path.size() && checker.motionValid(path[i], path[j + 1])) ++j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

std::vector<VecX> shortcutPath(const PlanningProblem& problem, const std::vector<VecX>& path, double fraction,
                               Rng& rng, int rounds) {
  if (path.size() <= 2) return path;
  PathChecker checker(problem, fraction);
  std::vector<VecX> p = reduceVertices(checker, path);
  for (int r = 0; r < rounds && p.size() >= 2; ++r) {
    // Two points along the path (segment index + fraction); connect them if that is valid
    // and shorter than the path between them.
    const std::size_t segs = p.size() - 1;
    std::size_t s1 = static_cast<std::size_t>(rng.below(segs)), s2 = static_cast<std::size_t>(rng.below(segs));
    double t1 = rng.uniform01(), t2 = rng.uniform01();
    if (s1 > s2 || (s1 == s2 && t1 > t2)) {
      std::swap(s1, s2);
      std::swap(t1, t2);
    }
    if (s1 == s2) continue;  // within one straight segment: nothing to gain
    const VecX a = checker.interpolate(p[s1], p[s1 + 1], t1);
    const VecX b = checker.interpolate(p[s2], p[s2 + 1], t2);
    double along = checker.distance(a, p[s1 + 1]) + checker.distance(p[s2], b);
    for (std::size_t k = s1 + 1; k < s2; ++k) along += checker.distance(p[k], p[k + 1]);
    if (checker.distance(a, b) >= along - 1e-9) continue;
    if (!checker.valid(a) || !checker.motionValid(a, b)) continue;
    std::vector<VecX> q(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(s1) + 1);
    q.push_back(a);
    q.push_back(b);
    q.insert(q.end(), p.begin() + static_cast<std::ptrdiff_t>(s2) + 1, p.end());
    p = std::move(q);
  }
  p = reduceVertices(checker, p);
  return pathLength(checker, p) <= pathLength(checker, path) ? p : path;
}

bool pathValid(const PlanningProblem& problem, const std::vector<VecX>& path, double fraction) {
  if (path.empty()) return false;
  PathChecker checker(problem, fraction);
  if (!checker.valid(path.front())) return false;
  for (std::size_t k = 1; k < path.size(); ++k)
    if (!checker.motionValid(path[k - 1], path[k])) return false;
  return true;
}

PathCertificate certifyPath(const PlanningProblem& problem, const std::vector<VecX>& path,
                            const CertifyOptions& options) {
  KinematicState state(problem.model());
  state.setPositions(problem.startState());
  return certifyPath(*problem.world(), problem.group(), state, path, options);
}

// ---- Trajectory files -----------------------------------------------------------------------

std::string trajectoryToYaml(const std::vector<std::string>& joint_names, const std::vector<VecX>& path,
                             double seconds_per_point, double min_clearance) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "joint_trajectory" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "header" << YAML::Value << YAML::BeginMap << YAML::Key << "frame_id" << YAML::Value << ""
      << YAML::EndMap;
  out << YAML::Key << "joint_names" << YAML::Value << YAML::Flow << joint_names;
  out << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < path.size(); ++i) {
    out << YAML::BeginMap << YAML::Key << "positions" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index k = 0; k < path[i].size(); ++k) out << path[i][k];
    out << YAML::EndSeq;
    out << YAML::Key << "time_from_start" << YAML::Value << seconds_per_point * static_cast<double>(i);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  if (std::isfinite(min_clearance)) {
    out << YAML::Key << "mbm" << YAML::Value << YAML::BeginMap << YAML::Key << "certified" << YAML::Value << true
        << YAML::Key << "min_clearance" << YAML::Value << min_clearance << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveTrajectory(const std::vector<std::string>& joint_names, const std::vector<VecX>& path,
                    const std::filesystem::path& file, double min_clearance) {
  writeFileAtomic(file, trajectoryToYaml(joint_names, path, 0.0, min_clearance));
}

std::pair<std::vector<std::string>, std::vector<VecX>> loadTrajectory(const std::filesystem::path& file) {
  const Yaml doc = Yaml::loadFile(file);
  const Yaml jt = doc.required("joint_trajectory", "a joint trajectory");
  auto names = jt.required("joint_names", "a list of joint names").asStrings();
  std::vector<VecX> path;
  const Yaml points = jt["points"];
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto v = points[i].required("positions", "a list of numbers").asDoubles(static_cast<int>(names.size()));
    path.push_back(Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size())));
  }
  return {std::move(names), std::move(path)};
}

}  // namespace mbm
