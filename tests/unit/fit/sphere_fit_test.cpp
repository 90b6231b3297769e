// Sphere models (sphere_model.h): the spheres hold every point of each link's collision
// geometry (and not with room to spare: shrunk by 1 mm they do not), files round-trip exactly
// and are rejected for other robots or geometry, and sphereModelFor finds, caches and refits.
#include "fixture.h"

#include <mbm/log.h>
#include <mbm/primitive_fit.h>
#include <mbm/rng.h>
#include <mbm/sphere_model.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <thread>
#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

// ---- helpers ------------------------------------------------------------------------------

// Sets an environment variable for one scope, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    had_ = std::getenv(name) != nullptr;
    if (value.empty()) ::unsetenv(name);
    else ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had_) ::setenv(name_, old_.c_str(), 1);
    else ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mbm_spheres_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Vec3 randomDirection(Rng& rng) {
  Vec3 d;
  do d = Vec3(rng.gaussian(), rng.gaussian(), rng.gaussian());
  while (d.norm() < 1e-9);
  return d.normalized();
}

// Points that lie in one collision geometry (its frame): for primitives their corners, rims
// and poles, `n` random points on their surface and `n` inside; for meshes every vertex, the
// vertices of their hull and `n` random points on the hull's triangles.
void geometryPoints(const Shape& s, Rng& rng, int n, std::vector<Vec3>& out) {
  const auto& d = s.dimensions;
  switch (s.type) {
    case Shape::Type::Box: {
      const Vec3 h(d[0] / 2, d[1] / 2, d[2] / 2);
      for (int i = 0; i < 8; ++i) out.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
      for (int i = 0; i < n; ++i) {
        Vec3 p(rng.uniform(-h.x(), h.x()), rng.uniform(-h.y(), h.y()), rng.uniform(-h.z(), h.z()));
        out.push_back(p);
        const int face = static_cast<int>(rng.below(3));  // the same point pushed onto a face
        p[face] = rng.uniform01() < 0.5 ? -h[face] : h[face];
        out.push_back(p);
      }
      break;
    }
    case Shape::Type::Sphere:
      for (int k = 0; k < 3; ++k) {
        out.push_back(d[0] * Vec3::Unit(k));
        out.push_back(-d[0] * Vec3::Unit(k));
      }
      for (int i = 0; i < n; ++i) {
        const Vec3 u = randomDirection(rng);
        out.push_back(d[0] * u);
        out.push_back(d[0] * std::cbrt(rng.uniform01()) * u);
      }
      break;
    case Shape::Type::Cylinder:
    case Shape::Type::Cone: {
      const double h = d[0] / 2, r = d[1];
      const bool cone = s.type == Shape::Type::Cone;
      const auto radiusAt = [&](double z) { return cone ? r * (h - z) / (2 * h) : r; };
      for (int i = 0; i < n; ++i) {
        const double a = rng.uniform(0, 2 * std::numbers::pi);
        const Vec3 u(std::cos(a), std::sin(a), 0.0);
        const double z = rng.uniform(-h, h);
        out.push_back(radiusAt(-h) * u + Vec3(0, 0, -h));  // bottom rim
        if (!cone) out.push_back(r * u + Vec3(0, 0, h));   // top rim
        out.push_back(radiusAt(z) * u + Vec3(0, 0, z));    // side
        out.push_back(radiusAt(z) * std::sqrt(rng.uniform01()) * u + Vec3(0, 0, z));  // inside
      }
      if (cone) out.emplace_back(0, 0, h);
      break;
    }
    case Shape::Type::Mesh: {
      out.insert(out.end(), s.mesh->vertices.begin(), s.mesh->vertices.end());
      const ConvexHull hull = convexHull(s.mesh->vertices);
      out.insert(out.end(), hull.vertices.begin(), hull.vertices.end());
      for (int i = 0; i < n && !hull.triangles.empty(); ++i) {
        const auto& t = hull.triangles[rng.below(hull.triangles.size())];
        double a = rng.uniform01(), b = rng.uniform01();
        if (a + b > 1) a = 1 - a, b = 1 - b;
        const Vec3& p = hull.vertices[t[0]];
        out.push_back(p + a * (hull.vertices[t[1]] - p) + b * (hull.vertices[t[2]] - p));
      }
      break;
    }
    case Shape::Type::Plane: break;
  }
}

