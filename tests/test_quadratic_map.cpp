#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/model/quadratic_map.hpp"
#include "support.hpp"

using namespace fapkit;

namespace {

QuadraticMap random_map(std::mt19937& random, double spread = 0.3) {
  std::uniform_real_distribution<double> coefficient(-spread, spread);
  QuadraticMap map;
  for (int k = 0; k < 6; ++k) {
    map.a[k] += coefficient(random);
    map.b[k] += coefficient(random);
  }
  return map;
}

std::vector<Vec2> random_points(std::mt19937& random, int count, Vec2 centre = {}, double half_width = 2) {
  std::uniform_real_distribution<double> offset(-half_width, half_width);
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) points.push_back(centre + Vec2{offset(random), offset(random)});
  return points;
}

// The paper's G_x + G_y, written out term by term.
double paper_sum_of_squares(const QuadraticMap& m, const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
  double gx = 0, gy = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const double x = from[i].x, y = from[i].y;
    const double ex = to[i].x - (m.a[0] * x * x + m.a[1] * x * y + m.a[2] * y * y + m.a[3] * x + m.a[4] * y + m.a[5]);
    const double ey = to[i].y - (m.b[0] * x * x + m.b[1] * x * y + m.b[2] * y * y + m.b[3] * x + m.b[4] * y + m.b[5]);
    gx += ex * ex;
    gy += ey * ey;
  }
  return gx + gy;
}

// The paper's route, P = M^-1 N, by Gaussian elimination: an independent check on
// well-conditioned data.
std::array<double, 6> normal_equations(const std::vector<Vec2>& from, const std::vector<double>& target) {
  double m[6][7] = {};
  for (std::size_t i = 0; i < from.size(); ++i) {
    const double x = from[i].x, y = from[i].y;
    const double phi[6] = {x * x, x * y, y * y, x, y, 1};
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) m[r][c] += phi[r] * phi[c];
      m[r][6] += phi[r] * target[i];
    }
  }
  for (int col = 0; col < 6; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 6; ++r)
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
    for (int c = 0; c < 7; ++c) std::swap(m[col][c], m[pivot][c]);
    for (int r = 0; r < 6; ++r) {
      if (r == col) continue;
      const double factor = m[r][col] / m[col][col];
      for (int c = col; c < 7; ++c) m[r][c] -= factor * m[col][c];
    }
  }
  std::array<double, 6> solution;
  for (int r = 0; r < 6; ++r) solution[r] = m[r][6] / m[r][r];
  return solution;
}

void check_maps_close(const QuadraticMap& actual, const QuadraticMap& expected, double tolerance) {
  const auto p = actual.parameters(), q = expected.parameters();
  for (int k = 0; k < quadratic_parameter_count; ++k) {
    INFO("parameter ", quadratic_parameter_names[k]);
    CHECK(std::abs(p[k] - q[k]) <= tolerance);
  }
}

Vec2 mirrored(Vec2 p) { return {-p.x, p.y}; }

}  // namespace

