// Cameras: named views, the --camera spec, framing a box, projection.
#include <mbm/error.h>
#include <mbm/render.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mbm {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Direction from the target to the eye, and the picture's up, per named view.
std::pair<Vec3, Vec3> viewDirection(NamedView view) {
  switch (view) {
    case NamedView::Front: return {Vec3::UnitX(), Vec3::UnitZ()};
    case NamedView::Side: return {-Vec3::UnitY(), Vec3::UnitZ()};
    case NamedView::Top: return {Vec3::UnitZ(), Vec3::UnitX()};
    case NamedView::Iso: break;
  }
  return {Vec3(-1.0, -0.9, 0.72).normalized(), Vec3::UnitZ()};
}

// Right, up and forward (eye to target) unit vectors of a camera.
void cameraBasis(const Camera& c, Vec3& right, Vec3& up, Vec3& forward) {
  forward = (c.target - c.eye).normalized();
  Vec3 u = c.up;
  if (std::abs(forward.dot(u.normalized())) > 0.999) u = forward.unitOrthogonal();
  right = forward.cross(u).normalized();
  up = right.cross(forward);
}

}  // namespace

NamedView parseView(const std::string& name, const std::string& field) {
  if (name == "front") return NamedView::Front;
  if (name == "side") return NamedView::Side;
  if (name == "top") return NamedView::Top;
  if (name == "iso") return NamedView::Iso;
  throw InputError(field, "", "expected front, side, top or iso, got '" + name + "'");
}

std::string to_string(NamedView view) {
  switch (view) {
    case NamedView::Front: return "front";
    case NamedView::Side: return "side";
    case NamedView::Top: return "top";
    case NamedView::Iso: return "iso";
  }
  return "iso";
}

Camera parseCamera(const std::string& spec, const std::string& field) {
  std::vector<double> v;
  std::stringstream in(spec);
  std::string part;
  const std::string expected = "expected eye_x,eye_y,eye_z,target_x,target_y,target_z[,fov] (metres, degrees)";
  while (std::getline(in, part, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || part.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(x))
      throw InputError(field, "", expected + ", got '" + spec + "'");
    v.push_back(x);
  }
  if (v.size() != 6 && v.size() != 7) throw InputError(field, "", expected + ", got '" + spec + "'");
  Camera c;
  c.eye = Vec3(v[0], v[1], v[2]);
  c.target = Vec3(v[3], v[4], v[5]);
  if ((c.eye - c.target).norm() < 1e-9) throw InputError(field, "", "the eye and the target are the same point");
  if (v.size() == 7) {
    if (!(v[6] > 0 && v[6] < 180)) throw InputError(field, "", "the field of view must be in (0, 180) degrees, got " + part);
    c.fov_y_deg = v[6];
  }
  return c;
}

Camera frameBox(NamedView view, const Vec3& lo, const Vec3& hi, double aspect, bool orthographic) {
  const auto [dir, up] = viewDirection(view);
  Camera c;
  c.up = up;
  c.orthographic = orthographic;
  c.target = 0.5 * (lo + hi);
  const double margin = 1.08;
  std::vector<Vec3> corners;
  for (int k = 0; k < 8; ++k)
    corners.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  const double radius = std::max(0.05, 0.5 * (hi - lo).norm());
  c.eye = c.target + dir * (3.0 * radius);
  Vec3 right, cam_up, forward;
  cameraBasis(c, right, cam_up, forward);
  if (orthographic) {
    double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
    for (const Vec3& p : corners) {
      const Vec3 d = p - c.target;
      x_lo = std::min(x_lo, d.dot(right));
      x_hi = std::max(x_hi, d.dot(right));
      y_lo = std::min(y_lo, d.dot(cam_up));
      y_hi = std::max(y_hi, d.dot(cam_up));
    }
    c.target += right * 0.5 * (x_lo + x_hi) + cam_up * 0.5 * (y_lo + y_hi);
    c.eye = c.target + dir * (3.0 * radius);
    c.ortho_height = margin * std::max(y_hi - y_lo, (x_hi - x_lo) / aspect);
    c.ortho_height = std::max(c.ortho_height, 0.05);
    return c;
  }
  const double ty = std::tan(0.5 * c.fov_y_deg * kPi / 180.0) / margin;
  const double tx = ty * aspect;
  // Twice: frame, then centre the picture on the box's projection and frame again.
  for (int pass = 0; pass < 2; ++pass) {
    double d = 0;
    for (const Vec3& p : corners) {
      const Vec3 q = p - c.target;
      d = std::max({d, q.dot(dir) + std::abs(q.dot(right)) / tx, q.dot(dir) + std::abs(q.dot(cam_up)) / ty});
    }
    d = std::max(d, 0.1);
    c.eye = c.target + dir * d;
    if (pass == 1) break;
    double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
    for (const Vec3& p : corners) {
      const Vec3 q = p - c.eye;
      const double depth = q.dot(-dir);
      x_lo = std::min(x_lo, q.dot(right) / depth);
      x_hi = std::max(x_hi, q.dot(right) / depth);
      y_lo = std::min(y_lo, q.dot(cam_up) / depth);
      y_hi = std::max(y_hi, q.dot(cam_up) / depth);
    }
    c.target += d * (right * 0.5 * (x_lo + x_hi) + cam_up * 0.5 * (y_lo + y_hi));
  }
  return c;
}

Eigen::Matrix4d viewProjection(const Camera& c, double aspect, double near_m, double far_m) {
  Vec3 right, up, forward;
  cameraBasis(c, right, up, forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(c.eye);
  view(1, 3) = -up.dot(c.eye);
  view(2, 3) = forward.dot(c.eye);
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  if (c.orthographic) {
    const double h = 0.5 * c.ortho_height, w = h * aspect;
    proj(0, 0) = 1.0 / w;
    proj(1, 1) = 1.0 / h;
    proj(2, 2) = -2.0 / (far_m - near_m);
    proj(2, 3) = -(far_m + near_m) / (far_m - near_m);
    proj(3, 3) = 1.0;
  } else {
    const double f = 1.0 / std::tan(0.5 * c.fov_y_deg * kPi / 180.0);
    proj(0, 0) = f / aspect;
    proj(1, 1) = f;
    proj(2, 2) = (far_m + near_m) / (near_m - far_m);
    proj(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
    proj(3, 2) = -1.0;
  }
  return proj * view;
}

std::optional<Eigen::Vector2d> projectToPixel(const Camera& camera, const Vec3& point, int width, int height) {
  const Eigen::Matrix4d vp = viewProjection(camera, static_cast<double>(width) / height, 0.01, 100.0);
  const Eigen::Vector4d clip = vp * Eigen::Vector4d(point.x(), point.y(), point.z(), 1.0);
  if (clip.w() <= 1e-12) return std::nullopt;
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Eigen::Vector2d((x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height);
}

}  // namespace mbm
