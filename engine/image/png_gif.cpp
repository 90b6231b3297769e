// Image files: PNG through libpng's simplified API, animated GIF through giflib 5.2's
// sequential writer. Both are encoded in memory, then written with writeFileAtomic.
#include <mbm/error.h>
#include <mbm/image.h>
#include <mbm/paths.h>

#include <gif_lib.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <memory>
#include <mutex>
#include <vector>

namespace mbm {

namespace fs = std::filesystem;

namespace {

// Larger pictures are refused rather than attempted: they would not fit in memory anyway, and
// giflib's quantiser counts pixels in an int.
constexpr long long kMaxPixels = 1LL << 28;

std::string sizeText(long long w, long long h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

void checkConsistent(const Image& image) {
  MBM_ASSERT(image.empty() ||
             image.pixels.size() == static_cast<std::size_t>(image.width) * image.height * 4);
}

std::string encodePngNamed(const Image& image, const std::string& file) {
  checkConsistent(image);
  if (image.empty() || static_cast<long long>(image.width) * image.height > kMaxPixels)
    throw InputError(file, "",
                     "cannot encode a " + sizeText(image.width, image.height) +
                         " picture as PNG (expected 1 to 2^28 pixels)");
  png_image png{};  // zeroed, as the simplified API requires
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  // Opaque pictures (all that the renderer makes) are written as RGB: a quarter less to
  // compress, and smaller files.
  bool opaque = true;
  for (std::size_t i = 3; i < image.pixels.size() && opaque; i += 4) opaque = image.pixels[i] == 255;
  std::vector<std::uint8_t> rgb;
  if (opaque) {
    rgb.resize(image.pixels.size() / 4 * 3);
    for (std::size_t i = 0, j = 0; i < image.pixels.size(); i += 4, j += 3)
      std::copy_n(image.pixels.data() + i, 3, rgb.data() + j);
  }
  png.format = opaque ? PNG_FORMAT_RGB : PNG_FORMAT_RGBA;
  png.flags = 0;  // default zlib level and filters: fixed, so the same pixels give the same bytes
  const void* pixels = opaque ? static_cast<const void*>(rgb.data()) : image.pixels.data();
  png_alloc_size_t size = PNG_IMAGE_PNG_SIZE_MAX(png);
  std::string out(size, '\0');
  for (int attempt = 0; attempt < 2; ++attempt) {
    const png_alloc_size_t capacity = size;
    if (png_image_write_to_memory(&png, out.data(), &size, 0, pixels, 0, nullptr)) {
      png_image_free(&png);
      out.resize(size);
      return out;
    }
    png_image_free(&png);
    if (size <= capacity) break;  // a real error, not a short buffer
    out.assign(size, '\0');
    png.opaque = nullptr;
    png.warning_or_error = 0;
  }
  throw InputError(file, "", std::string("cannot encode PNG: ") + png.message);
}

// --- GIF -------------------------------------------------------------------------------------

// GifQuantizeBuffer keeps its sort axis in a file-static variable (giflib 5.2 quantize.c), so
// two threads must not quantise at the same time.
std::mutex g_quantize_mutex;

struct GifSink {
  std::string bytes;
  bool failed = false;
};

// Called from C: must not throw.
int appendToSink(GifFileType* gif, const GifByteType* data, int length) noexcept {
  auto* sink = static_cast<GifSink*>(gif->UserData);
  try {
    sink->bytes.append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(length));
    return length;
  } catch (...) {
    sink->failed = true;
    return 0;
  }
}

struct GifCloser {
  void operator()(GifFileType* gif) const {
    int error = 0;
    EGifCloseFile(gif, &error);
  }
};
struct ColorMapFree {
  void operator()(ColorMapObject* map) const { GifFreeMapObject(map); }
};

[[noreturn]] void gifFailed(const std::string& file, int code) {
  const char* text = GifErrorString(code);
  throw InputError(file, "",
                   std::string("cannot encode GIF: ") +
                       (text ? std::string(text) : "giflib error " + std::to_string(code)));
}

}  // namespace

std::string encodePng(const Image& image) { return encodePngNamed(image, ""); }

void savePng(const Image& image, const fs::path& file) {
  writeFileAtomic(file, encodePngNamed(image, file.string()));
}

Image loadPng(const fs::path& file) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, file.string().c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(file.string(), "", "cannot read PNG: " + message);
  }
  if (static_cast<long long>(png.width) * png.height > kMaxPixels) {
    png_image_free(&png);
    throw InputError(file.string(), "",
                     "expected at most 2^28 pixels, got " + sizeText(png.width, png.height));
  }
  png.format = PNG_FORMAT_RGBA;
  // A 16-bit file without gAMA/sRGB is taken as sRGB (as viewers do), not as linear light.
  png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(file.string(), "", "cannot read PNG: " + message);
  }
  png_image_free(&png);
  return image;
}

