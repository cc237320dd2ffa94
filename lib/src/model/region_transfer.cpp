#include "fapkit/model/region_transfer.hpp"

#include <algorithm>
#include <cmath>

#include "fapkit/model/fit_limits.hpp"
#include "fapkit/model/fold.hpp"
#include "fapkit/model/point_alignment.hpp"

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

// An alignment's scales must stay within this factor of one: faces normalised by their pupils
// differ in proportions by tens of percent, and a region seen half again as large or small as its
// reference is no longer the same region matched but a few points fitted badly (a brow's three
// points with borrowed neighbours gave a real photograph's brow a scale of 0.4 across, which the
// displacement's way back doubled, folding the field).
constexpr double largest_scale = 1.5;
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
  const PrincipalAxis axis = principal_axis(pairs.from, pairs.from_centre);
  if (!(axis.across > least_affine_spread * axis.along)) return std::nullopt;
  // linear = cross * inverse([xx xy; xy yy]).
  const double det = xx * yy - xy * xy;
  const Matrix2 inverse{yy / det, -xy / det, -xy / det, xx / det};
  return Matrix2{cross[0] * inverse[0] + cross[1] * inverse[2], cross[0] * inverse[1] + cross[1] * inverse[3],
                 cross[2] * inverse[0] + cross[3] * inverse[2], cross[2] * inverse[1] + cross[3] * inverse[3]};
}

