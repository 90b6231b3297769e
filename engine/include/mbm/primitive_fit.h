// Small-volume primitives enclosing a point set: spheres, capsules, cylinders and oriented
// boxes, used to replace robot collision meshes by primitives (`mbm robot fit-primitives`).
//
// Conventions:
//  - lengths in metres (or whatever unit the points use), volumes in cubic units;
//  - every primitive carries a Pose mapping its own frame to the frame of the points
//    (p_points = pose * p_local). The primitive is centred at its frame's origin; capsules
//    and cylinders have their axis along local z;
//  - dimensions follow shape_msgs/SolidPrimitive where it has the shape: box sides and
//    cylinder length are full lengths, not half lengths.
//
// Invariant of every fit*() function: the result encloses every input point exactly. The
// search for a small volume is heuristic (a local optimum over axis directions), but the
// final dimensions are always recomputed from all points in the chosen frame and padded by
// 1e-12 of the point set's size against round-off, so the inside*() tests below hold for
// every input point with tolerance 0.
#pragma once

#include <mbm/math.h>

#include <array>
#include <string>
#include <variant>
#include <vector>

namespace mbm {

/// A ball of `radius` around pose.translation() (the rotation is carried but meaningless).
struct Sphere {
  Pose pose = Pose::Identity();
  double radius = 0.0;
};

/// The points within `radius` of the segment from pose * (0, 0, -length/2) to
/// pose * (0, 0, +length/2): a cylinder of that length with two hemispherical caps.
/// `length` is the distance between the cap centres (the overall extent is length + 2 r).
struct Capsule {
  Pose pose = Pose::Identity();
  double length = 0.0;
  double radius = 0.0;
};

/// A solid cylinder of full `length` along local z and `radius`, centred at the origin.
struct Cylinder {
  Pose pose = Pose::Identity();
  double length = 0.0;
  double radius = 0.0;
};

/// An oriented box with full side lengths `size` along local x, y, z, centred at the origin.
struct Box {
  Pose pose = Pose::Identity();
  Vec3 size = Vec3::Zero();
};

/// Any one of the primitives.
using Primitive = std::variant<Sphere, Capsule, Cylinder, Box>;

// ---- volumes (cubic units) -------------------------------------------------------------

double volume(const Sphere& s);
double volume(const Capsule& c);
double volume(const Cylinder& c);
double volume(const Box& b);
double volume(const Primitive& p);
/// Sum of the volumes (an upper bound of the volume of their union).
double totalVolume(const std::vector<Primitive>& primitives);

// ---- containment -----------------------------------------------------------------------
// True when `point` (in the frame of the primitive's pose) lies inside the primitive grown
// by `tolerance` (>= 0, same unit as the points) in every direction.

bool insideSphere(const Vec3& point, const Sphere& s, double tolerance = 0.0);
bool insideCapsule(const Vec3& point, const Capsule& c, double tolerance = 0.0);
bool insideCylinder(const Vec3& point, const Cylinder& c, double tolerance = 0.0);
bool insideBox(const Vec3& point, const Box& b, double tolerance = 0.0);
bool inside(const Vec3& point, const Primitive& p, double tolerance = 0.0);

/// "sphere", "capsule", "cylinder" or "box".
std::string primitiveName(const Primitive& p);
/// One line describing the primitive: type, centre, axis (local z) and dimensions.
std::string to_string(const Primitive& p);

// ---- fitting ---------------------------------------------------------------------------
// All fit functions require a non-empty point set and a non-zero `axis` (asserted).
// Duplicated points and degenerate sets (one point, collinear, coplanar) are fine: a flat set
// may give a box of zero thickness. Results are deterministic: the same points give the same
// primitive. Only the points' convex hull matters (it is computed first, so large sets with
// few hull vertices are cheap).

/// The smallest enclosing ball (Welzl's algorithm; radius recomputed from all points).
Sphere fitSphere(const std::vector<Vec3>& points);

/// A small-volume enclosing capsule. Axis directions are scored from the coordinate axes,
/// the principal axes, the normals of the largest hull faces and a spread over the half
/// sphere; the best few are refined locally on the sphere of directions, then direction,
/// axis position and radius together. For a given axis line and radius the segment is the
/// shortest one keeping every point within the radius.
Capsule fitCapsule(const std::vector<Vec3>& points);
/// A small enclosing capsule whose axis is parallel to `axis` (in the points' frame; need not
/// be unit): the axis line's position and the radius are optimised locally.
Capsule fitCapsuleAlong(const std::vector<Vec3>& points, const Vec3& axis);

/// A small-volume enclosing cylinder: for a given axis direction the cross-section is the
/// smallest enclosing circle of the projected points; the direction is searched as for
/// fitCapsule().
Cylinder fitCylinder(const std::vector<Vec3>& points);
/// The smallest enclosing cylinder with its axis parallel to `axis` (need not be unit).
Cylinder fitCylinderAlong(const std::vector<Vec3>& points, const Vec3& axis);

/// A small-volume enclosing oriented box: for a given local z direction the cross-section is
/// the minimum-area rectangle of the projected points (which has a side on an edge of their
/// convex hull); the direction is searched as for fitCapsule(). The box's axes are labelled
/// so that its rotation is the one closest to the identity.
Box fitBox(const std::vector<Vec3>& points);
/// The smallest enclosing box with one axis parallel to `axis` (need not be unit).
Box fitBoxAlong(const std::vector<Vec3>& points, const Vec3& axis);

// ---- enclosing in a given frame ----------------------------------------------------------
// The smallest primitive with the given pose (centre and axes fixed) that encloses the
// points; used after rounding a fitted pose for writing it to a file.

Sphere encloseSphere(const std::vector<Vec3>& points, const Vec3& center);
/// The segment is symmetric about the frame origin; its length and the radius are chosen to
/// minimise the volume.
Capsule encloseCapsule(const std::vector<Vec3>& points, const Pose& pose);
Cylinder encloseCylinder(const std::vector<Vec3>& points, const Pose& pose);
Box encloseBox(const std::vector<Vec3>& points, const Pose& pose);

// ---- standing off the points near lines ---------------------------------------------------
// Where links meet at joints, a primitive that stands off the mesh reaches into the space the
// neighbouring links sweep; a box's corners over a joint housing are little volume but reach
// far. Fits can be compared by volume scaled up by how far they stand off near such lines.

/// Lines (each a point and a non-zero direction, in the points' frame) near which standing
/// off the points costs: a point at distance d from a line counts exp(-(d / reach)^2).
struct StandoffWeight {
  struct Line {
    Vec3 point = Vec3::Zero();
    Vec3 direction = Vec3::UnitZ();
  };
  std::vector<Line> lines;
  double extra = 0.0;  // >= 0; 0 or no lines: fits are compared by volume
  double reach = 1.0;  // same unit as the points, > 0
  bool uniform() const { return lines.empty() || extra == 0.0; }
  /// exp(-(d / reach)^2), d the distance from p to the line.
  double nearness(const Line& line, const Vec3& p) const;
};

struct ConvexHull;
/// The cost fits are compared by: the primitives' total volume times
/// (1 + extra * sum over the lines of s / reach), s the largest, over points of the
/// primitives' surface, of their distance outside `hull` (the hull of the points they
/// enclose; face planes, see below) times their nearness to the line. With a uniform
/// weight: the total volume.
double fitCost(const std::vector<Primitive>& primitives, const ConvexHull& hull, const StandoffWeight& weight);

// ---- best of all -------------------------------------------------------------------------

struct FitOptions {
  bool allow_sphere = true;
  bool allow_capsule = true;
  bool allow_cylinder = true;
  bool allow_box = true;
  /// Try splitting the solid into two pieces by a plane across its long axis (the hull's
  /// axis of largest second moment, and the best single primitive's long axis), fitting each.
  bool allow_split = true;
  /// A split is kept only when its total volume is below split_gain times the best single
  /// primitive's volume ("clearly smaller").
  double split_gain = 0.8;
  /// Split positions tried, as fractions of the extent along the split axis.
  std::vector<double> split_fractions{0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
  /// Fits are compared by fitCost() under this weight (default: uniform, i.e. by volume), so
  /// that a fit standing off the points near the weight's lines loses.
  StandoffWeight weight;
  /// Directions (need not be unit) along which capsules, cylinders and boxes are also fitted,
  /// besides the searched ones: a joint housing is a cylinder along the joint axis.
  std::vector<Vec3> preferred_axes;
};

/// The result of fitBest(): one primitive, or two when a split paid off. Together they
/// enclose the convex hull of the points, not only the points: each piece of a split
/// encloses the hull clipped by the split plane (see clipHull()), so a split never opens a
/// gap in a solid that the points sample.
struct PrimitiveFit {
  std::vector<Primitive> primitives;
  double volume = 0.0;  // sum of the primitives' volumes
  double cost = 0.0;    // their fitCost() under FitOptions::weight
};

/// The enclosing primitive of least cost (fitCost(), see FitOptions::weight) among the
/// allowed types, or a two-piece split (see FitOptions; degenerate, i.e. flat or collinear,
/// sets are never split). At least one type must be allowed (asserted).
PrimitiveFit fitBest(const std::vector<Vec3>& points, const FitOptions& options = {});

// ---- helpers -----------------------------------------------------------------------------

/// The convex hull of a point set: its vertices (a subset of the points) and outward-facing
/// (counter-clockwise seen from outside) triangles indexing them. For a flat or collinear
/// set, or fewer than 4 points, there are no triangles and `vertices` holds all the points.
struct ConvexHull {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// The convex hull, through qhull (triangulated output; qhull merges facets within its
/// precision, so near-coplanar points may be left off as on a face).
ConvexHull convexHull(const std::vector<Vec3>& points);
/// Volume enclosed by a closed, consistently oriented hull (0 for a degenerate one).
double volume(const ConvexHull& hull);

/// The vertices of the hull clipped to the half-space normal . x <= offset (`normal` need
/// not be unit): the hull vertices on that side and the points where hull edges cross the
/// plane. A convex primitive enclosing them encloses that part of the hull. Empty when no
/// part of the hull is on that side. For a degenerate hull (no triangles) only the vertices
/// on that side are returned.
std::vector<Vec3> clipHull(const ConvexHull& hull, const Vec3& normal, double offset);

}  // namespace mbm
