#include <mbm/error.h>
#include <mbm/worker_thread.h>
#include <mbm/generator.h>
#include <mbm/limits.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/problem_check.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <thread>

namespace mbm {

void GenerationStats::add(const GenerationStats& o) {
  problems += o.problems;
  attempts += o.attempts;
  scene_failures += o.scene_failures;
  start_collisions += o.start_collisions;
  for (const auto& [k, v] : o.start_ik_failures) start_ik_failures[k] += v;
  for (const auto& [k, v] : o.goal_ik_failures) goal_ik_failures[k] += v;
  planner_failures += o.planner_failures;
  ik_solves += o.ik_solves;
  ik_successes += o.ik_successes;
  ik_only_colliding += o.ik_only_colliding;
  ik_approximate += o.ik_approximate;
  ik_seconds += o.ik_seconds;
  sample_seconds += o.sample_seconds;
  plan_seconds += o.plan_seconds;
  sense_seconds += o.sense_seconds;
}

namespace {

/// --compat original's IK, as robowflex's IKQuery with MoveIt's KDL plugin: each attempt aims
/// at a pose sampled in the query's region, steps as KDL does for up to its 500 iterations, and
/// is judged as robowflex validates it (no collision, distance from the region's centre at most
/// valid_distance 0.05); the first collision-free state that passes is taken.
void useOriginalIk(IkOptions& ik) {
  ik.first_acceptable = true;
  ik.sample_targets = true;
  ik.original_validation = true;
  ik.kdl_steps = true;
  ik.max_iterations = 500;  // KDL's in MoveIt's KDL plugin
  // Not continue_stalled, although KDL and robowflex do so: measured, it keeps cage's and
  // table_pick's goals nearer the original's but makes 84 of table_under_pick's 100 start-goal
  // pairs near ones (the original's: 49) and needs 10 times the attempts (docs/FIDELITY.md).
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Every ordered choice of k distinct queries (by name), in name order: the original's
// permutations of its (sorted) query map, first k of each.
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

// Queries for k end-effectors from object queries: with `dependent` the same object query for
// every end-effector, otherwise distinct ones. Duplicate names keep the last (as the original's map).
std::vector<Query> makeQueries(const std::vector<ObjectQuery>& object_queries, std::size_t k, bool dependent) {
  std::map<std::string, ObjectQuery> by_name;
  for (const ObjectQuery& q : object_queries) by_name[q.name()] = q;
  std::vector<ObjectQuery> unique;
  for (const auto& [n, q] : by_name) unique.push_back(q);
  std::vector<Query> out;
  if (dependent) {
    for (const ObjectQuery& q : unique) out.push_back(Query(k, q));
  } else {
    Query prefix;
    std::vector<bool> used(unique.size(), false);
    orderedChoices(unique, k, prefix, used, out);
  }
  return out;
}

}  // namespace

std::string numbered(const char* stem, int index, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%04d%s", stem, index, ext);
  return buf;
}

RobotStateMsg stateMessage(const RobotModel& model, const VecX& positions) {
  RobotStateMsg m;
  for (int v = 0; v < model.variableCount(); ++v) {
    m.joint_names.push_back(model.variableName(v));
    m.joint_positions.push_back(positions[v]);
  }
  if (model.virtualJoint().type != "fixed" && !model.virtualJoint().child_link.empty()) {
    m.multi_dof_names.push_back(model.virtualJoint().name);
    m.multi_dof_transforms.push_back(Pose::Identity());
  }
  return m;
}

// The SRDF's disabled pairs as an allowed collision matrix over the links with geometry (what
// MoveIt writes into a scene, so that the original's tools read the same pairs back).
AllowedCollisionMatrix srdfMatrix(const RobotModel& model) {
  std::vector<std::pair<std::string, int>> links;
  for (std::size_t i = 0; i < model.links().size(); ++i)
    if (!model.links()[i].collision.empty()) links.emplace_back(model.links()[i].name, static_cast<int>(i));
  std::sort(links.begin(), links.end());
  AllowedCollisionMatrix acm;
  for (const auto& l : links) acm.names.push_back(l.first);
  acm.entries.assign(links.size(), std::vector<bool>(links.size(), false));
  for (std::size_t i = 0; i < links.size(); ++i)
    for (std::size_t j = 0; j < links.size(); ++j)
      if (i != j) acm.entries[i][j] = model.collisionDisabled(links[i].second, links[j].second);
  return acm;
}

std::shared_ptr<const ProblemGenerator> ProblemGenerator::create(const ProblemConfig& config,
                                                                 const ResourceResolver& resolver,
                                                                 const GeneratorOptions& options) {
  auto g = std::make_shared<ProblemGenerator>();
  g->config_ = config;
  g->options_ = options;
  const std::string cfg = config.file.string();
  if (options.max_tries <= 0) throw InputError("--max-tries", "", "expected a positive number of attempts");
  if (options.multi_tip_approximate && !(*options.multi_tip_approximate >= 0))
    throw InputError("--ik-approximate", "", "expected a distance >= 0");
  // The command line's, else the config's, else the original's 0.05. The config (and so the
  // dataset's manifest) keeps a value other than the default: a resumed dataset must use it.
  constexpr double kDefaultApproximate = 0.05;
  const double approximate = options.multi_tip_approximate.value_or(config.ik_approximate.value_or(kDefaultApproximate));
  g->options_.multi_tip_approximate = approximate;
  if (approximate != kDefaultApproximate) g->config_.ik_approximate = approximate;
  if (options.planner_timeout <= 0) throw InputError("--timeout", "", "expected a positive number of seconds");
  if (options.compat) {
    if (*options.compat != "original" && *options.compat != "original-code" && *options.compat != "mbm")
      throw InputError("--compat", "", "expected original, original-code or mbm, got '" + *options.compat + "'");
    g->config_.compat = *options.compat == "mbm" ? "" : *options.compat;
  }
  g->options_.compat = g->config_.compat.empty() ? "mbm" : g->config_.compat;
  g->model_ = loadRobot(config.robot_file.empty() ? config.robot_description : config.robot_file.string(), resolver,
                        false);
  const RobotModel& model = *g->model_;
  g->group_ = model.findGroup(config.planning_group);
  if (!g->group_) {
    std::string known;
    for (const GroupModel& gm : model.groups()) known += (known.empty() ? "" : ", ") + gm.name;
    throw InputError(cfg, "planning_group",
                     "unknown group '" + config.planning_group + "' of robot " + model.name() + " (it has: " + known + ")");
  }
  if (config.ee_offset_list) {
    for (std::size_t i = 0; i < config.ee_offsets.size(); ++i) {
      const int l = model.linkIndex(config.ee_offsets[i].tip);
      if (l < 0)
        throw InputError(cfg, "ee_offset[" + std::to_string(i) + "].ee_tip",
                         "unknown link '" + config.ee_offsets[i].tip + "' of robot " + model.name());
      g->tips_.push_back(l);
    }
  } else {
    if (g->group_->tips.size() != 1) {
      std::string tips;
      for (int t : g->group_->tips) tips += (tips.empty() ? "" : ", ") + model.link(t).name;
      throw InputError(cfg, "ee_offset",
                       "group '" + g->group_->name + "' has " + std::to_string(g->group_->tips.size()) + " tips (" + tips +
                           "): give ee_offset as a list with an ee_tip for each");
    }
    g->tips_ = g->group_->tips;
  }
  for (int t : g->tips_) {
    if (std::find(g->group_->links.begin(), g->group_->links.end(), t) == g->group_->links.end()) {
      // A tip outside the group is fine if the group moves it (a fixed child of the chain tip).
      int l = t;
      bool moved = false;
      while (l >= 0 && !moved) {
        moved = std::find(g->group_->links.begin(), g->group_->links.end(), l) != g->group_->links.end();
        l = model.link(l).parent_link;
      }
      if (!moved)
        throw InputError(cfg, "ee_offset", "tip link '" + model.link(t).name + "' is not moved by group '" +
                                               g->group_->name + "'");
    }
    std::string touch = model.link(t).name;
    g->touch_links_.push_back(touch);
  }

  g->sampler_ = std::make_unique<SceneSampler>(SceneSampler::load(g->config_, resolver, g->model_));
  const QuerySet qs = loadQueries(config.queries_file);
  const PlanningScene nominal = g->sampler_->nominal();
  for (const auto* list : {&qs.start, &qs.goal})
    for (const ObjectQuery& q : *list)
      if (!nominal.findObject(q.object)) {
        std::string known;
        for (const CollisionObject& o : nominal.objects) known += (known.empty() ? "" : ", ") + o.id;
        throw InputError(config.queries_file.string(), q.field,
                         "unknown object '" + q.object + "' (the scene " + config.scene + " has: " + known + ")");
      }
  const std::size_t k = g->tips_.size();
  const bool dependent = config.ee_dependency || k == 1;
  g->goal_queries_ = makeQueries(qs.goal, k, dependent);
  if (g->goal_queries_.empty())
    throw InputError(config.queries_file.string(), "goal_queries",
                     "too few distinct goal queries for " + std::to_string(k) + " end-effectors");
  if (!qs.start.empty()) {
    g->start_queries_ = makeQueries(qs.start, k, dependent);
    if (g->start_queries_.empty())
      throw InputError(config.queries_file.string(), "start_queries",
                       "too few distinct start queries for " + std::to_string(k) + " end-effectors");
    for (std::size_t s = 0; s < g->start_queries_.size(); ++s)
      for (std::size_t q = 0; q < g->goal_queries_.size(); ++q)
        if (queryName(g->start_queries_[s]) != queryName(g->goal_queries_[q])) g->pairs_.emplace_back(s, q);
    if (g->pairs_.empty())
      throw InputError(config.queries_file.string(), "start_queries",
                       "no start query differs from a goal query: no problem can be made");
  }
  for (const Query& q : g->start_queries_)
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q[i].attached && config.scene_is_urdf)
        throw InputError(config.queries_file.string(), q[i].field, "objects of a URDF scene cannot be attached");

