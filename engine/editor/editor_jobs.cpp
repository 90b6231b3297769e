// The editor's background jobs (editor_jobs.h): one worker thread each, atomics for progress,
// a mutex around the values handed back.
#include <mbm/editor_jobs.h>
#include <mbm/worker_thread.h>

#include <mbm/collision.h>
#include <mbm/error.h>
#include <mbm/kinematics.h>
#include <mbm/report.h>
#include <mbm/rng.h>
#include <mbm/scene_sampler.h>

#include "editor_detail.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

namespace mbm {

namespace fs = std::filesystem;

std::string to_string(JobState state) {
  switch (state) {
    case JobState::Idle: return "idle";
    case JobState::Running: return "running";
    case JobState::Finished: return "finished";
    case JobState::Cancelled: return "cancelled";
    case JobState::Failed: return "failed";
  }
  return "unknown";
}

std::optional<EditorProblem> editorProblem(const EditorDocument& document, const ResourceResolver& resolver,
                                           RobotModelPtr model) {
  if (!document.config()) return std::nullopt;
  EditorProblem p;
  p.config = *document.config();
  p.contents = document.contents();
  p.resolver = resolver;
  p.model = std::move(model);
  return p;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// ---- grounding queries as ProblemGenerator does ------------------------------------------------

void orderedChoices(const std::vector<ObjectQuery>& all, std::size_t k, Query& prefix, std::vector<bool>& used,
                    std::vector<Query>& out) {
  if (prefix.size() == k) {
    out.push_back(prefix);
    return;
  }
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    prefix.push_back(all[i]);
    orderedChoices(all, k, prefix, used, out);
    prefix.pop_back();
    used[i] = false;
  }
}


// What the worker threads keep between requests: loading a robot or a URDF scene and building
// a collision world are the slow parts of a probe, and a drag changes neither.
struct Cache {
  std::string robot_key;
  RobotModelPtr model;
  fs::path urdf_scene;
  std::shared_ptr<const ArticulatedScene> articulated;
  RobotModelPtr world_model;
  PlanningScene world_scene;
  CollisionWorldPtr world;
  AllowedCollisionMatrix acm;
  RobotModelPtr acm_model;
};

std::string robotSpec(const ProblemConfig& c) {
  return c.robot_file.empty() ? c.robot_description : c.robot_file.string();
}

RobotModelPtr modelFor(const EditorProblem& p, Cache& cache) {
  if (p.model) return p.model;
  std::string key = robotSpec(p.config);
  for (const fs::path& d : p.resolver.searchPath()) key += "\n" + d.string();
  if (!cache.model || cache.robot_key != key) {
    cache.model = loadRobot(robotSpec(p.config), p.resolver, false);
    cache.robot_key = key;
  }
  return cache.model;
}

// The robot, group, tips and offsets of a problem, with ProblemGenerator::create's checks
// and messages, and the sampler of its scene (variations only when asked for).
struct Grounding {
  RobotModelPtr model;
  const GroupModel* group = nullptr;
  std::vector<int> tips;
  std::vector<Pose> ee;  // per tip
  std::unique_ptr<SceneSampler> sampler;
  VecX default_state;
  IkOptions ik;
  AllowedCollisionMatrix acm;
  bool dependent = true;
};

Grounding ground(const EditorProblem& p, Cache& cache, bool with_variations) {
  Grounding g;
  const ProblemConfig& config = p.config;
  const std::string cfg = config.file.string();
  g.model = modelFor(p, cache);
  const RobotModel& model = *g.model;
  g.group = model.findGroup(config.planning_group);
  if (!g.group) {
    std::string known;
    for (const GroupModel& gm : model.groups()) known += (known.empty() ? "" : ", ") + gm.name;
    throw InputError(cfg, "planning_group",
                     "unknown group '" + config.planning_group + "' of robot " + model.name() + " (it has: " + known + ")");
  }
  const std::vector<EeOffset>& offsets = p.contents.ee_offsets;
  if (config.ee_offset_list) {
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      const int l = model.linkIndex(offsets[i].tip);
      if (l < 0)
        throw InputError(cfg, "ee_offset[" + std::to_string(i) + "].ee_tip",
                         "unknown link '" + offsets[i].tip + "' of robot " + model.name());
      g.tips.push_back(l);
    }
    if (g.tips.empty()) throw InputError(cfg, "ee_offset", "expected at least one end-effector");
  } else {
    if (g.group->tips.size() != 1) {
      std::string tips;
      for (int t : g.group->tips) tips += (tips.empty() ? "" : ", ") + model.link(t).name;
      throw InputError(cfg, "ee_offset",
                       "group '" + g.group->name + "' has " + std::to_string(g.group->tips.size()) + " tips (" + tips +
                           "): give ee_offset as a list with an ee_tip for each");
    }
    g.tips = g.group->tips;
  }
  for (int t : g.tips) {
    int l = t;
    bool moved = false;
    while (l >= 0 && !moved) {
      moved = std::find(g.group->links.begin(), g.group->links.end(), l) != g.group->links.end();
      l = model.link(l).parent_link;
    }
    if (!moved)
      throw InputError(cfg, "ee_offset",
                       "tip link '" + model.link(t).name + "' is not moved by group '" + g.group->name + "'");
  }
  for (std::size_t i = 0; i < g.tips.size(); ++i)
    g.ee.push_back(offsets.empty() ? Pose::Identity() : offsets[std::min(i, offsets.size() - 1)].offset);
  g.dependent = config.ee_dependency || g.tips.size() == 1;

