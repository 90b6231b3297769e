// mbm sense and mbm generate --sensed: sensed scenes beside a dataset's problems, resumable,
// the same bytes every time, bad sensors files refused.
#include "cli_runner.h"

#include <mbm/paths.h>
#include <mbm/scene.h>

#include <octomap/OcTree.h>

#include <fstream>
#include <sstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path copyDataset(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mbm_sense_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::copy(test::sourceDir() / "datasets" / name, dir, fs::copy_options::recursive);
  return dir;
}

TEST(CliSense, WritesSensedScenesResumablyAndDeterministically) {
  const fs::path dir = copyDataset("box_panda");
  auto r = test::mbmRun("sense " + test::quote(dir) + " --pointcloud --octree");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"scene_sensed0001.yaml", "scene_sensed0002.yaml", "scene_pcd0001.pcd", "scene_sensed0002.bt"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const ResourceResolver resolver = ResourceResolver::fromEnvironment();
  const PlanningScene sensed = loadPlanningScene(dir / "scene_sensed0001.yaml", resolver);
  EXPECT_TRUE(sensed.objects.empty()) << "the sensed world holds only the octomap";
  ASSERT_TRUE(sensed.octomap && sensed.octomap->tree);
  std::size_t occupied = 0;
  for (auto it = sensed.octomap->tree->begin_leafs(); it != sensed.octomap->tree->end_leafs(); ++it)
    occupied += sensed.octomap->tree->isNodeOccupied(*it) ? 1 : 0;
  EXPECT_GT(occupied, 500u);
  EXPECT_EQ(sensed.robot_state.joint_names, loadPlanningScene(dir / "scene0001.yaml", resolver).robot_state.joint_names);
  // Nothing left to do: resumes to no work; --all writes the same bytes again.
  const std::string before = slurp(dir / "scene_sensed0002.yaml");
  r = test::mbmRun("sense " + test::quote(dir));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("0 sensed scenes"));
  r = test::mbmRun("sense " + test::quote(dir) + " --all");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(dir / "scene_sensed0002.yaml"), before);
  fs::remove_all(dir);
}

TEST(CliSense, BadInputIsOneLine) {
  const fs::path dir = copyDataset("box_panda");
  std::ofstream(dir / "sensors.yaml") << "camera_config: " << (test::sourceDir() / "configs/sensors/camera.yaml").string()
                                      << "\nlook_objects: [{name: teapot}]\ncam_points: [[0, 0, 1]]\nresolution: 0.02\n";
  test::expectCliError(test::mbmRun("sense " + test::quote(dir) + " --sensors " + test::quote(dir / "sensors.yaml")),
                       {"sensors.yaml", "look_objects", "teapot"});
  test::expectCliError(test::mbmRun("sense /nonexistent/dataset"), {"/nonexistent/dataset"});
  fs::remove_all(dir);
}

TEST(CliSense, GenerateSensedWritesBothVersions) {
  const fs::path out = fs::temp_directory_path() / ("mbm_gen_sensed_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = test::mbmRun("generate " + test::quote(test::sourceDir() / "configs/problems/box_panda.yaml") +
                              " --samples 2 --seed 3 --sensed --pointcloud --out " + test::quote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"scene0002.yaml", "scene_sensed0001.yaml", "scene_sensed0002.yaml", "scene_pcd0002.pcd"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  fs::remove_all(out);
}

}  // namespace
}  // namespace mbm
