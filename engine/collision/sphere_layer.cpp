#include "sphere_layer.h"

#include "model_cache.h"
#include "primitive_path.h"
#include "self_table.h"
#include "core_spheres.h"
#include "shapes.h"
#include "world_impl.h"

#include <mbm/kinematics.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

namespace mbm {

SphereModel boundingSphereModel(const RobotModel& model) {
  SphereModel out;
  out.robot = model.name();
  for (const LinkModel& link : model.links()) {
    out.link_names.push_back(link.name);
    LinkSpheres ls;
    for (const LinkGeometry& g : link.collision) {
      const Shape& s = g.shape;
      Vec3 centre = Vec3::Zero();
      double r = 0.0, volume = 0.0;
      switch (s.type) {
        case Shape::Type::Box:
          r = 0.5 * Vec3(s.dimensions[0], s.dimensions[1], s.dimensions[2]).norm();
          volume = s.dimensions[0] * s.dimensions[1] * s.dimensions[2];
          break;
        case Shape::Type::Sphere:
          r = s.dimensions[0];
          volume = 4.0 / 3.0 * M_PI * r * r * r;
          break;
        case Shape::Type::Cylinder:
        case Shape::Type::Cone:  // dimensions: length, radius (as the URDF's cylinder)
          r = std::hypot(0.5 * s.dimensions[0], s.dimensions[1]);
          volume = M_PI * s.dimensions[1] * s.dimensions[1] * s.dimensions[0] *
                   (s.type == Shape::Type::Cone ? 1.0 / 3.0 : 1.0);
          break;
        case Shape::Type::Mesh: {
          if (!s.mesh || s.mesh->vertices.empty()) continue;
          const auto [lo, hi] = meshBounds(*s.mesh);
          centre = 0.5 * (lo + hi);
          for (const auto& v : s.mesh->vertices) r = std::max(r, (v - centre).norm());
          volume = (hi - lo).prod();  // a bound: the hull's volume is the fitter's business
          break;
        }
        case Shape::Type::Plane:
          continue;
      }
      ls.spheres.push_back({g.origin * centre, r * (1 + 1e-12) + 1e-9});
      ls.geometry_volume += volume;
      ls.sphere_volume += 4.0 / 3.0 * M_PI * r * r * r;
    }
    out.links.push_back(std::move(ls));
  }
  return out;
}

}  // namespace mbm

namespace mbm::detail {

namespace {

// The child rotation of a joint about an axis off the frame axes, as forwardKinematics computes it.
void offAxisRotation(const void* model, int joint, const double* parent, double q, double* out) {
  const RobotModel& m = *static_cast<const RobotModel*>(model);
  const JointModel& j = m.joint(joint);
  Pose P = Pose::Identity();
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) P.matrix()(r, k) = parent[3 * k + r];
  Pose C = Pose::Identity();
  C.linear().noalias() = P.linear() * (j.origin.linear() * Eigen::AngleAxisd(q, j.axis).toRotationMatrix());
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) out[3 * k + r] = C.matrix()(r, k);
}

void setRows(SphereObstacle& o, const Mat3& R) {
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) o.rows[3 * k + c] = R(c, k);  // row k of R^T: column k of R
}

SphereObstacle obstacleOf(const Geom& g) {
  SphereObstacle o;
  const Vec3 bc = g.local * g.aabb_center;
  for (int k = 0; k < 3; ++k) o.bound_c[k] = bc[k];
  o.bound_r = g.aabb_half.norm();
  const Vec3 t = g.local.translation();
  auto setCentre = [&](const Vec3& c) {
    for (int k = 0; k < 3; ++k) o.c[k] = c[k];
  };
  if (g.kind == Geom::Kind::Plane) {
    o.kind = SphereObstacle::kHalfSpace;
    o.bounded = false;
    const Vec3 n = g.local.linear() * g.plane_normal;
    setCentre(g.local * Vec3(-g.plane_d * g.plane_normal));
    for (int k = 0; k < 3; ++k) o.rows[k] = n[k];
    return o;
  }
  switch (g.primitive) {
    case Geom::Primitive::Sphere:
      o.kind = SphereObstacle::kSphere;
      setCentre(t);
      o.radius = g.radius;
      break;
    case Geom::Primitive::Capsule: {
      o.kind = SphereObstacle::kCapsule;
      setCentre(t);
      const Vec3 axis = g.local.linear().col(2);
      for (int k = 0; k < 3; ++k) o.rows[k] = axis[k];
      o.radius = g.radius;
      o.half_length = g.half_length;
      break;
    }
    case Geom::Primitive::Box:
      o.kind = SphereObstacle::kBox;
      setCentre(t);
      setRows(o, g.local.linear());
      for (int k = 0; k < 3; ++k) o.half[k] = g.half[k];
      break;
    case Geom::Primitive::Cylinder:
      o.kind = SphereObstacle::kCylinder;
      setCentre(t);
      setRows(o, g.local.linear());
      o.radius = g.radius;
      o.half_length = g.half_length;
      break;
    case Geom::Primitive::None:  // hulls, meshes, cones: their oriented bounding box
      o.kind = SphereObstacle::kBox;
      o.exact = false;
      setCentre(bc);
      setRows(o, g.local.linear());
      for (int k = 0; k < 3; ++k) o.half[k] = g.aabb_half[k];
      break;
  }
  return o;
}