  const PlannerRegistry registry = PlannerRegistry::fromYaml(config.ompl_file);
  std::string spec = options.planner;
  if (spec.empty()) spec = registry.knows("RRTConnectkConfigDefault") ? "RRTConnectkConfigDefault" : "RRTConnect";
  g->planner_ = registry.resolve(spec);
  g->options_.planner = spec;
  KinematicState state(g->model_);
  state.setToDefault();
  g->default_state_ = state.positions();
  g->acm_ = srdfMatrix(model);
  return g;
}

std::vector<IkTarget> ProblemGenerator::targets(const Query& query, const PlanningScene& scene) const {
  std::vector<IkTarget> out;
  for (std::size_t i = 0; i < query.size(); ++i) {
    const ObjectQuery& q = query[i];
    const CollisionObject* o = scene.findObject(q.object);
    MBM_ASSERT(o != nullptr);
    IkTarget t;
    t.link = tips_[i];
    t.pose = objectPose(*o) * q.offset * config_.ee_offsets[std::min(i, config_.ee_offsets.size() - 1)].offset.inverse();
    t.position_tolerance = q.position_tolerance / 2;  // a box of these side lengths
    t.position_axes = Mat3::Identity();               // axis-aligned, as the original's region
    t.orientation_tolerance = q.orientation_tolerance;
    out.push_back(t);
  }
  return out;
}

GeneratedProblem ProblemGenerator::generate(int index, std::uint64_t seed, const std::atomic<bool>* stop,
                                            const SceneSensor* sensor) const {
  GeneratedProblem out;
  out.index = index;
  GenerationStats& st = out.stats;
  const RobotModel& model = *model_;
  const std::uint64_t problem_seed = deriveSeed(seed, static_cast<std::uint64_t>(index));
  const bool original = ProblemConfig::originalCompat(*options_.compat);
  const IkOptions ik = queryIk();
  // The original's scratch state: where the chain of earlier problems left it, then carried on
  // by this problem's own attempts (each query's IK starts where the last one ended).
  VecX scratch;
  if (original) {
    const auto t = Clock::now();
    scratch = originalScratch(index, seed);
    st.ik_seconds += since(t);
  }
  for (int attempt = 0; attempt < options_.max_tries; ++attempt) {
    if (stop && *stop) {
      out.interrupted = true;
      return out;
    }
    Rng rng(deriveSeed(problem_seed, static_cast<std::uint64_t>(attempt)));
    ++st.attempts;
    auto t0 = Clock::now();
    bool scene_ok = true;
    PlanningScene scene = sampler_->sample(rng, scene_ok);
    if (!scene_ok) {
      ++st.scene_failures;
      st.sample_seconds += since(t0);
      continue;
    }
    completeScene(scene);
    st.sample_seconds += since(t0);

    const Query* start_query = nullptr;
    const Query* goal_query = nullptr;
    pickQueries(rng, start_query, goal_query);

    MotionPlanRequest request;
    std::vector<VecX> path;
    double path_clearance = std::numeric_limits<double>::quiet_NaN();
    // The queries (and the verification) in one scene; false when IK or the planner fails.
    // `map_reach` > 0: a speculative run in the geometric scene for a scene whose OctoMap is not
    // made yet (--compat original, below): it stops and sets `needs_map` at the first answer the
    // map could change (a collision check the queries' IK makes, or a start state within
    // map_reach of an object), so that a run it finishes is the run in the scene with its map.
    bool needs_map = false;
    auto solveIn = [&](const PlanningScene& check_scene, bool verify, double map_reach = 0.0) -> bool {
      CollisionWorldPtr world = CollisionWorld::create(model_, check_scene);
      KinematicState state(model_);
      state.setPositions(default_state_);
      CollisionContext ctx(world);
      // The original's IK starts from the robot's scratch state, which holds the last IK
      // result: where a query's IK starts from anything but the start it plans from, start
      // there.
      auto originalSeed = [&]() { state.setGroupPositions(*group_, scratch.data()); };
      auto solve = [&](const Query& q, CollisionContext& c, std::map<std::string, std::size_t>& failures) {
        const std::size_t checks = c.checkCount();
        const IkResult r = solveIk(model, *group_, state, targets(q, scene), &c, rng, ik);
        if (map_reach > 0 && c.checkCount() != checks) {  // its answer could differ with the map
          needs_map = true;
          return false;
        }
        ++st.ik_solves;
        st.ik_seconds += r.seconds;
        if (original) {  // what the search leaves in the scratch state: its result, else a random state
          if (r.usable()) scratch = state.groupPositions(*group_);
          else randomGroupState(rng, scratch);
        }
        if (r.usable()) {
          ++st.ik_successes;
          if (r.status == IkStatus::Approximate) ++st.ik_approximate;
          return true;
        }
        if (r.status == IkStatus::OnlyColliding) ++st.ik_only_colliding;
        ++failures[queryName(q)];
        return false;
      };
      if (start_query) {
        if (original) originalSeed();  // the previous problem's goal, in the original
        if (!solve(*start_query, ctx, st.start_ik_failures)) {
          // The original tries the goal's IK whether or not the start's succeeded
          // (createRequest): its search moves the scratch state on all the same.
          if (original && !needs_map) {
            originalSeed();
            solve(*goal_query, ctx, st.goal_ik_failures);
          }
          return false;
        }
      } else if (!ctx.isValid(state)) {  // colliding with the objects: with their map too
        ++st.start_collisions;
        return false;
      } else if (map_reach > 0 && !(ctx.worldDistance(state) > map_reach + world->options().padding)) {
        needs_map = true;
        return false;
      }
      request = MotionPlanRequest();
      request.group_name = group_->name;
      request.planner_id = planner_.name;
      request.allowed_planning_time = 60;
      request.num_planning_attempts = 2;
      request.start_state = stateMessage(model, state.positions());

      // Objects grasped at the start ride on their end-effector from there on.
      CollisionWorldPtr goal_world = world;
      if (start_query) {
        forwardKinematics(model, state);
        for (std::size_t i = 0; i < start_query->size(); ++i) {
          const ObjectQuery& q = (*start_query)[i];
          if (!q.attached) continue;
          const CollisionObject* o = scene.findObject(q.object);
          MBM_ASSERT(o != nullptr);
          AttachedObject a;
          a.link_name = model.link(tips_[i]).name;
          a.touch_links = {touch_links_[i]};
          a.object.id = o->id;
          a.object.frame_id = a.link_name;
          a.object.shapes = o->shapes;
          const Pose to_link = state.linkPose(tips_[i]).inverse() * o->pose;
          for (const Pose& p : o->shape_poses) a.object.shape_poses.push_back(to_link * p);
          request.start_state.attached.push_back(std::move(a));
        }
        if (!request.start_state.attached.empty())
          goal_world = CollisionWorld::create(model_, withStartAttachments(check_scene, request));
      }
      CollisionContext goal_ctx(goal_world);
      if (original && !start_query) originalSeed();  // a goal after a query's start: seeded from it, as the original
      if (!solve(*goal_query, goal_ctx, st.goal_ik_failures)) return false;
      Constraints goal;
      const VecX q_goal = state.groupPositions(*group_);
      const auto names = groupJointNames(model, *group_);
      for (std::size_t j = 0; j < names.size(); ++j) {
        JointConstraint c;
        c.joint_name = names[j];
        c.position = q_goal[static_cast<Eigen::Index>(j)];
        goal.joint_constraints.push_back(c);
      }
      request.goal_constraints.push_back(goal);

      if (verify) {
        t0 = Clock::now();
        const PlanningProblemPtr problem = PlanningProblem::create(model_, check_scene, request);
        PlanningOptions po;
        po.timeout = options_.planner_timeout;
        po.seed = rng.next();
        po.seeded_simplify = true;
        po.certify = options_.certify;
        PlanResult r = plan(*problem, planner_, po);
        // The original asks for two planning attempts (num_planning_attempts: 2).
        if (original && !r.solved()) {
          po.seed = rng.next();
          r = plan(*problem, planner_, po);
        }
        st.plan_seconds += since(t0);
        if (!r.solved()) {
          ++st.planner_failures;
          return false;
        }
        path = r.path;
        path_clearance = r.min_clearance;
      }
      return true;
    };
    // Sensed (the original's generate with `sensed`): the queries and the verification in the
    // scene with its OctoMap, objects and map together, so that both versions are valid. mbm's
    // own mode solves the queries in the geometric scene first, so that only scenes whose
    // queries have solutions there are sensed; --compat original senses every scene and solves
    // once, in the scene with its map, as the original does (a first solve would move the
    // scratch state and draw from the attempt's stream).
    std::optional<SensedVersion> sensed;
    // Senses the scene, then solves (and verifies) in it with its map.
    auto senseAndSolve = [&]() {
      t0 = Clock::now();
      sensed = (*sensor)(scene);
      PlanningScene both = scene;
      both.octomap = sensed->scene.octomap;
      st.sense_seconds += since(t0);
      return solveIn(both, options_.verify);
    };
    if (sensor && original && sensor->resolution > 0) {
      // Sensing a scene costs ~0.4 s and most attempts fail at their IK without a single
      // collision check (KDL reaches no pose within the tolerances), an answer the map cannot
      // change. So the attempt runs first without the map; only when it reaches an answer the
      // map could change is the scene sensed and the attempt run again from the same state
      // (stream, scratch state, counts): the same bytes as sensing every scene. A start state
      // farther than this from every object cannot touch an occupied cell: a cell is occupied
      // only where a camera saw a surface point in it (depth error < 2 mm, Sensing tests), and
      // the padding.
      const double map_reach = std::sqrt(3.0) * sensor->resolution + 0.005;
      const Rng rng_before = rng;
      const VecX scratch_before = scratch;
      const GenerationStats st_before = st;
      needs_map = false;
      if (!solveIn(scene, false, map_reach) && !needs_map) continue;
      needs_map = false;
      rng = rng_before;
      scratch = scratch_before;
      const double ik_seconds = st.ik_seconds;
      st = st_before;
      st.ik_seconds = ik_seconds;  // the time was spent all the same
      if (!senseAndSolve()) continue;
    } else if (sensor) {
      // mbm's own mode solves in the geometric scene first (and --compat original with a
      // sensor of unknown resolution senses every scene).
      if (!original && !solveIn(scene, false)) continue;
      if (!senseAndSolve()) continue;
    } else if (!solveIn(scene, options_.verify)) {
      continue;
    }
    out.path = std::move(path);
    out.path_clearance = path_clearance;
    out.ok = true;
    out.sensed = std::move(sensed);
    out.scene = std::move(scene);
    out.request = std::move(request);
    st.problems = 1;
    return out;
  }
  return out;
}

IkOptions ProblemGenerator::queryIk() const {
  IkOptions ik;
  ik.timeout = 1e9;  // attempts only: a time budget would make results depend on the machine
  ik.max_attempts = options_.ik_attempts;
  // Several tips at once: the closest state within multi_tip_approximate of the tolerances
  // (the original's multi-target BioIK returns only approximate solutions).
  if (tips_.size() > 1) ik.approximate_distance = *options_.multi_tip_approximate;
  // --compat original: useOriginalIk. KDL's "approximate solutions" need no part here for one
  // tip: an attempt that has not converged in 500 iterations has stalled far from the pose,
  // and the original's published goals lie within their tolerances (docs/FIDELITY.md); mbm's
  // damped steps, by contrast, ended near the pose when they stalled at a joint limit, and
  // accepting those put hands against the objects they reach for.
  if (ProblemConfig::originalCompat(*options_.compat)) useOriginalIk(ik);
  return ik;
}

void ProblemGenerator::pickQueries(Rng& rng, const Query*& start, const Query*& goal) const {
  start = nullptr;
  if (!pairs_.empty()) {
    const auto& [s, g] = pairs_[static_cast<std::size_t>(rng.below(pairs_.size()))];
    start = &start_queries_[s];
    goal = &goal_queries_[g];
  } else {
    goal = &goal_queries_[static_cast<std::size_t>(rng.below(goal_queries_.size()))];
  }
}

void ProblemGenerator::completeScene(PlanningScene& scene) const {
  scene.robot_model_name = model_->name();
  scene.robot_state = stateMessage(*model_, default_state_);
  scene.acm = acm_;
}

void ProblemGenerator::randomGroupState(Rng& rng, VecX& q) const {
  q.resize(static_cast<Eigen::Index>(group_->active_joints.size()));
  for (std::size_t k = 0; k < group_->active_joints.size(); ++k) {
    const JointModel& j = model_->joints()[static_cast<std::size_t>(group_->active_joints[k])];
    q[static_cast<Eigen::Index>(k)] = rng.uniform(j.lower, j.upper);
  }
}

VecX ProblemGenerator::originalScratch(int index, std::uint64_t seed) const {
  const RobotModel& model = *model_;
  KinematicState state(model_);
  state.setPositions(default_state_);
  const IkOptions ik = queryIk();  // --compat original's: this is called only then
  // A stream of its own, apart from the attempt's: the attempt draws what it drew before.
  Rng rng(deriveSeed(deriveSeed(seed, static_cast<std::uint64_t>(index)), 0x6f72696731ull));
  // The state a query's IK leaves: its solution, else (a search that failed) a random one.
  auto solve = [&](const Query& q, const PlanningScene& scene, CollisionContext& ctx) {
    if (solveIk(model, *group_, state, targets(q, scene), &ctx, rng, ik).usable()) return;
    VecX random;
    randomGroupState(rng, random);
    state.setGroupPositions(*group_, random.data());
  };
  for (int m = 0; m < options_.original_chain; ++m) {
    bool ok = true;
    PlanningScene scene = sampler_->sample(rng, ok);
    if (!ok) continue;
    completeScene(scene);
    CollisionContext ctx(CollisionWorld::create(model_, scene));
    const Query* start_query = nullptr;
    const Query* goal_query = nullptr;
    pickQueries(rng, start_query, goal_query);
    // The original tries the goal's IK whether or not the start's succeeded (createRequest).
    // Objects a start grasps are left out here: the chain carries only the arm's state on.
    if (start_query) solve(*start_query, scene, ctx);
    solve(*goal_query, scene, ctx);
  }
  return state.groupPositions(*group_);
}

void saveGeneratedProblem(const GeneratedProblem& p, const ProblemGenerator& generator, const std::filesystem::path& dir) {
  MBM_ASSERT(p.ok);
  const auto scene = dir / numbered("scene", p.index, ".yaml");
  const auto sensed = dir / numbered("scene_sensed", p.index, ".yaml");
  const auto path = dir / numbered("path", p.index, ".yaml");
  try {
    savePlanningScene(p.scene, scene);
    if (p.sensed) {
      savePlanningScene(p.sensed->scene, sensed);
      if (p.sensed->write_extra) p.sensed->write_extra(dir, p.index);
    }
    if (!p.path.empty())
      saveTrajectory(groupJointNames(*generator.model(), generator.group()), p.path, path, p.path_clearance);
    saveMotionPlanRequest(p.request, dir / numbered("request", p.index, ".yaml"));  // last: marks it done
  } catch (...) {
    // A problem is all its files or none (a full disk, a folder gone read-only): a scene left
    // without its request would stop `mbm benchmark DIR`. Its sensed extras are rewritten on
    // resume.
    std::error_code ec;
    for (const auto& f : {scene, sensed, path}) std::filesystem::remove(f, ec);
    throw;
  }
}

namespace {

GenerationRecord makeRecord(const ProblemGenerator& g, const GenerateOptions& o, int samples) {
  GenerationRecord r;
  r.present = true;
  r.version = o.version;
  r.source_config = portablePath(g.config().file);
  r.robot = o.robot.find("://") == std::string::npos && std::filesystem::exists(o.robot) ? portablePath(o.robot) : o.robot;
  r.robot_name = g.model()->name();
  r.seed = o.seed;
  r.samples = samples;
  r.verify = g.options().verify;
  r.planner = g.options().verify ? g.options().planner : "";
  r.planner_timeout = g.options().verify ? g.options().planner_timeout : 0.0;
  r.max_tries = g.options().max_tries;
  r.sensed = static_cast<bool>(o.sensor);
  r.split = o.split;
  return r;
}

// The manifest's text without what may change between sessions of one dataset (the number of
// problems asked for, mbm's version): equal keys mean the folder's problems can be kept.
std::string settingsKey(ProblemConfig c, GenerationRecord r) {
  c.samples = 0;
  r.samples = 0;
  r.version.clear();
  return problemConfigToYaml(c, r);
}

}  // namespace

Shard datasetShard(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "shard.yaml";
  if (!std::filesystem::exists(file)) return {};
  YAML::Node node;
  try {
    node = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw InputError(file.string(), "", std::string("expected YAML with shard: i/N (") + e.what() + ")");
  }
  if (!node.IsMap() || !node["shard"] || !node["shard"].IsScalar())
    throw InputError(file.string(), "shard", "expected shard: i/N");
  return parseShard(node["shard"].as<std::string>(), file.string() + ": shard");
}

GenerationSummary generateDataset(const ProblemGenerator& generator, const GenerateOptions& options,
                                  const ResourceResolver& resolver) {
  const auto t_start = Clock::now();
  GenerationSummary summary;
  const int samples = options.samples > 0 ? options.samples : generator.config().samples;
  if (samples <= 0) throw InputError("--samples", "", "expected a positive number of problems");
  limits::checkGenerateFlags(options.samples > 0 ? "--samples" : generator.config().file.string() + ": samples", samples, options.threads);
  const std::filesystem::path& dir = options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "", "cannot create the output folder: " + ec.message());
  removeStaleTemporaries(dir);  // a run killed while writing a file left it half-made beside it