// The points of a link's collision geometry, in the link frame.
std::vector<Vec3> linkPoints(const LinkModel& l, Rng& rng, int n) {
  std::vector<Vec3> out;
  for (const LinkGeometry& g : l.collision) {
    std::vector<Vec3> local;
    geometryPoints(g.shape, rng, n, local);
    for (const Vec3& p : local) out.push_back(g.origin * p);
  }
  return out;
}

bool held(const LinkSpheres& l, const Vec3& p, double shrink) {
  for (const CollisionSphere& s : l.spheres)
    if ((p - s.centre).norm() <= s.radius - shrink) return true;
  return false;
}

struct Holding {
  std::size_t points = 0;
  std::size_t outside = 0;           // points in no sphere
  std::size_t outside_shrunk = 0;    // points in no sphere shrunk by 1 mm
  std::size_t links = 0;             // links with geometry
  std::size_t links_shrunk_out = 0;  // of them, links with a point outside their shrunk spheres
  std::string first;                 // the first point outside, for the message
};

Holding checkHolding(const RobotModel& model, const SphereModel& spheres, int n) {
  Holding h;
  Rng rng(7);
  EXPECT_EQ(spheres.links.size(), model.links().size());
  for (std::size_t i = 0; i < model.links().size() && i < spheres.links.size(); ++i) {
    const LinkModel& l = model.link(static_cast<int>(i));
    if (l.collision.empty()) {
      EXPECT_TRUE(spheres.links[i].spheres.empty()) << l.name;
      continue;
    }
    EXPECT_FALSE(spheres.links[i].spheres.empty()) << l.name;
    ++h.links;
    bool out_shrunk = false;
    for (const Vec3& p : linkPoints(l, rng, n)) {
      ++h.points;
      if (!held(spheres.links[i], p, 0.0)) {
        if (h.outside++ == 0)
          h.first = l.name + " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")";
      }
      if (!held(spheres.links[i], p, 1e-3)) {
        ++h.outside_shrunk;
        out_shrunk = true;
      }
    }
    h.links_shrunk_out += out_shrunk;
  }
  return h;
}

// Fits are shared between the tests of this file (deterministic, so once is enough).
const SphereModel& fitted(const std::string& key, const RobotModel& model) {
  static std::mutex mutex;
  static std::map<std::string, SphereModel> fits;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = fits.find(key);
  if (it == fits.end()) it = fits.emplace(key, fitSphereModel(model)).first;
  return it->second;
}

RobotModelPtr builtin(const std::string& name) { return loadRobot(name, ResourceResolver{}, false); }

void expectSame(const SphereModel& a, const SphereModel& b) {
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.fingerprint, b.fingerprint);
  EXPECT_EQ(a.link_names, b.link_names);
  ASSERT_EQ(a.links.size(), b.links.size());
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    ASSERT_EQ(a.links[i].spheres.size(), b.links[i].spheres.size()) << a.link_names[i];
    for (std::size_t k = 0; k < a.links[i].spheres.size(); ++k) {
      EXPECT_EQ(a.links[i].spheres[k].centre, b.links[i].spheres[k].centre) << a.link_names[i] << " " << k;
      EXPECT_EQ(a.links[i].spheres[k].radius, b.links[i].spheres[k].radius) << a.link_names[i] << " " << k;
    }
    EXPECT_EQ(a.links[i].geometry_volume, b.links[i].geometry_volume) << a.link_names[i];
    EXPECT_EQ(a.links[i].sphere_volume, b.links[i].sphere_volume) << a.link_names[i];
  }
}

