#pragma once
// Region outlines, shared by the SVG render and the raster overlay.
#include <string>
#include <vector>

#include "fapkit/core/geometry.hpp"

namespace fapkit::detail {

// The hull of discs of `radius` around the points: an outline that also surrounds one or two points.
std::vector<Vec2> padded_outline(const std::vector<Vec2>& points, double radius);

struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
};
// Each region's colour: hues stepped by 7/16 of the circle, so that neighbouring numbers differ.
Rgb region_colour(int number);
std::string hex(Rgb colour);  // "#rrggbb"

}  // namespace fapkit::detail
