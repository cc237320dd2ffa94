#include "fapkit/pictures/image.hpp"

#include <fmt/format.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <climits>
#include <memory>
#include <optional>
#include <utility>

#include "core/file_kind_registry.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"

namespace fapkit {
namespace {

enum class Container { png, jpeg };

constexpr std::string_view png_signature{"\x89PNG\r\n\x1a\n", 8};
constexpr std::string_view jpeg_signature{"\xFF\xD8\xFF", 3};

constexpr std::string_view image_extensions[] = {".png", ".jpg", ".jpeg"};
constexpr FileKind image_kind{"image", FileFamily::image, 0, "an image (PNG or JPEG)", image_extensions};

// PNG and JPEG only: stb_image would also take BMP, GIF, PSD, TGA, HDR, PIC and PNM, which
// nothing here promises to read.
Container container_of(std::string_view bytes, const std::string& name) {
  if (bytes.empty()) throw ParseError({name}, "empty file: expected a PNG or JPEG image");
  if (bytes.substr(0, png_signature.size()) == png_signature) return Container::png;
  if (bytes.starts_with(jpeg_signature)) return Container::jpeg;
  throw ParseError({name}, "not a PNG or JPEG image (its first bytes are neither signature)");
}

std::uint32_t big_endian(std::string_view bytes, std::size_t at, int count) {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i) value = value << 8 | std::uint8_t(bytes[at + std::size_t(i)]);
  return value;
}

// What the container says before decoding: the size, and whether the data reaches its end (stb_image
// decodes a JPEG whose data stops early as if the rest were zeros, and a PNG without its IEND).
struct Header {
  std::optional<std::pair<std::uint32_t, std::uint32_t>> size;  // width, height
  bool complete = true;
};

// The PNG's first chunk is IHDR: width and height at bytes 16..23. Complete when the chunks
// (length, type, data, CRC) reach IEND within the data.
Header png_header(std::string_view bytes) {
  Header header;
  if (bytes.size() >= 24 && bytes.substr(12, 4) == "IHDR") header.size = {{big_endian(bytes, 16, 4), big_endian(bytes, 20, 4)}};
  header.complete = false;
  for (std::size_t i = png_signature.size(); i + 12 <= bytes.size();) {
    const std::size_t length = big_endian(bytes, i, 4);
    if (bytes.substr(i + 4, 4) == "IEND") {
      header.complete = true;
      break;
    }
    if (length > bytes.size() - i - 12) break;
    i += 12 + length;
  }
  return header;
}

// Walks a JPEG's marker segments and the entropy-coded data after each start-of-scan: the first
// frame header (SOFn) gives the size; the walk is complete at the end-of-image marker. Where the
// structure is damaged (no marker where one must be), the walk stops and the decoder names it.
Header jpeg_header(std::string_view bytes) {
  Header header;
  auto at = [&](std::size_t i) { return std::uint8_t(bytes[i]); };
  const std::size_t n = bytes.size();
  std::size_t i = 2;  // past the start-of-image marker
  header.complete = false;
  for (;;) {
    if (i >= n) return header;
    if (at(i) != 0xFF) {
      header.complete = true;  // damaged: left to the decoder
      return header;
    }
    while (i < n && at(i) == 0xFF) ++i;  // fill bytes
    if (i >= n) return header;
    const std::uint8_t marker = at(i++);
    if (marker == 0xD9) {
      header.complete = true;
      return header;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length: TEM, RSTn
    if (i + 2 > n) return header;
    const std::size_t length = big_endian(bytes, i, 2);
    if (length < 2) {
      header.complete = true;
      return header;
    }
    if (length > n - i) return header;
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame && !header.size && length >= 7) header.size = {{big_endian(bytes, i + 5, 2), big_endian(bytes, i + 3, 2)}};
    i += length;
    if (marker != 0xDA) continue;
    // Entropy-coded data: a 0xFF is followed by 0x00 (a stuffed byte) or a restart marker, or
    // else begins the next marker.
    for (;; ++i) {
      if (i + 1 >= n) return header;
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

bool well_formed(const Image& image) {
  return image.width >= 1 && image.height >= 1 && image.channels >= 1 && image.channels <= 4 &&
         image.pixels.size() == std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels);
}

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
  const Header header = container == Container::png ? png_header(bytes) : jpeg_header(bytes);
  if (header.size) {
    const auto [w, h] = *header.size;
    if (w == 0 || h == 0) throw ParseError({name}, fmt::format("{} image of zero size ({}x{})", format, w, h));
    if (std::uint64_t(w) * h > options.max_pixels)
      throw ParseError({name}, fmt::format("{} image of {}x{} pixels: more than the {} pixels allowed", format, w, h,
                                           options.max_pixels));
  }
  if (!header.complete)
    throw ParseError({name}, container == Container::png ? "truncated PNG: the data ends before the IEND chunk"
                                                         : "truncated JPEG: the data ends before the end-of-image marker");
  if (!header.size) throw ParseError({name}, fmt::format("damaged {} header: no image size", format));
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  int width = 0, height = 0, channels = 0;
  std::unique_ptr<stbi_uc, StbFree> decoded(stbi_load_from_memory(data, int(bytes.size()), &width, &height, &channels, 0));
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
  if (!well_formed(image))
    throw InvalidArgument({}, fmt::format("cannot write an image of {}x{} pixels, {} channels and {} bytes as PNG",
                                          image.width, image.height, image.channels, image.pixels.size()));
  std::string bytes;
  if (!stbi_write_png_to_func(append_bytes, &bytes, image.width, image.height, image.channels, image.pixels.data(),
                              image.width * image.channels))
    throw InvalidArgument({}, "the PNG encoder failed");
  return bytes;
}

void write_png(const Image& image, const std::string& path) { write_file_atomic(path, encode_png(image)); }

namespace detail {

extern "C" void fapkit_register_image_file_kinds(FileKindRegistry& registry) {
  registry.add(image_kind, [](const FileHead& head) {
    return std::max(signature_at(head, 0, png_signature), signature_at(head, 0, jpeg_signature),
                    [](const Sniffed& a, const Sniffed& b) { return a.evidence < b.evidence; });
  });
}

}  // namespace detail

}  // namespace fapkit
