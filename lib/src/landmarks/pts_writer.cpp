#include "fapkit/landmarks/pts_writer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fapkit/core/error.hpp"

namespace fapkit {

std::string format_pts(const std::vector<std::optional<Vec2>>& pixels) {
  std::string text = fmt::format("version: 1\nn_points: {}\n{{\n", pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const auto& p = pixels[i];
    if (!p) throw InvalidArgument({}, fmt::format("landmark {} is absent: a .pts file holds every point", i));
    if (!std::isfinite(p->x) || !std::isfinite(p->y)) throw InvalidArgument({}, fmt::format("landmark {} is not finite", i));
    text += fmt::format("{} {}\n", p->x, p->y);
  }
  text += "}\n";
  return text;
}

}  // namespace fapkit
