// mbm render, mbm generate --render: pictures from the command line, headless, and the one-line
// errors for bad input.
#include "cli_runner.h"

#include <mbm/image.h>

#include <unistd.h>

#include <fstream>
#include <set>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using test::expectCliError;
using test::mbmRun;
using test::quote;

class CliRender : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mbm_render_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dataset(const std::string& name) const { return test::sourceDir() / "datasets" / name; }
  fs::path dir_;
};

std::string readBytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST_F(CliRender, OneProblemIsAPictureAndTheSameBytesTwice) {
  const fs::path a = dir_ / "a.png", b = dir_ / "b.png";
  const auto r = mbmRun("render " + quote(dataset("box_panda")) + " --problem 1 --out " + quote(a));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("1280 x 720"));
  const Image img = loadPng(a);
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 720);
  ASSERT_EQ(mbmRun("render " + quote(dataset("box_panda")) + " --problem 1 --out " + quote(b)).status, 0);
  EXPECT_EQ(readBytes(a), readBytes(b));
}

TEST_F(CliRender, ViewsCamerasAndOptions) {
  const std::string base = "render " + quote(dataset("table_pick_fetch")) + " --width 320 --height 200 ";
  const char* variants[] = {"--view top", "--view front --ortho", "--view side --background dark --collision",
                            "--camera 2,-2,1.5,0.5,0,0.7,50 --state goal", "--no-robot --no-legend", "--state start"};
  std::set<std::string> seen;
  int k = 0;
  for (const char* v : variants) {
    const fs::path out = dir_ / ("v" + std::to_string(k++) + ".png");
    const auto r = mbmRun(base + v + " --out " + quote(out));
    ASSERT_EQ(r.status, 0) << v << ": " << r.err;
    const Image img = loadPng(out);
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 200);
    seen.insert(readBytes(out));
  }
  EXPECT_EQ(seen.size(), std::size(variants)) << "every option changes the picture";
}

TEST_F(CliRender, SheetAndPathFrames) {
  const fs::path sheet = dir_ / "sheet.png";
  auto r = mbmRun("render " + quote(dataset("kitchen_fetch")) + " --sheet --width 640 --height 360 --out " + quote(sheet));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(loadPng(sheet).width, 640);  // two tiles of 314 and three 4 px gaps
  const fs::path frames = dir_ / "frames";
  r = mbmRun("render " + quote(dataset("box_panda")) + " --problem 2 --state path --frames 3 --width 320 --height 180 --out " +
             quote(frames));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"frame0001.png", "frame0002.png", "frame0003.png", "filmstrip.png", "path.gif"})
    EXPECT_TRUE(fs::exists(frames / f)) << f;
  EXPECT_EQ(readBytes(frames / "path.gif").substr(0, 6), "GIF89a");
  // A folder of datasets: one tile per dataset.
  const fs::path suite = dir_ / "suite";
  for (const char* d : {"box_panda", "cage_ur5", "table_bars_baxter"}) {
    fs::create_directories(suite / d);
    fs::copy(dataset(d), suite / d, fs::copy_options::recursive);
  }
  r = mbmRun("render " + quote(suite) + " --sheet --columns 3 --width 600 --height 300 --out " + quote(dir_ / "s.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("3 datasets"));
}

TEST_F(CliRender, LooseFilesOfTheOriginal) {
  const fs::path d = dataset("box_panda");
  const fs::path out = dir_ / "loose.png";
  auto r = mbmRun("render --robot panda --scene " + quote(d / "scene0002.yaml") + " --request " +
                  quote(d / "request0002.yaml") + " --path " + quote(d / "path0002.yaml") +
                  " --width 320 --height 180 --out " + quote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  if (!test::haveShared()) return;
  const fs::path s = test::sharedDir() / "problems/box_panda";
  r = mbmRun("render --robot " + quote(test::robotFor("box_panda")) + " --scene " + quote(s / "scene0001.yaml") +
             " --request " + quote(s / "request0001.yaml") + " --width 320 --height 180 --out " + quote(out));
  ASSERT_EQ(r.status, 0) << r.err;
}

TEST_F(CliRender, BadInputIsOneLineAndStatusTwo) {
  const std::string ds = quote(dataset("box_panda"));
  const std::string out = " --out " + quote(dir_ / "x.png");
  expectCliError(mbmRun("render " + ds + " --problem 99" + out), {"box_panda", "--problem", "no problem 99"});
  expectCliError(mbmRun("render " + ds + " --camera 1,2,3" + out), {"--camera", "eye_x"});
  expectCliError(mbmRun("render " + ds + " --view diagonal" + out), {"--view", "front, side, top or iso"});
  expectCliError(mbmRun("render " + ds + " --width 0" + out), {"--width", "1 to 16384"});
  expectCliError(mbmRun("render " + ds + " --height 20000" + out), {"--height", "1 to 16384"});
  expectCliError(mbmRun("render " + ds + " --state sideways" + out), {"--state", "start, goal, both or path"});
  expectCliError(mbmRun("render " + ds + " --background grey" + out), {"--background", "light or dark"});
  expectCliError(mbmRun("render " + ds), {"--out"});
  expectCliError(mbmRun("render " + quote(dir_ / "absent") + out), {"absent", "not a folder"});
  const fs::path d = dataset("box_panda");
  expectCliError(mbmRun("render --robot panda --scene " + quote(d / "scene0001.yaml") + " --request " +
                        quote(d / "request0001.yaml") + " --state path" + out),
                 {"--state path", "no stored path"});
  // An output path under a regular file cannot be written.
  { std::ofstream(dir_ / "file") << "x"; }
  expectCliError(mbmRun("render " + ds + " --width 64 --height 48 --out " + quote(dir_ / "file" / "x.png")), {"x.png"});
  // No OSMesa: a clear error, not a crash.
  expectCliError(test::shellRun("MBM_OSMESA_LIBRARY=/nonexistent/libOSMesa.so " + quote(test::cliPath()) + " render " + ds +
                                out),
                 {"cannot draw", "OSMesa", "libosmesa6"});
}

// Pixels in the violet-to-magenta part of the OctoMap's height colours (red and blue both well
// above green): none of the geometric picture's colours (the robot's greys, wood, the goal's
// teal, the collisions' red, the frames' blue) are there.
std::size_t heightColouredPixels(const Image& img) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      n += p[0] >= p[1] + 40 && p[2] >= p[1] + 40 ? 1 : 0;
    }
  return n;
}

