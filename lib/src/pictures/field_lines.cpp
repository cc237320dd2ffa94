#include "pictures/field_lines.hpp"

#include <algorithm>
#include <cmath>

#include "pictures/outline.hpp"

namespace fapkit::detail {

std::vector<Vec2> carried_path(const DeformationField& field, const std::vector<Vec2>& path, bool closed, double piece) {
  std::vector<Vec2> out;
  if (path.empty()) return out;
  const std::size_t segments = closed ? path.size() : path.size() - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2 a = path[s], b = path[(s + 1) % path.size()];
    const int pieces = std::max(1, int(std::ceil(norm(b - a) / piece)));
    for (int k = 0; k < pieces; ++k) out.push_back(field.apply(a + (double(k) / pieces) * (b - a)));
  }
  if (!closed) out.push_back(field.apply(path.back()));
  return out;
}

std::vector<std::vector<Vec2>> carried_grid(const DeformationField& field, Vec2 low, Vec2 high, double spacing,
                                            double piece) {
  const int columns = std::max(1, int(std::ceil((high.x - low.x) / spacing)));
  const int rows = std::max(1, int(std::ceil((high.y - low.y) / spacing)));
  const Vec2 far = low + Vec2{columns * spacing, rows * spacing};
  std::vector<std::vector<Vec2>> lines;
  for (int c = 0; c <= columns; ++c) {
    const double x = low.x + c * spacing;
    lines.push_back(carried_path(field, {{x, low.y}, {x, far.y}}, false, piece));
  }
  for (int r = 0; r <= rows; ++r) {
    const double y = low.y + r * spacing;
    lines.push_back(carried_path(field, {{low.x, y}, {far.x, y}}, false, piece));
  }
  return lines;
}

std::vector<std::vector<Vec2>> face_grid(const DeformationField& field, double spacing) {
  constexpr double padding = 0.3;
  const auto& anchors = field.anchors();
  if (anchors.empty()) return {};
  Vec2 low = anchors.front().position, high = low;
  for (const FieldAnchor& a : anchors) {
    low = {std::min(low.x, a.position.x), std::min(low.y, a.position.y)};
    high = {std::max(high.x, a.position.x), std::max(high.y, a.position.y)};
  }
  return carried_grid(field, low - Vec2{padding, padding}, high + Vec2{padding, padding}, spacing, line_piece);
}

std::vector<RegionOutline> region_outlines(const DeformationField& field) {
  constexpr double padding = 0.07;
  std::vector<RegionOutline> out;
  for (int region = 1; region <= region_count; ++region) {
    std::vector<Vec2> points;
    for (const FieldAnchor& a : field.anchors())
      if (a.region == region) points.push_back(a.position);
    if (!points.empty()) out.push_back({region, carried_path(field, padded_outline(points, padding), true, line_piece)});
  }
  return out;
}

}  // namespace fapkit::detail
