#pragma once
// How points spread about their centre, and the least-squares similarity of matched points: what
// the fits (model/quadratic_map.hpp) and the alignments between faces (model/region_transfer.hpp)
// both ask of their points.
#include <array>
#include <optional>
#include <span>

#include "fapkit/core/geometry.hpp"

namespace fapkit {

// The mean of the points (they must not be empty).
Vec2 centroid(std::span<const Vec2> points);

struct PrincipalAxis {
  Vec2 direction;                // unit vector of the largest spread
  double along = 0, across = 0;  // RMS spread along and across it
};

// The principal axis of points about `centre` (their centroid, or another point).
PrincipalAxis principal_axis(std::span<const Vec2> points, Vec2 centre);

// The rotation and scale s (z' = s z, complex numbers) that brings the centred `from` points
// nearest the centred `to` points in least squares, as a row-major 2x2 matrix {a, -b, b, a};
// none when the `from` points all sit at their centre. Its determinant is |s|^2.
std::optional<std::array<double, 4>> least_squares_similarity(std::span<const Vec2> from, Vec2 from_centre,
                                                              std::span<const Vec2> to, Vec2 to_centre);

// The noise of a motion measured between two point sets put in one frame by such a similarity:
// independent noise of `variance` per coordinate at every point, and the similarity's own error,
// which moves every point together. Fitted on `points` points with independent noise of the same
// variance, about their centroid `centre`, whose squared distances from it sum to `spread`, the
// similarity is off by a shift of variance `variance / points` in each direction and by a scale
// and a turn about the centre each of variance `variance / spread` (their estimates are
// uncorrelated about the centroid). points == 0: the frame has no error of its own.
struct AlignedNoise {
  double variance = 0;
  std::size_t points = 0;
  Vec2 centre;
  double spread = 0;
};

}  // namespace fapkit
