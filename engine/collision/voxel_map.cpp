#include "voxel_map.h"

#include "primitive_tests.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mbm::detail {

namespace {

// Dense block arrays up to this many words (64 MiB); larger maps keep only their non-empty
// blocks in a hash table.
constexpr std::size_t kMaxDenseBlocks = std::size_t{1} << 23;
// The distance field holds at most this many cells; larger regions get coarser cells.
constexpr std::size_t kMaxDistanceCells = std::size_t{1} << 21;

// Felzenszwalb and Huttenlocher's 1-D squared distance transform of f (n values, stride s):
// d[p] = min_q f[q] + (p - q)^2, in place.
void distance1d(float* f, int n, std::size_t stride, std::vector<float>& d, std::vector<int>& v,
                std::vector<float>& z) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  d.resize(static_cast<std::size_t>(n));
  v.resize(static_cast<std::size_t>(n));
  z.resize(static_cast<std::size_t>(n) + 1);
  auto F = [&](int q) { return f[static_cast<std::size_t>(q) * stride]; };
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (F(q) == inf) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -inf;
      z[1] = inf;
      continue;
    }
    // z[0] is -infinity: the loop ends at k = 0 at the latest.
    auto meet = [&](int p) {
      return ((F(q) + static_cast<float>(q) * static_cast<float>(q)) -
              (F(p) + static_cast<float>(p) * static_cast<float>(p))) /
             (2.0f * static_cast<float>(q - p));
    };
    float s = meet(v[static_cast<std::size_t>(k)]);
    while (s <= z[static_cast<std::size_t>(k)]) {
      --k;
      s = meet(v[static_cast<std::size_t>(k)]);
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = s;
    z[static_cast<std::size_t>(k) + 1] = inf;
  }
  if (k < 0) return;  // all infinite: stays so
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<std::size_t>(j) + 1] < static_cast<float>(q)) ++j;
    const int p = v[static_cast<std::size_t>(j)];
    d[static_cast<std::size_t>(q)] = static_cast<float>((q - p) * (q - p)) + F(p);
  }
  for (int q = 0; q < n; ++q) f[static_cast<std::size_t>(q) * stride] = d[static_cast<std::size_t>(q)];
}

}  // namespace

