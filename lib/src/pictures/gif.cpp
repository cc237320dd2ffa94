#include "fapkit/pictures/gif.hpp"

#include <fmt/format.h>
#include <gif_lib.h>

#include <array>
#include <climits>
#include <exception>
#include <new>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"

namespace fapkit {
namespace {

constexpr int max_side = 65535;  // GIF sizes and delays are 16-bit

struct ColourMapFree {
  void operator()(ColorMapObject* map) const { GifFreeMapObject(map); }
};

// The frame as three colour planes: grey repeated, alpha composited over white.
struct Planes {
  std::vector<GifByteType> red, green, blue;
};

Planes colour_planes(const Image& frame) {
  const std::size_t count = std::size_t(frame.width) * std::size_t(frame.height);
  const auto channels = std::size_t(frame.channels);
  Planes planes{std::vector<GifByteType>(count), std::vector<GifByteType>(count), std::vector<GifByteType>(count)};
  const std::array<std::vector<GifByteType>*, 3> out{&planes.red, &planes.green, &planes.blue};
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* pixel = frame.pixels.data() + i * channels;
    const int alpha = frame.has_alpha() ? pixel[channels - 1] : 255;
    for (std::size_t c = 0; c < 3; ++c) {
      const int value = pixel[channels >= 3 ? c : 0];
      (*out[c])[i] = GifByteType((value * alpha + 255 * (255 - alpha) + 127) / 255);
    }
  }
  return planes;
}

// giflib's palette entries are the means of the 5-bit cells in each median-cut box, which darkens
// every colour by up to 7 levels; the mean of the pixels each entry stands for does not.
void refine_palette(const Planes& planes, const std::vector<GifByteType>& indices, std::span<GifColorType> palette) {
  std::vector<std::array<std::uint64_t, 4>> sums(palette.size());  // red, green, blue, count
  for (std::size_t i = 0; i < indices.size(); ++i) {
    auto& sum = sums[indices[i]];
    sum[0] += planes.red[i], sum[1] += planes.green[i], sum[2] += planes.blue[i], ++sum[3];
  }
  for (std::size_t k = 0; k < palette.size(); ++k) {
    const auto& sum = sums[k];
    if (sum[3] == 0) continue;
    auto mean = [&](std::size_t c) { return GifByteType((sum[c] + sum[3] / 2) / sum[3]); };
    palette[k] = {mean(0), mean(1), mean(2)};
  }
}

// Each pixel to its nearest palette entry (giflib gives each the entry of its median-cut box,
// which need not be the nearest), one search per distinct colour.
void remap_nearest(const Planes& planes, std::vector<GifByteType>& indices, std::span<const GifColorType> palette) {
  std::unordered_map<std::uint32_t, GifByteType> nearest;
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const int r = planes.red[i], g = planes.green[i], b = planes.blue[i];
    const auto key = std::uint32_t(r << 16 | g << 8 | b);
    auto [at, added] = nearest.try_emplace(key, indices[i]);
    if (added) {
      int best = INT_MAX;
      for (std::size_t k = 0; k < palette.size(); ++k) {
        const int dr = r - palette[k].Red, dg = g - palette[k].Green, db = b - palette[k].Blue;
        const int d = dr * dr + dg * dg + db * db;
        if (d < best) best = d, at->second = GifByteType(k);
      }
    }
    indices[i] = at->second;
  }
}

}  // namespace

// The giflib file being written into `bytes` through the output callback.
struct GifEncoder::State {
  GifFileType* gif = nullptr;
  std::string bytes;
  std::exception_ptr failure;  // thrown by the callback (no memory), kept from unwinding through C
  int width = 0, height = 0;

  State(int width_, int height_) : width(width_), height(height_) {
    int error = 0;
    gif = EGifOpen(this, append, &error);
    if (!gif) throw IoError({}, fmt::format("GIF encoder (giflib): {}", GifErrorString(error)));
  }
  ~State() {
    int error = 0;
    if (gif) EGifCloseFile(gif, &error);
  }
  State(const State&) = delete;
  State& operator=(const State&) = delete;

  static int append(GifFileType* file, const GifByteType* data, int size) {
    auto& state = *static_cast<State*>(file->UserData);
    try {
      state.bytes.append(reinterpret_cast<const char*>(data), std::size_t(size));
      return size;
    } catch (...) {
      state.failure = std::current_exception();
      return 0;
    }
  }

  void check(int result, std::string_view what) const {
    if (failure) std::rethrow_exception(failure);
    if (result == GIF_ERROR) throw IoError({}, fmt::format("GIF encoder (giflib) failed {}: {}", what, GifErrorString(gif->Error)));
  }
};

GifEncoder::GifEncoder(GifOptions options) : options_(options) {
  if (options.delay < 0 || options.delay > max_side)
    throw InvalidArgument({}, fmt::format("GIF frame delay of {} centiseconds: expected 0 to {}", options.delay, max_side));
}