  // The nominal scene as SceneSampler::load() makes it, from the document's scene.
  std::vector<Variation> variations = with_variations ? p.contents.variations : std::vector<Variation>{};
  const std::string source = config.variation_file.empty() ? std::string("variation") : config.variation_file.string();
  if (config.scene_is_urdf) {
    if (!cache.articulated || cache.urdf_scene != config.scene_file) {
      cache.articulated = ArticulatedScene::load(config.scene_file, p.resolver);
      cache.urdf_scene = config.scene_file;
    }
    g.sampler = std::make_unique<SceneSampler>(cache.articulated, p.contents.base_offset, std::move(variations), source);
  } else {
    PlanningScene nominal = p.contents.scene;
    KinematicState state(g.model);
    state.setToDefault();
    if (!nominal.robot_state.empty()) state.apply(nominal.robot_state, config.scene_file.string() + ": robot_state");
    forwardKinematics(model, state);
    resolveObjectFrames(nominal, model, state);
    g.sampler = std::make_unique<SceneSampler>(std::move(nominal), p.contents.base_offset, std::move(variations), source);
  }

  KinematicState state(g.model);
  state.setToDefault();
  g.default_state = state.positions();
  // ProblemGenerator::generate()'s IK options.
  g.ik.timeout = 1e9;  // attempts only, so results do not depend on the machine
  g.ik.max_attempts = p.options.ik_attempts;
  if (g.tips.size() > 1)
    g.ik.approximate_distance = p.options.multi_tip_approximate.value_or(config.ik_approximate.value_or(0.05));
  if (cache.acm_model != g.model) {
    cache.acm = srdfMatrix(model);
    cache.acm_model = g.model;
  }
  g.acm = cache.acm;
  return g;
}

// InputError when a query names an object the scene lacks (ProblemGenerator::create's message).
void requireObjects(const EditorProblem& p, const Query& q, const PlanningScene& scene) {
  for (const ObjectQuery& o : q) {
    if (scene.findObject(o.object)) continue;
    std::string known;
    for (const CollisionObject& c : scene.objects) known += (known.empty() ? "" : ", ") + c.id;
    throw InputError(p.config.queries_file.string(), o.field,
                     "unknown object '" + o.object + "' (the scene " + p.config.scene + " has: " + known + ")");
  }
}

