#include <mbm/error.h>
#include <mbm/kinematics.h>
#include <mbm/paths.h>
#include <mbm/problem_config.h>
#include <mbm/scene_sampler.h>
#include <mbm/yaml.h>

#include <algorithm>
#include <cmath>

namespace mbm {

bool Variation::isWorld() const { return std::find(names.begin(), names.end(), "World") != names.end(); }

std::vector<Variation> loadVariations(const std::filesystem::path& file) {
  const Yaml doc = Yaml::loadFile(file);
  std::vector<Variation> out;
  if (!doc.defined()) return out;  // an empty file: no variation
  if (!doc.isSequence()) doc.failExpected("a list of variations {names, position, orientation, type}");
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const Yaml v = doc[i];
    if (!v.isMap()) v.failExpected("a variation {names, position, orientation, type}");
    v.warnUnknownKeys({"names", "position", "orientation", "type"});
    Variation var;
    var.names = v.required("names", "a list of object ids or [\"World\"]").asStrings();
    if (var.names.empty()) v["names"].fail("expected at least one object id or \"World\"");
    const auto p = v["position"].defined() ? v["position"].asDoubles(3) : std::vector<double>{0, 0, 0};
    const auto o = v["orientation"].defined() ? v["orientation"].asDoubles(3) : std::vector<double>{0, 0, 0};
    var.position = Vec3(p[0], p[1], p[2]);
    var.orientation = Vec3(o[0], o[1], o[2]);
    for (int k = 0; k < 3; ++k) {
      if (var.position[k] < 0) v["position"].fail("expected bounds or deviations >= 0, got " + std::to_string(var.position[k]));
      if (var.orientation[k] < 0)
        v["orientation"].fail("expected bounds or deviations >= 0, got " + std::to_string(var.orientation[k]));
    }
    const std::string type = v["type"].asString("uniform");
    if (type == "uniform") var.type = Variation::Type::Uniform;
    else if (type == "gaussian") var.type = Variation::Type::Gaussian;
    else v["type"].fail("expected \"uniform\" or \"gaussian\", got '" + type + "'");
    if (var.isWorld() && var.names.size() > 1)
      v["names"].fail("\"World\" moves the whole scene and cannot be listed with object ids");
    out.push_back(std::move(var));
  }
  return out;
}

Pose sampleVariation(const Variation& v, Rng& rng, bool original) {
  Vec3 p, rpy;
  if (original) {
    // robowflex's TF::samplePoseGaussian / samplePoseUniform, called the other way round by the
    // original's sampler (`type.compare("uniform")` is 0, false, for "uniform").
    const bool gaussian_position = v.type == Variation::Type::Uniform;
    for (int k = 0; k < 3; ++k)
      p[k] = !(v.position[k] > 0) ? 0.0
             : gaussian_position  ? rng.gaussian(0.0, v.position[k])
                                  : rng.uniform(-v.position[k], v.position[k]);
    Variation uniform = v;
    uniform.type = Variation::Type::Uniform;
    uniform.position = Vec3::Zero();
    Pose t = sampleVariation(uniform, rng, false);  // orientation: uniform within the bounds (RNG::uniformRPY)
    t.translation() = p;
    return t;
  }
  if (v.type == Variation::Type::Gaussian) {
    for (int k = 0; k < 3; ++k) p[k] = v.position[k] > 0 ? rng.gaussian(0.0, v.position[k]) : 0.0;
    for (int k = 0; k < 3; ++k) rpy[k] = v.orientation[k] > 0 ? rng.gaussian(0.0, v.orientation[k]) : 0.0;
  } else {
    for (int k = 0; k < 3; ++k) p[k] = v.position[k] > 0 ? rng.uniform(-v.position[k], v.position[k]) : 0.0;
    const double roll = std::min(v.orientation[0], M_PI), yaw = std::min(v.orientation[2], M_PI);
    const double pitch = std::min(v.orientation[1], M_PI / 2);
    rpy[0] = roll > 0 ? rng.uniform(-roll, roll) : 0.0;
    // Pitch with density proportional to cos(pitch) (Kuffner 2004), within the bounds.
    rpy[1] = pitch > 0 ? std::acos(rng.uniform(std::cos(M_PI / 2 - pitch), std::cos(M_PI / 2 + pitch))) - M_PI / 2
                       : 0.0;
    rpy[2] = yaw > 0 ? rng.uniform(-yaw, yaw) : 0.0;
  }
  Pose t = Pose::Identity();
  t.translation() = p;
  t.linear() = (Eigen::AngleAxisd(rpy[0], Vec3::UnitX()) * Eigen::AngleAxisd(rpy[1], Vec3::UnitY()) *
                Eigen::AngleAxisd(rpy[2], Vec3::UnitZ()))
                   .toRotationMatrix();
  return t;
}

