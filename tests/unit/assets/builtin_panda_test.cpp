// The built-in Panda (assets/robots/panda): its kinematics equal the real Panda's, and its
// primitive collision geometry contains the real collision meshes.
//
// Parsed with urdfdom directly (not mbm_model) so the asset is checked independently of
// mbm's own loader.
#include "asset_helpers.h"
#include "fixture.h"

#include <mbm/geometry.h>
#include <mbm/primitive_fit.h>

#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <cctype>
#include <set>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using test::collisionPrimitives;
using test::forwardKinematics;
using test::fusedPrimitives;
using test::insideAny;
using test::parseFile;
using test::surfacePoints;
using test::toPose;

fs::path builtinDir() { return test::sourceDir() / "assets" / "robots" / "panda"; }
fs::path realDir() { return test::sharedDir() / "packages" / "robowflex_resources" / "panda"; }

TEST(BuiltinPanda, ParsesAndUsesOnlyPrimitives) {
  const auto model = parseFile(builtinDir() / "panda.urdf");
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getName(), "panda");
  EXPECT_EQ(model->links_.size(), 12u);
  EXPECT_EQ(model->joints_.size(), 11u);
  for (const auto& [name, link] : model->links_) {
    const auto prims = collisionPrimitives(*link);
    EXPECT_EQ(link->visual_array.size(), link->collision_array.size()) << name;
    for (const auto& v : link->visual_array) {
      EXPECT_FALSE(std::dynamic_pointer_cast<urdf::Mesh>(v->geometry)) << name << ": a visual mesh";
      ASSERT_TRUE(v->material) << name << ": a visual without material";
      EXPECT_FALSE(v->material_name.empty()) << name;
    }
    // Every sphere belongs to a capsule: the same radius, centred on a cylinder's end cap.
    const auto fused = fusedPrimitives(prims);
    for (const Primitive& p : fused)
      EXPECT_FALSE(std::holds_alternative<Sphere>(p)) << name << ": a sphere not on a capsule";
  }
  EXPECT_TRUE(model->getLink("panda_link8")->collision_array.empty());
}

TEST(BuiltinPanda, KinematicsMatchTheRealPanda) {
  MBM_REQUIRE_SHARED();
  const auto real = parseFile(realDir() / "urdf" / "panda.urdf");
  const auto mine = parseFile(builtinDir() / "panda.urdf");
  ASSERT_TRUE(real && mine);
  std::set<std::string> real_links, my_links;
  for (const auto& [name, link] : real->links_) real_links.insert(name);
  for (const auto& [name, link] : mine->links_) my_links.insert(name);
  EXPECT_EQ(my_links, real_links);
  EXPECT_EQ(mine->joints_.size(), real->joints_.size());
  EXPECT_EQ(mine->getRoot()->name, real->getRoot()->name);
  constexpr double tol = 1e-12;
  for (const auto& [name, rj] : real->joints_) {
    SCOPED_TRACE(name);
    const auto mj = mine->getJoint(name);
    ASSERT_TRUE(mj) << "missing joint";
    EXPECT_EQ(mj->type, rj->type);
    EXPECT_EQ(mj->parent_link_name, rj->parent_link_name);
    EXPECT_EQ(mj->child_link_name, rj->child_link_name);
    const Pose a = toPose(mj->parent_to_joint_origin_transform);
    const Pose b = toPose(rj->parent_to_joint_origin_transform);
    EXPECT_LE((a.translation() - b.translation()).norm(), tol);
    EXPECT_LE((a.linear() - b.linear()).norm(), tol);
    EXPECT_LE((Vec3(mj->axis.x, mj->axis.y, mj->axis.z) - Vec3(rj->axis.x, rj->axis.y, rj->axis.z))
                  .norm(),
              tol);
    ASSERT_EQ(static_cast<bool>(mj->limits), static_cast<bool>(rj->limits));
    if (rj->limits) {
      EXPECT_NEAR(mj->limits->lower, rj->limits->lower, tol);
      EXPECT_NEAR(mj->limits->upper, rj->limits->upper, tol);
      EXPECT_NEAR(mj->limits->velocity, rj->limits->velocity, tol);
      EXPECT_NEAR(mj->limits->effort, rj->limits->effort, tol);
    }
    ASSERT_EQ(static_cast<bool>(mj->mimic), static_cast<bool>(rj->mimic));
    if (rj->mimic) {
      EXPECT_EQ(mj->mimic->joint_name, rj->mimic->joint_name);
      EXPECT_NEAR(mj->mimic->multiplier, rj->mimic->multiplier, tol);
      EXPECT_NEAR(mj->mimic->offset, rj->mimic->offset, tol);
    }
    ASSERT_EQ(static_cast<bool>(mj->safety), static_cast<bool>(rj->safety));
    if (rj->safety) {
      EXPECT_NEAR(mj->safety->soft_lower_limit, rj->safety->soft_lower_limit, tol);
      EXPECT_NEAR(mj->safety->soft_upper_limit, rj->safety->soft_upper_limit, tol);
    }
  }
}