TEST_CASE("the default map is the identity and parameters round-trip") {
  const QuadraticMap id = QuadraticMap::identity();
  CHECK(id == QuadraticMap{});
  CHECK(id.apply({0.3, -1.7}) == Vec2{0.3, -1.7});
  CHECK(id.distance_from_identity() == 0);
  const std::array<double, 12> p{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const QuadraticMap m = QuadraticMap::from_parameters(p);
  CHECK(m.a == std::array<double, 6>{1, 2, 3, 4, 5, 6});
  CHECK(m.b == std::array<double, 6>{7, 8, 9, 10, 11, 12});
  CHECK(m.parameters() == p);
  // At (2, -1): x' = 1*4 + 2*(-2) + 3*1 + 4*2 + 5*(-1) + 6 = 12.
  CHECK(m.apply({2, -1}) == Vec2{12, 7 * 4 + 8 * -2 + 9 * 1 + 10 * 2 + 11 * -1 + 12});
  const std::vector<Vec2> points{{2, -1}, {0, 0}};
  const auto applied = m.apply(points);
  REQUIRE(applied.size() == 2);
  CHECK(applied[1] == Vec2{6, 12});
  std::vector<Vec2> too_small(1);
  CHECK_THROWS_AS(m.apply(points, too_small), InvalidArgument);
}

TEST_CASE("a known quadratic map is recovered to 1e-9 from exact points, cross-validated or not") {
  std::mt19937 random(20090701);
  // These random maps fold inside their points' square: the fold bound would change them.
  FitOptions unbounded;
  unbounded.min_jacobian.reset();
  for (int trial = 0; trial < 20; ++trial) {
    const QuadraticMap truth = random_map(random);
    const auto from = random_points(random, 12 + trial);
    const auto to = truth.apply(from);
    const FitResult fit = fit_quadratic_map(from, to, trial % 2 == 0 ? unbounded : unbounded.exact());
    CHECK(fit.model == FitModel::quadratic);
    CHECK(fit.rank == 6);
    CHECK(fit.points == from.size());
    CHECK_FALSE(fit.bounded);
    CHECK(fit.rms_residual < 1e-12);
    check_maps_close(fit.map, truth, 1e-9);
  }
}

TEST_CASE("a fit far from the origin stays accurate because the points are centred and scaled") {
  std::mt19937 random(7);
  const QuadraticMap truth = random_map(random, 1e-3);
  const auto from = random_points(random, 20, {40, -25}, 1);
  const auto to = truth.apply(from);
  const FitResult fit = fit_quadratic_map(from, to);
  CHECK(fit.model == FitModel::quadratic);
  CHECK(fit.condition < 100);  // the scaled design is well conditioned even so
  for (Vec2 p : random_points(random, 10, {40, -25}, 1)) CHECK(norm(fit.map.apply(p) - truth.apply(p)) < 1e-9);
}

TEST_CASE("on noisy points the reported residual is the paper's G_x + G_y at its minimum") {
  std::mt19937 random(42);
  std::normal_distribution<double> noise(0, 0.01);
  const QuadraticMap truth = random_map(random);
  const auto from = random_points(random, 30);
  auto to = truth.apply(from);
  for (Vec2& p : to) p = p + Vec2{noise(random), noise(random)};
  const FitResult fit = fit_quadratic_map(from, to);

  const double g = paper_sum_of_squares(fit.map, from, to);
  CHECK(g > 1e-4);
  CHECK(fit.sum_of_squares == doctest::Approx(g).epsilon(1e-12));
  CHECK(fit.rms_residual == doctest::Approx(std::sqrt(g / 30)).epsilon(1e-12));

  std::vector<double> xs, ys;
  for (Vec2 p : to) xs.push_back(p.x), ys.push_back(p.y);
  const auto pa = normal_equations(from, xs), pb = normal_equations(from, ys);
  for (int k = 0; k < 6; ++k) {
    CHECK(fit.map.a[k] == doctest::Approx(pa[k]).epsilon(1e-9));
    CHECK(fit.map.b[k] == doctest::Approx(pb[k]).epsilon(1e-9));
  }
  // A minimum: moving any parameter either way raises G.
  for (int k = 0; k < quadratic_parameter_count; ++k) {
    for (double step : {-1e-4, 1e-4}) {
      auto p = fit.map.parameters();
      p[k] += step;
      CHECK(paper_sum_of_squares(QuadraticMap::from_parameters(p), from, to) > g);
    }
  }
}

TEST_CASE("six points on one ellipse: rank 5, finite, the exact fit nearest the identity") {
  // (x - 0.3)² / 0.64 + (y + 1.9)² / 0.09 = 1, like a lip contour below the pupils.
  std::vector<Vec2> from;
  for (double t : {0.1, 1.0, 2.2, 3.0, 4.1, 5.5}) from.push_back({0.3 + 0.8 * std::cos(t), -1.9 + 0.3 * std::sin(t)});
  std::mt19937 random(3);
  const QuadraticMap truth = random_map(random, 0.1);
  const auto to = truth.apply(from);
  const FitResult fit = fit_quadratic_map(from, to);
  CHECK(fit.rank == 5);
  CHECK(fit.model == FitModel::minimum_norm);
  for (double p : fit.map.parameters()) CHECK(std::isfinite(p));
  CHECK(fit.sum_of_squares < 1e-20);  // the targets are consistent, so all six are met
  CHECK(fit.map.distance_from_identity() <= truth.distance_from_identity() + 1e-12);

  // The conic through the points, x²/0.64 + y²/0.09 + ... = 0: adding it to a or b changes
  // nothing at the points, so the nearest-identity answer is orthogonal to it.
  const double p = 0.3, q = -1.9, u = 1 / 0.64, v = 1 / 0.09;
  const std::array<double, 6> conic{u, 0, v, -2 * p * u, -2 * q * v, p * p * u + q * q * v - 1};
  double along_a = 0, along_b = 0, conic_norm = 0;
  const QuadraticMap id;
  for (int k = 0; k < 6; ++k) {
    along_a += (fit.map.a[k] - id.a[k]) * conic[k];
    along_b += (fit.map.b[k] - id.b[k]) * conic[k];
    conic_norm += conic[k] * conic[k];
  }
  CHECK(std::abs(along_a) / std::sqrt(conic_norm) < 1e-9);
  CHECK(std::abs(along_b) / std::sqrt(conic_norm) < 1e-9);
  QuadraticMap moved = fit.map;
  for (int k = 0; k < 6; ++k) moved.a[k] += 1e-3 * conic[k];
  CHECK(paper_sum_of_squares(moved, from, to) < 1e-12);
  CHECK(moved.distance_from_identity() > fit.map.distance_from_identity());
}

TEST_CASE("the model ladder: 0, 1, 2 points give identity, translation, similarity") {
  SUBCASE("no points") {
    const FitResult fit = fit_quadratic_map({}, {});
    CHECK(fit.model == FitModel::identity);
    CHECK(fit.map == QuadraticMap::identity());
    CHECK(fit.rank == 0);
    CHECK(fit.points == 0);
    CHECK(fit.sum_of_squares == 0);
  }
  SUBCASE("one point") {
    const std::vector<Vec2> from{{0.5, -1}}, to{{0.7, -0.6}};
    const FitResult fit = fit_quadratic_map(from, to);
    CHECK(fit.model == FitModel::translation);
    CHECK(fit.rank == 1);
    QuadraticMap expected;
    expected.a[5] = 0.7 - 0.5;
    expected.b[5] = -0.6 - -1.0;
    CHECK(fit.map == expected);
  }
  SUBCASE("two points") {
    const std::vector<Vec2> from{{-1, 0}, {1, 0.5}};
    // Rotate by 30 degrees about (0.2, 0.1), scale by 1.1.
    const double c = 1.1 * std::cos(M_PI / 6), s = 1.1 * std::sin(M_PI / 6);
    std::vector<Vec2> to;
    for (Vec2 p : from) {
      const Vec2 d = p - Vec2{0.2, 0.1};
      to.push_back(Vec2{0.2, 0.1} + Vec2{c * d.x - s * d.y, s * d.x + c * d.y});
    }
    const FitResult fit = fit_quadratic_map(from, to);
    CHECK(fit.model == FitModel::similarity);
    CHECK(fit.rank == 2);
    CHECK(fit.sum_of_squares < 1e-28);
    CHECK(fit.map.a[3] == doctest::Approx(c));
    CHECK(fit.map.a[4] == doctest::Approx(-s));
    CHECK(fit.map.b[3] == doctest::Approx(s));
    CHECK(fit.map.b[4] == doctest::Approx(c));
    for (int k = 0; k < 3; ++k) CHECK(fit.map.a[k] == 0);
    for (int k = 0; k < 3; ++k) CHECK(fit.map.b[k] == 0);
    CHECK(norm(fit.map.apply({0.2, 0.1}) - Vec2{0.2, 0.1}) < 1e-14);
  }
  SUBCASE("two coincident points move by their mean displacement") {
    const std::vector<Vec2> from{{1, 1}, {1, 1}}, to{{1.2, 1}, {1.4, 1}};
    const FitResult fit = fit_quadratic_map(from, to);
    CHECK(fit.model == FitModel::translation);
    CHECK(fit.map.a[5] == doctest::Approx(0.3));
    CHECK(fit.map.b[5] == 0);
  }
}

TEST_CASE("three to five points fit an affine map, collinear ones the nearest quadratic") {
  std::mt19937 random(11);
  QuadraticMap affine;
  affine.a = {0, 0, 0, 1.1, 0.05, 0.02};
  affine.b = {0, 0, 0, -0.04, 0.95, -0.01};
  for (int n : {3, 4, 5}) {
    const auto from = random_points(random, n);
    const FitResult fit = fit_quadratic_map(from, affine.apply(from));
    CHECK(fit.model == FitModel::affine);
    CHECK(fit.rank == n);
    check_maps_close(fit.map, affine, 1e-12);
  }
  const std::vector<Vec2> line{{-1, -1}, {0, 0}, {2, 2}};
  const FitResult fit = fit_quadratic_map(line, affine.apply(line), FitOptions{}.exact());
  CHECK(fit.model == FitModel::minimum_norm);
  CHECK(fit.sum_of_squares < 1e-24);
  for (double p : fit.map.parameters()) CHECK(std::isfinite(p));
}

TEST_CASE("blend(t) scales every displacement by t") {
  std::mt19937 random(5);
  const QuadraticMap map = random_map(random);
  CHECK(map.blend(1) == map);
  CHECK(map.blend(0) == QuadraticMap::identity());
  for (double t : {0.25, 0.5, 0.8, 1.7, -0.3}) {
    const QuadraticMap blended = map.blend(t);
    for (Vec2 p : random_points(random, 10)) {
      const Vec2 full = map.displacement(p), part = blended.displacement(p);
      CHECK(std::abs(part.x - t * full.x) <= 1e-15 * (1 + std::abs(full.x)));
      CHECK(std::abs(part.y - t * full.y) <= 1e-15 * (1 + std::abs(full.y)));
      CHECK(norm(blended.apply(p) - p - part) < 1e-14);
    }
  }
}

TEST_CASE("mirror: fitting mirrored points gives the mirrored map") {
  const QuadraticMap id;
  CHECK(id.mirror() == id);
  std::mt19937 random(9);
  const QuadraticMap map = random_map(random);
  CHECK(map.mirror().mirror() == map);
  // The sign pattern of the reference: a (-,+,-,+,-,-), b (+,-,+,-,+,+).
  const auto p = map.parameters(), m = map.mirror().parameters();
  const std::array<double, 12> signs{-1, 1, -1, 1, -1, -1, 1, -1, 1, -1, 1, 1};
  for (int k = 0; k < 12; ++k) CHECK(m[k] == signs[k] * p[k]);

  for (int n : {2, 4, 6, 15}) {
    const auto from = random_points(random, n);
    auto to = map.apply(from);
    std::normal_distribution<double> noise(0, 0.02);
    for (Vec2& q : to) q = q + Vec2{noise(random), noise(random)};
    std::vector<Vec2> from_m, to_m;
    for (std::size_t i = 0; i < from.size(); ++i) from_m.push_back(mirrored(from[i])), to_m.push_back(mirrored(to[i]));
    const FitResult plain = fit_quadratic_map(from, to), mirror_fit = fit_quadratic_map(from_m, to_m);
    CHECK(mirror_fit.model == plain.model);
    CHECK(mirror_fit.sum_of_squares == doctest::Approx(plain.sum_of_squares));
    check_maps_close(mirror_fit.map, plain.map.mirror(), 1e-10);
    for (Vec2 q : random_points(random, 5)) CHECK(norm(plain.map.mirror().apply(q) - mirrored(plain.map.apply(mirrored(q)))) < 1e-12);
  }
}

TEST_CASE("a fitter built once gives what the one-shot fit gives, for any targets") {
  std::mt19937 random(13);
  for (int n : {0, 1, 2, 4, 6, 9, 25}) {
    const auto from = random_points(random, n);
    const QuadraticFitter fitter(from);
    CHECK(fitter.size() == static_cast<std::size_t>(n));
    for (int trial = 0; trial < 3; ++trial) {
      auto to = random_map(random).apply(from);
      for (Vec2& q : to) q = q + Vec2{0.01 * trial, -0.02};
      const FitResult once = fit_quadratic_map(from, to), reused = fitter.fit(to);
      CHECK(reused.map == once.map);
      CHECK(reused.model == once.model);
      CHECK(reused.rank == once.rank);
      CHECK(reused.sum_of_squares == once.sum_of_squares);
      CHECK(reused.condition == once.condition);
    }
  }
}

TEST_CASE("max_condition bounds the parameters of a thin band of points and says so") {
  // A thin, slightly curved band far from the origin, like a lip line at y = -2.
  std::mt19937 random(17);
  std::normal_distribution<double> noise(0, 0.005);
  std::vector<Vec2> from, to;
  for (int i = 0; i < 8; ++i) {
    const double x = -0.4 + 0.8 * i / 7.0;
    from.push_back({x, -2 + 0.02 * x * x + 0.001 * (i % 2)});
  }
  for (Vec2 p : from) to.push_back(p + Vec2{0.1 * p.x + noise(random), 0.05 + noise(random)});
  // The paper's least squares (by default such a band is a line, FitModel::line).
  const FitResult free = fit_quadratic_map(from, to, FitOptions{}.exact());
  CHECK(fit_quadratic_map(from, to).model == FitModel::line);
  FitOptions options = FitOptions{}.exact();
  options.max_condition = 100;
  const FitResult bound = fit_quadratic_map(from, to, options);
  CHECK_FALSE(free.bounded);
  CHECK(bound.bounded);
  CHECK(bound.condition <= 100);
  CHECK(free.condition > 100);
  CHECK(bound.map.distance_from_identity() < free.map.distance_from_identity());
  CHECK(bound.sum_of_squares >= free.sum_of_squares);
  MESSAGE("|P - P_id| free ", free.map.distance_from_identity(), ", bound ", bound.map.distance_from_identity());
}

TEST_CASE("fit arguments are checked") {
  const std::vector<Vec2> two{{0, 0}, {1, 0}}, one{{0, 0}};
  CHECK_THROWS_AS(fit_quadratic_map(two, one), InvalidArgument);
  const std::vector<Vec2> bad{{0, NAN}, {1, 0}};
  CHECK_THROWS_AS(QuadraticFitter{bad}, InvalidArgument);
  CHECK_THROWS_AS(fit_quadratic_map(two, bad), InvalidArgument);
  FitOptions options;
  options.max_condition = 0.5;
  CHECK_THROWS_AS(QuadraticFitter(two, options), InvalidArgument);
}

TEST_CASE("model names") {
  CHECK(to_string(FitModel::identity) == "identity");
  CHECK(to_string(FitModel::similarity) == "similarity");
  CHECK(to_string(FitModel::minimum_norm) == "minimum_norm");
}

TEST_CASE("points along one line get the line model: motion along it, none across, no fold, no blow-up") {
  // The 68 layout's cheek: jaw-line points on a gentle arc, moved with 2% noise.
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0, 0.02);
  std::vector<Vec2> from, to;
  for (int i = 0; i < 6; ++i) {
    const double t = -1 + 0.4 * i;
    from.push_back({-1.6 + 0.05 * t * t, -0.4 + t});
    to.push_back(from.back() + Vec2{0.05 + noise(random), 0.1 + 0.03 * t + noise(random)});
  }
  const FitResult line = fit_quadratic_map(from, to);
  CHECK(line.model == FitModel::line);
  CHECK(line.min_jacobian > 0.9);
  // A point a unit off the line (where the cheek's feature points are) moves as the line's
  // nearest points do: the mean motion plus the stretch, nothing that grows across the line.
  const Vec2 off = line.map.displacement({-0.6, -0.4});
  CHECK(off.x == doctest::Approx(0.05).epsilon(0.5));
  CHECK(std::abs(off.y - 0.1) < 0.05);
  // The paper's plain least squares through the same points extrapolates wildly there.
  const FitResult exact = fit_quadratic_map(from, to, FitOptions{}.exact());
  CHECK(exact.model != FitModel::line);
  CHECK(norm(exact.map.displacement({-0.6, -0.4})) > 3 * norm(off));
}

