// mbm sense: sensed versions of a dataset's problems (the original's "Octomap Generator"):
// simulated depth cameras from the config's sensors file → an OctoMap per scene.
#include "commands.h"
#include "progress.h"

#include <mbm/error.h>
#include <mbm/problem_config.h>
#include <mbm/render.h>
#include <mbm/sensing.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace mbm::app {

namespace fs = std::filesystem;

namespace {

struct SenseArgs {
  std::string dataset, sensors, compat;
  bool pointcloud = false, octree = false, all = false, timing = false;
};

}  // namespace

int senseDatasetFolder(const std::string& dir, const std::string& sensors_file, bool pointcloud, bool octree, bool all,
                       const ResourceResolver& resolver, const std::string& compat) {
  if (!fs::is_directory(dir)) throw InputError(dir, "", "no such dataset folder");
  if (!compat.empty() && compat != "mbm" && !ProblemConfig::originalCompat(compat))
    throw InputError("--compat", "", "expected mbm or original, got '" + compat + "'");
  fs::path sensors = sensors_file;
  std::string mode = compat;
  const bool has_manifest = fs::exists(fs::path(dir) / "config.yaml");
  if (sensors.empty() || mode.empty()) {
    if (!has_manifest) {
      if (sensors.empty()) throw InputError(dir, "", "has no config.yaml naming its sensors file: give --sensors");
    } else {
      const ProblemConfig manifest = loadProblemConfig(fs::path(dir) / "config.yaml", resolver);
      if (sensors.empty()) sensors = manifest.sensors_file;
      if (mode.empty()) mode = manifest.compat;  // as the dataset was generated
    }
  }
  SensorsConfig config = loadSensorsConfig(sensors, resolver);
  if (ProblemConfig::originalCompat(mode)) config = originalCameras(std::move(config));
  auto context = OffscreenContext::create();
  Renderer renderer(context->procLoader());
  SenseDatasetOptions o;
  o.pointcloud = pointcloud;
  o.octree = octree;
  o.all = all;
  return senseDataset(renderer, dir, config, resolver, o);
}

CommandRun addSenseCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<SenseArgs>();
  CLI::App* cmd = app.add_subcommand("sense", "Sensed scenes of a dataset: depth cameras to OctoMaps (scene_sensedNNNN.yaml)");
  cmd->add_option("dataset", o->dataset, "Dataset folder (sceneNNNN.yaml, requestNNNN.yaml, config.yaml)")->required();
  cmd->add_option("--sensors", o->sensors, "Sensors file (the original's format); default: the manifest's");
  cmd->add_flag("--pointcloud", o->pointcloud, "Also scene_pcdNNNN.pcd: the cameras' world-frame cloud (PCD v0.7)");
  cmd->add_flag("--octree", o->octree, "Also scene_sensedNNNN.bt: the OctoMap in octomap's own format (octovis)");
  cmd->add_flag("--all", o->all, "Sense every problem again, not only those without a sensed scene");
  cmd->add_option("--compat", o->compat,
                  "original: cameras as the original's (curved primitives as MoveIt's coarse triangles, a can as a "
                  "hexagonal prism; each pixel's depth at its corner, as gl_depth_sim); mbm: mbm's own (default: "
                  "the compat the dataset's config.yaml records, else mbm)");
  cmd->add_flag("--timing", o->timing, "Print the time taken on stderr");
  return [o, &global]() {
    const auto t0 = std::chrono::steady_clock::now();
    const int n = senseDatasetFolder(o->dataset, o->sensors, o->pointcloud, o->octree, o->all, makeResolver(global), o->compat);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%d sensed scenes written in %s\n", n, o->dataset.c_str());
    if (o->timing) std::fprintf(stderr, "mbm sense: %.2f s (%.2f s a scene)\n", s, n ? s / n : 0.0);
    return 0;
  };
}

}  // namespace mbm::app
