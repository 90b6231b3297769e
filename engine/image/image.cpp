// Pixel operations on 8-bit RGBA images: construction, box-filter resizing, blitting,
// alpha-blended rectangles, comparison; and text drawn with stb_truetype.
#include <mbm/error.h>
#include <mbm/image.h>
#include <mbm/log.h>

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>

namespace mbm {

namespace fs = std::filesystem;

namespace {

// An Image whose pixel buffer does not match its size is a bug in the caller, not bad input.
void checkConsistent(const Image& image) {
  MBM_ASSERT(image.empty() ||
             image.pixels.size() == static_cast<std::size_t>(image.width) * image.height * 4);
}

/// Blends `colour` over the pixel `p` with opacity a (0..255): "over" with a straight
/// (non-premultiplied) destination, so an opaque destination stays opaque.
inline void blendPixel(std::uint8_t* p, const Rgba8& colour, int a) {
  if (a <= 0) return;
  const int keep = 255 - a;
  for (int c = 0; c < 3; ++c)
    p[c] = static_cast<std::uint8_t>((colour[c] * a + p[c] * keep + 127) / 255);
  p[3] = static_cast<std::uint8_t>(p[3] + ((255 - p[3]) * a + 127) / 255);
}

/// [lo, hi) clipped to [0, size), computed in 64 bits so that huge offsets cannot overflow.
struct Span {
  int lo = 0, hi = 0;
  bool empty() const { return hi <= lo; }
};
Span clipSpan(long long start, long long length, int size) {
  const long long lo = std::max<long long>(start, 0);
  const long long hi = std::min<long long>(start + std::max<long long>(length, 0), size);
  if (hi <= lo) return {};
  return {static_cast<int>(lo), static_cast<int>(hi)};
}

// --- resizing ----------------------------------------------------------------------------

/// One source pixel's share of an output pixel along one axis.
struct Tap {
  int index;
  std::uint64_t weight;
};

/// For each of `out` output positions, the source positions it draws from. Shrinking: the
/// exact coverage of output cell [o*in/out, (o+1)*in/out) by source cells, in units of
/// 1/out pixel (integers, so integer factors average exactly). Growing: the nearest pixel.
std::vector<std::vector<Tap>> axisTaps(int in, int out) {
  std::vector<std::vector<Tap>> taps(static_cast<std::size_t>(out));
  const long long n_in = in, n_out = out;
  for (long long o = 0; o < n_out; ++o) {
    auto& list = taps[static_cast<std::size_t>(o)];
    if (n_out > n_in) {
      list.push_back({static_cast<int>(((2 * o + 1) * n_in) / (2 * n_out)), 1});
      continue;
    }
    const long long lo = o * n_in, hi = (o + 1) * n_in;
    for (long long i = lo / n_out; i * n_out < hi; ++i) {
      const long long covered = std::min(hi, (i + 1) * n_out) - std::max(lo, i * n_out);
      if (covered > 0) list.push_back({static_cast<int>(i), static_cast<std::uint64_t>(covered)});
    }
  }
  return taps;
}

std::uint8_t roundedRatio(std::uint64_t num, std::uint64_t den) {
  return static_cast<std::uint8_t>(std::min<std::uint64_t>((num + den / 2) / den, 255));
}

// --- text ----------------------------------------------------------------------------------

constexpr const char* kStandardFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Decodes UTF-8 into code points; malformed sequences (overlong, surrogates, truncated,
/// beyond U+10FFFF) are dropped byte by byte.
std::vector<int> decodeUtf8(const std::string& text) {
  std::vector<int> out;
  out.reserve(text.size());
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char b = s[i];
    int length = 0;
    int cp = 0;
    if (b < 0x80) {
      length = 1, cp = b;
    } else if ((b & 0xE0) == 0xC0) {
      length = 2, cp = b & 0x1F;
    } else if ((b & 0xF0) == 0xE0) {
      length = 3, cp = b & 0x0F;
    } else if ((b & 0xF8) == 0xF0) {
      length = 4, cp = b & 0x07;
    } else {
      ++i;
      continue;
    }
    bool ok = i + length <= n;
    for (int k = 1; ok && k < length; ++k) {
      const unsigned char c = s[i + k];
      if ((c & 0xC0) != 0x80) ok = false;
      cp = (cp << 6) | (c & 0x3F);
    }
    static constexpr int kMinimum[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (ok && (cp < kMinimum[length] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)))
      ok = false;
    if (!ok) {
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(length);
  }
  return out;
}

std::string readBinaryFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot read (missing or not readable)");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file.string(), "", "read failed");
  return data;
}

std::uint32_t readU32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

}  // namespace

// --- Image ---------------------------------------------------------------------------------

Image::Image(int width_, int height_, Rgba8 fill) {
  if (width_ <= 0 || height_ <= 0) return;  // an empty picture is 0 x 0
  width = width_;
  height = height_;
  pixels.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < pixels.size(); i += 4) std::memcpy(&pixels[i], fill.data(), 4);
}

