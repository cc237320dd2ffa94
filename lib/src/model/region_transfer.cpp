#include "fapkit/model/region_transfer.hpp"

#include <algorithm>
#include <cmath>

#include "fapkit/model/fold.hpp"

namespace fapkit {
namespace {

using Matrix2 = std::array<double, 4>;  // row-major

Vec2 times(const Matrix2& m, Vec2 v) { return {m[0] * v.x + m[1] * v.y, m[2] * v.x + m[3] * v.y}; }

// The singular values of a 2x2 matrix, largest first.
std::pair<double, double> singular_values(const Matrix2& m) {
  const double e = 0.5 * (m[0] + m[3]), f = 0.5 * (m[0] - m[3]), g = 0.5 * (m[2] + m[1]), h = 0.5 * (m[2] - m[1]);
  const double q = std::hypot(e, h), r = std::hypot(f, g);
  return {q + r, std::abs(q - r)};
}

// An alignment's scales must stay within this factor of one: a region seen three times larger
// or smaller than its reference is no longer the same region matched.
constexpr double largest_scale = 3;
// Matched points whose RMS spread across their principal axis is below this share of the spread
// along it do not fix an affine alignment.
constexpr double least_affine_spread = 0.2;
// The most matched points an alignment takes, own and borrowed.
constexpr std::size_t most_aligned = 8;

bool plausible(const Matrix2& m) {
  const auto [large, small] = singular_values(m);
  const double det = m[0] * m[3] - m[1] * m[2];
  return det > 0 && large <= largest_scale && small >= 1 / largest_scale;
}

struct Fit {
  Matrix2 linear{1, 0, 0, 1};
  Vec2 offset;
};

// Least-squares maps from `from` to `to` (matched pairs), about their centroids.
struct Pairs {
  std::vector<Vec2> from, to;
  Vec2 from_centre, to_centre;
  void centre() {
    const double n = static_cast<double>(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) from_centre = from_centre + from[i], to_centre = to_centre + to[i];
    from_centre = (1 / n) * from_centre, to_centre = (1 / n) * to_centre;
  }
  Fit with(const Matrix2& linear) const { return {linear, to_centre - times(linear, from_centre)}; }
};

std::optional<Matrix2> affine_part(const Pairs& pairs) {
  double xx = 0, xy = 0, yy = 0;
  Matrix2 cross{};
  for (std::size_t i = 0; i < pairs.from.size(); ++i) {
    const Vec2 p = pairs.from[i] - pairs.from_centre, q = pairs.to[i] - pairs.to_centre;
    xx += p.x * p.x, xy += p.x * p.y, yy += p.y * p.y;
    cross[0] += q.x * p.x, cross[1] += q.x * p.y, cross[2] += q.y * p.x, cross[3] += q.y * p.y;
  }
  const double n = static_cast<double>(pairs.from.size());
  const double half = 0.5 * (xx + yy) / n, gap = std::sqrt(0.25 * (xx - yy) * (xx - yy) + xy * xy) / n;
  if (!(half - gap > least_affine_spread * least_affine_spread * (half + gap))) return std::nullopt;
  // linear = cross * inverse([xx xy; xy yy]).
  const double det = xx * yy - xy * xy;
  const Matrix2 inverse{yy / det, -xy / det, -xy / det, xx / det};
  return Matrix2{cross[0] * inverse[0] + cross[1] * inverse[2], cross[0] * inverse[1] + cross[1] * inverse[3],
                 cross[2] * inverse[0] + cross[3] * inverse[2], cross[2] * inverse[1] + cross[3] * inverse[3]};
}

std::optional<Matrix2> similarity_part(const Pairs& pairs) {
  double sr = 0, si = 0, spread = 0;
  for (std::size_t i = 0; i < pairs.from.size(); ++i) {
    const Vec2 p = pairs.from[i] - pairs.from_centre, q = pairs.to[i] - pairs.to_centre;
    sr += p.x * q.x + p.y * q.y, si += p.x * q.y - p.y * q.x, spread += dot(p, p);
  }
  if (!(spread > 0)) return std::nullopt;
  return Matrix2{sr / spread, -si / spread, si / spread, sr / spread};
}

// The point of the convex polygon (counter-clockwise; 1 or 2 vertices: a point, a segment)
// nearest to p: p itself inside.
Vec2 nearest_in_hull(std::span<const Vec2> hull, Vec2 p) {
  if (hull.size() == 1) return hull[0];
  bool inside = hull.size() >= 3;
  double best = std::numeric_limits<double>::infinity();
  Vec2 nearest = p;
  const std::size_t edges = hull.size() == 2 ? 1 : hull.size();
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    if (cross(a, b, p) < 0) inside = false;
    const Vec2 ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    const Vec2 on = a + t * ab;
    const double d = dot(p - on, p - on);
    if (d < best) best = d, nearest = on;
  }
  return inside ? p : nearest;
}

}  // namespace

std::string_view to_string(RegionAlignment alignment) {
  switch (alignment) {
    case RegionAlignment::none: return "none";
    case RegionAlignment::translation: return "translation";
    case RegionAlignment::similarity: return "similarity";
    case RegionAlignment::affine: return "affine";
  }
  return "unknown";
}

