// Internal: spheres inside a link's collision geometry, the sphere layer's proof of a collision.
//
// The sphere layer's enclosing spheres prove a state free; where they touch something, the
// exact check decides. Spheres *inside* the geometry prove the opposite: when one of them comes
// within the padding of an obstacle whose shape is exact (a primitive or a plane, not a mesh's
// bounding box) or of a core sphere of a link it is checked against, the geometries do too,
// so the state collides without the exact check. A few per convex geometry (hulls and
// primitives): the deepest point of the hull and up to two more spread along it; capsules,
// boxes and cylinders by their own axis. Concave meshes have none.
#pragma once

#include <mbm/math.h>
#include <mbm/robot_model.h>

#include <memory>
#include <vector>

namespace mbm::detail {

struct Geom;

/// A sphere inside some geometry: centre in its link's frame, radius.
struct CoreSphere {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
};

/// Spheres inside geometry g (posed in its link's frame by g.local); empty for concave meshes
/// and planes.
std::vector<CoreSphere> coreSpheres(const Geom& g);

/// The core spheres of link `link`'s own collision geometry `geoms` (the model's, shared by its
/// worlds), made once per model and link.
std::shared_ptr<const std::vector<CoreSphere>> linkCoreSpheres(const RobotModelPtr& model, int link,
                                                              const std::vector<const Geom*>& geoms);

}  // namespace mbm::detail
