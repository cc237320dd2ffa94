#include <cmath>
#include <random>

#include "fapkit/core/error.hpp"
#include "fapkit/model/normalize.hpp"
#include "support.hpp"

using namespace fapkit;

namespace {
bool near(Vec2 a, Vec2 b, double tolerance) { return norm(a - b) <= tolerance; }
}  // namespace

TEST_CASE("pupils land on (-1, 0) and (1, 0) whatever the translation, rotation and scale") {
  std::mt19937 random(36);
  std::uniform_real_distribution<double> shift(-500, 500), angle(-M_PI, M_PI), log_scale(-6, 6);
  // A face in its own normalised frame: pupils, a point below the midpoint, a lip corner.
  const Vec2 p1{-1, 0}, p2{1, 0}, below{0, -1}, corner{0.6, -1.8};
  for (int trial = 0; trial < 200; ++trial) {
    const double theta = angle(random), s = std::exp(log_scale(random));
    const Vec2 t{shift(random), shift(random)};
    const auto place = [&](Vec2 p) {
      return t + s * Vec2{std::cos(theta) * p.x - std::sin(theta) * p.y, std::sin(theta) * p.x + std::cos(theta) * p.y};
    };
    const PupilFrame frame(place(p1), place(p2));
    const double tolerance = 1e-12 * (1 + norm(t) / s);
    CHECK(near(frame.forward(place(p1)), p1, tolerance));
    CHECK(near(frame.forward(place(p2)), p2, tolerance));
    CHECK(near(frame.forward(place(below)), below, tolerance));  // y points up
    CHECK(near(frame.forward(place(corner)), corner, tolerance));
    CHECK(frame.scale() == doctest::Approx(s));
    CHECK(near(frame.origin(), t, 1e-12 * (1 + norm(t))));
    for (Vec2 p : {Vec2{3, -7}, Vec2{-0.25, 0.5}, place(corner)})
      CHECK(near(frame.inverse(frame.forward(p)), p, 1e-12 * (norm(p) + norm(t) + s)));
  }
}

TEST_CASE("the frame is a similarity: distances scale by one factor, no reflection") {
  const PupilFrame frame({10, 20}, {14, 23});  // pupils 5 apart
  CHECK(frame.scale() == doctest::Approx(2.5));
  CHECK(frame.axis().x == doctest::Approx(0.8));
  CHECK(frame.axis().y == doctest::Approx(0.6));
  const Vec2 a = frame.forward({0, 0}), b = frame.forward({5, 0}), c = frame.forward({0, 5});
  CHECK(norm(b - a) == doctest::Approx(2));
  // Counter-clockwise stays counter-clockwise.
  const Vec2 u = b - a, v = c - a;
  CHECK(u.x * v.y - u.y * v.x > 0);
}

TEST_CASE("coincident or non-finite pupils are refused with a clear message") {
  CHECK_THROWS_WITH_AS(PupilFrame({1, 2}, {1, 2}), doctest::Contains("pupils coincide"), InvalidArgument);
  CHECK_THROWS_AS(PupilFrame({1e9, 1e9}, {1e9, 1e9 + 1e-7}), InvalidArgument);
  CHECK_THROWS_WITH_AS(PupilFrame({NAN, 0}, {1, 0}), doctest::Contains("not finite"), InvalidArgument);
  CHECK_THROWS_AS(PupilFrame({0, 0}, {INFINITY, 0}), InvalidArgument);
  CHECK_NOTHROW(PupilFrame({0, 0}, {1e-9, 0}));
}
