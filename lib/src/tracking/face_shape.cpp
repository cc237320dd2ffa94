#include "fapkit/tracking/face_shape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fapkit/core/error.hpp"
#include "fapkit/model/point_alignment.hpp"

namespace fapkit {
namespace {

constexpr std::size_t outer_eye_right = 36, outer_eye_left = 45;

void check_pair(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size() || a.size() < 2)
    throw InvalidArgument({}, fmt::format("shapes of {} and {} points compared", a.size(), b.size()));
}

}  // namespace

double Similarity::scale() const { return std::hypot(a, b); }
double Similarity::angle() const { return std::atan2(b, a); }

Similarity align_shapes(const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
  check_pair(from, to);
  const Vec2 cf = centroid(from), ct = centroid(to);
  Similarity s;
  if (const auto m = least_squares_similarity(from, cf, to, ct)) s.a = (*m)[0], s.b = (*m)[2];
  s.shift = ct - Vec2{s.a * cf.x - s.b * cf.y, s.b * cf.x + s.a * cf.y};
  return s;
}

double outer_eye_distance(const std::vector<Vec2>& shape) {
  if (shape.size() <= outer_eye_left) throw InvalidArgument({}, fmt::format("a shape of {} points, not 68", shape.size()));
  return norm(shape[outer_eye_left] - shape[outer_eye_right]);
}

FaceBox box_of_shape(const std::vector<Vec2>& shape, const std::vector<Vec2>& mean) {
  check_pair(shape, mean);
  // Scale and shift only: the detector's boxes are upright.
  const Vec2 cm = centroid(mean), cs = centroid(shape);
  double along = 0, spread = 0;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    along += dot(mean[i] - cm, shape[i] - cs);
    spread += dot(mean[i] - cm, mean[i] - cm);
  }
  const double scale = spread > 0 ? along / spread : 1;
  const Vec2 origin = cs - scale * cm;
  return {origin.x, origin.y, origin.x + scale, origin.y + scale};
}

double shape_residual(const std::vector<Vec2>& shape, const std::vector<Vec2>& mean) {
  const Similarity fit = align_shapes(mean, shape);
  double sum = 0;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const Vec2 d = fit(mean[i]) - shape[i];
    sum += dot(d, d);
  }
  const double unit = outer_eye_distance(mean) * fit.scale();
  return unit > 0 ? std::sqrt(sum / double(shape.size())) / unit : INFINITY;
}

double shape_difference(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  check_pair(a, b);
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += norm(a[i] - b[i]);
  const double unit = outer_eye_distance(a);
  return unit > 0 ? sum / double(a.size()) / unit : INFINITY;
}

double shape_motion(const std::vector<Vec2>& previous, const std::vector<Vec2>& shape, double box_width) {
  const Similarity step = align_shapes(previous, shape);
  const double shift = norm(centroid(shape) - centroid(previous));
  return std::max({std::abs(std::log(step.scale())) / std::log(1.25), shift / (0.5 * box_width),
                   std::abs(step.angle()) / (20 * std::numbers::pi / 180)});
}

std::vector<double> face_patch(const Image& grey, const std::vector<Vec2>& shape, const std::vector<Vec2>& mean) {
  if (grey.channels != 1 || grey.width < 2 || grey.height < 2)
    throw InvalidArgument({}, fmt::format("a face patch of a {}-channel {}x{} image", grey.channels, grey.width, grey.height));
  constexpr int side = 24;
  constexpr double from = 0.1, to = 0.9;  // of the box: the inner face, without hair and background
  const Similarity place = align_shapes(mean, shape);
  std::vector<double> patch;
  patch.reserve(side * side);
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const Vec2 p = place({from + (to - from) * (i + 0.5) / side, from + (to - from) * (j + 0.5) / side});
      const double x = std::clamp(p.x, 0.0, grey.width - 1.001), y = std::clamp(p.y, 0.0, grey.height - 1.001);
      const int x0 = int(x), y0 = int(y);
      const double fx = x - x0, fy = y - y0;
      patch.push_back((1 - fy) * ((1 - fx) * *grey.at(x0, y0) + fx * *grey.at(x0 + 1, y0)) +
                      fy * ((1 - fx) * *grey.at(x0, y0 + 1) + fx * *grey.at(x0 + 1, y0 + 1)));
    }
  double mean_value = 0, spread = 0;
  for (const double v : patch) mean_value += v;
  mean_value /= double(patch.size());
  for (const double v : patch) spread += (v - mean_value) * (v - mean_value);
  spread = std::sqrt(spread / double(patch.size()));
  for (double& v : patch) v = spread > 0 ? (v - mean_value) / spread : 0;
  return patch;
}

double patch_likeness(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty()) return 0;
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum / double(a.size());
}

}  // namespace fapkit