// ProblemGenerator::targets() with the document's end-effector offsets.
std::vector<IkTarget> targetsFor(const Grounding& g, const Query& query, const PlanningScene& scene) {
  std::vector<IkTarget> out;
  for (std::size_t i = 0; i < query.size() && i < g.tips.size(); ++i) {
    const ObjectQuery& q = query[i];
    const CollisionObject* o = scene.findObject(q.object);
    MBM_ASSERT(o != nullptr);
    IkTarget t;
    t.link = g.tips[i];
    t.pose = objectPose(*o) * q.offset * g.ee[i].inverse();
    t.position_tolerance = q.position_tolerance / 2;  // a box of these side lengths
    t.position_axes = Mat3::Identity();               // axis-aligned, as the original's region
    t.orientation_tolerance = q.orientation_tolerance;
    out.push_back(t);
  }
  return out;
}

// A scene as ProblemGenerator::generate() checks (and writes) it: the robot at its default
// state, the SRDF's matrix.
void prepareScene(const Grounding& g, PlanningScene& scene) {
  scene.robot_model_name = g.model->name();
  scene.robot_state = stateMessage(*g.model, g.default_state);
  scene.acm = g.acm;
}

// The collision world of a prepared scene, built again only when the scene changed.
CollisionWorldPtr cachedWorld(const Grounding& g, const PlanningScene& scene, Cache& cache) {
  if (cache.world && cache.world_model == g.model && editor::sameScene(cache.world_scene, scene)) return cache.world;
  cache.world = CollisionWorld::create(g.model, scene);
  cache.world_model = g.model;
  cache.world_scene = scene;
  return cache.world;
}

// solveIk() in blocks of restarts, so that a newer request (or a cancel) can stop it between
// blocks. Each block after the first starts from the state the next restart of one call would
// draw, so the attempts are one call's (same solution, same success). With several tips the
// approximation kept across blocks is the one with the least position + orientation error,
// which may differ from the one a single call keeps (never whether one is found).
constexpr int kBlock = 10;

IkResult solveInBlocks(const Grounding& g, KinematicState& state, const std::vector<IkTarget>& targets,
                       CollisionContext* ctx, Rng& rng, const IkOptions& ik, const std::function<bool()>& abandon,
                       bool& abandoned) {
  const RobotModel& model = *g.model;
  const GroupModel& group = *g.group;
  const VecX seed = state.groupPositions(group);
  IkResult out;
  out.position_error = out.orientation_error = std::numeric_limits<double>::infinity();
  std::optional<IkResult> best_approx;
  bool colliding = false;
  abandoned = false;
  VecX q(static_cast<Eigen::Index>(group.variables.size()));
  for (int made = 0; made < ik.max_attempts;) {
    if (abandon && abandon()) {
      abandoned = true;
      break;
    }
    IkOptions o = ik;
    o.max_attempts = std::min(kBlock, ik.max_attempts - made);
    if (made > 0) {  // the restart solveIk() would draw next, in its order
      for (Eigen::Index i = 0; i < q.size(); ++i) {
        const JointModel& j = model.joint(group.active_joints[static_cast<std::size_t>(i)]);
        q[i] = rng.uniform(j.lower, j.upper);
      }
      state.setGroupPositions(group, q.data());
    }
    const IkResult r = solveIk(model, group, state, targets, ctx, rng, o);
    made += o.max_attempts;
    out.attempts += r.attempts;
    out.iterations += r.iterations;
    out.seconds += r.seconds;
    if (r.solved()) {
      out.status = IkStatus::Solved;
      out.q = r.q;
      out.position_error = out.orientation_error = 0.0;
      return out;
    }
    if (r.status == IkStatus::OnlyColliding) colliding = true;
    if (r.status == IkStatus::Approximate) {
      if (!best_approx || r.position_error + r.orientation_error <
                              best_approx->position_error + best_approx->orientation_error)
        best_approx = r;
    } else if (r.position_error + r.orientation_error < out.position_error + out.orientation_error) {
      out.position_error = r.position_error;
      out.orientation_error = r.orientation_error;
    }
  }
  if (best_approx && !abandoned) {
    out.status = IkStatus::Approximate;
    out.q = best_approx->q;
    out.position_error = best_approx->position_error;
    out.orientation_error = best_approx->orientation_error;
    state.setGroupPositions(group, out.q.data());
  } else {
    out.status = colliding ? IkStatus::OnlyColliding : IkStatus::NoSolution;
    state.setGroupPositions(group, seed.data());
  }
  forwardKinematics(model, state);
  return out;
}

