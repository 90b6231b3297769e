#include <mbm/collision.h>
#include <mbm/error.h>
#include <mbm/log.h>

#include "model_cache.h"
#include "primitive_tests.h"
#include "world_impl.h"

#include <algorithm>
#include <chrono>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>

namespace mbm {

using detail::Geom;
using detail::obbOverlap;
using detail::sphereReachesBox;
using detail::Obb;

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

using LinkGeoms = std::vector<std::shared_ptr<const Geom>>;

// A link's collision geometries as the checks use them: capsule patterns (a cylinder with a
// sphere on each end cap) fused into capsules, meshes prepared (hulls, triangle trees).
LinkGeoms makeLinkGeoms(const std::vector<LinkGeometry>& geoms) {
  LinkGeoms out;
  std::vector<bool> used(geoms.size(), false);
  // Fuse capsule patterns first.
  for (std::size_t i = 0; i < geoms.size(); ++i) {
    if (geoms[i].shape.type != Shape::Type::Cylinder) continue;
    for (std::size_t j = 0; j < geoms.size() && !used[i]; ++j) {
      if (used[j] || j == i || geoms[j].shape.type != Shape::Type::Sphere) continue;
      for (std::size_t k = j + 1; k < geoms.size(); ++k) {
        if (used[k] || k == i || !isCapsulePattern(geoms[i], geoms[j], geoms[k])) continue;
        used[i] = used[j] = used[k] = true;
        out.push_back(detail::makeCapsule(geoms[i].shape.dimensions[1], geoms[i].shape.dimensions[0], geoms[i].origin));
        break;
      }
    }
  }
  for (std::size_t i = 0; i < geoms.size(); ++i)
    if (!used[i]) out.push_back(detail::makeGeom(geoms[i].shape, geoms[i].origin));
  return out;
}

// Every link's geometries, made once per model and shared by its worlds.
std::shared_ptr<const std::vector<LinkGeoms>> modelLinkGeoms(const RobotModelPtr& model) {
  static detail::ModelCache<int, std::vector<LinkGeoms>> cache;
  return cache.get(model, 0, [&] {
    auto all = std::make_shared<std::vector<LinkGeoms>>();
    for (const LinkModel& link : model->links()) all->push_back(makeLinkGeoms(link.collision));
    return all;
  });
}

void addObjectGeoms(std::vector<GeomRef>& out, int body, const CollisionObject& o, const Pose& frame) {
  for (std::size_t i = 0; i < o.shapes.size(); ++i) {
    const Pose p = frame * o.pose * (i < o.shape_poses.size() ? o.shape_poses[i] : Pose::Identity());
    out.push_back({detail::makeGeom(o.shapes[i], p), body});
  }
}

}  // namespace

namespace {
std::atomic<bool> g_sphere_layer{true};
}  // namespace

void setSphereLayerDefault(bool on) { g_sphere_layer = on; }
bool sphereLayerDefault() { return g_sphere_layer; }

