// Scene variation: SE(3) noise on a nominal scene, as the original's variation YAML describes
// it, and articulated scenes from a URDF (a kitchen with doors and drawers) whose joints are
// sampled to collision-free configurations.
//
//   SceneSampler sampler = SceneSampler::load(config, resolver);
//   Rng rng(seed);
//   PlanningScene s = sampler.sample(rng);
#pragma once

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace mbm {

class ResourceResolver;
struct ProblemConfig;

/// One entry of a variation YAML.
struct Variation {
  enum class Type { Uniform, Gaussian };
  /// Object ids, or "World" for the whole scene.
  std::vector<std::string> names;
  /// Uniform: bounds b, position in [-b, b] per axis. Gaussian: standard deviations.
  Vec3 position = Vec3::Zero();
  /// Roll, pitch, yaw (rad). Uniform: bounds as position (pitch drawn so that rotations
  /// spread evenly, as the original does; |pitch| <= pi/2); Gaussian: standard deviations.
  Vec3 orientation = Vec3::Zero();
  Type type = Type::Uniform;
  bool isWorld() const;
};

/// Reads a variation YAML (a list of {names, position, orientation, type}). Throws InputError.
std::vector<Variation> loadVariations(const std::filesystem::path& file);

/// A transform drawn from a variation: translation, then rotation Rx(roll) Ry(pitch) Rz(yaw).
/// `original`: as the original samples them (its scene sampler swaps the two types: a
/// `uniform` variation draws its position from a gaussian with those deviations, a `gaussian`
/// one uniformly within those bounds; the orientation is uniform within the bounds for both).
Pose sampleVariation(const Variation& v, Rng& rng, bool original = false);

/// The pose of an object as the original reads it: the object pose times its first shape's.
Pose objectPose(const CollisionObject& object);
/// Moves an object by `t` in the world frame (pose <- t * pose).
void moveObjectGlobal(CollisionObject& object, const Pose& t);
/// Moves an object by `t` in its own frame (objectPose() <- objectPose() * t).
void moveObjectLocal(CollisionObject& object, const Pose& t);

/// Expresses objects whose frame_id names a robot link (the original's configs say
/// `base_link`) or a fixed frame of the scene in the world frame, with the robot at `state`
/// (forward kinematics done), as MoveIt does when it loads a scene. Unknown frames are the
/// world (as the collision world reads them).
void resolveObjectFrames(PlanningScene& scene, const RobotModel& model, const KinematicState& state);

/// A scene given as a URDF: each link with collision geometry is an object named after the
/// link; the joints (doors, drawers) move. Immutable; sample() is thread-safe.
class ArticulatedScene {
 public:
  static std::shared_ptr<const ArticulatedScene> load(const std::filesystem::path& urdf,
                                                     const ResourceResolver& resolver);
  const RobotModel& model() const { return *model_; }
  const RobotModelPtr& modelPtr() const { return model_; }
  /// Objects at joint values q (model variable order).
  PlanningScene at(const VecX& q) const;
  /// Joint values drawn uniformly within their limits until the scene's links do not
  /// collide with each other (pairs that touch at the default configuration, and parents
  /// with their children, may touch). Returns false in `ok` after `max_tries` draws.
  PlanningScene sample(Rng& rng, bool& ok, int max_tries = 100) const;

 private:
  RobotModelPtr model_;
  CollisionWorldPtr world_;  // the scene's links against each other
};

/// Nominal scene + base offset + variations. Immutable; sample() is thread-safe.
class SceneSampler {
 public:
  /// `source` names the variation file in messages. Throws InputError for object names the
  /// scene lacks (the original only warns) or World mixed with object names.
  SceneSampler(PlanningScene nominal, const Pose& base_offset, std::vector<Variation> variations,
               const std::string& source);
  SceneSampler(std::shared_ptr<const ArticulatedScene> articulated, const Pose& base_offset,
               std::vector<Variation> variations, const std::string& source);
  /// The sampler a problem config describes (scene YAML or URDF, base_offset, variation);
  /// object frames resolve with `robot` at its default state.
  static SceneSampler load(const ProblemConfig& config, const ResourceResolver& resolver, const RobotModelPtr& robot);

  /// A sampled scene: (articulated joints,) base offset, world variations, then each object
  /// variation in its object's frame (an independent draw per object). `ok` is false when an
  /// articulated scene found no collision-free configuration.
  PlanningScene sample(Rng& rng, bool& ok) const;
  /// The nominal scene with the base offset only.
  PlanningScene nominal() const;
  const std::vector<Variation>& variations() const { return variations_; }
  bool articulated() const { return articulated_ != nullptr; }
  /// Variations drawn as the original draws them (sampleVariation's `original`).
  void setOriginalSampling(bool on) { original_sampling_ = on; }
  bool originalSampling() const { return original_sampling_; }

 private:
  void validate(const PlanningScene& scene, const std::string& source) const;
  PlanningScene nominal_;
  std::shared_ptr<const ArticulatedScene> articulated_;
  Pose base_offset_ = Pose::Identity();
  std::vector<Variation> variations_;
  bool original_sampling_ = false;
};

}  // namespace mbm
