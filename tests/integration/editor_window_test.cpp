// The editor's real window under Xvfb (no display needed: xvfb-run starts one), driven by a
// script: select and move an object, move a grasp offset and undo it, click in the viewport,
// save as, capture the window. Checks the saved files and the captures' content; the captures
// are kept in build/test-pictures/editor/ (docs/EDITOR.md's screenshots come from there).
#include "cli_runner.h"

#include <mbm/generator.h>
#include <mbm/image.h>
#include <mbm/paths.h>
#include <mbm/problem_config.h>
#include <mbm/scene.h>
#include <mbm/scene_sampler.h>

#include <fstream>
#include <set>

namespace mbm {
namespace {

namespace fs = std::filesystem;

bool haveXvfb() { return test::shellRun("command -v xvfb-run >/dev/null").status == 0; }

fs::path outDir() {
  const fs::path d = fs::path(MBM_TEST_OUTPUT_DIR) / "editor";
  fs::create_directories(d);
  return d;
}

test::CliRun runEditor(const std::string& args, const fs::path& script) {
  return test::shellRun("cd '" + test::sourceDir().string() + "' && xvfb-run -a -s '-screen 0 1280x720x24' '" +
                        test::cliPath().string() + "' editor " + args + " --script " + test::quote(script) +
                        " --width 1280 --height 720");
}

// Distinct colours and the share of pixels that differ from the most common one.
void expectPictureWithContent(const fs::path& file, double min_share) {
  ASSERT_TRUE(fs::exists(file)) << file;
  const Image img = loadPng(file);
  std::map<std::uint32_t, int> counts;
  for (std::size_t i = 0; i < img.pixels.size(); i += 4)
    ++counts[img.pixels[i] | (img.pixels[i + 1] << 8) | (img.pixels[i + 2] << 16)];
  int most = 0;
  for (const auto& [c, n] : counts) most = std::max(most, n);
  const double other = 1.0 - static_cast<double>(most) / (img.width * img.height);
  EXPECT_GT(counts.size(), 200u) << file;
  EXPECT_GT(other, min_share) << file;
}

TEST(EditorWindow, ScriptedEditsSaveAndCapture) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
  const fs::path out = outDir();
  const fs::path work = fs::temp_directory_path() / ("mbm_editor_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path script = work / "flow.txt";
  std::ofstream(script) << "# the flow docs/EDITOR.md shows\n"
                           "wait 3\n"
                           "capture " << (out / "01_open.png").string() << "\n"
                           "click-object can\n"
                           "expect-selected can\n"
                           "move can 0.05 0 0\n"
                           "query-offset goal 0 -0.05 0 0.03\n"
                           "undo\n"
                           "capture " << (out / "02_moved.png").string() << "\n"
                           "joint panda_joint2 0.9\n"
                           "joint panda_joint4 -1.2\n"
                           "capture " << (out / "03_collision.png").string() << "\n"
                           "expect-contacts 3\n"
                           "undo\n"
                           "undo\n"
                           "expect-contacts 0\n"
                           "save-as " << (work / "edited.yaml").string() << "\n"
                           "expect-clean\n"
                           "screenshot " << (out / "viewport.png").string() << " 960 540\n"
                           "gizmo rotate\n"
                           "turn can z 30\n"
                           "sleep 0.4\n"
                           "capture " << (out / "04_rotate.png").string() << "\n"
                           "undo\n"
                           "select-all\n"
                           "select-also can\n"
                           "move-selection 0 0.1 0\n"
                           "sleep 0.4\n"
                           "capture " << (out / "09_box_moved.png").string() << "\n"
                           "undo\n"
                           "select can\n"
                           "gizmo move\n"
                           "select-query goal 1\n"
                           "wait-ik\n"
                           "expect-ik ok\n"
                           "sleep 0.4\n"
                           "capture " << (out / "06_query.png").string() << "\n"
                           "move-query 0 0 1.5\n"
                           "wait-ik\n"
                           "expect-ik fail no IK solution\n"
                           "undo\n"
                           "wait-ik\n"
                           "expect-ik ok\n"
                           "tab Variation\n"
                           "preview 10 1\n"
                           "wait-preview\n"
                           "sleep 0.4\n"
                           "capture " << (out / "07_variation.png").string() << "\n"
                           "tab Run\n"
                           "generate 3 " << (work / "data").string() << "\n"
                           "wait-jobs\n"
                           "benchmark RRTConnect,BiEST 2 5\n"
                           "wait-jobs\n"
                           "sleep 0.4\n"
                           "capture " << (out / "08_run.png").string() << "\n"
                           "open " << (work / "data").string() << "\n"
                           "problem 2\n"
                           "seek 0.5\n"
                           "sleep 0.4\n"
                           "capture " << (out / "05_dataset.png").string() << "\n"
                           "play\n"
                           "wait-played\n"
                           "quit\n";
  const auto r = runEditor("configs/problems/box_panda.yaml", script);
  ASSERT_EQ(r.status, 0) << r.err;

  // The saved config generates-ready: its scene has the can 5 cm further along x; its queries
  // are the original's (the offset edit was undone).
  const ResourceResolver resolver = ResourceResolver::fromEnvironment();
  const ProblemConfig saved = loadProblemConfig(work / "edited.yaml", resolver);
  const ProblemConfig original = loadProblemConfig(test::sourceDir() / "configs/problems/box_panda.yaml", resolver);
  const PlanningScene a = loadPlanningScene(original.scene_file, resolver);
  const PlanningScene b = loadPlanningScene(saved.scene_file, resolver);
  ASSERT_TRUE(a.findObject("can") && b.findObject("can"));
  const Vec3 moved = objectPose(*b.findObject("can")).translation() - objectPose(*a.findObject("can")).translation();
  EXPECT_NEAR(moved.x(), 0.05, 1e-9);
  EXPECT_NEAR(moved.y(), 0.0, 1e-9);
  const QuerySet qa = loadQueries(original.queries_file), qb = loadQueries(saved.queries_file);
  ASSERT_EQ(qa.goal.size(), qb.goal.size());
  EXPECT_TRUE(qa.goal[0].offset.isApprox(qb.goal[0].offset));

  for (const char* name : {"01_open.png", "02_moved.png", "03_collision.png", "04_rotate.png", "05_dataset.png",
                           "06_query.png", "07_variation.png", "08_run.png"})
    expectPictureWithContent(out / name, 0.3);
  // The grasp frame reached: a green ghost of the robot.
  const Image query = loadPng(out / "06_query.png");
  int green = 0;
  for (std::size_t i = 0; i < query.pixels.size(); i += 4)
    if (query.pixels[i + 1] > 150 && query.pixels[i] < 170 && query.pixels[i + 2] < 170 &&
        query.pixels[i + 1] > query.pixels[i] + 40)
      ++green;
  EXPECT_GT(green, 2000) << "the IK ghost is green when the query is reached";
  // Generation made 3 problems from the saved config (the can moved 5 cm), with a manifest;
  // the benchmark wrote its database.
  for (const char* f : {"config.yaml", "scene0001.yaml", "request0003.yaml", "benchmark-1/results.db",
                        "benchmark-1/report/index.html", "benchmark-1/report/plots/1-data-time.png"})
    EXPECT_TRUE(fs::exists(work / "data" / f)) << f;
  const PlanningScene generated = loadPlanningScene(work / "data" / "scene0001.yaml", resolver);
  EXPECT_TRUE(generated.findObject("can"));
  expectPictureWithContent(out / "viewport.png", 0.15);
  // The arm pushed into the box shows red links in the capture.
  const Image hit = loadPng(out / "03_collision.png");
  int red = 0;
  for (std::size_t i = 0; i < hit.pixels.size(); i += 4)
    if (hit.pixels[i] > 170 && hit.pixels[i + 1] < 70 && hit.pixels[i + 2] < 70) ++red;
  EXPECT_GT(red, 500) << "links in collision are drawn red";
  fs::remove_all(work);
}

// Real X input (xdotool against the window): Ctrl+Q with unsaved changes asks first.
TEST(EditorWindow, RealKeysAskBeforeQuittingWithUnsavedChanges) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
  if (test::shellRun("command -v xdotool >/dev/null").status != 0) GTEST_SKIP() << "xdotool is not installed";
  const fs::path work = fs::temp_directory_path() / ("mbm_editor_keys_" + std::to_string(::getpid()));
  fs::create_directories(work);
  // The editor makes a change, then writes `ready`; only then are the keys sent (a loaded
  // machine may take seconds to open the window), to this editor's window (by its process:
  // tests running side by side may share an X server), and it waits up to 30 s for the prompt.
  const fs::path ready = work / "ready";
  std::ofstream(work / "keys.txt") << "wait 3\nmove can 0.05 0 0\nwait 2\ntouch " << ready.string()
                                   << "\nwait-asking 30\nquit\n";
  const std::string editor = "'" + test::cliPath().string() + "' editor configs/problems/box_panda.yaml --script " +
                             test::quote(work / "keys.txt") + " --width 1280 --height 720";
  const auto r = test::shellRun("cd '" + test::sourceDir().string() + "' && xvfb-run -a -s '-screen 0 1280x720x24' sh -c \"" +
                                editor + " & p=\\$!; for i in \\$(seq 300); do [ -f '" + ready.string() +
                                "' ] && break; sleep 0.1; done; w=\\$(xdotool search --sync --pid \\$p --name 'mbm editor' | head -1); " +
                                "xdotool mousemove --window \\$w 600 400 key --window \\$w ctrl+q; wait \\$p\"");
  EXPECT_EQ(r.status, 0) << r.err;
  fs::remove_all(work);
}

TEST(EditorWindow, BadFilesGiveTheCliError) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
  const fs::path work = fs::temp_directory_path() / ("mbm_editor_bad_" + std::to_string(::getpid()));
  fs::create_directories(work);
  std::ofstream(work / "broken.yaml") << "robot_description: [unclosed\n";
  std::ofstream(work / "quit.txt") << "quit\n";
  const auto r = runEditor(test::quote(work / "broken.yaml"), work / "quit.txt");
  test::expectCliError(r, {"broken.yaml"});
  const auto missing = test::mbmRun("editor /nonexistent/config.yaml");
  test::expectCliError(missing, {"/nonexistent/config.yaml", "no such file"});
  fs::remove_all(work);
}

}  // namespace
}  // namespace mbm
