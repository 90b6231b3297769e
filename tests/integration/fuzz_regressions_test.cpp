// Every input a fuzz harness once broke mbm with (kept in tests/data/fuzz/HARNESS/) goes through
// the same parser again: it must end in success or InputError, never a crash or another
// exception. Runs in every build (the sanitizer build adds ASan and UBSan to it).
#include "../fuzz/fuzz_targets.h"
#include "fixture.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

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
}

}  // namespace
}  // namespace mbm
