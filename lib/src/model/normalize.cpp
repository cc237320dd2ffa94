#include "fapkit/model/normalize.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fapkit/core/error.hpp"

namespace fapkit {

namespace {
// Pupils closer than this fraction of their distance from the origin are one point as
// far as doubles can tell: the direction between them would be rounding noise.
constexpr double coincidence_tolerance = 1e-12;

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

PupilFrame::PupilFrame(Vec2 p1, Vec2 p2) {
  if (!finite(p1) || !finite(p2))
    throw InvalidArgument({}, fmt::format("pupils ({}, {}) and ({}, {}) are not finite", p1.x, p1.y, p2.x, p2.y));
  const Vec2 between = p2 - p1;
  const double distance = norm(between);
  if (distance == 0 || distance <= coincidence_tolerance * std::max(norm(p1), norm(p2)))
    throw InvalidArgument({}, fmt::format("pupils coincide at ({}, {}): no frame to normalise to", p1.x, p1.y));
  midpoint_ = 0.5 * (p1 + p2);
  axis_ = (1.0 / distance) * between;
  scale_ = distance / 2;
}

Vec2 PupilFrame::forward(Vec2 model) const {
  const Vec2 d = model - midpoint_;
  return {(d.x * axis_.x + d.y * axis_.y) / scale_, (d.y * axis_.x - d.x * axis_.y) / scale_};
}

Vec2 PupilFrame::inverse(Vec2 normalised) const {
  const Vec2 along = normalised.x * axis_, across = normalised.y * Vec2{-axis_.y, axis_.x};
  return midpoint_ + scale_ * (along + across);
}

}  // namespace fapkit
