// OctoMaps in scene YAML (world.octomap as robowflex writes and reads it), PCD point clouds and
// .bt files.
#define OCTOMAP_NODEBUGOUT  // octomap's headers print a line per tree written otherwise

#include "fixture.h"

#include <mbm/log.h>
#include <mbm/octomap_msg.h>
#include <mbm/paths.h>
#include <mbm/scene.h>
#include <mbm/yaml.h>

#include <octomap/OcTree.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <regex>
#include <sstream>
#include <tuple>

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

// A tree with a few hundred occupied and free leaves, some updated several times (so that
// log-odds differ from leaf to leaf), at several depths after pruning.
std::shared_ptr<octomap::OcTree> randomTree(unsigned seed, double resolution = 0.05) {
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 0; i < 400; ++i) {
    const octomap::point3d p(static_cast<float>(u(rng)), static_cast<float>(u(rng)),
                             static_cast<float>(0.5 * u(rng)));
    const bool occupied = rng() % 3 != 0;
    const unsigned updates = 1 + rng() % 3;
    for (unsigned k = 0; k < updates; ++k) tree->updateNode(p, occupied);
  }
  // A solid block that prunes into larger leaves.
  for (double x = 0; x < 0.4; x += resolution)
    for (double y = 0; y < 0.4; y += resolution)
      for (double z = 0; z < 0.4; z += resolution)
        tree->updateNode(octomap::point3d(static_cast<float>(x + 1.0), static_cast<float>(y),
                                          static_cast<float>(z)),
                         true);
  tree->prune();
  return tree;
}