Image resizeImage(const Image& image, int width, int height) {
  checkConsistent(image);
  if (width <= 0 || height <= 0 || image.empty()) return {};
  if (width == image.width && height == image.height) return image;
  const auto taps_x = axisTaps(image.width, width);
  const auto taps_y = axisTaps(image.height, height);
  Image out(width, height);
  for (int oy = 0; oy < height; ++oy) {
    for (int ox = 0; ox < width; ++ox) {
      // Colours are averaged weighted by alpha, so transparent pixels lend no colour.
      std::uint64_t w_sum = 0, a_sum = 0, wa_c[3] = {0, 0, 0}, w_c[3] = {0, 0, 0};
      for (const Tap& ty : taps_y[static_cast<std::size_t>(oy)]) {
        for (const Tap& tx : taps_x[static_cast<std::size_t>(ox)]) {
          const std::uint8_t* p = image.at(tx.index, ty.index);
          const std::uint64_t w = tx.weight * ty.weight;
          w_sum += w;
          a_sum += w * p[3];
          for (int c = 0; c < 3; ++c) {
            wa_c[c] += w * p[3] * p[c];
            w_c[c] += w * p[c];
          }
        }
      }
      std::uint8_t* q = out.at(ox, oy);
      for (int c = 0; c < 3; ++c)
        q[c] = a_sum > 0 ? roundedRatio(wa_c[c], a_sum) : roundedRatio(w_c[c], w_sum);
      q[3] = roundedRatio(a_sum, w_sum);
    }
  }
  return out;
}

void blitImage(Image& dst, const Image& src, int x, int y) {
  checkConsistent(dst);
  checkConsistent(src);
  if (dst.empty() || src.empty()) return;
  const Span xs = clipSpan(x, src.width, dst.width);
  const Span ys = clipSpan(y, src.height, dst.height);
  if (xs.empty() || ys.empty()) return;
  const std::size_t row_bytes = static_cast<std::size_t>(xs.hi - xs.lo) * 4;
  for (int dy = ys.lo; dy < ys.hi; ++dy) {
    // memmove: dst and src may be the same picture.
    std::memmove(dst.at(xs.lo, dy), src.at(xs.lo - x, dy - y), row_bytes);
  }
}

void fillRect(Image& dst, int x, int y, int width, int height, Rgba8 colour) {
  checkConsistent(dst);
  if (dst.empty() || colour[3] == 0) return;
  const Span xs = clipSpan(x, width, dst.width);
  const Span ys = clipSpan(y, height, dst.height);
  if (xs.empty() || ys.empty()) return;
  for (int py = ys.lo; py < ys.hi; ++py)
    for (int px = xs.lo; px < xs.hi; ++px) blendPixel(dst.at(px, py), colour, colour[3]);
}

