// Internal: the sphere layer of yes/no collision checks.
//
// Every robot body (link or attached object) is held by a few spheres (a SphereModel for the
// links, a sphere per geometry for attached objects); every world geometry is seen as a
// sphere, capsule, box, cylinder or half-space that holds it (meshes and cones: their
// oriented bounding box), the octomap through its distance field. When no sphere reaches an
// obstacle, nor a sphere of a body it is checked against, within the padding, the state is
// certainly free. Otherwise the exact check (primitive fast path or general path) decides, so
// every verdict is the exact checker's. States are taken B at a time (sphere_kernel.h).
#pragma once

#include "sphere_kernel.h"

#include <mbm/sphere_model.h>

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

namespace mbm {
class CollisionWorldImpl;
class KinematicState;
}  // namespace mbm

namespace mbm::detail {

struct SelfTable;
struct CoreSphere;
struct Geom;

/// A state the exact check found free, per checking context: bodies that stand where they stood
/// then (the same root pose and the same values of every variable between them and the root)
/// need no sphere test against the world, nor against each other. The robot's base standing
/// on a table, its spheres touching the table top, would otherwise keep every state from being
/// certified.
struct SphereReference {
  bool set = false;
  Pose root = Pose::Identity();
  std::vector<double> q;
  std::vector<std::uint32_t> settled;  // per robot body: scratch of certify()
};

/// Which pairs the spheres reach, per lane (certify's output): the exact check then tests only
/// those (a pair no sphere reaches is free).
struct SphereHits {
  std::vector<std::uint32_t> kernel;   // per self pair of the layer, then per robot body (world)
  std::vector<std::uint32_t> octomap;  // per robot body
};

/// What the exact check of lane `bit` tests (PairWalker): the pairs some sphere reached.
struct PairFilter {
  const std::uint32_t* kernel = nullptr;
  const std::uint32_t* octomap = nullptr;
  const int* self_slot = nullptr;  // per self pair of the world: its index in the layer's order
  int npairs = 0;
  std::uint32_t bit = 1;
  bool self(std::size_t i) const { return kernel[self_slot[i]] & bit; }
  bool world(std::size_t body) const { return kernel[static_cast<std::size_t>(npairs) + body] & bit; }
  bool octomapPair(std::size_t body) const { return octomap[body] & bit; }
};

class SphereLayer {
 public:
  /// The layer of world `w` with the links' spheres of `spheres` (made for w's model). Null when
  /// some robot body with geometry has no sphere.
  static std::unique_ptr<const SphereLayer> build(const CollisionWorldImpl& w, const SphereModel& spheres,
                                                  SphereKernelInfo kernel);

  /// Lanes of the kernel for batches (the most states one certify() takes).
  int lanes() const { return kernel_.lanes; }
  SphereKernelInfo kernel() const { return kernel_; }
  /// The kernel certify() runs on `count` states: the batch kernel, or for a few states (no
  /// more than its lanes) the widest double kernel, whose poses are forwardKinematics' bits.
  SphereKernelInfo kernelFor(int count) const { return count <= pose_kernel_.lanes ? pose_kernel_ : kernel_; }
  const char* kernelName() const { return kernel_.name; }
  std::size_t scratchDoubles() const {
    return std::max(program_.scratchDoubles(kernel_.lanes), program_.scratchDoubles(pose_kernel_.lanes));
  }
  /// The float kernel's rounding margin (m) for these states at this root pose (sphere_kernel.h).
  double roundingMargin(const Pose& root, const double* const* q, int count) const;
  std::size_t sphereCount() const { return static_cast<std::size_t>(program_.nspheres); }

  /// Bit j set when state j of `count` (<= lanes(); positions rows q[j], root pose `root`) is
  /// certainly collision-free. `scratch`: scratchDoubles(), holds the link poses afterwards
  /// (forwardKinematics' when kernelFor(count).exact_poses, in that kernel's lanes).
  /// `ref` (may be null) lets settled bodies skip their tests. `proved` (may be null): where
  /// spheres reach a pair, the kernel also tests the spheres inside the geometry
  /// (core_spheres.h: one within the padding of an obstacle of exact shape, or of a core sphere
  /// of a body it is checked against, proves a collision) and *proved receives the lanes proved
  /// colliding; a proof of a lane in `proof_stop` ends it at once (`hits` and *proved
  /// incomplete), else every proof was tried.
  std::uint32_t certify(const double* const* q, int count, const Pose& root, double* scratch,
                        SphereReference* ref, SphereHits* hits = nullptr, std::uint32_t* proved = nullptr,
                        std::uint32_t proof_stop = 0) const;
  /// The same with a kernel of `kernel` (tests compare the kernels; lanes <= kMaxSphereLanes
  /// and scratch for that kernel's lanes).
  std::uint32_t certifyWith(SphereKernelInfo kernel, const double* const* q, int count, const Pose& root,
                            double* scratch, bool stop_early, SphereReference* ref = nullptr,
                            SphereHits* hits = nullptr, std::uint32_t* proved = nullptr,
                            std::uint32_t proof_stop = 0) const;
  /// Sizes `hits` for this layer.
  void initHits(SphereHits& hits) const;
  /// Before the exact check of lane j of the last certify() with `hits` (`state`: that lane's
  /// positions and forwardKinematics' poses): clears the self pairs whose table gives a
  /// direction along which the two geometries are farther apart than the padding (one
  /// projection of each: exact, as a GJK would find, at a fraction of its cost near contact).
  /// True when no pair of lane j is left, so that the state is free.
  bool clearAlongAxes(SphereHits& hits, int j, const KinematicState& state) const;
  /// The same before any forwardKinematics, at the poses lane j of the last certify() left in
  /// `scratch` (kernel `kernel`; the float kernel's, near forwardKinematics' within `margin`,
  /// roundingMargin()), the pairs cleared only when apart by twice the margin more. `q`: lane
  /// j's positions.
  bool clearAlongAxesNear(SphereHits& hits, int j, const double* q, const double* scratch, SphereKernelInfo kernel,
                          double margin) const;
  /// In the exact check of a state the spheres left open (`state`: forwardKinematics' poses):
  /// whether geometries a (of body `body_a`, a robot body) and b (of body `body_b`: a robot
  /// body, a world object or the octomap) are farther apart than the padding along the
  /// direction from a's sphere nearest b to b (its nearest sphere, or the nearest point of
  /// b's bounding box): one projection of each, exact; false when it shows nothing (the GJK
  /// decides) or a geometry is not convex. Bodies are indices into CollisionWorldImpl::bodies.
  bool apartBySpheres(const KinematicState& state, int body_a, int body_b, const Geom& a, const btTransform& ta,
                      const Geom& b, const btTransform& tb) const;
  /// The exact check's filter for lane j of the last certify() with `hits`.
  PairFilter filter(const SphereHits& hits, int j) const;
  /// Records `q` at `root` as free (the exact check said so) unless `ref` holds a state at that
  /// root already.
  void remember(SphereReference& ref, const double* q, const Pose& root) const;


