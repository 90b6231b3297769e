#include "fcl_checker.h"

#include <mbm/collision.h>
#include <mbm/error.h>
#include <mbm/octomap_msg.h>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/config.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#if FCL_HAVE_OCTOMAP
#include <fcl/geometry/octree/octree.h>
#include <octomap/OcTree.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace mbm {

namespace {

/// A body: a robot link, an attached object (moves with a link) or a world object.
struct Body {
  std::string name;
  int link = -1;  // robot link it moves with; -1 for world objects
  bool attached = false;
  std::vector<std::string> touch_links;
};

/// One FCL collision object per geometry; its user data is the body index.
struct Object {
  std::unique_ptr<fcl::CollisionObjectd> object;
  int body = -1;
  Pose local = Pose::Identity();  // in the body's link frame (robot) or the world
};

int bodyOf(const fcl::CollisionObjectd* o) {
  return static_cast<int>(reinterpret_cast<std::intptr_t>(o->getUserData()));
}

}  // namespace

struct FclChecker::Impl {
  RobotModelPtr model;
  FclOptions options;
  bool octomap = false;  // the last world object is the scene's octomap
  std::vector<Body> bodies;
  std::vector<Object> robot;
  std::vector<Object> world;
  /// skip[a * bodies.size() + b]: the pair is never checked (symmetric).
  std::vector<char> skip;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> robot_manager;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> world_manager;
  std::map<const Mesh*, std::shared_ptr<fcl::CollisionGeometryd>> meshes;  // shared BVHs
  std::size_t robot_triangles = 0;

  bool skipped(int a, int b) const {
    return skip[static_cast<std::size_t>(a) * bodies.size() + static_cast<std::size_t>(b)] != 0;
  }

  std::shared_ptr<fcl::CollisionGeometryd> geometry(const Shape& shape, std::size_t* triangles) {
    const auto& d = shape.dimensions;
    switch (shape.type) {
      case Shape::Type::Box:
        return std::make_shared<fcl::Boxd>(d.at(0), d.at(1), d.at(2));
      case Shape::Type::Sphere:
        return std::make_shared<fcl::Sphered>(d.at(0));
      case Shape::Type::Cylinder:
        return std::make_shared<fcl::Cylinderd>(d.at(1), d.at(0));
      case Shape::Type::Cone:
        return std::make_shared<fcl::Coned>(d.at(1), d.at(0));
      case Shape::Type::Plane: {
        // mbm: a x + b y + c z + d = 0, solid below; FCL: n . x <= d is inside.
        const Vec3 n(shape.plane[0], shape.plane[1], shape.plane[2]);
        return std::make_shared<fcl::Halfspaced>(n, -shape.plane[3]);
      }
      case Shape::Type::Mesh: {
        MBM_ASSERT(shape.mesh != nullptr);
        if (triangles) *triangles += shape.mesh->triangles.size();
        auto& cached = meshes[shape.mesh.get()];
        if (cached) return cached;
        auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Vector3d> vertices(shape.mesh->vertices.begin(), shape.mesh->vertices.end());
        std::vector<fcl::Triangle> tris;
        tris.reserve(shape.mesh->triangles.size());
        for (const auto& t : shape.mesh->triangles) tris.emplace_back(t[0], t[1], t[2]);
        bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(vertices.size()));
        bvh->addSubModel(vertices, tris);
        bvh->endModel();
        bvh->computeLocalAABB();
        cached = bvh;
        return cached;
      }
    }
    MBM_ASSERT(false && "unknown shape type");
    return nullptr;
  }

  void add(std::vector<Object>& out, int body, const Shape& shape, const Pose& local,
           std::size_t* triangles) {
    Object o;
    o.body = body;
    o.local = local;
    o.object = std::make_unique<fcl::CollisionObjectd>(geometry(shape, triangles), local);
    o.object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(body)));
    o.object->computeAABB();
    out.push_back(std::move(o));
  }

  /// Moves the robot's objects to `state`'s link poses; refits the robot tree when asked.
  void place(const KinematicState& state, bool refit) {
    for (Object& o : robot) {
      o.object->setTransform(state.linkPose(bodies[static_cast<std::size_t>(o.body)].link) * o.local);
      o.object->computeAABB();
    }
    if (refit) robot_manager->update();
  }
};