Pose sceneFramePose(const std::string& frame, const RobotModel& model, const KinematicState& state,
                    const PlanningScene& scene) {
  if (frame.empty() || frame == "world" || frame == model.virtualJoint().parent_frame) return Pose::Identity();
  const int link = model.linkIndex(frame);
  if (link >= 0) return state.linkPose(link);
  for (const auto& f : scene.fixed_frame_transforms)
    if (f.child_frame == frame && f.child_frame != "world") return f.transform;
  // Unknown frames (the original's configs say base_link for the world) are the world.
  return Pose::Identity();
}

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

  auto addRobotBody = [&](int link) {
    RobotBody rb;
    rb.body = static_cast<int>(w.bodies.size()) - 1;
    rb.link = link;
    rb.first = static_cast<int>(w.robot_geoms.size());
    return rb;
  };
  auto finishRobotBody = [&](RobotBody rb) {
    rb.last = static_cast<int>(w.robot_geoms.size());
    if (rb.last == rb.first) return;
    // Bounding sphere of the geometries' local boxes, in the link frame.
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    std::vector<Vec3> corners;
    for (int g = rb.first; g < rb.last; ++g) {
      const Geom& geom = *w.robot_geoms[static_cast<std::size_t>(g)].geom;
      for (int k = 0; k < 8; ++k) {
        const Vec3 sgn(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
        const Vec3 c = geom.local * (geom.aabb_center + sgn.cwiseProduct(geom.aabb_half));
        corners.push_back(c);
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
      }
    }
    rb.sphere_center = 0.5 * (lo + hi);
    for (const Vec3& c : corners) rb.sphere_radius = std::max(rb.sphere_radius, (c - rb.sphere_center).norm());
    w.robot_bodies.push_back(rb);
  };

  const auto link_geoms = modelLinkGeoms(model);
  for (std::size_t l = 0; l < m.links().size(); ++l) {
    const LinkModel& link = m.links()[l];
    if (link.collision.empty()) continue;
    w.bodies.push_back({link.name, static_cast<int>(l), false, {}});
    RobotBody rb = addRobotBody(static_cast<int>(l));
    for (const auto& g : (*link_geoms)[l]) w.robot_geoms.push_back({g, rb.body});
    finishRobotBody(rb);
  }
  for (const auto& a : scene.robot_state.attached) {
    const int link = m.linkIndex(a.link_name);
    if (link < 0)
      throw InputError("scene", "robot_state.attached_collision_objects",
                       "object '" + a.object.id + "' is attached to unknown link '" + a.link_name + "'");
    w.bodies.push_back({a.object.id, link, true, a.touch_links});
    RobotBody rb = addRobotBody(link);
    // Shapes are given relative to the object's frame; convert to the link frame.
    const std::string& frame = a.object.frame_id;
    const Pose frame_in_link = (frame.empty() || frame == a.link_name)
                                   ? Pose::Identity()
                                   : state.linkPose(link).inverse() * sceneFramePose(frame, m, state, scene);
    addObjectGeoms(w.robot_geoms, rb.body, a.object, frame_in_link);
    finishRobotBody(rb);
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& o : scene.objects) {
    w.bodies.push_back({o.id, -1, false, {}});
    WorldBody wb;
    wb.body = static_cast<int>(w.bodies.size()) - 1;
    wb.first = static_cast<int>(w.world_geoms.size());
    addObjectGeoms(w.world_geoms, wb.body, o, sceneFramePose(o.frame_id, m, state, scene));
    wb.last = static_cast<int>(w.world_geoms.size());
    wb.lo = Vec3::Constant(inf);
    wb.hi = -wb.lo;
    for (int gi = wb.first; gi < wb.last; ++gi) {
      const Geom& g = *w.world_geoms[static_cast<std::size_t>(gi)].geom;
      w.world_transforms.push_back(detail::toBt(g.local));
      w.world_obb.push_back({g.local * g.aabb_center, g.local.linear(), g.aabb_half});
      Vec3 glo = Vec3::Constant(-inf), ghi = Vec3::Constant(inf);
      if (g.kind != Geom::Kind::Plane) {
        const Vec3 c = g.local * g.aabb_center;
        const Vec3 h = g.local.linear().cwiseAbs() * g.aabb_half;
        glo = c - h;
        ghi = c + h;
      }
      w.world_lo.push_back(glo);
      w.world_hi.push_back(ghi);
      wb.lo = wb.lo.cwiseMin(glo);
      wb.hi = wb.hi.cwiseMax(ghi);
    }
    if (wb.last > wb.first) w.world_bodies.push_back(wb);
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
  w.world_lo_all = Vec3::Constant(inf);
  w.world_hi_all = -w.world_lo_all;
  for (const WorldBody& wb : w.world_bodies) {
    w.world_lo_all = w.world_lo_all.cwiseMin(wb.lo);
    w.world_hi_all = w.world_hi_all.cwiseMax(wb.hi);
  }
  for (std::size_t i = 0; i < w.robot_bodies.size(); ++i) {
    const RobotBody& ri = w.robot_bodies[i];
    const Body& bi = w.bodies[static_cast<std::size_t>(ri.body)];
    w.world_pairs_begin.push_back(static_cast<int>(w.world_pairs.size()));
    for (std::size_t j = i + 1; j < w.robot_bodies.size(); ++j) {
      const RobotBody& rj = w.robot_bodies[j];
      const Body& bj = w.bodies[static_cast<std::size_t>(rj.body)];
      if (bi.attached && bj.attached && bi.link == bj.link) continue;
      if ((bi.attached && touches(bi, bj)) || (bj.attached && touches(bj, bi))) continue;
      if (allowed(bi, bj)) continue;
      w.self_pairs.push_back({static_cast<int>(i), static_cast<int>(j)});
      w.self_geom_pairs += static_cast<std::size_t>((ri.last - ri.first) * (rj.last - rj.first));
    }
    for (std::size_t j = 0; j < w.world_bodies.size(); ++j) {
      const WorldBody& wj = w.world_bodies[j];
      const Body& bj = w.bodies[static_cast<std::size_t>(wj.body)];
      if (auto v = scene.acm.allowed(bi.name, bj.name); v && *v) continue;
      w.world_pairs.push_back({static_cast<int>(i), static_cast<int>(j)});
      w.world_geom_pairs += static_cast<std::size_t>((ri.last - ri.first) * (wj.last - wj.first));
    }
  }
  w.world_pairs_begin.push_back(static_cast<int>(w.world_pairs.size()));

  // The octomap: one more world body, "<octomap>" as MoveIt names it (and its ACM entries).
  if (scene.octomap && scene.octomap->tree) {
    double margin = 0.0;
    for (const RobotBody& rb : w.robot_bodies) margin = std::max(margin, rb.sphere_radius);
    const Pose world_from_map = sceneFramePose(scene.octomap->frame_id, m, state, scene) * scene.octomap->origin;
    auto voxels = detail::VoxelMap::build(*scene.octomap->tree, world_from_map, margin + options.padding + 1e-3);
    if (!voxels->empty()) {
      w.octomap = std::move(voxels);
      w.bodies.push_back({std::string(kOctomapBody), -1, false, {}});
      w.octomap_body = static_cast<int>(w.bodies.size()) - 1;
      const Body& ob = w.bodies.back();
      for (const RobotBody& rb : w.robot_bodies) {
        const Body& b = w.bodies[static_cast<std::size_t>(rb.body)];
        const auto v = scene.acm.allowed(b.name, ob.name);
        const bool checked = !(v && *v);
        w.octomap_checked.push_back(checked ? 1 : 0);
      }
      Shape box;
      box.type = Shape::Type::Box;
      const double r = w.octomap->resolution();
      box.dimensions = {r, r, r};
      w.voxel_geom = detail::makeGeom(box, Pose::Identity());
    }
  }
  w.primitive_path = detail::PrimitivePath::build(w);
  // Not in front of the primitive fast path unless asked: that path is cheaper than the
  // spheres today (docs/PERFORMANCE.md, "The sphere layer").
  if (options.sphere_layer && !w.robot_bodies.empty() && (!w.primitive_path || options.sphere_layer_on_fast_path)) {
    w.spheres = options.spheres ? options.spheres : sphereModelFor(model);
    if (w.spheres) w.sphere_layer = detail::SphereLayer::build(w, *w.spheres, detail::bestBatchKernel());
  }
  return world;
}

CollisionWorld::~CollisionWorld() = default;
const RobotModel& CollisionWorld::model() const { return *impl_->model; }
const RobotModelPtr& CollisionWorld::modelPtr() const { return impl_->model; }
const CollisionOptions& CollisionWorld::options() const { return impl_->options; }
std::size_t CollisionWorld::selfPairCount() const { return impl_->self_geom_pairs; }
std::size_t CollisionWorld::worldPairCount() const { return impl_->world_geom_pairs; }
bool CollisionWorld::usesPrimitivePath() const { return impl_->primitive_path != nullptr; }
std::size_t CollisionWorld::octomapVoxels() const { return impl_->octomap ? impl_->octomap->occupiedCells() : 0; }
bool CollisionWorld::usesSphereLayer() const { return impl_->sphere_layer != nullptr; }
std::size_t CollisionWorld::sphereCount() const { return impl_->sphere_layer ? impl_->sphere_layer->sphereCount() : 0; }
std::string CollisionWorld::sphereKernel() const {
  return impl_->sphere_layer ? impl_->sphere_layer->kernelName() : "";
}
int CollisionWorld::batchLanes() const { return impl_->sphere_layer ? impl_->sphere_layer->lanes() : 1; }

std::vector<std::string> CollisionWorld::describeShapes() const {
  std::vector<std::string> out;
  for (const RobotBody& rb : impl_->robot_bodies) {
    std::string s = impl_->bodies[static_cast<std::size_t>(rb.body)].name + ": ";
    for (int g = rb.first; g < rb.last; ++g)
      s += (g > rb.first ? ", " : "") + impl_->robot_geoms[static_cast<std::size_t>(g)].geom->description;
    out.push_back(s);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

struct CollisionContext::Scratch {
  // Per robot geometry, filled on first use in a check (stamp == the check's number).
  std::vector<std::uint64_t> stamp;
  std::vector<btTransform> transforms;
  std::vector<Vec3> lo, hi;
  std::vector<Obb> obb;
  std::vector<Vec3> sphere;  // per robot body: bounding sphere centre in the world
  std::uint64_t now = 0;
  detail::PrimitiveScratch primitive;  // the primitive fast path's, when the world has one
  std::vector<double> spheres;         // the sphere layer's batch kernel
  detail::SphereReference reference;   // a state found free: its settled bodies skip tests
  detail::SphereHits hits;             // which pairs the spheres reach, per lane
};

CollisionContext::CollisionContext(CollisionWorldPtr world)
    : world_(std::move(world)), scratch_(std::make_unique<Scratch>()) {
  const std::size_t n = world_->impl().robot_geoms.size();
  scratch_->stamp.assign(n, 0);
  scratch_->transforms.resize(n);
  scratch_->lo.resize(n);
  scratch_->hi.resize(n);
  scratch_->obb.resize(n);
  scratch_->sphere.resize(world_->impl().robot_bodies.size());
  if (const auto* path = world_->impl().primitive_path.get()) path->initScratch(scratch_->primitive);
  if (const auto* layer = world_->impl().sphere_layer.get()) {
    scratch_->spheres.assign(layer->scratchDoubles(), 0.0);
    layer->initHits(scratch_->hits);
    // The reference state's room, so that no check allocates (remember() fills it).
    scratch_->reference.q.reserve(world_->impl().model->variableCount());
    scratch_->reference.settled.reserve(world_->impl().robot_bodies.size());
  }
}

CollisionContext::~CollisionContext() = default;
CollisionContext::CollisionContext(CollisionContext&&) noexcept = default;

namespace {

inline bool overlap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
  return alo.x() <= bhi.x() && blo.x() <= ahi.x() && alo.y() <= bhi.y() && blo.y() <= ahi.y() &&
         alo.z() <= bhi.z() && blo.z() <= ahi.z();
}

// The pair walk shared by yes/no checks and contact listing: `visit(geom a, transform a,
// geom b, transform b, body a, body b)` returns true to stop.
class PairWalker {
 public:
  PairWalker(const CollisionWorldImpl& w, const KinematicState& state, CollisionContext::Scratch& s,
             const detail::PairFilter* filter = nullptr)
      : w_(w), state_(state), s_(s), pad_(w.options.padding), filter_(filter) {
    ++s_.now;
    for (std::size_t i = 0; i < w_.robot_bodies.size(); ++i)
      s_.sphere[i] = state_.linkPose(w_.robot_bodies[i].link) * w_.robot_bodies[i].sphere_center;
  }

  template <class Visit>
  bool walk(Visit&& visit) {
    if (w_.options.check_world)
      for (std::size_t body = 0; body < w_.robot_bodies.size(); ++body) {
        // One test against the bounds of the whole world first: most links are far from it.
        if (filter_ && !filter_->world(body)) continue;  // no sphere of it reaches the world
        const RobotBody& rb = w_.robot_bodies[body];
        const Vec3& centre = s_.sphere[body];
        const double r = rb.sphere_radius + pad_;
        if (!sphereReachesBox(centre, r, w_.world_lo_all, w_.world_hi_all)) continue;
        for (int pi = w_.world_pairs_begin[body]; pi < w_.world_pairs_begin[body + 1]; ++pi) {
        const BodyPair& p = w_.world_pairs[static_cast<std::size_t>(pi)];
        const WorldBody& wb = w_.world_bodies[static_cast<std::size_t>(p.b)];
        if (!sphereReachesBox(centre, r, wb.lo, wb.hi)) continue;
        for (int ga = rb.first; ga < rb.last; ++ga) {
          const auto a = static_cast<std::size_t>(ga);
          update(a, rb.link);
          for (int gb = wb.first; gb < wb.last; ++gb) {
            const auto b = static_cast<std::size_t>(gb);
            if (!overlap(s_.lo[a], s_.hi[a], w_.world_lo[b], w_.world_hi[b])) continue;
            const Geom& geom_b = *w_.world_geoms[b].geom;
            if (geom_b.kind != Geom::Kind::Plane && !obbOverlap(s_.obb[a], w_.world_obb[b])) continue;
            if (visit(*w_.robot_geoms[a].geom, s_.transforms[a], geom_b, w_.world_transforms[b], rb.body, wb.body))
              return true;
          }
        }
        }
      }
    if (w_.options.check_world && w_.octomap && walkOctomap(visit)) return true;
    if (w_.options.check_self)
      for (std::size_t pi = 0; pi < w_.self_pairs.size(); ++pi) {
        if (filter_ && !filter_->self(pi)) continue;  // the pair's spheres are apart
        const BodyPair& p = w_.self_pairs[pi];
        const RobotBody& ra = w_.robot_bodies[static_cast<std::size_t>(p.a)];
        const RobotBody& rb = w_.robot_bodies[static_cast<std::size_t>(p.b)];
        const double reach = ra.sphere_radius + rb.sphere_radius + pad_;
        if ((s_.sphere[static_cast<std::size_t>(p.a)] - s_.sphere[static_cast<std::size_t>(p.b)]).squaredNorm() >
            reach * reach)
          continue;
        for (int ga = ra.first; ga < ra.last; ++ga) {
          const auto a = static_cast<std::size_t>(ga);
          update(a, ra.link);
          for (int gb = rb.first; gb < rb.last; ++gb) {
            const auto b = static_cast<std::size_t>(gb);
            update(b, rb.link);
            if (!overlap(s_.lo[a], s_.hi[a], s_.lo[b], s_.hi[b])) continue;
            if (!obbOverlap(s_.obb[a], s_.obb[b])) continue;
            if (visit(*w_.robot_geoms[a].geom, s_.transforms[a], *w_.robot_geoms[b].geom, s_.transforms[b],
                      ra.body, rb.body))
              return true;
          }
        }
      }
    return false;
  }

 private:
  // The robot against the octomap's voxels: bodies and geometries culled by the map's
  // distance field, then each voxel that the geometry's padded box meets.
  template <class Visit>
  bool walkOctomap(Visit& visit) {
    const detail::VoxelMap& vm = *w_.octomap;
    const Vec3 half = Vec3::Constant(vm.half());
    for (std::size_t body = 0; body < w_.robot_bodies.size(); ++body) {
      if (!w_.octomap_checked[body]) continue;
      if (filter_ && !filter_->octomapPair(body)) continue;
      const RobotBody& rb = w_.robot_bodies[body];
      if (!vm.reaches(vm.toMap(s_.sphere[body]), rb.sphere_radius + pad_)) continue;
      for (int ga = rb.first; ga < rb.last; ++ga) {
        const auto a = static_cast<std::size_t>(ga);
        update(a, rb.link);
        const Obb& obb = s_.obb[a];  // padded
        const Vec3 c = vm.toMap(obb.center);
        if (!vm.reaches(c, obb.half.norm())) continue;
        const Mat3 R = vm.toMap(obb.axes);
        const Vec3 h = R.cwiseAbs() * obb.half;
        const Geom& geom_a = *w_.robot_geoms[a].geom;
        const bool stop = vm.forEachIn(c - h, c + h, [&](const Vec3& v) {
          if (!detail::boxesOverlap(c, R, obb.half, v, Mat3::Identity(), half)) return false;
          return visit(geom_a, s_.transforms[a], *w_.voxel_geom, detail::toBt(vm.voxelPose(v)), rb.body,
                       w_.octomap_body);
        });
        if (stop) return true;
      }
    }
    return false;
  }

  // World pose and bounds of robot geometry i, computed once per check.
  void update(std::size_t i, int link) {
    if (s_.stamp[i] == s_.now) return;
    s_.stamp[i] = s_.now;
    const Geom& g = *w_.robot_geoms[i].geom;
    const Pose p = state_.linkPose(link) * g.local;
    s_.transforms[i] = detail::toBt(p);
    const Vec3 c = p * g.aabb_center;
    const Vec3 h = p.linear().cwiseAbs() * g.aabb_half + Vec3::Constant(pad_);
    s_.lo[i] = c - h;
    s_.hi[i] = c + h;
    s_.obb[i].center = c;
    s_.obb[i].axes = p.linear();
    s_.obb[i].half = g.aabb_half + Vec3::Constant(pad_);
  }

  const CollisionWorldImpl& w_;
  const KinematicState& state_;
  CollisionContext::Scratch& s_;
  double pad_;
  const detail::PairFilter* filter_;
};

}  // namespace

bool CollisionContext::isValid(KinematicState& state) {
  // Mesh robots: one state through the sphere layer mostly pays (the real Panda's forward
  // kinematics and sphere tests cost about half an exact check of its meshes, and settle most
  // states). Where it does not (the real Fetch: many spheres, concave meshes the layer rarely
  // spares), a context times its first kCalibration states each way and keeps the faster. On
  // the primitive fast path the exact check is cheaper than the layer's tests. The verdicts
  // are the same either way.
  const CollisionWorldImpl& w = world_->impl();
  const bool layered = w.sphere_layer && !w.primitive_path && &state.model() == w.model.get();
  if (!layered || single_ == Single::Exact) return singleExact(state);
  if (single_ == Single::Layer) return singleLayer(state);
  constexpr std::size_t kCalibration = 128;
  using clock = std::chrono::steady_clock;
  const bool layer_turn = single_tries_ < kCalibration;
  const auto t0 = clock::now();
  const bool valid = layer_turn ? singleLayer(state) : singleExact(state);
  const double ns = std::chrono::duration<double, std::nano>(clock::now() - t0).count();
  (layer_turn ? single_layer_ns_ : single_exact_ns_) += ns;
  if (++single_tries_ == 2 * kCalibration) single_ = single_layer_ns_ < single_exact_ns_ ? Single::Layer : Single::Exact;
  return valid;
}

bool CollisionContext::singleExact(KinematicState& state) {
  forwardKinematics(state.model(), state);
  return !inCollision(state);
}

bool CollisionContext::singleLayer(KinematicState& state) {
  const auto* layer = world_->impl().sphere_layer.get();
  double* scratch = scratch_->spheres.data();
  const double* q = state.positions().data();
  std::uint32_t proved = 0;
  const std::uint32_t free =
      layer->certify(&q, 1, state.rootPose(), scratch, &scratch_->reference, &scratch_->hits, &proved, 1u);
  layer->writePoses(scratch, layer->kernelFor(1).lanes, 0, state);  // forward kinematics' poses, as promised
  if (free & 1u) {
    ++checks_;
    ++certified_;
    return true;
  }
  if (proved & 1u) {
    ++checks_;
    ++proved_;
    return false;
  }
  return !openLaneExact(state, 0);
}

bool CollisionContext::openLaneExact(const KinematicState& state, int j) {
  const auto* layer = world_->impl().sphere_layer.get();
  if (layer->clearAlongAxes(scratch_->hits, j, state)) {  // every pair the spheres left is apart
    ++checks_;
    ++certified_;
    layer->remember(scratch_->reference, state.positions().data(), state.rootPose());
    return false;
  }
  const detail::PairFilter filter = layer->filter(scratch_->hits, j);
  if (exactCheck(state, &filter)) return true;
  layer->remember(scratch_->reference, state.positions().data(), state.rootPose());
  return false;
}

template <class Verdict>
std::size_t CollisionContext::checkRows(KinematicState& state, const double* rows, std::size_t count,
                                        std::size_t stride, RowOrder order, Verdict&& verdict) {
  const auto* layer = world_->impl().sphere_layer.get();
  const RobotModel& model = state.model();
  const Eigen::Index n = static_cast<Eigen::Index>(model.variableCount());
  if (!layer || &model != world_->impl().model.get()) {
    for (std::size_t i = 0; i < count; ++i) {
      state.positions() = Eigen::Map<const VecX>(rows + i * stride, n);
      forwardKinematics(model, state);
      const bool hit = inCollision(state);
      if (!hit && layer) layer->remember(scratch_->reference, state.positions().data(), state.rootPose());
      if (verdict(i, hit)) return i;
    }
    return count;
  }
  const int lanes = layer->lanes();
  double* scratch = scratch_->spheres.data();
  const double* q[detail::kMaxSphereLanes];
  for (std::size_t first = 0; first < count; first += static_cast<std::size_t>(lanes)) {
    const int m = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(lanes), count - first));
    for (int j = 0; j < m; ++j) q[j] = rows + (first + static_cast<std::size_t>(j)) * stride;
    // The kernel tries the collision proofs (core spheres) as it goes. A proof that settles the
    // rows ends it: any proved lane in any order, the batch's first lane in order (every
    // earlier row was free). Otherwise it tried every proof: the lanes it neither certified nor
    // proved go to the exact check.
    const std::uint32_t stop = order == RowOrder::Any ? ~0u : order == RowOrder::First ? 1u : 0u;
    std::uint32_t proved = 0;
    const std::uint32_t free =
        layer->certify(q, m, state.rootPose(), scratch, &scratch_->reference, &scratch_->hits, &proved, stop);
    if (proved & stop) {
      const int j = __builtin_ctz(proved & stop);
      ++checks_;
      ++proved_;
      verdict(first + static_cast<std::size_t>(j), true);
      return first + static_cast<std::size_t>(j);
    }
    const detail::SphereKernelInfo used = layer->kernelFor(m);
    double margin = -1.0;  // the float kernel's rounding margin, computed when first needed
    // A lane the spheres left open whose every pair is apart, along its table's direction, by
    // more than the float kernel's poses can be off is free without forwardKinematics (state
    // keeps what it held).
    auto clearNear = [&](int j) {
      if (used.exact_poses) return false;
      if (margin < 0.0) margin = layer->roundingMargin(state.rootPose(), q, m);
      return layer->clearAlongAxesNear(scratch_->hits, j, q[j], scratch, used, margin);
    };
    for (int j = 0; j < m; ++j) {
      const std::size_t i = first + static_cast<std::size_t>(j);
      bool hit = false;
      if (free >> j & 1u) {
        ++checks_;
        ++certified_;
      } else if (proved >> j & 1u) {
        ++checks_;
        ++proved_;
        hit = true;
      } else if (clearNear(j)) {
        ++checks_;
        ++certified_;
        layer->remember(scratch_->reference, q[j], state.rootPose());
      } else {
        // The exact check of the pairs the spheres reach, at forwardKinematics' poses (a double
        // kernel's, else computed here: the float kernel's are near them only).
        state.positions() = Eigen::Map<const VecX>(rows + i * stride, n);
        if (used.exact_poses)
          layer->writePoses(scratch, used.lanes, j, state);
        else
          forwardKinematics(model, state);
        hit = openLaneExact(state, j);
      }
      if (verdict(i, hit)) return i;
    }
  }
  return count;
}