ImageDifference compareImages(const Image& a, const Image& b, int threshold) {
  checkConsistent(a);
  checkConsistent(b);
  ImageDifference d;
  if (a.width != b.width || a.height != b.height) {
    d.max_delta = 255;
    d.mean_delta = 255.0;
    d.differing_fraction = 1.0;
    return d;
  }
  d.same_size = true;
  if (a.empty()) return d;
  d.diff = Image(a.width, a.height, {0, 0, 0, 255});
  std::uint64_t total = 0, differing = 0;
  const std::size_t count = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* pa = &a.pixels[i * 4];
    const std::uint8_t* pb = &b.pixels[i * 4];
    std::uint8_t* pd = &d.diff.pixels[i * 4];
    int largest = 0;
    for (int c = 0; c < 3; ++c) {
      const int delta = std::abs(pa[c] - pb[c]);
      largest = std::max(largest, delta);
      total += static_cast<std::uint64_t>(delta);
      pd[c] = static_cast<std::uint8_t>(std::min(delta * 4, 255));
    }
    d.max_delta = std::max(d.max_delta, largest);
    if (largest > threshold) ++differing;
  }
  d.mean_delta = static_cast<double>(total) / (3.0 * static_cast<double>(count));
  d.differing_fraction = static_cast<double>(differing) / static_cast<double>(count);
  return d;
}

// --- TextPainter -----------------------------------------------------------------------------

struct TextPainter::Font {
  std::string data;  // the TrueType file; stbtt_fontinfo points into it
  stbtt_fontinfo info{};
  int ascent = 0, descent = 0;  // font units; descent is negative

  /// A line laid out at one size: glyph indices with their pen positions (pixels from the
  /// left of the line box), the baseline's distance from the top, the line's width.
  struct Placed {
    int glyph;
    int left;     // integer part of the pen position
    float shift;  // its fraction, for subpixel rendering
  };
  struct Layout {
    std::vector<Placed> glyphs;
    float scale = 0.0f;
    int baseline = 0;
    int width = 0;
  };

  // Both textWidth() and drawText() go through here, so they agree. The line is shifted
  // right when a glyph's ink would start left of the box (negative left side bearing), and
  // its width covers both the advances and the ink.
  Layout layout(const std::string& text, float pixel_height) const {
    Layout l;
    if (!(pixel_height > 0.0f) || !std::isfinite(pixel_height)) return l;
    l.scale = stbtt_ScaleForPixelHeight(&info, pixel_height);
    l.baseline = static_cast<int>(std::lround(ascent * l.scale));
    float pen = 0.0f;
    int previous = 0;
    int ink_left = 0, ink_right = 0;
    for (const int cp : decodeUtf8(text)) {
      const int glyph = stbtt_FindGlyphIndex(&info, cp);
      if (glyph == 0) continue;  // the font lacks it
      if (previous != 0)
        pen += l.scale * static_cast<float>(stbtt_GetGlyphKernAdvance(&info, previous, glyph));
      const int left = static_cast<int>(std::floor(pen));
      const float shift = pen - static_cast<float>(left);
      int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      stbtt_GetGlyphBitmapBoxSubpixel(&info, glyph, l.scale, l.scale, shift, 0.0f, &x0, &y0, &x1,
                                      &y1);
      if (x1 > x0 && y1 > y0) {
        ink_left = std::min(ink_left, left + x0);
        ink_right = std::max(ink_right, left + x1);
      }
      l.glyphs.push_back({glyph, left, shift});
      int advance = 0, bearing = 0;
      stbtt_GetGlyphHMetrics(&info, glyph, &advance, &bearing);
      pen += l.scale * static_cast<float>(advance);
      previous = glyph;
    }
    const int offset = -ink_left;  // >= 0
    for (Placed& g : l.glyphs) g.left += offset;
    l.width = offset + std::max(ink_right, static_cast<int>(std::ceil(pen)));
    return l;
  }
};