void saveGif(const std::vector<Image>& frames, int delay_ms, const fs::path& file) {
  const std::string name = file.string();
  if (frames.empty()) throw InputError(name, "", "expected at least one frame, got none");
  const int width = frames[0].width, height = frames[0].height;
  if (frames[0].empty() || width > 65535 || height > 65535 ||
      static_cast<long long>(width) * height > kMaxPixels)
    throw InputError(name, "frames[0]",
                     "expected 1x1 to 65535x65535 pixels, got " + sizeText(width, height));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    checkConsistent(frames[i]);
    if (frames[i].width != width || frames[i].height != height)
      throw InputError(name, "frames[" + std::to_string(i) + "]",
                       "expected " + sizeText(width, height) + " like frames[0], got " +
                           sizeText(frames[i].width, frames[i].height));
  }
  const auto fail = [&name](int code) { gifFailed(name, code); };

  GifSink sink;
  int error = 0;
  std::unique_ptr<GifFileType, GifCloser> gif(EGifOpen(&sink, appendToSink, &error));
  if (!gif) fail(error);
  EGifSetGifVersion(gif.get(), true);  // the sequential writer would otherwise stamp GIF87a
  if (EGifPutScreenDesc(gif.get(), width, height, 8, 0, nullptr) == GIF_ERROR) fail(gif->Error);

  // Loop forever: the Netscape 2.0 application extension, loop count 0.
  static const char kNetscape[] = "NETSCAPE2.0";
  const GifByteType loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif.get(), APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif.get(), 11, kNetscape) == GIF_ERROR ||
      EGifPutExtensionBlock(gif.get(), 3, loop) == GIF_ERROR ||
      EGifPutExtensionTrailer(gif.get()) == GIF_ERROR)
    fail(gif->Error);

  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.UserInputFlag = false;
  // Centiseconds; browsers show delays under 2 as 10.
  gcb.DelayTime = std::clamp(delay_ms / 10, 2, 65535);
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType gcb_bytes[4];
  const int gcb_length = static_cast<int>(EGifGCBToExtension(&gcb, gcb_bytes));

  const std::size_t count = static_cast<std::size_t>(width) * height;
  std::vector<GifByteType> red(count), green(count), blue(count), indices(count);
  for (const Image& frame : frames) {
    for (std::size_t i = 0; i < count; ++i) {  // alpha is dropped: GIF frames are opaque here
      red[i] = frame.pixels[i * 4];
      green[i] = frame.pixels[i * 4 + 1];
      blue[i] = frame.pixels[i * 4 + 2];
    }
    std::array<GifColorType, 256> palette{};
    int colours = 256;
    {
      std::lock_guard<std::mutex> lock(g_quantize_mutex);
      if (GifQuantizeBuffer(static_cast<unsigned>(width), static_cast<unsigned>(height), &colours,
                            red.data(), green.data(), blue.data(), indices.data(),
                            palette.data()) == GIF_ERROR)
        throw InputError(name, "",
                         "cannot encode GIF: colour quantisation failed (out of memory?)");
    }
    // The quantiser's table holds its 5-bit bins' colours, truncated (white comes out 248):
    // keep its partition but give each entry the mean of the pixels mapped to it.
    std::array<std::array<std::uint64_t, 4>, 256> sums{};
    for (std::size_t i = 0; i < count; ++i) {
      auto& s = sums[indices[i]];
      s[0] += red[i], s[1] += green[i], s[2] += blue[i], s[3] += 1;
    }
    for (std::size_t k = 0; k < sums.size(); ++k) {
      const std::uint64_t n = sums[k][3];
      if (n == 0) continue;
      palette[k].Red = static_cast<GifByteType>((sums[k][0] + n / 2) / n);
      palette[k].Green = static_cast<GifByteType>((sums[k][1] + n / 2) / n);
      palette[k].Blue = static_cast<GifByteType>((sums[k][2] + n / 2) / n);
    }
    // The quantiser reports how many colours it used; a colour table must be a power of two
    // long (at least 2), and the entries past `colours` are zero.
    int table = 2;
    while (table < colours) table *= 2;
    std::unique_ptr<ColorMapObject, ColorMapFree> map(GifMakeMapObject(table, palette.data()));
    if (!map) fail(E_GIF_ERR_NOT_ENOUGH_MEM);

    if (EGifPutExtension(gif.get(), GRAPHICS_EXT_FUNC_CODE, gcb_length, gcb_bytes) == GIF_ERROR ||
        EGifPutImageDesc(gif.get(), 0, 0, width, height, false, map.get()) == GIF_ERROR)
      fail(gif->Error);
    for (int y = 0; y < height; ++y) {
      if (EGifPutLine(gif.get(), indices.data() + static_cast<std::size_t>(y) * width, width) ==
          GIF_ERROR)
        fail(gif->Error);
    }
  }
  // Closing writes the trailer; giflib frees the handle whatever the outcome.
  if (EGifCloseFile(gif.release(), &error) == GIF_ERROR) fail(error);
  if (sink.failed) throw InputError(name, "", "cannot encode GIF: out of memory");
  writeFileAtomic(file, sink.bytes);
}

}  // namespace mbm
