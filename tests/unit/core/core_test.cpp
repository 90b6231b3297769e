// Core: strict YAML reading, resource resolution, atomic writes, seeded randomness, meshes.
#include "fixture.h"

#include <mbm/geometry.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/rng.h>
#include <mbm/yaml.h>

#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / "mbm_core_test";
  fs::create_directories(d);
  return d;
}

TEST(Yaml, ErrorsNameFileFieldExpectedAndFound) {
  const Yaml doc = Yaml::loadString("a:\n  b: [1, 2, x]\n  c: {d: 3}\n", "cfg.yaml");
  EXPECT_EQ(doc["a"]["b"][1].asDouble(), 2.0);
  EXPECT_INPUT_ERROR(doc["a"]["b"][2].asDouble(), "cfg.yaml: a.b[2]: expected a number, got 'x'");
  EXPECT_INPUT_ERROR(doc["a"]["b"].asDoubles(3), "cfg.yaml: a.b[2]");
  EXPECT_INPUT_ERROR(doc["a"]["b"].asDoubles(2), "a.b: expected 2 numbers, got 3");
  EXPECT_INPUT_ERROR(doc["a"]["c"].asString(), "a.c: expected a string, got a map");
  EXPECT_INPUT_ERROR(doc["a"].required("e", "a list"), "cfg.yaml: a.e: missing (expected a list)");
  EXPECT_INPUT_ERROR(doc["a"]["c"]["d"].asBool(), "expected true or false");
  EXPECT_EQ(doc["a"]["zzz"].asDouble(7.5), 7.5);
  EXPECT_INPUT_ERROR(Yaml::loadString("a: [1, 2\n", "broken.yaml"), "broken.yaml:", "malformed YAML");
  EXPECT_INPUT_ERROR(Yaml::loadFile(tempDir() / "absent.yaml"), "absent.yaml", "cannot read");
}

// Booleans as yaml-cpp reads YAML 1.1's (mbm parses them itself: see Yaml::asBool), and 0 / 1.
TEST(Yaml, BooleansAsYamlReadsThem) {
  const Yaml doc = Yaml::loadString(
      "t: [true, True, TRUE, yes, Yes, on, ON, y, Y, 1]\nf: [false, False, FALSE, no, NO, off, Off, n, N, 0]\n"
      "bad: [tRUE, truthy, '', 2, nope]\n",
      "b.yaml");
  for (int i = 0; i < 10; ++i) {
    EXPECT_TRUE(doc["t"][i].asBool()) << i;
    EXPECT_FALSE(doc["f"][i].asBool()) << i;
  }
  for (int i = 0; i < 5; ++i) {
    const std::string field = "b.yaml: bad[" + std::to_string(i) + "]";
    EXPECT_INPUT_ERROR(doc["bad"][i].asBool(), field.c_str(), "expected true or false");
  }
}

// A run killed between writing a temporary and renaming it leaves "NAME.tmpPID_N": removed once
// PID is gone; a live writer's temporaries and other files stay.
TEST(Paths, StaleTemporariesOfDeadWritersAreRemoved) {
  const fs::path dir = tempDir() / "stale";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // its pid no longer runs
  auto touch = [&](const std::string& name) { std::ofstream(dir / name) << "x"; };
  const std::string dead = std::to_string(child), alive = std::to_string(::getpid());
  touch("scene0008.yaml.tmp" + dead + "_175654494");
  touch("request0008.yaml.tmp" + alive + "_42");
  touch("scene0001.yaml");
  touch("notes.tmp");
  touch("odd.tmp" + dead + "_x");
  EXPECT_EQ(removeStaleTemporaries(dir), 1u);
  EXPECT_FALSE(fs::exists(dir / ("scene0008.yaml.tmp" + dead + "_175654494")));
  for (const std::string& keep : {"request0008.yaml.tmp" + alive + "_42", std::string("scene0001.yaml"),
                                 std::string("notes.tmp"), "odd.tmp" + dead + "_x"})
    EXPECT_TRUE(fs::exists(dir / keep)) << keep;
  fs::remove_all(dir);
}

TEST(Yaml, UnknownKeysWarnOnce) {
  const Yaml doc = Yaml::loadString("known: 1\nsurprise: 2\n", "w.yaml");
  setWarningsEnabled(false);
  const int before = warningCount();
  doc.warnUnknownKeys({"known"});
  doc.warnUnknownKeys({"known"});
  setWarningsEnabled(true);
  EXPECT_EQ(warningCount() - before, 1);
}

