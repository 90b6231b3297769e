// A mesh robot turned into a robot of primitive collision shapes (`mbm robot fit-primitives`):
// each link's collision meshes are enclosed by up to four primitives (capsules, cylinders,
// boxes, spheres) of small volume, tight where the link meets its neighbours at joints,
// grown by a margin; the kinematics, groups and disabled
// pairs are written back unchanged as a new URDF + SRDF + robot description YAML.
//
//   RobotModelPtr real = loadRobot("fetch.yaml", resolver);
//   RobotFit fit = fitRobotPrimitives(*real, {});
//   writeFittedRobot(*real, fit, "assets/robots/fetch", "fetch");
#pragma once

#include <mbm/primitive_fit.h>
#include <mbm/robot_model.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mbm {

struct RobotFitOptions {
  RobotFitOptions() {
    fit.split_gain = 0.85;
    fit.split_fractions = {0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9};
  }
  /// Fitting of each piece (FitOptions::split_gain: a cut must save 15 % of the cost; cuts
  /// also near a piece's ends, so that a cut can follow a joint housing).
  FitOptions fit;
  /// Fits are compared by volume times 1 + joint_weight * (sum over the link's joint axes, its
  /// parent's and children's through fixed joints, of how far the primitives stand off the
  /// mesh hull near the axis) / reach (FitOptions::weight, fitCost()); nearness falls off
  /// with the distance d from the axis as exp(-(d / reach)^2), reach = joint_reach times the
  /// link's size (the largest distance of its vertices from their bounding box
  /// centre). Primitives that overhang a joint housing reach into the neighbours' space and
  /// make states collide that the meshes do not; fits along the joint axes (housings are
  /// cylinders about them) and cuts where housings end are tried too. 0: fits compared by
  /// volume alone.
  double joint_weight = 4.0;
  double joint_reach = 1.0;
  /// Pieces per link at most: a link is cut in two by a plane across an axis of its hull when
  /// the two pieces' primitives are clearly smaller (fit.split_gain) than one, then each piece
  /// again, up to this many pieces (1: one primitive per link).
  int max_pieces = 4;
  /// Also try a cylinder on a joint's axis line around the part of the link within some
  /// radius of it (a joint housing: a cylinder about the axis, met by fillets that cuts by
  /// planes cannot part from it), the rest fitted with the pieces left; kept when cheaper.
  bool housings = true;
  /// Every primitive grows by this much in every direction (m) after fitting, so that the
  /// written (rounded) shapes still enclose every vertex.
  double grow = 0.001;
  /// Visual geometry of the written robot: the fitted primitives in the link's colour (true),
  /// or no visuals (false).
  bool primitive_visuals = true;
};

/// What one link became.
struct LinkFit {
  std::string link;
  std::vector<Primitive> primitives;  // in the link frame; empty: the link has no collision geometry
  bool kept = false;                  // the link's collision geometry was primitives already: kept as is
  std::vector<LinkGeometry> kept_geometry;
  std::size_t vertices = 0;   // collision mesh vertices enclosed
  double hull_volume = 0.0;   // volume of the convex hull of those vertices (m^3)
  double volume = 0.0;        // sum of the primitives' volumes (m^3)
  /// Largest distance from a point of the primitives' surface to the hull (m, sampled): how far
  /// the primitives stand off the mesh at worst.
  double margin = 0.0;
  double volumeRatio() const { return hull_volume > 0 ? volume / hull_volume : 0.0; }
};

/// A collision pair the fit disables beyond the model's, with the SRDF's reason.
struct DisabledPair {
  std::string link_a, link_b;
  std::string reason;  // "Adjacent" (parent and child) or "Never"
};

struct RobotFit {
  std::vector<LinkFit> links;  // one per link of the model, in model order
  /// Pairs whose primitives touch where their meshes do not: parent and child touching at the
  /// default state, and pairs only the fit makes touch over the joints between them
  /// (pairsOnlyTheFitTouches, fit_sweep.h), disabled as MoveIt's setup assistant disables
  /// adjacent links and pairs that never collide. Filled by the caller (it needs collision
  /// checking).
  std::vector<DisabledPair> disabled;
};

/// Called before each link with collision meshes is fitted: its name, how many such links were
/// fitted before it, and how many there are.
using FitProgress = std::function<void(const std::string& link, std::size_t done, std::size_t total)>;

/// Fits every link with collision meshes (primitive collision geometry is kept). Deterministic.
RobotFit fitRobotPrimitives(const RobotModel& model, const RobotFitOptions& options = {},
                            const FitProgress& progress = {});
/// Fits one link (index into model.links()), as fitRobotPrimitives() does: to refit a link
/// with other options (more pieces where it touches a neighbour its meshes do not).
LinkFit fitLinkPrimitives(const RobotModel& model, int link, const RobotFitOptions& options = {});

/// A URDF of the model's links and joints (names, frames, axes, limits, mimic joints) with the
/// fitted collision geometry (a capsule as a cylinder with a sphere on each end cap, which mbm
/// reads back as one capsule). `comment` goes into the file's header.
std::string fittedUrdf(const RobotModel& model, const RobotFit& fit, const RobotFitOptions& options,
                       const std::string& comment);
/// An SRDF of the model's semantics: virtual joint, groups (chains, subgroups, links and
/// joints), group states, end-effectors, passive joints and disabled collision pairs.
/// `extra`: more disabled pairs (RobotFit::disabled).
std::string modelSrdf(const RobotModel& model, const std::string& comment,
                      const std::vector<DisabledPair>& extra = {});

/// Writes DIR/NAME.urdf, NAME.srdf, joint_limits.yaml, kinematics.yaml (when the model has
/// solver settings) and NAME.yaml (the original's robot description format, naming the others
/// relative to itself), each atomically. Returns the description YAML's path.
std::filesystem::path writeFittedRobot(const RobotModel& model, const RobotFit& fit, const RobotFitOptions& options,
                                       const std::filesystem::path& dir, const std::string& name,
                                       const std::string& comment);

}  // namespace mbm