// "collides with side_front": the world body hit deepest, else the robot's own links.
std::string collisionReason(CollisionContext& ctx, const KinematicState& state, const RobotModel& model) {
  std::vector<Contact> contacts;
  ctx.contacts(state, contacts);
  const Contact* world = nullptr;
  const Contact* self = nullptr;
  for (const Contact& c : contacts) {
    const bool a_robot = model.linkIndex(c.body_a) >= 0, b_robot = model.linkIndex(c.body_b) >= 0;
    if (a_robot && b_robot) {
      if (!self || c.depth > self->depth) self = &c;
    } else if (!world || c.depth > world->depth) {
      world = &c;
    }
  }
  if (world) return "collides with " + (model.linkIndex(world->body_a) >= 0 ? world->body_b : world->body_a);
  if (self) return "collides with itself (" + self->body_a + ", " + self->body_b + ")";
  return "no collision-free IK solution";
}

}  // namespace

std::vector<Query> groupQueries(const std::vector<ObjectQuery>& object_queries, std::size_t tips, bool dependent) {
  std::map<std::string, ObjectQuery> by_name;
  for (const ObjectQuery& q : object_queries) by_name[q.name()] = q;
  std::vector<ObjectQuery> unique;
  for (const auto& [n, q] : by_name) unique.push_back(q);
  std::vector<Query> out;
  if (dependent) {
    for (const ObjectQuery& q : unique) out.push_back(Query(tips, q));
  } else {
    Query prefix;
    std::vector<bool> used(unique.size(), false);
    orderedChoices(unique, tips, prefix, used, out);
  }
  return out;
}

// ---- QueryProbe -------------------------------------------------------------------------------

struct QueryProbe::Impl {
  mutable std::mutex mutex;
  mutable std::condition_variable cv;
  std::optional<Request> pending;
  bool running = false;
  std::optional<Result> latest;
  std::atomic<bool> newer{false};  // a request waits: the running one is abandoned
  std::atomic<bool> quit{false};
  Cache cache;  // the worker's
  std::thread thread;

  void loop();
  Result solve(const Request& r, bool& abandoned);
};

