// Enclosing primitives: exact enclosure on random clouds, tightness on sampled shapes,
// and cross-checks against brute force.
#include <mbm/primitive_fit.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace mbm {
namespace {

constexpr double kPi = std::numbers::pi;

Pose randomPose(std::mt19937& rng, double offset) {
  std::normal_distribution<double> n(0.0, 1.0);
  Pose p = Pose::Identity();
  p.linear() = Quat(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  p.translation() = Vec3(n(rng), n(rng), n(rng)) * offset;
  return p;
}

// Named point clouds of different shapes; the same seed gives the same clouds.
std::vector<std::pair<std::string, std::vector<Vec3>>> randomClouds(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<std::pair<std::string, std::vector<Vec3>>> clouds;
  const auto add = [&](const std::string& name, int count, auto&& gen) {
    const Pose T = randomPose(rng, 0.5);
    std::vector<Vec3> pts;
    for (int i = 0; i < count; ++i) pts.push_back(T * gen());
    clouds.emplace_back(name, std::move(pts));
  };
  add("cube", 400, [&]() -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * 0.1; });
  add("gaussian", 400, [&]() -> Vec3 { return Vec3(n(rng), n(rng), n(rng)) * 0.05; });
  add("rod", 300, [&]() -> Vec3 { return Vec3(0.02 * u(rng), 0.03 * u(rng), 0.3 * u(rng)); });
  add("slab", 300, [&]() -> Vec3 { return Vec3(0.2 * u(rng), 0.1 * u(rng), 0.005 * u(rng)); });
  add("plane", 100, [&]() -> Vec3 { return Vec3(0.2 * u(rng), 0.1 * u(rng), 0.0); });
  add("line", 50, [&]() -> Vec3 { return Vec3(0.0, 0.0, 0.3 * u(rng)); });
  add("one", 1, [&]() -> Vec3 { return Vec3(0.1, 0.2, 0.3); });
  add("two", 2, [&]() -> Vec3 { return Vec3(u(rng), u(rng), u(rng)); });
  add("three", 3, [&]() -> Vec3 { return Vec3(u(rng), u(rng), u(rng)); });
  add("four", 4, [&]() -> Vec3 { return Vec3(u(rng), u(rng), u(rng)); });
  add("duplicates", 30, [&]() -> Vec3 { return Vec3(0.01, 0.02, 0.03); });
  add("far", 200, [&]() -> Vec3 { return Vec3(100.0, -50.0, 20.0) + 0.05 * Vec3(u(rng), u(rng), u(rng)); });
  return clouds;
}

template <class Shape, class Inside>
void expectEncloses(const std::vector<Vec3>& pts, const Shape& s, Inside&& in,
                    const std::string& what) {
  int outside = 0;
  for (const Vec3& p : pts) outside += in(p, s, 0.0) ? 0 : 1;
  EXPECT_EQ(outside, 0) << what << ": " << outside << " of " << pts.size() << " points outside "
                        << to_string(Primitive(s));
}

TEST(PrimitiveFit, RandomCloudsAreEnclosedExactly) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    for (const auto& [name, pts] : randomClouds(seed)) {
      const std::string what = name + " (seed " + std::to_string(seed) + ")";
      expectEncloses(pts, fitSphere(pts), insideSphere, what + " sphere");
      expectEncloses(pts, fitCapsule(pts), insideCapsule, what + " capsule");
      expectEncloses(pts, fitCylinder(pts), insideCylinder, what + " cylinder");
      expectEncloses(pts, fitBox(pts), insideBox, what + " box");
      if (seed != 1) continue;  // fitBest runs ~60 fits: one seed is enough
      const PrimitiveFit best = fitBest(pts);
      ASSERT_FALSE(best.primitives.empty());
      int outside = 0;
      for (const Vec3& p : pts) {
        bool in = false;
        for (const Primitive& prim : best.primitives) in = in || inside(p, prim);
        outside += in ? 0 : 1;
      }
      EXPECT_EQ(outside, 0) << what << " fitBest";
      EXPECT_NEAR(best.volume, totalVolume(best.primitives), 1e-15);
    }
  }
}

