#include "fapkit/pictures/pixel_field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fapkit/core/error.hpp"

namespace fapkit {
namespace {

constexpr int lattice_margin = 2;           // nodes beyond each edge of the image
constexpr double default_nodes_per_unit = 32;  // lattice nodes per half pupil distance
constexpr int newton_iterations = 24;
constexpr double newton_tolerance = 1e-4;  // pixels
// A lattice cell is sampled again at pixel resolution where the field bends there (a second
// difference of the displacement between nodes of this share of the finer spacing: a step the
// lattice spreads over the cell may fold between the pixels in it) or where the lattice squeezes
// the picture to this determinant or less (a little bend there folds it).
constexpr double bend_share = 0.25;
constexpr double squeezed = 0.5;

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

// The bilinear field over a square cell of side h, from its corners' displacements: its least
// Jacobian determinant (exact: within the cell it is affine in the cell's coordinates, the uv
// terms cancel, so least at a corner), that corner, the smallest factor that folds the cell, and
// the displacement's largest change along an edge.
struct CellMinimum {
  double jacobian = std::numeric_limits<double>::infinity();
  Vec2 where;
  double fold_free_scale = std::numeric_limits<double>::infinity();
  double jump = 0;
};

CellMinimum cell_minimum(Vec2 d00, Vec2 d10, Vec2 d01, Vec2 d11, Vec2 low, double h) {
  const Vec2 along_x[2] = {d10 - d00, d11 - d01};  // at v = 0, 1
  const Vec2 along_y[2] = {d01 - d00, d11 - d10};  // at u = 0, 1
  CellMinimum m;
  for (int v = 0; v < 2; ++v)
    for (int u = 0; u < 2; ++u) {
      const Vec2 ddx = (1 / h) * along_x[v], ddy = (1 / h) * along_y[u];
      const double det = (1 + ddx.x) * (1 + ddy.y) - ddy.x * ddx.y;
      if (det < m.jacobian) m.jacobian = det, m.where = low + Vec2{u * h, v * h};
      m.fold_free_scale = std::min(m.fold_free_scale, first_fold(ddx.x, ddy.x, ddx.y, ddy.y));
    }
  for (const Vec2& change : {along_x[0], along_x[1], along_y[0], along_y[1]}) m.jump = std::max(m.jump, norm(change));
  return m;
}

Vec2 pixel_displacement(const DeformationField& field, const ImageFace& face, Vec2 pixel) {
  return face.to_pixel_offset(field.displacement(face.to_normalised(pixel)));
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
      const Vec2 d = pixel_displacement(field, face, pixel);
      d_[std::size_t(j) * std::size_t(nx_) + std::size_t(i)] = d;
      if (d.x == 0 && d.y == 0) continue;
      largest = std::max(largest, norm(d));
      moving_low_ = {std::min(moving_low_.x, pixel.x), std::min(moving_low_.y, pixel.y)};
      moving_high_ = {std::max(moving_high_.x, pixel.x), std::max(moving_high_.y, pixel.y)};
    }
  // A pixel further than the largest displacement (and a cell) from every moving node keeps its place.
  const double pad = largest + step_;
  moving_low_ = moving_low_ - Vec2{pad, pad}, moving_high_ = moving_high_ + Vec2{pad, pad};
  // Divided into whole parts of a pixel or less; a lattice of a pixel or finer is the picture's resolution.
  const int subdivision = int(std::ceil(step_));
  if (subdivision > 1 && largest > 0) choose_fast_cells(subdivision);
  if (!fast_cells_.empty()) dense_ = std::make_shared<const Dense>(Dense{field, face});
}

bool PixelField::meets_image(Vec2 low, double size) const {
  return low.x + size >= 0 && low.y + size >= 0 && low.x <= width_ - 1 && low.y <= height_ - 1;
}

void PixelField::choose_fast_cells(int subdivision) {
  subdivision_ = subdivision;
  const double bent = bend_share * step_ / subdivision;
  // Each node's largest second difference, along x or y (0 on the lattice's border).
  std::vector<double> bend(d_.size(), 0);
  for (int j = 1; j + 1 < ny_; ++j)
    for (int i = 1; i + 1 < nx_; ++i) {
      const Vec2 twice = 2 * node(i, j);
      bend[std::size_t(j) * std::size_t(nx_) + std::size_t(i)] =
          std::max(norm(node(i + 1, j) - twice + node(i - 1, j)), norm(node(i, j + 1) - twice + node(i, j - 1)));
    }
  const auto bend_at = [&](int i, int j) { return bend[std::size_t(j) * std::size_t(nx_) + std::size_t(i)]; };
  for (int j = 0; j + 1 < ny_; ++j)
    for (int i = 0; i + 1 < nx_; ++i) {
      const Vec2 low{x0_ + i * step_, y0_ + j * step_};
      if (!meets_image(low, step_)) continue;
      const bool bends = std::max({bend_at(i, j), bend_at(i + 1, j), bend_at(i, j + 1), bend_at(i + 1, j + 1)}) >= bent;
      if (bends ||
          cell_minimum(node(i, j), node(i + 1, j), node(i, j + 1), node(i + 1, j + 1), low, step_).jacobian <= squeezed)
        fast_cells_.push_back(std::size_t(j) * std::size_t(nx_ - 1) + std::size_t(i));
    }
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

FieldCheck PixelField::lattice_check() const {
  FieldCheck result;
  result.fold_free_scale = std::numeric_limits<double>::infinity();
  result.resolution = step_;
  for (const Vec2& d : d_) result.max_displacement = std::max(result.max_displacement, norm(d));
  for (int j = 0; j + 1 < ny_; ++j)
    for (int i = 0; i + 1 < nx_; ++i) {
      const Vec2 low{x0_ + i * step_, y0_ + j * step_};
      if (!meets_image(low, step_)) continue;
      const CellMinimum cell = cell_minimum(node(i, j), node(i + 1, j), node(i, j + 1), node(i + 1, j + 1), low, step_);
      if (cell.jacobian < result.min_jacobian) result.min_jacobian = cell.jacobian, result.worst = cell.where, result.jump = cell.jump;
      result.fold_free_scale = std::min(result.fold_free_scale, cell.fold_free_scale);
    }
  result.lattice_jacobian = result.min_jacobian;
  return result;
}

FieldCheck PixelField::check() const {
  FieldCheck result = lattice_check();
  if (!dense_) return result;
  const int n = subdivision_;
  const double fine = step_ / n;
  const auto at = [n](int a, int b) { return std::size_t(b) * std::size_t(n + 1) + std::size_t(a); };
  std::vector<Vec2> samples(std::size_t(n + 1) * std::size_t(n + 1));
  for (const std::size_t cell : fast_cells_) {
    const int i = int(cell % std::size_t(nx_ - 1)), j = int(cell / std::size_t(nx_ - 1));
    const Vec2 low{x0_ + i * step_, y0_ + j * step_};
    const double lattice =
        cell_minimum(node(i, j), node(i + 1, j), node(i, j + 1), node(i + 1, j + 1), low, step_).jacobian;
    // The cell's corners are its nodes; between them, the dense field.
    for (int b = 0; b <= n; ++b)
      for (int a = 0; a <= n; ++a) {
        if ((a == 0 || a == n) && (b == 0 || b == n)) {
          samples[at(a, b)] = node(i + a / n, j + b / n);
          continue;
        }
        const Vec2 pixel = low + Vec2{a * fine, b * fine};
        samples[at(a, b)] = dense_scale_ * pixel_displacement(dense_->field, dense_->face, pixel);
      }
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        const Vec2 part_low = low + Vec2{a * fine, b * fine};
        if (!meets_image(part_low, fine)) continue;
        const CellMinimum part = cell_minimum(samples[at(a, b)], samples[at(a + 1, b)], samples[at(a, b + 1)],
                                              samples[at(a + 1, b + 1)], part_low, fine);
        result.fold_free_scale = std::min(result.fold_free_scale, part.fold_free_scale);
        if (part.jacobian < result.min_jacobian)
          result.min_jacobian = part.jacobian, result.worst = part.where, result.resolution = fine,
          result.jump = part.jump, result.lattice_jacobian = lattice;
      }
  }
  return result;
}

PixelField PixelField::scaled(double t) const {
  PixelField out = *this;
  for (Vec2& d : out.d_) d = t * d;
  out.dense_scale_ = t * dense_scale_;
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

std::string determinant_text(double determinant) {
  if (determinant != 0 && std::abs(determinant) < 0.0005) return fmt::format("{:.2g}", determinant);
  return fmt::format("{:.3f}", determinant);
}

std::string fold_free_range(const FieldCheck& check, double intensity) {
  if (std::isinf(check.fold_free_scale)) return "at any intensity";
  const double bound = check.fold_free_scale * intensity;
  std::string said = fmt::format("{:.3g}", bound);
  // A bound just below the intensity is said with the digits that keep it below: a field refused
  // as folding is not "fold-free up to" the intensity it was refused at.
  for (int digits = 4; bound < intensity && std::stod(said) >= intensity && digits <= 17; ++digits)
    said = fmt::format("{:.{}g}", bound, digits);
  return "up to intensity " + said;
}

std::string fold_refusal(const FieldCheck& check, double intensity) {
  // Where the lattice smooths a step, its own determinant there stays positive: the picture shows
  // the step that folds between pixels as a crease.
  const std::string smoothed =
      check.lattice_jacobian > 0
          ? fmt::format(", a step the warp's lattice smooths to a determinant of {}", determinant_text(check.lattice_jacobian))
          : std::string();
  return fmt::format("the field folds the image (Jacobian determinant {} at pixel {:.0f}, {:.0f}: the displacement "
                     "changes by {:.2f} px between samples {:.2f} px apart{}); this table on this face is fold-free {}",
                     determinant_text(check.min_jacobian), check.worst.x, check.worst.y, check.jump, check.resolution, smoothed,
                     fold_free_range(check, intensity));
}
}  // namespace fapkit
