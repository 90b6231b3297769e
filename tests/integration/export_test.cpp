// mbm export (issue 20): a dataset as NPZ and HDF5, read back with numpy and h5py, equals mbm's
// own reading of the dataset.
#include "cli_runner.h"

#include <mbm/octomap_msg.h>
#include <mbm/planning.h>
#include <mbm/problem_check.h>
#include <mbm/request.h>
#include <mbm/scene.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

namespace mbm {
namespace {

namespace fs = std::filesystem;

// Debian's python3 (numpy, h5py: scripts/install-deps.sh), not whatever python3 is first on PATH.
const char* kPython = "/usr/bin/python3";

const char* kReader = R"(
import json, sys
import numpy as np, h5py
a = np.load(sys.argv[1])
h = h5py.File(sys.argv[2], 'r')
def same(k):
    x, y = a[k], h[k][()]
    if x.dtype.kind == 'U':
        return x.tolist() == np.char.decode(y, 'ascii').tolist()
    if x.dtype.kind == 'b':
        return x.tolist() == y.astype(bool).tolist()
    return bool(np.array_equal(x, y, equal_nan=True))
out = {k: {'dtype': a[k].dtype.str, 'shape': list(a[k].shape)} for k in a.files}
out['same_in_hdf5'] = all(same(k) for k in a.files) and sorted(a.files) == sorted(h.keys())
out['joint_names'] = a['joint_names'].tolist()
out['start'] = a['start'].tolist()
out['goal'] = a['goal'].tolist()
out['path_first'] = a['path'][:, 0].tolist()
out['path_last'] = a['path'][:, -1].tolist()
out['has_path'] = a['has_path'].tolist()
out['obstacle_count'] = a['obstacle_count'].tolist()
out['obstacle_object'] = a['obstacle_object'][0].tolist()
out['split'] = a['split'].tolist()
out['split_names'] = a['split_names'].tolist()
out['cloud_count'] = a['cloud_count'].tolist()
out['cloud_first'] = a['cloud'][0, 0].tolist()
out['occupied_count'] = a['occupied_count'].tolist()
print(json.dumps(out))
)";

TEST(Export, NpzAndHdf5ReadBackAsMbmReadsTheDataset) {
  if (!test::haveCommand(kPython) ||
      std::system((std::string(kPython) + " -c 'import numpy, h5py' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "python3-numpy and python3-h5py are not installed (scripts/install-deps.sh installs them)";
  const fs::path tmp = fs::temp_directory_path() / ("mbm_export_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const std::string config = (test::sourceDir() / "configs/problems/box_panda.yaml").string();
  test::CliRun r = test::mbmRun("generate " + test::quote(config) + " --samples 4 --split train=50,test=50 --out " +
                                test::quote(tmp / "d"));
  ASSERT_EQ(r.status, 0) << r.err;
  r = test::mbmRun("sense " + test::quote(tmp / "d") + " --pointcloud");
  ASSERT_EQ(r.status, 0) << r.err;
  r = test::mbmRun("export " + test::quote(tmp / "d") + " --out " + test::quote(tmp / "d.npz") + " --waypoints 16");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("4 problems"));
  r = test::mbmRun("export " + test::quote(tmp / "d") + " --out " + test::quote(tmp / "d.h5") + " --waypoints 16");
  ASSERT_EQ(r.status, 0) << r.err;
  {
    std::ofstream(tmp / "read.py") << kReader;
  }
  r = test::shellRun(std::string(kPython) + " " + test::quote(tmp / "read.py") + " " + test::quote(tmp / "d.npz") + " " +
                     test::quote(tmp / "d.h5"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["same_in_hdf5"].get<bool>()) << "the HDF5 file holds the NPZ's arrays";
  EXPECT_EQ(j["path"]["shape"], nlohmann::json({4, 16, 7}));
  EXPECT_EQ(j["path"]["dtype"], "<f8");
  EXPECT_EQ(j["split"], nlohmann::json({0, 0, 1, 1}));
  EXPECT_EQ(j["split_names"], nlohmann::json({"train", "test"}));

  // mbm's own reading of the same files.
  const ResourceResolver resolver;
  const RobotModelPtr model = loadRobot("panda", resolver, false);
  const std::vector<ProblemFiles> files = listProblems(tmp / "d");
  ASSERT_EQ(files.size(), 4u);
  for (std::size_t i = 0; i < files.size(); ++i) {
    SCOPED_TRACE(files[i].name);
    const PlanningScene scene = loadPlanningScene(files[i].scene, resolver);
    const auto problem =
        PlanningProblem::create(model, scene, loadMotionPlanRequest(files[i].request, resolver), {}, files[i].request.string());
    const auto [names, path] = loadTrajectory(tmp / "d" / ("path" + files[i].name + ".yaml"));
    EXPECT_EQ(j["joint_names"].get<std::vector<std::string>>(), names);
    for (int k = 0; k < 7; ++k) {
      EXPECT_EQ(j["start"][i][k].get<double>(), problem->start()[k]);
      EXPECT_EQ(j["goal"][i][k].get<double>(), problem->goal()[k]);
      EXPECT_EQ(j["path_first"][i][k].get<double>(), path.front()[k]);
      EXPECT_EQ(j["path_last"][i][k].get<double>(), path.back()[k]);
    }
    EXPECT_TRUE(j["has_path"][i].get<bool>());
    std::size_t shapes = 0;
    for (const CollisionObject& o : scene.objects) shapes += o.shapes.size();
    EXPECT_EQ(j["obstacle_count"][i].get<std::size_t>(), shapes);
    const auto cloud = readPcd(tmp / "d" / ("scene_pcd" + files[i].name + ".pcd"));
    EXPECT_EQ(j["cloud_count"][i].get<std::size_t>(), cloud.size());
    if (i == 0) {
      EXPECT_EQ(j["cloud_first"][0].get<float>(), cloud[0].x());
      EXPECT_EQ(j["obstacle_object"][0].get<std::string>(), scene.objects[0].id);
    }
    EXPECT_GT(j["occupied_count"][i].get<int>(), 0);
  }

  // Bad input: one line, exit 2.
  test::expectCliError(test::mbmRun("export " + test::quote(tmp / "d") + " --out " + test::quote(tmp / "d.csv")),
                       {"--format", "neither .npz nor .h5"});
  test::expectCliError(test::mbmRun("export " + test::quote(tmp / "d") + " --out " + test::quote(tmp / "x") + " --format mat"),
                       {"--format", "'mat'", "npz or hdf5"});
  test::expectCliError(test::mbmRun("export " + test::quote(tmp / "nothing") + " --out " + test::quote(tmp / "x.npz")),
                       {"nothing", "no such folder"});
  test::expectCliError(test::mbmRun("export " + test::quote(tmp / "d") + " --out " + test::quote(tmp / "x.npz") + " --waypoints 1"),
                       {"--waypoints", "2 to 100000"});
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace mbm