QueryProbe::Result QueryProbe::Impl::solve(const Request& req, bool& abandoned) {
  const auto t0 = Clock::now();
  Result res;
  res.ticket = req.ticket;
  abandoned = false;
  try {
    const EditorProblem& p = req.problem;
    const Grounding g = ground(p, cache, false);
    const RobotModel& model = *g.model;
    for (int v = 0; v < model.variableCount(); ++v) res.joint_names.push_back(model.variableName(v));
    KinematicState state(g.model);
    state.setPositions(g.default_state);
    for (std::size_t i = 0; i < req.seed_names.size() && i < req.seed_values.size(); ++i) {
      const int v = model.variableIndex(req.seed_names[i]);
      if (v >= 0) state.setPosition(v, req.seed_values[i]);
    }
    auto showState = [&] {
      res.joint_values.assign(state.positions().data(), state.positions().data() + state.positions().size());
    };
    showState();

    const std::vector<ObjectQuery>& list = req.goal ? p.contents.queries.goal : p.contents.queries.start;
    const char* list_name = req.goal ? "goal_queries" : "start_queries";
    if (req.index >= list.size())
      throw InputError(list_name, "", "no query " + std::to_string(req.index) + " (there are " +
                                          std::to_string(list.size()) + ")");
    const ObjectQuery& edited = list[req.index];
    Query query;
    if (g.dependent) {
      query = Query(g.tips.size(), edited);
    } else {
      for (const Query& q : groupQueries(list, g.tips.size(), false))
        if (q.front().name() == edited.name()) {
          query = q;
          query.front() = edited;
          break;
        }
      if (query.empty())
        throw InputError(p.config.queries_file.string(), list_name,
                         "too few distinct queries for " + std::to_string(g.tips.size()) + " end-effectors");
    }
    res.query_name = queryName(query);
    PlanningScene scene = g.sampler->nominal();
    requireObjects(p, query, scene);
    res.targets = targetsFor(g, query, scene);
    prepareScene(g, scene);
    const CollisionWorldPtr world = cachedWorld(g, scene, cache);
    CollisionContext ctx(world);
    const VecX seed_state = state.positions();
    const auto abandon = [this] { return newer.load() || quit.load(); };

    Rng rng(req.seed);
    const IkResult r = solveInBlocks(g, state, res.targets, &ctx, rng, g.ik, abandon, abandoned);
    if (abandoned) return res;
    res.status = r.status;
    res.attempts = r.attempts;
    res.ok = r.usable();
    if (res.ok) {
      showState();
    } else if (r.status == IkStatus::OnlyColliding) {
      // The same attempts without collision checks stop at the first solution, the one that
      // collided first: name what it hits.
      state.setPositions(seed_state);
      Rng again(req.seed);
      IkOptions free = g.ik;
      free.check_collisions = false;
      const IkResult c = solveInBlocks(g, state, res.targets, nullptr, again, free, abandon, abandoned);
      if (abandoned) return res;
      if (c.usable()) {
        showState();
        res.reason = collisionReason(ctx, state, model);
      } else {
        res.reason = "no collision-free IK solution";
      }
    } else {
      res.reason = "no IK solution";
    }
  } catch (const std::exception& e) {
    res.ok = false;
    res.reason = e.what();
  }
  res.seconds = since(t0);
  return res;
}

void QueryProbe::Impl::loop() {
  for (;;) {
    Request req;
    {
      std::unique_lock<std::mutex> lock(mutex);
      cv.wait(lock, [&] { return pending.has_value() || quit.load(); });
      if (quit) return;
      req = std::move(*pending);
      pending.reset();
      newer = false;
      running = true;
    }
    bool abandoned = false;
    Result r = solve(req, abandoned);
    {
      std::lock_guard<std::mutex> lock(mutex);
      running = false;
      if (!abandoned && (!latest || r.ticket >= latest->ticket)) latest = std::move(r);
    }
    cv.notify_all();
  }
}

QueryProbe::QueryProbe() : impl_(std::make_unique<Impl>()) {
  impl_->thread = std::thread([this] { impl_->loop(); });
}

QueryProbe::~QueryProbe() {
  {
    // Under the mutex: set between the worker's test of its wait predicate and its sleep,
    // the notification would be lost and the join would wait for ever.
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->quit = true;
  }
  impl_->cv.notify_all();
  impl_->thread.join();
}

void QueryProbe::submit(Request request) {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->pending = std::move(request);
    impl_->newer = true;
  }
  impl_->cv.notify_all();
}

std::optional<QueryProbe::Result> QueryProbe::take(std::uint64_t min_ticket) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->latest && impl_->latest->ticket >= min_ticket) return impl_->latest;
  return std::nullopt;
}

bool QueryProbe::busy() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->pending.has_value() || impl_->running;
}

void QueryProbe::wait() const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  impl_->cv.wait(lock, [&] { return !impl_->pending.has_value() && !impl_->running; });
}

// ---- a worker thread for the run-once jobs ------------------------------------------------

namespace {

// One background run at a time: start() stops and joins the previous one. The owner calls
// start() and stop() under its own control mutex (they reassign the thread).
class Worker {
 public:
  ~Worker() { stop(); }
  void start(std::function<void()> body) {
    stop();
    cancel_ = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_ = true;
    }
    thread_ = WorkerThread([this, body = std::move(body)] {
      body();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        running_ = false;
      }
      cv_.notify_all();
    });
  }
  void cancel() { cancel_ = true; }
  void stop() {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
  }
  void wait() const {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return !running_; });
  }
  const std::atomic<bool>* flag() const { return &cancel_; }
  bool cancelled() const { return cancel_.load(); }

 private:
  WorkerThread thread_;  // deep stack: jobs run OMPL's planners, which recurse
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  bool running_ = false;
};

}  // namespace