// Every node (leaves and inner ones): key, depth, whether a leaf, log-odds; in a fixed order.
using NodeInfo = std::tuple<int, int, int, unsigned, bool, float>;
std::vector<NodeInfo> nodes(const octomap::OcTree& t, bool leaves_only) {
  std::vector<NodeInfo> out;
  for (auto it = t.begin_tree(); it != t.end_tree(); ++it) {
    if (leaves_only && !it.isLeaf()) continue;
    const auto k = it.getKey();
    out.emplace_back(k[0], k[1], k[2], it.getDepth(), it.isLeaf(), it->getLogOdds());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t count(const octomap::OcTree& t, bool occupied) {
  std::size_t n = 0;
  for (auto it = t.begin_leafs(); it != t.end_leafs(); ++it) n += t.isNodeOccupied(*it) == occupied;
  return n;
}

mbm::Yaml yamlOf(const std::string& text, const std::string& field = "data") {
  const auto root = mbm::Yaml::loadString(text, "test.yaml");
  return root[field];
}

mbm::PlanningScene parse(const std::string& text, const std::string& name = "octo.yaml") {
  const mbm::ResourceResolver resolver;
  return mbm::parsePlanningScene(text, name, resolver);
}

// A scene file with world.octomap.octomap's fields as given.
std::string sceneWithOctomap(const std::string& octomap_fields) {
  return "name: sensed\nworld:\n  octomap:\n    header: {frame_id: base_link}\n"
         "    origin: {position: [0, 0, 0], orientation: [0, 0, 0, 1]}\n"
         "    octomap: {" + octomap_fields + "}\n";
}

std::string listOf(const std::string& bytes) {
  std::string out = "[";
  for (std::size_t i = 0; i < bytes.size(); ++i)
    out += (i ? ", " : "") + std::to_string(static_cast<int>(static_cast<signed char>(bytes[i])));
  return out + "]";
}

std::string stream(const octomap::OcTree& t, bool binary) {
  std::ostringstream s;
  if (binary) t.writeBinaryData(s);
  else t.writeData(s);
  return s.str();
}

fs::path tempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mbm_test_octomap_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

mbm::OctomapWithPose placed(std::shared_ptr<const octomap::OcTree> tree, bool binary) {
  mbm::OctomapWithPose map;
  map.frame_id = "base_link";
  map.origin = mbm::Pose::Identity();
  map.origin.translation() = mbm::Vec3(0.25, -1.5, 0.125);
  map.origin.linear() = Eigen::AngleAxisd(0.7, mbm::Vec3(0, 0, 1)).toRotationMatrix();
  map.map_frame_id = "head_camera_rgb_optical_frame";
  map.resolution = tree->getResolution();
  map.binary = binary;
  map.tree = std::move(tree);
  return map;
}

}  // namespace

// The bytes robowflex writes for a tree: boost::iostreams' zlib_compressor (default level) and
// boost::algorithm::hex (upper case) over the stream. These were made that way, with boost.
TEST(OctomapData, EncodesAsRobowflexDoes) {
  octomap::OcTree t(0.1);
  t.updateNode(octomap::point3d(0.05f, 0.05f, 0.05f), true);
  t.updateNode(octomap::point3d(0.25f, 0.05f, 0.05f), false);
  t.updateNode(octomap::point3d(-0.35f, 0.15f, 0.45f), true);
  EXPECT_EQ(mbm::encodeOctomapData(t, true),
            "789C63F8C0C3801D32F03033283030E384FC0C4C0C8C0C0061D801E9");
  EXPECT_EQ(mbm::encodeOctomapData(t, false),
            "789C6B7E11617FA019483051402880084610C1022218E05C4A0866388B417EE6F97D8C20820100046647"
            "DC");
}

TEST(OctomapData, BinaryRoundTripKeepsOccupancy) {
  const auto tree = randomTree(1);
  ASSERT_GT(count(*tree, true), 200u);
  ASSERT_GT(count(*tree, false), 100u);
  const std::string hex = mbm::encodeOctomapData(*tree, true);
  EXPECT_TRUE(std::regex_match(hex, std::regex("789C[0-9A-F]+")));
  const auto back = mbm::decodeOctomapData(yamlOf("data: " + hex), 0.05, true);
  // The binary stream keeps free / occupied per leaf: the tree read back is the original at
  // maximum likelihood (leaves at the clamping log-odds).
  octomap::OcTree ml(*tree);
  ml.toMaxLikelihood();
  EXPECT_EQ(nodes(*back, true), nodes(ml, true));
  EXPECT_EQ(count(*back, true), count(*tree, true));
  EXPECT_EQ(back->getResolution(), 0.05);
  // Written again: the same text.
  EXPECT_EQ(mbm::encodeOctomapData(*back, true), hex);
}

TEST(OctomapData, FullRoundTripKeepsLogOdds) {
  const auto tree = randomTree(2, 0.02);
  const std::string hex = mbm::encodeOctomapData(*tree, false);
  const auto back = mbm::decodeOctomapData(yamlOf("data: " + hex), 0.02, false);
  const auto want = nodes(*tree, false);
  EXPECT_EQ(nodes(*back, false), want);  // every node, inner ones too, log-odds bit for bit
  EXPECT_GT(want.size(), 500u);
  EXPECT_EQ(mbm::encodeOctomapData(*back, false), hex);
}

TEST(OctomapData, ReadsTheInt8ListForm) {
  const auto tree = randomTree(3);
  for (const bool binary : {true, false}) {
    SCOPED_TRACE(binary ? "binary" : "full");
    const std::string bytes = stream(*tree, binary);
    const std::string list = listOf(bytes);
    ASSERT_NE(list.find('-'), std::string::npos);  // signed numbers, as int8[] prints
    const auto back = mbm::decodeOctomapData(yamlOf("data: " + list), 0.05, binary);
    EXPECT_EQ(stream(*back, binary), bytes);
    EXPECT_EQ(nodes(*back, true).size(), nodes(*tree, true).size());
  }
  // Unsigned bytes are read too: 128 (int8 -128) makes child 7 of the root an occupied leaf.
  const auto two = mbm::decodeOctomapData(yamlOf("data: [0, 128]"), 0.1, true);
  ASSERT_EQ(two->size(), 2u);
  ASSERT_TRUE(two->nodeChildExists(two->getRoot(), 7));
  EXPECT_TRUE(two->isNodeOccupied(two->getNodeChild(two->getRoot(), 7)));
}

// The layout of robowflex's own sensed scene (robowflex_library/yaml/fetch_scenes/
// scene_vicon0006.yaml): binary false, the inner header with an empty frame_id, data as a list
// of int8 (each node's float log-odds, then its child flags). The same first bytes as there:
// 31, -103, -49, -66 is logodds(0.4), a miss.
TEST(OctomapData, ReadsRobowflexSensedSceneLayout) {
  const std::string text = R"(world:
  collision_objects:
    - id: box
      primitives:
        - type: box
          dimensions: [0.1, 0.1, 0.1]
      primitive_poses:
        - position: [1, 0, 0]
          orientation: [0, 0, 0, 1]
  octomap:
    header:
      frame_id: base_link
    origin:
      position: [0, 0, 0]
      orientation: [0, 0, 0, 1]
    octomap:
      header:
        frame_id: ""
      binary: false
      id: OcTree
      resolution: 0.05
      data: [31, -103, -49, -66, 17, 31, -103, -49, -66, 0, 0, 0, 0, 64, 0]
name: (noname)+
)";
  const auto scene = parse(text);
  ASSERT_TRUE(scene.octomap.has_value());
  const auto& map = *scene.octomap;
  EXPECT_EQ(map.frame_id, "base_link");
  EXPECT_EQ(map.map_frame_id, "");
  EXPECT_FALSE(map.binary);
  EXPECT_EQ(map.resolution, 0.05);
  ASSERT_NE(map.tree, nullptr);
  EXPECT_EQ(map.tree->size(), 3u);  // the root, children 0 and 4
  const octomap::OcTreeNode* root = map.tree->getRoot();
  ASSERT_NE(root, nullptr);
  EXPECT_NEAR(root->getLogOdds(), std::log(0.4 / 0.6), 1e-6);
  ASSERT_TRUE(map.tree->nodeChildExists(root, 4));
  EXPECT_EQ(map.tree->getNodeChild(root, 4)->getLogOdds(), 2.0f);  // 0x40000000
  EXPECT_EQ(scene.objects.size(), 1u);

  // Written back: robowflex's key order, the data as compressed hex, binary kept false.
  const std::string yaml = mbm::planningSceneToYaml(scene);
  const std::regex layout(
      "world:\n  collision_objects:\n[\\s\\S]*\n  octomap:\n    header:\n      frame_id: base_link\n"
      "    origin:\n      position: \\[0, 0, 0\\]\n      orientation: \\[0, 0, 0, 1\\]\n"
      "    octomap:\n      binary: false\n      id: OcTree\n      resolution: 0.05\n"
      "      data: 789C[0-9A-F]+\n");
  EXPECT_TRUE(std::regex_search(yaml, layout)) << yaml;
  const auto again = parse(yaml);
  ASSERT_TRUE(again.octomap.has_value());
  EXPECT_EQ(nodes(*again.octomap->tree, false), nodes(*map.tree, false));
}

