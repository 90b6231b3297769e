#include "self_table.h"

#include "model_cache.h"
#include "primitive_path.h"
#include "shapes.h"
#include "world_impl.h"

#include <mbm/kinematics.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mbm::detail {

double SelfTable::wrapAngle(double v) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  if (v >= -std::numbers::pi && v < std::numbers::pi) return v;
  return v - kTwoPi * std::floor((v + std::numbers::pi) / kTwoPi);
}

std::vector<int> selfPairsNearestFirst(const CollisionWorldImpl& w) {
  const RobotModel& m = *w.model;
  auto joints = [&](const BodyPair& p) {
    const int la = w.robot_bodies[static_cast<std::size_t>(p.a)].link;
    const int lb = w.robot_bodies[static_cast<std::size_t>(p.b)].link;
    return linkDepth(m, la) + linkDepth(m, lb) - 2 * linkDepth(m, commonAncestor(m, la, lb));
  };
  std::vector<int> order(w.self_pairs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return joints(w.self_pairs[static_cast<std::size_t>(x)]) < joints(w.self_pairs[static_cast<std::size_t>(y)]);
  });
  return order;
}

int linkDepth(const RobotModel& m, int link) {
  int d = 0;
  for (; link > 0; link = m.link(link).parent_link) ++d;
  return d;
}

int commonAncestor(const RobotModel& m, int a, int b) {
  int da = linkDepth(m, a), db = linkDepth(m, b);
  for (; da > db; --da) a = m.link(a).parent_link;
  for (; db > da; --db) b = m.link(b).parent_link;
  while (a != b) {
    a = m.link(a).parent_link;
    b = m.link(b).parent_link;
  }
  return a;
}

