#include <mbm/collision.h>
#include <mbm/error.h>
#include <mbm/log.h>

#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace mbm {

using detail::Geom;

/// A body: a robot link, an attached object (moves with a link) or a world object.
struct Body {
  std::string name;
  int link = -1;  // robot link it moves with; -1 for world objects
  bool attached = false;
  std::vector<std::string> touch_links;  // attached objects only
};

struct GeomRef {
  std::unique_ptr<Geom> geom;
  int body = -1;
};

/// An oriented bounding box: the shape's local bounds, posed in the world.
struct Obb {
  Vec3 center = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
  Vec3 half = Vec3::Zero();
};

struct GeomPair {
  int a = -1;  // robot geometry index
  int b = -1;  // robot geometry (self pairs) or world geometry index
};

class CollisionWorldImpl {
 public:
  RobotModelPtr model;
  CollisionOptions options;
  std::vector<Body> bodies;
  std::vector<GeomRef> robot_geoms;  // poses relative to their link
  std::vector<GeomRef> world_geoms;  // poses in the world
  std::vector<btTransform> world_transforms;
  std::vector<Vec3> world_lo, world_hi;  // world bounds (planes: infinite)
  std::vector<Obb> world_obb;            // oriented bounds (planes: unused)
  std::vector<GeomPair> self_pairs;
  std::vector<GeomPair> world_pairs;
};

namespace {

// A cylinder with a sphere of its radius centred on each end cap is a capsule.
bool isCapsulePattern(const LinkGeometry& cyl, const LinkGeometry& s1, const LinkGeometry& s2) {
  if (cyl.shape.type != Shape::Type::Cylinder || s1.shape.type != Shape::Type::Sphere ||
      s2.shape.type != Shape::Type::Sphere)
    return false;
  const double h = cyl.shape.dimensions[0], r = cyl.shape.dimensions[1];
  const double tol = 1e-6;
  if (std::abs(s1.shape.dimensions[0] - r) > tol || std::abs(s2.shape.dimensions[0] - r) > tol)
    return false;
  const Vec3 top = cyl.origin * Vec3(0, 0, h / 2), bottom = cyl.origin * Vec3(0, 0, -h / 2);
  const Vec3 c1 = s1.origin.translation(), c2 = s2.origin.translation();
  return ((c1 - top).norm() < tol && (c2 - bottom).norm() < tol) ||
         ((c1 - bottom).norm() < tol && (c2 - top).norm() < tol);
}

void addLinkGeoms(CollisionWorldImpl& w, int body, const std::vector<LinkGeometry>& geoms) {
  std::vector<bool> used(geoms.size(), false);
  // Fuse capsule patterns first.
  for (std::size_t i = 0; i < geoms.size(); ++i) {
    if (geoms[i].shape.type != Shape::Type::Cylinder) continue;
    for (std::size_t j = 0; j < geoms.size() && !used[i]; ++j) {
      if (used[j] || j == i || geoms[j].shape.type != Shape::Type::Sphere) continue;
      for (std::size_t k = j + 1; k < geoms.size(); ++k) {
        if (used[k] || k == i || !isCapsulePattern(geoms[i], geoms[j], geoms[k])) continue;
        used[i] = used[j] = used[k] = true;
        w.robot_geoms.push_back({detail::makeCapsule(geoms[i].shape.dimensions[1],
                                                     geoms[i].shape.dimensions[0], geoms[i].origin),
                                 body});
        break;
      }
    }
  }
  for (std::size_t i = 0; i < geoms.size(); ++i)
    if (!used[i]) w.robot_geoms.push_back({detail::makeGeom(geoms[i].shape, geoms[i].origin), body});
}

void addObjectGeoms(std::vector<GeomRef>& out, int body, const CollisionObject& o, const Pose& frame) {
  for (std::size_t i = 0; i < o.shapes.size(); ++i) {
    const Pose p = frame * o.pose * (i < o.shape_poses.size() ? o.shape_poses[i] : Pose::Identity());
    out.push_back({detail::makeGeom(o.shapes[i], p), body});
  }
}

// The pose of a frame named in a scene: world, a robot link (at the scene's state), or a
// fixed frame transform.
Pose framePose(const std::string& frame, const RobotModel& model, const KinematicState& state,
               const PlanningScene& scene) {
  if (frame.empty() || frame == "world" || frame == model.virtualJoint().parent_frame) return Pose::Identity();
  const int link = model.linkIndex(frame);
  if (link >= 0) return state.linkPose(link);
  for (const auto& f : scene.fixed_frame_transforms)
    if (f.child_frame == frame && f.child_frame != "world") return f.transform;
  // Unknown frames (the original's configs say base_link for the world) are the world.
  return Pose::Identity();
}

}  // namespace