TEST(OctomapScene, RoundTripsThroughYaml) {
  for (const bool binary : {true, false}) {
    SCOPED_TRACE(binary ? "binary" : "full");
    mbm::PlanningScene scene;
    scene.name = "sensed";
    scene.octomap = placed(randomTree(4), binary);
    const std::string text = mbm::planningSceneToYaml(scene);
    EXPECT_THAT(text, HasSubstr("world:\n  octomap:\n    header:\n      frame_id: base_link\n"
                                "    origin:\n"));
    EXPECT_THAT(text, HasSubstr("    octomap:\n      header:\n        frame_id: "
                                "head_camera_rgb_optical_frame\n      binary: " +
                                std::string(binary ? "true" : "false") +
                                "\n      id: OcTree\n      resolution: 0.05\n      data: 789C"));
    const int warnings = mbm::warningCount();
    const auto back = parse(text);
    EXPECT_EQ(mbm::warningCount(), warnings);
    ASSERT_TRUE(back.octomap.has_value());
    const auto& map = *back.octomap;
    EXPECT_EQ(map.frame_id, "base_link");
    EXPECT_EQ(map.map_frame_id, "head_camera_rgb_optical_frame");
    EXPECT_EQ(map.binary, binary);
    EXPECT_EQ(map.id, "OcTree");
    EXPECT_EQ(map.resolution, 0.05);
    EXPECT_TRUE(map.origin.matrix() == scene.octomap->origin.matrix());
    octomap::OcTree want(*scene.octomap->tree);
    if (binary) want.toMaxLikelihood();
    EXPECT_EQ(nodes(*map.tree, true), nodes(want, true));
    EXPECT_EQ(mbm::planningSceneToYaml(back), text);  // the same bytes
  }
}

TEST(OctomapScene, SavesAndLoads) {
  const fs::path dir = tempDir("save");
  mbm::PlanningScene scene;
  scene.octomap = placed(randomTree(5), true);
  mbm::savePlanningScene(scene, dir / "scene0001.yaml");
  const mbm::ResourceResolver resolver;
  const auto back = mbm::loadPlanningScene(dir / "scene0001.yaml", resolver);
  ASSERT_TRUE(back.octomap.has_value());
  EXPECT_EQ(mbm::planningSceneToYaml(back), mbm::planningSceneToYaml(scene));
  fs::remove_all(dir);
}

