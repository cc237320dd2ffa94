// Folds of quadratic maps: the exact Jacobian minimum over a hull, and fits that keep a bound.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/model/fold.hpp"
#include "fapkit/model/quadratic_map.hpp"
#include "support.hpp"

using namespace fapkit;

namespace {

// The determinant from finite differences of the map: independent of the closed form.
double numeric_determinant(const QuadraticMap& map, Vec2 p) {
  const double h = 1e-5;
  const Vec2 dx = (1 / (2 * h)) * (map.apply(p + Vec2{h, 0}) - map.apply(p - Vec2{h, 0}));
  const Vec2 dy = (1 / (2 * h)) * (map.apply(p + Vec2{0, h}) - map.apply(p - Vec2{0, h}));
  return dx.x * dy.y - dy.x * dx.y;
}

// The smallest determinant on a dense sample of the convex polygon (fan of triangles).
double sampled_minimum(const QuadraticMap& map, const std::vector<Vec2>& hull) {
  double best = jacobian_determinant(map, hull[0]);
  constexpr int steps = 60;
  for (std::size_t t = 1; t + 1 < hull.size(); ++t)
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) {
        const double u = double(i) / steps, v = double(j) / steps;
        const Vec2 p = hull[0] + u * (hull[t] - hull[0]) + v * (hull[t + 1] - hull[0]);
        best = std::min(best, jacobian_determinant(map, p));
      }
  return best;
}

// An upper lip: an outer and an inner row 0.1 apart around y = -1.9 (pupil units).
const std::vector<Vec2> lip{{-0.8, -1.9}, {0, -1.85}, {0.8, -1.9}, {-0.6, -2.0}, {0, -1.97}, {0.6, -2.0}};

}  // namespace

TEST_CASE("convex hull: counter-clockwise, interior and collinear points dropped") {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {1, 1}};
  const std::vector<Vec2> hull = convex_hull(square);
  REQUIRE(hull.size() == 4);
  CHECK(hull[0] == Vec2{0, 0});
  CHECK(hull[1] == Vec2{1, 0});
  CHECK(hull[2] == Vec2{1, 1});
  CHECK(hull[3] == Vec2{0, 1});
  CHECK(convex_hull(std::vector<Vec2>{{0, 0}, {1, 1}, {2, 2}, {0.5, 0.5}}).size() == 2);
  CHECK(convex_hull(std::vector<Vec2>{{3, 4}, {3, 4}}).size() == 1);
  CHECK(convex_hull(std::vector<Vec2>{}).empty());
}

TEST_CASE("the determinant's closed form matches finite differences") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> c(-0.5, 0.5), at(-3, 3);
  for (int trial = 0; trial < 50; ++trial) {
    QuadraticMap map;
    for (int k = 0; k < 6; ++k) map.a[k] += c(random), map.b[k] += c(random);
    const Vec2 p{at(random), at(random)};
    CHECK(jacobian_determinant(map, p) == doctest::Approx(numeric_determinant(map, p)).epsilon(1e-6));
  }
  CHECK(jacobian_determinant(QuadraticMap::identity(), {5, -2}) == 1);
}

TEST_CASE("min_jacobian is exact over a polygon: never above a dense sample, and reached") {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> c(-0.4, 0.4), at(-2, 2);
  for (int trial = 0; trial < 40; ++trial) {
    CAPTURE(trial);
    QuadraticMap map;
    for (int k = 0; k < 6; ++k) map.a[k] += c(random), map.b[k] += c(random);
    std::vector<Vec2> points;
    for (int i = 0; i < 7; ++i) points.push_back({at(random), at(random)});
    const std::vector<Vec2> hull = convex_hull(points);
    const JacobianMinimum minimum = min_jacobian(map, hull);
    const double sampled = sampled_minimum(map, hull);
    CHECK(minimum.value <= sampled + 1e-12);
    CHECK(minimum.value == doctest::Approx(sampled).epsilon(1e-3).scale(1));
    CHECK(jacobian_determinant(map, minimum.where) == doctest::Approx(minimum.value));
  }
}