// ---- VariationPreview -------------------------------------------------------------------------

struct VariationPreview::Impl {
  std::mutex control;  // start() against start() and the destructor
  mutable std::mutex mutex;
  Results results;
  std::atomic<JobState> state{JobState::Idle};
  std::atomic<std::size_t> done{0}, total{0};
  Cache cache;  // used by the worker only (one run at a time)
  Worker worker;  // last: joined before the rest goes

  void run(const EditorProblem& p, std::size_t n, std::uint64_t seed);
};

void VariationPreview::Impl::run(const EditorProblem& p, std::size_t n, std::uint64_t seed) {
  const auto t0 = Clock::now();
  auto finish = [&](JobState s, const std::string& error = "") {
    std::lock_guard<std::mutex> lock(mutex);
    results.state = s;
    results.error = error;
    results.seconds = since(t0);
    state = s;
  };
  try {
    const Grounding g = ground(p, cache, true);
    const PlanningScene nominal = g.sampler->nominal();
    std::vector<Query> queries;
    std::vector<QueryCount> counts;
    for (bool goal : {false, true}) {
      const auto& list = goal ? p.contents.queries.goal : p.contents.queries.start;
      if (list.empty()) {
        if (goal) throw InputError(p.config.queries_file.string(), "goal_queries", "expected at least one goal query");
        continue;
      }
      const std::vector<Query> grouped = groupQueries(list, g.tips.size(), g.dependent);
      if (grouped.empty())
        throw InputError(p.config.queries_file.string(), goal ? "goal_queries" : "start_queries",
                         "too few distinct " + std::string(goal ? "goal" : "start") + " queries for " +
                             std::to_string(g.tips.size()) + " end-effectors");
      for (const Query& q : grouped) {
        requireObjects(p, q, nominal);
        queries.push_back(q);
        counts.push_back({queryName(q), goal, 0});
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      results.queries = counts;
    }
    const auto cancelled = [this] { return worker.cancelled(); };
    for (std::size_t i = 1; i <= n; ++i) {
      if (cancelled()) return finish(JobState::Cancelled);
      Sample s;
      s.index = static_cast<int>(i);
      s.seed = deriveSeed(deriveSeed(seed, i), 0);  // problem i's first attempt
      Rng rng(s.seed);
      s.scene = g.sampler->sample(rng, s.scene_ok);
      s.solved.assign(queries.size(), false);
      prepareScene(g, s.scene);
      if (s.scene_ok) {
        CollisionContext ctx(CollisionWorld::create(g.model, s.scene));
        KinematicState state(g.model);
        for (std::size_t j = 0; j < queries.size(); ++j) {
          state.setPositions(g.default_state);
          Rng ik_rng(deriveSeed(s.seed, 1 + j));
          bool abandoned = false;
          const IkResult r =
              solveInBlocks(g, state, targetsFor(g, queries[j], s.scene), &ctx, ik_rng, g.ik, cancelled, abandoned);
          if (abandoned) return finish(JobState::Cancelled);
          s.solved[j] = r.usable();
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      for (std::size_t j = 0; j < queries.size(); ++j) results.queries[j].successes += s.solved[j] ? 1 : 0;
      results.samples.push_back(std::move(s));
      done = i;
    }
    finish(JobState::Finished);
  } catch (const std::exception& e) {
    finish(JobState::Failed, e.what());
  }
}

VariationPreview::VariationPreview() : impl_(std::make_unique<Impl>()) {}
VariationPreview::~VariationPreview() {
  std::lock_guard<std::mutex> lock(impl_->control);
  impl_->worker.stop();
}

void VariationPreview::start(EditorProblem problem, std::size_t n, std::uint64_t seed) {
  std::lock_guard<std::mutex> control(impl_->control);
  impl_->worker.stop();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->results = Results{};
    impl_->results.state = JobState::Running;
    impl_->results.requested = n;
  }
  impl_->done = 0;
  impl_->total = n;
  impl_->state = JobState::Running;
  impl_->worker.start([this, p = std::move(problem), n, seed] { impl_->run(p, n, seed); });
}

void VariationPreview::cancel() { impl_->worker.cancel(); }
JobState VariationPreview::state() const { return impl_->state; }
std::size_t VariationPreview::done() const { return impl_->done; }
std::size_t VariationPreview::total() const { return impl_->total; }
VariationPreview::Results VariationPreview::results() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->results;
}
void VariationPreview::wait() const { impl_->worker.wait(); }

// ---- GenerateJob ------------------------------------------------------------------------------

struct GenerateJob::Impl {
  std::mutex control;  // start() against start() and the destructor
  mutable std::mutex mutex;
  GenerateProgress progress;
  std::optional<GenerationSummary> summary;
  std::string error;
  std::atomic<JobState> state{JobState::Idle};
  Worker worker;

  void run(const Request& r);
};

void GenerateJob::Impl::run(const Request& req) {
  try {
    // As `mbm generate` (app/generate_command.cpp).
    const ProblemConfig config = loadProblemConfig(req.config, req.resolver, req.robot);
    const auto generator = ProblemGenerator::create(config, req.resolver, req.generator);
    if (req.samples < 0) throw InputError("--samples", "", "expected a positive number of problems");
    GenerateOptions opts;
    opts.samples = req.samples;
    opts.seed = req.seed;
    opts.threads = req.threads;
    opts.out_dir = req.out_dir;
    opts.robot = robotSpec(config);
    opts.version = versionString();
    opts.on_progress = [this](const GenerateProgress& p) {
      std::lock_guard<std::mutex> lock(mutex);
      progress = p;
    };
    opts.stop = worker.flag();
    GenerationSummary s = generateDataset(*generator, opts, req.resolver);
    const bool interrupted = s.interrupted;
    {
      std::lock_guard<std::mutex> lock(mutex);
      progress = s.progress;
      summary = std::move(s);
    }
    state = interrupted ? JobState::Cancelled : JobState::Finished;
  } catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      error = e.what();
    }
    state = JobState::Failed;
  }
}