TEST(PrimitiveFit, FitsAlongAGivenAxisEnclose) {
  for (const auto& [name, pts] : randomClouds(7)) {
    const Vec3 axis = Vec3(0.3, -0.2, 0.9).normalized();
    expectEncloses(pts, fitCapsuleAlong(pts, axis), insideCapsule, name + " capsule along");
    expectEncloses(pts, fitCylinderAlong(pts, axis), insideCylinder, name + " cylinder along");
    expectEncloses(pts, fitBoxAlong(pts, axis), insideBox, name + " box along");
    const Capsule c = fitCapsuleAlong(pts, axis);
    EXPECT_NEAR(std::abs(c.pose.linear().col(2).dot(axis)), 1.0, 1e-12) << name;
  }
}

TEST(PrimitiveFit, ResultsAreDeterministic) {
  const auto clouds = randomClouds(11);
  const auto& pts = clouds[0].second;
  const Capsule a = fitCapsule(pts), b = fitCapsule(pts);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.length, b.length);
  EXPECT_TRUE(a.pose.isApprox(b.pose, 0.0));
  const Box c = fitBox(pts), d = fitBox(pts);
  EXPECT_EQ(c.size, d.size);
}

// Points on the surface of known shapes: the fit recovers the shape's volume closely.
std::vector<Vec3> sampleCylinder(std::mt19937& rng, const Pose& T, double len, double r, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * u(rng);
    if (i % 3 == 0) {  // caps
      const double rr = r * std::sqrt(u(rng));
      pts.push_back(T * Vec3(rr * std::cos(a), rr * std::sin(a), (i % 2 ? 0.5 : -0.5) * len));
    } else {
      pts.push_back(T * Vec3(r * std::cos(a), r * std::sin(a), (u(rng) - 0.5) * len));
    }
  }
  return pts;
}

std::vector<Vec3> sampleBox(std::mt19937& rng, const Pose& T, const Vec3& size, int n) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    Vec3 p(u(rng) * size.x(), u(rng) * size.y(), u(rng) * size.z());
    const int face = i % 6;
    p[face / 2] = (face % 2 ? 0.5 : -0.5) * size[face / 2];
    pts.push_back(T * p);
  }
  // The corners, so the extent is exactly known.
  for (int c = 0; c < 8; ++c)
    pts.push_back(T * Vec3((c & 1 ? 0.5 : -0.5) * size.x(), (c & 2 ? 0.5 : -0.5) * size.y(),
                           (c & 4 ? 0.5 : -0.5) * size.z()));
  return pts;
}

std::vector<Vec3> sampleCapsule(std::mt19937& rng, const Pose& T, double len, double r, int n) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
    Vec3 centre(0, 0, u(rng) * len);
    Vec3 off = dir;
    if (i % 2) {  // the cylindrical part
      off.z() = 0;
      off.normalize();
    } else {
      centre.z() = dir.z() > 0 ? 0.5 * len : -0.5 * len;
    }
    pts.push_back(T * (centre + r * off));
  }
  return pts;
}

TEST(PrimitiveFit, SampledCylinderIsRecovered) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 3; ++trial) {
    const Pose T = randomPose(rng, 0.3);
    const double len = 0.3, r = 0.05;
    const auto pts = sampleCylinder(rng, T, len, r, 2000);
    const Cylinder c = fitCylinder(pts);
    const double truth = kPi * r * r * len;
    EXPECT_GE(volume(c), truth * (1 - 1e-9));
    EXPECT_LE(volume(c), truth * 1.03) << to_string(Primitive(c));
    EXPECT_GT(std::abs(c.pose.linear().col(2).dot(T.linear().col(2))), std::cos(0.02));
  }
}

TEST(PrimitiveFit, SampledBoxIsRecovered) {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 3; ++trial) {
    const Pose T = randomPose(rng, 0.3);
    const Vec3 size(0.1, 0.2, 0.35);
    const auto pts = sampleBox(rng, T, size, 3000);
    const Box b = fitBox(pts);
    EXPECT_LE(volume(b), size.prod() * 1.03) << to_string(Primitive(b));
    EXPECT_GE(volume(b), size.prod() * (1 - 1e-9));
  }
}