// Each real link's collision mesh (in the link frame, the real collision origin applied).
struct RealLink {
  std::string name;
  std::vector<Vec3> vertices;
  std::shared_ptr<const Mesh> mesh;
  Pose origin;
};

std::vector<RealLink> realCollisionMeshes() {
  std::vector<RealLink> out;
  const auto real = parseFile(realDir() / "urdf" / "panda.urdf");
  if (!real) return out;
  const ResourceResolver resolver = test::sharedResolver();
  for (const auto& [name, link] : real->links_) {
    for (const auto& c : link->collision_array) {
      const auto m = std::dynamic_pointer_cast<urdf::Mesh>(c->geometry);
      if (!m) continue;
      RealLink r;
      r.name = name;
      r.origin = toPose(c->origin);
      r.mesh = loadMeshFile(resolver.resolve(m->filename), Vec3(m->scale.x, m->scale.y, m->scale.z));
      for (const Vec3& v : r.mesh->vertices) r.vertices.push_back(r.origin * v);
      out.push_back(std::move(r));
    }
  }
  return out;
}

TEST(BuiltinPanda, PrimitivesContainEveryRealMeshVertex) {
  MBM_REQUIRE_SHARED();
  const auto mine = parseFile(builtinDir() / "panda.urdf");
  ASSERT_TRUE(mine);
  const auto reals = realCollisionMeshes();
  EXPECT_EQ(reals.size(), 11u);  // the fingers share a mesh
  for (const RealLink& r : reals) {
    const auto prims = collisionPrimitives(*mine->getLink(r.name));
    ASSERT_FALSE(prims.empty()) << r.name;
    int outside = 0;
    for (const Vec3& v : r.vertices) outside += insideAny(v, prims) ? 0 : 1;
    EXPECT_EQ(outside, 0) << r.name << ": " << outside << " of " << r.vertices.size()
                          << " vertices outside the primitives";
  }
}

// Vertices are not enough for a union of several primitives: a gap could open between two
// of them. The real meshes are convex, so check points all over the surface and a grid
// through the inside of each mesh's hull.
TEST(BuiltinPanda, PrimitivesContainTheWholeRealMesh) {
  MBM_REQUIRE_SHARED();
  const auto mine = parseFile(builtinDir() / "panda.urdf");
  ASSERT_TRUE(mine);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const RealLink& r : realCollisionMeshes()) {
    const auto prims = collisionPrimitives(*mine->getLink(r.name));
    int outside = 0, tried = 0;
    for (const auto& t : r.mesh->triangles)
      for (int k = 0; k < 50; ++k) {
        double a = u(rng), b = u(rng);
        if (a + b > 1) a = 1 - a, b = 1 - b;
        const Vec3& p0 = r.mesh->vertices[t[0]];
        const Vec3 p = r.origin * (p0 + a * (r.mesh->vertices[t[1]] - p0) +
                                   b * (r.mesh->vertices[t[2]] - p0));
        ++tried;
        outside += insideAny(p, prims) ? 0 : 1;
      }
    const ConvexHull hull = convexHull(r.vertices);
    Vec3 lo = r.vertices[0], hi = lo;
    for (const Vec3& v : r.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    const double step = 0.003;
    for (double x = lo.x(); x <= hi.x(); x += step)
      for (double y = lo.y(); y <= hi.y(); y += step)
        for (double z = lo.z(); z <= hi.z(); z += step) {
          const Vec3 p(x, y, z);
          bool in_hull = true;
          for (const auto& t : hull.triangles) {
            const Vec3& a = hull.vertices[t[0]];
            const Vec3 n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
            if (n.dot(p - a) > 0) {
              in_hull = false;
              break;
            }
          }
          if (!in_hull) continue;
          ++tried;
          outside += insideAny(p, prims) ? 0 : 1;
        }
    EXPECT_EQ(outside, 0) << r.name << ": " << outside << " of " << tried << " points outside";
  }
}