  /// Copies lane j's link poses (after certify) into `state` as forwardKinematics would set them
  /// (and its mimic joints' positions).
  void writePoses(const double* scratch, int lanes, int j, KinematicState& state) const;
  /// Link l's pose in lane j of a kernel of `lanes` lanes.
  Pose pose(const double* scratch, int lanes, int j, int link) const;
  /// The same from a scratch of kernel `kernel` (the float kernel's holds floats).
  Pose pose(const double* scratch, SphereKernelInfo kernel, int j, int link) const;

  const SphereProgram& program() const { return program_; }

  /// What keeps a state (forward kinematics done) from being certified: each self pair and
  /// world geometry that some sphere reaches, e.g. "panda_link5 - panda_hand", "panda_hand -
  /// world geometry 3". For profiling and tests; slow.
  std::vector<std::string> blockers(const KinematicState& state, const SphereReference* ref = nullptr) const;

 private:
  SphereLayer() = default;
  /// clearAlongAxes at positions q with link poses link_pose(l), a pair cleared when apart by
  /// more than `threshold`.
  template <class LinkPose>
  bool clearAlong(SphereHits& hits, int j, const double* q, const LinkPose& link_pose, double threshold) const;
  /// Sets bit j of hits->octomap[b] for each body b whose spheres reach the octomap in lane j
  /// (all of them with hits; else stops at the first). True when none does.
  bool octomapFree(const double* scratch, SphereKernelInfo kernel, double margin, int j, SphereHits* hits) const;

  const CollisionWorldImpl* w_ = nullptr;
  SphereKernelInfo kernel_;       // batches
  SphereKernelInfo pose_kernel_;  // a few states, with forwardKinematics' poses
  SphereProgram program_;
  double extent_ = 0.0;        // the farthest point of any obstacle from the world origin (m)
  double extent_robot_ = 0.0;  // the joints' offsets and the farthest sphere: a bound on a body's
                               // distance from the root, prismatic joints' travel aside (m)
  std::vector<FkProgram::Value> slides_;  // the prismatic joints' values
  std::shared_ptr<const FkProgram> fk_;
  std::vector<FkProgram::Step> fsteps_;  // program_.fsteps
  std::vector<int> body_link_, body_first_, body_count_, obs_begin_, obs_index_, pair_a_, pair_b_;
  std::vector<double> body_sphere_, sphere_;
  std::vector<float> fbody_sphere_, fsphere_, fcore_;  // the float kernel's copies
  std::vector<SphereObstacle> obstacles_;
  std::vector<SphereNode> nodes_;            // the bodies' obstacle trees
  std::vector<int> node_first_, node_last_;  // per robot body: its tree
  std::vector<std::shared_ptr<const SelfTable>> tables_;  // per self pair, may be null
  /// Self pairs whose table has separating directions (SelfTable::axis), with the one convex
  /// geometry of each side it was made of (the links' own, or their meshes' hulls).
  struct AxisPair {
    int pair = -1;
    const Geom* a = nullptr;
    const Geom* b = nullptr;
    int link_a = -1, link_b = -1;
  };
  std::vector<AxisPair> axis_pairs_;
  std::vector<int> robot_body_;  // per body of the world: its robot body index, or -1
  std::vector<std::shared_ptr<const std::vector<std::unique_ptr<Geom>>>> hulls_;  // keeps the hulls alive
  std::vector<SphereTable> table_data_;
  std::vector<const SphereTable*> table_ptr_;
  std::vector<char> octomap_body_;  // per robot body: tested against the octomap
  std::vector<int> self_slot_;  // per self pair of the world: its index in the layer's order
  std::vector<std::vector<int>> path_vars_;  // per robot body: the variables its pose depends on
  std::vector<std::uint64_t> path_mask_;     // the same as bits (models of up to 64 variables)
  std::vector<int> mimic_var_, mimic_src_;  // mimic joints: variable and source variable
  std::vector<double> mimic_mul_, mimic_off_;
  std::vector<int> core_first_, core_count_;  // per robot body: its core spheres (SphereProgram::core)
  std::vector<double> core_data_;
};

}  // namespace mbm::detail
