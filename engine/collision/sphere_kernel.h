// Internal: the sphere layer's kernel, as plain data and entry points per instruction set.
//
// A kernel takes B robot states at once (B = the SIMD width: 4 doubles with AVX2, 2 with SSE2,
// 1 for the scalar kernel; 8 floats for the single-precision AVX2 kernel), runs forward
// kinematics on all of them in SIMD lanes (the double kernels: the same operations in the same
// order as forwardKinematics, so the same bits; the float kernel: within a rounding margin the
// caller gives) and tests the robot's enclosing spheres against the world's obstacles and
// against each other; it returns the lanes it certifies collision-free. It reads only the plain data below (no Eigen, no
// standard containers): the AVX2 kernel is compiled with -mavx2 in a translation unit of its
// own and must share no inline code with the rest of the program.
#pragma once

#include <mbm/detail/fk_program.h>

#include <cstddef>
#include <cstdint>

namespace mbm::detail {

/// Most lanes of any kernel.
inline constexpr int kMaxSphereLanes = 8;
/// Core spheres per body that a proof of a collision tests (the rest prove nothing).
inline constexpr int kMaxCoreSpheres = 24;

/// A world obstacle as the spheres see it (world frame).
struct SphereObstacle {
  enum Kind : int { kSphere, kCapsule, kBox, kCylinder, kHalfSpace };
  int kind = kBox;
  double c[3] = {0, 0, 0};  // centre (capsule: segment midpoint); half-space: a point on it
  /// Box, cylinder: rows of the world-to-local rotation (local = rows * (p - c)); capsule,
  /// half-space: rows[0..2] is the axis / outward normal.
  double rows[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double half[3] = {0, 0, 0};  // box half extents
  double radius = 0.0;         // sphere, capsule, cylinder
  double half_length = 0.0;    // capsule segment, cylinder
  double bound_c[3] = {0, 0, 0};  // a sphere holding it (culling); half-spaces: none
  double bound_r = 0.0;
  /// The shape is the obstacle's own (a primitive or a plane), not a box around a mesh or cone:
  /// a core sphere reaching it proves a collision.
  bool exact = true;
  /// Its axis-aligned bounding box in the world (the first, cheapest test); half-spaces: none.
  double box_c[3] = {0, 0, 0}, box_half[3] = {0, 0, 0};
  bool bounded = true;
  /// The float kernel's copies of c, rows, half, radius and half_length (mirrorFloats()).
  float fc[3] = {0, 0, 0}, frows[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, fhalf[3] = {0, 0, 0};
  float fradius = 0.0f, fhalf_length = 0.0f;
  void mirrorFloats() {
    for (int k = 0; k < 3; ++k) {
      fc[k] = static_cast<float>(c[k]);
      fhalf[k] = static_cast<float>(half[k]);
    }
    for (int k = 0; k < 9; ++k) frows[k] = static_cast<float>(rows[k]);
    fradius = static_cast<float>(radius);
    fhalf_length = static_cast<float>(half_length);
  }
};

/// A node of a body's tree of world obstacles (bounding volumes of their world boxes), stored
/// depth first: a test that misses node n goes on at `skip` (the node after its subtree).
/// Leaves hold one obstacle; unbounded obstacles (half-spaces) are leaves of their own, always
/// tested.
struct SphereNode {
  double c[3] = {0, 0, 0}, half[3] = {0, 0, 0};  // world axis-aligned box (bounded nodes)
  float fc[3] = {0, 0, 0}, fhalf[3] = {0, 0, 0};  // the same for the float kernel (mirrorFloats())
  int skip = 0;
  int obstacle = -1;  // index into obstacles; -1: an inner node
  bool bounded = true;
  void mirrorFloats() {
    for (int k = 0; k < 3; ++k) {
      fc[k] = static_cast<float>(c[k]);
      fhalf[k] = static_cast<float>(half[k]);
    }
  }
};

/// A self pair's configuration-space table (self_table.h) as plain data: the cells where no
/// sphere pair of the two bodies comes within the padding.
struct SphereTable {
  int naxes = 0;
  int variable[3] = {0, 0, 0};
  double lo[3] = {0, 0, 0}, inv_width[3] = {0, 0, 0};
  int cells[3] = {1, 1, 1}, stride[3] = {1, 1, 1};
  bool wraps[3] = {false, false, false};
  double (*wrap)(double) = nullptr;    // SelfTable::wrapAngle
  const std::uint64_t* safe = nullptr;  // bit per cell: the whole pair is clear
};

/// Everything a kernel reads. Arrays are owned by the SphereLayer.
struct SphereProgram {
  // Forward kinematics (FkProgram's arrays).
  const FkProgram::Step* steps = nullptr;
  /// The same steps for the float kernel, each origin's entries below 1e-10 left out (their
  /// share of a single-precision pose is far below its rounding; the margin covers them).
  const FkProgram::Step* fsteps = nullptr;
  const FkProgram::Value* values = nullptr;
  const int* revolute = nullptr;
  const double* sign = nullptr;
  int nsteps = 0, turning = 0, nlinks = 0;
  /// Rare joints about an axis off the frame axes: the child's rotation for one lane, computed
  /// outside the kernel as forwardKinematics does. parent: 12 doubles (rotation column-major,
  /// translation); out: 9 (rotation column-major).
  void (*off_axis)(const void* model, int joint, const double* parent, double q, double* out) = nullptr;
  const void* model = nullptr;

  // Robot bodies (links and attached objects) and their spheres, in their link's frame.
  int nbodies = 0;
  const int* body_link = nullptr;
  const int* body_first = nullptr;  // first sphere
  const int* body_count = nullptr;  // spheres
  const double* body_sphere = nullptr;  // per body: x, y, z, radius of a sphere holding its spheres
  const double* sphere = nullptr;       // per sphere: x, y, z, radius
  const float* fbody_sphere = nullptr;  // the same two in single precision (the float kernel)
  const float* fsphere = nullptr;
  int nspheres = 0;
  double pad = 0.0;  // the world's padding: closer than this is a collision
  /// Sphere centres placed only for the bodies a test reaches (else all: the octomap test
  /// reads them afterwards).
  bool lazy_centres = true;

  /// Per robot body, spheres inside its geometry (core_spheres.h; x, y, z, radius in its link's
  /// frame), for proofs of a collision: [core_first[b], core_first[b] + core_count[b]).
  const int* core_first = nullptr;
  const int* core_count = nullptr;
  const double* core = nullptr;
  const float* fcore = nullptr;  // the same in single precision
  double proof_slack = 0.0;  // a core sphere proves a collision only this much inside the padding

  // World: per robot body, the obstacles it is tested against as a tree, nodes
  // [node_first[b], node_last[b]) (bodies with the same obstacles share one tree).
  const SphereObstacle* obstacles = nullptr;
  const SphereNode* nodes = nullptr;
  const int* node_first = nullptr;
  const int* node_last = nullptr;

  // Self pairs of robot bodies.
  int npairs = 0;
  const int* pair_a = nullptr;
  const int* pair_b = nullptr;
  const SphereTable* const* pair_table = nullptr;  // per pair, may be null

  /// Doubles of scratch a kernel of `lanes` lanes needs.
  std::size_t scratchDoubles(int lanes) const {
    return static_cast<std::size_t>(lanes) *
           static_cast<std::size_t>(nsteps + 2 * turning + 12 * nlinks + 3 * nspheres + 3 * nbodies + 8);
  }
  /// Offsets (in doubles, times the lanes) of the link poses and the world sphere centres in the
  /// scratch: pose of link l, value k (rotation column-major 0..8, translation 9..11), lane j at
  /// scratch[(posesOffset() + 12 l + k) * lanes + j]; sphere i's centre coordinate k at
  /// scratch[(centresOffset() + 3 i + k) * lanes + j].
  std::size_t posesOffset() const { return static_cast<std::size_t>(nsteps + 2 * turning); }
  std::size_t centresOffset() const { return posesOffset() + static_cast<std::size_t>(12 * nlinks); }
  /// Then each body's bounding-sphere centre (3 values per body).
  std::size_t bodyCentresOffset() const { return centresOffset() + static_cast<std::size_t>(3 * nspheres); }
};

/// Runs a kernel on `count` states (1 <= count <= its lanes): q[j] is lane j's positions (the
/// model's variables), `root` the root pose (12 doubles, as in the scratch). Returns bit j set
/// when the spheres certify state j free of every world obstacle and self pair of the program
/// (the octomap is the caller's). With `stop_early`, returns 0 as soon as no lane can be
/// certified (the link poses are complete even then). The scratch (scratchDoubles(lanes))
/// holds the link poses afterwards, and the sphere centres (all of them unless
/// p.lazy_centres). `settled` (may be null): per robot
/// body, bit j set when that body stands in lane j exactly where it stood in a state the exact
/// check found free: its world pairs, and its self pairs with another such body, are free.
/// `hits` (may be null; npairs + nbodies words): per self pair, then per body (its world
/// obstacles), the lanes where some sphere reaches it; every pair is then followed to the end.
/// `proved` (may be null, then no proofs): where spheres reach a pair, the pair's core spheres
/// are tested too (core_spheres.h), and *proved receives the lanes proved colliding.
/// A proof of a lane in `proof_stop` ends the kernel at once (it returns 0; `hits` and *proved
/// are then incomplete); otherwise every pair the spheres reach is tried, so a lane left out of
/// *proved has no proof. `margin` (m): what rounding can move a float kernel's centres (every
/// certifying test reaches that much farther, every proof needs that much more overlap); 0 for
/// the double kernels, whose results are then exactly as without it.
using SphereKernel = std::uint32_t (*)(const SphereProgram& p, const double* const* q, int count,
                                       const double* root, double* scratch, bool stop_early,
                                       const std::uint32_t* settled, std::uint32_t* hits, std::uint32_t* proved,
                                       std::uint32_t proof_stop, double margin);

struct SphereKernelInfo {
  SphereKernel run = nullptr;
  int lanes = 1;
  const char* name = "scalar";
  /// The scratch holds forwardKinematics' bits afterwards (double kernels); false for the float
  /// kernel, whose poses are near them only and need a margin (sphere_layer.cpp).
  bool exact_poses = true;
};

SphereKernelInfo sphereKernelScalar();
SphereKernelInfo sphereKernelSse2();  // x86-64 only; scalar elsewhere
SphereKernelInfo sphereKernelAvx2();  // x86-64 built with the AVX2 kernel only; else SSE2
/// Single precision, 8 states per run (AVX2 and FMA); the widest double kernel where the CPU or
/// the build lacks them.
SphereKernelInfo sphereKernelAvx2Float();
/// The widest double kernel this CPU runs, unless $MBM_SIMD names one (avx2, sse2, scalar).
SphereKernelInfo bestSphereKernel();
/// The kernel for batches of states: the float kernel where the CPU runs it, unless $MBM_SIMD
/// names another (avx2f, avx2, sse2, scalar).
SphereKernelInfo bestBatchKernel();

}  // namespace mbm::detail
