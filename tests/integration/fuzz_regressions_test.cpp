// Every input a fuzz harness once broke mbm with (kept in tests/data/fuzz/HARNESS/) goes through
// the same parser again: it must end in success or InputError, never a crash or another
// exception. Runs in every build (the sanitizer build adds ASan and UBSan to it).
#include "../fuzz/fuzz_targets.h"
#include "fixture.h"

#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <fstream>
#include <iterator>
#include <sstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;

TEST(FuzzRegressions, EveryKeptFindingIsBadInputNow) {
  const fs::path root = test::dataDir() / "fuzz";
  ASSERT_TRUE(fs::is_directory(root)) << root;
  int replayed = 0;
  for (const auto& dir : fs::directory_iterator(root)) {
    if (!dir.is_directory()) continue;
    const std::string harness = dir.path().filename().string();
    ASSERT_TRUE(fuzz::targets().count(harness)) << "tests/data/fuzz/" << harness << " names no harness";
    for (const auto& f : fs::directory_iterator(dir.path())) {
      std::ifstream in(f.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), {});
      try {
        fuzz::targets().at(harness)(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      } catch (const InputError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << f.path() << ": " << e.what();
      }
      ++replayed;
    }
  }
  EXPECT_GE(replayed, 3);
}

TEST(FuzzRegressions, TheFindingsGiveClearErrors) {
  auto errorOf = [](const std::string& harness, const std::string& file) -> std::string {
    std::ifstream in(test::dataDir() / "fuzz" / harness / file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    try {
      fuzz::targets().at(harness)(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  // A planner_configs key that is empty (`: RRTConnectkConfigDefault:`): yaml-cpp's InvalidNode escaped.
  EXPECT_NE(errorOf("ompl_planning", "null_key.yaml").find("planner_configs: expected names as keys"), std::string::npos);
  // mbm.seed not a number: std::invalid_argument escaped from std::stoull.
  EXPECT_NE(errorOf("problem_config", "seed_not_a_number.yaml").find("mbm.seed: expected a whole number"), std::string::npos);
  // A mimic joint whose links the tree does not reach, because a joint made its link its own
  // parent: std::out_of_range escaped from a map lookup, and urdfdom's links, left in a cycle,
  // leaked. Joint loops are now refused before urdfdom sees them.
  EXPECT_NE(errorOf("urdf", "mimic_joint_outside_the_tree.bin").find("a joint whose parent and child are one link"),
            std::string::npos)
      << errorOf("urdf", "mimic_joint_outside_the_tree.bin");
  // The same loop with a second root: urdfdom gave up after linking, and leaked the cycle (CI).
  EXPECT_EQ(errorOf("urdf", "joint_whose_parent_is_its_child_leaks.bin"),
            "fuzz.urdf: joint 'kuka_arm_2_joint': a joint whose parent and child are one link ('kuka_arm_2_link')");
  // A PCD header's WIDTH of 10^15: the reader reserved that many points (ASan:
  // allocation-size-too-big). Counts are now bounded by the data after the header.
  EXPECT_NE(errorOf("pcd", "width_of_a_petabyte.pcd").find("WIDTH 999999999999999: more points than the file's"),
            std::string::npos)
      << errorOf("pcd", "width_of_a_petabyte.pcd");
}

// The octomap harness reaches octomap's readers: a real tree in each of its four forms decodes
// (so the fuzzer starts from inputs that pass mbm's stream check), and the same tree cut short
// is refused before octomap reads it.
TEST(FuzzRegressions, OctomapHarnessDecodesEveryFormOfARealTree) {
  octomap::OcTree tree(0.05);
  for (int i = 0; i < 50; ++i) tree.updateNode(octomap::point3d(0.02f * i, 0.3f, 0.01f * (i % 7)), i % 3 != 0);
  tree.toMaxLikelihood();
  tree.prune();
  auto run = [](std::uint8_t flags, const std::string& rest) {
    std::string in(1, static_cast<char>(flags));
    in += rest;
    fuzz::targets().at("octomap")(reinterpret_cast<const std::uint8_t*>(in.data()), in.size());
  };
  for (const bool binary : {true, false}) {
    std::ostringstream s(std::ios::binary);
    if (binary) tree.writeBinaryData(s);
    else tree.writeData(s);
    const std::string stream = s.str();
    ASSERT_GT(stream.size(), 10u);
    const std::string hex = encodeOctomapData(tree, binary);
    std::string compressed;
    for (std::size_t i = 0; i + 1 < hex.size(); i += 2) compressed += static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
    const std::uint8_t b = binary ? 1 : 0;
    EXPECT_NO_THROW(run(b, stream)) << "list form, binary " << binary;
    EXPECT_NO_THROW(run(b | 2, compressed)) << "hex form, binary " << binary;
    EXPECT_THROW(run(b, stream.substr(0, stream.size() - 1)), InputError);
    EXPECT_THROW(run(b | 2, compressed.substr(0, compressed.size() - 1)), InputError);
  }
}

}  // namespace
}  // namespace mbm
