// What the editor's viewport shows of a document, and the work behind it, without ImGui or
// GL: an orbit camera, the draw list composed from the document (through mbm::pictures, as
// `mbm render` does), and a worker thread that builds the collision world and finds the
// contacts after each edit, so the UI thread never waits for it.
#pragma once

#include <mbm/collision.h>
#include <mbm/editor_document.h>
#include <mbm/pictures.h>
#include <mbm/render.h>

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace mbm::ui {

/// Orbit camera: a target, a distance, yaw about world z and pitch above the horizon.
struct OrbitCamera {
  Vec3 target{0.4, 0.0, 0.4};
  double distance = 3.0;
  double yaw = -2.35;   // rad; the eye sits at target + distance * (cos p cos y, cos p sin y, sin p)
  double pitch = 0.45;  // rad
  double fov_y_deg = 35.0;
  bool orthographic = false;

  Camera camera() const;
  void orbit(double dyaw, double dpitch);
  /// Moves the target in the view plane by a fraction of the view's height (dx right, dy up).
  void pan(double dx, double dy);
  /// Multiplies the distance (zoom in below 1).
  void zoom(double factor);
  /// Looks at a box from the named view's direction, filling most of the view.
  void frame(NamedView view, const Vec3& lo, const Vec3& hi, double aspect);
  /// Looks at a box keeping the current direction.
  void frame(const Vec3& lo, const Vec3& hi, double aspect);
  /// The world ray through pixel (x, y) (top-left origin) of a width x height view.
  void ray(double x, double y, int width, int height, Vec3& origin, Vec3& direction) const;
  /// Pixel of a world point (top-left origin); false when behind the camera.
  bool project(const Vec3& p, int width, int height, double& x, double& y) const;
};

/// Collision results for one revision of the document.
struct CheckResult {
  std::uint64_t revision = 0;
  CollisionWorldPtr world;                 // for picking
  std::shared_ptr<const KinematicState> state;  // the robot as checked (forward kinematics done)
  std::vector<Contact> contacts;
  std::set<std::string> colliding;         // bodies in contact
  double seconds = 0;                      // how long the world and the check took
};

/// One worker thread: the newest request wins; results are picked up by the UI thread.
class CollisionWorker {
 public:
  CollisionWorker();
  ~CollisionWorker();
  CollisionWorker(const CollisionWorker&) = delete;
  CollisionWorker& operator=(const CollisionWorker&) = delete;
  /// Asks for a check of the robot at the scene's robot state in `scene` (world frame).
  void submit(std::uint64_t revision, RobotModelPtr model, PlanningScene scene);
  /// The newest finished result, if its revision is at least `min_revision`.
  std::optional<CheckResult> take(std::uint64_t min_revision);
  /// Whether a request is waiting or running.
  bool busy() const;

 private:
  void run();
  struct Job {
    std::uint64_t revision = 0;
    RobotModelPtr model;
    PlanningScene scene;
  };
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> job_;
  bool running_ = false;
  std::optional<CheckResult> result_;
  bool stop_ = false;
  std::thread thread_;
};

/// The scene as the viewport and the collision checks see it: object frames resolved with the
/// robot at its scene state, the config's base offset applied to every object (as generation
/// does). `frames[i]` maps object i's file pose to its world pose (world = frames[i] * file).
PlanningScene worldScene(const EditorDocument& doc, const RobotModelPtr& model, std::vector<Pose>* frames = nullptr);

}  // namespace mbm::ui