TEST_CASE("min_jacobian: at a vertex, inside the polygon, along a segment") {
  const std::vector<Vec2> square = convex_hull(std::vector<Vec2>{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  // x' = x + 0.25 (x² + y²), y' = y: det = 1 + 0.5 x, smallest on the left edge.
  QuadraticMap linear;
  linear.a = {0.25, 0, 0.25, 1, 0, 0};
  CHECK(min_jacobian(linear, square).value == doctest::Approx(0.5));
  CHECK(min_jacobian(linear, square).where.x == doctest::Approx(-1));

  // x' = x + 0.2 x², y' = y - 0.2 xy: det = (1 + 0.4 x)(1 - 0.2 x) = 1 + 0.2 x - 0.08 x², concave.
  QuadraticMap concave;
  concave.a = {0.2, 0, 0, 1, 0, 0};
  concave.b = {0, -0.2, 0, 0, 1, 0};
  CHECK(min_jacobian(concave, square).value == doctest::Approx(0.72));

  // x' = x - x² + y², y' = y - 2xy: det = (1 - 2x)² + 4y², a bowl whose bottom, 0 at (0.5, 0),
  // lies inside the square and on its middle line.
  QuadraticMap bowl;
  bowl.a = {-1, 0, 1, 1, 0, 0};
  bowl.b = {0, -2, 0, 0, 1, 0};
  const JacobianMinimum bottom = min_jacobian(bowl, square);
  CHECK(bottom.value == doctest::Approx(0).scale(1));
  CHECK(bottom.where.x == doctest::Approx(0.5));
  CHECK(bottom.where.y == doctest::Approx(0).scale(1));
  const JacobianMinimum on_segment = min_jacobian(bowl, std::vector<Vec2>{{-1, 0}, {1, 0}});
  CHECK(on_segment.value == doctest::Approx(0).scale(1));
  CHECK(on_segment.where.x == doctest::Approx(0.5));
  CHECK(min_jacobian(bowl, std::vector<Vec2>{}).value == 1);
}

TEST_CASE("fold_free_intensity: the largest blend that keeps the bound") {
  QuadraticMap squeeze;  // y' = y + 0.5 y² on y in [-2, 0]: det = 1 + y, 0 at y = -1
  squeeze.b = {0, 0, 0.5, 0, 1, 0};
  const std::vector<Vec2> box = convex_hull(std::vector<Vec2>{{-1, -2}, {1, -2}, {1, 0}, {-1, 0}});
  CHECK(min_jacobian(squeeze, box).value == doctest::Approx(-1));
  // blend(t): det = 1 + t y, smallest 1 - 2t: >= 0.25 for t <= 0.375.
  CHECK(fold_free_intensity(squeeze, box, 0.25) == doctest::Approx(0.375).epsilon(1e-5));
  CHECK(fold_free_intensity(QuadraticMap::identity(), box, 0.25) == 1);
}

TEST_CASE("min_jacobian in a fit: a lip that folds between its rows is damped to the bound") {
  // The inner row moves up past where the outer row's curvature would need: an exact quadratic
  // through the six points folds between the rows.
  std::vector<Vec2> moved = lip;
  for (std::size_t i = 0; i < 3; ++i) moved[i] = moved[i] + Vec2{0, -0.02 - 0.03 * std::abs(lip[i].x)};
  for (std::size_t i = 3; i < 6; ++i) moved[i] = moved[i] + Vec2{0, 0.06 * std::abs(lip[i].x)};
  const std::vector<Vec2> hull = convex_hull(lip);

  // The paper's least squares, with the fold bound alone (the lip's two rows are a thin band,
  // which by default is a line).
  FitOptions paper = FitOptions{}.exact();
  const FitResult plain = fit_quadratic_map(lip, moved, paper);
  REQUIRE(plain.model == FitModel::quadratic);
  CHECK(plain.rms_residual < 1e-12);
  CHECK(plain.min_jacobian < 0);
  CHECK(plain.damping == 0);
  CHECK(plain.min_jacobian == doctest::Approx(min_jacobian(plain.map, hull).value));

  FitOptions options = paper;
  options.min_jacobian = 0.25;
  const QuadraticFitter fitter(lip, options);
  const FitResult damped = fitter.fit(moved);
  CHECK(damped.damping > 0);
  CHECK(damped.min_jacobian >= 0.25);
  CHECK(damped.min_jacobian < 0.26);  // the least damping that holds: just at the bound
  CHECK(damped.min_jacobian == doctest::Approx(min_jacobian(damped.map, hull).value));
  CHECK(damped.rms_residual > 0);
  CHECK(damped.rms_residual < 0.03);  // the points still move most of the way
  CHECK(fitter.solve(moved) == damped.map);
}

TEST_CASE("min_jacobian in a fit: no change where the fit does not fold, points that turn over are unfolded") {
  FitOptions options = FitOptions{}.exact();
  options.min_jacobian = 0.25;
  // Points moved by a gentle quadratic map: recovered exactly, undamped.
  QuadraticMap gentle;
  gentle.a = {0.01, -0.02, 0.015, 1.02, 0.01, 0.03};
  gentle.b = {0.005, 0.01, -0.01, -0.01, 0.98, -0.02};
  const std::vector<Vec2> spread{{-1, 0}, {1, 0}, {0, 1}, {0, -1}, {0.7, 0.6}, {-0.5, -0.8}, {0.3, -0.4}};
  const FitResult kept = QuadraticFitter(spread, options).fit(gentle.apply(spread));
  CHECK(kept.damping == 0);
  CHECK(kept.map == QuadraticFitter(spread, FitOptions{}.exact()).fit(gentle.apply(spread)).map);

  // The inner row jumps above the outer one: the points themselves turn over, so no damping keeps
  // the bound; the affine limit's linear part is eased toward the points' similarity until it holds.
  std::vector<Vec2> over = lip;
  for (std::size_t i = 3; i < 6; ++i) over[i] = over[i] + Vec2{0, 0.3};
  const FitResult turned = QuadraticFitter(lip, options).fit(over);
  CHECK(turned.damping == 0);
  CHECK(turned.unfolding > 0);
  CHECK(turned.min_jacobian >= 0.25);
  CHECK(turned.min_jacobian < 0.25 + 1e-6);
  CHECK(QuadraticFitter(lip, FitOptions{}.exact()).fit(over).min_jacobian < 0);

  // Affine models (3-5 points) have a constant determinant: a mirror is unfolded the same way.
  const std::vector<Vec2> three{{0, 0}, {1, 0}, {0, 1}};
  const std::vector<Vec2> flipped{{0, 0}, {-1, 0}, {0, 1}};
  const FitResult affine = QuadraticFitter(three, options).fit(flipped);
  CHECK(affine.model == FitModel::affine);
  CHECK(affine.min_jacobian >= 0.25);
  CHECK(affine.unfolding > 0);
  CHECK(affine.damping == 0);
}

TEST_CASE("a min_jacobian below 0, from 1 up, or not a number is refused") {
  FitOptions options;
  options.min_jacobian = 1.0;
  CHECK_THROWS_AS(QuadraticFitter(lip, options), InvalidArgument);
  options.min_jacobian = -0.1;
  CHECK_THROWS_AS(QuadraticFitter(lip, options), InvalidArgument);
  options.min_jacobian = std::nan("");
  CHECK_THROWS_AS(QuadraticFitter(lip, options), InvalidArgument);
}

TEST_CASE("blend_boundary: the one bisection of how much of a blend keeps a bound") {
  // Holds below 0.3: the last share found that holds, within the tolerance.
  const double below = blend_boundary([](double t) { return t < 0.3; }, true, 1e-6);
  CHECK(below < 0.3);
  CHECK(below > 0.3 - 1e-6);
  // Holds from 0.7 up: the first share found that holds.
  const double above = blend_boundary([](double t) { return t >= 0.7; }, false, 1e-3);
  CHECK(above >= 0.7);
  CHECK(above < 0.7 + 1e-3);
  // No tolerance: to the last bit within the halvings given.
  CHECK(blend_boundary([](double t) { return t >= 0.7; }, false, 0, 60) == doctest::Approx(0.7).epsilon(1e-15));
  // One halving: the midpoint decides.
  CHECK(blend_boundary([](double t) { return t < 0.3; }, true, 0, 1) == 0);
  CHECK(blend_boundary([](double t) { return t >= 0.3; }, false, 0, 1) == 0.5);
}
