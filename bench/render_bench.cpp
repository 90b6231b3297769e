// Pictures of problems on OSMesa (llvmpipe): a 1280x720 picture (start + goal) of suite
// problems, one per built-in robot, with the robot's look loaded beforehand; the PNG encode on
// its own; a 16-tile contact sheet of the suite; and the real Fetch and UR5 (their visual
// meshes from ../shared) against the built-in robots on the same problem.
//
//   build/bench/render_bench --benchmark_min_time=2
//
// Counters: the picture's triangles at full detail (triangles) and as drawn, every pass and
// coarser versions of fine meshes counted (drawn); the picture's size in bytes for the PNG encode.
#include "bench_common.h"

#include <mbm/image.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/pictures.h>
#include <mbm/problem_config.h>
#include <mbm/render.h>

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbm::bench {
namespace {

namespace fs = std::filesystem;

fs::path datasetsDir() { return fs::path(MBM_SOURCE_DIR) / "datasets"; }

Renderer& renderer() {
  static std::unique_ptr<OffscreenContext> context = OffscreenContext::create();
  static Renderer r(context->procLoader());
  return r;
}

struct Robot {
  RobotModelPtr model;
  std::shared_ptr<const RobotLook> look;
};

// A robot by name or description file, its look made once (visual meshes read and cached).
const Robot& robot(const std::string& name, const ResourceResolver& resolver) {
  static std::map<std::string, Robot> robots;
  auto it = robots.find(name);
  if (it == robots.end()) {
    Robot r;
    r.model = loadRobot(name, resolver, /*visual_meshes=*/false);
    r.look = RobotLook::create(*r.model);
    it = robots.emplace(name, std::move(r)).first;
  }
  return it->second;
}

// Problem `index` of a built-in dataset, drawn with `robot_name` (default: the manifest's).
ProblemData problem(const std::string& dataset, int index = 1, const std::string& robot_name = "") {
  // package:// names of ../shared's descriptions resolve there (MBM_PACKAGE_PATH first).
  ResourceResolver resolver = ResourceResolver::fromEnvironment();
  resolver.addSearchPath(sharedDir() / "packages");
  const fs::path dir = datasetsDir() / dataset;
  std::string name = robot_name;
  if (name.empty()) {
    const auto manifest = loadDatasetManifest(dir, resolver);
    if (!manifest) throw std::runtime_error(dir.string() + " has no manifest");
    name = manifest->robot;
  }
  const Robot& r = robot(name, resolver);
  return loadDatasetProblem(dir, index, resolver, r.model, r.look);
}

std::size_t triangles(const Picture& picture) {
  std::size_t n = 0;
  for (const DrawItem& item : picture.list.items) n += item.mesh->indices.size() / 3;
  return n;
}

void timePicture(benchmark::State& state, const ProblemData& p) {
  PictureOptions options;  // 1280 x 720, start + goal, iso
  state.counters["triangles"] = static_cast<double>(triangles(composeProblem(p, options)));
  for (auto _ : state) {
    Image image = renderProblem(renderer(), p, options);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["drawn"] = static_cast<double>(renderer().trianglesDrawn());
}

// One suite problem per built-in robot: compose (forward kinematics, collision check for the
// red links, camera framing), draw, read back, paint the legend. No PNG.
void BM_Picture(benchmark::State& state, const std::string& dataset) { timePicture(state, problem(dataset)); }
BENCHMARK_CAPTURE(BM_Picture, box_panda, std::string("box_panda"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Picture, kitchen_fetch, std::string("kitchen_fetch"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Picture, table_pick_fetch, std::string("table_pick_fetch"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Picture, box_ur5, std::string("box_ur5"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Picture, bookshelf_tall_baxter, std::string("bookshelf_tall_baxter"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Picture, cage_shadowhand, std::string("cage_shadowhand"))->Unit(benchmark::kMillisecond);

// The same pictures with the real robots' visual meshes (../shared) in place of the built-ins.
void BM_PictureRealRobot(benchmark::State& state, const std::string& dataset, const std::string& description) {
  const fs::path file = sharedDir() / description;
  if (!fs::exists(file)) {
    state.SkipWithError(("needs " + file.string()).c_str());
    return;
  }
  timePicture(state, problem(dataset, 1, file.string()));
}
BENCHMARK_CAPTURE(BM_PictureRealRobot, table_pick_fetch, std::string("table_pick_fetch"),
                  std::string("packages/motion_bench_maker/configs/robots/fetch.yaml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PictureRealRobot, box_ur5, std::string("box_ur5"), std::string("robots/ur5.yaml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PictureRealRobot, box_panda, std::string("box_panda"),
                  std::string("packages/motion_bench_maker/configs/robots/panda.yaml"))
    ->Unit(benchmark::kMillisecond);

// Composing alone (forward kinematics, the collision check for the red links, framing).
void BM_ComposeRealRobot(benchmark::State& state, const std::string& dataset, const std::string& description) {
  const fs::path file = sharedDir() / description;
  if (!fs::exists(file)) {
    state.SkipWithError(("needs " + file.string()).c_str());
    return;
  }
  const ProblemData p = problem(dataset, 1, file.string());
  for (auto _ : state) {
    Picture pic = composeProblem(p, PictureOptions{});
    benchmark::DoNotOptimize(pic.list.items.data());
  }
}
BENCHMARK_CAPTURE(BM_ComposeRealRobot, box_ur5, std::string("box_ur5"), std::string("robots/ur5.yaml"))
    ->Unit(benchmark::kMillisecond);

// The PNG encode of a 1280 x 720 picture (libpng), what `mbm render` adds to a picture.
void BM_PngEncode(benchmark::State& state) {
  const Image image = renderProblem(renderer(), problem("box_panda"), PictureOptions{});
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = encodePng(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_PngEncode)->Unit(benchmark::kMillisecond);

// A 16-tile contact sheet, 1280 wide: problem 1 of the first 16 suite datasets (five robots),
// as `mbm render datasets --sheet` draws it. Loading is outside the timing.
void BM_Sheet16(benchmark::State& state) {
  std::vector<ProblemData> problems;
  std::vector<std::string> labels;
  for (const auto& entry : fs::directory_iterator(datasetsDir())) {
    if (!entry.is_directory()) continue;
    labels.push_back(entry.path().filename().string());
  }
  std::sort(labels.begin(), labels.end());
  labels.resize(16);
  for (const std::string& name : labels) problems.push_back(problem(name));
  const int columns = 4, width = 1280, height = 720;
  const int tile_w = (width - 4 * (columns + 1)) / columns;
  const int tile_h = tile_w * height / width;
  const PictureOptions options;
  for (auto _ : state) {
    Image sheet = contactSheet(renderer(), problems, labels, options, columns, tile_w, tile_h);
    benchmark::DoNotOptimize(sheet.pixels.data());
  }
}
BENCHMARK(BM_Sheet16)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mbm::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  mbm::setWarningsEnabled(false);  // the real robots' descriptions warn about joints and meshes
  mbm::bench::addCommonContext();
  benchmark::AddCustomContext("gl_renderer", mbm::bench::renderer().describe());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