// The world axis-aligned box around an obstacle (half-spaces have none).
void setWorldBox(SphereObstacle& o) {
  if (!o.bounded) return;
  double h[3] = {0, 0, 0};
  switch (o.kind) {
    case SphereObstacle::kSphere:
      h[0] = h[1] = h[2] = o.radius;
      break;
    case SphereObstacle::kCapsule:
      for (int k = 0; k < 3; ++k) h[k] = std::abs(o.rows[k]) * o.half_length + o.radius;
      break;
    case SphereObstacle::kBox:  // local = rows * (p - c): world extent k = sum_j |rows[j][k]| half[j]
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) h[k] += std::abs(o.rows[3 * j + k]) * o.half[j];
      break;
    case SphereObstacle::kCylinder: {
      const double local[3] = {o.radius, o.radius, o.half_length};
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) h[k] += std::abs(o.rows[3 * j + k]) * local[j];
      break;
    }
    case SphereObstacle::kHalfSpace:
      return;
  }
  for (int k = 0; k < 3; ++k) {
    o.box_c[k] = o.c[k];
    o.box_half[k] = h[k] * (1 + 1e-12) + 1e-9;  // rounding: the box must hold the obstacle
  }
}

// Obstacles a node of the tree holds as leaves of its own, unsplit.
constexpr int kLeafGroup = 8;

// Entries of a joint origin the float kernel leaves out (SphereProgram::fsteps).
constexpr double kTinyEntry = 1e-10;

// Appends the tree of `list` (indices into `obs`) to `nodes`: half-spaces first, each a leaf of
// its own; then the bounded obstacles, split at the median of their box centres along the
// widest spread down to groups of at most kLeafGroup, each obstacle a leaf.
void buildObstacleTree(const std::vector<SphereObstacle>& obs, const std::vector<int>& list,
                       std::vector<SphereNode>& nodes) {
  std::vector<int> bounded;
  for (int i : list) {
    if (obs[static_cast<std::size_t>(i)].bounded) {
      bounded.push_back(i);
      continue;
    }
    SphereNode leaf;
    leaf.bounded = false;
    leaf.obstacle = i;
    leaf.skip = static_cast<int>(nodes.size()) + 1;
    nodes.push_back(leaf);
  }
  auto build = [&](auto& self, int* first, int* last) -> void {
    const int at = static_cast<int>(nodes.size());
    nodes.emplace_back();
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    Vec3 clo = lo, chi = hi;  // the centres' spread
    for (int* i = first; i < last; ++i) {
      const SphereObstacle& o = obs[static_cast<std::size_t>(*i)];
      const Vec3 c(o.box_c[0], o.box_c[1], o.box_c[2]), h(o.box_half[0], o.box_half[1], o.box_half[2]);
      lo = lo.cwiseMin(c - h);
      hi = hi.cwiseMax(c + h);
      clo = clo.cwiseMin(c);
      chi = chi.cwiseMax(c);
    }
    SphereNode node;
    if (last - first == 1) {
      const SphereObstacle& o = obs[static_cast<std::size_t>(*first)];
      for (int k = 0; k < 3; ++k) {
        node.c[k] = o.box_c[k];
        node.half[k] = o.box_half[k];
      }
      node.obstacle = *first;
    } else {
      for (int k = 0; k < 3; ++k) {
        node.c[k] = 0.5 * (lo[k] + hi[k]);
        // Rounding: the box must hold its children's.
        node.half[k] = (0.5 * (hi[k] - lo[k])) * (1 + 1e-12) + 1e-9;
      }
      if (last - first <= kLeafGroup) {
        // A few obstacles: their leaves right under this box (fewer tests and branches than
        // splitting further).
        for (int* i = first; i < last; ++i) self(self, i, i + 1);
      } else {
        int axis = 0;
        (chi - clo).maxCoeff(&axis);
        int* mid = first + (last - first) / 2;
        std::nth_element(first, mid, last, [&](int a, int b) {
          const double ca = obs[static_cast<std::size_t>(a)].box_c[axis], cb = obs[static_cast<std::size_t>(b)].box_c[axis];
          return ca < cb || (ca == cb && a < b);
        });
        self(self, first, mid);
        self(self, mid, last);
      }
    }
    node.skip = static_cast<int>(nodes.size());
    nodes[static_cast<std::size_t>(at)] = node;
  };
  if (!bounded.empty()) build(build, bounded.data(), bounded.data() + bounded.size());
}

// The distance from point p to an obstacle's shape (0 inside; half-spaces: signed), in plain
// code.
double obstacleDistance(const SphereObstacle& ob, const Vec3& p) {
  const Vec3 d = p - Vec3(ob.c[0], ob.c[1], ob.c[2]);
  Vec3 l;
  for (int k = 0; k < 3; ++k) l[k] = d.x() * ob.rows[3 * k] + d.y() * ob.rows[3 * k + 1] + d.z() * ob.rows[3 * k + 2];
  switch (ob.kind) {
    case SphereObstacle::kSphere:
      return std::max(d.norm() - ob.radius, 0.0);
    case SphereObstacle::kHalfSpace:
      return l[0];
    case SphereObstacle::kCapsule: {
      const double t = std::clamp(l[0], -ob.half_length, ob.half_length);
      return std::max((d - t * Vec3(ob.rows[0], ob.rows[1], ob.rows[2])).norm() - ob.radius, 0.0);
    }
    case SphereObstacle::kBox:
      return (l.cwiseAbs() - Vec3(ob.half[0], ob.half[1], ob.half[2])).cwiseMax(0.0).norm();
    case SphereObstacle::kCylinder:
    {
      const double er = std::max(std::sqrt(l[0] * l[0] + l[1] * l[1]) - ob.radius, 0.0);
      const double ez = std::max(std::abs(l[2]) - ob.half_length, 0.0);
      return std::sqrt(er * er + ez * ez);
    }
  }
  return 0.0;
}