std::shared_ptr<const CollisionWorld> CollisionWorld::create(RobotModelPtr model,
                                                             const PlanningScene& scene,
                                                             const CollisionOptions& options) {
  MBM_ASSERT(model != nullptr);
  std::shared_ptr<CollisionWorld> world(new CollisionWorld());
  world->impl_ = std::make_unique<CollisionWorldImpl>();
  CollisionWorldImpl& w = *world->impl_;
  w.model = model;
  w.options = options;
  const RobotModel& m = *model;

  KinematicState state(model);
  if (!scene.robot_state.empty()) state.apply(scene.robot_state, "scene robot_state");
  forwardKinematics(m, state);

  for (std::size_t l = 0; l < m.links().size(); ++l) {
    const LinkModel& link = m.links()[l];
    if (link.collision.empty()) continue;
    w.bodies.push_back({link.name, static_cast<int>(l), false, {}});
    addLinkGeoms(w, static_cast<int>(w.bodies.size()) - 1, link.collision);
  }
  for (const auto& a : scene.robot_state.attached) {
    const int link = m.linkIndex(a.link_name);
    if (link < 0)
      throw InputError("scene", "robot_state.attached_collision_objects",
                       "object '" + a.object.id + "' is attached to unknown link '" + a.link_name + "'");
    w.bodies.push_back({a.object.id, link, true, a.touch_links});
    // Shapes are given relative to the object's frame; convert to the link frame.
    const std::string& frame = a.object.frame_id;
    const Pose frame_in_link = (frame.empty() || frame == a.link_name)
                                   ? Pose::Identity()
                                   : state.linkPose(link).inverse() * framePose(frame, m, state, scene);
    addObjectGeoms(w.robot_geoms, static_cast<int>(w.bodies.size()) - 1, a.object, frame_in_link);
  }
  for (const auto& o : scene.objects) {
    w.bodies.push_back({o.id, -1, false, {}});
    addObjectGeoms(w.world_geoms, static_cast<int>(w.bodies.size()) - 1, o,
                   framePose(o.frame_id, m, state, scene));
  }
  for (const auto& g : w.world_geoms) {
    w.world_transforms.push_back(detail::toBt(g.geom->local));
    w.world_obb.push_back({g.geom->local * g.geom->aabb_center, g.geom->local.linear(), g.geom->aabb_half});
    if (g.geom->kind == Geom::Kind::Plane) {
      const double inf = std::numeric_limits<double>::infinity();
      w.world_lo.emplace_back(-inf, -inf, -inf);
      w.world_hi.emplace_back(inf, inf, inf);
      continue;
    }
    const Mat3 R = g.geom->local.linear();
    const Vec3 c = g.geom->local * g.geom->aabb_center;
    const Vec3 h = R.cwiseAbs() * g.geom->aabb_half;
    w.world_lo.push_back(c - h);
    w.world_hi.push_back(c + h);
  }

  // Which body pairs are tested: the scene's ACM decides where it names both, then the SRDF.
  auto allowed = [&](const Body& a, const Body& b) {
    if (auto v = scene.acm.allowed(a.name, b.name)) return *v;
    if (a.link >= 0 && b.link >= 0 && !a.attached && !b.attached)
      return m.collisionDisabled(a.link, b.link);
    return false;
  };
  auto touches = [&](const Body& att, const Body& other) {
    if (other.link == att.link && !other.attached) return true;  // its own link
    return std::find(att.touch_links.begin(), att.touch_links.end(), other.name) != att.touch_links.end();
  };
  for (std::size_t i = 0; i < w.robot_geoms.size(); ++i) {
    const Body& bi = w.bodies[static_cast<std::size_t>(w.robot_geoms[i].body)];
    for (std::size_t j = i + 1; j < w.robot_geoms.size(); ++j) {
      const Body& bj = w.bodies[static_cast<std::size_t>(w.robot_geoms[j].body)];
      if (w.robot_geoms[i].body == w.robot_geoms[j].body) continue;
      if (bi.attached && bj.attached && bi.link == bj.link) continue;
      if ((bi.attached && touches(bi, bj)) || (bj.attached && touches(bj, bi))) continue;
      if (allowed(bi, bj)) continue;
      w.self_pairs.push_back({static_cast<int>(i), static_cast<int>(j)});
    }
    for (std::size_t j = 0; j < w.world_geoms.size(); ++j) {
      const Body& bj = w.bodies[static_cast<std::size_t>(w.world_geoms[j].body)];
      if (auto v = scene.acm.allowed(bi.name, bj.name); v && *v) continue;
      w.world_pairs.push_back({static_cast<int>(i), static_cast<int>(j)});
    }
  }
  return world;
}