// A message dump of a scene without a map still has world.octomap, with no data: no map.
TEST(OctomapScene, EmptyMessageIsNoMap) {
  const int warnings = mbm::warningCount();
  const auto scene = parse(R"(world:
  collision_objects: []
  octomap:
    header: {seq: 0, stamp: {secs: 0, nsecs: 0}, frame_id: world}
    origin: {position: {x: 0, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}
    octomap:
      header: {seq: 0, stamp: {secs: 0, nsecs: 0}, frame_id: ''}
      binary: False
      id: ''
      resolution: 0.0
      data: []
)");
  EXPECT_EQ(mbm::warningCount(), warnings);
  EXPECT_FALSE(scene.octomap.has_value());
  EXPECT_THAT(mbm::planningSceneToYaml(scene), ::testing::Not(HasSubstr("world")));

  // A map with an empty tree is written as none, as robowflex does.
  mbm::PlanningScene empty;
  empty.octomap = placed(std::make_shared<octomap::OcTree>(0.1), true);
  EXPECT_THAT(mbm::planningSceneToYaml(empty), ::testing::Not(HasSubstr("octomap")));
  EXPECT_EQ(mbm::decodeOctomapData(yamlOf("data: ''"), 0.1, true)->size(), 0u);
}

TEST(OctomapScene, RejectsBadData) {
  const char* field = "octo.yaml: world.octomap.octomap.data: ";
  const std::string good = mbm::encodeOctomapData(*randomTree(6), true);
  auto with = [](const std::string& data, const std::string& binary = "true") {
    return sceneWithOctomap("binary: " + binary + ", id: OcTree, resolution: 0.05, data: " + data);
  };
  EXPECT_INPUT_ERROR(parse(with("789CZZ00")), field, "expected hex digits", "'Z' at character 5");
  EXPECT_INPUT_ERROR(parse(with("789C0")), field, "expected hex digits in pairs");
  EXPECT_INPUT_ERROR(parse(with("00FF")), field, "it has no zlib header");
  EXPECT_INPUT_ERROR(parse(with("789CFFFF")), field, "does not decompress (zlib: ");
  EXPECT_INPUT_ERROR(parse(with(good.substr(0, good.size() / 4 * 2))), field, "cut short");
  std::string flipped = good;
  flipped[good.size() / 2] = flipped[good.size() / 2] == '0' ? '1' : '0';
  EXPECT_INPUT_ERROR(parse(with(flipped)), field);
  EXPECT_INPUT_ERROR(parse(with(good + "00")), field, "1 bytes after the end of the zlib");
  EXPECT_INPUT_ERROR(parse(with("{a: 1}")), field, "got a map");

  // Streams octomap would read past their end or too deep.
  EXPECT_INPUT_ERROR(parse(with("[-1, -1]")), field, "not an OcTree stream",
                     "ends inside a node at depth 1");
  EXPECT_INPUT_ERROR(parse(with("[3, 0, 0, 0]")), "has no children");
  EXPECT_INPUT_ERROR(parse(with("[0, 64, 0]")), "1 bytes after the end of the tree");
  std::string deep = "[";
  for (int d = 0; d < 16; ++d) deep += "3, 0, ";
  deep += "1, 0]";
  EXPECT_INPUT_ERROR(parse(with(deep)), "a node at depth 16 has children");
  EXPECT_INPUT_ERROR(parse(with("[0, 0, 192, 127, 0]", "false")), "not a number");
  EXPECT_INPUT_ERROR(parse(with("[0, 0, 0, 0, 1]", "false")), "ends inside a node at depth 1");
  EXPECT_INPUT_ERROR(parse(with("[0, 64, 300]")),
                     "octo.yaml: world.octomap.octomap.data[2]: expected a byte", "300");
  EXPECT_INPUT_ERROR(parse(with("[0, x]")), "world.octomap.octomap.data[1]: expected a byte");

  // The other fields.
  EXPECT_INPUT_ERROR(parse(sceneWithOctomap("binary: true, id: ColorOcTree, resolution: 0.05, "
                                            "data: " + good)),
                     "octo.yaml: world.octomap.octomap.id: expected OcTree", "ColorOcTree");
  EXPECT_INPUT_ERROR(parse(sceneWithOctomap("binary: true, id: OcTree, resolution: 0, data: " + good)),
                     "octo.yaml: world.octomap.octomap.resolution: expected a positive number");
  EXPECT_INPUT_ERROR(parse(sceneWithOctomap("binary: maybe, id: OcTree, resolution: 0.1, data: " + good)),
                     "octo.yaml: world.octomap.octomap.binary: expected true or false");
  EXPECT_INPUT_ERROR(parse("world:\n  octomap: [1, 2]\n"),
                     "octo.yaml: world.octomap: expected an octomap");
  EXPECT_INPUT_ERROR(parse("world:\n  octomap: {origin: {position: [0, 0, 0]}}\n"),
                     "octo.yaml: world.octomap.octomap: missing");
}

// Mutated streams (a byte changed, cut short, extended): each is either rejected or read by
// octomap into a tree that writes exactly those bytes again, so the check before octomap reads
// a stream accepts only what octomap reads completely and correctly.
TEST(OctomapData, MutatedStreamsAreRejectedOrReadExactly) {
  std::mt19937 rng(10);
  int rejected = 0, accepted = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const bool binary = trial % 2 == 0;
    octomap::OcTree small(0.1);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (int i = 0; i < 1 + trial % 7; ++i)
      small.updateNode(octomap::point3d(static_cast<float>(u(rng)), static_cast<float>(u(rng)),
                                        static_cast<float>(u(rng))),
                       rng() % 2 == 0);
    std::string bytes = stream(small, binary);
    switch (rng() % 4) {
      case 0: bytes[rng() % bytes.size()] = static_cast<char>(rng()); break;
      case 1: bytes.resize(rng() % bytes.size()); break;
      case 2: bytes += static_cast<char>(rng()); break;
      default: break;  // unchanged
    }
    if (bytes.empty()) continue;
    try {
      const auto tree = mbm::decodeOctomapData(yamlOf("data: " + listOf(bytes)), 0.1, binary);
      EXPECT_EQ(stream(*tree, binary), bytes) << "trial " << trial;
      ++accepted;
    } catch (const mbm::InputError& e) {
      EXPECT_THAT(std::string(e.what()), HasSubstr("test.yaml: data: "));
      ++rejected;
    }
  }
  EXPECT_GT(accepted, 150);
  EXPECT_GT(rejected, 150);
}