// A small robot: a box link, a capsule link (cylinder + end spheres) and a cone link.
std::string smallUrdf(double box_x, const std::string& name = "small") {
  return R"(<robot name=")" + name + R"(">
    <link name="base"><collision><origin xyz="0 0 0.05" rpy="0.1 0 0.2"/><geometry><box size=")" +
         std::to_string(box_x) + R"( 0.2 0.1"/></geometry></collision></link>
    <link name="arm">
      <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
      <collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.04"/></geometry></collision>
      <collision><origin xyz="0 0 0.35"/><geometry><sphere radius="0.04"/></geometry></collision>
    </link>
    <link name="tool"/>
    <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.1"/>
      <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="j2" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="0 0 0.4"/></joint>
  </robot>)";
}

// A robot description folder: DIR/small.urdf and DIR/small.yaml naming it.
RobotModelPtr writeSmallRobot(const fs::path& dir, double box_x) {
  fs::create_directories(dir);
  std::ofstream(dir / "small.urdf") << smallUrdf(box_x);
  std::ofstream(dir / "small.yaml") << "urdf: small.urdf\n";
  return loadRobot((dir / "small.yaml").string(), ResourceResolver{}, false);
}

// ---- (a), (b): the spheres hold the geometry, tightly -------------------------------------

class BuiltinSpheres : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinSpheres, HoldEveryPointOfEveryLinkAndNoMore) {
  const RobotModelPtr model = builtin(GetParam());
  const SphereModel& s = fitted(GetParam(), *model);
  EXPECT_EQ(s.robot, model->name());
  EXPECT_EQ(s.fingerprint, collisionFingerprint(*model));
  const Holding h = checkHolding(*model, s, 2000);
  EXPECT_GT(h.points, 10000u);
  EXPECT_EQ(h.outside, 0u) << "first outside: " << h.first;
  // Not vacuous: 1 mm less and points fall out, in most links.
  EXPECT_GT(h.outside_shrunk, 0u);
  EXPECT_GE(h.links_shrunk_out * 10, h.links * 9) << h.links_shrunk_out << " of " << h.links << " links";
  for (std::size_t i = 0; i < s.links.size(); ++i) {
    const LinkSpheres& l = s.links[i];
    if (l.spheres.empty()) continue;
    EXPECT_LE(l.spheres.size(), 12u) << s.link_names[i];
    EXPECT_GT(l.sphere_volume, 0.0) << s.link_names[i];
    EXPECT_LT(l.volumeRatio(), 6.0) << s.link_names[i];  // tight enough to be worth testing first
  }
}

INSTANTIATE_TEST_SUITE_P(Assets, BuiltinSpheres, ::testing::ValuesIn(builtinRobots()),
                         [](const auto& info) { return info.param; });

TEST(Spheres, HoldTheRealUr5Meshes) {
  MBM_REQUIRE_SHARED();
  const RobotModelPtr model = loadRobot((test::sharedDir() / "robots/ur5.yaml").string(), test::sharedResolver(), false);
  std::vector<std::string> progress;
  const SphereModel s = fitSphereModel(*model, {}, [&](const std::string& link) { progress.push_back(link); });
  std::vector<std::string> expected;
  for (const LinkModel& l : model->links())
    if (!l.collision.empty()) expected.push_back(l.name);
  EXPECT_EQ(progress, expected);  // in model order
  const Holding h = checkHolding(*model, s, 3000);
  EXPECT_GT(h.points, 50000u);
  EXPECT_EQ(h.outside, 0u) << "first outside: " << h.first;
  EXPECT_GT(h.outside_shrunk, 0u);
  EXPECT_GE(h.links_shrunk_out * 10, h.links * 9) << h.links_shrunk_out << " of " << h.links << " links";
  double geometry = 0, spheres = 0;
  for (const LinkSpheres& l : s.links) geometry += l.geometry_volume, spheres += l.sphere_volume;
  EXPECT_LT(spheres / geometry, 2.5);
}