GenerateJob::GenerateJob() : impl_(std::make_unique<Impl>()) {}
GenerateJob::~GenerateJob() {
  std::lock_guard<std::mutex> lock(impl_->control);
  impl_->worker.stop();
}

void GenerateJob::start(Request request) {
  std::lock_guard<std::mutex> control(impl_->control);
  impl_->worker.stop();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->progress = {};
    impl_->summary.reset();
    impl_->error.clear();
  }
  impl_->state = JobState::Running;
  impl_->worker.start([this, r = std::move(request)] { impl_->run(r); });
}

void GenerateJob::cancel() { impl_->worker.cancel(); }
JobState GenerateJob::state() const { return impl_->state; }
GenerateProgress GenerateJob::progress() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->progress;
}
std::optional<GenerationSummary> GenerateJob::summary() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->summary;
}
std::string GenerateJob::error() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->error;
}
void GenerateJob::wait() const { impl_->worker.wait(); }

// ---- BenchmarkJob -----------------------------------------------------------------------------

struct BenchmarkJob::Impl {
  std::mutex control;  // start() against start() and the destructor
  mutable std::mutex mutex;
  BenchmarkProgress progress;
  std::optional<Outcome> outcome;
  std::string error;
  std::atomic<JobState> state{JobState::Idle};
  Worker worker;

  void run(const Request& r);
};