std::size_t CollisionContext::firstCollision(KinematicState& state, const double* rows, std::size_t count,
                                             std::size_t stride) {
  return checkRows(state, rows, count, stride, RowOrder::First, [](std::size_t, bool hit) { return hit; });
}

bool CollisionContext::anyCollision(KinematicState& state, const double* rows, std::size_t count, std::size_t stride) {
  return checkRows(state, rows, count, stride, RowOrder::Any, [](std::size_t, bool hit) { return hit; }) < count;
}

std::size_t CollisionContext::validStates(KinematicState& state, const double* rows, std::size_t count,
                                          std::size_t stride, std::uint8_t* valid) {
  std::size_t n = 0;
  checkRows(state, rows, count, stride, RowOrder::All, [&](std::size_t i, bool hit) {
    valid[i] = hit ? 0 : 1;
    n += hit ? 0 : 1;
    return false;
  });
  return n;
}

bool CollisionContext::exactCheck(const KinematicState& state, const detail::PairFilter* filter) {
  ++checks_;
  if (const auto* path = world_->impl().primitive_path.get()) return path->inCollision(state, scratch_->primitive);
  const double pad = world_->impl().options.padding;
  PairWalker walker(world_->impl(), state, *scratch_, filter);
  // Behind the sphere layer (a filter): a pair first tries the direction its spheres give, one
  // projection of each geometry, before a GJK.
  const auto* layer = filter ? world_->impl().sphere_layer.get() : nullptr;
  return walker.walk([&](const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb, int ba, int bb) {
    if (layer && layer->apartBySpheres(state, ba, bb, a, ta, b, tb)) return false;
    return detail::testPair(a, ta, b, tb, pad, false).hit;
  });
}