// A core sphere proves a collision only this much (m) inside the padding: rounding in its
// placement and in the distances is far below it.
constexpr double kProofSlack = 1e-7;

// Per geometry of a link body: the convex hull of a concave mesh, null for other geometry
// (kept per model and link).
using LinkHulls = std::vector<std::unique_ptr<Geom>>;
std::shared_ptr<const LinkHulls> linkHulls(const CollisionWorldImpl& w, const RobotBody& rb) {
  static ModelCache<int, LinkHulls> cache;
  return cache.get(w.model, rb.link, [&] {
    auto out = std::make_shared<LinkHulls>();
    for (int i = rb.first; i < rb.last; ++i) {
      const Geom& g = *w.robot_geoms[static_cast<std::size_t>(i)].geom;
      out->push_back(g.kind == Geom::Kind::Concave ? makeHullOf(g) : nullptr);
    }
    return out;
  });
}

// Rounding in the kernel's products and sums is far below this (m).
constexpr double kRoundingSlack = 1e-9;

}  // namespace

std::unique_ptr<const SphereLayer> SphereLayer::build(const CollisionWorldImpl& w, const SphereModel& spheres,
                                                      SphereKernelInfo kernel) {
  const RobotModel& m = *w.model;
  if (spheres.links.size() != m.links().size()) return nullptr;
  std::unique_ptr<SphereLayer> layer(new SphereLayer());
  SphereLayer& s = *layer;
  s.w_ = &w;
  s.kernel_ = kernel;
  s.pose_kernel_ = kernel.exact_poses ? kernel : bestSphereKernel();
  s.fk_ = std::make_shared<const FkProgram>(m);
  std::vector<std::shared_ptr<const std::vector<CoreSphere>>> cores;  // per robot body, may be null
  for (const RobotBody& rb : w.robot_bodies) {
    const Body& body = w.bodies[static_cast<std::size_t>(rb.body)];
    std::vector<CollisionSphere> own;
    if (!body.attached) {
      own = spheres.links[static_cast<std::size_t>(rb.link)].spheres;
    } else {
      for (int g = rb.first; g < rb.last; ++g) {
        const Geom& geom = *w.robot_geoms[static_cast<std::size_t>(g)].geom;
        if (geom.kind == Geom::Kind::Plane) return nullptr;
        own.push_back({geom.local * geom.aabb_center, geom.aabb_half.norm()});
      }
    }
    if (own.empty()) return nullptr;  // geometry without spheres: nothing to certify with
    // Spheres inside the link's own geometry (core_spheres.h); attached objects have none.
    if (!body.attached) {
      std::vector<const Geom*> geoms;
      for (int g = rb.first; g < rb.last; ++g) geoms.push_back(w.robot_geoms[static_cast<std::size_t>(g)].geom.get());
      cores.push_back(linkCoreSpheres(w.model, rb.link, geoms));
    } else {
      cores.push_back(nullptr);
    }
    s.body_link_.push_back(rb.link);
    s.body_first_.push_back(static_cast<int>(s.sphere_.size() / 4));
    s.body_count_.push_back(static_cast<int>(own.size()));
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const CollisionSphere& sp : own) {
      const double r = sp.radius + kRoundingSlack;
      s.sphere_.insert(s.sphere_.end(), {sp.centre.x(), sp.centre.y(), sp.centre.z(), r});
      lo = lo.cwiseMin(sp.centre - Vec3::Constant(r));
      hi = hi.cwiseMax(sp.centre + Vec3::Constant(r));
    }
    const Vec3 c = 0.5 * (lo + hi);
    double R = 0.0;
    for (const CollisionSphere& sp : own) R = std::max(R, (sp.centre - c).norm() + sp.radius + kRoundingSlack);
    s.body_sphere_.insert(s.body_sphere_.end(), {c.x(), c.y(), c.z(), R + kRoundingSlack});
  }
  // The core spheres as plain data for the kernel's proofs (at most kMaxCoreSpheres per body:
  // the rest prove nothing).
  for (const auto& c : cores) {
    s.core_first_.push_back(static_cast<int>(s.core_data_.size() / 4));
    const std::size_t n = c ? std::min(c->size(), static_cast<std::size_t>(kMaxCoreSpheres)) : 0;
    for (std::size_t i = 0; i < n; ++i)
      s.core_data_.insert(s.core_data_.end(), {(*c)[i].centre.x(), (*c)[i].centre.y(), (*c)[i].centre.z(), (*c)[i].radius});
    s.core_count_.push_back(static_cast<int>(n));
  }
  // World obstacles per robot body, from its world pairs (the ACM already applied).
  for (const GeomRef& g : w.world_geoms) {
    s.obstacles_.push_back(obstacleOf(*g.geom));
    setWorldBox(s.obstacles_.back());
    const SphereObstacle& o = s.obstacles_.back();
    s.extent_ = std::max(s.extent_, o.bounded ? Vec3(o.bound_c[0], o.bound_c[1], o.bound_c[2]).norm() + o.bound_r
                                              : Vec3(o.c[0], o.c[1], o.c[2]).norm());
  }
  for (std::size_t b = 0; b < w.robot_bodies.size(); ++b) {
    s.obs_begin_.push_back(static_cast<int>(s.obs_index_.size()));
    if (!w.options.check_world) continue;
    for (int k = w.world_pairs_begin[b]; k < w.world_pairs_begin[b + 1]; ++k) {
      const WorldBody& wb = w.world_bodies[static_cast<std::size_t>(w.world_pairs[static_cast<std::size_t>(k)].b)];
      for (int g = wb.first; g < wb.last; ++g) s.obs_index_.push_back(g);
    }
    s.octomap_body_.push_back(w.octomap && w.octomap_checked[b] ? 1 : 0);
  }
  s.obs_begin_.push_back(static_cast<int>(s.obs_index_.size()));
  if (!w.options.check_world) s.octomap_body_.assign(w.robot_bodies.size(), 0);
  // Each body's obstacles as a tree of their world boxes (one tree per distinct list).
  std::map<std::vector<int>, std::pair<int, int>> trees;
  for (std::size_t b = 0; b < w.robot_bodies.size(); ++b) {
    std::vector<int> list(s.obs_index_.begin() + s.obs_begin_[b], s.obs_index_.begin() + s.obs_begin_[b + 1]);
    auto [it, added] = trees.try_emplace(list, 0, 0);
    if (added) {
      const int first = static_cast<int>(s.nodes_.size());
      buildObstacleTree(s.obstacles_, list, s.nodes_);
      it->second = {first, static_cast<int>(s.nodes_.size())};
    }
    s.node_first_.push_back(it->second.first);
    s.node_last_.push_back(it->second.second);
  }
  if (w.options.check_self) {
    // Pairs across few joints first (they touch most often: a check stops at its first hit);
    // each link pair with a configuration-space table of its exact geometry (self_table.h):
    // where it clears the pair, the spheres need not (a wrist's neighbouring links have
    // touching spheres almost everywhere, their meshes rarely come close).
    // Concave meshes (a tree of triangles) cost too much per cell: the table tests their convex
    // hulls, which hold them (apart hulls, apart meshes).
    constexpr std::uint64_t kExactKey = 2;  // the links' geometry through testPair (0: the fast path's)
    std::uint64_t sphere_key = 1469598103934665603ull;  // FNV-1a of the spheres
    for (double x : s.sphere_) {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      for (int k = 0; k < 8; ++k) sphere_key = (sphere_key ^ ((bits >> (8 * k)) & 0xff)) * 1099511628211ull;
    }
    sphere_key |= 1;  // never the links' own geometry's key (0) nor the exact one (2)
    s.self_slot_.assign(w.self_pairs.size(), 0);
    for (const int pi : selfPairsNearestFirst(w)) {
      const BodyPair& bp = w.self_pairs[static_cast<std::size_t>(pi)];
      s.self_slot_[static_cast<std::size_t>(pi)] = static_cast<int>(s.pair_a_.size());
      s.pair_a_.push_back(bp.a);
      s.pair_b_.push_back(bp.b);
      const RobotBody& ra = w.robot_bodies[static_cast<std::size_t>(bp.a)];
      const RobotBody& rb = w.robot_bodies[static_cast<std::size_t>(bp.b)];
      std::shared_ptr<const SelfTable> table;
      if (!w.bodies[static_cast<std::size_t>(ra.body)].attached && !w.bodies[static_cast<std::size_t>(rb.body)].attached) {
        auto spheres = [&](int body, std::vector<PrimGeom>& store) {
          for (int i = s.body_first_[static_cast<std::size_t>(body)], e = i + s.body_count_[static_cast<std::size_t>(body)];
               i < e; ++i) {
            PrimGeom g;
            g.kind = 0;
            g.pos = Vec3(s.sphere_[4 * i], s.sphere_[4 * i + 1], s.sphere_[4 * i + 2]);
            g.radius = g.bound = s.sphere_[4 * i + 3];
            g.link = s.body_link_[static_cast<std::size_t>(body)];
            store.push_back(g);
          }
        };
        // A link's geometry as the table tests it, concave meshes through their hulls (made
        // once per model and link: a real UR5's take ~10 ms); false when some geometry has none.
        auto geoms = [&](const RobotBody& body, std::vector<PrimGeom>& store) {
          const auto hulls = linkHulls(w, body);
          s.hulls_.push_back(hulls);  // the tables' directions are tested on them
          for (int i = body.first; i < body.last; ++i) {
            const Geom* original = w.robot_geoms[static_cast<std::size_t>(i)].geom.get();
            const Geom* geom = original->kind == Geom::Kind::Concave ? (*hulls)[static_cast<std::size_t>(i - body.first)].get()
                                                                     : original;
            if (!geom || geom->kind == Geom::Kind::Plane) return false;
            PrimGeom g;
            g.kind = kExactGeometry;
            g.geom = geom;
            g.rot = geom->local.linear();
            g.pos = geom->local * geom->aabb_center;
            g.bound = geom->aabb_half.norm() * (1 + 1e-12) + 1e-9;
            g.link = body.link;
            store.push_back(g);
          }
          return true;
        };
        std::vector<PrimGeom> sa, sb;
        const bool exact = geoms(ra, sa) && geoms(rb, sb);
        if (!exact) {
          sa.clear();
          sb.clear();
          spheres(bp.a, sa);
          spheres(bp.b, sb);
        }
        std::vector<const PrimGeom*> ga, gb;
        for (const PrimGeom& g : sa) ga.push_back(&g);
        for (const PrimGeom& g : sb) gb.push_back(&g);
        table = selfTable(w, ra.link, rb.link, ga, gb, w.options.padding, exact ? kExactKey : sphere_key);
        if (table && exact && !table->axis.empty() && sa.size() == 1 && sb.size() == 1)
          s.axis_pairs_.push_back({static_cast<int>(s.pair_a_.size()) - 1, sa[0].geom, sb[0].geom, ra.link, rb.link});
      }
      s.tables_.push_back(table);
      SphereTable t;
      if (table) {
        t.naxes = static_cast<int>(table->axes.size());
        for (int i = 0; i < t.naxes; ++i) {
          const SelfTable::Axis& a = table->axes[static_cast<std::size_t>(i)];
          t.variable[i] = a.variable;
          t.lo[i] = a.lo;
          t.inv_width[i] = a.inv_width;
          t.cells[i] = a.cells;
          t.stride[i] = a.stride;
          t.wraps[i] = a.wraps;
        }
        t.wrap = &SelfTable::wrapAngle;
        t.safe = table->safe.data() + static_cast<std::size_t>(table->geom_pairs * table->words);
      }
      s.table_data_.push_back(t);
    }
    for (std::size_t k = 0; k < s.tables_.size(); ++k)
      s.table_ptr_.push_back(s.tables_[k] ? &s.table_data_[k] : nullptr);
  }
  for (int link : s.body_link_) {
    std::vector<int> vars;
    for (int l = link; l > 0; l = m.link(l).parent_link) {
      const JointModel& j = m.joint(m.link(l).parent_joint);
      if (j.variable < 0) continue;
      vars.push_back(j.mimic_source >= 0 ? m.joint(j.mimic_source).variable : j.variable);
    }
    std::reverse(vars.begin(), vars.end());  // from the root: the first to differ is found first
    std::uint64_t mask = 0;
    for (int v : vars) mask |= v < 64 ? std::uint64_t{1} << v : 0;
    s.path_mask_.push_back(mask);
    s.path_vars_.push_back(std::move(vars));
  }
  for (const JointModel& j : m.joints())
    if (j.variable >= 0 && j.mimic_source >= 0) {
      s.mimic_var_.push_back(j.variable);
      s.mimic_src_.push_back(m.joint(j.mimic_source).variable);
      s.mimic_mul_.push_back(j.mimic_multiplier);
      s.mimic_off_.push_back(j.mimic_offset);
    }

  s.robot_body_.assign(w.bodies.size(), -1);
  for (std::size_t b = 0; b < w.robot_bodies.size(); ++b)
    s.robot_body_[static_cast<std::size_t>(w.robot_bodies[b].body)] = static_cast<int>(b);
  // How far from the root any point of a body can be: the joints' offsets, the prismatic
  // joints' travel, the farthest sphere (the float kernel's rounding margin scales with it).
  for (const JointModel& j : m.joints()) s.extent_robot_ += j.origin.translation().norm();
  for (std::size_t i = 0; i < s.fk_->steps.size(); ++i)
    if (s.fk_->steps[i].kind == FkProgram::kPrismatic) s.slides_.push_back(s.fk_->values[i]);
  double farthest = 0.0;
  for (std::size_t b = 0; b < s.body_link_.size(); ++b)
    farthest = std::max(farthest, Vec3(s.body_sphere_[4 * b], s.body_sphere_[4 * b + 1], s.body_sphere_[4 * b + 2]).norm() +
                                      s.body_sphere_[4 * b + 3]);
  s.extent_robot_ += farthest;
  // The float kernel's copies of the data it reads.
  for (SphereObstacle& o : s.obstacles_) o.mirrorFloats();
  for (SphereNode& n : s.nodes_) n.mirrorFloats();
  s.fsphere_.assign(s.sphere_.begin(), s.sphere_.end());
  s.fbody_sphere_.assign(s.body_sphere_.begin(), s.body_sphere_.end());
  s.fcore_.assign(s.core_data_.begin(), s.core_data_.end());
  s.fsteps_ = s.fk_->steps;
  auto prune = [](int& count, int* rows, double* values) {  // the entries of at least kTinyEntry
    int kept = 0;
    for (int e = 0; e < count; ++e)
      if (std::abs(values[e]) >= kTinyEntry) {
        rows[kept] = rows[e];
        values[kept++] = values[e];
      }
    count = kept;
  };
  for (FkProgram::Step& st : s.fsteps_) {
    for (int c = 0; c < 3; ++c) prune(st.count[c], st.row[c], st.value[c]);
    prune(st.tcount, st.trow, st.tvalue);
  }
  SphereProgram& p = s.program_;
  const FkProgram& fk = *s.fk_;
  p.steps = fk.steps.data();
  p.fsteps = s.fsteps_.data();
  p.values = fk.values.data();
  p.revolute = fk.revolute.data();
  p.sign = fk.sign.data();
  p.nsteps = static_cast<int>(fk.steps.size());
  p.turning = static_cast<int>(fk.revolute.size());
  p.nlinks = static_cast<int>(m.links().size());
  p.off_axis = &offAxisRotation;
  p.model = &m;
  p.nbodies = static_cast<int>(s.body_link_.size());
  p.body_link = s.body_link_.data();
  p.body_first = s.body_first_.data();
  p.body_count = s.body_count_.data();
  p.body_sphere = s.body_sphere_.data();
  p.sphere = s.sphere_.data();
  p.fbody_sphere = s.fbody_sphere_.data();
  p.fsphere = s.fsphere_.data();
  p.nspheres = static_cast<int>(s.sphere_.size() / 4);
  p.pad = w.options.padding;
  p.lazy_centres = !w.octomap;  // octomapFree reads every centre after the kernel
  p.obstacles = s.obstacles_.data();
  p.core_first = s.core_first_.data();
  p.core_count = s.core_count_.data();
  p.core = s.core_data_.data();
  p.fcore = s.fcore_.data();
  p.proof_slack = kProofSlack;
  p.nodes = s.nodes_.data();
  p.node_first = s.node_first_.data();
  p.node_last = s.node_last_.data();
  p.npairs = static_cast<int>(s.pair_a_.size());
  p.pair_a = s.pair_a_.data();
  p.pair_b = s.pair_b_.data();
  p.pair_table = s.table_ptr_.data();
  return layer;
}

