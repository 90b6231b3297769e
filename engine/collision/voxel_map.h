// Internal: an OctoMap as the collision checks use it (MoveIt's `<octomap>` world object).
//
// The occupied leaves of the tree (pruned leaves expanded to cells of the tree's resolution;
// their union is the same solid) are kept as a bitmap of 4 x 4 x 4 cell blocks, one 64-bit
// word per block, so that an empty block costs one load. Two stages decide a robot geometry:
//  1. a distance field: per cell of a grid around the occupied cells (the tree's resolution,
//     coarser for very large maps), a lower bound of the distance from its centre to every
//     occupied voxel. A sphere that holds the geometry and whose centre's bound exceeds its
//     radius reaches no voxel; most geometry of a robot is decided there with one load.
//  2. the occupied cells inside the geometry's bounds, each an exact geometry-box test.
// Voxels are boxes of the tree's resolution; no voxel is ever tested that the geometry's
// bounds do not reach, and no scan of every voxel happens at check time.
#pragma once

#include <mbm/math.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace octomap {
class OcTree;
}

namespace mbm::detail {

class VoxelMap {
 public:
  /// The occupied voxels of `tree`, placed in the world by `world_from_map`. `margin` (m): how
  /// far around the occupied cells the distance field reaches (the largest robot body's
  /// bounding radius plus the padding: farther spheres are culled by the bounds alone).
  static std::shared_ptr<const VoxelMap> build(const octomap::OcTree& tree, const Pose& world_from_map,
                                               double margin);

  double resolution() const { return res_; }
  /// Number of occupied cells (of the tree's resolution).
  std::size_t occupiedCells() const { return occupied_; }
  /// Bounds of the occupied cells in the map frame.
  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }
  bool empty() const { return occupied_ == 0; }

  /// The map's pose in the world; identity() tells whether map and world frames coincide.
  const Pose& worldFromMap() const { return world_from_map_; }
  bool identity() const { return identity_; }
  /// World point / rotation into the map frame.
  Vec3 toMap(const Vec3& p) const { return identity_ ? p : Vec3(map_rot_ * p + map_trans_); }
  Mat3 toMap(const Mat3& R) const { return identity_ ? R : Mat3(map_rot_ * R); }

  /// False when the sphere (centre `c` in the map frame, radius `r`) certainly reaches no
  /// occupied voxel.
  bool reaches(const Vec3& c, double r) const;

  /// Calls `f(centre)` (centre of an occupied cell, map frame) for every occupied cell whose
  /// box meets the box [lo, hi] (map frame), in no promised order, until `f` returns true.
  /// Returns whether some call returned true.
  template <class F>
  bool forEachIn(const Vec3& lo, const Vec3& hi, F&& f) const;

  /// Whether the point `p` (map frame) lies in an occupied cell.
  bool occupiedAt(const Vec3& p) const {
    if (occupied_ == 0) return false;
    long c[3];
    for (int k = 0; k < 3; ++k) {
      const double f = std::floor(p[k] * inv_res_);
      if (!(f >= static_cast<double>(first_[k]) && f < static_cast<double>(first_[k] + n_[k]))) return false;
      c[k] = static_cast<long>(f) - first_[k];
    }
    return (word(c[0] >> 2, c[1] >> 2, c[2] >> 2) >> ((c[0] & 3) + 4 * (c[1] & 3) + 16 * (c[2] & 3))) & 1;
  }

  /// The world pose of the voxel centred at `centre` (map frame): the map's turn, there.
  Pose voxelPose(const Vec3& centre) const {
    Pose p = world_from_map_;
    p.translation() = world_from_map_ * centre;
    return p;
  }

  /// Half the side of a voxel.
  double half() const { return 0.5 * res_; }

 private:
  VoxelMap() = default;
  std::uint64_t word(long bx, long by, long bz) const {
    if (!dense_.empty()) return dense_[static_cast<std::size_t>((bx * nb_[1] + by) * nb_[2] + bz)];
    const auto it = sparse_.find(blockKey(bx, by, bz));
    return it == sparse_.end() ? 0 : it->second;
  }
  std::uint64_t blockKey(long bx, long by, long bz) const {
    return (static_cast<std::uint64_t>(bx) * static_cast<std::uint64_t>(nb_[1]) + static_cast<std::uint64_t>(by)) *
               static_cast<std::uint64_t>(nb_[2]) +
           static_cast<std::uint64_t>(bz);
  }

  double res_ = 0.0, inv_res_ = 0.0;
  Pose world_from_map_ = Pose::Identity();
  bool identity_ = true;
  Mat3 map_rot_ = Mat3::Identity();
  Vec3 map_trans_ = Vec3::Zero();
  // Cells: index i covers [(first_[k] + i) * res, (first_[k] + i + 1) * res) on axis k.
  long first_[3] = {0, 0, 0};
  long n_[3] = {0, 0, 0};   // cells per axis
  long nb_[3] = {0, 0, 0};  // blocks per axis
  std::vector<std::uint64_t> dense_;                       // per block, x slowest
  std::unordered_map<std::uint64_t, std::uint64_t> sparse_;  // very large maps: non-empty blocks only
  std::size_t occupied_ = 0;
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
  // The distance field.
  Vec3 dorigin_ = Vec3::Zero();
  double dcell_ = 1.0, inv_dcell_ = 1.0;
  int dn_[3] = {0, 0, 0};
  std::vector<float> dbound_;
};

template <class F>
bool VoxelMap::forEachIn(const Vec3& lo, const Vec3& hi, F&& f) const {
  if (occupied_ == 0) return false;
  long a[3], b[3];
  for (int k = 0; k < 3; ++k) {
    // Cells whose box [i, i + 1) * res meets [lo, hi]; closed at both ends (touching counts).
    const double fa = std::floor(lo[k] * inv_res_), fb = std::floor(hi[k] * inv_res_);
    const double cap_lo = static_cast<double>(first_[k]), cap_hi = static_cast<double>(first_[k] + n_[k] - 1);
    if (fb < cap_lo || fa > cap_hi) return false;
    a[k] = static_cast<long>(std::max(fa, cap_lo)) - first_[k];
    b[k] = static_cast<long>(std::min(fb, cap_hi)) - first_[k];
  }
  for (long bx = a[0] >> 2; bx <= b[0] >> 2; ++bx)
    for (long by = a[1] >> 2; by <= b[1] >> 2; ++by)
      for (long bz = a[2] >> 2; bz <= b[2] >> 2; ++bz) {
        std::uint64_t w = word(bx, by, bz);
        for (; w != 0; w &= w - 1) {
          const int bit = __builtin_ctzll(w);
          const long x = (bx << 2) + (bit & 3), y = (by << 2) + ((bit >> 2) & 3), z = (bz << 2) + (bit >> 4);
          if (x < a[0] || x > b[0] || y < a[1] || y > b[1] || z < a[2] || z > b[2]) continue;
          const Vec3 c((static_cast<double>(first_[0] + x) + 0.5) * res_, (static_cast<double>(first_[1] + y) + 0.5) * res_,
                       (static_cast<double>(first_[2] + z) + 0.5) * res_);
          if (f(c)) return true;
        }
      }
  return false;
}

}  // namespace mbm::detail