bool CollisionContext::inCollision(const KinematicState& state) {
  ++checks_;
  if (const auto* path = world_->impl().primitive_path.get()) return path->inCollision(state, scratch_->primitive);
  const double pad = world_->impl().options.padding;
  PairWalker walker(world_->impl(), state, *scratch_);
  return walker.walk([pad](const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb, int, int) {
    return detail::testPair(a, ta, b, tb, pad, false).hit;
  });
}

std::size_t CollisionContext::contacts(const KinematicState& state, std::vector<Contact>& out) {
  ++checks_;
  const CollisionWorldImpl& w = world_->impl();
  const double pad = w.options.padding;
  // Deepest contact per body pair.
  std::map<std::pair<int, int>, Contact> found;
  PairWalker walker(w, state, *scratch_);
  walker.walk([&](const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb, int body_a,
                  int body_b) {
    const auto r = detail::testPair(a, ta, b, tb, pad, true);
    if (!r.hit) return false;
    Contact c{w.bodies[static_cast<std::size_t>(body_a)].name, w.bodies[static_cast<std::size_t>(body_b)].name,
              -r.distance, r.point};
    auto it = found.find({body_a, body_b});
    if (it == found.end() || c.depth > it->second.depth) found[{body_a, body_b}] = c;
    return false;
  });
  for (auto& [key, c] : found) out.push_back(std::move(c));
  return found.size();
}