std::optional<Matrix2> similarity_part(const Pairs& pairs) {
  return least_squares_similarity(pairs.from, pairs.from_centre, pairs.to, pairs.to_centre);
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

namespace {

// The placement of one region: the smallest set of matched points, the region's own first, whose
// affine alignment is well posed and plausible; else a similarity or translation of its own.
// `neighbours` is called only where the region's own points do not do.
template <class Neighbours>
RegionPlacement place_region(std::span<const ReferencePoint> reference, const std::vector<std::pair<Vec2, Vec2>>& own,
                             Neighbours&& neighbours) {
  RegionPlacement placement;
  std::vector<Vec2> positions;
  positions.reserve(reference.size());
  for (const ReferencePoint& point : reference) positions.push_back(point.position);
  placement.hull = convex_hull(positions);
  const auto adopt = [&](const Fit& fit, RegionAlignment kind) {
    placement.linear = fit.linear, placement.offset = fit.offset, placement.alignment = kind;
    const Matrix2& m = fit.linear;
    const double det = m[0] * m[3] - m[1] * m[2];
    placement.back = {m[3] / det, -m[1] / det, -m[2] / det, m[0] / det};
  };
  const auto pairs_of = [&](const std::vector<std::pair<Vec2, Vec2>>& borrowed, std::size_t count) {
    Pairs pairs;
    for (const auto& [target, at] : own) pairs.from.push_back(target), pairs.to.push_back(at);
    for (std::size_t i = 0; i < count; ++i) pairs.from.push_back(borrowed[i].first), pairs.to.push_back(borrowed[i].second);
    pairs.centre();
    return pairs;
  };
  const auto try_affine = [&](const std::vector<std::pair<Vec2, Vec2>>& borrowed, std::size_t count) {
    if (own.size() + count < 3) return false;
    const Pairs pairs = pairs_of(borrowed, count);
    const auto linear = affine_part(pairs);
    if (!linear || !plausible(*linear)) return false;
    adopt(pairs.with(*linear), RegionAlignment::affine);
    return true;
  };
  const std::vector<std::pair<Vec2, Vec2>> none;
  if (try_affine(none, 0)) return placement;
  if (own.size() < most_aligned) {
    const std::vector<std::pair<Vec2, Vec2>>& borrowed = neighbours();
    const std::size_t most = std::min(borrowed.size(), most_aligned - own.size());
    for (std::size_t count = 1; count <= most; ++count)
      if (try_affine(borrowed, count)) return placement;
  }
  if (own.empty()) return placement;
  const Pairs pairs = pairs_of(none, 0);
  if (const auto linear = own.size() >= 2 ? similarity_part(pairs) : std::nullopt; linear && plausible(*linear)) {
    adopt(pairs.with(*linear), RegionAlignment::similarity);
    return placement;
  }
  adopt(pairs.with({1, 0, 0, 1}), RegionAlignment::translation);
  return placement;
}

}  // namespace

TablePlacement place_table(const std::array<RegionReference, region_count>& reference,
                           const std::array<std::vector<NamedPoint>, region_count>& points) {
  // Every target point by name, for lookups.
  std::vector<std::pair<std::string_view, Vec2>> index;
  for (const auto& region : points)
    for (const NamedPoint& point : region) index.push_back({point.name, point.position});
  std::sort(index.begin(), index.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto find = [&](std::string_view name) -> const Vec2* {
    const auto at = std::lower_bound(index.begin(), index.end(), name, [](const auto& entry, std::string_view n) { return entry.first < n; });
    return at != index.end() && at->first == name ? &at->second : nullptr;
  };
  const auto find_in = [](const std::vector<NamedPoint>& candidates, std::string_view name) -> const NamedPoint* {
    for (const NamedPoint& candidate : candidates)
      if (candidate.name == name) return &candidate;
    return nullptr;
  };
  TablePlacement placement;
  std::vector<std::pair<Vec2, Vec2>> own, borrowed;
  for (std::size_t k = 0; k < placement.size(); ++k) {
    const RegionReference& region = reference[k];
    if (region.empty()) continue;
    own.clear();
    for (const ReferencePoint& point : region)
      if (const NamedPoint* found = find_in(points[k], point.name)) own.push_back({found->position, point.position});
    const auto neighbours = [&]() -> const std::vector<std::pair<Vec2, Vec2>>& {
      Vec2 centre;
      for (const ReferencePoint& point : region) centre = centre + point.position;
      centre = (1.0 / static_cast<double>(region.size())) * centre;
      std::vector<std::pair<double, std::pair<Vec2, Vec2>>> by_distance;
      for (std::size_t other = 0; other < reference.size(); ++other) {
        if (other == k) continue;
        for (const ReferencePoint& point : reference[other]) {
          bool in_region = false;
          for (const ReferencePoint& mine : region) in_region = in_region || mine.name == point.name;
          if (in_region) continue;
          if (const Vec2* found = find(point.name))
            by_distance.push_back({dot(point.position - centre, point.position - centre), {*found, point.position}});
        }
      }
      std::sort(by_distance.begin(), by_distance.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      borrowed.clear();
      for (const auto& entry : by_distance) borrowed.push_back(entry.second);
      return borrowed;
    };
    placement[k] = std::make_shared<const RegionPlacement>(place_region(region, own, neighbours));
  }
  return placement;
}

RegionTransfer::RegionTransfer(const QuadraticMap& map, std::shared_ptr<const RegionPlacement> placement)
    : map_(map), placement_(std::move(placement)) {}

namespace {

// Where a region's placement puts a target point: unaligned (a table on its own face), the
// identity, skipped, gives the same numbers.
Vec2 aligned_point(const RegionPlacement& placed, Vec2 point) {
  return placed.alignment == RegionAlignment::none ? point : times(placed.linear, point) + placed.offset;
}

Vec2 aligned_back(const RegionPlacement& placed, Vec2 moved) {
  return placed.alignment == RegionAlignment::none ? moved : times(placed.back, moved);
}

}  // namespace

bool RegionTransfer::within(Vec2 point) const {
  if (!has_reference()) return true;
  const Vec2 aligned = aligned_point(*placement_, point);
  return nearest_in_hull(placement_->hull, aligned) == aligned;
}

Vec2 RegionTransfer::displacement_within(Vec2 point) const {
  // Each case calls the map once on its own (no point chosen by a condition passes through
  // memory first): this is the hot path of applying a table on its own face.
  if (!has_reference() || placement_->alignment == RegionAlignment::none) return map_.displacement(point);
  const RegionPlacement& placed = *placement_;
  return times(placed.back, map_.displacement(times(placed.linear, point) + placed.offset));
}

Vec2 RegionTransfer::displacement(Vec2 point) const {
  if (!has_reference()) return map_.displacement(point);
  const RegionPlacement& placed = *placement_;
  // Beyond the hull the map was not fitted: the nearest hull point's motion, held. Continued to
  // any order there, the map's motion grows with the distance from the hull (a chin of two
  // points fitted as a similarity scaled the whole jaw line); held, a region moves nowhere more
  // than it does on its own points.
  return aligned_back(placed, map_.displacement(nearest_in_hull(placed.hull, aligned_point(placed, point))));
}

TableTransfer transfer_table(const Fdt& table, TablePlacement placement) {
  TableTransfer transfer;
  for (std::size_t k = 0; k < transfer.regions.size(); ++k)
    transfer.regions[k] = RegionTransfer(table.regions[k], std::move(placement[k]));
  return transfer;
}

TableTransfer transfer_table(const Fdt& table, const std::array<std::vector<NamedPoint>, region_count>& points) {
  return transfer_table(table, place_table(table.reference, points));
}

}  // namespace fapkit
