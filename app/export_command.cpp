// mbm export: a dataset as arrays for learning pipelines (NPZ or HDF5; docs/EXPORT.md).
#include "commands.h"

#include <mbm/error.h>
#include <mbm/export.h>
#include <mbm/problem_config.h>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace mbm::app {

CommandRun addExportCommand(CLI::App& app, const GlobalOptions& global) {
  struct Cli {
    std::string dataset, out, robot, format;
    int waypoints = 32;
  };
  auto o = std::make_shared<Cli>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a dataset as arrays for learning: obstacles, start and goal, the verified path at a fixed number of\n"
      "waypoints, the split, and the sensed cloud and occupied voxels where the dataset has them.\n"
      "  mbm export DATASET --out FILE.npz        (NumPy: numpy.load)\n"
      "  mbm export DATASET --out FILE.h5         (HDF5: h5py)\n"
      "The arrays and their meaning: docs/EXPORT.md.");
  cmd->add_option("dataset", o->dataset, "Dataset folder")->required();
  cmd->add_option("--out", o->out, "Output file")->required();
  cmd->add_option("--format", o->format, "npz or hdf5 (default: from the file's extension, .npz or .h5/.hdf5)");
  cmd->add_option("--robot", o->robot, "Robot (default: the dataset's config.yaml)");
  cmd->add_option("--waypoints", o->waypoints, "States per resampled path")->capture_default_str();
  return [o, &global]() {
    const ResourceResolver resolver = makeResolver(global);
    std::string format = o->format;
    if (format.empty()) {
      const std::string ext = std::filesystem::path(o->out).extension().string();
      if (ext == ".npz") format = "npz";
      else if (ext == ".h5" || ext == ".hdf5") format = "hdf5";
      else throw InputError("--format", "", "not given, and '" + o->out + "' ends in neither .npz nor .h5/.hdf5");
    }
    if (format != "npz" && format != "hdf5") throw InputError("--format", "", "'" + format + "': expected npz or hdf5");
    std::error_code ec;
    if (!std::filesystem::is_directory(o->dataset, ec))
      throw InputError(o->dataset, "", "no such folder (expected a dataset folder)");
    const std::string robot = datasetRobot(o->dataset, o->robot, resolver);
    ExportOptions opts;
    opts.format = format;
    opts.waypoints = o->waypoints;
    const ExportSummary s = exportDataset(loadRobot(robot, resolver, false), o->dataset, o->out, opts, resolver);
    std::printf("%zu problems, %zu arrays (%.1f MB) written to %s in %.2f s\n", s.problems, s.arrays,
                static_cast<double>(s.bytes) / 1e6, o->out.c_str(), s.seconds);
    return 0;
  };
}

}  // namespace mbm::app