std::shared_ptr<const VoxelMap> VoxelMap::build(const octomap::OcTree& tree, const Pose& world_from_map,
                                                double margin) {
  std::shared_ptr<VoxelMap> m(new VoxelMap());
  VoxelMap& M = *m;
  M.res_ = tree.getResolution();
  M.inv_res_ = 1.0 / M.res_;
  M.world_from_map_ = world_from_map;
  M.identity_ = world_from_map.isApprox(Pose::Identity(), 0.0);
  const Pose map_from_world = world_from_map.inverse();
  M.map_rot_ = map_from_world.linear();
  M.map_trans_ = map_from_world.translation();

  // Occupied leaves as cell ranges [lo, lo + count) per axis.
  struct Leaf {
    long lo[3];
    long count;
  };
  std::vector<Leaf> leaves;
  long mn[3] = {std::numeric_limits<long>::max(), std::numeric_limits<long>::max(), std::numeric_limits<long>::max()};
  long mx[3] = {std::numeric_limits<long>::min(), std::numeric_limits<long>::min(), std::numeric_limits<long>::min()};
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    Leaf l;
    const double size = it.getSize();
    l.count = std::max(1L, std::lround(size * M.inv_res_));
    const octomap::point3d c = it.getCoordinate();
    const double cc[3] = {c.x(), c.y(), c.z()};
    for (int k = 0; k < 3; ++k) {
      l.lo[k] = std::lround((cc[k] - 0.5 * size) * M.inv_res_);
      mn[k] = std::min(mn[k], l.lo[k]);
      mx[k] = std::max(mx[k], l.lo[k] + l.count - 1);
    }
    leaves.push_back(l);
  }
  if (leaves.empty()) return m;
  std::size_t blocks = 1;
  for (int k = 0; k < 3; ++k) {
    M.first_[k] = mn[k];
    M.n_[k] = mx[k] - mn[k] + 1;
    M.nb_[k] = (M.n_[k] + 3) / 4;
    blocks *= static_cast<std::size_t>(M.nb_[k]);
    M.lo_[k] = static_cast<double>(mn[k]) * M.res_;
    M.hi_[k] = static_cast<double>(mx[k] + 1) * M.res_;
  }

  // The distance field: cells of the tree's resolution (or a power of two of it), over the
  // occupied bounds grown by the margin, aligned with the voxels.
  long factor = 1;
  long pad_cells = static_cast<long>(std::ceil(std::max(margin, 0.0) * M.inv_res_)) + 1;
  auto cells = [&](int k) { return (M.n_[k] + 2 * pad_cells + factor - 1) / factor; };
  while (static_cast<std::size_t>(cells(0)) * static_cast<std::size_t>(cells(1)) * static_cast<std::size_t>(cells(2)) >
         kMaxDistanceCells)
    factor *= 2;
  M.dcell_ = M.res_ * static_cast<double>(factor);
  M.inv_dcell_ = 1.0 / M.dcell_;
  for (int k = 0; k < 3; ++k) {
    M.dn_[k] = static_cast<int>(cells(k));
    M.dorigin_[k] = static_cast<double>(M.first_[k] - pad_cells) * M.res_;
  }
  const std::size_t nd = static_cast<std::size_t>(M.dn_[0]) * static_cast<std::size_t>(M.dn_[1]) *
                         static_cast<std::size_t>(M.dn_[2]);
  std::vector<float> f(nd, std::numeric_limits<float>::infinity());
  auto dindex = [&](long i, long j, long k) {
    return static_cast<std::size_t>((i * M.dn_[1] + j) * M.dn_[2] + k);
  };
  // Every occupied cell: its bit, and a zero in the distance field's cell that holds it.
  if (blocks <= kMaxDenseBlocks) M.dense_.assign(blocks, 0);
  for (const Leaf& l : leaves)
    for (long x = l.lo[0] - M.first_[0]; x < l.lo[0] - M.first_[0] + l.count; ++x)
      for (long y = l.lo[1] - M.first_[1]; y < l.lo[1] - M.first_[1] + l.count; ++y)
        for (long z = l.lo[2] - M.first_[2]; z < l.lo[2] - M.first_[2] + l.count; ++z) {
          const std::uint64_t bit = std::uint64_t{1} << ((x & 3) + 4 * (y & 3) + 16 * (z & 3));
          std::uint64_t& w = M.dense_.empty() ? M.sparse_[M.blockKey(x >> 2, y >> 2, z >> 2)]
                                              : M.dense_[static_cast<std::size_t>(((x >> 2) * M.nb_[1] + (y >> 2)) * M.nb_[2] + (z >> 2))];
          if (!(w & bit)) ++M.occupied_;
          w |= bit;
          f[dindex((x + pad_cells) / factor, (y + pad_cells) / factor, (z + pad_cells) / factor)] = 0.0f;
        }
  std::vector<float> d;
  std::vector<int> v;
  std::vector<float> z;
  const long n0 = M.dn_[0], n1 = M.dn_[1], n2 = M.dn_[2];
  for (long i = 0; i < n0; ++i)
    for (long j = 0; j < n1; ++j) distance1d(&f[dindex(i, j, 0)], static_cast<int>(n2), 1, d, v, z);
  for (long i = 0; i < n0; ++i)
    for (long k = 0; k < n2; ++k) distance1d(&f[dindex(i, 0, k)], static_cast<int>(n1), static_cast<std::size_t>(n2), d, v, z);
  for (long j = 0; j < n1; ++j)
    for (long k = 0; k < n2; ++k)
      distance1d(&f[dindex(0, j, k)], static_cast<int>(n0), static_cast<std::size_t>(n1 * n2), d, v, z);
  // From squared distances between cell centres (in cells) to a lower bound of the distance
  // from a cell's centre to any occupied voxel: less the half diagonal of a cell (an occupied
  // voxel lies within its cell), less a margin for rounding; never negative.
  M.dbound_.resize(nd);
  const double half_diag = 0.5 * std::sqrt(3.0) * M.dcell_;
  for (std::size_t i = 0; i < nd; ++i) {
    double b = std::isfinite(f[i]) ? std::sqrt(static_cast<double>(f[i])) * M.dcell_ - half_diag : 1e30;
    b = std::max(b * (1 - 1e-6) - 1e-9, 0.0);
    float fb = static_cast<float>(b);
    if (static_cast<double>(fb) > b) fb = std::nextafter(fb, 0.0f);
    M.dbound_[i] = fb;
  }
  return m;
}

bool VoxelMap::reaches(const Vec3& c, double r) const {
  if (occupied_ == 0) return false;
  const Vec3 u = (c - dorigin_) * inv_dcell_;
  if (!((u.x() >= 0) & (u.y() >= 0) & (u.z() >= 0) & (u.x() < dn_[0]) & (u.y() < dn_[1]) & (u.z() < dn_[2])))
    return sphereReachesBox(c, r, lo_, hi_);
  const int i = static_cast<int>(u.x()), j = static_cast<int>(u.y()), k = static_cast<int>(u.z());
  const double d = dbound_[static_cast<std::size_t>((i * dn_[1] + j) * dn_[2] + k)];
  if (d <= r) return true;
  const Vec3 centre = dorigin_ + dcell_ * Vec3(i + 0.5, j + 0.5, k + 0.5);
  return (c - centre).squaredNorm() >= (d - r) * (d - r);
}

}  // namespace mbm::detail
