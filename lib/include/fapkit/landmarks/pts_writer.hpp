#pragma once
// Writing landmark sets as .pts files (300-W / menpo), the format the pts reader reads.
#include <optional>
#include <string>
#include <vector>

#include "fapkit/core/geometry.hpp"

namespace fapkit {

// "version: 1", "n_points: N", "{", one "x y" line per point in image pixels, "}". Numbers are
// written in their shortest exact form. Throws InvalidArgument when a point is absent (a .pts
// file cannot leave one out) or not finite.
std::string format_pts(const std::vector<std::optional<Vec2>>& pixels);

}  // namespace fapkit
