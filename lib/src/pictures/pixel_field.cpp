#include "fapkit/pictures/pixel_field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fapkit/core/error.hpp"

namespace fapkit {
namespace {

constexpr int lattice_margin = 2;           // nodes beyond each edge of the image
constexpr double default_nodes_per_unit = 32;  // lattice nodes per half pupil distance
constexpr int newton_iterations = 24;
constexpr double newton_tolerance = 1e-4;  // pixels

// The smallest s > 0 with det(I + s A) = 1 + s tr(A) + s^2 det(A) = 0; infinity when none.
double first_fold(double a, double b, double c, double d) {
  const double trace = a + d, det = a * d - b * c;
  const double inf = std::numeric_limits<double>::infinity();
  if (det == 0) return trace < 0 ? -1 / trace : inf;
  const double discriminant = trace * trace - 4 * det;
  if (discriminant < 0) return inf;
  // Roots of det s^2 + trace s + 1, computed without cancellation.
  const double q = -0.5 * (trace + std::copysign(std::sqrt(discriminant), trace));
  double best = inf;
  for (double root : {q / det, q != 0 ? 1 / q : inf})
    if (root > 0) best = std::min(best, root);
  return best;
}

}  // namespace

PixelField::PixelField(const DeformationField& field, const ImageFace& face, double step)
    : width_(face.width), height_(face.height) {
  if (width_ < 1 || height_ < 1) throw InvalidArgument({}, fmt::format("no field over a {}x{} image", width_, height_));
  if (!(step >= 0) || !std::isfinite(step)) throw InvalidArgument({}, fmt::format("a lattice step of {} pixels", step));
  step_ = step > 0 ? step : std::clamp(face.pupils.scale() / default_nodes_per_unit, 0.5, 8.0);
  x0_ = y0_ = -lattice_margin * step_;
  nx_ = int(std::ceil((width_ - 1) / step_)) + 2 * lattice_margin + 1;
  ny_ = int(std::ceil((height_ - 1) / step_)) + 2 * lattice_margin + 1;
  d_.assign(std::size_t(nx_) * std::size_t(ny_), Vec2{});
  const double inf = std::numeric_limits<double>::infinity();
  moving_low_ = {inf, inf}, moving_high_ = {-inf, -inf};
  double largest = 0;
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const Vec2 pixel{x0_ + i * step_, y0_ + j * step_};
      const Vec2 d = face.to_pixel_offset(field.displacement(face.to_normalised(pixel)));
      d_[std::size_t(j) * std::size_t(nx_) + std::size_t(i)] = d;
      if (d.x == 0 && d.y == 0) continue;
      largest = std::max(largest, norm(d));
      moving_low_ = {std::min(moving_low_.x, pixel.x), std::min(moving_low_.y, pixel.y)};
      moving_high_ = {std::max(moving_high_.x, pixel.x), std::max(moving_high_.y, pixel.y)};
    }
  // A pixel further than the largest displacement (and a cell) from every moving node keeps its place.
  const double pad = largest + step_;
  moving_low_ = moving_low_ - Vec2{pad, pad}, moving_high_ = moving_high_ + Vec2{pad, pad};
}

void PixelField::sample(Vec2 pixel, Vec2& d, Vec2& ddx, Vec2& ddy) const {
  const double fx = (pixel.x - x0_) / step_, fy = (pixel.y - y0_) / step_;
  const int i = std::clamp(int(std::floor(fx)), 0, nx_ - 2), j = std::clamp(int(std::floor(fy)), 0, ny_ - 2);
  const double u = std::clamp(fx - i, 0.0, 1.0), v = std::clamp(fy - j, 0.0, 1.0);
  const Vec2 d00 = node(i, j), d10 = node(i + 1, j), d01 = node(i, j + 1), d11 = node(i + 1, j + 1);
  d = (1 - v) * ((1 - u) * d00 + u * d10) + v * ((1 - u) * d01 + u * d11);
  ddx = (1 / step_) * ((1 - v) * (d10 - d00) + v * (d11 - d01));
  ddy = (1 / step_) * ((1 - u) * (d01 - d00) + u * (d11 - d10));
}

Vec2 PixelField::displacement(Vec2 pixel) const {
  Vec2 d, ddx, ddy;
  sample(pixel, d, ddx, ddy);
  return d;
}

