#pragma once
// Where a quadratic map folds the plane: the determinant of its Jacobian, and its exact minimum
// over a convex polygon (a region's hull). A map whose determinant reaches 0 inside its region
// turns part of that region inside out; no muscle does that.
#include <algorithm>
#include <limits>
#include <span>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/model/quadratic_map.hpp"

namespace fapkit {

double jacobian_determinant(const QuadraticMap& map, Vec2 point);

// The convex hull, counter-clockwise (y up), without repeated or collinear vertices: one point
// for coincident points, two for collinear ones, none for none.
std::vector<Vec2> convex_hull(std::span<const Vec2> points);
// The point of such a hull nearest to p: p itself inside (1 or 2 vertices: a point, a segment;
// p for none). Inline: applying a table tests every point against its region's hull.
inline Vec2 nearest_in_hull(std::span<const Vec2> hull, Vec2 p) {
  if (hull.size() == 1) return hull[0];
  // Most points a table is applied to lie in their region's hull: the inside test alone first.
  if (hull.size() >= 3) {
    bool inside = cross(hull.back(), hull.front(), p) >= 0;
    for (std::size_t i = 1; i < hull.size() && inside; ++i) inside = cross(hull[i - 1], hull[i], p) >= 0;
    if (inside) return p;
  }
  double best = std::numeric_limits<double>::infinity();
  Vec2 nearest = p;
  const std::size_t edges = hull.size() == 2 ? 1 : hull.size();
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const Vec2 ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    const Vec2 on = a + t * ab;
    const double d = dot(p - on, p - on);
    if (d < best) best = d, nearest = on;
  }
  return nearest;
}

struct JacobianMinimum {
  double value = 1;  // smallest determinant over the polygon (1 for an empty polygon)
  Vec2 where;        // a point where it is reached
};

// The determinant is a quadratic polynomial of the point, so its minimum over a convex polygon
// lies at a vertex, at the stationary point of an edge or at the interior stationary point:
// exact, no sampling. `hull` as convex_hull gives it (1 or 2 vertices: a point or a segment).
JacobianMinimum min_jacobian(const QuadraticMap& map, std::span<const Vec2> hull);

// min_jacobian(map, hull), unless one of the points it looks at shows a value clearly below
// `bound` (below it, and |value - bound| > clear_by): then that point and its value, which the
// minimum does not exceed. `hint` names the candidate that showed it (kept from call to call,
// it is looked at first: a search's maps tend to fold in one place).
JacobianMinimum min_jacobian_unless_below(const QuadraticMap& map, std::span<const Vec2> hull, double bound,
                                          double clear_by, std::size_t& hint);

// The one search for how much of a blend keeps a fold bound: the boundary in [0, 1] of `keeps`,
// which holds on one side of it (at 0 when keeps_at_zero, else at 1) and fails on the other,
// bisected at midpoints until the bracket is at most `tolerance` wide or after `most_halvings`.
// Returns the bracket's end on the side where `keeps` holds.
template <class Keeps>
double blend_boundary(Keeps keeps, bool keeps_at_zero, double tolerance, int most_halvings = 64) {
  double low = 0, high = 1;
  for (int halving = 0; halving < most_halvings && high - low > tolerance; ++halving) {
    const double middle = 0.5 * (low + high);
    (keeps(middle) == keeps_at_zero ? low : high) = middle;
  }
  return keeps_at_zero ? low : high;
}

// The largest t in [0, 1] for which map.blend(t) keeps its determinant at or above `bound`
// over the hull (1 when the map already does; to 1e-6). Where a table's own points turn over
// (no fit can unfold that), this is how much of its motion stays fold-free.
double fold_free_intensity(const QuadraticMap& map, std::span<const Vec2> hull, double bound);

}  // namespace fapkit