Pose objectPose(const CollisionObject& object) {
  return object.shape_poses.empty() ? object.pose : object.pose * object.shape_poses.front();
}

void moveObjectGlobal(CollisionObject& object, const Pose& t) {
  if (object.pose.isApprox(Pose::Identity(), 0.0)) {
    // Shape poses are the world poses (the original's files): keep the object pose identity.
    for (Pose& p : object.shape_poses) p = t * p;
  } else {
    object.pose = t * object.pose;
  }
}

void moveObjectLocal(CollisionObject& object, const Pose& t) {
  const Pose p = objectPose(object);
  moveObjectGlobal(object, p * t * p.inverse());
}

void resolveObjectFrames(PlanningScene& scene, const RobotModel& model, const KinematicState& state) {
  for (CollisionObject& o : scene.objects) {
    const std::string& f = o.frame_id;
    if (f.empty() || f == "world" || f == model.virtualJoint().parent_frame) {
      o.frame_id.clear();
      continue;
    }
    Pose t = Pose::Identity();
    const int link = model.linkIndex(f);
    if (link >= 0) {
      t = state.linkPose(link);
    } else {
      for (const auto& ft : scene.fixed_frame_transforms)
        if (ft.child_frame == f && ft.child_frame != "world") t = ft.transform;
    }
    o.frame_id.clear();
    moveObjectGlobal(o, t);
  }
}

// ---- Articulated scenes ------------------------------------------------------------------

std::shared_ptr<const ArticulatedScene> ArticulatedScene::load(const std::filesystem::path& urdf,
                                                              const ResourceResolver& resolver) {
  auto s = std::make_shared<ArticulatedScene>();
  s->model_ = loadRobot(urdf.string(), resolver, false);
  // Pairs that may touch: parents and children, and whatever touches at the default
  // configuration (a door in its frame).
  const RobotModel& m = *s->model_;
  PlanningScene empty;
  std::vector<std::string> names;
  for (const LinkModel& l : m.links())
    if (!l.collision.empty()) names.push_back(l.name);
  AllowedCollisionMatrix acm;
  acm.names = names;
  acm.entries.assign(names.size(), std::vector<bool>(names.size(), false));
  auto index = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  auto allow = [&](const std::string& a, const std::string& b) {
    const std::size_t i = index(a), j = index(b);
    if (i < names.size() && j < names.size()) acm.entries[i][j] = acm.entries[j][i] = true;
  };
  for (const LinkModel& l : m.links())
    if (l.parent_link >= 0) allow(l.name, m.link(l.parent_link).name);
  empty.acm = acm;
  CollisionOptions options;
  options.check_world = false;
  auto first = CollisionWorld::create(s->model_, empty, options);
  CollisionContext ctx(first);
  KinematicState state(s->model_);
  state.setToDefault();
  forwardKinematics(m, state);
  std::vector<Contact> contacts;
  ctx.contacts(state, contacts);
  for (const Contact& c : contacts) allow(c.body_a, c.body_b);
  empty.acm = acm;
  s->world_ = CollisionWorld::create(s->model_, empty, options);
  return s;
}

PlanningScene ArticulatedScene::at(const VecX& q) const {
  KinematicState state(model_);
  state.setPositions(q);
  forwardKinematics(*model_, state);
  PlanningScene scene;
  for (std::size_t i = 0; i < model_->links().size(); ++i) {
    const LinkModel& l = model_->links()[i];
    if (l.collision.empty()) continue;
    CollisionObject o;
    o.id = l.name;
    for (const LinkGeometry& g : l.collision) {
      o.shapes.push_back(g.shape);
      o.shape_poses.push_back(state.linkPose(static_cast<int>(i)) * g.origin);
    }
    scene.objects.push_back(std::move(o));
  }
  return scene;
}

