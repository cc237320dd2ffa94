#pragma once
// Frames for the tracker's tests, made in memory from a picture: the picture carried by a
// projective map (zoom, roll, a yaw approximated by foreshortening one side, a shift) onto a
// frame of any size, grey beyond its edges, with the map itself to carry the picture's true
// landmarks along.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/pictures/image.hpp"

namespace fapkit::test {

// A 3x3 projective map of pixels, row major.
struct Projective {
  std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec2 operator()(Vec2 p) const {
    const double w = m[6] * p.x + m[7] * p.y + m[8];
    return {(m[0] * p.x + m[1] * p.y + m[2]) / w, (m[3] * p.x + m[4] * p.y + m[5]) / w};
  }
  Projective then(const Projective& next) const {
    Projective r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double s = 0;
        for (int k = 0; k < 3; ++k) s += next.m[std::size_t(3 * i + k)] * m[std::size_t(3 * k + j)];
        r.m[std::size_t(3 * i + j)] = s;
      }
    return r;
  }
  Projective inverse() const {
    const auto& a = m;
    const double det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
    Projective r;
    r.m = {(a[4] * a[8] - a[5] * a[7]) / det, (a[2] * a[7] - a[1] * a[8]) / det, (a[1] * a[5] - a[2] * a[4]) / det,
           (a[5] * a[6] - a[3] * a[8]) / det, (a[0] * a[8] - a[2] * a[6]) / det, (a[2] * a[3] - a[0] * a[5]) / det,
           (a[3] * a[7] - a[4] * a[6]) / det, (a[1] * a[6] - a[0] * a[7]) / det, (a[0] * a[4] - a[1] * a[3]) / det};
    return r;
  }
};

inline Projective shift(Vec2 d) { return {{1, 0, d.x, 0, 1, d.y, 0, 0, 1}}; }
inline Projective zoom(double s) { return {{s, 0, 0, 0, s, 0, 0, 0, 1}}; }
// Clockwise on screen by `radians` (x right, y down).
inline Projective roll(double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return {{c, -s, 0, s, c, 0, 0, 0, 1}};
}
// A turn about the vertical axis through x = 0, seen from `distance` pixels: x foreshortened by
// cos(yaw) and the side turned away shrunk by perspective.
inline Projective yaw(double radians, double distance) {
  const double c = std::cos(radians), s = std::sin(radians);
  return {{c, 0, 0, 0, 1, 0, s / distance, 0, 1}};
}

// The picture carried by `map` (picture pixels -> frame pixels) onto a width x height frame,
// bilinear, grey (128) where the picture does not reach; the picture's channels.
inline Image project(const Image& picture, const Projective& map, int width, int height) {
  Image frame = blank_image(width, height, picture.channels, 128);
  const Projective back = map.inverse();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Vec2 p = back({double(x), double(y)});
      const int x0 = int(std::floor(p.x)), y0 = int(std::floor(p.y));
      if (x0 < 0 || y0 < 0 || x0 + 1 >= picture.width || y0 + 1 >= picture.height) continue;
      const double fx = p.x - x0, fy = p.y - y0;
      for (int c = 0; c < picture.channels; ++c) {
        const double v = (1 - fy) * ((1 - fx) * picture.at(x0, y0)[c] + fx * picture.at(x0 + 1, y0)[c]) +
                         fy * ((1 - fx) * picture.at(x0, y0 + 1)[c] + fx * picture.at(x0 + 1, y0 + 1)[c]);
        frame.at(x, y)[c] = std::uint8_t(std::lround(v));
      }
    }
  return frame;
}

inline std::vector<Vec2> project(const std::vector<Vec2>& points, const Projective& map) {
  std::vector<Vec2> out;
  for (const Vec2& p : points) out.push_back(map(p));
  return out;
}

}  // namespace fapkit::test