namespace detail {

double bodyObjectsDistance(const CollisionWorldImpl& w, std::size_t body, const KinematicState& st, double cap,
                           int* nearest) {
  const RobotBody& rb = w.robot_bodies[body];
  const Pose& link = st.linkPose(rb.link);
  const Vec3 c = link * rb.sphere_center;
  double best = cap;
  for (int pi = w.world_pairs_begin[body]; pi < w.world_pairs_begin[body + 1]; ++pi) {
    const WorldBody& wb = w.world_bodies[static_cast<std::size_t>(w.world_pairs[static_cast<std::size_t>(pi)].b)];
    // The body's bounding sphere against the object's bounds (infinite for planes).
    if ((wb.lo - c).cwiseMax(c - wb.hi).cwiseMax(0.0).norm() - rb.sphere_radius >= best) continue;
    for (int ga = rb.first; ga < rb.last; ++ga) {
      const Geom& g = *w.robot_geoms[static_cast<std::size_t>(ga)].geom;
      const btTransform ta = detail::toBt(link * g.local);
      for (int gb = wb.first; gb < wb.last; ++gb) {
        const double d = detail::pairDistance(g, ta, *w.world_geoms[static_cast<std::size_t>(gb)].geom,
                                              w.world_transforms[static_cast<std::size_t>(gb)], best);
        if (d < best) {
          best = d;
          if (nearest) *nearest = wb.body;
        }
      }
    }
  }
  return best;
}

double octomapBodyDistance(const CollisionWorldImpl& w, std::size_t body, const KinematicState& st, double best) {
  // Voxels near each geometry, searched in growing boxes until one is found or the box
  // holds the whole map; within it, exact distances where a voxel may beat the best so far.
  const detail::VoxelMap& vm = *w.octomap;
  const double half_diag = std::sqrt(3.0) * vm.half();
  const double span = (vm.hi() - vm.lo()).norm();
  const RobotBody& rb = w.robot_bodies[body];
  for (int ga = rb.first; ga < rb.last; ++ga) {
    const Geom& g = *w.robot_geoms[static_cast<std::size_t>(ga)].geom;
    const Pose pose = st.linkPose(rb.link) * g.local;
    const btTransform ta = detail::toBt(pose);
    const Vec3 c = vm.toMap(pose * g.aabb_center);
    const double gr = g.aabb_half.norm();
    const Vec3 out = (vm.lo() - c).cwiseMax(c - vm.hi()).cwiseMax(0.0);
    const double far = out.norm() + span + gr;  // a box this wide holds every voxel
    // Every voxel nearer than `best` has its box within best + gr of c (0 + gr when
    // penetrating: a deeper voxel overlaps the geometry).
    auto reach = [&] { return std::max(best, 0.0) + gr; };
    for (double search = std::isfinite(best) ? reach() : std::max(4 * vm.resolution(), out.norm() + gr);;
         search = std::min(2 * search, far)) {
      const double limit = std::isfinite(best) ? std::min(search, reach()) : search;
      const Vec3 h = Vec3::Constant(limit + vm.half());
      vm.forEachIn(c - h, c + h, [&](const Vec3& v) {
        if ((v - c).norm() - gr - half_diag >= best) return false;
        const double cap = std::isfinite(best) ? best : 1e3;
        best = std::min(best, detail::pairDistance(g, ta, *w.voxel_geom, detail::toBt(vm.voxelPose(v)), cap));
        return false;
      });
      // Done once the box held every voxel nearer than the best (or the whole map).
      if ((std::isfinite(best) && reach() <= limit) || search >= far) break;
    }
  }
  return best;
}

}  // namespace detail

double CollisionContext::worldDistance(const KinematicState& state) {
  const CollisionWorldImpl& w = world_->impl();
  double best = std::numeric_limits<double>::infinity();
  // Every body against every object it is tested with (pairs skipped only where bounds prove
  // they cannot beat the nearest so far).
  for (std::size_t body = 0; body < w.robot_bodies.size(); ++body)
    if (w.world_pairs_begin[body] < w.world_pairs_begin[body + 1])
      best = std::min(best, detail::bodyObjectsDistance(w, body, state, std::isfinite(best) ? best : 1e3, nullptr));
  if (w.octomap)
    for (std::size_t body = 0; body < w.robot_bodies.size(); ++body)
      if (w.octomap_checked[body]) best = detail::octomapBodyDistance(w, body, state, best);
  return best;
}

}  // namespace mbm