CollisionWorld::~CollisionWorld() = default;
const RobotModel& CollisionWorld::model() const { return *impl_->model; }
const RobotModelPtr& CollisionWorld::modelPtr() const { return impl_->model; }
const CollisionOptions& CollisionWorld::options() const { return impl_->options; }
std::size_t CollisionWorld::selfPairCount() const { return impl_->self_pairs.size(); }
std::size_t CollisionWorld::worldPairCount() const { return impl_->world_pairs.size(); }

std::vector<std::string> CollisionWorld::describeShapes() const {
  std::map<std::string, std::string> per_body;
  std::vector<std::string> order;
  for (const auto& g : impl_->robot_geoms) {
    const std::string& name = impl_->bodies[static_cast<std::size_t>(g.body)].name;
    if (!per_body.count(name)) order.push_back(name);
    std::string& s = per_body[name];
    s += (s.empty() ? "" : ", ") + g.geom->description;
  }
  std::vector<std::string> out;
  for (const auto& n : order) out.push_back(n + ": " + per_body[n]);
  return out;
}

// ---------------------------------------------------------------------------------------------

struct CollisionContext::Scratch {
  std::vector<btTransform> transforms;  // per robot geometry, world frame
  std::vector<Vec3> lo, hi;             // per robot geometry, world bounds
  std::vector<Obb> obb;                 // per robot geometry, oriented bounds
};

CollisionContext::CollisionContext(CollisionWorldPtr world)
    : world_(std::move(world)), scratch_(std::make_unique<Scratch>()) {
  const std::size_t n = world_->impl().robot_geoms.size();
  scratch_->transforms.resize(n);
  scratch_->lo.resize(n);
  scratch_->hi.resize(n);
  scratch_->obb.resize(n);
}

CollisionContext::~CollisionContext() = default;
CollisionContext::CollisionContext(CollisionContext&&) noexcept = default;

namespace {

void updateRobotGeoms(const CollisionWorldImpl& w, const KinematicState& state,
                      CollisionContext::Scratch& s, double pad) {
  for (std::size_t i = 0; i < w.robot_geoms.size(); ++i) {
    const Geom& g = *w.robot_geoms[i].geom;
    const int link = w.bodies[static_cast<std::size_t>(w.robot_geoms[i].body)].link;
    const Pose p = state.linkPose(link) * g.local;
    s.transforms[i] = detail::toBt(p);
    const Vec3 c = p * g.aabb_center;
    const Vec3 h = p.linear().cwiseAbs() * g.aabb_half + Vec3::Constant(pad);
    s.lo[i] = c - h;
    s.hi[i] = c + h;
    s.obb[i].center = c;
    s.obb[i].axes = p.linear();
    s.obb[i].half = g.aabb_half + Vec3::Constant(pad);
  }
}

// Separating-axis test of two oriented boxes (Gottschalk et al., OBBTree): false when some
// axis separates them.
bool obbOverlap(const Obb& a, const Obb& b) {
  const Mat3 R = a.axes.transpose() * b.axes;
  const Vec3 t = a.axes.transpose() * (b.center - a.center);
  const Mat3 AR = R.cwiseAbs() + Mat3::Constant(1e-12);
  const Vec3& ha = a.half;
  const Vec3& hb = b.half;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ha[i] + hb.dot(AR.row(i))) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > ha.dot(AR.col(j)) + hb[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * AR(i2, j) + ha[i2] * AR(i1, j);
      const double rb = hb[j1] * AR(i, j2) + hb[j2] * AR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

inline bool overlap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
  return alo.x() <= bhi.x() && blo.x() <= ahi.x() && alo.y() <= bhi.y() && blo.y() <= ahi.y() &&
         alo.z() <= bhi.z() && blo.z() <= ahi.z();
}

}  // namespace