namespace {

// The pose of a frame named in a scene, as mbm's collision world resolves it: the world, a
// robot link (at the scene's state) or a fixed frame transform; unknown frames are the world.
Pose framePose(const std::string& frame, const RobotModel& model, const KinematicState& state,
               const PlanningScene& scene) {
  if (frame.empty() || frame == "world" || frame == model.virtualJoint().parent_frame)
    return Pose::Identity();
  if (const int link = model.linkIndex(frame); link >= 0) return state.linkPose(link);
  for (const auto& f : scene.fixed_frame_transforms)
    if (f.child_frame == frame && f.child_frame != "world") return f.transform;
  return Pose::Identity();
}

struct CollideData {
  const FclChecker::Impl* impl = nullptr;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  bool collision = false;
  bool all = false;                                 // every pair (contacts()) or stop at the first
  std::map<std::pair<int, int>, double>* deepest = nullptr;  // when all: per body pair
};

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto& d = *static_cast<CollideData*>(data);
  if (d.collision && !d.all) return true;
  int a = bodyOf(o1), b = bodyOf(o2);
  if (a == b || d.impl->skipped(a, b)) return false;
  d.result.clear();
  if (fcl::collide(o1, o2, d.request, d.result) == 0) return false;
  d.collision = true;
  if (!d.all) return true;
  if (a > b) std::swap(a, b);  // robot bodies come before world bodies
  double depth = 0.0;
  for (std::size_t i = 0; i < d.result.numContacts(); ++i)
    depth = std::max(depth, d.result.getContact(i).penetration_depth);
  auto [it, inserted] = d.deepest->emplace(std::make_pair(a, b), depth);
  if (!inserted) it->second = std::max(it->second, depth);
  return false;
}

double objectDistance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, bool indep) {
  fcl::DistanceRequestd request;
  if (indep) request.gjk_solver_type = fcl::GST_INDEP;
  fcl::DistanceResultd result;
  return fcl::distance(&a, &b, request, result);
}

}  // namespace

FclChecker::FclChecker(RobotModelPtr model, const PlanningScene& scene, const FclOptions& options)
    : impl_(std::make_unique<Impl>()) {
  MBM_ASSERT(model != nullptr);
  Impl& w = *impl_;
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
    for (const LinkGeometry& g : link.collision)
      w.add(w.robot, static_cast<int>(w.bodies.size()) - 1, g.shape, g.origin, &w.robot_triangles);
  }
  for (const auto& a : scene.robot_state.attached) {
    const int link = m.linkIndex(a.link_name);
    if (link < 0)
      throw InputError("scene", "robot_state.attached_collision_objects",
                       "object '" + a.object.id + "' is attached to unknown link '" + a.link_name + "'");
    w.bodies.push_back({a.object.id, link, true, a.touch_links});
    const std::string& frame = a.object.frame_id;
    const Pose frame_in_link = (frame.empty() || frame == a.link_name)
                                   ? Pose::Identity()
                                   : state.linkPose(link).inverse() * framePose(frame, m, state, scene);
    for (std::size_t k = 0; k < a.object.shapes.size(); ++k) {
      const Pose p = frame_in_link * a.object.pose *
                     (k < a.object.shape_poses.size() ? a.object.shape_poses[k] : Pose::Identity());
      w.add(w.robot, static_cast<int>(w.bodies.size()) - 1, a.object.shapes[k], p, &w.robot_triangles);
    }
  }
  const std::size_t robot_bodies = w.bodies.size();
  for (const auto& o : scene.objects) {
    w.bodies.push_back({o.id, -1, false, {}});
    const Pose frame = framePose(o.frame_id, m, state, scene);
    for (std::size_t k = 0; k < o.shapes.size(); ++k) {
      const Pose p = frame * o.pose * (k < o.shape_poses.size() ? o.shape_poses[k] : Pose::Identity());
      w.add(w.world, static_cast<int>(w.bodies.size()) - 1, o.shapes[k], p, nullptr);
    }
  }
  // The octomap, as MoveIt's collision_detection_fcl adds it (an OcTree shape becomes an
  // fcl::OcTree over the same octomap::OcTree): one world object at the frame's pose times the
  // map's origin. FCL descends the tree per robot object, testing occupied leaves as boxes.
  if (scene.octomap && scene.octomap->tree && scene.octomap->tree->size() > 0) {
#if FCL_HAVE_OCTOMAP
    w.bodies.push_back({std::string(kOctomapBody), -1, false, {}});
    Object o;
    o.body = static_cast<int>(w.bodies.size()) - 1;
    o.local = framePose(scene.octomap->frame_id, m, state, scene) * scene.octomap->origin;
    o.object = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::OcTreed>(scene.octomap->tree), o.local);
    o.object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(o.body)));
    o.object->computeAABB();
    w.world.push_back(std::move(o));
    w.octomap = true;
#else
    throw InputError("scene", "world.octomap", "this FCL is built without octomap (FCL_HAVE_OCTOMAP is 0)");
