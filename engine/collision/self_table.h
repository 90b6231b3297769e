// Internal: configuration-space tables that clear self pairs of the primitive fast path.
//
// The relative pose of two robot bodies depends only on the joints on the kinematic path
// between their links (the Panda's link5 and hand: joints 6 and 7). A self table splits the
// range of those joints' variables into cells and marks a cell safe for a geometry pair when
// the two geometries, posed at the cell's centre, are farther apart than the padding plus what
// any configuration in the cell can move them: a point below revolute joint j moves at most
// |dq_j| times its distance from j's axis (bounded through the rigid pieces between joints; a
// sphere, or a capsule or cylinder parallel to the axis, only by its axis's distance from it;
// the other geometry's symmetry counts too when the axis is rigid with it), a prismatic joint
// moves it |dq_j|. A state in a safe cell needs no test of that pair; any other state (outside
// the tabulated range too) takes the exact tests. Conservative by construction: a table never
// clears a pair that collides.
//
// Tables depend on the robot model, the two links' geometry and the padding only, so they are
// built once per (model, padding, link pair) and shared by every world of that model.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace mbm {
class CollisionWorldImpl;
class RobotModel;
}

namespace mbm::detail {

struct PrimGeom;

/// Links between link and the root link (0 for the root).
int linkDepth(const RobotModel& m, int link);
/// The deepest link that is an ancestor of (or is) both a and b.
int commonAncestor(const RobotModel& m, int a, int b);
/// Indices into w.self_pairs, pairs across fewest joints first (stable): they collide most
/// often, and a colliding state's check ends at its first hit (the order changes no answer).
std::vector<int> selfPairsNearestFirst(const CollisionWorldImpl& w);

struct SelfTable {
  struct Axis {
    int variable = -1;
    double lo = 0.0, inv_width = 0.0;  // cell k covers [lo + k / inv_width, lo + (k+1) / inv_width)
    int cells = 1;
    int stride = 1;
    bool wraps = false;  // continuous joint: the value is wrapped into [-pi, pi) first
  };
  std::vector<Axis> axes;
  int cells = 1;
  int geom_pairs = 0;  // na * nb; set geom_pairs is the whole body pair
  int words = 1;       // 64-bit words per set
  std::vector<std::uint64_t> safe;  // (geom_pairs + 1) sets of `cells` bits
  double safe_fraction = 0.0;       // of the whole pair's cells (reports and tests)
  /// Tables of one convex geometry on each side: per cell (x, y, z each) the direction, in link
  /// a's frame, from a to b along which the two are farthest apart at the cell's centre (the
  /// normal of their closest points), where they are apart there but the cell is not safe;
  /// zero elsewhere. Near the centre it nearly always still separates them, which one
  /// projection of each shape shows (SphereLayer::clearedAlongAxes); empty for other tables.
  std::vector<float> axis;

  /// The cell of configuration `q` (the state's positions), -1 outside the table.
  int cell(const double* q) const {
    int c = 0;
    for (const Axis& a : axes) {
      double v = q[a.variable];
      if (a.wraps) v = wrapAngle(v);
      const double t = (v - a.lo) * a.inv_width;
      if (!(t >= 0.0) || t >= a.cells) return -1;  // outside the table (NaN too)
      c += static_cast<int>(t) * a.stride;
    }
    return c;
  }
  /// True when geometry pair `set` (ia * nb + ib; geom_pairs: every pair) cannot collide in `cell`.
  bool clears(int set, int cell) const {
    const std::uint64_t word = safe[static_cast<std::size_t>(set * words + (cell >> 6))];
    return (word >> (cell & 63)) & 1u;
  }
  static double wrapAngle(double v);
};

/// PrimGeom::kind of a geometry a table tests through its `geom` (testPair: meshes' hulls and
/// any primitive) instead of the fast path's primitive tests; pos and bound: a sphere about its
/// link-frame centre that holds it.
inline constexpr int kExactGeometry = 100;

/// The table of the self pair of robot links `link_a` and `link_b` whose geometries (posed in
/// their link's frame) are `ga` and `gb`; null when a table would clear too few states to pay
/// (more than three variables on the path, or few safe cells). Cached per model, padding and
/// link pair (the geometries must be the links' own, not attached objects); thread-safe.
/// `geometry`: 0 for the links' own geometry; else a key of the geometries given instead (the
/// sphere layer's spheres: a hash of them), so that tables of different geometry never mix.
std::shared_ptr<const SelfTable> selfTable(const CollisionWorldImpl& w, int link_a, int link_b,
                                           const std::vector<const PrimGeom*>& ga,
                                           const std::vector<const PrimGeom*>& gb, double pad,
                                           std::uint64_t geometry = 0);

}  // namespace mbm::detail
