// Images: PNG and GIF files (read back with libpng and giflib themselves), resizing, blitting,
// blending, text, comparison.
#include "fixture.h"

#include <mbm/image.h>

#include <gif_lib.h>
#include <png.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <thread>
#include <utility>

namespace mbm {
namespace {

namespace fs = std::filesystem;

fs::path tempDirPath() {
  return fs::temp_directory_path() / ("mbm_image_test_" + std::to_string(::getpid()));
}
fs::path tempDir() {
  fs::create_directories(tempDirPath());
  return tempDirPath();
}
// Removes this process's scratch folder when the tests end.
class TempDirCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tempDirPath(), ec);
  }
};
const auto* const g_cleanup = ::testing::AddGlobalTestEnvironment(new TempDirCleanup);

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

Image randomImage(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  Image im(w, h);
  for (auto& v : im.pixels) v = static_cast<std::uint8_t>(byte(rng));
  return im;
}

Rgba8 pixel(const Image& im, int x, int y) {
  const std::uint8_t* p = im.at(x, y);
  return {p[0], p[1], p[2], p[3]};
}

// --- PNG ---------------------------------------------------------------------------------

TEST(Png, RoundTripKeepsPixelsAndGivesStableBytes) {
  const Image im = randomImage(37, 23, 7);  // random alpha too
  const std::string bytes = encodePng(im);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(encodePng(im), bytes);
  const fs::path file = tempDir() / "round_trip.png";
  savePng(im, file);
  EXPECT_EQ(readBytes(file), bytes);
  const Image back = loadPng(file);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.pixels, im.pixels);
}

TEST(Png, LoadsGreyFilesAsRgba) {
  // An 8-bit grey PNG written by libpng itself.
  const std::vector<std::uint8_t> grey = {0, 60, 120, 250, 10, 20};
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = 3;
  png.height = 2;
  png.format = PNG_FORMAT_GRAY;
  png_alloc_size_t size = PNG_IMAGE_PNG_SIZE_MAX(png);
  std::string bytes(size, '\0');
  ASSERT_TRUE(png_image_write_to_memory(&png, bytes.data(), &size, 0, grey.data(), 0, nullptr));
  bytes.resize(size);
  const fs::path file = tempDir() / "grey.png";
  writeBytes(file, bytes);
  const Image im = loadPng(file);
  ASSERT_EQ(im.width, 3);
  ASSERT_EQ(im.height, 2);
  EXPECT_EQ(pixel(im, 1, 0), (Rgba8{60, 60, 60, 255}));
  EXPECT_EQ(pixel(im, 2, 1), (Rgba8{20, 20, 20, 255}));
}

TEST(Png, ErrorsNameTheFile) {
  EXPECT_INPUT_ERROR(loadPng(tempDir() / "absent.png"), "absent.png: ", "cannot read PNG");
  const fs::path text = tempDir() / "not_a.png";
  writeBytes(text, "just some text, not a picture\n");
  EXPECT_INPUT_ERROR(loadPng(text), "not_a.png: ", "cannot read PNG");
  // writeFileAtomic creates missing folders, so make one impossible: a file in the way.
  const fs::path in_the_way = tempDir() / "plain_file";
  writeBytes(in_the_way, "x");
  EXPECT_INPUT_ERROR(savePng(Image(4, 4), in_the_way / "sub" / "out.png"),
                     "out.png: ", "cannot write");
  EXPECT_INPUT_ERROR(savePng(Image(), tempDir() / "empty.png"), "empty.png: ", "0x0");
  EXPECT_INPUT_ERROR(encodePng(Image()), "0x0");
}

// --- GIF -------------------------------------------------------------------------------------

