#include "fapkit/pictures/image.hpp"

#include <fmt/format.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include <climits>
#include <memory>

#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"

namespace fapkit {
namespace {

enum class Container { png, jpeg };

constexpr std::string_view png_signature{"\x89PNG\r\n\x1a\n", 8};

// PNG and JPEG only: stb_image would also take BMP, GIF, PSD, TGA, HDR, PIC and PNM, which
// nothing here promises to read.
Container container_of(std::string_view bytes, const std::string& name) {
  if (bytes.empty()) throw ParseError({name}, "empty file: expected a PNG or JPEG image");
  if (bytes.substr(0, png_signature.size()) == png_signature) return Container::png;
  if (bytes.size() >= 3 && std::uint8_t(bytes[0]) == 0xFF && std::uint8_t(bytes[1]) == 0xD8 && std::uint8_t(bytes[2]) == 0xFF)
    return Container::jpeg;
  throw ParseError({name}, "not a PNG or JPEG image (its first bytes are neither signature)");
}

// stb_image decodes a JPEG whose data stops early as if the rest were zeros; a complete one
// reaches its end-of-image marker. Walks the marker segments and the entropy-coded data after
// each start-of-scan. False only where the data ends first: damaged structure is left to the
// decoder, which names it.
bool jpeg_reaches_end(std::string_view bytes) {
  auto at = [&](std::size_t i) { return std::uint8_t(bytes[i]); };
  const std::size_t n = bytes.size();
  std::size_t i = 2;  // past the start-of-image marker
  for (;;) {
    if (i >= n) return false;
    if (at(i) != 0xFF) return true;  // not at a marker: the decoder will say what is wrong
    while (i < n && at(i) == 0xFF) ++i;  // fill bytes
    if (i >= n) return false;
    const std::uint8_t marker = at(i++);
    if (marker == 0xD9) return true;                                   // end of image
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length: TEM, RSTn
    if (i + 2 > n) return false;
    const std::size_t length = std::size_t(at(i)) << 8 | at(i + 1);
    if (length < 2) return true;
    if (length > n - i) return false;
    i += length;
    if (marker != 0xDA) continue;
    // Entropy-coded data: a 0xFF is followed by 0x00 (a stuffed byte) or a restart marker, or
    // else begins the next marker.
    for (;; ++i) {
      if (i + 1 >= n) return false;
      if (at(i) == 0xFF && at(i + 1) != 0x00 && !(at(i + 1) >= 0xD0 && at(i + 1) <= 0xD7)) break;
    }
  }
}

struct StbFree {
  void operator()(stbi_uc* data) const { stbi_image_free(data); }
};

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
}

}  // namespace

Image blank_image(int width, int height, int channels, std::uint8_t value) {
  if (width < 1 || height < 1 || channels < 1 || channels > 4)
    throw InvalidArgument({}, fmt::format("no image of {}x{} pixels with {} channels", width, height, channels));
  return {width, height, channels, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * std::size_t(channels), value)};
}

Image to_colour(const Image& image) {
  if (image.channels >= 3) return image;
  Image out{image.width, image.height, image.channels + 2, {}};
  out.pixels.reserve(image.pixels.size() / std::size_t(image.channels) * std::size_t(out.channels));
  for (std::size_t i = 0; i < image.pixels.size(); i += std::size_t(image.channels)) {
    out.pixels.insert(out.pixels.end(), 3, image.pixels[i]);
    if (image.channels == 2) out.pixels.push_back(image.pixels[i + 1]);
  }
  return out;
}

Image decode_image(std::string_view bytes, const std::string& name, const ImageReadOptions& options) {
  const Container container = container_of(bytes, name);
  const char* format = container == Container::png ? "PNG" : "JPEG";
  if (bytes.size() > std::size_t(INT_MAX)) throw ParseError({name}, fmt::format("{} file over 2 GiB", format));
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = int(bytes.size());
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(data, length, &width, &height, &channels))
    throw ParseError({name}, fmt::format("unreadable {} header ({})", format, stbi_failure_reason()));
  if (width <= 0 || height <= 0) throw ParseError({name}, fmt::format("{} image of zero size ({}x{})", format, width, height));
  if (std::size_t(width) * std::size_t(height) > options.max_pixels)
    throw ParseError({name}, fmt::format("{} image of {}x{} pixels: more than the {} pixels allowed", format, width, height,
                                         options.max_pixels));
  if (container == Container::jpeg && !jpeg_reaches_end(bytes))
    throw ParseError({name}, "truncated JPEG: the data ends before the end-of-image marker");
  std::unique_ptr<stbi_uc, StbFree> decoded(stbi_load_from_memory(data, length, &width, &height, &channels, 0));
  if (!decoded)
    throw ParseError({name}, fmt::format("damaged or truncated {} data ({})", format, stbi_failure_reason()));
  if (channels < 1 || channels > 4) throw ParseError({name}, fmt::format("{} image with {} channels", format, channels));
  Image image{width, height, channels, {}};
  image.pixels.assign(decoded.get(), decoded.get() + std::size_t(width) * std::size_t(height) * std::size_t(channels));
  return image;
}

Image read_image(const std::string& path, const ImageReadOptions& options) {
  return decode_image(read_file(path), path, options);
}

std::string encode_png(const Image& image) {
  if (image.width < 1 || image.height < 1 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels))
    throw InvalidArgument({}, fmt::format("cannot write an image of {}x{} pixels, {} channels and {} bytes as PNG",
                                          image.width, image.height, image.channels, image.pixels.size()));
  std::string bytes;
  if (!stbi_write_png_to_func(append_bytes, &bytes, image.width, image.height, image.channels, image.pixels.data(),
                              image.width * image.channels))
    throw InvalidArgument({}, "the PNG encoder failed");
  return bytes;
}

void write_png(const Image& image, const std::string& path) { write_file_atomic(path, encode_png(image)); }

}  // namespace fapkit