#endif
  }

  // The same pair filter as mbm's CollisionWorld::create.
  const std::size_t n = w.bodies.size();
  w.skip.assign(n * n, 0);
  auto allowed = [&](const Body& a, const Body& b) {
    if (auto v = scene.acm.allowed(a.name, b.name)) return *v;
    if (a.link >= 0 && b.link >= 0 && !a.attached && !b.attached)
      return m.collisionDisabled(a.link, b.link);
    return false;
  };
  auto touches = [&](const Body& att, const Body& other) {
    if (other.link == att.link && !other.attached) return true;
    return std::find(att.touch_links.begin(), att.touch_links.end(), other.name) !=
           att.touch_links.end();
  };
  for (std::size_t i = 0; i < robot_bodies; ++i) {
    const Body& bi = w.bodies[i];
    for (std::size_t j = 0; j < n; ++j) {
      const Body& bj = w.bodies[j];
      bool skip = false;
      if (j == i) {
        skip = true;
      } else if (j < robot_bodies) {
        skip = (bi.attached && bj.attached && bi.link == bj.link) ||
               (bi.attached && touches(bi, bj)) || (bj.attached && touches(bj, bi)) ||
               allowed(bi, bj);
      } else {
        const auto v = scene.acm.allowed(bi.name, bj.name);
        skip = v && *v;
      }
      w.skip[i * n + j] = w.skip[j * n + i] = skip ? 1 : 0;
    }
  }
  for (std::size_t i = robot_bodies; i < n; ++i)  // world objects never meet each other
    for (std::size_t j = robot_bodies; j < n; ++j) w.skip[i * n + j] = 1;

  w.robot_manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  w.world_manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  w.place(state, false);
  for (Object& o : w.robot) w.robot_manager->registerObject(o.object.get());
  for (Object& o : w.world) w.world_manager->registerObject(o.object.get());
  w.robot_manager->setup();
  w.world_manager->setup();
}

FclChecker::~FclChecker() = default;

bool FclChecker::isValid(KinematicState& state) {
  forwardKinematics(state.model(), state);
  return !inCollision(state);
}

bool FclChecker::inCollision(const KinematicState& state) {
  Impl& w = *impl_;
  w.place(state, true);
  CollideData data;
  data.impl = &w;
  if (w.options.check_world) w.robot_manager->collide(w.world_manager.get(), &data, collideCallback);
  if (!data.collision && w.options.check_self) w.robot_manager->collide(&data, collideCallback);
  return data.collision;
}

std::vector<FclContact> FclChecker::contacts(const KinematicState& state) {
  Impl& w = *impl_;
  w.place(state, true);
  std::map<std::pair<int, int>, double> deepest;
  CollideData data;
  data.impl = &w;
  data.all = true;
  data.deepest = &deepest;
  data.request = fcl::CollisionRequestd(100, true);
  if (w.options.check_world) w.robot_manager->collide(w.world_manager.get(), &data, collideCallback);
  if (w.options.check_self) w.robot_manager->collide(&data, collideCallback);
  std::vector<FclContact> out;
  for (const auto& [pair, depth] : deepest)
    out.push_back({w.bodies[static_cast<std::size_t>(pair.first)].name,
                   w.bodies[static_cast<std::size_t>(pair.second)].name, depth});
  return out;
}

double FclChecker::pairDistance(const KinematicState& state, const std::string& body_a,
                                const std::string& body_b) {
  Impl& w = *impl_;
  w.place(state, false);
  double best = std::numeric_limits<double>::infinity();
  auto named = [&](const Object& o, const std::string& name) {
    return w.bodies[static_cast<std::size_t>(o.body)].name == name;
  };
  std::vector<const Object*> as, bs;
  for (const auto* objects : {&w.robot, &w.world})
    for (const Object& o : *objects) {
      if (named(o, body_a)) as.push_back(&o);
      if (named(o, body_b)) bs.push_back(&o);
    }
  for (const Object* a : as)
    for (const Object* b : bs) best = std::min(best, objectDistance(*a->object, *b->object, w.options.indep_distance));
  return best;
}

double FclChecker::worldDistance(const KinematicState& state) {
  Impl& w = *impl_;
  w.place(state, false);
  double best = std::numeric_limits<double>::infinity();
  for (const Object& a : w.robot)
    for (const Object& b : w.world)
      if (!w.skipped(a.body, b.body))
        best = std::min(best, objectDistance(*a.object, *b.object, w.options.indep_distance));
  return best;
}

std::size_t FclChecker::robotObjectCount() const { return impl_->robot.size(); }
std::size_t FclChecker::worldObjectCount() const { return impl_->world.size(); }
std::size_t FclChecker::robotTriangleCount() const { return impl_->robot_triangles; }
bool FclChecker::hasOctomap() const { return impl_->octomap; }

}  // namespace mbm
