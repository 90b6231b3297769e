// Enclosing sphere models of a robot's links: the certificate layer of collision checking.
//
// Per link, a few spheres (link frame) whose union holds every point of the link's collision
// geometry as the checker sees it: primitives as they are, convex meshes as their hull,
// concave meshes as their solid (inside the hull of their vertices). When no sphere of the
// robot meets an obstacle (or another link's spheres, for the pairs that are checked), the
// state is certainly free; otherwise the exact check decides (collision.h). So a looser model
// only costs time, never an answer.
//
//   SphereModelPtr spheres = sphereModelFor(model);    // cached: beside the robot, or fitted
//   SphereModel fitted = fitSphereModel(*model, {});    // what `mbm robot fit-spheres` writes
//   writeSphereModel(fitted, "assets/robots/panda/panda.spheres.yaml");
#pragma once

#include <mbm/math.h>
#include <mbm/robot_model.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mbm {

/// One sphere of a link (not `Sphere`: primitive_fit.h's mbm::Sphere, a posed primitive, has
/// that name; two classes of one name in one program would break the one-definition rule).
struct CollisionSphere {
  Vec3 centre = Vec3::Zero();  // link frame (m)
  double radius = 0.0;         // m
};

/// One link's spheres and how well they fit.
struct LinkSpheres {
  std::vector<CollisionSphere> spheres;  // empty: the link has no collision geometry
  /// Volume of the geometry enclosed (m^3): primitives' own volumes, meshes' hull volumes
  /// (summed over the link's geometries; overlaps counted twice).
  double geometry_volume = 0.0;
  /// Volume of the union of the spheres (m^3, estimated by sampling; 0 without spheres).
  double sphere_volume = 0.0;
  double volumeRatio() const { return geometry_volume > 0 ? sphere_volume / geometry_volume : 0.0; }
};

/// A robot's sphere model: one entry per link of the model, in model order.
struct SphereModel {
  std::string robot;                // the model's name
  std::uint64_t fingerprint = 0;    // collisionFingerprint() of the model it was made for
  std::vector<std::string> link_names;  // per link
  std::vector<LinkSpheres> links;       // per link
  std::size_t sphereCount() const;
};

using SphereModelPtr = std::shared_ptr<const SphereModel>;

struct SphereFitOptions {
  /// Most spheres per link; fewer when the fit stops gaining (see min_gain).
  int max_spheres = 12;
  /// Another sphere is added only while it shrinks the link's sphere volume by this fraction
  /// (two more are kept when together they save this much twice over: an L-shaped link's
  /// second split can pay where its first does not).
  double min_gain = 0.05;
  /// Every sphere grows by this much (m) after fitting, against round-off in the fit (centres
  /// and radii are then rounded to micrometres, radii upwards by what rounding moved the
  /// centre, so that the written numbers still enclose).
  double grow = 1e-6;
  /// Cells along the longest side of a link's geometry: the grid that parts the geometry
  /// between the spheres (finer: more ways to part it, slower). The spheres enclose the exact
  /// geometry in each cell whatever the grid.
  int resolution = 20;
};

/// A hash of everything about the model's collision geometry that a sphere model depends on:
/// link names and order, each collision geometry's type, dimensions, pose, and mesh vertices.
std::uint64_t collisionFingerprint(const RobotModel& model);

/// Fits every link (deterministic). `progress`: called before each link with collision geometry,
/// with its name (in link order, one call at a time; links are fitted on a few threads). How:
/// each geometry becomes a convex solid (a mesh its vertices' hull; boxes as they are;
/// spheres, cylinders and cones as polytopes of planes tangent to them); a grid of cells over
/// the link (in the link frame and, for tilted geometry, along its principal axes) keeps the
/// cells a solid reaches, with the exact part of the solids inside each cell (the cell
/// clipped by the solids' planes); cells are grouped (split a large sphere's group, regroup,
/// keep the best of a few tries) and each group gets the smallest sphere holding its parts,
/// its radius measured from all of them (and from the round shapes themselves). Throws
/// InputError for a link with a plane (no sphere holds it).
SphereModel fitSphereModel(const RobotModel& model, const SphereFitOptions& options = {},
                           const std::function<void(const std::string& link)>& progress = {});

/// The simplest enclosing model: one sphere per collision geometry, about its centre (a
/// baseline for tests and benchmarks; always valid, rarely tight).
SphereModel boundingSphereModel(const RobotModel& model);

/// YAML text of a model (robot, fingerprint, per link its spheres and fit figures).
std::string sphereModelYaml(const SphereModel& spheres);
/// Writes sphereModelYaml() atomically.
void writeSphereModel(const SphereModel& spheres, const std::filesystem::path& file);
/// Reads a model written by writeSphereModel for `model`. Throws InputError naming the file and
/// field on bad input, and when it was made for other geometry (fingerprint or links differ).
SphereModel readSphereModel(const std::filesystem::path& file, const RobotModel& model);

/// Where a robot's sphere model sits beside its description: STEM.spheres.yaml next to the
/// description YAML STEM.yaml (or the URDF STEM.urdf when there is none); empty when the model
/// has neither (made from strings).
std::filesystem::path sphereModelPathBeside(const RobotModel& model);

/// The user cache file of a model's spheres: DIR/spheres/NAME-FINGERPRINT.yaml (NAME the
/// robot's name, FINGERPRINT 16 hex digits), DIR as sphereModelFor() says; empty when no
/// cache folder is known (none of the variables set).
std::filesystem::path sphereModelCachePath(const RobotModel& model);

/// The sphere model of `model`, made once per model and process: read from beside the robot
/// when that file matches the model's geometry, else from the user cache
/// ($MBM_CACHE_DIR, else $XDG_CACHE_HOME/mbm, else ~/.cache/mbm: spheres/NAME-FINGERPRINT.yaml),
/// else fitted and written to that cache (when writable; else one warning). A file beside
/// that is for other geometry is one warning and skipped. Thread-safe: concurrent calls for
/// one model fit it once. Throws what fitSphereModel() throws.
SphereModelPtr sphereModelFor(const RobotModelPtr& model);

}  // namespace mbm
