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

// --compat original: the cameras see the can as the original's did (MoveIt's hexagonal prism),
// so the OctoMap differs from mbm's; without --compat, the dataset's config.yaml decides.
TEST(CliSense, CompatOriginalSeesPrimitivesAsTheOriginalsCamerasDid) {
  const fs::path dir = copyDataset("box_panda");
  auto sensed = [&](const std::string& args) {
    const auto r = test::mbmRun("sense " + test::quote(dir) + " --all" + args);
    EXPECT_EQ(r.status, 0) << r.err;
    return slurp(dir / "scene_sensed0001.yaml");
  };
  const std::string mbm = sensed(""), original = sensed(" --compat original");
  EXPECT_NE(mbm, original) << "the box scene's can, a prism of six sides for the original's cameras";
  EXPECT_EQ(sensed(" --compat mbm"), mbm);
  std::ofstream(dir / "config.yaml", std::ios::app) << "compat: original\n";
  EXPECT_EQ(sensed(""), original) << "the compat its config.yaml records";
  test::expectCliError(test::mbmRun("sense " + test::quote(dir) + " --compat orignal"), {"--compat", "orignal"});
  fs::remove_all(dir);
}

TEST(CliSense, GenerateSensedMakesProblemsValidInBothVersions) {
  // As the original's generate with `sensed`: the queries and the verification see the
  // scene's objects and its OctoMap, so the sensed problems start and end in free space and
  // are solvable; the same bytes at any -j; benchmarks record the representation.
  const fs::path base = fs::temp_directory_path() / ("mbm_gen_sensed_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const std::string config = test::quote(test::sourceDir() / "configs/problems/box_panda.yaml");
  const fs::path out = base / "j2", one = base / "j1";
  auto r = test::mbmRun("generate " + config + " --samples 3 --seed 3 -j 2 --sensed --pointcloud --render --out " +
                        test::quote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"scene0003.yaml", "scene_sensed0001.yaml", "scene_sensed0003.yaml", "scene_pcd0003.pcd",
                        "scene0001.png", "scene_sensed0001.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(slurp(out / "scene0001.png"), slurp(out / "scene_sensed0001.png")) << "the sensed picture shows the OctoMap";
  EXPECT_THAT(slurp(out / "config.yaml"), ::testing::HasSubstr("sensed: true"));
  r = test::mbmRun("generate " + config + " --samples 3 --seed 3 -j 1 --sensed --out " + test::quote(one));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"scene_sensed0001.yaml", "scene_sensed0002.yaml", "scene_sensed0003.yaml", "request0003.yaml",
                        "scene0002.yaml"})
    EXPECT_EQ(slurp(out / f), slurp(one / f)) << f << " differs between -j 1 and -j 2";

  r = test::mbmRun("check --robot panda --dataset " + test::quote(out) + " --sensed");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("3 of 3 goal states valid"));

  r = test::mbmRun("benchmark " + test::quote(out) + " --sensed --planners RRTConnect,BiEST --runs 2 --timeout 5 --out " +
                   test::quote(out / "bench"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("3 sensed problems"));
  const std::string csv = slurp(out / "bench/summary.csv");
  EXPECT_THAT(csv, ::testing::HasSubstr("/0001 sensed,"));
  // Solved runs: the CSV's "solved" column.
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  std::size_t column = 0, runs = 0, solved = 0;
  {
    std::istringstream h(header);
    std::string name;
    for (std::size_t k = 0; std::getline(h, name, ','); ++k)
      if (name == "solved" || name == "solved\r") column = k;
  }
  ASSERT_GT(column, 0u) << header;
  while (std::getline(lines, line)) {
    std::istringstream l(line);
    std::string v;
    for (std::size_t k = 0; k <= column && std::getline(l, v, ','); ++k) {
    }
    ++runs;
    solved += (v == "1" || v == "true") ? 1 : 0;
  }
  EXPECT_EQ(runs, 12u);
  EXPECT_GE(solved * 10, runs * 9) << "sensed problems solvable in at least 90% of runs";
  if (std::system("command -v sqlite3 >/dev/null 2>&1") == 0) {
    const auto q = test::shellRun("sqlite3 -batch -noheader " + test::quote(out / "bench/results.db") +
                                  " \"SELECT DISTINCT representation FROM experiments\"");
    EXPECT_EQ(q.out, "sensed\n") << q.err;
  }

  // A dataset without sensed scenes: one line naming the file and saying how to make it.
  fs::remove(one / "scene_sensed0002.yaml");
  test::expectCliError(test::mbmRun("benchmark " + test::quote(one) + " --sensed --runs 1"),
                       {"scene_sensed0002.yaml", "mbm sense"});
  fs::remove_all(base);
}

}  // namespace
}  // namespace mbm