TEST_CASE("a line of two clusters is fitted to first order, and a line that folds keeps its points' motion") {
  // A brow whose middle points sit far from its ends (a landmark placed wrongly): five points in
  // two clusters along one line, the far pair moved. The s^2 term is undetermined there; fitted
  // anyway, its huge coefficients were cut by the fold bound into a map that moved the points
  // by 100 times their motion.
  const std::vector<Vec2> from{{-1.5207, 0.5270}, {-13.9788, 209.2220}, {-1.0265, 0.5710}, {-13.4567, 209.2411}, {-0.4333, 0.5452}};
  const std::vector<Vec2> to{{-1.5403, 0.5591}, {-12.6859, 211.6995}, {-0.9661, 0.5229}, {-12.1265, 211.6477}, {-0.2638, 0.4246}};
  const FitResult fit = fit_quadratic_map(from, to);
  CHECK(fit.model == FitModel::line);
  CHECK(fit.min_jacobian >= default_min_jacobian);
  CHECK(fit.rms_residual < 0.1);
  for (std::size_t i = 0; i < from.size(); ++i) CHECK(norm(fit.map.apply(from[i]) - to[i]) < 0.2);

  // A well-spread line whose quadratic folds: blended toward its first-order fit, not cut.
  std::vector<Vec2> arc, bent;
  for (int i = 0; i < 6; ++i) {
    const double t = -1 + 0.4 * i;
    arc.push_back({5 + 0.02 * t * t, 3 + t});
    bent.push_back(arc.back() + Vec2{0, -1.2 * t * t});  // the middle overtakes the ends
  }
  const FitResult folded = fit_quadratic_map(arc, bent);
  CHECK(folded.model == FitModel::line);
  CHECK(folded.damping > 0);
  CHECK(folded.damping <= 1);
  CHECK(folded.min_jacobian >= default_min_jacobian - 1e-9);
  // Its points move by no more than the data moves them (the motion stays bounded near the points).
  for (std::size_t i = 0; i < arc.size(); ++i) CHECK(norm(folded.map.displacement(arc[i])) < 1.3);
}

