// Resource limits: how big a file or a flag may make things before mbm refuses it (with an
// InputError naming the file or flag, the size and the limit) instead of allocating or working
// without end. Each limit is generous: every built-in robot, scene and config and every input
// of ../shared stays well inside it (docs/BAD_INPUT.md, "## Limits", gives the table).
#pragma once

#include <mbm/error.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace mbm::limits {

/// Bytes of a text file mbm parses (YAML, URDF, SRDF, PCD): yaml-cpp holds about ten times a
/// file's size in nodes. The largest real input, a sensed scene with its OctoMap, is ~10 MB.
inline constexpr std::uintmax_t kMaxFileBytes = 64ull << 20;  // MBM_MAX_FILE_BYTES

/// Bytes of a mesh file given to assimp. The largest mesh of ../shared is ~5 MB.
inline constexpr std::uintmax_t kMaxMeshFileBytes = 256ull << 20;  // MBM_MAX_MESH_FILE_BYTES

/// Triangles of one mesh (a file, summed over its sub-meshes, or a scene's inline mesh).
/// The real robots' meshes have at most ~100 000; Bullet's BVH and the sphere fit keep a
/// few hundred bytes per triangle.
inline constexpr std::uint64_t kMaxMeshTriangles = 4'000'000;  // MBM_MAX_MESH_TRIANGLES

/// Nodes of an OctoMap read from a scene (the tree's stream counted before octomap reads it).
/// octomap keeps ~40 bytes per node; a sensed scene of mbm's has ~100 000.
inline constexpr std::uint64_t kMaxOctomapNodes = 8'000'000;  // MBM_MAX_OCTOMAP_NODES

/// Bytes an OctoMap's compressed data may inflate to (zlib can inflate 1000-fold: a small
/// message must not become gigabytes). A stream of kMaxOctomapNodes needs at most 5 bytes a node.
inline constexpr std::uint64_t kMaxOctomapBytes = 5 * kMaxOctomapNodes + 64;  // MBM_MAX_OCTOMAP_BYTES

/// The smallest OctoMap cell (m), of a scene's map or a sensors file's resolution: sensing
/// casts one ray step per cell, so a cell of 1e-9 m would never finish. Real maps: 0.01-0.05.
inline constexpr double kMinOctomapResolution = 1e-3;  // MBM_MIN_OCTOMAP_RESOLUTION
/// The largest OctoMap cell (m): an OcTree's 16 levels span 65 536 cells.
inline constexpr double kMaxOctomapResolution = 10.0;

/// The largest length (m): a primitive's dimension, a pose's distance from the origin, a
/// padding. Beyond it sums of lengths lose all precision (a 1e300 m box hides everything, its
/// bounds overflow). Real scenes span a few metres; round-trip tests place objects 1e7 m away.
inline constexpr double kMaxLength = 1e8;  // MBM_MAX_LENGTH

/// Problems of one dataset (generate --samples, a problem config's samples).
inline constexpr long long kMaxSamples = 1'000'000;  // MBM_MAX_SAMPLES
/// Runs per problem and planner (benchmark --runs, profile --runs).
inline constexpr long long kMaxRuns = 100'000;  // MBM_MAX_RUNS
/// Worker threads (-j): each holds a planner and a collision world.
inline constexpr long long kMaxThreads = 1024;  // MBM_MAX_THREADS
/// Seconds of one planning run or verification (--timeout): a week.
inline constexpr double kMaxSeconds = 7 * 24 * 3600.0;  // MBM_MAX_SECONDS

/// A number for messages, shortest form ("0.001", "1e+04").
inline std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

/// Throws InputError "WHERE: FIELD: VALUE WHAT: expected at most MAX (NAME)" when value > max.
inline void checkAtMost(const std::string& where, const std::string& field, std::uint64_t value, std::uint64_t max,
                        const std::string& what, const char* name) {
  if (value > max)
    throw InputError(where, field,
                     std::to_string(value) + " " + what + ": expected at most " + std::to_string(max) + " (" + name + ")");
}

/// A count flag (--samples, --runs, -j): 1 to max (0 allowed when `zero_ok`: "the default").
/// Throws InputError "FLAG: expected ..., got VALUE (NAME)".
inline void checkCountFlag(const std::string& flag, long long value, long long max, const char* name,
                           bool zero_ok = false) {
  if (value < (zero_ok ? 0 : 1) || value > max)
    throw InputError(flag, "",
                     "expected " + std::string(zero_ok ? "0 (the default) or " : "") + "1 to " + std::to_string(max) +
                         ", got " + std::to_string(value) + " (" + name + ")");
}

/// --timeout: a positive, finite number of seconds up to kMaxSeconds.
inline void checkSecondsFlag(const std::string& flag, double seconds) {
  if (!(seconds > 0 && seconds <= kMaxSeconds))
    throw InputError(flag, "",
                     "expected a positive number of seconds up to " + std::to_string(static_cast<long long>(kMaxSeconds)) +
                         " (MBM_MAX_SECONDS)");
}

/// A length flag (--padding): 0 to kMaxLength metres.
inline void checkLengthFlag(const std::string& flag, double metres) {
  if (!(metres >= 0 && metres <= kMaxLength))
    throw InputError(flag, "", "expected a number of metres from 0 to " + number(kMaxLength) + " (MBM_MAX_LENGTH)");
}

/// benchmark's flags: --runs 1 to kMaxRuns, -j 0 (one per core) to kMaxThreads, --timeout.
inline void checkBenchmarkFlags(long long runs, long long threads, double timeout) {
  checkCountFlag("--runs", runs, kMaxRuns, "MBM_MAX_RUNS");
  checkCountFlag("-j", threads, kMaxThreads, "MBM_MAX_THREADS", true);
  checkSecondsFlag("--timeout", timeout);
}

/// generate's flags: the samples (named `samples_from`: "--samples" or "CONFIG: samples") 1 to
/// kMaxSamples, -j 0 (one per core) to kMaxThreads.
inline void checkGenerateFlags(const std::string& samples_from, long long samples, long long threads) {
  checkCountFlag(samples_from, samples, kMaxSamples, "MBM_MAX_SAMPLES");
  checkCountFlag("-j", threads, kMaxThreads, "MBM_MAX_THREADS", true);
}

}  // namespace mbm::limits