TEST(ResourceResolver, PackagesSearchInOrderAndNameEveryPlaceTried) {
  const fs::path a = tempDir() / "pkgs_a", b = tempDir() / "pkgs_b";
  fs::create_directories(a / "robot/urdf");
  fs::create_directories(b / "robot/urdf");
  std::ofstream(a / "robot/urdf/r.urdf") << "a";
  std::ofstream(b / "robot/urdf/r.urdf") << "b";
  ResourceResolver r;
  r.addSearchPath(b);
  r.addSearchPath(a);  // in front
  EXPECT_EQ(r.resolve("package://robot/urdf/r.urdf"), a / "robot/urdf/r.urdf");
  const std::string tried_a = (a / "robot/urdf/missing.urdf").string();
  const std::string tried_b = (b / "robot/urdf/missing.urdf").string();
  EXPECT_INPUT_ERROR(r.resolve("package://robot/urdf/missing.urdf", "/some/config.yaml"), "/some/config.yaml",
                     "package://robot/urdf/missing.urdf", tried_a.c_str(), tried_b.c_str());
  // Relative to the referring file; file:// is a plain path.
  EXPECT_EQ(r.resolve("urdf/r.urdf", a / "robot/config.yaml"), a / "robot/urdf/r.urdf");
  EXPECT_EQ(r.resolve("file://" + (b / "robot/urdf/r.urdf").string()), b / "robot/urdf/r.urdf");
}

TEST(ResourceResolver, EnvironmentPathAndBuiltins) {
  const fs::path a = tempDir() / "pkgs_env";
  fs::create_directories(a / "p");
  std::ofstream(a / "p/f.txt") << "x";
  setenv("MBM_PACKAGE_PATH", ("/nonexistent:" + a.string()).c_str(), 1);
  const ResourceResolver r = ResourceResolver::fromEnvironment();
  unsetenv("MBM_PACKAGE_PATH");
  EXPECT_EQ(r.searchPath().size(), 2u);
  EXPECT_EQ(r.resolve("package://p/f.txt"), a / "p/f.txt");
  // package://mbm/... is the project's own data.
  EXPECT_TRUE(fs::exists(r.resolve("package://mbm/README.md")));
}

TEST(Files, AtomicWriteLeavesNoTemporaryAndReplaces) {
  const fs::path f = tempDir() / "atomic.txt";
  writeFileAtomic(f, "first");
  writeFileAtomic(f, "second");
  EXPECT_EQ(readTextFile(f), "second");
  for (const auto& e : fs::directory_iterator(tempDir()))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  EXPECT_INPUT_ERROR(writeFileAtomic("/proc/mbm_cannot_write/x.txt", "x"), "x.txt", "cannot write");
}

TEST(Rng, SameSeedSameSequenceAndDerivedStreamsDiffer) {
  Rng a(42), b(42), c(deriveSeed(42, 1));
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform(-1, 1);
    EXPECT_EQ(x, b.uniform(-1, 1));
    EXPECT_GE(x, -1);
    EXPECT_LT(x, 1);
  }
  EXPECT_NE(Rng(deriveSeed(42, 0)).next(), c.next());
  // The stream is the standard's mt19937_64, whose 10000th value the standard fixes, and
  // uniform01 uses its top 53 bits: the same on every standard library.
  Rng standard(5489);
  std::uint64_t v = 0;
  for (int i = 0; i < 10000; ++i) v = standard.next();
  EXPECT_EQ(v, 9981545732273789042ULL);
  // Gaussian moments.
  Rng g(7);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = g.gaussian(1.0, 2.0);
    sum += x;
    sq += x * x;
  }
  const double mean = sum / n, var = sq / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(var, 4.0, 0.06);
}

TEST(Meshes, ObjWithScaleIsWeldedAndCached) {
  const fs::path f = tempDir() / "tet.obj";
  std::ofstream(f) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  auto m = loadMeshFile(f, Vec3(2, 3, 4));
  EXPECT_EQ(m->vertices.size(), 4u);
  EXPECT_EQ(m->triangles.size(), 4u);
  const auto [lo, hi] = meshBounds(*m);
  EXPECT_EQ(hi, Vec3(2, 3, 4));
  EXPECT_EQ(lo, Vec3::Zero());
  EXPECT_EQ(loadMeshFile(f, Vec3(2, 3, 4)).get(), m.get());  // cached
  EXPECT_INPUT_ERROR(loadMeshFile(tempDir() / "none.stl"), "none.stl", "cannot load mesh");
}

TEST(Meshes, ColladaUnitsMatchTheStlCollisionMesh) {
  MBM_REQUIRE_SHARED();
  // The Panda's visual DAE and collision STL of a link describe the same body in metres.
  const fs::path dir = test::sharedDir() / "packages/robowflex_resources/panda/meshes";
  auto dae = loadMeshFile(dir / "visual/link1.dae");
  auto stl = loadMeshFile(dir / "collision/link1.stl");
  const auto [dlo, dhi] = meshBounds(*dae);
  const auto [slo, shi] = meshBounds(*stl);
  // Sizes agree to within a fifth (the collision mesh is a simplified shell); a unit error
  // would be a factor of 100 or 1000.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR((dhi - dlo)[k] / (shi - slo)[k], 1.0, 0.2) << "axis " << k;
  // STL stores every vertex once per triangle: welded, it is a closed mesh.
  EXPECT_LT(stl->vertices.size(), stl->triangles.size());
}

}  // namespace
}  // namespace mbm