TEST_CASE("cross-validation keeps noise-free quadratic motion exact and damps noise") {
  std::mt19937 random(11);
  const QuadraticMap truth = random_map(random, 0.1);
  const std::vector<Vec2> from = random_points(random, 12);
  std::vector<Vec2> to = truth.apply(from);
  const FitResult clean = fit_quadratic_map(from, to);
  CHECK(clean.ridge == 0);
  CHECK(clean.model == FitModel::quadratic);
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(clean.map.a[k] == doctest::Approx(truth.a[k]).epsilon(1e-9).scale(1));
    CHECK(clean.map.b[k] == doctest::Approx(truth.b[k]).epsilon(1e-9).scale(1));
  }

  // Pure noise of 1% of the pupil distance (0.02 units) on a neutral of 10 points, many draws:
  // the cross-validated second-order terms stay well below the plain fit's.
  std::normal_distribution<double> noise(0, 0.02);
  double plain_sum = 0, ridge_sum = 0;
  for (int draw = 0; draw < 50; ++draw) {
    const std::vector<Vec2> neutral = random_points(random, 10, {0, -2}, 0.6);
    std::vector<Vec2> noisy = neutral;
    for (Vec2& p : noisy) p = p + Vec2{noise(random), noise(random)};
    const auto second_order = [](const QuadraticMap& m) {
      return std::sqrt(m.a[0] * m.a[0] + m.a[1] * m.a[1] + m.a[2] * m.a[2] + m.b[0] * m.b[0] + m.b[1] * m.b[1] + m.b[2] * m.b[2]);
    };
    plain_sum += second_order(fit_quadratic_map(neutral, noisy, FitOptions{}.exact()).map);
    const FitResult fitted = fit_quadratic_map(neutral, noisy);
    ridge_sum += second_order(fitted.map);
    CHECK(fitted.min_jacobian >= default_min_jacobian);
  }
  MESSAGE("mean second-order norm on noise: plain ", plain_sum / 50, ", cross-validated ", ridge_sum / 50);
  CHECK(ridge_sum < 0.5 * plain_sum);
}