TEST(BuiltinPanda, ReportVolumeRatios) {
  MBM_REQUIRE_SHARED();
  const auto mine = parseFile(builtinDir() / "panda.urdf");
  ASSERT_TRUE(mine);
  std::printf("  link               primitives  volume/hull (sum of primitive volumes)\n");
  for (const RealLink& r : realCollisionMeshes()) {
    const auto fused = fusedPrimitives(collisionPrimitives(*mine->getLink(r.name)));
    const double hull = volume(convexHull(r.vertices));
    ASSERT_GT(hull, 0.0) << r.name;
    std::printf("  %-18s %10zu  %.3f\n", r.name.c_str(), fused.size(), totalVolume(fused) / hull);
  }
}

// ---- SRDF and description ----------------------------------------------------------------

// A minimal reader for the SRDF's flat XML (no regex: libstdc++'s recursive matcher
// overflows the stack on long inputs). An element's attributes as "k=v;" in sorted order,
// so attribute order does not matter.
std::string attributes(const std::string& element) {
  std::map<std::string, std::string> sorted;
  std::size_t pos = 0;
  while ((pos = element.find('=', pos)) != std::string::npos) {
    std::size_t key_end = pos, key_begin = pos;
    while (key_begin > 0 && (std::isalnum(static_cast<unsigned char>(element[key_begin - 1])) ||
                             element[key_begin - 1] == '_'))
      --key_begin;
    const std::size_t open = element.find('"', pos), close = element.find('"', open + 1);
    if (open == std::string::npos || close == std::string::npos) break;
    sorted[element.substr(key_begin, key_end - key_begin)] =
        element.substr(open + 1, close - open - 1);
    pos = close + 1;
  }
  std::string out;
  for (const auto& [k, v] : sorted) out += k + "=" + v + ";";
  return out;
}

// Every <tag .../> or <tag ...>...</tag> of the text (comments removed), as its attributes;
// for block elements followed by their self-closing descendants (tag and attributes, sorted).
std::multiset<std::string> elements(std::string text, const std::string& tag) {
  for (std::size_t c; (c = text.find("<!--")) != std::string::npos;)
    text.erase(c, text.find("-->", c) + 3 - c);
  std::multiset<std::string> out;
  const std::string open = "<" + tag;
  for (std::size_t pos = 0; (pos = text.find(open, pos)) != std::string::npos;) {
    const char next = text[pos + open.size()];
    if (!std::isspace(static_cast<unsigned char>(next)) && next != '>' && next != '/') {
      pos += open.size();
      continue;
    }
    const std::size_t end = text.find('>', pos);
    const bool self_closing = text[end - 1] == '/';
    std::string key = attributes(text.substr(pos, end - pos));
    pos = end + 1;
    if (!self_closing) {
      const std::size_t close = text.find("</" + tag + ">", pos);
      const std::string inner = text.substr(pos, close - pos);
      std::multiset<std::string> kids;
      for (std::size_t k = 0; (k = inner.find('<', k)) != std::string::npos;) {
        const std::size_t kend = inner.find('>', k);
        if (kend == std::string::npos) break;
        if (inner[k + 1] != '/' && inner[kend - 1] == '/') {  // a self-closing descendant
          const std::string child = inner.substr(k + 1, kend - k - 2);
          const std::size_t name_end = child.find_first_of(" \t\r\n");
          kids.insert(child.substr(0, name_end) + "(" + attributes(child) + ")");
        }
        k = kend + 1;
      }
      for (const auto& kid : kids) key += " " + kid;
      pos = close;
    }
    out.insert(key);
  }
  return out;
}

std::set<std::string> disabledPairs(const fs::path& file) {
  std::set<std::string> out;
  for (const std::string& e : elements(readTextFile(file), "disable_collisions")) {
    const auto value = [&](const std::string& key) {
      const std::size_t at = e.find(key + "=") + key.size() + 1;
      return e.substr(at, e.find(';', at) - at);
    };
    std::string a = value("link1"), b = value("link2");
    if (b < a) std::swap(a, b);
    out.insert(a + " " + b);
  }
  return out;
}

TEST(BuiltinPanda, SrdfHasTheRealSemantics) {
  MBM_REQUIRE_SHARED();
  const std::string mine = readTextFile(builtinDir() / "panda.srdf");
  const std::string real = readTextFile(realDir() / "config" / "panda.srdf");
  for (const char* tag : {"group", "group_state", "end_effector", "virtual_joint", "robot"}) {
    EXPECT_EQ(elements(mine, tag), elements(real, tag)) << tag;
    EXPECT_FALSE(elements(mine, tag).empty()) << tag;
  }
  EXPECT_EQ(elements(mine, "disable_collisions").size(), 34u);
  EXPECT_EQ(disabledPairs(builtinDir() / "panda.srdf"),
            disabledPairs(realDir() / "config" / "panda.srdf"));
}

