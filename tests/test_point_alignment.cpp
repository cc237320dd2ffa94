// The principal axis and the least-squares similarity the fits and the transfer share.
#include <cmath>
#include <vector>

#include "fapkit/model/fit_limits.hpp"
#include "fapkit/model/point_alignment.hpp"
#include "support.hpp"

using namespace fapkit;

TEST_CASE("principal_axis: the direction of the largest spread and the RMS spreads along and across it") {
  // Points on a line at 30 degrees, spread +-1 and +-3 along it, 0.5 either side across it.
  const double angle = std::acos(-1.0) / 6;
  const Vec2 u{std::cos(angle), std::sin(angle)}, v{-u.y, u.x}, centre{2, -1};
  std::vector<Vec2> points;
  for (double along : {-3.0, -1.0, 1.0, 3.0})
    for (double across : {-0.5, 0.5}) points.push_back(centre + along * u + across * v);
  const PrincipalAxis axis = principal_axis(points, centre);
  CHECK(std::abs(dot(axis.direction, u)) == doctest::Approx(1));
  CHECK(axis.along == doctest::Approx(std::sqrt(5.0)));
  CHECK(axis.across == doctest::Approx(0.5));
  // These points are a line for neither bound: across / along is 0.22.
  CHECK(axis.across > default_line_spread * axis.along);
  CHECK(axis.across > least_affine_spread * axis.along);
  // On one line: nothing across.
  const std::vector<Vec2> line{{0, 0}, {1, 1}, {2, 2}};
  CHECK(principal_axis(line, {1, 1}).across == doctest::Approx(0).epsilon(1e-12));
}

TEST_CASE("least_squares_similarity: a rotation and scale recovered, none for coincident points") {
  // to = 1.5 R(40 deg) from + offset, exactly.
  const double angle = 40 * std::acos(-1.0) / 180, a = 1.5 * std::cos(angle), b = 1.5 * std::sin(angle);
  const std::vector<Vec2> from{{0, 0}, {1, 0}, {0, 2}, {-1, 1}};
  std::vector<Vec2> to;
  Vec2 from_centre, to_centre;
  for (Vec2 p : from) {
    to.push_back({a * p.x - b * p.y + 3, b * p.x + a * p.y - 1});
    from_centre = from_centre + 0.25 * p;
    to_centre = to_centre + 0.25 * to.back();
  }
  const auto similarity = least_squares_similarity(from, from_centre, to, to_centre);
  REQUIRE(similarity);
  CHECK((*similarity)[0] == doctest::Approx(a));
  CHECK((*similarity)[1] == doctest::Approx(-b));
  CHECK((*similarity)[2] == doctest::Approx(b));
  CHECK((*similarity)[3] == doctest::Approx(a));
  // A shear is not a similarity: its best similarity keeps the scale of the points' motion.
  const std::vector<Vec2> sheared{{0, 0}, {1, 0}, {2, 2}, {0, 1}};
  const auto best = least_squares_similarity(from, from_centre, sheared, {0.75, 0.75});
  REQUIRE(best);
  CHECK((*best)[1] == doctest::Approx(-(*best)[2]));
  const std::vector<Vec2> same{{1, 1}, {1, 1}};
  CHECK_FALSE(least_squares_similarity(same, {1, 1}, from, {0, 0}));
}