std::vector<Image> threeFrames() {
  std::vector<Image> frames;
  frames.emplace_back(64, 48, Rgba8{200, 40, 90, 255});
  Image gradient(64, 48);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      std::uint8_t* p = gradient.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 4);
      p[1] = static_cast<std::uint8_t>(y * 5);
      p[2] = static_cast<std::uint8_t>((x + y) * 2);
    }
  frames.push_back(gradient);
  frames.emplace_back(64, 48, Rgba8{10, 250, 130, 255});
  return frames;
}

TEST(Gif, WritesALoopingAnimationThatGiflibReadsBack) {
  const fs::path file = tempDir() / "anim.gif";
  const auto frames = threeFrames();
  saveGif(frames, 50, file);
  const std::string bytes = readBytes(file);
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  EXPECT_NE(bytes.find("NETSCAPE2.0"), std::string::npos);
  EXPECT_EQ(bytes.back(), ';');

  int error = 0;
  GifFileType* gif = DGifOpenFileName(file.string().c_str(), &error);
  ASSERT_NE(gif, nullptr) << GifErrorString(error);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK) << GifErrorString(gif->Error);
  EXPECT_EQ(gif->SWidth, 64);
  EXPECT_EQ(gif->SHeight, 48);
  ASSERT_EQ(gif->ImageCount, 3);
  for (int i = 0; i < 3; ++i) {
    const SavedImage& s = gif->SavedImages[i];
    EXPECT_EQ(s.ImageDesc.Width, 64);
    EXPECT_EQ(s.ImageDesc.Height, 48);
    ASSERT_NE(s.ImageDesc.ColorMap, nullptr) << "a local colour table per frame";
    GraphicsControlBlock gcb{};
    ASSERT_EQ(DGifSavedExtensionToGCB(gif, i, &gcb), GIF_OK);
    EXPECT_EQ(gcb.DelayTime, 5);  // centiseconds
  }
  // The loop extension: NETSCAPE2.0, then the sub-block {1, loop count 0}.
  const SavedImage& first = gif->SavedImages[0];
  bool loops = false;
  for (int b = 0; b + 1 < first.ExtensionBlockCount; ++b) {
    const ExtensionBlock& e = first.ExtensionBlocks[b];
    const ExtensionBlock& next = first.ExtensionBlocks[b + 1];
    if (e.Function == APPLICATION_EXT_FUNC_CODE && e.ByteCount == 11 &&
        std::string(reinterpret_cast<const char*>(e.Bytes), 11) == "NETSCAPE2.0" &&
        next.ByteCount == 3)
      loops = next.Bytes[0] == 1 && next.Bytes[1] == 0 && next.Bytes[2] == 0;
  }
  EXPECT_TRUE(loops);
  // Each table entry is the mean of the pixels mapped to it: flat frames come back exact; the
  // gradient (about 3000 colours in 256 entries) stays close on average.
  for (const int i : {0, 1, 2}) {
    const SavedImage& s = gif->SavedImages[i];
    const Image& want = frames[static_cast<std::size_t>(i)];
    Image got(64, 48);
    for (int p = 0; p < 64 * 48; ++p) {
      const GifColorType c = s.ImageDesc.ColorMap->Colors[s.RasterBits[p]];
      got.pixels[static_cast<std::size_t>(p) * 4 + 0] = c.Red;
      got.pixels[static_cast<std::size_t>(p) * 4 + 1] = c.Green;
      got.pixels[static_cast<std::size_t>(p) * 4 + 2] = c.Blue;
    }
    const ImageDifference d = compareImages(got, want, 0);
    if (i == 1) {
      EXPECT_LT(d.mean_delta, 8.0);  // 6.0 with giflib 5.2.1
      EXPECT_LE(d.max_delta, 48);    // 37
    } else {
      EXPECT_EQ(d.max_delta, 0) << "frame " << i;
    }
  }
  EXPECT_EQ(DGifCloseFile(gif, &error), GIF_OK);

  const fs::path again = tempDir() / "anim_again.gif";
  saveGif(frames, 50, again);
  EXPECT_EQ(readBytes(again), bytes) << "same frames, same bytes";
}

