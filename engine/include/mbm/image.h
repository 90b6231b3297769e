// Pictures in memory and on disk: 8-bit RGBA images, PNG (libpng) and animated GIF (giflib)
// files, text drawn into an image (stb_truetype with Debian's DejaVu Sans), image comparison
// for golden-image tests. No OpenGL here: the renderer (render.h) hands back an Image.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mbm {

/// An RGBA colour, 8 bits per channel.
using Rgba8 = std::array<std::uint8_t, 4>;

/// An 8-bit RGBA picture; rows from top to bottom, 4 bytes per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4

  Image() = default;
  /// A width x height picture filled with `fill`.
  Image(int width, int height, Rgba8 fill = {0, 0, 0, 255});

  bool empty() const { return width <= 0 || height <= 0; }
  std::uint8_t* at(int x, int y) { return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

/// PNG bytes of an image (RGBA, 8 bits; fixed compression settings, so the same image gives
/// the same bytes).
std::string encodePng(const Image& image);
/// Writes a PNG atomically (temporary name, then rename). Throws InputError naming the file
/// when it cannot be written.
void savePng(const Image& image, const std::filesystem::path& file);
/// Reads a PNG (any colour type; converted to RGBA 8). Throws InputError naming the file.
Image loadPng(const std::filesystem::path& file);

/// Writes an animated GIF atomically: the frames (all the same size) in order, each shown
/// `delay_ms` milliseconds, looping forever. Each frame's colours are quantised to its own
/// 256-colour table (giflib's GifQuantizeBuffer), so the same frames give the same bytes.
/// Throws InputError naming the file when it cannot be written or the frames differ in size.
void saveGif(const std::vector<Image>& frames, int delay_ms, const std::filesystem::path& file);

/// The picture scaled to width x height, each output pixel the average of the input pixels it
/// covers (box filter; for shrinking) or the nearest one (when growing).
Image resizeImage(const Image& image, int width, int height);

/// Copies `src` into `dst` with its top-left corner at (x, y), clipped to `dst`. Opaque copy
/// (alpha ignored).
void blitImage(Image& dst, const Image& src, int x, int y);

/// Blends `colour` over a rectangle of `dst` (clipped) with the colour's alpha.
void fillRect(Image& dst, int x, int y, int width, int height, Rgba8 colour);

/// Text in one typeface (DejaVu Sans, from Debian's fonts-dejavu-core), anti-aliased.
class TextPainter {
 public:
  /// The shared painter, or nullptr when the font file is absent (one warning, then pictures
  /// are made without text). Thread-safe.
  static const TextPainter* standard();
  /// Loads a TrueType file; throws InputError naming the file when it cannot be read.
  explicit TextPainter(const std::filesystem::path& ttf_file);
  ~TextPainter();
  TextPainter(const TextPainter&) = delete;
  TextPainter& operator=(const TextPainter&) = delete;

  /// Width in pixels of a line of text at `pixel_height` (the font's ascent + descent).
  int textWidth(const std::string& text, float pixel_height) const;
  /// Draws one line (UTF-8; characters the font lacks are skipped) with its top-left corner at
  /// (x, y), blended over `dst` with `colour` (its alpha scales the coverage).
  void drawText(Image& dst, int x, int y, const std::string& text, float pixel_height,
                Rgba8 colour) const;

 private:
  struct Font;
  Font* font_ = nullptr;
};

/// How two pictures of the same size differ, channel by channel (R, G, B).
struct ImageDifference {
  bool same_size = false;
  int max_delta = 0;               // largest channel difference, 0..255
  double mean_delta = 0.0;         // mean channel difference over all pixels
  double differing_fraction = 0.0; // share of pixels with a channel difference > threshold
  Image diff;                      // |a - b| per channel, magnified x4 (for looking at it)
};
/// Compares two pictures; pixels whose largest channel difference exceeds `threshold` count
/// as differing.
ImageDifference compareImages(const Image& a, const Image& b, int threshold);

}  // namespace mbm
