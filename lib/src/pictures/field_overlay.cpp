#include "fapkit/pictures/field_overlay.hpp"

#include <algorithm>
#include <cmath>

#include "pictures/field_lines.hpp"
#include "pictures/outline.hpp"
#include "pictures/raster.hpp"

namespace fapkit {

namespace {

std::vector<Vec2> in_pixels(const ImageFace& face, std::vector<Vec2> points) {
  for (Vec2& p : points) p = face.to_pixel(p);
  return points;
}

}  // namespace

Image draw_field_overlay(const Image& image, const ImageFace& face, const DeformationField& field) {
  Image out = to_colour(image);
  const double line = std::max(1.0, face.pupils.scale() / 40);
  // Grid lines 0.2 apart, or further (in steps of 0.1) where that would be closer than 10 pixels.
  const double spacing = std::max(0.2, 0.1 * std::ceil(10 / face.pupils.scale() / 0.1));
  for (const auto& path : detail::face_grid(field, spacing))
    detail::draw_polyline(out, in_pixels(face, path), false, {{255, 255, 255}, 0.55, 0.8 * line});
  for (const auto& outline : detail::region_outlines(field))
    detail::draw_polyline(out, in_pixels(face, outline.path), true, {detail::region_colour(outline.region), 1, line});
  return out;
}

}  // namespace fapkit
