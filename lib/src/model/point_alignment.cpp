#include "fapkit/model/point_alignment.hpp"

#include <algorithm>
#include <cmath>

namespace fapkit {

PrincipalAxis principal_axis(std::span<const Vec2> points, Vec2 centre) {
  double xx = 0, xy = 0, yy = 0;
  for (Vec2 p : points) {
    const Vec2 d = p - centre;
    xx += d.x * d.x, xy += d.x * d.y, yy += d.y * d.y;
  }
  const double n = static_cast<double>(points.size());
  xx /= n, xy /= n, yy /= n;
  const double half = 0.5 * (xx + yy), gap = std::sqrt(0.25 * (xx - yy) * (xx - yy) + xy * xy);
  const double angle = 0.5 * std::atan2(2 * xy, xx - yy);
  return {{std::cos(angle), std::sin(angle)}, std::sqrt(half + gap), std::sqrt(std::max(0.0, half - gap))};
}

Vec2 centroid(std::span<const Vec2> points) {
  Vec2 sum;
  for (const Vec2& p : points) sum = sum + p;
  return (1.0 / double(points.size())) * sum;
}

std::optional<std::array<double, 4>> least_squares_similarity(std::span<const Vec2> from, Vec2 from_centre,
                                                              std::span<const Vec2> to, Vec2 to_centre) {
  double sr = 0, si = 0, spread = 0;
  for (std::size_t i = 0; i < from.size() && i < to.size(); ++i) {
    const Vec2 p = from[i] - from_centre, q = to[i] - to_centre;
    sr += p.x * q.x + p.y * q.y, si += p.x * q.y - p.y * q.x, spread += dot(p, p);
  }
  if (!(spread > 0)) return std::nullopt;
  return std::array<double, 4>{sr / spread, -si / spread, si / spread, sr / spread};
}

}  // namespace fapkit