TEST(OctomapScene, WarnsAboutUnknownKeys) {
  ::testing::internal::CaptureStderr();
  const auto good = mbm::encodeOctomapData(*randomTree(7), true);
  const auto scene = parse(sceneWithOctomap("binary: true, id: OcTree, resolution: 0.05, colour: red, "
                                            "data: " + good), "keys.yaml");
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_THAT(err, HasSubstr("keys.yaml: world.octomap.octomap.colour: unknown key"));
  EXPECT_TRUE(scene.octomap.has_value());
}

TEST(Pcd, WritesAndReadsBinary) {
  const fs::path dir = tempDir("pcd");
  std::vector<Eigen::Vector3f> points;
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-3, 3);
  for (int i = 0; i < 1000; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  points.emplace_back(0.0f, -0.0f, 1e-30f);
  const fs::path file = dir / "cloud.pcd";
  mbm::writePcd(points, file);
  const std::string text = mbm::readTextFile(file);
  const std::string header =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
      "TYPE F F F\nCOUNT 1 1 1\nWIDTH 1001\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1001\n"
      "DATA binary\n";
  EXPECT_EQ(text.substr(0, header.size()), header);
  EXPECT_EQ(text.size(), header.size() + 12 * points.size());
  float first = 0;
  std::memcpy(&first, text.data() + header.size(), 4);  // little-endian, as PCL writes on x86
  EXPECT_EQ(first, points[0].x());
  const auto back = mbm::readPcd(file);
  ASSERT_EQ(back.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_TRUE(back[i] == points[i]) << i;

  mbm::writePcd({}, dir / "empty.pcd");
  EXPECT_TRUE(mbm::readPcd(dir / "empty.pcd").empty());
  fs::remove_all(dir);
}

TEST(Pcd, ReadsAsciiWithOtherFields) {
  const fs::path dir = tempDir("pcd_ascii");
  mbm::writeFileAtomic(dir / "a.pcd",
                       "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
                       "FIELDS rgb x y z\nSIZE 4 4 4 4\nTYPE U F F F\nCOUNT 1 1 1 1\nWIDTH 2\n"
                       "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                       "4278190080 1 2 3\n0 -0.5 0.25 1e-3\n");
  const auto points = mbm::readPcd(dir / "a.pcd");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0] == Eigen::Vector3f(1, 2, 3));
  EXPECT_TRUE(points[1] == Eigen::Vector3f(-0.5f, 0.25f, 1e-3f));

  mbm::writeFileAtomic(dir / "c.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                      "WIDTH 1\nPOINTS 1\nDATA binary_compressed\n");
  EXPECT_INPUT_ERROR(mbm::readPcd(dir / "c.pcd"), "c.pcd", "DATA binary_compressed: only ascii and binary");
  mbm::writeFileAtomic(dir / "s.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                                      "WIDTH 3\nPOINTS 3\nDATA binary\n0123456789ab");
  EXPECT_INPUT_ERROR(mbm::readPcd(dir / "s.pcd"), "s.pcd", "expected 36 bytes of points, got 12");
  mbm::writeFileAtomic(dir / "d.pcd", "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\n"
                                      "WIDTH 0\nDATA ascii\n");
  EXPECT_INPUT_ERROR(mbm::readPcd(dir / "d.pcd"), "d.pcd", "no field z");
  fs::remove_all(dir);
}

// Counts in the header are bounded by the data that follows it (a fuzzed WIDTH of 10^15 made
// the reader reserve petabytes; WIDTH x HEIGHT could overflow), and sizes are PCD's.
TEST(Pcd, HeaderCountsMustFitTheData) {
  const fs::path dir = tempDir("pcd_counts");
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  auto refused = [&](const std::string& name, const std::string& text, const std::string& what) {
    mbm::writeFileAtomic(dir / name, text);
    EXPECT_INPUT_ERROR(mbm::readPcd(dir / name), name.c_str(), what.c_str());
  };
  refused("wide.pcd", head + "WIDTH 999999999999999\nHEIGHT 1\nDATA ascii\n0 0 0\n",
          "WIDTH 999999999999999: more points than the file's 6 bytes of data can hold");
  refused("overflow.pcd", head + "WIDTH 4294967296\nHEIGHT 4294967296\nDATA binary\n",
          "WIDTH 4294967296: more points");
  refused("many.pcd", head + "WIDTH 7\nHEIGHT 1\nDATA ascii\n0 0 0\n",
          "WIDTH x HEIGHT 7: more points than the file's 6 bytes");
  refused("size3.pcd", "FIELDS x y z\nSIZE 3 4 4\nTYPE F F F\nWIDTH 0\nDATA ascii\n",
          "field x: SIZE: expected 1, 2, 4 or 8 bytes, got '3'");
  refused("count.pcd", "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 2000000000\nWIDTH 1\nDATA ascii\n0 0 0 0\n",
          "field rgb: COUNT: expected a count of values the file can hold, got '2000000000'");
  refused("countword.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1x\nWIDTH 0\nDATA ascii\n",
          "field z: COUNT: expected a count");
  fs::remove_all(dir);
}

TEST(OctomapBt, OctomapReadsIt) {
  const fs::path dir = tempDir("bt");
  const auto tree = randomTree(9);
  const auto before = nodes(*tree, false);
  ::testing::internal::CaptureStderr();
  mbm::writeOctomapBt(*tree, dir / "map.bt");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");  // octomap's own writer talks
  EXPECT_EQ(nodes(*tree, false), before);  // not changed by writing
  // The same file as octomap's own writer.
  std::ostringstream own;
  ::testing::internal::CaptureStderr();
  tree->writeBinaryConst(own);
  ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(mbm::readTextFile(dir / "map.bt"), own.str());
  octomap::OcTree read(0.1);
  ::testing::internal::CaptureStdout();  // octomap tells what it reads
  ::testing::internal::CaptureStderr();
  const bool ok = read.readBinary((dir / "map.bt").string());
  ::testing::internal::GetCapturedStderr();
  ::testing::internal::GetCapturedStdout();
  ASSERT_TRUE(ok);
  EXPECT_EQ(read.getResolution(), 0.05);
  octomap::OcTree ml(*tree);
  ml.toMaxLikelihood();
  EXPECT_EQ(nodes(read, true), nodes(ml, true));
  fs::remove_all(dir);
}