TEST(Spheres, OneSphereIsItselfAndCapsulesAreChains) {
  const ResourceResolver r;
  const RobotModelPtr ball = RobotModel::fromStrings(
      R"(<robot name="b"><link name="a"><collision><origin xyz="0.1 0.2 0.3" rpy="0.4 0.5 0.6"/>
         <geometry><sphere radius="0.05"/></geometry></collision></link></robot>)", "", r);
  const SphereModel s = fitSphereModel(*ball);
  ASSERT_EQ(s.links[0].spheres.size(), 1u);
  EXPECT_NEAR(s.links[0].spheres[0].radius, 0.05, 1e-5);
  EXPECT_LT((s.links[0].spheres[0].centre - Vec3(0.1, 0.2, 0.3)).norm(), 1e-5);
  EXPECT_NEAR(s.links[0].volumeRatio(), 1.0, 0.02);

  // A capsule of radius 4 cm, 30 cm between cap centres: a chain of a few spheres on its axis.
  const RobotModelPtr m = RobotModel::fromStrings(smallUrdf(0.3), "", r);
  const SphereModel c = fitSphereModel(*m);
  const LinkSpheres& arm = c.links[static_cast<std::size_t>(m->linkIndex("arm"))];
  EXPECT_GE(arm.spheres.size(), 3u);
  EXPECT_LT(arm.volumeRatio(), 1.6);  // against cylinder + both spheres, counted whole
  for (const CollisionSphere& sp : arm.spheres) {
    EXPECT_LT(std::hypot(sp.centre.x(), sp.centre.y()), 0.005);  // on the axis
    EXPECT_GE(sp.radius, 0.04);
  }
  EXPECT_TRUE(c.links[static_cast<std::size_t>(m->linkIndex("tool"))].spheres.empty());
  EXPECT_EQ(checkHolding(*m, c, 5000).outside, 0u);
}

// Random links of 1 to 4 random primitives at random poses, some overlapping, some apart.
TEST(Spheres, RandomLinksAreHeld) {
  Rng rng(2024);
  std::string urdf = "<robot name=\"random\">";
  const int links = 40;
  for (int l = 0; l < links; ++l) {
    urdf += "<link name=\"l" + std::to_string(l) + "\">";
    const int n = 1 + static_cast<int>(rng.below(4));
    for (int g = 0; g < n; ++g) {
      const auto num = [&](double lo, double hi) { return std::to_string(rng.uniform(lo, hi)); };
      urdf += "<collision><origin xyz=\"" + num(-0.2, 0.2) + " " + num(-0.2, 0.2) + " " + num(-0.2, 0.2) + "\" rpy=\"" +
              num(-3, 3) + " " + num(-3, 3) + " " + num(-3, 3) + "\"/><geometry>";
      switch (rng.below(3)) {
        case 0: urdf += "<box size=\"" + num(0.005, 0.3) + " " + num(0.005, 0.3) + " " + num(0.005, 0.3) + "\"/>"; break;
        case 1: urdf += "<cylinder radius=\"" + num(0.005, 0.1) + "\" length=\"" + num(0.005, 0.4) + "\"/>"; break;
        default: urdf += "<sphere radius=\"" + num(0.005, 0.15) + "\"/>"; break;
      }
      urdf += "</geometry></collision>";
    }
    urdf += "</link>";
    if (l > 0)
      urdf += "<joint name=\"j" + std::to_string(l) + "\" type=\"fixed\"><parent link=\"l" + std::to_string(l - 1) +
              "\"/><child link=\"l" + std::to_string(l) + "\"/></joint>";
  }
  urdf += "</robot>";
  const RobotModelPtr m = RobotModel::fromStrings(urdf, "", ResourceResolver{});
  const SphereModel s = fitSphereModel(*m);
  const Holding h = checkHolding(*m, s, 4000);
  EXPECT_GT(h.points, 500000u);
  EXPECT_EQ(h.outside, 0u) << "first outside: " << h.first;
  EXPECT_GE(h.links_shrunk_out * 10, h.links * 9) << h.links_shrunk_out << " of " << h.links << " links";
}