namespace {

constexpr int kMaxVariables = 3;
// Cells per table: finer for two variables (the wrist pairs of an arm, the cheapest to build
// and the most often tested), coarser for three.
constexpr int kCellBudget2 = 65536;
constexpr int kCellBudget3 = 4096;
constexpr double kMinSafeFraction = 0.05;
constexpr int kSphereKind = 0, kCapsuleKind = 1, kCylinderKind = 3;  // PrimGeom::kind

double lineDistance(const Vec3& p, const Vec3& o, const Vec3& d) { return (p - o).cross(d).norm(); }

/// The range a table covers for variable v: the joint's limits, and its default value when
/// that lies outside them (the Panda's fingers at 0.065); [-pi, pi) for continuous joints.
std::pair<double, double> variableRange(const RobotModel& m, int v) {
  const JointModel& j = m.joint(m.variableJoint(v));
  if (j.wraps()) return {-std::numbers::pi, std::numbers::pi};
  const double def = m.defaultPositions()[static_cast<std::size_t>(v)];
  const double lo = std::min(j.lower, def), hi = std::max(j.upper, def);
  return {lo, hi > lo ? hi : lo + 1e-9};
}

/// The variable that sets joint j's value and how much a unit of it moves the joint.
std::pair<int, double> jointVariable(const RobotModel& m, const JointModel& j) {
  if (j.mimic_source >= 0) return {m.joint(j.mimic_source).variable, std::abs(j.mimic_multiplier)};
  return {j.variable, 1.0};
}

/// World pose of joint j's frame (its axis passes through the origin) in `state`.
Pose jointFrame(const RobotModel& m, const KinematicState& state, int j) {
  const JointModel& jm = m.joint(j);
  return state.linkPose(jm.parent_link) * jm.origin;
}

/// The moving joints from `link` up to (not including) the common ancestor `top`, nearest to
/// `link` first.
std::vector<int> movingJointsUp(const RobotModel& m, int link, int top) {
  std::vector<int> out;
  for (int l = link; l != top; l = m.link(l).parent_link) {
    const int j = m.link(l).parent_joint;
    if (j >= 0 && m.joint(j).type != JointModel::Type::Fixed) out.push_back(j);
  }
  return out;
}


/// One side of a body pair: the link, its moving joints up to the common ancestor (nearest
/// the link first) with their world frames in one configuration (any: only distances within
/// rigid pieces are used).
struct Side {
  int link = -1;
  std::vector<int> chain;
  std::vector<Vec3> origin, axis;  // per chain joint: a point on its axis and its direction
  std::vector<double> travel;      // per chain joint: a prismatic joint's span, else 0
};

Side makeSide(const RobotModel& m, const KinematicState& state, int link, int top) {
  Side s;
  s.link = link;
  s.chain = movingJointsUp(m, link, top);
  for (int j : s.chain) {
    const JointModel& jm = m.joint(j);
    const Pose F = jointFrame(m, state, j);
    s.origin.push_back(F.translation());
    s.axis.push_back((F.linear() * jm.axis).normalized());
    double travel = 0.0;
    if (jm.type == JointModel::Type::Prismatic) {
      const auto [v, f] = jointVariable(m, jm);
      const auto [lo, hi] = variableRange(m, v);
      travel = f * (hi - lo);
    }
    s.travel.push_back(travel);
  }
  return s;
}

/// How far a unit turn about the axis (o, d) moves the points of geometry g (world centre c,
/// axis z) rigidly attached to it, up to a motion that leaves g where it is: a sphere, or a
/// capsule or cylinder parallel to the axis, moves by its centre's distance from the axis.
double turnRate(const PrimGeom& g, const Vec3& c, const Vec3& z, const Vec3& o, const Vec3& d) {
  const double e = lineDistance(c, o, d);
  const bool round = g.kind == kSphereKind || ((g.kind == kCapsuleKind || g.kind == kCylinderKind) &&
                                               std::abs(z.dot(d)) > 1.0 - 1e-12);
  return round ? e : e + g.bound;
}

/// Per joint of `s.chain`: how far a unit change of its value can move a point of geometry g
/// (world centre c, axis z) of the side's link relative to the common ancestor, whatever the
/// other joints' values.
std::vector<double> ownRates(const Side& s, const PrimGeom& g, const Vec3& c, const Vec3& z, const RobotModel& m) {
  const std::size_t n = s.chain.size();
  std::vector<double> reach(n), rate(n);
  // reach[i]: the farthest a point of g can be from chain joint i's origin.
  for (std::size_t i = 0; i < n; ++i) {
    const double below =
        i == 0 ? (c - s.origin[0]).norm() + g.bound : (s.origin[i - 1] - s.origin[i]).norm() + reach[i - 1];
    reach[i] = below + s.travel[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (m.joint(s.chain[i]).type == JointModel::Type::Prismatic)
      rate[i] = 1.0;
    else if (i == 0)  // g turns about this axis with nothing moving in between
      rate[i] = turnRate(g, c, z, s.origin[0], s.axis[0]);
    else  // through the next moving joint's origin below, rigid with this joint's child
      rate[i] = lineDistance(s.origin[i - 1], s.origin[i], s.axis[i]) + reach[i - 1];
  }
  return rate;
}

std::shared_ptr<const SelfTable> build(const CollisionWorldImpl& w, int la, int lb,
                                       const std::vector<const PrimGeom*>& ga,
                                       const std::vector<const PrimGeom*>& gb, double pad) {
  const RobotModel& m = *w.model;
  KinematicState state(w.model);
  state.setToDefault();
  forwardKinematics(m, state);
  const int top = commonAncestor(m, la, lb);
  const Side sa = makeSide(m, state, la, top), sb = makeSide(m, state, lb, top);

  // The variables on the path.
  std::vector<int> vars;
  auto varOf = [&](int joint) {
    const auto [v, f] = jointVariable(m, m.joint(joint));
    auto it = std::find(vars.begin(), vars.end(), v);
    if (it == vars.end()) {
      vars.push_back(v);
      return std::pair{static_cast<int>(vars.size() - 1), f};
    }
    return std::pair{static_cast<int>(it - vars.begin()), f};
  };
  for (const Side* s : {&sa, &sb})
    for (int j : s->chain) varOf(j);
  if (vars.size() > static_cast<std::size_t>(kMaxVariables)) return nullptr;

  // Per geometry pair and variable: how far a unit change moves the pair's geometries apart or
  // together. The topmost joint of one side turns the other body too when that body is rigid
  // with the common ancestor: the pair's relative motion is then either body's turn.
  struct Posed {
    Vec3 c, z;
  };
  auto posed = [&](int link, const PrimGeom& g) {
    const Pose& L = state.linkPose(link);
    return Posed{L * g.pos, (L.linear() * g.rot.col(2)).normalized()};
  };
  const std::size_t na = ga.size(), nb = gb.size(), nv = vars.size();
  std::vector<std::vector<double>> rate(na * nb, std::vector<double>(nv, 0.0));
  for (std::size_t ia = 0; ia < na; ++ia)
    for (std::size_t ib = 0; ib < nb; ++ib) {
      const Posed pa = posed(la, *ga[ia]), pb = posed(lb, *gb[ib]);
      std::vector<double>& r = rate[ia * nb + ib];
      auto addSide = [&](const Side& s, const PrimGeom& g, const Posed& p, const Side& other, const PrimGeom& og,
                         const Posed& op) {
        const std::vector<double> own = ownRates(s, g, p.c, p.z, m);
        for (std::size_t i = 0; i < s.chain.size(); ++i) {
          double x = own[i];
          const bool topmost = i + 1 == s.chain.size();
          if (topmost && other.chain.empty() && m.joint(s.chain[i]).type != JointModel::Type::Prismatic)
            x = std::min(x, turnRate(og, op.c, op.z, s.origin[i], s.axis[i]));
          const auto [v, f] = varOf(s.chain[i]);
          r[static_cast<std::size_t>(v)] += f * x;
        }
      };
      addSide(sa, *ga[ia], pa, sb, *gb[ib], pb);
      addSide(sb, *gb[ib], pb, sa, *ga[ia], pa);
    }

  auto table = std::make_shared<SelfTable>();
  std::vector<double> span, body_rate(nv, 0.0);
  for (std::size_t i = 0; i < nv; ++i) {
    const int v = vars[i];
    SelfTable::Axis a;
    a.variable = v;
    a.wraps = m.joint(m.variableJoint(v)).wraps();
    const auto [lo, hi] = variableRange(m, v);
    a.lo = lo;
    span.push_back(hi - lo);
    table->axes.push_back(a);
    for (const auto& r : rate) body_rate[i] = std::max(body_rate[i], r[i]);
  }
  // Cells where they shrink the margins most, doubling one variable's count at a time.
  int cells = 1;
  for (;;) {
    std::size_t best = nv;
    double best_term = 0.0;
    for (std::size_t i = 0; i < nv; ++i) {
      const double term = body_rate[i] * span[i] / table->axes[i].cells;
      if (term > best_term) {
        best_term = term;
        best = i;
      }
    }
    if (best == nv || cells * 2 > (nv <= 2 ? kCellBudget2 : kCellBudget3)) break;
    table->axes[best].cells *= 2;
    cells *= 2;
  }
  int stride = 1;  // the table's cell index: the first axis fastest
  for (std::size_t i = 0; i < nv; ++i) {
    SelfTable::Axis& a = table->axes[i];
    a.inv_width = a.cells / span[i];
    a.stride = stride;
    stride *= a.cells;
  }
  // Coarse to fine: each level halves every axis's count of the next finer one, down to a few
  // cells. A cell whose coarser parent is safe for a geometry pair is safe too (the parent
  // holds it, with a larger margin); only the others are tested, at their own centre and
  // margin. The finest level is the table.
  const std::size_t gp = na * nb;
  std::vector<std::vector<int>> levels{std::vector<int>(nv)};
  for (std::size_t i = 0; i < nv; ++i) levels[0][i] = table->axes[i].cells;
  for (;;) {
    std::vector<int> coarser = levels.back();
    int product = 1;
    bool halved = false;
    for (int& c : coarser) {
      if (c > 1) {
        c /= 2;
        halved = true;
      }
      product *= c;
    }
    if (!halved || product < 16) break;
    levels.push_back(coarser);
  }
  std::reverse(levels.begin(), levels.end());

  std::uint64_t fallbacks = 0;
  std::vector<std::vector<bool>> prev;  // per geometry pair: the coarser level's safe cells
  std::vector<int> prev_counts;
  for (const std::vector<int>& counts : levels) {
    int level_cells = 1;
    for (int c : counts) level_cells *= c;
    std::vector<double> reach(gp);
    for (std::size_t k = 0; k < gp; ++k) {
      double margin = 1e-6;  // and rounding
      for (std::size_t i = 0; i < nv; ++i) margin += rate[k][i] * span[i] / (2.0 * counts[i]);
      reach[k] = pad + margin;
    }
    std::vector<std::vector<bool>> cur(gp, std::vector<bool>(static_cast<std::size_t>(level_cells), false));
    std::vector<int> index(nv);
    for (int cell = 0; cell < level_cells; ++cell) {
      int rest = cell, parent = 0, parent_stride = 1;
      for (std::size_t i = 0; i < nv; ++i) {
        index[i] = rest % counts[i];
        rest /= counts[i];
        if (!prev_counts.empty()) {
          parent += index[i] * prev_counts[i] / counts[i] * parent_stride;
          parent_stride *= prev_counts[i];
        }
      }
      bool posed = false;
      for (std::size_t k = 0; k < gp; ++k) {
        if (!prev.empty() && prev[k][static_cast<std::size_t>(parent)]) {
          cur[k][static_cast<std::size_t>(cell)] = true;
          continue;
        }
        if (!posed) {
          for (std::size_t i = 0; i < nv; ++i)
            state.setPosition(table->axes[i].variable, table->axes[i].lo + (index[i] + 0.5) * span[i] / counts[i]);
          forwardKinematics(m, state);
          posed = true;
        }
        const PrimGeom& pa = *ga[k / nb];
        const PrimGeom& pb = *gb[k % nb];
        const Pose& A = state.linkPose(la);
        const Pose& B = state.linkPose(lb);
        const Vec3 ca = A * pa.pos, cb = B * pb.pos;
        bool apart = (ca - cb).norm() > pa.bound + pb.bound + reach[k];
        if (!apart && pa.kind == kExactGeometry && pb.kind == kExactGeometry)
          apart = !testPair(*pa.geom, toBt(A * pa.geom->local), *pb.geom, toBt(B * pb.geom->local), reach[k], false).hit;
        else if (!apart)
          apart = !PrimitivePath::pairHit(pa, ca, A.linear() * pa.rot, pb, cb, B.linear() * pb.rot, reach[k], fallbacks);
        cur[k][static_cast<std::size_t>(cell)] = apart;
      }
    }
    prev = std::move(cur);
    prev_counts = counts;
  }

  // One convex geometry on each side: at the centre of each cell that is not safe, where the
  // two are apart, the direction that separates them best (the exact fallback of the sphere
  // layer tries it first: one projection of each shape instead of a GJK near contact).
  if (gp == 1 && ga[0]->kind == kExactGeometry && gb[0]->kind == kExactGeometry &&
      ga[0]->geom->kind == Geom::Kind::Convex && gb[0]->geom->kind == Geom::Kind::Convex) {
    table->axis.assign(3 * static_cast<std::size_t>(cells), 0.0f);
    const PrimGeom& pa = *ga[0];
    const PrimGeom& pb = *gb[0];
    for (int cell = 0; cell < cells; ++cell) {
      if (prev[0][static_cast<std::size_t>(cell)]) continue;
      int rest = cell;
      for (std::size_t i = 0; i < nv; ++i) {
        const SelfTable::Axis& a = table->axes[i];
        state.setPosition(a.variable, a.lo + (rest % a.cells + 0.5) * span[i] / a.cells);
        rest /= a.cells;
      }
      forwardKinematics(m, state);
      const Pose& A = state.linkPose(la);
      const Pose& B = state.linkPose(lb);
      Vec3 n;
      double distance = 0.0;
      if (!closestDirection(*pa.geom, toBt(A * pa.geom->local), *pb.geom, toBt(B * pb.geom->local), n, distance) ||
          distance <= pad)
        continue;
      const Vec3 local = A.linear().transpose() * n;
      for (int k = 0; k < 3; ++k) table->axis[3 * static_cast<std::size_t>(cell) + static_cast<std::size_t>(k)] = static_cast<float>(local[k]);
    }
  }

  table->cells = cells;
  table->geom_pairs = static_cast<int>(gp);
  table->words = (cells + 63) / 64;
  table->safe.assign(static_cast<std::size_t>(table->words) * (gp + 1), 0);
  int safe = 0;
  for (int cell = 0; cell < cells; ++cell) {
    bool all = true;
    for (std::size_t k = 0; k < gp; ++k) {
      const bool clear = prev[k][static_cast<std::size_t>(cell)];
      if (clear)
        table->safe[k * static_cast<std::size_t>(table->words) + static_cast<std::size_t>(cell >> 6)] |=
            std::uint64_t{1} << (cell & 63);
      all = all && clear;
    }
    if (all) {
      table->safe[gp * static_cast<std::size_t>(table->words) + static_cast<std::size_t>(cell >> 6)] |=
          std::uint64_t{1} << (cell & 63);
      ++safe;
    }
  }
  table->safe_fraction = static_cast<double>(safe) / cells;
  // Worth a lookup when it clears the whole pair or some geometry pairs often enough.
  std::size_t set_bits = 0;
  for (std::uint64_t word : table->safe) set_bits += static_cast<std::size_t>(__builtin_popcountll(word));
  if (static_cast<double>(set_bits) < kMinSafeFraction * cells * static_cast<double>(na * nb + 1)) return nullptr;
  return table;
}

struct TableKey {
  double pad = 0.0;
  int link_a = -1, link_b = -1;
  std::uint64_t geometry = 0;
  bool operator==(const TableKey&) const = default;
};

}  // namespace

std::shared_ptr<const SelfTable> selfTable(const CollisionWorldImpl& w, int link_a, int link_b,
                                           const std::vector<const PrimGeom*>& ga,
                                           const std::vector<const PrimGeom*>& gb, double pad,
                                           std::uint64_t geometry) {
  static ModelCache<TableKey, SelfTable> cache;
  return cache.get(w.model, TableKey{pad, link_a, link_b, geometry},
                   [&] { return build(w, link_a, link_b, ga, gb, pad); });
}

}  // namespace mbm::detail
