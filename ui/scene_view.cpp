#include "scene_view.h"

#include <mbm/error.h>
#include <mbm/kinematics.h>
#include <mbm/scene_sampler.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace mbm::ui {

namespace {

Vec3 viewDirection(double yaw, double pitch) {
  return Vec3(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
}

}  // namespace

Camera OrbitCamera::camera() const {
  Camera c;
  c.target = target;
  c.eye = target + distance * viewDirection(yaw, pitch);
  c.up = Vec3::UnitZ();
  c.fov_y_deg = fov_y_deg;
  c.orthographic = orthographic;
  c.ortho_height = 2.0 * distance * std::tan(fov_y_deg * std::numbers::pi / 360.0);
  return c;
}

void OrbitCamera::orbit(double dyaw, double dpitch) {
  yaw = std::remainder(yaw + dyaw, 2 * std::numbers::pi);
  pitch = std::clamp(pitch + dpitch, -1.55, 1.55);
}

void OrbitCamera::pan(double dx, double dy) {
  const Vec3 back = viewDirection(yaw, pitch);
  Vec3 right = Vec3::UnitZ().cross(back);
  if (right.squaredNorm() < 1e-12) right = Vec3::UnitX();
  right.normalize();
  const Vec3 up = back.cross(right);
  const double h = 2.0 * distance * std::tan(fov_y_deg * std::numbers::pi / 360.0);
  target += (-dx * right - dy * up) * h;
}

void OrbitCamera::zoom(double factor) { distance = std::clamp(distance * factor, 0.05, 200.0); }

void OrbitCamera::frame(NamedView view, const Vec3& lo, const Vec3& hi, double aspect) {
  const Camera c = frameBox(view, lo, hi, aspect, orthographic);
  const Vec3 back = c.eye - c.target;
  target = c.target;
  distance = back.norm();
  pitch = std::asin(std::clamp(back.z() / distance, -1.0, 1.0));
  if (std::abs(back.z() / distance) > 0.999) pitch = std::copysign(1.55, back.z());  // top view: keep yaw
  else yaw = std::atan2(back.y(), back.x());
}

void OrbitCamera::frame(const Vec3& lo, const Vec3& hi, double aspect) {
  target = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * (hi - lo).norm(), 0.05);
  const double half = std::tan(fov_y_deg * std::numbers::pi / 360.0) * std::min(1.0, aspect);
  distance = std::clamp(radius / half * 1.1, 0.1, 200.0);
}

void OrbitCamera::ray(double x, double y, int width, int height, Vec3& origin, Vec3& direction) const {
  const Camera c = camera();
  const Vec3 forward = (c.target - c.eye).normalized();
  Vec3 right = forward.cross(Vec3::UnitZ());
  if (right.squaredNorm() < 1e-12) right = Vec3::UnitY().cross(forward);
  right.normalize();
  const Vec3 up = right.cross(forward);
  const double aspect = static_cast<double>(width) / std::max(1, height);
  const double sx = 2.0 * (x + 0.5) / width - 1.0, sy = 1.0 - 2.0 * (y + 0.5) / height;
  if (orthographic) {
    const double h = c.ortho_height / 2;
    origin = c.eye + sx * h * aspect * right + sy * h * up;
    direction = forward;
  } else {
    const double t = std::tan(fov_y_deg * std::numbers::pi / 360.0);
    origin = c.eye;
    direction = (forward + sx * t * aspect * right + sy * t * up).normalized();
  }
}

bool OrbitCamera::project(const Vec3& p, int width, int height, double& x, double& y) const {
  const Camera c = camera();
  const Eigen::Vector4d q = viewProjection(c, static_cast<double>(width) / std::max(1, height), 0.01, 1000.0) *
                            Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  if (q.w() <= 1e-9) return false;
  x = (q.x() / q.w() * 0.5 + 0.5) * width;
  y = (1.0 - (q.y() / q.w() * 0.5 + 0.5)) * height;
  return true;
}

CollisionWorker::CollisionWorker() : thread_([this] { run(); }) {}

CollisionWorker::~CollisionWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void CollisionWorker::submit(std::uint64_t revision, RobotModelPtr model, PlanningScene scene) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = Job{revision, std::move(model), std::move(scene)};
  }
  wake_.notify_all();
}

std::optional<CheckResult> CollisionWorker::take(std::uint64_t min_revision) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!result_ || result_->revision < min_revision) return std::nullopt;
  return result_;
}

bool CollisionWorker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return job_.has_value() || running_;
}

void CollisionWorker::run() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || job_.has_value(); });
      if (stop_) return;
      job = std::move(*job_);
      job_.reset();
      running_ = true;
    }
    CheckResult r;
    r.revision = job.revision;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      r.world = CollisionWorld::create(job.model, job.scene);
      auto state = std::make_shared<KinematicState>(job.model);
      if (!job.scene.robot_state.empty()) state->apply(job.scene.robot_state, "scene robot_state");
      forwardKinematics(*job.model, *state);
      CollisionContext ctx(r.world);
      ctx.contacts(*state, r.contacts);
      for (const Contact& c : r.contacts) {
        r.colliding.insert(c.body_a);
        r.colliding.insert(c.body_b);
      }
      r.state = std::move(state);
    } catch (const std::exception&) {
      // A scene the collision world refuses (e.g. attached to an unknown link): no world, no
      // contacts; the document's own checks report the error.
      r.world.reset();
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
    result_ = std::move(r);
  }
}

PlanningScene worldScene(const EditorDocument& doc, const RobotModelPtr& model, std::vector<Pose>* frames) {
  PlanningScene scene = doc.scene();
  std::vector<Pose> file_poses;
  for (const CollisionObject& o : scene.objects) file_poses.push_back(objectPose(o));
  KinematicState state(model);
  if (!scene.robot_state.empty()) state.apply(scene.robot_state, "scene robot_state");
  forwardKinematics(*model, state);
  resolveObjectFrames(scene, *model, state);
  const Pose& base = doc.contents().base_offset;
  if (!base.isApprox(Pose::Identity()))
    for (CollisionObject& o : scene.objects) moveObjectGlobal(o, base);
  if (frames) {
    frames->clear();
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
      frames->push_back(objectPose(scene.objects[i]) * file_poses[i].inverse());
  }
  return scene;
}

}  // namespace mbm::ui