  ProblemConfig manifest_config = generator.config();
  manifest_config.samples = samples;
  const GenerationRecord record = makeRecord(generator, options, samples);
  const std::filesystem::path manifest = dir / "config.yaml";
  if (std::filesystem::exists(manifest)) {
    const ProblemConfig old = loadProblemConfig(manifest, resolver);
    if (!old.generation.present || settingsKey(old, old.generation) != settingsKey(manifest_config, record))
      throw InputError(manifest.string(), "",
                       "the folder holds a dataset generated with other settings (config, robot, seed, "
                       "verification or split); choose another --out or remove the folder");
  }
  // A shard's folder says which shard it holds; problems of one shard are never mixed with
  // another's, nor with a whole dataset's.
  const std::filesystem::path shard_file = dir / "shard.yaml";
  const bool had_manifest = std::filesystem::exists(manifest);
  if (std::filesystem::exists(shard_file)) {
    const Shard held = datasetShard(dir);
    if (!(held == options.shard))
      throw InputError(shard_file.string(), "shard",
                       "the folder holds shard " + held.text() + " of a dataset, not " +
                           (options.shard.whole() ? std::string("the whole dataset") : "shard " + options.shard.text()) +
                           ": give --shard " + held.text() + ", or join the shards with mbm merge");
  } else if (!options.shard.whole() && had_manifest) {
    throw InputError(dir.string(), "",
                     "the folder holds a whole dataset, not shard " + options.shard.text() + ": choose another --out");
  }
  writeFileAtomic(manifest, problemConfigToYaml(manifest_config, record));
  if (!options.shard.whole()) writeFileAtomic(shard_file, "shard: " + options.shard.text() + "\n");
  summary.manifest = manifest;