TEST(Spheres, ConesAndFlatMeshesAreHeld) {
  const fs::path dir = freshDir("flat");
  std::ofstream(dir / "flat.stl") << "solid f\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.2 0 0\n"
                                     "vertex 0 0.1 0\nendloop\nendfacet\nendsolid f\n";
  const ResourceResolver r;
  const RobotModelPtr m = RobotModel::fromStrings(
      R"(<robot name="c"><link name="a"><collision><geometry><mesh filename=")" + (dir / "flat.stl").string() +
          R"("/></geometry></collision></link></robot>)",
      "", r);
  const SphereModel s = fitSphereModel(*m);
  EXPECT_EQ(checkHolding(*m, s, 2000).outside, 0u);
  // A cone is no URDF shape: put one on a link by hand.
  RobotModelPtr cone = RobotModel::fromStrings(smallUrdf(0.3), "", r);
  auto edited = std::make_shared<RobotModel>(*cone);
  auto& geom = const_cast<std::vector<LinkGeometry>&>(edited->link(0).collision);
  geom[0].shape.type = Shape::Type::Cone;
  geom[0].shape.dimensions = {0.3, 0.1};
  const SphereModel sc = fitSphereModel(*edited);
  EXPECT_EQ(checkHolding(*edited, sc, 5000).outside, 0u);
  geom[0].shape.type = Shape::Type::Plane;
  EXPECT_INPUT_ERROR(fitSphereModel(*edited), "link base", "plane");
  fs::remove_all(dir);
}

// ---- (c): files ---------------------------------------------------------------------------

TEST(Spheres, FilesRoundTripExactly) {
  const RobotModelPtr model = builtin("panda");
  const SphereModel& s = fitted("panda", *model);
  const fs::path dir = freshDir("roundtrip");
  writeSphereModel(s, dir / "panda.spheres.yaml");
  const SphereModel back = readSphereModel(dir / "panda.spheres.yaml", *model);
  expectSame(s, back);
  EXPECT_EQ(sphereModelYaml(back), sphereModelYaml(s));
  EXPECT_EQ(back.sphereCount(), s.sphereCount());
  // Names YAML would read otherwise are quoted.
  const RobotModelPtr odd = RobotModel::fromStrings(
      R"(<robot name="null"><link name="a: b #c &quot;d&quot;"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link></robot>)",
      "", ResourceResolver{});
  const SphereModel so = fitSphereModel(*odd);
  writeSphereModel(so, dir / "odd.spheres.yaml");
  expectSame(readSphereModel(dir / "odd.spheres.yaml", *odd), so);
  fs::remove_all(dir);
}

TEST(Spheres, FilesForOtherRobotsOrGeometryAreRejected) {
  const fs::path dir = freshDir("reject");
  const RobotModelPtr panda = builtin("panda"), ur5 = builtin("ur5");
  writeSphereModel(fitted("panda", *panda), dir / "panda.spheres.yaml");
  const std::string expected = "expected '" + ur5->name() + "'";
  EXPECT_INPUT_ERROR(readSphereModel(dir / "panda.spheres.yaml", *ur5), "panda.spheres.yaml", "robot", expected.c_str());

  const ResourceResolver r;
  const RobotModelPtr a = RobotModel::fromStrings(smallUrdf(0.3), "", r);
  const RobotModelPtr b = RobotModel::fromStrings(smallUrdf(0.31), "", r);  // the box 1 cm longer
  EXPECT_NE(collisionFingerprint(*a), collisionFingerprint(*b));
  EXPECT_EQ(collisionFingerprint(*a), collisionFingerprint(*RobotModel::fromStrings(smallUrdf(0.3), "", r)));
  writeSphereModel(fitSphereModel(*a), dir / "small.spheres.yaml");
  EXPECT_NO_THROW(readSphereModel(dir / "small.spheres.yaml", *a));
  EXPECT_INPUT_ERROR(readSphereModel(dir / "small.spheres.yaml", *b), "small.spheres.yaml", "fingerprint",
                     "made for other geometry");
  fs::remove_all(dir);
}