GifEncoder::~GifEncoder() = default;
GifEncoder::GifEncoder(GifEncoder&&) noexcept = default;
GifEncoder& GifEncoder::operator=(GifEncoder&&) noexcept = default;

void GifEncoder::add(const Image& frame) {
  if (!well_formed(frame))
    throw InvalidArgument({}, fmt::format("cannot write an image of {}x{} pixels, {} channels and {} bytes as a GIF frame",
                                          frame.width, frame.height, frame.channels, frame.pixels.size()));
  if (frame.width > max_side || frame.height > max_side || std::size_t(frame.width) * std::size_t(frame.height) > INT_MAX)
    throw InvalidArgument({}, fmt::format("a GIF frame of {}x{} pixels: at most {} on a side and {} pixels", frame.width,
                                          frame.height, max_side, INT_MAX));
  if (state_ && (frame.width != state_->width || frame.height != state_->height))
    throw InvalidArgument({}, fmt::format("GIF frame {} is {}x{} pixels, the first {}x{}: all frames must have the same size",
                                          frames_ + 1, frame.width, frame.height, state_->width, state_->height));
  const Planes planes = colour_planes(frame);
  std::vector<GifByteType> indices(planes.red.size());
  std::array<GifColorType, 256> palette{};
  int colours = int(palette.size());
  // giflib 5.2 takes the planes as non-const; it only reads them.
  if (GifQuantizeBuffer(unsigned(frame.width), unsigned(frame.height), &colours, const_cast<GifByteType*>(planes.red.data()),
                        const_cast<GifByteType*>(planes.green.data()), const_cast<GifByteType*>(planes.blue.data()),
                        indices.data(), palette.data()) == GIF_ERROR)
    throw std::bad_alloc();
  const std::span<GifColorType> used(palette.data(), std::size_t(1) << GifBitSize(colours));
  refine_palette(planes, indices, used);
  remap_nearest(planes, indices, used);
  refine_palette(planes, indices, used);
  const std::unique_ptr<ColorMapObject, ColourMapFree> map(GifMakeMapObject(int(used.size()), used.data()));
  if (!map) throw std::bad_alloc();

  try {
    if (!state_) {
      auto state = std::make_unique<State>(frame.width, frame.height);
      EGifSetGifVersion(state->gif, true);
      state->check(EGifPutScreenDesc(state->gif, frame.width, frame.height, 8, 0, nullptr), "on the screen descriptor");
      if (options_.loop) {
        // NETSCAPE2.0: sub-block 1 holds the loop count, little-endian; 0 = forever.
        const GifByteType loop_forever[3] = {1, 0, 0};
        state->check(EGifPutExtensionLeader(state->gif, APPLICATION_EXT_FUNC_CODE), "on the loop block");
        state->check(EGifPutExtensionBlock(state->gif, 11, "NETSCAPE2.0"), "on the loop block");
        state->check(EGifPutExtensionBlock(state->gif, 3, loop_forever), "on the loop block");
        state->check(EGifPutExtensionTrailer(state->gif), "on the loop block");
      }
      state_ = std::move(state);
    }
    const std::string what = fmt::format("on frame {}", frames_ + 1);
    GraphicsControlBlock control{DISPOSE_DO_NOT, false, options_.delay, NO_TRANSPARENT_COLOR};
    GifByteType extension[4];
    const auto length = int(EGifGCBToExtension(&control, extension));
    state_->check(EGifPutExtension(state_->gif, GRAPHICS_EXT_FUNC_CODE, length, extension), what);
    state_->check(EGifPutImageDesc(state_->gif, 0, 0, frame.width, frame.height, false, map.get()), what);
    state_->check(EGifPutLine(state_->gif, indices.data(), int(indices.size())), what);
  } catch (...) {
    // giflib cannot take a frame back: the encoder starts over.
    state_.reset();
    frames_ = 0;
    throw;
  }
  ++frames_;
}

std::string GifEncoder::finish() {
  if (!state_) throw InvalidArgument({}, "a GIF needs at least one frame");
  const std::unique_ptr<State> state = std::move(state_);
  frames_ = 0;
  int error = 0;
  const int closed = EGifCloseFile(state->gif, &error);  // writes the trailer and frees the file
  state->gif = nullptr;
  if (state->failure) std::rethrow_exception(state->failure);
  if (closed == GIF_ERROR) throw IoError({}, fmt::format("GIF encoder (giflib) failed at the end: {}", GifErrorString(error)));
  return std::move(state->bytes);
}

std::string encode_gif(std::span<const Image> frames, const GifOptions& options) {
  GifEncoder encoder(options);
  for (const Image& frame : frames) encoder.add(frame);
  return encoder.finish();
}

void write_gif(std::span<const Image> frames, const std::string& path, const GifOptions& options) {
  write_file_atomic(path, encode_gif(frames, options));
}

}  // namespace fapkit