namespace {
bool sameBits(const Pose& a, const Pose& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 16) == 0; }
bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
}  // namespace

void SphereLayer::remember(SphereReference& ref, const double* q, const Pose& root) const {
  if (ref.set && sameBits(ref.root, root)) return;
  ref.set = true;
  ref.root = root;
  ref.q.assign(q, q + w_->model->variableCount());
  ref.settled.assign(static_cast<std::size_t>(program_.nbodies), 0);
}

void SphereLayer::initHits(SphereHits& hits) const {
  hits.kernel.assign(static_cast<std::size_t>(program_.npairs + program_.nbodies), 0);
  hits.octomap.assign(static_cast<std::size_t>(program_.nbodies), 0);
}

template <class LinkPose>
bool SphereLayer::clearAlong(SphereHits& hits, int j, const double* q, const LinkPose& link_pose,
                             double threshold) const {
  const std::uint32_t bit = 1u << j;
  for (const AxisPair& ap : axis_pairs_) {
    std::uint32_t& word = hits.kernel[static_cast<std::size_t>(ap.pair)];
    if (!(word & bit)) continue;
    const SelfTable& t = *tables_[static_cast<std::size_t>(ap.pair)];
    const int cell = t.cell(q);
    if (cell < 0) continue;
    const float* a = t.axis.data() + 3 * static_cast<std::size_t>(cell);
    if (a[0] == 0.0f && a[1] == 0.0f && a[2] == 0.0f) continue;
    const Pose A = link_pose(ap.link_a);
    const Pose B = link_pose(ap.link_b);
    const Vec3 n = A.linear() * Vec3(a[0], a[1], a[2]);
    if (apartAlong(*ap.a, toBt(A * ap.a->local), *ap.b, toBt(B * ap.b->local), n, threshold)) word &= ~bit;
  }
  for (std::uint32_t w : hits.kernel)
    if (w & bit) return false;
  for (std::uint32_t w : hits.octomap)
    if (w & bit) return false;
  return true;
}