TEST(Spheres, MalformedFilesNameTheField) {
  const ResourceResolver r;
  const RobotModelPtr m = RobotModel::fromStrings(smallUrdf(0.3), "", r);
  const std::string good = sphereModelYaml(fitSphereModel(*m));
  const fs::path dir = freshDir("malformed");
  const fs::path file = dir / "small.spheres.yaml";
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
    std::ofstream(file) << t;
    return file;
  };
  setWarningsEnabled(false);
  // The first sphere of link 1 ("arm"): "      - [" starts each sphere.
  const std::size_t arm = good.find("- link: arm");
  const std::size_t first = good.find("      - [", arm);
  const std::string line = good.substr(first, good.find('\n', first) - first);
  EXPECT_INPUT_ERROR(readSphereModel(edited(line, "      - [1, 2, x, 3]"), *m), "small.spheres.yaml",
                     "links[1].spheres[0]", "number");
  EXPECT_INPUT_ERROR(readSphereModel(edited(line, "      - [1, 2, 3]"), *m), "links[1].spheres[0]", "4 numbers");
  EXPECT_INPUT_ERROR(readSphereModel(edited(line, "      - [1, 2, 3, -0.5]"), *m), "links[1].spheres[0]",
                     "radius >= 0");
  EXPECT_INPUT_ERROR(readSphereModel(edited("- link: arm", "- link: forearm"), *m), "links[1].link", "'arm'",
                     "'forearm'");
  EXPECT_INPUT_ERROR(readSphereModel(edited("fingerprint: \"", "fingerprint: \"zz"), *m), "fingerprint", "16 hex digits");
  EXPECT_INPUT_ERROR(readSphereModel(edited("links:", "linkz:"), *m), "links", "missing");
  EXPECT_INPUT_ERROR(readSphereModel(edited("robot: small", "robot: big"), *m), "robot", "'small'", "'big'");
  EXPECT_INPUT_ERROR(readSphereModel(edited("sphere_count: ", "sphere_count: 1"), *m), "sphere_count");
  EXPECT_INPUT_ERROR(readSphereModel(edited("- link: tool\n    spheres: []", "- link: tool\n    spheres: [[0, 0, 0, 1]]"), *m),
                     "links[2].spheres", "no collision geometry");
  EXPECT_INPUT_ERROR(readSphereModel(dir / "absent.yaml", *m), "absent.yaml");
  setWarningsEnabled(true);
  fs::remove_all(dir);
}

// ---- (d): sphereModelFor -------------------------------------------------------------------

TEST(Spheres, SphereModelForReadsBesideElseFitsIntoTheCache) {
  const fs::path dir = freshDir("for");
  const ScopedEnv cache("MBM_CACHE_DIR", (dir / "cache").string());
  setWarningsEnabled(false);

  // A matching file beside the description is read (radii 1 cm larger than a fit: not a fit).
  const RobotModelPtr a = writeSmallRobot(dir / "a", 0.3);
  EXPECT_EQ(sphereModelPathBeside(*a), dir / "a" / "small.spheres.yaml");
  SphereModel besideA = fitSphereModel(*a);
  for (LinkSpheres& l : besideA.links)
    for (CollisionSphere& s : l.spheres) s.radius += 0.01;
  writeSphereModel(besideA, sphereModelPathBeside(*a));
  const SphereModelPtr fromA = sphereModelFor(a);
  expectSame(*fromA, besideA);
  EXPECT_FALSE(fs::exists(dir / "cache")) << "nothing cached when the file beside matches";
  EXPECT_EQ(sphereModelFor(a), fromA);  // once per model
  EXPECT_EQ(sphereModelFor(loadRobot((dir / "a" / "small.yaml").string(), ResourceResolver{}, false)), fromA);

  // Another geometry with a stale file beside: one warning, a fit, written to the cache.
  const RobotModelPtr b = writeSmallRobot(dir / "b", 0.32);
  fs::copy_file(sphereModelPathBeside(*a), sphereModelPathBeside(*b));
  const int warnings = warningCount();
  const SphereModelPtr fromB = sphereModelFor(b);
  EXPECT_EQ(warningCount(), warnings + 1);
  const SphereModel fitB = fitSphereModel(*b);
  expectSame(*fromB, fitB);
  expectSame(fitSphereModel(*b), fitB);  // deterministic
  const fs::path cached = sphereModelCachePath(*b);
  EXPECT_EQ(cached.parent_path(), dir / "cache" / "spheres");
  EXPECT_EQ(cached.filename().string().size(), std::string("small-0123456789abcdef.yaml").size());
  ASSERT_TRUE(fs::exists(cached));
  expectSame(readSphereModel(cached, *b), fitB);

  // An unwritable cache: one warning, the fit still returned.
  std::ofstream(dir / "not_a_folder") << "x";
  {
    const ScopedEnv bad("MBM_CACHE_DIR", (dir / "not_a_folder").string());
    const RobotModelPtr c = writeSmallRobot(dir / "c", 0.34);
    const int before = warningCount();
    const SphereModelPtr fromC = sphereModelFor(c);
    EXPECT_EQ(warningCount(), before + 1);
    expectSame(*fromC, fitSphereModel(*c));
  }
  setWarningsEnabled(true);
  fs::remove_all(dir);
}

