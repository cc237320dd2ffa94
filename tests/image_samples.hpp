#pragma once
// Images made by the tests themselves (gradients, checkerboards, dots) and the pieces of PNG
// files that damaged-input tests patch.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <string>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/pictures/image.hpp"

namespace fapkit::test {

// Smooth colour gradients: every channel a different linear ramp (alpha, when there is one, a
// ramp too), so that resampling errors show as grey-level differences.
inline Image gradient_image(int width, int height, int channels) {
  Image image = blank_image(width, height, channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        const double t = c % 2 == 0 ? double(x) / (width - 1) : double(y) / (height - 1);
        image.at(x, y)[c] = std::uint8_t(std::lround(255 * (c == 2 ? 1 - t : t)));
      }
  return image;
}

// Smooth waves (periods of 17 to 29 pixels, a phase per channel): detail everywhere that bilinear
// sampling still follows, so that a displacement shows as a difference and a round trip's error
// as a small one.
inline Image wave_image(int width, int height, int channels) {
  constexpr double two_pi = 6.283185307179586;
  Image image = blank_image(width, height, channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c)
        image.at(x, y)[c] = std::uint8_t(std::lround(127.5 + 60 * std::sin(two_pi * x / (23 + 3 * c) + c) +
                                                     60 * std::sin(two_pi * y / (17 + 4 * c) + 2 * c)));
  return image;
}

// Black and white squares of `cell` pixels.
inline Image checkerboard_image(int width, int height, int channels, int cell) {
  Image image = blank_image(width, height, channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) image.at(x, y)[c] = ((x / cell + y / cell) % 2) ? 255 : 0;
  return image;
}

// Grey discs of `radius` pixels (anti-aliased by 4x4 supersampling) on black, one per centre.
inline Image dots_image(int width, int height, const std::vector<Vec2>& centres, double radius) {
  Image image = blank_image(width, height, 1);
  for (Vec2 c : centres)
    for (int y = int(c.y - radius - 1); y <= int(c.y + radius + 1); ++y)
      for (int x = int(c.x - radius - 1); x <= int(c.x + radius + 1); ++x) {
        if (x < 0 || y < 0 || x >= width || y >= height) continue;
        int inside = 0;
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx)
            inside += norm(Vec2{x - 0.375 + 0.25 * sx - c.x, y - 0.375 + 0.25 * sy - c.y}) <= radius;
        image.at(x, y)[0] = std::uint8_t(std::max<int>(image.at(x, y)[0], std::lround(255.0 * inside / 16)));
      }
  return image;
}

// The intensity-weighted centre of the grey pixels within `reach` of `near` (channel 0).
inline Vec2 centroid_near(const Image& image, Vec2 near, double reach) {
  double sum = 0;
  Vec2 weighted;
  for (int y = int(near.y - reach); y <= int(near.y + reach); ++y)
    for (int x = int(near.x - reach); x <= int(near.x + reach); ++x) {
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      const double v = image.at(x, y)[0];
      sum += v, weighted = weighted + v * Vec2{double(x), double(y)};
    }
  return sum > 0 ? (1 / sum) * weighted : near;
}

// A PNG's IHDR width and height are bytes 16..23, big-endian (stb_image does not check CRCs).
inline std::string with_png_size(std::string png, std::uint32_t width, std::uint32_t height) {
  for (int i = 0; i < 4; ++i) {
    png[std::size_t(16 + i)] = char((width >> (24 - 8 * i)) & 0xFF);
    png[std::size_t(20 + i)] = char((height >> (24 - 8 * i)) & 0xFF);
  }
  return png;
}

// The largest difference of a byte between two images of the same layout (256 when their
// layouts differ) and the mean one.
inline int largest_difference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels || a.pixels.size() != b.pixels.size()) return 256;
  int largest = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) largest = std::max(largest, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
  return largest;
}
inline double mean_difference(const Image& a, const Image& b) {
  if (a.pixels.empty() || a.pixels.size() != b.pixels.size()) return 256;
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
  return sum / double(a.pixels.size());
}

}  // namespace fapkit::test