bool SphereLayer::clearAlongAxes(SphereHits& hits, int j, const KinematicState& state) const {
  return clearAlong(hits, j, state.positions().data(), [&](int link) -> const Pose& { return state.linkPose(link); },
                    program_.pad);
}

bool SphereLayer::clearAlongAxesNear(SphereHits& hits, int j, const double* q, const double* scratch,
                                     SphereKernelInfo kernel, double margin) const {
  if (axis_pairs_.empty()) return false;
  // Both geometries' points are off by what the margin covers for the spheres' centres (the
  // spheres hold them); twice that more apart is apart at forwardKinematics' poses too.
  return clearAlong(hits, j, q, [&](int link) { return pose(scratch, kernel, j, link); }, program_.pad + 2 * margin);
}

bool SphereLayer::apartBySpheres(const KinematicState& state, int body_a, int body_b, const Geom& a,
                                 const btTransform& ta, const Geom& b, const btTransform& tb) const {
  if (a.kind != Geom::Kind::Convex || b.kind != Geom::Kind::Convex) return false;
  const int ra = robot_body_[static_cast<std::size_t>(body_a)];
  const int rb = body_b >= 0 && static_cast<std::size_t>(body_b) < robot_body_.size() ? robot_body_[static_cast<std::size_t>(body_b)] : -1;
  if (ra < 0) return false;
  auto centre = [&](int body, int i) {
    return state.linkPose(body_link_[static_cast<std::size_t>(body)]) * Vec3(sphere_[4 * i], sphere_[4 * i + 1], sphere_[4 * i + 2]);
  };
  const int first = body_first_[static_cast<std::size_t>(ra)], last = first + body_count_[static_cast<std::size_t>(ra)];
  double best = std::numeric_limits<double>::infinity();
  Vec3 direction = Vec3::Zero();
  if (rb >= 0) {  // a robot body: the nearest pair of spheres
    const int fb = body_first_[static_cast<std::size_t>(rb)], lb = fb + body_count_[static_cast<std::size_t>(rb)];
    // b's centres placed once (bodies of more spheres than this place them per pair).
    constexpr int kPlacedOnce = 64;
    Vec3 placed[kPlacedOnce];
    const bool once = lb - fb <= kPlacedOnce;
    if (once)
      for (int k = fb; k < lb; ++k) placed[k - fb] = centre(rb, k);
    for (int i = first; i < last; ++i) {
      const Vec3 ci = centre(ra, i);
      for (int k = fb; k < lb; ++k) {
        const Vec3 ck = once ? placed[k - fb] : centre(rb, k);
        const double gap = (ck - ci).norm() - sphere_[4 * i + 3] - sphere_[4 * k + 3];
        if (gap < best) {
          best = gap;
          direction = ck - ci;
        }
      }
    }
  } else {  // a world geometry: the nearest point of its bounding box to each sphere
    Mat3 axes;
    for (int k = 0; k < 3; ++k) axes.col(k) = fromBt(tb.getBasis().getColumn(k));
    const Vec3 box_centre = fromBt(tb(toBt(b.aabb_center)));
    for (int i = first; i < last; ++i) {
      const Vec3 c = centre(ra, i);
      const Vec3 local = axes.transpose() * (c - box_centre);
      const Vec3 nearest = box_centre + axes * local.cwiseMax(-b.aabb_half).cwiseMin(b.aabb_half);
      const Vec3 d = nearest - c;
      const double gap = d.norm() - sphere_[4 * i + 3];
      if (gap < best && d.squaredNorm() > 0) {
        best = gap;
        direction = d;
      }
    }
  }
  if (!(direction.squaredNorm() > 0)) return false;
  return apartAlong(a, ta, b, tb, direction, program_.pad);
}