RegionTransfer::RegionTransfer(const QuadraticMap& map, std::span<const ReferencePoint> reference,
                               std::span<const MatchedPoint> own, std::span<const MatchedPoint> neighbours)
    : map_(map) {
  if (reference.empty()) return;
  std::vector<Vec2> positions;
  positions.reserve(reference.size());
  for (const ReferencePoint& point : reference) positions.push_back(point.position);
  hull_ = convex_hull(positions);

  // The smallest set, own points first, whose affine alignment is well posed and plausible.
  const auto pairs_of = [&](std::size_t borrowed) {
    Pairs pairs;
    for (const MatchedPoint& m : own) pairs.from.push_back(m.target), pairs.to.push_back(m.reference);
    for (std::size_t i = 0; i < borrowed; ++i) pairs.from.push_back(neighbours[i].target), pairs.to.push_back(neighbours[i].reference);
    pairs.centre();
    return pairs;
  };
  const std::size_t most_borrowed = own.size() >= most_aligned ? 0 : std::min(neighbours.size(), most_aligned - own.size());
  for (std::size_t borrowed = 0; borrowed <= most_borrowed; ++borrowed) {
    if (own.size() + borrowed < 3) continue;
    const Pairs pairs = pairs_of(borrowed);
    if (const auto linear = affine_part(pairs); linear && plausible(*linear)) {
      const Fit fit = pairs.with(*linear);
      adopt(fit.linear, fit.offset, RegionAlignment::affine);
      return;
    }
  }
  if (own.empty()) return;
  const Pairs pairs = pairs_of(0);
  if (const auto linear = own.size() >= 2 ? similarity_part(pairs) : std::nullopt; linear && plausible(*linear)) {
    const Fit fit = pairs.with(*linear);
    adopt(fit.linear, fit.offset, RegionAlignment::similarity);
    return;
  }
  const Fit fit = pairs.with({1, 0, 0, 1});
  adopt(fit.linear, fit.offset, RegionAlignment::translation);
}

void RegionTransfer::adopt(const std::array<double, 4>& linear, Vec2 offset, RegionAlignment kind) {
  linear_ = linear, offset_ = offset, alignment_ = kind;
  const double det = linear_[0] * linear_[3] - linear_[1] * linear_[2];
  back_ = {linear_[3] / det, -linear_[1] / det, -linear_[2] / det, linear_[0] / det};
}

Vec2 RegionTransfer::displacement(Vec2 point) const {
  if (hull_.empty()) return map_.displacement(point);
  const Vec2 aligned = times(linear_, point) + offset_;
  const Vec2 at = nearest_in_hull(hull_, aligned);
  Vec2 moved = map_.displacement(at);
  if (!(at == aligned)) {
    // First order at the hull: d(at) + (J(at) - I)(aligned - at).
    const Vec2 step = aligned - at;
    const double dxdx = 2 * map_.a[0] * at.x + map_.a[1] * at.y + map_.a[3] - 1;
    const double dxdy = map_.a[1] * at.x + 2 * map_.a[2] * at.y + map_.a[4];
    const double dydx = 2 * map_.b[0] * at.x + map_.b[1] * at.y + map_.b[3];
    const double dydy = map_.b[1] * at.x + 2 * map_.b[2] * at.y + map_.b[4] - 1;
    moved = moved + Vec2{dxdx * step.x + dxdy * step.y, dydx * step.x + dydy * step.y};
  }
  return times(back_, moved);
}

TableTransfer transfer_table(const Fdt& table, const std::array<std::vector<NamedPoint>, fdt_region_count>& points) {
  TableTransfer transfer;
  const auto find_in = [](const std::vector<NamedPoint>& candidates, std::string_view name) -> const NamedPoint* {
    for (const NamedPoint& candidate : candidates)
      if (candidate.name == name) return &candidate;
    return nullptr;
  };
  // Every reference point named anywhere on the target, by region.
  std::array<std::vector<std::pair<std::string_view, MatchedPoint>>, fdt_region_count> anywhere;
  for (std::size_t k = 0; k < anywhere.size(); ++k)
    for (const ReferencePoint& point : table.reference[k])
      for (const auto& candidates : points)
        if (const NamedPoint* found = find_in(candidates, point.name)) {
          anywhere[k].push_back({point.name, {found->position, point.position}});
          break;
        }
  std::vector<MatchedPoint> own, neighbours;
  std::vector<std::pair<double, MatchedPoint>> by_distance;
  for (std::size_t k = 0; k < transfer.regions.size(); ++k) {
    const RegionReference& reference = table.reference[k];
    if (reference.empty()) {
      transfer.regions[k] = RegionTransfer(table.regions[k], {}, {});
      continue;
    }
    own.clear(), by_distance.clear(), neighbours.clear();
    Vec2 centre;
    for (const ReferencePoint& point : reference) centre = centre + point.position;
    centre = (1.0 / static_cast<double>(reference.size())) * centre;
    for (const ReferencePoint& point : reference)
      if (const NamedPoint* found = find_in(points[k], point.name)) own.push_back({found->position, point.position});
    for (std::size_t other = 0; other < anywhere.size(); ++other) {
      if (other == k) continue;
      for (const auto& [name, match] : anywhere[other]) {
        bool in_region = false;
        for (const ReferencePoint& point : reference) in_region = in_region || point.name == name;
        if (!in_region) by_distance.push_back({dot(match.reference - centre, match.reference - centre), match});
      }
    }
    std::sort(by_distance.begin(), by_distance.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : by_distance) neighbours.push_back(entry.second);
    transfer.regions[k] = RegionTransfer(table.regions[k], reference, own, neighbours);
  }
  return transfer;
}

}  // namespace fapkit