TEST(PrimitiveFit, SampledCapsuleIsRecovered) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 3; ++trial) {
    const Pose T = randomPose(rng, 0.3);
    const double len = 0.25, r = 0.06;
    const auto pts = sampleCapsule(rng, T, len, r, 3000);
    const Capsule c = fitCapsule(pts);
    const double truth = volume(Capsule{T, len, r});
    EXPECT_LE(volume(c), truth * 1.03) << to_string(Primitive(c));
    EXPECT_GE(volume(c), truth * 0.97);
    const Capsule along = fitCapsuleAlong(pts, T.linear().col(2));
    EXPECT_NEAR(along.radius, r, 0.02 * r);
    EXPECT_NEAR(along.length, len, 0.02 * len);
  }
}

// Brute force: the smallest of the balls through 2, 3 or 4 of the points that holds all.
double bruteForceSphereRadius(const std::vector<Vec3>& p) {
  const std::size_t n = p.size();
  double best = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec3& c) {
    double r = 0;
    for (const Vec3& q : p) r = std::max(r, (q - c).norm());
    best = std::min(best, r);
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      consider(0.5 * (p[i] + p[j]));
      for (std::size_t k = j + 1; k < n; ++k) {
        const Vec3 ab = p[j] - p[i], ac = p[k] - p[i], nrm = ab.cross(ac);
        consider(p[i] + (ac.squaredNorm() * nrm.cross(ab) + ab.squaredNorm() * ac.cross(nrm)) /
                            (2 * nrm.squaredNorm()));
        for (std::size_t l = k + 1; l < n; ++l) {
          Mat3 A;
          A << 2 * (p[j] - p[i]).transpose(), 2 * (p[k] - p[i]).transpose(),
              2 * (p[l] - p[i]).transpose();
          const Vec3 b((p[j] - p[i]).squaredNorm(), (p[k] - p[i]).squaredNorm(),
                       (p[l] - p[i]).squaredNorm());
          consider(p[i] + A.partialPivLu().solve(b));
        }
      }
    }
  return best;
}

TEST(PrimitiveFit, SphereMatchesBruteForce) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vec3> pts;
    const int n = 2 + trial % 8;
    for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), 0.3 * u(rng));
    EXPECT_NEAR(fitSphere(pts).radius, bruteForceSphereRadius(pts), 1e-9) << "trial " << trial;
  }
}

// For a fixed axis the cylinder's radius is the smallest enclosing circle of the projection:
// brute force over circles through 2 or 3 projected points.
TEST(PrimitiveFit, CylinderAlongAxisMatchesBruteForceCircle) {
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 3 + trial % 7; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
    std::vector<Vec3> flat;
    for (const Vec3& p : pts) flat.emplace_back(p.x(), p.y(), 0.0);
    const double r_brute = [&] {
      double best = std::numeric_limits<double>::infinity();
      const auto consider = [&](const Vec3& c) {
        double r = 0;
        for (const Vec3& q : flat) r = std::max(r, (q - c).norm());
        best = std::min(best, r);
      };
      for (std::size_t i = 0; i < flat.size(); ++i)
        for (std::size_t j = i + 1; j < flat.size(); ++j) {
          consider(0.5 * (flat[i] + flat[j]));
          for (std::size_t k = j + 1; k < flat.size(); ++k) {
            const Vec3 ab = flat[j] - flat[i], ac = flat[k] - flat[i], nrm = ab.cross(ac);
            if (nrm.norm() < 1e-12) continue;
            consider(flat[i] + (ac.squaredNorm() * nrm.cross(ab) +
                                ab.squaredNorm() * ac.cross(nrm)) /
                                   (2 * nrm.squaredNorm()));
          }
        }
      return best;
    }();
    const Cylinder c = fitCylinderAlong(pts, Vec3::UnitZ());
    EXPECT_NEAR(c.radius, r_brute, 1e-9) << "trial " << trial;
  }
}

