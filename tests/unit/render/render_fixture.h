// Helpers for the renderer's tests: one offscreen context per test process, where the pictures
// go (build/test-pictures: the docs' screenshots come from there), golden-image comparison.
#pragma once

#include "fixture.h"

#include <mbm/image.h>
#include <mbm/render.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace mbm::test {

/// The process's renderer on an OSMesa context (made on first use).
inline Renderer& renderer() {
  static std::unique_ptr<OffscreenContext> context = OffscreenContext::create();
  static Renderer r(context->procLoader());
  return r;
}

/// build/test-pictures/NAME: every picture a test makes is kept there.
inline std::filesystem::path picturePath(const std::string& name) {
  const std::filesystem::path dir = MBM_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  return dir / name;
}

inline void keepPicture(const Image& image, const std::string& name) { savePng(image, picturePath(name)); }

/// Compares `actual` with tests/data/render/NAME: at most `max_share` of the pixels may differ
/// by more than `threshold` in a channel. On failure the actual picture and a diff are written
/// to build/test-pictures. MBM_UPDATE_GOLDEN=1 writes `actual` as the new golden image instead
/// (the only way golden images change).
inline void expectMatchesGolden(const Image& actual, const std::string& name, int threshold = 40,
                                double max_share = 0.01) {
  const std::filesystem::path golden = dataDir() / "render" / name;
  keepPicture(actual, name);
  if (const char* update = std::getenv("MBM_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    savePng(actual, golden);
    GTEST_SKIP() << "golden image written: " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing (MBM_UPDATE_GOLDEN=1 writes it)";
  const Image expected = loadPng(golden);
  const ImageDifference d = compareImages(actual, expected, threshold);
  ASSERT_TRUE(d.same_size) << name << ": " << actual.width << "x" << actual.height << " against "
                           << expected.width << "x" << expected.height;
  if (d.differing_fraction > max_share) {
    savePng(d.diff, picturePath("diff_" + name));
    ADD_FAILURE() << name << ": " << d.differing_fraction * 100 << " % of pixels differ by more than " << threshold
                  << " (allowed " << max_share * 100 << " %; max delta " << d.max_delta << ", mean " << d.mean_delta
                  << "); actual and diff in " << picturePath("");
  }
}

}  // namespace mbm::test