PairFilter SphereLayer::filter(const SphereHits& hits, int j) const {
  PairFilter f;
  f.kernel = hits.kernel.data();
  f.octomap = hits.octomap.data();
  f.self_slot = self_slot_.data();
  f.npairs = program_.npairs;
  f.bit = 1u << j;
  return f;
}

std::uint32_t SphereLayer::certifyWith(SphereKernelInfo kernel, const double* const* q, int count, const Pose& root,
                                       double* scratch, bool stop_early, SphereReference* ref,
                                       SphereHits* hits, std::uint32_t* proved, std::uint32_t proof_stop) const {
  double r[12];
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) r[3 * k + i] = root.matrix()(i, k);
  for (int i = 0; i < 3; ++i) r[9 + i] = root.translation()[i];
  const std::uint32_t* settled = nullptr;
  const bool at_reference = ref && ref->set && sameBits(ref->root, root);
  if (at_reference && w_->model->variableCount() <= 64) {
    // Per lane, the variables that differ from the reference; a body is settled when none of
    // those its pose depends on does.
    std::uint64_t differ[kMaxSphereLanes] = {};
    const std::size_t n = w_->model->variableCount();
    for (int j = 0; j < count; ++j)
      for (std::size_t v = 0; v < n; ++v)
        differ[j] |= sameBits(q[j][v], ref->q[v]) ? 0 : std::uint64_t{1} << v;
    for (std::size_t b = 0; b < path_mask_.size(); ++b) {
      std::uint32_t bits = 0;
      for (int j = 0; j < count; ++j) bits |= (differ[j] & path_mask_[b]) == 0 ? 1u << j : 0u;
      ref->settled[b] = bits;
    }
    settled = ref->settled.data();
  } else if (at_reference) {
    for (std::size_t b = 0; b < path_vars_.size(); ++b) {
      std::uint32_t bits = 0;
      for (int j = 0; j < count; ++j) {
        bool same = true;
        for (int v : path_vars_[b]) same = same && sameBits(q[j][v], ref->q[static_cast<std::size_t>(v)]);
        bits |= same ? 1u << j : 0u;
      }
      ref->settled[b] = bits;
    }
    settled = ref->settled.data();
  }
  const double margin = kernel.exact_poses ? 0.0 : roundingMargin(root, q, count);
  std::uint32_t mask =
      kernel.run(program_, q, count, r, scratch, stop_early, settled, hits ? hits->kernel.data() : nullptr, proved,
                 proof_stop, margin);
  if (hits) std::fill(hits->octomap.begin(), hits->octomap.end(), 0u);
  if (proved && (*proved & proof_stop)) return 0;
  if (w_->octomap && (mask || hits))
    for (int j = 0; j < count; ++j)
      if (((mask >> j & 1u) || hits) && !octomapFree(scratch, kernel, margin, j, hits)) mask &= ~(1u << j);
  return mask;
}