Vec2 PixelField::source(Vec2 pixel, std::optional<Vec2> guess) const {
  if (pixel.x < moving_low_.x || pixel.y < moving_low_.y || pixel.x > moving_high_.x || pixel.y > moving_high_.y)
    return pixel;
  Vec2 p = guess ? *guess : pixel - displacement(pixel);
  for (int iteration = 0; iteration < newton_iterations; ++iteration) {
    Vec2 d, ddx, ddy;
    sample(p, d, ddx, ddy);
    const Vec2 residual = p + d - pixel;
    if (std::abs(residual.x) < newton_tolerance && std::abs(residual.y) < newton_tolerance) break;
    // Solve (I + [ddx ddy]) delta = residual; where the Jacobian is singular, a fixed-point step.
    const double a = 1 + ddx.x, b = ddy.x, c = ddx.y, e = 1 + ddy.y, det = a * e - b * c;
    if (std::abs(det) < 1e-9) {
      p = pixel - d;
      continue;
    }
    p = p - Vec2{(e * residual.x - b * residual.y) / det, (a * residual.y - c * residual.x) / det};
  }
  return p;
}

FieldCheck PixelField::check() const {
  FieldCheck result;
  result.fold_free_scale = std::numeric_limits<double>::infinity();
  for (const Vec2& d : d_) result.max_displacement = std::max(result.max_displacement, norm(d));
  // Within a cell the bilinear field's Jacobian determinant is affine in the cell's coordinates
  // (the uv terms cancel), so its least value is at a corner: each corner's Jacobian, from the
  // cell's differences, is checked, over the cells that meet the image.
  for (int j = 0; j + 1 < ny_; ++j)
    for (int i = 0; i + 1 < nx_; ++i) {
      const Vec2 low{x0_ + i * step_, y0_ + j * step_};
      if (low.x + step_ < 0 || low.y + step_ < 0 || low.x > width_ - 1 || low.y > height_ - 1) continue;
      const Vec2 d00 = node(i, j), d10 = node(i + 1, j), d01 = node(i, j + 1), d11 = node(i + 1, j + 1);
      const Vec2 along_x[2] = {(1 / step_) * (d10 - d00), (1 / step_) * (d11 - d01)};  // at v = 0, 1
      const Vec2 along_y[2] = {(1 / step_) * (d01 - d00), (1 / step_) * (d11 - d10)};  // at u = 0, 1
      for (int v = 0; v < 2; ++v)
        for (int u = 0; u < 2; ++u) {
          const Vec2 ddx = along_x[v], ddy = along_y[u];
          const double det = (1 + ddx.x) * (1 + ddy.y) - ddy.x * ddx.y;
          if (det < result.min_jacobian) result.min_jacobian = det, result.worst = low + Vec2{u * step_, v * step_};
          result.fold_free_scale = std::min(result.fold_free_scale, first_fold(ddx.x, ddy.x, ddx.y, ddy.y));
        }
    }
  return result;
}

PixelField PixelField::scaled(double t) const {
  PixelField out = *this;
  for (Vec2& d : out.d_) d = t * d;
  const double grow = std::max(0.0, std::abs(t) - 1);
  if (grow > 0) {
    // The box was padded by the largest displacement, which grows with t.
    double largest = 0;
    for (Vec2 d : d_) largest = std::max(largest, norm(d));
    out.moving_low_ = out.moving_low_ - Vec2{grow * largest, grow * largest};
    out.moving_high_ = out.moving_high_ + Vec2{grow * largest, grow * largest};
  }
  return out;
}

std::string fold_free_range(const FieldCheck& check, double intensity) {
  if (std::isinf(check.fold_free_scale)) return "at any intensity";
  return fmt::format("up to intensity {:.3g}", check.fold_free_scale * intensity);
}

std::string fold_refusal(const FieldCheck& check, double intensity) {
  return fmt::format("the field folds the image (Jacobian determinant {:.3f} at pixel {:.0f}, {:.0f}); this table on "
                     "this face is fold-free {}",
                     check.min_jacobian, check.worst.x, check.worst.y, fold_free_range(check, intensity));
}
}  // namespace fapkit