TextPainter::TextPainter(const fs::path& ttf_file) {
  auto font = std::make_unique<Font>();
  font->data = readBinaryFile(ttf_file);
  const auto* bytes = reinterpret_cast<const unsigned char*>(font->data.data());
  const std::size_t size = font->data.size();
  // stb_truetype trusts its input; check at least that the table directory lies inside the file.
  bool ok = size >= 12 && stbtt_GetFontOffsetForIndex(bytes, 0) == 0;
  if (ok) {
    const std::size_t tables = (std::size_t{bytes[4]} << 8) | bytes[5];
    ok = 12 + 16 * tables <= size;
    for (std::size_t t = 0; ok && t < tables; ++t) {
      const unsigned char* entry = bytes + 12 + 16 * t;
      ok = std::uint64_t{readU32(entry + 8)} + readU32(entry + 12) <= size;
    }
  }
  if (!ok || stbtt_InitFont(&font->info, bytes, 0) == 0)
    throw InputError(ttf_file.string(), "", "expected a TrueType font (.ttf)");
  int line_gap = 0;
  stbtt_GetFontVMetrics(&font->info, &font->ascent, &font->descent, &line_gap);
  if (font->ascent - font->descent <= 0)
    throw InputError(ttf_file.string(), "hhea",
                     "expected ascent above descent, got " + std::to_string(font->ascent) +
                         " and " + std::to_string(font->descent));
  font_ = font.release();
}

TextPainter::~TextPainter() { delete font_; }

const TextPainter* TextPainter::standard() {
  // Built once (thread-safe static initialisation) and never destroyed, so that pictures
  // made during static destruction still find it.
  static const TextPainter* const painter = []() -> const TextPainter* {
    const char* env = std::getenv("MBM_FONT");
    const fs::path file = env && *env ? fs::path(env) : fs::path(kStandardFont);
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      warn(file.string() +
           ": font file missing (install fonts-dejavu-core or set MBM_FONT); "
           "pictures are made without text");
      return nullptr;
    }
    try {
      return new TextPainter(file);
    } catch (const InputError& e) {
      warn(std::string(e.what()) + "; pictures are made without text");
      return nullptr;
    }
  }();
  return painter;
}

int TextPainter::textWidth(const std::string& text, float pixel_height) const {
  return font_->layout(text, pixel_height).width;
}

void TextPainter::drawText(Image& dst, int x, int y, const std::string& text, float pixel_height,
                           Rgba8 colour) const {
  checkConsistent(dst);
  if (dst.empty() || colour[3] == 0) return;
  const Font::Layout l = font_->layout(text, pixel_height);
  std::vector<unsigned char> coverage;  // per call: concurrent calls share nothing mutable
  for (const Font::Placed& g : l.glyphs) {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetGlyphBitmapBoxSubpixel(&font_->info, g.glyph, l.scale, l.scale, g.shift, 0.0f, &x0,
                                    &y0, &x1, &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w <= 0 || h <= 0) continue;  // a space
    const long long gx = static_cast<long long>(x) + g.left + x0;
    const long long gy = static_cast<long long>(y) + l.baseline + y0;
    const Span xs = clipSpan(gx, w, dst.width);
    const Span ys = clipSpan(gy, h, dst.height);
    if (xs.empty() || ys.empty()) continue;
    coverage.assign(static_cast<std::size_t>(w) * h, 0);
    stbtt_MakeGlyphBitmapSubpixel(&font_->info, coverage.data(), w, h, w, l.scale, l.scale, g.shift,
                                  0.0f, g.glyph);
    for (int py = ys.lo; py < ys.hi; ++py) {
      const unsigned char* row = coverage.data() + static_cast<std::size_t>(py - gy) * w;
      for (int px = xs.lo; px < xs.hi; ++px) {
        const int a = (row[px - gx] * colour[3] + 127) / 255;
        blendPixel(dst.at(px, py), colour, a);
      }
    }
  }
}

}  // namespace mbm
