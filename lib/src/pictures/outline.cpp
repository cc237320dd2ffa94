#include "pictures/outline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fapkit::detail {
namespace {

constexpr double pi = 3.14159265358979323846;

// Monotone-chain convex hull, counter-clockwise (in a y-up frame).
std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (Vec2 p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

std::vector<Vec2> padded_outline(const std::vector<Vec2>& points, double radius) {
  constexpr int steps = 16;
  std::vector<Vec2> discs;
  for (Vec2 p : points)
    for (int i = 0; i < steps; ++i) {
      const double t = 2 * pi * i / steps;
      discs.push_back({p.x + radius * std::cos(t), p.y + radius * std::sin(t)});
    }
  return convex_hull(std::move(discs));
}

Rgb region_colour(int number) {
  const double hue = std::fmod((number - 1) * 7.0 / 16.0, 1.0) * 6.0, s = 0.72, l = 0.40;
  const double c = (1 - std::abs(2 * l - 1)) * s, x = c * (1 - std::abs(std::fmod(hue, 2.0) - 1)), m = l - c / 2;
  double r = 0, g = 0, b = 0;
  switch (int(hue)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  auto byte = [&](double v) { return static_cast<unsigned char>(std::lround((v + m) * 255)); };
  return {byte(r), byte(g), byte(b)};
}

std::string hex(Rgb colour) { return fmt::format("#{:02x}{:02x}{:02x}", colour.r, colour.g, colour.b); }

}  // namespace fapkit::detail