double SphereLayer::roundingMargin(const Pose& root, const double* const* q, int count) const {
  // Single precision rounds at 6e-8 of a value; forward kinematics through a dozen joints, the
  // centres and the distances lose a few hundred times that, relative to the largest
  // coordinate involved: the root's, the robot's reach (its prismatic joints' travel as the
  // states have it) and the obstacles'. This margin is several times what the float kernel
  // was measured to lose (tests/unit/collision/sphere_layer_test.cpp) and stays tiny beside
  // the spheres' slack.
  double reach = extent_robot_ + extent_;
  for (const FkProgram::Value& v : slides_) {
    double most = 0.0;
    for (int j = 0; j < count; ++j) {
      const double x = v.source >= 0 ? v.multiplier * q[j][v.source] + v.offset : v.variable >= 0 ? q[j][v.variable] : 0.0;
      most = std::max(most, std::abs(x));
    }
    reach += most;
  }
  const double margin = 2e-5 + 4e-6 * (root.translation().norm() + reach);
  return std::isfinite(margin) ? margin : std::numeric_limits<double>::infinity();
}

std::uint32_t SphereLayer::certify(const double* const* q, int count, const Pose& root, double* scratch,
                                   SphereReference* ref, SphereHits* hits, std::uint32_t* proved,
                                   std::uint32_t proof_stop) const {
  return certifyWith(kernelFor(count), q, count, root, scratch, true, ref, hits, proved, proof_stop);
}

bool SphereLayer::octomapFree(const double* scratch, SphereKernelInfo kernel, double margin, int j,
                              SphereHits* hits) const {
  const VoxelMap& map = *w_->octomap;
  const std::size_t lanes = static_cast<std::size_t>(kernel.lanes);
  const std::size_t at = program_.centresOffset() * lanes;
  const float* fcentres = reinterpret_cast<const float*>(scratch) + at;  // the float kernel's
  auto coordinate = [&](std::size_t k) {
    return kernel.exact_poses ? scratch[at + k * lanes + static_cast<std::size_t>(j)]
                              : static_cast<double>(fcentres[k * lanes + static_cast<std::size_t>(j)]);
  };
  bool free = true;
  for (int b = 0; b < program_.nbodies; ++b) {
    if (!octomap_body_[static_cast<std::size_t>(b)]) continue;
    for (int i = body_first_[static_cast<std::size_t>(b)], e = i + body_count_[static_cast<std::size_t>(b)]; i < e;
         ++i) {
      const std::size_t k = 3 * static_cast<std::size_t>(i);
      const Vec3 c(coordinate(k), coordinate(k + 1), coordinate(k + 2));
      if (map.reaches(map.toMap(c), sphere_[static_cast<std::size_t>(4 * i + 3)] + program_.pad + margin)) {
        if (!hits) return false;
        hits->octomap[static_cast<std::size_t>(b)] |= 1u << j;
        free = false;
        break;
      }
    }
  }
  return free;
}

