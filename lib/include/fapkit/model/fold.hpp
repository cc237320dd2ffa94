#pragma once
// Where a quadratic map folds the plane: the determinant of its Jacobian, and its exact minimum
// over a convex polygon (a region's hull). A map whose determinant reaches 0 inside its region
// turns part of that region inside out; no muscle does that.
#include <span>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/model/quadratic_map.hpp"

namespace fapkit {

double jacobian_determinant(const QuadraticMap& map, Vec2 point);

// The convex hull, counter-clockwise (y up), without repeated or collinear vertices: one point
// for coincident points, two for collinear ones, none for none.
std::vector<Vec2> convex_hull(std::span<const Vec2> points);

struct JacobianMinimum {
  double value = 1;  // smallest determinant over the polygon (1 for an empty polygon)
  Vec2 where;        // a point where it is reached
};

// The determinant is a quadratic polynomial of the point, so its minimum over a convex polygon
// lies at a vertex, at the stationary point of an edge or at the interior stationary point:
// exact, no sampling. `hull` as convex_hull gives it (1 or 2 vertices: a point or a segment).
JacobianMinimum min_jacobian(const QuadraticMap& map, std::span<const Vec2> hull);

// The largest t in [0, 1] for which map.blend(t) keeps its determinant at or above `bound`
// over the hull (1 when the map already does; to 1e-6). Where a table's own points turn over
// (no fit can unfold that), this is how much of its motion stays fold-free.
double fold_free_intensity(const QuadraticMap& map, std::span<const Vec2> hull, double bound);

}  // namespace fapkit