  std::vector<int> todo;
  for (int i = 1; i <= samples; ++i) {
    if (!options.shard.owns(static_cast<std::uint64_t>(i - 1))) continue;
    const bool done = std::filesystem::exists(dir / numbered("request", i, ".yaml")) &&
                      std::filesystem::exists(dir / numbered("scene", i, ".yaml")) &&
                      (!generator.options().verify || std::filesystem::exists(dir / numbered("path", i, ".yaml"))) &&
                      (!options.sensor || std::filesystem::exists(dir / numbered("scene_sensed", i, ".yaml")));
    if (done) ++summary.progress.skipped;
    else todo.push_back(i);
  }
  summary.progress.total = todo.size();
  std::mutex mutex;
  std::size_t next = 0;
  auto report = [&] {
    summary.progress.elapsed = since(t_start);
    if (options.on_progress) options.on_progress(summary.progress);
  };
  report();
  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, todo.size())));
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      int index;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (next >= todo.size() || error || (options.stop && *options.stop)) return;
        index = todo[next++];
      }
      try {
        GeneratedProblem p =
            generator.generate(index, options.seed, options.stop, options.sensor ? &options.sensor : nullptr);
        if (p.interrupted) return;  // neither made nor failed: the next run makes it
        if (p.ok) saveGeneratedProblem(p, generator, dir);
        std::lock_guard<std::mutex> lock(mutex);
        summary.stats.add(p.stats);
        ++summary.progress.done;
        if (!p.ok) {
          ++summary.progress.failed;
          summary.failed.push_back(index);
        }
        report();
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  std::vector<WorkerThread> pool;  // deep stacks: verification runs OMPL's planners, which recurse
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  std::sort(summary.failed.begin(), summary.failed.end());
  summary.interrupted = options.stop && *options.stop && summary.progress.done < summary.progress.total;
  summary.seconds = since(t_start);
  return summary;
}

}  // namespace mbm