TEST(PrimitiveFit, FitBestPicksTheSmallest) {
  std::mt19937 rng(41);
  const Pose T = randomPose(rng, 0.2);
  const auto box_pts = sampleBox(rng, T, Vec3(0.1, 0.2, 0.3), 2000);
  FitOptions single;
  single.allow_split = false;
  const PrimitiveFit fb = fitBest(box_pts, single);
  ASSERT_EQ(fb.primitives.size(), 1u);
  EXPECT_EQ(primitiveName(fb.primitives[0]), "box");
  const auto cyl_pts = sampleCylinder(rng, T, 0.3, 0.05, 2000);
  EXPECT_EQ(primitiveName(fitBest(cyl_pts, single).primitives[0]), "cylinder");
  // Never worse than any single fit.
  EXPECT_LE(fb.volume, volume(fitSphere(box_pts)));
  EXPECT_LE(fb.volume, volume(fitCapsule(box_pts)));
  EXPECT_LE(fb.volume, volume(fitCylinder(box_pts)));
}

TEST(PrimitiveFit, FitBestSplitsACone) {
  // A cone: one cylinder holds three times its volume, two stacked pieces much less.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Pose T = randomPose(rng, 0.2);
  const double R = 0.1, H = 0.4;
  std::vector<Vec3> pts{T * Vec3(0, 0, H)};
  for (int i = 0; i < 64; ++i)
    pts.push_back(T * Vec3(R * std::cos(2 * kPi * i / 64), R * std::sin(2 * kPi * i / 64), 0));
  FitOptions single;
  single.allow_split = false;
  const PrimitiveFit one = fitBest(pts, single);
  const PrimitiveFit split = fitBest(pts);
  ASSERT_EQ(split.primitives.size(), 2u);
  EXPECT_LT(split.volume, 0.8 * one.volume);
  // The pieces hold the whole solid, not only the sample points.
  int outside = 0;
  for (int i = 0; i < 20000; ++i) {
    const double h = H * (1.0 - std::cbrt(u(rng)));
    const double r = R * (1.0 - h / H) * std::sqrt(u(rng)) * (1.0 - 1e-9), a = 2 * kPi * u(rng);
    const Vec3 p = T * Vec3(r * std::cos(a), r * std::sin(a), h);
    outside += inside(p, split.primitives[0]) || inside(p, split.primitives[1]) ? 0 : 1;
  }
  EXPECT_EQ(outside, 0);
}

TEST(ConvexHull, ClippedHullHoldsTheCrossSection) {
  std::vector<Vec3> cube;
  for (int c = 0; c < 8; ++c) cube.emplace_back(c & 1, c & 2 ? 1 : 0, c & 4 ? 1 : 0);
  const ConvexHull hull = convexHull(cube);
  const std::vector<Vec3> lower = clipHull(hull, Vec3(0, 0, 2), 0.5);  // z <= 0.25
  const Box b = fitBox(lower);
  EXPECT_NEAR(volume(b), 0.25, 1e-9);
  EXPECT_TRUE(clipHull(hull, Vec3(0, 0, 1), -0.1).empty());
  EXPECT_EQ(clipHull(hull, Vec3(0, 0, 1), 2.0).size(), 8u);
}