TEST_CASE("the fold bound holds by default: a region whose points turn over is unfolded, and says so") {
  // Five points whose targets mirror them (det J = -1 for the affine fit).
  const std::vector<Vec2> from{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.4}};
  std::vector<Vec2> to;
  for (Vec2 p : from) to.push_back({-p.x, p.y});
  const FitResult exact = fit_quadratic_map(from, to, FitOptions{}.exact());
  CHECK(exact.min_jacobian == doctest::Approx(-1));
  const FitResult bounded = fit_quadratic_map(from, to);
  CHECK(bounded.model == FitModel::affine);
  CHECK(bounded.min_jacobian >= default_min_jacobian);
  CHECK(bounded.min_jacobian < default_min_jacobian + 1e-6);
  CHECK(bounded.unfolding > 0);
  CHECK(bounded.fold_limited());
  // The centroid keeps its least-squares motion.
  const Vec2 centroid{0.5, 0.48};
  CHECK(bounded.map.apply(centroid).x == doctest::Approx(exact.map.apply(centroid).x));
  CHECK(bounded.map.apply(centroid).y == doctest::Approx(exact.map.apply(centroid).y));
}

TEST_CASE("exact() is the paper's plain least squares: count ladder, no ridge, no bound") {
  const FitOptions exact = FitOptions{}.exact();
  CHECK_FALSE(exact.cross_validate);
  CHECK_FALSE(exact.line_spread);
  CHECK_FALSE(exact.min_jacobian);
  const std::vector<Vec2> line{{0, 0}, {1, 0.01}, {2, 0}, {3, 0.01}};
  CHECK(QuadraticFitter(line, exact).model() == FitModel::affine);
  CHECK(QuadraticFitter(line).model() == FitModel::line);
  FitOptions bad;
  bad.line_spread = 1.5;
  CHECK_THROWS_AS(QuadraticFitter(line, bad), InvalidArgument);
}