std::vector<std::string> SphereLayer::blockers(const KinematicState& state, const SphereReference* ref) const {
  std::vector<std::string> out;
  const double* q = state.positions().data();
  std::vector<double> scratch(program_.scratchDoubles(1));
  SphereReference copy;
  if (ref) copy = *ref;
  certifyWith(sphereKernelScalar(), &q, 1, state.rootPose(), scratch.data(), false, ref ? &copy : nullptr);
  // The centres from the link poses (the kernel may have placed only some).
  std::vector<Vec3> centres(static_cast<std::size_t>(program_.nspheres));
  for (int b = 0; b < program_.nbodies; ++b) {
    const Pose P = pose(scratch.data(), 1, 0, body_link_[static_cast<std::size_t>(b)]);
    for (int i = body_first_[b]; i < body_first_[b] + body_count_[b]; ++i)
      centres[static_cast<std::size_t>(i)] = P * Vec3(sphere_[4 * i], sphere_[4 * i + 1], sphere_[4 * i + 2]);
  }
  auto centre = [&](int i) { return centres[static_cast<std::size_t>(i)]; };
  auto settled = [&](int b) { return ref && copy.set && !copy.settled.empty() && (copy.settled[b] & 1u); };
  auto name = [&](int b) { return w_->bodies[static_cast<std::size_t>(w_->robot_bodies[static_cast<std::size_t>(b)].body)].name; };
  for (int k = 0; k < program_.npairs; ++k) {
    const int a = pair_a_[static_cast<std::size_t>(k)], b = pair_b_[static_cast<std::size_t>(k)];
    if (settled(a) && settled(b)) continue;
    if (table_ptr_[static_cast<std::size_t>(k)]) {
      const SphereTable& t = *table_ptr_[static_cast<std::size_t>(k)];
      int c = 0;
      bool inside = true;
      for (int i = 0; i < t.naxes && inside; ++i) {
        double v = q[t.variable[i]];
        if (t.wraps[i]) v = t.wrap(v);
        const double x = (v - t.lo[i]) * t.inv_width[i];
        if (!(x >= 0.0) || x >= t.cells[i]) inside = false;
        else c += static_cast<int>(x) * t.stride[i];
      }
      if (inside && ((t.safe[c >> 6] >> (c & 63)) & 1u)) continue;
    }
    bool hit = false;
    for (int i = body_first_[a]; i < body_first_[a] + body_count_[a] && !hit; ++i)
      for (int j = body_first_[b]; j < body_first_[b] + body_count_[b] && !hit; ++j)
        hit = (centre(i) - centre(j)).norm() <= sphere_[4 * i + 3] + sphere_[4 * j + 3] + program_.pad;
    if (hit) out.push_back(name(a) + " - " + name(b));
  }
  for (int b = 0; b < program_.nbodies; ++b) {
    if (settled(b)) continue;
    for (int n = obs_begin_[b]; n < obs_begin_[b + 1]; ++n) {
      const int o = obs_index_[static_cast<std::size_t>(n)];
      const std::string& obj = w_->bodies[static_cast<std::size_t>(w_->world_geoms[static_cast<std::size_t>(o)].body)].name;
      bool hit = false;
      for (int i = body_first_[b]; i < body_first_[b] + body_count_[b] && !hit; ++i) {
        // The exact distance from the sphere's centre to the obstacle's shape, in plain code.
        const SphereObstacle& ob = obstacles_[static_cast<std::size_t>(o)];
        hit = obstacleDistance(ob, centre(i)) <= sphere_[4 * i + 3] + program_.pad;
      }
      if (hit) out.push_back(name(b) + " - " + obj);
    }
  }
  return out;
}

namespace {
// Link `link`'s pose in lane j of a scratch of `lanes` lanes holding values of type T (the
// float kernel's: floats).
template <class T>
Pose lanePose(const T* scratch, std::size_t poses_offset, int lanes, int j, int link) {
  const T* P = scratch + (poses_offset + 12 * static_cast<std::size_t>(link)) * static_cast<std::size_t>(lanes);
  Pose out = Pose::Identity();
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) out.matrix()(r, k) = P[(3 * k + r) * lanes + j];
  for (int r = 0; r < 3; ++r) out.matrix()(r, 3) = P[(9 + r) * lanes + j];
  return out;
}
}  // namespace

Pose SphereLayer::pose(const double* scratch, SphereKernelInfo kernel, int j, int link) const {
  if (kernel.exact_poses) return pose(scratch, kernel.lanes, j, link);
  return lanePose(reinterpret_cast<const float*>(scratch), program_.posesOffset(), kernel.lanes, j, link);
}

Pose SphereLayer::pose(const double* scratch, int lanes, int j, int link) const {
  return lanePose(scratch, program_.posesOffset(), lanes, j, link);
}

void SphereLayer::writePoses(const double* scratch, int lanes, int j, KinematicState& state) const {
  for (std::size_t k = 0; k < mimic_var_.size(); ++k)
    state.positions_[mimic_var_[k]] = mimic_mul_[k] * state.positions_[mimic_src_[k]] + mimic_off_[k];
  for (int l = 0; l < program_.nlinks; ++l) state.link_poses_[static_cast<std::size_t>(l)] = pose(scratch, lanes, j, l);
}

}  // namespace mbm::detail