TEST(Gif, RejectsBadFramesAndUnwritableFiles) {
  const fs::path file = tempDir() / "bad.gif";
  EXPECT_INPUT_ERROR(saveGif({}, 50, file), "bad.gif: ", "at least one frame");
  auto frames = threeFrames();
  frames[1] = Image(32, 48);
  EXPECT_INPUT_ERROR(saveGif(frames, 50, file), "bad.gif: frames[1]: ", "64x48", "32x48");
  EXPECT_INPUT_ERROR(saveGif({Image()}, 50, file), "bad.gif: frames[0]: ", "0x0");
  const fs::path in_the_way = tempDir() / "plain_file_gif";
  writeBytes(in_the_way, "x");
  EXPECT_INPUT_ERROR(saveGif(threeFrames(), 50, in_the_way / "out.gif"),
                     "out.gif: ", "cannot write");
}

// --- resize, blit, fill ---------------------------------------------------------------------

TEST(Resize, BoxFilterIsExactForIntegerFactors) {
  Image board(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      if ((x + y) % 2) std::memcpy(board.at(x, y), Rgba8{200, 100, 50, 255}.data(), 4);
  const Image half = resizeImage(board, 2, 2);
  ASSERT_EQ(half.width, 2);
  ASSERT_EQ(half.height, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) EXPECT_EQ(pixel(half, x, y), (Rgba8{100, 50, 25, 255}));
}

TEST(Resize, FractionalCoverageAndAlphaWeighting) {
  Image row(3, 1);
  for (int x = 0; x < 3; ++x) row.at(x, 0)[0] = static_cast<std::uint8_t>(90 * x);
  const Image two = resizeImage(row, 2, 1);
  EXPECT_EQ(two.at(0, 0)[0], 30);   // (2*0 + 1*90) / 3
  EXPECT_EQ(two.at(1, 0)[0], 150);  // (1*90 + 2*180) / 3
  // A transparent pixel lends no colour.
  Image pair(2, 1);
  std::memcpy(pair.at(0, 0), Rgba8{255, 0, 0, 0}.data(), 4);
  std::memcpy(pair.at(1, 0), Rgba8{0, 0, 255, 255}.data(), 4);
  EXPECT_EQ(pixel(resizeImage(pair, 1, 1), 0, 0), (Rgba8{0, 0, 255, 128}));
}

TEST(Resize, GrowsWithNearestPixelAndRejectsEmptySizes) {
  Image small(2, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      small.at(x, y)[0] = static_cast<std::uint8_t>(10 + 10 * (2 * y + x));
  const Image big = resizeImage(small, 4, 4);
  ASSERT_EQ(big.width, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ(pixel(big, x, y), pixel(small, x / 2, y / 2)) << x << "," << y;
  EXPECT_TRUE(resizeImage(small, 0, 4).empty());
  EXPECT_TRUE(resizeImage(small, 3, -1).empty());
  EXPECT_TRUE(resizeImage(Image(), 3, 3).empty());
}

TEST(Blit, ClipsAtEveryEdge) {
  Image src(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      std::memcpy(src.at(x, y),
                  Rgba8{std::uint8_t(x * 10 + 1), std::uint8_t(y * 10 + 1), 7, 200}.data(), 4);
  Image dst(4, 4, {0, 0, 0, 255});
  blitImage(dst, src, -2, -1);
  EXPECT_EQ(pixel(dst, 0, 0), pixel(src, 2, 1));
  EXPECT_EQ(pixel(dst, 1, 2), pixel(src, 3, 3));
  EXPECT_EQ(pixel(dst, 2, 0), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(pixel(dst, 0, 3), (Rgba8{0, 0, 0, 255}));
  const Image before = dst;
  blitImage(dst, src, INT_MAX, INT_MIN);
  blitImage(dst, src, -4, 0);
  blitImage(dst, Image(), 0, 0);
  EXPECT_EQ(dst.pixels, before.pixels);
  blitImage(dst, src, 3, 3);
  EXPECT_EQ(pixel(dst, 3, 3), pixel(src, 0, 0));
}

TEST(FillRect, BlendsWithTheColoursAlphaAndClips) {
  Image im(4, 4, {0, 0, 0, 255});
  fillRect(im, 1, 1, 2, 2, {200, 100, 50, 128});
  const Rgba8 inside = pixel(im, 2, 2);
  EXPECT_NEAR(inside[0], 200 * 128 / 255.0, 1.0);
  EXPECT_NEAR(inside[1], 100 * 128 / 255.0, 1.0);
  EXPECT_NEAR(inside[2], 50 * 128 / 255.0, 1.0);
  EXPECT_EQ(inside[3], 255);
  EXPECT_EQ(pixel(im, 0, 0), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(pixel(im, 3, 1), (Rgba8{0, 0, 0, 255}));

  Image clip(4, 4, {0, 0, 0, 255});
  fillRect(clip, -5, -5, 7, 7, {255, 255, 255, 255});
  fillRect(clip, INT_MAX - 1, 0, INT_MAX, 4, {255, 255, 255, 255});
  fillRect(clip, 0, 0, -3, 4, {255, 255, 255, 255});
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ(pixel(clip, x, y)[0], x < 2 && y < 2 ? 255 : 0) << x << "," << y;

  Image clear(1, 1, {9, 9, 9, 0});
  fillRect(clear, 0, 0, 1, 1, {10, 20, 30, 255});
  EXPECT_EQ(pixel(clear, 0, 0), (Rgba8{10, 20, 30, 255}));
}

// --- text ------------------------------------------------------------------------------------

fs::path standardFontFile() {
  if (const char* env = std::getenv("MBM_FONT"); env && *env) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

#define REQUIRE_FONT()                                                                \
  do {                                                                                \
    if (!fs::exists(standardFontFile()))                                              \
      GTEST_SKIP() << standardFontFile() << " is absent (package fonts-dejavu-core)"; \
  } while (0)

TEST(Text, DrawsInsideItsBoxDeterministically) {
  REQUIRE_FONT();
  const TextPainter* painter = TextPainter::standard();
  ASSERT_NE(painter, nullptr);
  EXPECT_EQ(TextPainter::standard(), painter) << "one shared painter";
  const float height = 20.0f;
  constexpr int x = 10, y = 5;
  const int width = painter->textWidth("Hello 12", height);
  EXPECT_GT(width, 40);
  EXPECT_LT(width, 160);
  EXPECT_LT(painter->textWidth("Hello", height), width);
  EXPECT_LT(width, painter->textWidth("Hello 12345", height));
  EXPECT_EQ(painter->textWidth("", height), 0);
  EXPECT_EQ(painter->textWidth("Hello", 0.0f), 0);

  const Image blank(200, 40, {255, 255, 255, 255});
  Image im = blank;
  painter->drawText(im, x, y, "Hello 12", height, {0, 0, 0, 255});
  int changed = 0;
  for (int py = 0; py < im.height; ++py)
    for (int px = 0; px < im.width; ++px) {
      if (pixel(im, px, py) == pixel(blank, px, py)) continue;
      ++changed;
      EXPECT_GE(px, x);
      EXPECT_LE(px, x + width);
      EXPECT_GE(py, y);
      EXPECT_LE(py, y + height * 1.3f);
      EXPECT_EQ(im.at(px, py)[3], 255);
    }
  EXPECT_GT(changed, 50);

  Image again = blank;
  painter->drawText(again, x, y, "Hello 12", height, {0, 0, 0, 255});
  EXPECT_EQ(again.pixels, im.pixels);

  // Concurrent calls on the shared painter draw the same picture.
  std::vector<Image> pictures(4, blank);
  std::vector<std::thread> threads;
  for (Image& p : pictures) {
    Image* target = &p;
    threads.emplace_back([target, painter, height] {
      painter->drawText(*target, x, y, "Hello 12", height, {0, 0, 0, 255});
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& p : pictures) EXPECT_EQ(p.pixels, im.pixels);
}

TEST(Text, ClipsAndSkipsWhatItCannotDraw) {
  REQUIRE_FONT();
  const TextPainter* painter = TextPainter::standard();
  ASSERT_NE(painter, nullptr);
  Image im(30, 10, {255, 255, 255, 255});
  painter->drawText(im, -15, -8, "Clipped text", 24.0f, {0, 0, 0, 255});
  painter->drawText(im, INT_MAX - 5, INT_MIN + 5, "far away", 24.0f, {0, 0, 0, 255});
  // Malformed UTF-8 is dropped; a known accented letter still has a width.
  EXPECT_EQ(painter->textWidth("\xff\xfe", 16.0f), 0);
  EXPECT_GT(painter->textWidth("\xc3\xa9", 16.0f), 0);  // é
  Image none(30, 10, {255, 255, 255, 255});
  painter->drawText(none, 0, 0, "abc", 16.0f, {0, 0, 0, 0});
  EXPECT_EQ(none.pixels, Image(30, 10, {255, 255, 255, 255}).pixels)
      << "a transparent colour draws nothing";
}

TEST(Text, BadFontFilesAreInputErrors) {
  EXPECT_INPUT_ERROR(TextPainter(tempDir() / "absent.ttf"), "absent.ttf: ", "cannot read");
  const fs::path junk = tempDir() / "junk.ttf";
  writeBytes(junk, std::string(100, 'j'));
  EXPECT_INPUT_ERROR(TextPainter{junk}, "junk.ttf: ", "expected a TrueType font");
  const fs::path truncated = tempDir() / "truncated.ttf";
  writeBytes(truncated, std::string("\0\1\0\0\0\x20", 6) + std::string(10, '\0'));
  EXPECT_INPUT_ERROR(TextPainter{truncated}, "truncated.ttf: ", "expected a TrueType font");
}

// --- comparison ------------------------------------------------------------------------------

TEST(Compare, CountsDifferingPixels) {
  const Image a = randomImage(8, 4, 3);
  const ImageDifference same = compareImages(a, a, 0);
  EXPECT_TRUE(same.same_size);
  EXPECT_EQ(same.max_delta, 0);
  EXPECT_EQ(same.mean_delta, 0.0);
  EXPECT_EQ(same.differing_fraction, 0.0);
  ASSERT_EQ(same.diff.width, 8);
  EXPECT_EQ(pixel(same.diff, 5, 2), (Rgba8{0, 0, 0, 255}));

  Image b = a;
  b.at(5, 2)[1] =
      static_cast<std::uint8_t>(a.at(5, 2)[1] >= 128 ? a.at(5, 2)[1] - 30 : a.at(5, 2)[1] + 30);
  b.at(6, 2)[3] = static_cast<std::uint8_t>(a.at(6, 2)[3] ^ 0xff);  // alpha is not compared
  const ImageDifference one = compareImages(a, b, 4);
  EXPECT_TRUE(one.same_size);
  EXPECT_EQ(one.max_delta, 30);
  EXPECT_DOUBLE_EQ(one.differing_fraction, 1.0 / 32);
  EXPECT_DOUBLE_EQ(one.mean_delta, 30.0 / (3 * 32));
  EXPECT_EQ(pixel(one.diff, 5, 2), (Rgba8{0, 120, 0, 255}));
  EXPECT_EQ(compareImages(a, b, 30).differing_fraction, 0.0)
      << "only a delta above the threshold counts";

  const ImageDifference sizes = compareImages(a, Image(4, 8), 0);
  EXPECT_FALSE(sizes.same_size);
  EXPECT_EQ(sizes.max_delta, 255);
  EXPECT_EQ(sizes.differing_fraction, 1.0);
}

}  // namespace
}  // namespace mbm
