// A dataset as arrays for learning pipelines (mbm export): per problem its obstacles, start and
// goal, verified path resampled to a fixed number of waypoints, split, and (when the dataset has
// them) the sensed point cloud and occupied voxels; written as NumPy's NPZ (a zip of .npy files)
// or HDF5. The schema is docs/EXPORT.md.
#pragma once

#include <mbm/robot_model.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mbm {

class ResourceResolver;

/// One array: a NumPy dtype ("<f8", "<f4", "<i4", "|i1", "|b1", "<U32" ...), a shape, its bytes
/// in C order (little-endian; strings as UTF-32 code units, zero-padded).
struct ExportArray {
  std::string name;
  std::string dtype;
  std::vector<std::size_t> shape;
  std::vector<std::uint8_t> bytes;
};

struct ExportOptions {
  std::string format = "npz";  // "npz" or "hdf5"
  int waypoints = 32;          // the verified paths resampled to this many states (>= 2)
};

struct ExportSummary {
  std::size_t problems = 0, arrays = 0, bytes = 0;
  double seconds = 0.0;
};

/// The arrays of a dataset folder (sceneNNNN.yaml, requestNNNN.yaml, pathNNNN.yaml, and where
/// present scene_sensedNNNN.yaml and scene_pcdNNNN.pcd) for `model`. Throws InputError.
std::vector<ExportArray> datasetArrays(const RobotModelPtr& model, const std::filesystem::path& dir,
                                       const ExportOptions& options, const ResourceResolver& resolver);

/// Writes the arrays to `file` in `format`, atomically. Throws InputError.
void writeArrays(const std::vector<ExportArray>& arrays, const std::string& format, const std::filesystem::path& file);

/// datasetArrays + writeArrays.
ExportSummary exportDataset(const RobotModelPtr& model, const std::filesystem::path& dir,
                            const std::filesystem::path& file, const ExportOptions& options,
                            const ResourceResolver& resolver);

}  // namespace mbm
