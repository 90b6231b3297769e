// Pictures of problems: what is drawn, in which colours, from where.
#include <mbm/collision.h>
#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/pictures.h>
#include <mbm/planning.h>
#include <mbm/problem_check.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

namespace mbm {

namespace fs = std::filesystem;

namespace {

using Rgba = std::array<float, 4>;

constexpr Rgba kRobotGrey{0.76f, 0.77f, 0.79f, 1.0f};
constexpr Rgba kCollisionRed{0.90f, 0.12f, 0.10f, 1.0f};
// The goal ghost's teal stands apart from the built-in robots' own colours (white, grey, blue,
// orange) and from the collisions' red.
constexpr Rgba kGoalGhost{0.05f, 0.74f, 0.62f, 0.42f};
constexpr int kGoalGhostGroup = 1;  // DrawItem::ghost of the goal (and of see-through OctoMap cells)
constexpr Rgba kPathGhost{0.42f, 0.50f, 0.66f, 0.20f};
constexpr Rgba kRegionYellow{0.92f, 0.86f, 0.18f, 0.30f};
constexpr Rgba kTraceOrange{0.98f, 0.50f, 0.08f, 1.0f};
constexpr Rgba kPointDark{0.10f, 0.11f, 0.14f, 1.0f};
constexpr Rgba kPointLight{0.93f, 0.94f, 0.97f, 1.0f};
// Large objects (shelves, tables, walls, kitchen units) in wood tones close to each other, so
// that neighbouring parts stay apart without the scene turning into a patchwork.
constexpr Rgba kStructures[] = {{0.80f, 0.68f, 0.52f, 1.0f}, {0.74f, 0.63f, 0.50f, 1.0f},
                                {0.84f, 0.74f, 0.60f, 1.0f}, {0.77f, 0.70f, 0.60f, 1.0f}};
// Small objects (what a robot grasps or reaches around) in colours apart from the robot's
// grey, the goal's blue and the collisions' red.
constexpr Rgba kItemColours[] = {{0.96f, 0.62f, 0.16f, 1.0f}, {0.18f, 0.64f, 0.58f, 1.0f},
                                 {0.60f, 0.44f, 0.80f, 1.0f}, {0.50f, 0.72f, 0.26f, 1.0f},
                                 {0.94f, 0.80f, 0.22f, 1.0f}};

std::string grouped(std::size_t n);

Rgba withAlpha(Rgba c, float a) {
  c[3] = a;
  return c;
}

std::uint64_t fnv(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// Corners of a mesh's bounds under a transform, folded into lo/hi.
void extendBounds(const DrawItem& item, Vec3& lo, Vec3& hi) {
  const auto& a = item.mesh->lo;
  const auto& b = item.mesh->hi;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c(k & 1 ? b.x() : a.x(), k & 2 ? b.y() : a.y(), k & 4 ? b.z() : a.z());
    const Vec3 p = item.pose * c.cwiseProduct(item.scale);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

// The largest extent of an object's shapes (m), planes and meshes by their bounds.
double objectSize(const CollisionObject& o) {
  double size = 0;
  for (const Shape& s : o.shapes) {
    if (s.type == Shape::Type::Plane) return 1e9;
    const RenderMeshPtr m = meshForShape(s);
    if (m) size = std::max(size, static_cast<double>((m->hi - m->lo).maxCoeff()));
  }
  return size;
}

Rgba objectColour(const PlanningScene& scene, const CollisionObject& o) {
  if (const ObjectColor* c = scene.findColor(o.id))
    return {static_cast<float>(c->rgba[0]), static_cast<float>(c->rgba[1]), static_cast<float>(c->rgba[2]),
            static_cast<float>(c->rgba[3])};
  if (objectSize(o) >= 0.3) return kStructures[fnv(o.id) % std::size(kStructures)];
  return kItemColours[fnv(o.id) % std::size(kItemColours)];
}

std::set<std::string> collidingBodies(CollisionContext& ctx, const KinematicState& state) {
  std::vector<Contact> contacts;
  ctx.contacts(state, contacts);
  std::set<std::string> out;
  for (const Contact& c : contacts) {
    out.insert(c.body_a);
    out.insert(c.body_b);
  }
  return out;
}

// Joint-space interpolation along a stored path, by distance (continuous joints the short way).
class PathSampler {
 public:
  PathSampler(const RobotModel& model, const ProblemData& p)
      : names_(p.path_joints), points_(p.path),
        source_(!p.path_file.empty() ? p.path_file.string() : p.label.empty() ? "path" : p.label) {
    for (const auto& n : names_) {
      const int j = model.jointIndex(n);
      if (j < 0 || model.variableIndex(n) < 0)
        throw InputError(source_, "joint_trajectory.joint_names", "the robot has no joint '" + n + "'");
      wraps_.push_back(model.joint(j).wraps());
    }
    for (std::size_t i = 0; i < points_.size(); ++i)
      for (Eigen::Index k = 0; k < points_[i].size(); ++k)
        if (!std::isfinite(points_[i][k]))
          throw InputError(source_, "joint_trajectory.points[" + std::to_string(i) + "].positions[" + std::to_string(k) + "]",
                           "expected a finite number");
    cumulative_.push_back(0.0);
    for (std::size_t i = 1; i < points_.size(); ++i)
      cumulative_.push_back(cumulative_.back() + delta(points_[i - 1], points_[i]).norm());
  }
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  /// Joint values at fraction s in [0, 1] of the path's length.
  VecX at(double s) const {
    if (points_.size() == 1 || length() <= 0) return points_.front();
    const double d = std::clamp(s, 0.0, 1.0) * length();
    std::size_t i = 1;
    while (i + 1 < points_.size() && cumulative_[i] < d) ++i;
    const double seg = cumulative_[i] - cumulative_[i - 1];
    const double t = seg > 0 ? (d - cumulative_[i - 1]) / seg : 1.0;
    return points_[i - 1] + t * delta(points_[i - 1], points_[i]);
  }
  void apply(KinematicState& state, const VecX& values) const {
    state.setNamedPositions(names_, std::vector<double>(values.data(), values.data() + values.size()), source_);
  }

 private:
  VecX delta(const VecX& a, const VecX& b) const {
    VecX d = b - a;
    for (std::size_t k = 0; k < wraps_.size(); ++k)
      if (wraps_[k]) d[static_cast<Eigen::Index>(k)] = std::remainder(d[static_cast<Eigen::Index>(k)], 2 * std::numbers::pi);
    return d;
  }
  std::vector<std::string> names_;
  std::vector<VecX> points_;
  std::string source_;  // the path file, for messages
  std::vector<bool> wraps_;
  std::vector<double> cumulative_;
};

RenderMeshPtr unitCylinder() {
  Shape s;
  s.type = Shape::Type::Cylinder;
  s.dimensions = {1.0, 1.0};
  return meshForShape(s);
}

class Composer {
 public:
  Composer(const ProblemData& p, const PictureOptions& o) : p_(p), o_(o), model_(*p.model) {}

  Picture& picture() { return out_; }

  std::uint32_t nameId(const std::string& name) {
    out_.id_names.push_back(name);
    return static_cast<std::uint32_t>(out_.id_names.size());
  }

  void add(DrawItem item, const std::string& name) {
    item.id = nameId(name);
    out_.list.items.push_back(std::move(item));
  }

  // The robot at `state`; colour: nullopt keeps its own colours; bodies in `colliding` red.
  // With `unmoved_from`, links (and attached objects) at the same pose there are left out: a
  // ghost shows only what moves.
  void addRobot(const KinematicState& state, const std::string& tag, std::optional<Rgba> colour, int ghost,
                const std::set<std::string>& colliding, const PlanningScene& scene, const KinematicState& scene_state,
                const KinematicState* unmoved_from = nullptr) {
    const auto& pieces = o_.collision_geometry ? p_.look->collision() : p_.look->visual();
    auto moved = [&](int link) {
      return !unmoved_from || !state.linkPose(link).isApprox(unmoved_from->linkPose(link), 1e-9);
    };
    for (std::size_t l = 0; l < pieces.size(); ++l) {
      if (!moved(static_cast<int>(l))) continue;
      const bool red = colliding.count(model_.links()[l].name) > 0;
      for (const LinkPiece& piece : pieces[l]) {
        DrawItem item;
        item.mesh = piece.mesh;
        item.pose = state.linkPose(static_cast<int>(l)) * piece.origin;
        item.ghost = ghost;
        if (red) {
          item.colour = colour ? withAlpha(kCollisionRed, std::min(1.0f, (*colour)[3] + 0.25f)) : kCollisionRed;
        } else if (colour) {
          item.colour = *colour;
        } else {
          item.colour = piece.colour;
          item.mesh_colours = piece.mesh_colours;
        }
        add(std::move(item), tag + ":" + model_.links()[l].name);
      }
    }
    // Attached objects ride on their links.
    for (const AttachedObject& a : scene.robot_state.attached) {
      const int link = model_.linkIndex(a.link_name);
      if (link < 0 || !moved(link)) continue;
      const std::string& frame = a.object.frame_id;
      const Pose frame_in_link = (frame.empty() || frame == a.link_name)
                                     ? Pose::Identity()
                                     : scene_state.linkPose(link).inverse() * sceneFramePose(frame, model_, scene_state, scene);
      const bool red = colliding.count(a.object.id) > 0;
      for (std::size_t i = 0; i < a.object.shapes.size(); ++i) {
        DrawItem item;
        item.mesh = meshForShape(a.object.shapes[i]);
        item.pose = state.linkPose(link) * frame_in_link * a.object.pose *
                    (i < a.object.shape_poses.size() ? a.object.shape_poses[i] : Pose::Identity());
        item.ghost = ghost;
        const Rgba own = objectColour(scene, a.object);
        item.colour = red ? kCollisionRed : colour ? withAlpha(own, (*colour)[3]) : own;
        add(std::move(item), "attached:" + a.object.id);
      }
    }
  }

  void addObjects(const PlanningScene& scene, const KinematicState& scene_state, const std::set<std::string>& colliding) {
    for (const CollisionObject& o : scene.objects) {
      const Pose frame = sceneFramePose(o.frame_id, model_, scene_state, scene);
      const Rgba colour = colliding.count(o.id) ? Rgba{0.95f, 0.45f, 0.42f, 1.0f} : objectColour(scene, o);
      for (std::size_t i = 0; i < o.shapes.size(); ++i) {
        DrawItem item;
        item.mesh = o.shapes[i].type == Shape::Type::Mesh ? meshForShape(o.shapes[i]) : meshForShape(o.shapes[i]);
        item.pose = frame * o.pose * (i < o.shape_poses.size() ? o.shape_poses[i] : Pose::Identity());
        item.colour = colour;
        add(std::move(item), "object:" + o.id);
      }
    }
  }

  void addAxes(const Pose& pose, double length, double radius) {
    const RenderMeshPtr cyl = unitCylinder();
    const Rgba colours[3] = {{0.92f, 0.22f, 0.2f, 1.0f}, {0.2f, 0.72f, 0.25f, 1.0f}, {0.2f, 0.35f, 0.95f, 1.0f}};
    for (int axis = 0; axis < 3; ++axis) {
      DrawItem item;
      item.mesh = cyl;
      Mat3 R = Mat3::Identity();
      if (axis == 0) R = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
      if (axis == 1) R = Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
      Pose local = Pose::Identity();
      local.linear() = R;
      local.translation() = R * Vec3(0, 0, length / 2);
      item.pose = pose * local;
      item.scale = Vec3(radius, radius, length);
      item.colour = colours[axis];
      item.unlit = true;
      add(std::move(item), "frame");
    }
  }

  void addTrace(const std::vector<Vec3>& points, double radius) {
    const RenderMeshPtr cyl = unitCylinder();
    for (std::size_t i = 1; i < points.size(); ++i) {
      const Vec3 d = points[i] - points[i - 1];
      const double len = d.norm();
      if (len < 1e-6) continue;
      DrawItem item;
      item.mesh = cyl;
      item.pose = Pose::Identity();
      item.pose.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d / len).toRotationMatrix();
      item.pose.translation() = 0.5 * (points[i] + points[i - 1]);
      item.scale = Vec3(radius, radius, len + radius);  // overlapping a little: no gaps at bends
      item.colour = kTraceOrange;
      item.unlit = true;
      add(std::move(item), "trace");
    }
  }

  // A sensed scene: the OctoMap's cells (see-through over a cloud) and the cloud's points, with
  // their legend. See-through cells share the goal ghost's group: of the two, only the surface
  // nearest the eye shows (a goal behind a wall is hidden by it, as by a solid wall; one in
  // front of the cells is not tinted by them), and the points and the start show through.
  void addSensed(const SensedLook& s) {
    if (s.cells) {
      DrawItem item;
      item.mesh = s.cells;
      item.mesh_colours = true;
      item.colour = {1.0f, 1.0f, 1.0f, s.translucent ? 0.72f : 1.0f};
      if (s.translucent) item.ghost = kGoalGhostGroup;
      add(std::move(item), "octomap");
      char cm[32], lo[32], hi[32];
      std::snprintf(cm, sizeof cm, "%.3g cm", s.resolution * 100);
      std::snprintf(lo, sizeof lo, "%.2f", s.z_low);
      std::snprintf(hi, sizeof hi, "%.2f", s.z_high);
      out_.legend.push_back({heightColour(0), "OctoMap, " + grouped(s.cell_count) + " cells of " + cm + ": low z " + lo + " m"});
      out_.legend.push_back({heightColour(1), std::string("... coloured by height: high z ") + hi + " m"});
    } else {
      out_.legend.push_back({heightColour(0.5), "OctoMap: no occupied cell"});
    }
    if (s.points) {
      DrawItem item;
      item.mesh = s.points;
      item.mesh_colours = true;
      // Dark points on the light background, light ones on the dark.
      item.colour = o_.background == DrawList::Background::Dark ? kPointLight : kPointDark;
      out_.legend.push_back({item.colour, "point cloud: " + grouped(s.point_count) + " points"});
      add(std::move(item), "cloud");
    }
  }

  void addRegions(const MotionPlanRequest& request, const KinematicState& scene_state, const PlanningScene& scene) {
    if (request.goal_constraints.empty()) return;
    const Constraints& goal = request.goal_constraints.front();
    for (const PositionConstraint& pc : goal.position_constraints) {
      const Pose frame = sceneFramePose(pc.frame_id, model_, scene_state, scene);
      for (std::size_t i = 0; i < pc.region.size(); ++i) {
        DrawItem item;
        item.mesh = meshForShape(pc.region[i]);
        item.pose = frame * (i < pc.region_poses.size() ? pc.region_poses[i] : Pose::Identity());
        item.colour = kRegionYellow;
        add(std::move(item), "region");
        if (o_.frames) {
          Pose axes = item.pose;
          for (const OrientationConstraint& oc : goal.orientation_constraints)
            if (oc.link_name == pc.link_name) axes.linear() = (sceneFramePose(oc.frame_id, model_, scene_state, scene).linear() *
                                                               oc.orientation.toRotationMatrix());
          addAxes(axes, 0.08, 0.003);
        }
      }
    }
    if (!goal.position_constraints.empty()) out_.legend.push_back({kRegionYellow, "goal region"});
  }

 private:
  const ProblemData& p_;
  const PictureOptions& o_;
  const RobotModel& model_;
  Picture out_;
};

// 39012 -> "39,012".
std::string grouped(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string joinNames(const std::set<std::string>& names, std::size_t most) {
  std::string s;
  std::size_t n = 0;
  for (const auto& name : names) {
    if (n == most) {
      s += ", ...";
      break;
    }
    s += (n++ ? ", " : "") + name;
  }
  return s;
}

// Keeps only the robot's and attached objects' names of a contact set (links), and the objects'.
std::set<std::string> robotBodies(const std::set<std::string>& bodies, const RobotModel& model,
                                  const PlanningScene& scene) {
  std::set<std::string> out;
  for (const auto& b : bodies) {
    bool attached = false;
    for (const auto& a : scene.robot_state.attached) attached |= a.object.id == b;
    if (model.linkIndex(b) >= 0 || attached) out.insert(b);
  }
  return out;
}

}  // namespace

PictureState parsePictureState(const std::string& name, const std::string& field) {
  if (name == "start") return PictureState::Start;
  if (name == "goal") return PictureState::Goal;
  if (name == "both") return PictureState::Both;
  if (name == "path") return PictureState::Path;
  throw InputError(field, "", "expected start, goal, both or path, got '" + name + "'");
}

std::shared_ptr<const RobotLook> RobotLook::create(const RobotModel& model) {
  auto look = std::make_shared<RobotLook>();
  for (const LinkModel& link : model.links()) {
    std::vector<LinkPiece> collision;
    Rgba link_colour = kRobotGrey;
    for (const LinkGeometry& v : link.visual)
      if (v.has_colour) {
        link_colour = v.rgba;
        break;
      }
    for (const LinkGeometry& g : link.collision) {
      LinkPiece piece;
      piece.mesh = meshForShape(g.shape);
      piece.origin = g.origin;
      piece.colour = link_colour;
      if (piece.mesh) collision.push_back(std::move(piece));
    }
    std::vector<LinkPiece> visual;
    bool failed = false;
    for (const LinkGeometry& v : link.visual) {
      LinkPiece piece;
      piece.origin = v.origin;
      piece.colour = v.has_colour ? v.rgba : kRobotGrey;
      if (v.shape.type == Shape::Type::Mesh) {
        try {
          if (v.shape.mesh_file.empty()) throw InputError(v.shape.mesh_resource, "", "not found");
          piece.mesh = loadVisualMesh(v.shape.mesh_file, v.shape.mesh_scale);
          piece.mesh_colours = !v.has_colour && piece.mesh->has_colours;
        } catch (const InputError& e) {
          warn(std::string("robot ") + model.name() + ": link " + link.name + ": visual mesh: " + e.what() +
               "; the link is drawn with its collision geometry");
          failed = true;
          break;
        }
      } else {
        piece.mesh = meshForShape(v.shape);
      }
      visual.push_back(std::move(piece));
    }
    if (failed || visual.empty()) visual = collision;
    look->visual_.push_back(std::move(visual));
    look->collision_.push_back(std::move(collision));
  }
  return look;
}

Picture composeProblem(const ProblemData& p, const PictureOptions& o) {
  MBM_ASSERT(p.model && p.look);
  const RobotModel& model = *p.model;
  const PlanningScene scene = p.request ? withStartAttachments(p.scene, *p.request) : p.scene;
  KinematicState scene_state(p.model);
  if (!p.scene.robot_state.empty()) scene_state.apply(p.scene.robot_state, p.label + " scene robot_state");
  forwardKinematics(model, scene_state);

  KinematicState start(p.model);
  if (p.request) applyStartState(p.scene, *p.request, start, p.label.empty() ? "request" : p.label);
  else if (!p.scene.robot_state.empty()) start.apply(p.scene.robot_state, "scene robot_state");
  forwardKinematics(model, start);
  KinematicState goal = start;
  const bool has_goal = p.request && applyGoalJoints(*p.request, goal, p.label.empty() ? "request" : p.label);
  forwardKinematics(model, goal);

  const bool want_path = o.state == PictureState::Path;
  if (want_path && p.path.empty())
    throw InputError(p.label.empty() ? "problem" : p.label, "--state path", "the problem has no stored path (pathNNNN.yaml)");

  Composer c(p, o);
  Picture& out = c.picture();
  out.list.background = o.background;
  // The collision world is made only when something needs checking (not when the caller
  // knows the collisions and there is no path to draw).
  std::optional<CollisionContext> context;
  const auto ctx = [&]() -> CollisionContext& {
    if (!context) context.emplace(CollisionWorld::create(p.model, scene));
    return *context;
  };
  if (o.known_start_collisions && (!has_goal || o.known_goal_collisions)) {
    out.start_collisions = *o.known_start_collisions;
    if (has_goal) out.goal_collisions = *o.known_goal_collisions;
  } else {
    out.start_collisions = collidingBodies(ctx(), start);
    if (has_goal) out.goal_collisions = collidingBodies(ctx(), goal);
  }

  const bool show_start = o.state != PictureState::Goal;
  const bool show_goal = has_goal && o.state != PictureState::Start;
  std::set<std::string> object_hits;
  auto noteObjects = [&](const std::set<std::string>& bodies) {
    for (const auto& b : bodies)
      if (scene.findObject(b)) object_hits.insert(b);
  };
  if (show_start) noteObjects(out.start_collisions);
  if (show_goal) noteObjects(out.goal_collisions);
  c.addObjects(scene, scene_state, object_hits);
  if (p.sensed) c.addSensed(*p.sensed);

  const GroupModel* group = p.request ? model.findGroup(p.request->group_name) : nullptr;
  std::vector<int> tips = group ? group->tips : std::vector<int>{};

  if (o.robot) {
    if (o.state == PictureState::Goal && has_goal) {
      c.addRobot(goal, "goal", std::nullopt, 0, out.goal_collisions, scene, scene_state);
    } else if (show_start) {
      c.addRobot(start, "start", std::nullopt, 0, out.start_collisions, scene, scene_state);
    }
    if (want_path) {
      const PathSampler sampler(model, p);
      KinematicState s = start;
      for (int k = 1; k <= o.path_ghosts; ++k) {
        sampler.apply(s, sampler.at(static_cast<double>(k) / (o.path_ghosts + 1)));
        forwardKinematics(model, s);
        c.addRobot(s, "path:" + std::to_string(k), kPathGhost, 10 + k, collidingBodies(ctx(), s), scene, scene_state,
                   &start);
      }
      for (int tip : tips) {
        std::vector<Vec3> trace;
        const int samples = 160;
        for (int k = 0; k <= samples; ++k) {
          sampler.apply(s, sampler.at(static_cast<double>(k) / samples));
          forwardKinematics(model, s);
          trace.push_back(s.linkPose(tip).translation());
        }
        c.addTrace(trace, 0.005);
      }
    }
    if (show_goal && o.state != PictureState::Goal)
      c.addRobot(goal, "goal", kGoalGhost, kGoalGhostGroup, out.goal_collisions, scene, scene_state,
                 o.state == PictureState::Start ? nullptr : &start);
    if (o.frames) {
      c.addAxes(Pose::Identity(), 0.2, 0.005);  // kept only when near the rest (below)
      for (int tip : tips) {
        if (o.state != PictureState::Goal) c.addAxes(start.linkPose(tip), 0.08, 0.003);
        if (show_goal) c.addAxes(goal.linkPose(tip), 0.08, 0.003);
      }
    }
  }
  if (p.request && o.state != PictureState::Start) c.addRegions(*p.request, scene_state, scene);

  // The legend, in drawing order.
  std::vector<std::pair<Rgba, std::string>> legend;
  if (o.robot) {
    if (o.state == PictureState::Goal && has_goal) legend.push_back({kRobotGrey, "goal"});
    else if (show_start) legend.push_back({kRobotGrey, "start"});
    if (want_path) {
      legend.push_back({withAlpha(kPathGhost, 0.5f), "path"});
      legend.push_back({kTraceOrange, "tip trace"});
    }
    if (show_goal && o.state != PictureState::Goal) legend.push_back({withAlpha(kGoalGhost, 0.6f), "goal"});
    std::set<std::string> hits;
    if (show_start && o.state != PictureState::Goal) {
      auto r = robotBodies(out.start_collisions, model, scene);
      hits.insert(r.begin(), r.end());
    }
    if (show_goal) {
      auto r = robotBodies(out.goal_collisions, model, scene);
      hits.insert(r.begin(), r.end());
    }
    if (!hits.empty()) legend.push_back({kCollisionRed, "in collision: " + joinNames(hits, 3)});
  }
  legend.insert(legend.end(), out.legend.begin(), out.legend.end());
  out.legend = std::move(legend);

  // Bounds of everything but planes, then the floor and the camera.
  Vec3 lo = Vec3::Constant(1e30), hi = Vec3::Constant(-1e30);
  for (const DrawItem& item : out.list.items) {
    if (!item.mesh || item.mesh->positions.empty() || out.id_names[item.id - 1] == "frame") continue;
    if ((item.mesh->hi - item.mesh->lo).cast<double>().cwiseProduct(item.scale).maxCoeff() > 9.0) continue;
    extendBounds(item, lo, hi);
  }
  if (lo.x() > hi.x()) lo = hi = Vec3::Zero();
  // The world frame far from everything (a robot on a raised mount) would sit at the picture's
  // edge, cut: left out then.
  const Vec3 margin = Vec3::Constant(0.25);
  if ((Vec3::Zero() - (lo - margin)).minCoeff() < 0 || ((hi + margin) - Vec3::Zero()).minCoeff() < 0) {
    std::vector<DrawItem> kept;
    for (DrawItem& item : out.list.items)
      if (out.id_names[item.id - 1] != "frame" || item.pose.translation().norm() > 0.25) kept.push_back(std::move(item));
    out.list.items = std::move(kept);
  }
  out.lo = lo;
  out.hi = hi;
  out.list.grid_height = std::min(0.0, lo.z());
  out.list.grid_centre = Eigen::Vector2d(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()));
  out.list.grid_extent = std::max(1.5, 0.9 * std::max(hi.x() - lo.x(), hi.y() - lo.y()) + 0.5);
  const double aspect = static_cast<double>(std::max(1, o.width)) / std::max(1, o.height);
  out.camera = o.camera ? *o.camera : frameBox(o.view, lo, hi, aspect, o.orthographic);
  if (o.camera && o.orthographic) {
    out.camera.orthographic = true;
    out.camera.ortho_height = std::max(0.1, (hi - lo).norm());
  }
  out.title = p.label;
  return out;
}

Image drawPicture(Renderer& renderer, const Picture& picture, const PictureOptions& o) {
  Image img = renderer.render(picture.list, picture.camera, {o.width, o.height, 4});
  if (!o.legend) return img;
  const TextPainter* text = TextPainter::standard();
  const bool dark = o.background == DrawList::Background::Dark;
  const Rgba8 ink = dark ? Rgba8{235, 236, 240, 255} : Rgba8{32, 34, 40, 255};
  const Rgba8 panel = dark ? Rgba8{20, 22, 26, 190} : Rgba8{255, 255, 255, 200};
  const float px = std::clamp(static_cast<float>(o.height) / 34.0f, 10.0f, 30.0f);
  const int pad = static_cast<int>(px * 0.5f);
  const int line = static_cast<int>(px * 1.35f);
  if (text && !picture.title.empty()) {
    const int w = text->textWidth(picture.title, px);
    fillRect(img, pad, pad, w + 2 * pad, line + pad, panel);
    text->drawText(img, 2 * pad, pad + pad / 2, picture.title, px, ink);
  }
  if (picture.legend.empty()) return img;
  int width = 0;
  for (const auto& [colour, label] : picture.legend) width = std::max(width, text ? text->textWidth(label, px) : 0);
  const int swatch = static_cast<int>(px);
  const int box_w = 3 * pad + swatch + width + pad;
  const int box_h = static_cast<int>(picture.legend.size()) * line + pad;
  const int x0 = pad, y0 = o.height - pad - box_h;
  fillRect(img, x0, y0, box_w, box_h, panel);
  int y = y0 + pad / 2 + (line - swatch) / 2;
  for (const auto& [colour, label] : picture.legend) {
    // Swatches as the colour reads in the picture: over the panel with its alpha.
    const Rgba8 c{static_cast<std::uint8_t>(std::lround(colour[0] * 255)), static_cast<std::uint8_t>(std::lround(colour[1] * 255)),
                  static_cast<std::uint8_t>(std::lround(colour[2] * 255)),
                  static_cast<std::uint8_t>(std::lround(std::max(0.35f, colour[3]) * 255))};
    fillRect(img, x0 + pad - 1, y - 1, swatch + 2, swatch + 2, Rgba8{ink[0], ink[1], ink[2], 120});
    fillRect(img, x0 + pad, y, swatch, swatch, dark ? Rgba8{40, 42, 48, 255} : Rgba8{255, 255, 255, 255});
    fillRect(img, x0 + pad, y, swatch, swatch, c);
    if (text) text->drawText(img, x0 + 2 * pad + swatch, y - (line - swatch) / 2 + pad / 4, label, px, ink);
    y += line;
  }
  return img;
}

Image renderProblem(Renderer& renderer, const ProblemData& problem, const PictureOptions& options) {
  return drawPicture(renderer, composeProblem(problem, options), options);
}

std::vector<Image> renderPathFrames(Renderer& renderer, const ProblemData& p, const PictureOptions& o, int frames) {
  if (p.path.empty())
    throw InputError(p.label.empty() ? "problem" : p.label, "--frames", "the problem has no stored path (pathNNNN.yaml)");
  if (frames < 1) throw InputError("--frames", "", "expected at least 1 frame, got " + std::to_string(frames));
  // One camera for every frame: the one that frames the whole motion.
  PictureOptions whole = o;
  whole.state = PictureState::Path;
  whole.path_ghosts = std::max(5, std::min(frames, 24));
  const Picture overview = composeProblem(p, whole);
  const PathSampler sampler(*p.model, p);
  std::vector<Image> out;
  for (int k = 0; k < frames; ++k) {
    const double s = frames == 1 ? 0.0 : static_cast<double>(k) / (frames - 1);
    ProblemData at = p;
    // The frame's state becomes the start of a problem without a path; the goal stays.
    KinematicState state(p.model);
    if (p.request) applyStartState(p.scene, *p.request, state);
    sampler.apply(state, sampler.at(s));
    if (at.request) {
      RobotStateMsg& msg = at.request->start_state;
      msg.joint_names.clear();
      msg.joint_positions.clear();
      for (int v = 0; v < p.model->variableCount(); ++v) {
        msg.joint_names.push_back(p.model->variableName(v));
        msg.joint_positions.push_back(state.position(v));
      }
      msg.is_diff = false;
    }
    at.path.clear();
    at.label = p.label + (p.label.empty() ? "" : "  ") + "frame " + std::to_string(k + 1) + "/" + std::to_string(frames);
    PictureOptions fo = o;
    fo.state = PictureState::Both;
    fo.camera = overview.camera;
    fo.orthographic = overview.camera.orthographic;
    Picture pic = composeProblem(at, fo);
    pic.camera = overview.camera;
    pic.list.grid_centre = overview.list.grid_centre;
    pic.list.grid_extent = overview.list.grid_extent;
    pic.list.grid_height = overview.list.grid_height;
    // The tips' trace of the whole path, in every frame.
    for (const DrawItem& item : overview.list.items)
      if (item.id > 0 && overview.id_names[item.id - 1] == "trace") pic.list.items.push_back(item);
    for (auto& entry : pic.legend)
      if (entry.second == "start") entry.second = "robot";
    pic.legend.insert(pic.legend.begin() + 1, {kTraceOrange, "tip trace"});
    out.push_back(drawPicture(renderer, pic, fo));
  }
  return out;
}

Image filmstrip(const std::vector<Image>& frames, int tile_width, int columns) {
  if (frames.empty()) return {};
  columns = std::max(1, std::min<int>(columns, static_cast<int>(frames.size())));
  const int tile_height = std::max(1, static_cast<int>(std::lround(static_cast<double>(tile_width) * frames[0].height / frames[0].width)));
  const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
  const int gap = 4;
  Image out(columns * tile_width + (columns + 1) * gap, rows * tile_height + (rows + 1) * gap, Rgba8{250, 250, 252, 255});
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    blitImage(out, resizeImage(frames[i], tile_width, tile_height), gap + col * (tile_width + gap),
              gap + row * (tile_height + gap));
  }
  return out;
}

Image contactSheet(Renderer& renderer, const std::vector<ProblemData>& problems, const std::vector<std::string>& labels,
                   const PictureOptions& options, int columns, int tile_width, int tile_height) {
  MBM_ASSERT(labels.size() == problems.size());
  if (problems.empty()) return {};
  columns = std::max(1, std::min<int>(columns, static_cast<int>(problems.size())));
  const int rows = (static_cast<int>(problems.size()) + columns - 1) / columns;
  const int gap = 4;
  const bool dark = options.background == DrawList::Background::Dark;
  Image out(columns * tile_width + (columns + 1) * gap, rows * tile_height + (rows + 1) * gap,
            dark ? Rgba8{12, 13, 16, 255} : Rgba8{250, 250, 252, 255});
  PictureOptions o = options;
  o.width = tile_width;
  o.height = tile_height;
  o.legend = false;
  const TextPainter* text = TextPainter::standard();
  const float label_px = std::clamp(static_cast<float>(tile_height) / 14.0f, 10.0f, 28.0f);
  for (std::size_t i = 0; i < problems.size(); ++i) {
    Image tile = renderProblem(renderer, problems[i], o);
    if (text) {
      // A long label shrinks to fit the tile (down to 8 px), then is cut by the tile's edge.
      float px = label_px;
      const float fit = px * static_cast<float>(tile_width) * 0.96f /
                        static_cast<float>(std::max(1, text->textWidth(labels[i], px) + static_cast<int>(px * 0.7f)));
      px = std::max(8.0f, std::min(px, fit));
      const int pad = static_cast<int>(px * 0.35f);
      const int w = text->textWidth(labels[i], px);
      fillRect(tile, 0, 0, w + 2 * pad, static_cast<int>(px * 1.3f) + pad, dark ? Rgba8{20, 22, 26, 200} : Rgba8{255, 255, 255, 210});
      text->drawText(tile, pad, pad / 2, labels[i], px, dark ? Rgba8{235, 236, 240, 255} : Rgba8{32, 34, 40, 255});
    }
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    blitImage(out, tile, gap + col * (tile_width + gap), gap + row * (tile_height + gap));
  }
  return out;
}

std::vector<int> datasetProblemNumbers(const fs::path& dir) {
  std::vector<int> out;
  for (const ProblemFiles& f : listProblems(dir)) out.push_back(std::stoi(f.name));
  return out;
}

ProblemData loadDatasetProblem(const fs::path& dir, int index, const ResourceResolver& resolver,
                               const RobotModelPtr& model, const std::shared_ptr<const RobotLook>& look, bool sensed) {
  const std::vector<ProblemFiles> files = listProblems(dir);
  for (const ProblemFiles& f : files) {
    if (std::stoi(f.name) != index) continue;
    ProblemData p;
    p.model = model;
    p.look = look;
    if (sensed) {
      const fs::path scene = dir / ("scene_sensed" + f.name + ".yaml");
      if (!fs::exists(scene))
        throw InputError(scene.string(), "--sensed",
                         "no sensed scene for problem " + std::to_string(index) + ": make it with `mbm sense " +
                             dir.string() + "`");
      p.scene = loadPlanningScene(scene, resolver);
      const fs::path pcd = dir / ("scene_pcd" + f.name + ".pcd");
      p.sensed = makeSensedLook(model, p.scene, fs::exists(pcd) ? readPcd(pcd) : std::vector<Eigen::Vector3f>{});
    } else {
      p.scene = loadPlanningScene(f.scene, resolver);
    }
    p.request = loadMotionPlanRequest(f.request, resolver);
    const fs::path path_file = dir / ("path" + f.name + ".yaml");
    if (fs::exists(path_file)) {
      std::tie(p.path_joints, p.path) = loadTrajectory(path_file);
      p.path_file = path_file;
    }
    std::string name = fs::absolute(dir).lexically_normal().filename().string();
    if (name.empty()) name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
    p.label = name + ", problem " + std::to_string(index) + (sensed ? ", sensed scene" : "");
    return p;
  }
  const std::string have = files.empty() ? "none"
                                         : std::to_string(std::stoi(files.front().name)) + " to " +
                                               std::to_string(std::stoi(files.back().name));
  throw InputError(dir.string(), "--problem", "no problem " + std::to_string(index) + " (the folder holds problems " + have + ")");
}

int renderDatasetPictures(Renderer& renderer, const fs::path& dir, const ResourceResolver& resolver,
                          const RobotModelPtr& model, const PictureOptions& options, bool all) {
  const auto look = RobotLook::create(*model);
  int written = 0;
  for (const ProblemFiles& f : listProblems(dir)) {
    const fs::path png = dir / ("scene" + f.name + ".png");
    if (all || !fs::exists(png)) {
      const ProblemData p = loadDatasetProblem(dir, std::stoi(f.name), resolver, model, look);
      savePng(renderProblem(renderer, p, options), png);
      ++written;
    }
    // A sensed problem: its sensed scene's picture too.
    const fs::path sensed_png = dir / ("scene_sensed" + f.name + ".png");
    if (fs::exists(dir / ("scene_sensed" + f.name + ".yaml")) && (all || !fs::exists(sensed_png))) {
      const ProblemData p = loadDatasetProblem(dir, std::stoi(f.name), resolver, model, look, /*sensed=*/true);
      savePng(renderProblem(renderer, p, options), sensed_png);
      ++written;
    }
  }
  return written;
}

}  // namespace mbm
