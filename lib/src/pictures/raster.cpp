#include "pictures/raster.hpp"

#include <algorithm>
#include <cmath>

#include "fapkit/core/error.hpp"

namespace fapkit::detail {
void draw_polyline(Image& image, const std::vector<Vec2>& points, bool closed, const Stroke& stroke) {
  if (image.channels < 3) throw InvalidArgument({}, "draw_polyline needs a colour image");
  if (points.size() < 2) return;
  const double reach = stroke.width / 2 + 1;
  double low_x = points[0].x, high_x = low_x, low_y = points[0].y, high_y = low_y;
  for (Vec2 p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    low_x = std::min(low_x, p.x), high_x = std::max(high_x, p.x);
    low_y = std::min(low_y, p.y), high_y = std::max(high_y, p.y);
  }
  const int x0 = std::max(0, int(std::floor(low_x - reach))), x1 = std::min(image.width - 1, int(std::ceil(high_x + reach)));
  const int y0 = std::max(0, int(std::floor(low_y - reach))), y1 = std::min(image.height - 1, int(std::ceil(high_y + reach)));
  if (x0 > x1 || y0 > y1) return;
  // Nearest distance per pixel of the box, then one blend per pixel.
  const int w = x1 - x0 + 1;
  std::vector<double> nearest(std::size_t(w) * std::size_t(y1 - y0 + 1), reach);
  const std::size_t segments = closed ? points.size() : points.size() - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2 a = points[s], b = points[(s + 1) % points.size()];
    const int sx0 = std::max(x0, int(std::floor(std::min(a.x, b.x) - reach)));
    const int sx1 = std::min(x1, int(std::ceil(std::max(a.x, b.x) + reach)));
    const int sy0 = std::max(y0, int(std::floor(std::min(a.y, b.y) - reach)));
    const int sy1 = std::min(y1, int(std::ceil(std::max(a.y, b.y) + reach)));
    for (int y = sy0; y <= sy1; ++y)
      for (int x = sx0; x <= sx1; ++x) {
        double& d = nearest[std::size_t(y - y0) * std::size_t(w) + std::size_t(x - x0)];
        d = std::min(d, distance_to_segment({double(x), double(y)}, a, b));
      }
  }
  const unsigned char colour[3] = {stroke.colour.r, stroke.colour.g, stroke.colour.b};
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double d = nearest[std::size_t(y - y0) * std::size_t(w) + std::size_t(x - x0)];
      const double cover = std::clamp(stroke.width / 2 + 0.5 - d, 0.0, 1.0) * stroke.opacity;
      if (cover <= 0) continue;
      std::uint8_t* pixel = image.at(x, y);
      for (int c = 0; c < 3; ++c) pixel[c] = std::uint8_t(std::lround(pixel[c] + (colour[c] - pixel[c]) * cover));
    }
}

}  // namespace fapkit::detail