PlanningScene ArticulatedScene::sample(Rng& rng, bool& ok, int max_tries) const {
  KinematicState state(model_);
  state.setToDefault();
  CollisionContext ctx(world_);
  for (int t = 0; t < max_tries; ++t) {
    for (int v = 0; v < model_->variableCount(); ++v) {
      const JointModel& j = model_->joint(model_->variableJoint(v));
      if (j.mimic_source >= 0) continue;
      state.setPosition(v, rng.uniform(j.lower, j.upper));
    }
    if (ctx.isValid(state)) {
      ok = true;
      return at(state.positions());
    }
  }
  ok = false;
  return at(state.positions());
}

// ---- Sampler ------------------------------------------------------------------------------

SceneSampler::SceneSampler(PlanningScene nominal, const Pose& base_offset, std::vector<Variation> variations,
                           const std::string& source)
    : nominal_(std::move(nominal)), base_offset_(base_offset), variations_(std::move(variations)) {
  validate(nominal_, source);
}

SceneSampler::SceneSampler(std::shared_ptr<const ArticulatedScene> articulated, const Pose& base_offset,
                           std::vector<Variation> variations, const std::string& source)
    : articulated_(std::move(articulated)), base_offset_(base_offset), variations_(std::move(variations)) {
  KinematicState state(articulated_->modelPtr());
  state.setToDefault();
  nominal_ = articulated_->at(state.positions());
  validate(nominal_, source);
}

void SceneSampler::validate(const PlanningScene& scene, const std::string& source) const {
  for (std::size_t i = 0; i < variations_.size(); ++i) {
    if (variations_[i].isWorld()) continue;
    for (const std::string& n : variations_[i].names) {
      if (scene.findObject(n)) continue;
      std::string known;
      for (const CollisionObject& o : scene.objects) known += (known.empty() ? "" : ", ") + o.id;
      throw InputError(source, "[" + std::to_string(i) + "].names",
                       "unknown object '" + n + "' (the scene has: " + known + "; \"World\" moves everything)");
    }
  }
}

SceneSampler SceneSampler::load(const ProblemConfig& config, const ResourceResolver& resolver,
                                const RobotModelPtr& robot) {
  std::vector<Variation> vars = loadVariations(config.variation_file);
  if (config.scene_is_urdf) {
    SceneSampler sampler(ArticulatedScene::load(config.scene_file, resolver), config.base_offset, std::move(vars),
                         config.variation_file.string());
    sampler.setOriginalSampling(config.compat == "original-code");
    return sampler;
  }
  PlanningScene nominal = loadPlanningScene(config.scene_file, resolver);
  KinematicState state(robot);
  state.setToDefault();
  if (!nominal.robot_state.empty()) state.apply(nominal.robot_state, config.scene_file.string() + ": robot_state");
  forwardKinematics(*robot, state);
  resolveObjectFrames(nominal, *robot, state);
  SceneSampler sampler(std::move(nominal), config.base_offset, std::move(vars), config.variation_file.string());
  sampler.setOriginalSampling(config.compat == "original-code");
  return sampler;
}

PlanningScene SceneSampler::nominal() const {
  PlanningScene s = nominal_;
  for (CollisionObject& o : s.objects) moveObjectGlobal(o, base_offset_);
  return s;
}

PlanningScene SceneSampler::sample(Rng& rng, bool& ok) const {
  ok = true;
  PlanningScene s = articulated_ ? articulated_->sample(rng, ok) : nominal_;
  for (CollisionObject& o : s.objects) moveObjectGlobal(o, base_offset_);
  for (const Variation& v : variations_) {
    if (v.isWorld()) {
      const Pose t = sampleVariation(v, rng, original_sampling_);
      for (CollisionObject& o : s.objects) moveObjectGlobal(o, t);
    } else {
      for (const std::string& n : v.names) {
        auto it = std::find_if(s.objects.begin(), s.objects.end(), [&](const CollisionObject& o) { return o.id == n; });
        const Pose t = sampleVariation(v, rng, original_sampling_);  // drawn even if absent, so draws stay aligned
        if (it != s.objects.end()) moveObjectLocal(*it, t);
      }
    }
  }
  return s;
}

}  // namespace mbm
