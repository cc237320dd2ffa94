#pragma once
// Drawing into raster images: anti-aliased polylines (coverage from the distance of each pixel
// centre to the line), for overlays.
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/pictures/image.hpp"
#include "pictures/outline.hpp"

namespace fapkit::detail {

struct Stroke {
  Rgb colour;
  double opacity = 1;
  double width = 1;  // pixels
};

// Blends a polyline into a colour image (3 or 4 channels; alpha is left as it is). Each pixel is
// covered once, by its nearest segment, so joints do not darken. Points in pixels (y down).
void draw_polyline(Image& image, const std::vector<Vec2>& points, bool closed, const Stroke& stroke);

}  // namespace fapkit::detail