TEST(PrimitiveFit, InsideTests) {
  Pose T = Pose::Identity();
  T.linear() = rotationFromRPY(0, kPi / 2, 0);  // local z along world x
  T.translation() = Vec3(1, 0, 0);
  const Capsule cap{T, 0.4, 0.1};
  EXPECT_TRUE(insideCapsule(Vec3(1.299, 0, 0), cap));  // inside the +x cap
  EXPECT_FALSE(insideCapsule(Vec3(1.31, 0, 0), cap));
  EXPECT_TRUE(insideCapsule(Vec3(1.31, 0, 0), cap, 0.011));
  EXPECT_TRUE(insideCapsule(Vec3(1.0, 0.099, 0), cap));
  EXPECT_FALSE(insideCapsule(Vec3(1.25, 0.08, 0.08), cap));  // beyond the cap's rim
  const Cylinder cyl{T, 0.4, 0.1};
  EXPECT_TRUE(insideCylinder(Vec3(1.199, 0.07, 0.07), cyl));
  EXPECT_FALSE(insideCylinder(Vec3(1.21, 0, 0), cyl));
  EXPECT_FALSE(insideCylinder(Vec3(1.0, 0.08, 0.08), cyl));
  const Box box{T, Vec3(0.1, 0.2, 0.4)};  // local z (0.4) along world x
  EXPECT_TRUE(insideBox(Vec3(1.199, 0.099, 0.049), box));
  EXPECT_FALSE(insideBox(Vec3(1.2, 0.1, 0.06), box));
  EXPECT_TRUE(insideBox(Vec3(1.2, 0.1, 0.06), box, 0.011));
  Sphere s;
  s.pose.translation() = Vec3(0, 1, 0);
  s.radius = 0.5;
  EXPECT_TRUE(insideSphere(Vec3(0, 1.499, 0), s));
  EXPECT_FALSE(insideSphere(Vec3(0, 1.51, 0), s));
  EXPECT_NEAR(volume(cap), kPi * 0.01 * 0.4 + 4.0 / 3.0 * kPi * 0.001, 1e-15);
  EXPECT_NEAR(volume(Primitive(box)), 0.008, 1e-15);
}

TEST(PrimitiveFit, EncloseInAGivenFrameIsTight) {
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> pts;
  for (int i = 0; i < 300; ++i) pts.emplace_back(0.1 * u(rng), 0.2 * u(rng), 0.3 * u(rng));
  const Pose T = randomPose(rng, 0.1);
  const Box b = encloseBox(pts, T);
  expectEncloses(pts, b, insideBox, "encloseBox");
  int lost = 0;  // a slightly smaller box loses points
  for (const Vec3& p : pts) lost += insideBox(p, Box{T, b.size * 0.999}) ? 0 : 1;
  EXPECT_GT(lost, 0);
  const Capsule c = encloseCapsule(pts, T);
  expectEncloses(pts, c, insideCapsule, "encloseCapsule");
  expectEncloses(pts, encloseCylinder(pts, T), insideCylinder, "encloseCylinder");
  expectEncloses(pts, encloseSphere(pts, Vec3(0.1, 0, 0)), insideSphere, "encloseSphere");
}

TEST(ConvexHull, CubeAndRandomPoints) {
  std::vector<Vec3> cube;
  for (int c = 0; c < 8; ++c) cube.emplace_back(c & 1, c & 2 ? 1 : 0, c & 4 ? 1 : 0);
  cube.emplace_back(0.5, 0.5, 0.5);  // interior
  cube.emplace_back(0.5, 0.5, 1.0);  // on a face
  const ConvexHull hull = convexHull(cube);
  EXPECT_NEAR(volume(hull), 1.0, 1e-12);
  EXPECT_EQ(hull.vertices.size(), 8u);

  std::mt19937 rng(61);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> pts;
  for (int i = 0; i < 2000; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  const ConvexHull h = convexHull(pts);
  EXPECT_GT(volume(h), 7.5);
  EXPECT_LT(volume(h), 8.0);
  // Every point lies inside every face plane; the hull is closed (Euler: F = 2V - 4).
  for (const auto& t : h.triangles) {
    const Vec3 n = (h.vertices[t[1]] - h.vertices[t[0]]).cross(h.vertices[t[2]] - h.vertices[t[0]]);
    for (const Vec3& p : pts) ASSERT_LE(n.normalized().dot(p - h.vertices[t[0]]), 1e-9);
  }
  EXPECT_EQ(h.triangles.size(), 2 * h.vertices.size() - 4);
  // Degenerate: coplanar points have no volume.
  EXPECT_EQ(volume(convexHull({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)})),
            0.0);
}

}  // namespace
}  // namespace mbm

