#include "fapkit/model/fold.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace fapkit {
namespace {

// c_xx x² + c_xy xy + c_yy y² + c_x x + c_y y + c_1.
struct Quadratic {
  double xx = 0, xy = 0, yy = 0, x = 0, y = 0, one = 0;
  double operator()(Vec2 p) const { return xx * p.x * p.x + xy * p.x * p.y + yy * p.y * p.y + x * p.x + y * p.y + one; }
  Vec2 gradient(Vec2 p) const { return {2 * xx * p.x + xy * p.y + x, xy * p.x + 2 * yy * p.y + y}; }
};

// alpha x + beta y + gamma.
struct Affine {
  double alpha = 0, beta = 0, gamma = 0;
};

Quadratic product(Affine u, Affine v) {
  return {u.alpha * v.alpha,
          u.alpha * v.beta + u.beta * v.alpha,
          u.beta * v.beta,
          u.alpha * v.gamma + u.gamma * v.alpha,
          u.beta * v.gamma + u.gamma * v.beta,
          u.gamma * v.gamma};
}

Quadratic minus(Quadratic p, Quadratic q) {
  return {p.xx - q.xx, p.xy - q.xy, p.yy - q.yy, p.x - q.x, p.y - q.y, p.one - q.one};
}

// det [dx'/dx dx'/dy; dy'/dx dy'/dy], each entry affine in the point.
inline Quadratic determinant_polynomial(const QuadraticMap& m) {
  const Affine xx{2 * m.a[0], m.a[1], m.a[3]}, xy{m.a[1], 2 * m.a[2], m.a[4]};
  const Affine yx{2 * m.b[0], m.b[1], m.b[3]}, yy{m.b[1], 2 * m.b[2], m.b[4]};
  return minus(product(xx, yy), product(xy, yx));
}

bool inside(std::span<const Vec2> hull, Vec2 p) {
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (cross(hull[i], hull[i + 1 < hull.size() ? i + 1 : 0], p) < 0) return false;
  return true;
}

}  // namespace

double jacobian_determinant(const QuadraticMap& map, Vec2 point) { return determinant_polynomial(map)(point); }

std::vector<Vec2> convex_hull(std::span<const Vec2> points) {
  std::vector<Vec2> sorted(points.begin(), points.end());
  std::sort(sorted.begin(), sorted.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  if (sorted.size() < 3) return sorted;
  // Andrew's monotone chain: lower then upper chain, dropping turns that are not to the left.
  std::vector<Vec2> hull(2 * sorted.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], sorted[i]) <= 0) --k;
    hull[k++] = sorted[i];
  }
  for (std::size_t i = sorted.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], sorted[i]) <= 0) --k;
    hull[k++] = sorted[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

namespace {

// Candidate `index` of the search for the least determinant over a hull: 2 i is vertex i, 2 i + 1
// the stationary point of the edge from it (where it has one inside the edge), 2 n the interior
// stationary point (where there is one inside the hull).
std::optional<Vec2> jacobian_candidate(const Quadratic& det, std::span<const Vec2> hull, std::size_t index) {
  const std::size_t i = index / 2;
  if (i < hull.size()) {
    const Vec2 start = hull[i];
    if (index % 2 == 0) return start;
    // det(start + t edge) = curvature t² + slope t + det(start)
    const Vec2 edge = hull[i + 1 < hull.size() ? i + 1 : 0] - start;
    const double curvature = det.xx * edge.x * edge.x + det.xy * edge.x * edge.y + det.yy * edge.y * edge.y;
    const double slope = dot(det.gradient(start), edge);
    if (!(curvature > 0)) return std::nullopt;
    const double t = -slope / (2 * curvature);
    if (!(t > 0 && t < 1)) return std::nullopt;
    return start + t * edge;
  }
  // Interior minimum: the stationary point of a positive definite quadratic.
  const double hessian_det = 4 * det.xx * det.yy - det.xy * det.xy;
  if (index != 2 * hull.size() || !(hull.size() >= 3 && det.xx > 0 && hessian_det > 0)) return std::nullopt;
  const Vec2 stationary{(-2 * det.yy * det.x + det.xy * det.y) / hessian_det,
                        (det.xy * det.x - 2 * det.xx * det.y) / hessian_det};
  if (!inside(hull, stationary)) return std::nullopt;
  return stationary;
}

}  // namespace

JacobianMinimum min_jacobian(const QuadraticMap& map, std::span<const Vec2> hull) {
  JacobianMinimum best;
  if (hull.empty()) return best;
  const Quadratic det = determinant_polynomial(map);
  best = {det(hull[0]), hull[0]};
  for (std::size_t index = 1; index <= 2 * hull.size(); ++index)
    if (const auto p = jacobian_candidate(det, hull, index)) {
      const double value = det(*p);
      if (value < best.value) best = {value, *p};
    }
  return best;
}

JacobianMinimum min_jacobian_unless_below(const QuadraticMap& map, std::span<const Vec2> hull, double bound,
                                          double clear_by, std::size_t& hint) {
  if (hull.empty()) return min_jacobian(map, hull);
  const Quadratic det = determinant_polynomial(map);
  // min_jacobian starts from vertex 0 and takes a candidate only when it is smaller: a NaN there
  // stays its answer, a NaN elsewhere is passed over. Otherwise its answer is the least
  // candidate, whatever the order they are looked at in.
  JacobianMinimum best{det(hull[0]), hull[0]};
  if (std::isnan(best.value)) return best;
  const auto clearly_below = [&](double value) { return value < bound && std::abs(value - bound) > clear_by; };
  if (clearly_below(best.value)) {
    hint = 0;
    return best;
  }
  const std::size_t candidates = 2 * hull.size() + 1;
  if (hint != 0 && hint < candidates)
    if (const auto p = jacobian_candidate(det, hull, hint)) {
      const double value = det(*p);
      if (clearly_below(value)) return {value, *p};
      if (value < best.value) best = {value, *p};
    }
  for (std::size_t index = 1; index < candidates; ++index) {
    const auto p = index == hint ? std::nullopt : jacobian_candidate(det, hull, index);
    if (!p) continue;
    const double value = det(*p);
    if (clearly_below(value)) {
      hint = index;
      return {value, *p};
    }
    if (value < best.value) best = {value, *p};
  }
  return best;
}


double fold_free_intensity(const QuadraticMap& map, std::span<const Vec2> hull, double bound) {
  const auto holds = [&](double t) { return min_jacobian(map.blend(t), hull).value >= bound; };
  if (holds(1)) return 1;
  // The identity's determinant is 1: where the blend first drops to the bound.
  return blend_boundary(holds, true, 1e-6);
}

}  // namespace fapkit