void BenchmarkJob::Impl::run(const Request& req) {
  try {
    // As `mbm benchmark DATASET` (app/benchmark_command.cpp).
    const auto manifest = loadDatasetManifest(req.dataset, req.resolver);
    std::string robot = req.robot;
    if (robot.empty()) {
      if (!manifest)
        throw InputError("--robot", "", "required: " + req.dataset.string() + " has no config.yaml naming its robot");
      robot = manifest->robot;
    }
    const RobotModelPtr model = loadRobot(robot, req.resolver, false);
    fs::path config = req.ompl_config.empty() ? fs::path() : req.resolver.resolve(req.ompl_config.string());
    if (config.empty() && manifest) config = manifest->ompl_file;
    const PlannerRegistry registry = config.empty() ? PlannerRegistry() : PlannerRegistry::fromYaml(config);
    std::vector<std::string> planners = req.planners;
    if (planners.empty())
      planners = {manifest && !manifest->planner.empty() ? manifest->planner : std::string("RRTConnect")};
    fs::path out = req.out_dir;
    if (out.empty()) {
      int n = 1;
      while (fs::exists(req.dataset / ("benchmark-" + std::to_string(n)))) ++n;
      out = req.dataset / ("benchmark-" + std::to_string(n));
    }
    BenchmarkOptions opts;
    for (const std::string& spec : planners)
      for (PlannerConfig& pc : registry.resolveSweep(spec)) opts.planners.push_back(std::move(pc));
    opts.runs = req.runs;
    opts.timeout = req.timeout;
    opts.threads = req.threads;
    opts.seed = req.seed;
    opts.out_dir = out;
    opts.robot_name = model->name();
    const auto problems = loadBenchmarkProblems(model, req.dataset, req.resolver);
    opts.on_progress = [this](const BenchmarkProgress& p) {
      std::lock_guard<std::mutex> lock(mutex);
      progress = p;
    };
    opts.stop = worker.flag();
    Outcome o;
    o.summary = runBenchmark(problems, opts);
    o.out_dir = out;
    o.problems = problems.size();

    // The table from the database runBenchmark wrote: every run recorded, per planner.
    const auto tallies = ResultsDatabase(o.summary.database).plannerTallies();
    for (const PlannerConfig& pc : opts.planners) {
      PlannerRow row{pc.name, 0, 0, std::numeric_limits<double>::quiet_NaN()};
      for (const auto& t : tallies)
        if (t.planner == pc.name) row = {pc.name, t.runs, t.solved, t.median_solved_time};
      o.table.push_back(row);
    }
    const bool interrupted = o.summary.interrupted;
    // The report of every run recorded, its plots decoded here for the run panel to show.
    if (!interrupted) {
      try {
        ReportOptions ro;
        ro.out = out / "report";
        const ReportOutput r = writeReport({readResults(o.summary.database)}, ro);
        o.report = r.index;
        for (const ReportOutput::PlotFile& f : r.plot_files)
          o.plots.push_back({f.title, std::make_shared<const Image>(loadPng(f.png))});
      } catch (const std::exception& e) {
        o.report_error = e.what();
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      progress = o.summary.progress;
      outcome = std::move(o);
    }
    state = interrupted ? JobState::Cancelled : JobState::Finished;
  } catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      error = e.what();
    }
    state = JobState::Failed;
  }
}

BenchmarkJob::BenchmarkJob() : impl_(std::make_unique<Impl>()) {}
BenchmarkJob::~BenchmarkJob() {
  std::lock_guard<std::mutex> lock(impl_->control);
  impl_->worker.stop();
}

void BenchmarkJob::start(Request request) {
  std::lock_guard<std::mutex> control(impl_->control);
  impl_->worker.stop();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->progress = {};
    impl_->outcome.reset();
    impl_->error.clear();
  }
  impl_->state = JobState::Running;
  impl_->worker.start([this, r = std::move(request)] { impl_->run(r); });
}

void BenchmarkJob::cancel() { impl_->worker.cancel(); }
JobState BenchmarkJob::state() const { return impl_->state; }
BenchmarkProgress BenchmarkJob::progress() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->progress;
}
std::optional<BenchmarkJob::Outcome> BenchmarkJob::outcome() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->outcome;
}
std::string BenchmarkJob::error() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->error;
}
void BenchmarkJob::wait() const { impl_->worker.wait(); }

}  // namespace mbm