namespace mbm {
namespace {

// Points on a disc-shaped joint housing: a cylinder of radius 0.06 and length 0.1 about y.
std::vector<Vec3> housingPoints() {
  std::vector<Vec3> pts;
  for (int i = 0; i < 64; ++i)
    for (double y : {-0.05, 0.05}) {
      const double a = 2 * kPi * i / 64;
      pts.emplace_back(0.06 * std::cos(a), y, 0.06 * std::sin(a));
    }
  return pts;
}

TEST(FitCost, IsTheVolumeWithoutLines) {
  const std::vector<Vec3> pts = housingPoints();
  const std::vector<Primitive> box{fitBoxAlong(pts, Vec3::UnitY())};
  StandoffWeight w;
  EXPECT_EQ(fitCost(box, convexHull(pts), w), totalVolume(box));
  w.lines.push_back({Vec3::Zero(), Vec3::UnitY()});
  EXPECT_EQ(fitCost(box, convexHull(pts), w), totalVolume(box));  // extra = 0
}

TEST(FitCost, CountsStandingOffNearTheLines) {
  const std::vector<Vec3> pts = housingPoints();
  const ConvexHull hull = convexHull(pts);
  const std::vector<Primitive> box{fitBoxAlong(pts, Vec3::UnitY())};
  const std::vector<Primitive> cylinder{fitCylinderAlong(pts, Vec3::UnitY())};
  StandoffWeight w;
  w.extra = 4.0;
  w.reach = 0.08;
  w.lines.push_back({Vec3::Zero(), Vec3::UnitY()});  // the housing's joint axis
  // The box's corners stand off the housing by 0.06 (sqrt 2 - 1) at 0.085 from the axis.
  const double box_cost = fitCost(box, hull, w);
  EXPECT_NEAR(box_cost / totalVolume(box), 1.0 + 4.0 * 0.06 * (std::sqrt(2.0) - 1.0) * std::exp(-2 * 0.06 * 0.06 / (0.08 * 0.08)) / 0.08, 0.1);
  // The cylinder about the axis stands off only by the sampled circle's sagitta.
  EXPECT_LT(fitCost(cylinder, hull, w), 1.01 * totalVolume(cylinder));
  // A line far away makes the standoff cost nothing.
  w.lines[0].point = Vec3(1.0, 0.0, 0.0);
  EXPECT_LT(fitCost(box, hull, w), 1.001 * totalVolume(box));
}

TEST(FitCost, FitBestComparesByCost) {
  // A housing with a thin fin on top: the enclosing box is smaller than the cylinder about
  // the axis, but its corners stand off the housing and fin farther than the cylinder does.
  std::vector<Vec3> pts = housingPoints();
  for (double y : {-0.05, 0.05})
    for (double x : {-0.005, 0.005}) pts.emplace_back(x, y, 0.1);
  const ConvexHull hull = convexHull(pts);
  FitOptions o;
  o.allow_split = false;
  const PrimitiveFit by_volume = fitBest(pts, o);
  EXPECT_EQ(primitiveName(by_volume.primitives[0]), "box");
  EXPECT_EQ(by_volume.cost, by_volume.volume);
  // The (tilted) box is 13 % smaller; its corners stand off 40 mm, the cylinder's side 28 mm.
  o.weight.extra = 10.0;
  o.weight.reach = 0.3;  // the link's size: a far corner counts as well
  o.weight.lines.push_back({Vec3::Zero(), Vec3::UnitY()});
  o.preferred_axes.push_back(Vec3::UnitY());
  const PrimitiveFit by_cost = fitBest(pts, o);
  EXPECT_NE(primitiveName(by_cost.primitives[0]), "box");
  EXPECT_NEAR(by_cost.cost, fitCost(by_cost.primitives, hull, o.weight), 1e-12);
  for (const Primitive& p : {Primitive(fitBox(pts)), Primitive(fitCylinder(pts)), Primitive(fitCapsule(pts)),
                             Primitive(fitCylinderAlong(pts, Vec3::UnitY()))})
    EXPECT_LE(by_cost.cost, fitCost({p}, hull, o.weight)) << to_string(p);
  for (const Vec3& p : pts) EXPECT_TRUE(inside(p, by_cost.primitives[0])) << p.transpose();
}

}  // namespace
}  // namespace mbm