bool CollisionContext::isValid(KinematicState& state) {
  forwardKinematics(state.model(), state);
  return !inCollision(state);
}

bool CollisionContext::inCollision(const KinematicState& state) {
  ++checks_;
  const CollisionWorldImpl& w = world_->impl();
  Scratch& s = *scratch_;
  const double pad = w.options.padding;
  updateRobotGeoms(w, state, s, pad);
  if (w.options.check_world) {
    for (const GeomPair& p : w.world_pairs) {
      const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
      if (!overlap(s.lo[a], s.hi[a], w.world_lo[b], w.world_hi[b])) continue;
      if (w.world_geoms[b].geom->kind != Geom::Kind::Plane && !obbOverlap(s.obb[a], w.world_obb[b])) continue;
      if (detail::testPair(*w.robot_geoms[a].geom, s.transforms[a], *w.world_geoms[b].geom,
                           w.world_transforms[b], pad, false)
              .hit)
        return true;
    }
  }
  if (w.options.check_self) {
    for (const GeomPair& p : w.self_pairs) {
      const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
      if (!overlap(s.lo[a], s.hi[a], s.lo[b], s.hi[b])) continue;
      if (!obbOverlap(s.obb[a], s.obb[b])) continue;
      if (detail::testPair(*w.robot_geoms[a].geom, s.transforms[a], *w.robot_geoms[b].geom,
                           s.transforms[b], pad, false)
              .hit)
        return true;
    }
  }
  return false;
}

std::size_t CollisionContext::contacts(const KinematicState& state, std::vector<Contact>& out) {
  ++checks_;
  const CollisionWorldImpl& w = world_->impl();
  Scratch& s = *scratch_;
  const double pad = w.options.padding;
  updateRobotGeoms(w, state, s, pad);
  // Deepest contact per body pair.
  std::map<std::pair<int, int>, Contact> found;
  auto record = [&](int body_a, int body_b, const detail::PairResult& r) {
    const auto key = std::make_pair(body_a, body_b);
    Contact c{w.bodies[static_cast<std::size_t>(body_a)].name,
              w.bodies[static_cast<std::size_t>(body_b)].name, -r.distance, r.point};
    auto it = found.find(key);
    if (it == found.end() || c.depth > it->second.depth) found[key] = c;
  };
  if (w.options.check_world)
    for (const GeomPair& p : w.world_pairs) {
      const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
      if (!overlap(s.lo[a], s.hi[a], w.world_lo[b], w.world_hi[b])) continue;
      const auto r = detail::testPair(*w.robot_geoms[a].geom, s.transforms[a], *w.world_geoms[b].geom,
                                      w.world_transforms[b], pad, true);
      if (r.hit) record(w.robot_geoms[a].body, w.world_geoms[b].body, r);
    }
  if (w.options.check_self)
    for (const GeomPair& p : w.self_pairs) {
      const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
      if (!overlap(s.lo[a], s.hi[a], s.lo[b], s.hi[b])) continue;
      const auto r = detail::testPair(*w.robot_geoms[a].geom, s.transforms[a], *w.robot_geoms[b].geom,
                                      s.transforms[b], pad, true);
      if (r.hit) record(w.robot_geoms[a].body, w.robot_geoms[b].body, r);
    }
  for (auto& [key, c] : found) out.push_back(std::move(c));
  return found.size();
}

double CollisionContext::worldDistance(const KinematicState& state) {
  const CollisionWorldImpl& w = world_->impl();
  Scratch& s = *scratch_;
  updateRobotGeoms(w, state, s, 0.0);
  double best = std::numeric_limits<double>::infinity();
  for (const GeomPair& p : w.world_pairs) {
    const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
    const double limit = std::isfinite(best) ? best : 1e3;
    best = std::min(best, detail::pairDistance(*w.robot_geoms[a].geom, s.transforms[a],
                                               *w.world_geoms[b].geom, w.world_transforms[b], limit));
  }
  return best;
}

}  // namespace mbm