TEST(Spheres, SphereModelForFitsOnceForManyThreads) {
  const fs::path dir = freshDir("threads");
  const ScopedEnv cache("MBM_CACHE_DIR", (dir / "cache").string());
  const RobotModelPtr m = writeSmallRobot(dir / "robot", 0.36);
  std::vector<SphereModelPtr> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t) threads.emplace_back([&, t]() { got[t] = sphereModelFor(m); });
  for (std::thread& t : threads) t.join();
  for (const SphereModelPtr& g : got) EXPECT_EQ(g, got[0]);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "cache" / "spheres")) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  fs::remove_all(dir);
}

TEST(Spheres, CacheFolderFollowsTheEnvironment) {
  const ResourceResolver r;
  const RobotModelPtr m = RobotModel::fromStrings(smallUrdf(0.3), "", r);
  EXPECT_TRUE(sphereModelPathBeside(*m).empty());  // made from strings: nothing beside
  const ScopedEnv mbm("MBM_CACHE_DIR", "");
  {
    const ScopedEnv xdg("XDG_CACHE_HOME", "/x/cache");
    EXPECT_EQ(sphereModelCachePath(*m).parent_path(), fs::path("/x/cache/mbm/spheres"));
  }
  const ScopedEnv xdg("XDG_CACHE_HOME", "");
  {
    const ScopedEnv home("HOME", "/home/someone");
    EXPECT_EQ(sphereModelCachePath(*m).parent_path(), fs::path("/home/someone/.cache/mbm/spheres"));
  }
  const ScopedEnv home("HOME", "");
  EXPECT_TRUE(sphereModelCachePath(*m).empty());
}

// ---- (e): the committed files match the committed robots ----------------------------------

TEST_P(BuiltinSpheres, CommittedFileIsTheOneUsed) {
  const fs::path dir = freshDir("committed_" + GetParam());
  const ScopedEnv cache("MBM_CACHE_DIR", dir.string());
  const RobotModelPtr model = builtin(GetParam());
  const fs::path beside = sphereModelPathBeside(*model);
  EXPECT_EQ(beside, builtinAssetsDir() / "robots" / GetParam() / (GetParam() + ".spheres.yaml"));
  ASSERT_TRUE(fs::exists(beside)) << "run: mbm robot fit-spheres " << GetParam();
  const int warnings = warningCount();
  const SphereModelPtr s = sphereModelFor(model);
  EXPECT_EQ(warningCount(), warnings) << "the committed file is for other geometry: refit it";
  expectSame(*s, readSphereModel(beside, *model));
  EXPECT_TRUE(fs::is_empty(dir)) << "nothing fitted or cached";
  EXPECT_EQ(checkHolding(*model, *s, 500).outside, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mbm
