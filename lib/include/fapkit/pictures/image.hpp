#pragma once
// Raster images: 8 bits per channel, rows top to bottom, channels interleaved. Read from PNG or
// JPEG and written as PNG with stb_image / stb_image_write (Debian's libstb). Pixel (x, y) has
// its centre at the coordinates (x, y): x to the right, y down, as image landmark files count.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fapkit {

struct Image {
  int width = 0, height = 0;
  int channels = 0;  // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  std::vector<std::uint8_t> pixels;  // width * height * channels

  std::uint8_t* at(int x, int y) { return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels); }
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels);
  }
  bool has_alpha() const { return channels == 2 || channels == 4; }

  friend bool operator==(const Image&, const Image&) = default;
};

// Whether size, channels (1..4) and the number of bytes agree, as the writers require.
bool well_formed(const Image& image);

// An image of one colour (every channel `value`). Throws InvalidArgument for a size below 1 or
// channels outside 1..4.
Image blank_image(int width, int height, int channels, std::uint8_t value = 0);
// The same picture with colour channels: grey becomes RGB (grey + alpha RGBA); RGB(A) unchanged.
Image to_colour(const Image& image);

struct ImageReadOptions {
  // Images with more pixels are refused before they are decoded (the header is read first), so
  // that a small file claiming a huge size costs nothing. 64 Mi pixels: 8192 x 8192.
  std::size_t max_pixels = std::size_t(1) << 26;
};

// Decodes a PNG or JPEG held in memory; `name` names it in messages. Other formats, damaged or
// truncated data (a JPEG must reach its end-of-image marker), a zero or too large size: ParseError.
Image decode_image(std::string_view bytes, const std::string& name, const ImageReadOptions& options = {});
// Reads and decodes a file ("-" = standard input). Throws IoError or ParseError.
Image read_image(const std::string& path, const ImageReadOptions& options = {});

// The image as a PNG file's bytes. Throws InvalidArgument for an empty or inconsistent image.
std::string encode_png(const Image& image);
// Writes a PNG whole or not at all (core/io.hpp); "-" = standard output.
void write_png(const Image& image, const std::string& path);

}  // namespace fapkit