TEST_F(CliRender, SensedSceneIsVoxelsByHeightAndPoints) {
  const fs::path ds = dir_ / "box_panda";
  fs::copy(dataset("box_panda"), ds, fs::copy_options::recursive);
  // Not sensed yet: one line naming the missing file and how to make it.
  expectCliError(mbmRun("render " + quote(ds) + " --problem 2 --sensed --out " + quote(dir_ / "x.png")),
                 {"scene_sensed0002.yaml", "--sensed", "mbm sense"});
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  auto r = mbmRun("sense " + quote(ds) + " --pointcloud");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string size = " --width 640 --height 360 --no-legend --out ";
  const fs::path geometric = dir_ / "geometric.png", sensed = dir_ / "sensed.png", cells = dir_ / "cells.png";
  r = mbmRun("render " + quote(ds) + " --problem 1" + size + quote(geometric));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::Not(::testing::HasSubstr("sensed")));
  r = mbmRun("render " + quote(ds) + " --problem 1 --sensed" + size + quote(sensed));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::ContainsRegex("sensed scene: [0-9]{3,} cells, [0-9]{4,} points"));
  const Image g = loadPng(geometric), s = loadPng(sensed);
  ASSERT_EQ(s.width, 640);
  ASSERT_EQ(s.height, 360);
  EXPECT_TRUE(readBytes(geometric) != readBytes(sensed)) << "the sensed picture is another picture";
  const std::size_t pixels = static_cast<std::size_t>(s.width) * s.height;
  EXPECT_LT(heightColouredPixels(g), pixels / 1000) << "the geometric box has no height colours";
  EXPECT_GT(heightColouredPixels(s), pixels / 50) << "the sensed box is drawn as voxels coloured by height";
  // Without the cloud: opaque cells, no points, another picture.
  fs::remove(ds / "scene_pcd0001.pcd");
  r = mbmRun("render " + quote(ds) + " --problem 1 --sensed" + size + quote(cells));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("cells, 0 points"));
  EXPECT_TRUE(readBytes(cells) != readBytes(sensed)) << "the points are drawn";
  EXPECT_GT(heightColouredPixels(loadPng(cells)), pixels / 50);
  // The same bytes twice; a sheet of sensed problems; --sensed is for datasets.
  r = mbmRun("render " + quote(ds) + " --problem 1 --sensed" + size + quote(dir_ / "again.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(readBytes(cells) == readBytes(dir_ / "again.png")) << "the same bytes twice";
  r = mbmRun("render " + quote(ds) + " --sheet --sensed --width 640 --height 360 --out " + quote(dir_ / "sheet.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("2 problems"));
  EXPECT_GT(heightColouredPixels(loadPng(dir_ / "sheet.png")), pixels / 200);
  expectCliError(mbmRun("render --robot panda --scene " + quote(ds / "scene_sensed0001.yaml") + " --sensed --out " +
                        quote(dir_ / "x.png")),
                 {"--sensed", "DATASET"});
}

TEST_F(CliRender, GenerateWritesAPictureBesideEachProblem) {
  const fs::path out = dir_ / "g";
  const auto r = mbmRun("generate " + quote(test::sourceDir() / "configs/problems/box_panda.yaml") + " --out " + quote(out) +
                        " --samples 2 --no-verify -j 1 --render");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("pictures: 2 written"));
  for (const char* f : {"scene0001.png", "scene0002.png"}) {
    ASSERT_TRUE(fs::exists(out / f)) << f;
    EXPECT_EQ(loadPng(out / f).width, 1280);
  }
}

}  // namespace
}  // namespace mbm