TEST(BuiltinPanda, DescriptionNamesTheBuiltinFiles) {
  const YAML::Node d = YAML::LoadFile((builtinDir() / "panda.yaml").string());
  EXPECT_EQ(d["urdf"].as<std::string>(), "package://mbm/assets/robots/panda/panda.urdf");
  EXPECT_EQ(d["srdf"].as<std::string>(), "package://mbm/assets/robots/panda/panda.srdf");
  EXPECT_EQ(d["kinematics"].as<std::string>(),
            "package://mbm/assets/robots/panda/kinematics.yaml");
  EXPECT_EQ(d["limits"].as<std::string>(), "package://mbm/assets/robots/panda/joint_limits.yaml");
  for (const char* key : {"urdf", "srdf", "kinematics", "limits"}) {
    const std::string uri = d[key].as<std::string>();
    EXPECT_TRUE(fs::exists(test::sourceDir() / uri.substr(std::string("package://mbm/").size())))
        << uri;
  }
  if (!test::haveShared()) return;
  const YAML::Node o = YAML::LoadFile(
      (test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml").string());
  const auto state = [](const YAML::Node& n) {
    std::map<std::string, double> s;
    const auto names = n["robot_state"]["joint_state"]["name"];
    const auto pos = n["robot_state"]["joint_state"]["position"];
    for (std::size_t i = 0; i < names.size(); ++i)
      s[names[i].as<std::string>()] = pos[i].as<double>();
    return s;
  };
  EXPECT_EQ(state(d), state(o));
}

TEST(BuiltinPanda, NoFileIsACopy) {
  MBM_REQUIRE_SHARED();
  const std::map<std::string, fs::path> originals{
      {"panda.urdf", realDir() / "urdf/panda.urdf"},
      {"panda.srdf", realDir() / "config/panda.srdf"},
      {"joint_limits.yaml", realDir() / "config/joint_limits.yaml"},
      {"kinematics.yaml", realDir() / "config/kinematics.yaml"},
      {"panda.yaml", test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml"}};
  for (const auto& [name, original] : originals)
    EXPECT_NE(readTextFile(builtinDir() / name), readTextFile(original)) << name;
}

// Independently of mbm's checker (this test links no collision code): sample each
// primitive's surface and test the points against the other link's primitives. Two convex
// solids that overlap have a surface point of one inside the other, so dense samples find
// any overlap deeper than their spacing.
TEST(BuiltinPanda, NamedStatesHaveNoSelfContact) {
  const auto model = parseFile(builtinDir() / "panda.urdf");
  ASSERT_TRUE(model);
  const auto disabled = disabledPairs(builtinDir() / "panda.srdf");
  const std::vector<std::string> arm{"panda_joint1", "panda_joint2", "panda_joint3",
                                     "panda_joint4", "panda_joint5", "panda_joint6",
                                     "panda_joint7"};
  const std::map<std::string, std::vector<double>> states{
      {"ready", {0, -0.785, 0, -2.356, 0, 1.571, 0.785}},
      {"extended", {0, 0, 0, 0, 0, 1.571, 0.785}}};
  std::vector<std::string> links;
  for (const auto& [name, link] : model->links_)
    if (!link->collision_array.empty()) links.push_back(name);
  for (const auto& [state, values] : states)
    for (const double finger : {0.0, 0.035, 0.065}) {
      std::map<std::string, double> q{{"panda_finger_joint1", finger}};
      for (std::size_t i = 0; i < arm.size(); ++i) q[arm[i]] = values[i];
      const auto poses = forwardKinematics(*model, q);
      std::map<std::string, std::vector<Primitive>> world;
      for (const auto& name : links)
        for (Primitive p : collisionPrimitives(*model->getLink(name))) {
          std::visit([&](auto& s) { s.pose = poses.at(name) * s.pose; }, p);
          world[name].push_back(p);
        }
      std::mt19937 rng(11);
      for (std::size_t i = 0; i < links.size(); ++i)
        for (std::size_t j = 0; j < links.size(); ++j) {
          if (i == j) continue;
          const std::string a = std::min(links[i], links[j]), b = std::max(links[i], links[j]);
          if (disabled.count(a + " " + b)) continue;
          int inside_count = 0;
          for (const Primitive& p : world[links[i]])
            for (const Vec3& x : surfacePoints(p, rng, 2000))
              inside_count += insideAny(x, world[links[j]]) ? 1 : 0;
          EXPECT_EQ(inside_count, 0) << state << " (fingers " << finger << "): " << links[i]
                                     << " touches " << links[j];
        }
    }
}

}  // namespace
}  // namespace mbm
