#include "fapkit/pictures/warp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fapkit/core/error.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "pictures/field_lines.hpp"
#include "pictures/outline.hpp"
#include "pictures/raster.hpp"

namespace fapkit {
namespace {

constexpr int lattice_margin = 2;           // nodes beyond each edge of the image
constexpr double default_nodes_per_unit = 32;  // lattice nodes per half pupil distance
constexpr int newton_iterations = 24;
constexpr double newton_tolerance = 1e-4;  // pixels

// A displacement in the pupil frame as pixels: the linear part of the frame's inverse, y flipped.
// Zero stays exactly zero.
Vec2 pixel_offset(const PupilFrame& pupils, Vec2 d) {
  const Vec2 axis = pupils.axis();
  const Vec2 model = pupils.scale() * (d.x * axis + d.y * Vec2{-axis.y, axis.x});
  return {model.x, -model.y};
}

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

std::vector<FieldAnchor> ImageFace::anchors() const {
  std::vector<FieldAnchor> out;
  for (std::size_t i = 0; i < pixels.size(); ++i)
    if (pixels[i] && regions[i] > 0) out.push_back({to_normalised(*pixels[i]), regions[i], names[i]});
  return out;
}

ImageFace locate_face(const LandmarkFrame& frame, const LandmarkLayout& layout, int width, int height) {
  ImageFace face{width, height, landmark_pupil_frame(frame, layout), {}, {}, {}};
  std::size_t outside = 0, first = 0;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    face.regions.push_back(i < layout.landmarks.size() ? layout.landmarks[i].region : 0);
    face.names.push_back(landmark_name(layout, i));
    face.pixels.push_back(std::nullopt);
    const auto& p = frame.points[i];
    if (!p) continue;
    const Vec2 pixel{p->x, -p->y};
    face.pixels.back() = pixel;
    if (pixel.x < -0.5 || pixel.y < -0.5 || pixel.x > width - 0.5 || pixel.y > height - 0.5)
      if (outside++ == 0) first = i;
  }
  if (outside > 0) {
    const Vec2 p = *face.pixels[first];
    throw ParseError(frame.where, fmt::format("{} of {} landmarks lie outside the {}x{} image (landmark {} at ({:.1f}, {:.1f})): "
                                              "the landmarks are of another image, or of this one at another size",
                                              outside, frame.count(), width, height, first, p.x, p.y));
  }
  return face;
}

ImageFace read_image_face(const std::string& path, int width, int height, const std::optional<std::string>& layout,
                          const WarningSink& warnings, const LandmarkDetector& detector) {
  LandmarkInput input;
  input.read.warnings = warnings;
  input.read.detector = detector;
  input.read.frontalise = false;
  input.read.image_size = ImageSize{double(width), double(height)};
  input.layout = layout;
  const LandmarkFileSet set = read_landmark_set(path, input);
  if (set.format == LandmarkFormat::fp_csv || set.format == LandmarkFormat::fp_sequence)
    throw ParseError({path}, fmt::format("a {} file holds points in fapkit's frame, not in image pixels: give the image's "
                                         "landmarks as .pts, CK+ text, OpenFace CSV or MediaPipe",
                                         to_string(set.format)));
  return locate_face(set.frame, set.layout, width, height);
}

std::vector<std::optional<Vec2>> moved_landmarks(const ImageFace& face, const Fdt& table, double intensity) {
  const std::vector<FieldAnchor> anchors = face.anchors();
  const TableTransfer transfer = transfer_table(table, anchor_points(anchors));
  std::vector<std::optional<Vec2>> out = face.pixels;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] && face.regions[i] > 0) {
      const Vec2 d = transfer.regions[std::size_t(face.regions[i] - 1)].displacement(face.to_normalised(*out[i]));
      *out[i] = *out[i] + pixel_offset(face.pupils, intensity * d);
    }
  return out;
}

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
      const Vec2 d = pixel_offset(face.pupils, field.displacement(face.to_normalised(pixel)));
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

Image warp_image(const Image& image, const PixelField& field) {
  if (image.width != field.width() || image.height != field.height())
    throw InvalidArgument({}, fmt::format("a field over {}x{} pixels cannot warp an image of {}x{}", field.width(),
                                          field.height(), image.width, image.height));
  Image out = image;
  const int channels = image.channels;
  for (int y = 0; y < image.height; ++y) {
    // Newton starts from the neighbour's answer, one pixel on: a few steps fewer than from q - d(q).
    std::optional<Vec2> guess;
    for (int x = 0; x < image.width; ++x) {
      const Vec2 q{double(x), double(y)};
      const Vec2 p = field.source(q, guess);
      guess.reset();
      if (p == q) continue;
      guess = p + Vec2{1, 0};
      const double fx = std::clamp(p.x, 0.0, double(image.width - 1)), fy = std::clamp(p.y, 0.0, double(image.height - 1));
      const int x0 = std::min(int(fx), image.width - 2 < 0 ? 0 : image.width - 2);
      const int y0 = std::min(int(fy), image.height - 2 < 0 ? 0 : image.height - 2);
      const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
      const double u = fx - x0, v = fy - y0;
      const std::uint8_t *p00 = image.at(x0, y0), *p10 = image.at(x1, y0), *p01 = image.at(x0, y1), *p11 = image.at(x1, y1);
      std::uint8_t* target = out.at(x, y);
      for (int c = 0; c < channels; ++c) {
        const double value = (1 - v) * ((1 - u) * p00[c] + u * p10[c]) + v * ((1 - u) * p01[c] + u * p11[c]);
        target[c] = std::uint8_t(std::clamp(std::lround(value), 0L, 255L));
      }
    }
  }
  return out;
}

namespace {

std::vector<Vec2> in_pixels(const ImageFace& face, std::vector<Vec2> points) {
  for (Vec2& p : points) p = face.to_pixel(p);
  return points;
}

}  // namespace

Image draw_field_overlay(const Image& image, const ImageFace& face, const DeformationField& field) {
  Image out = to_colour(image);
  const double line = std::max(1.0, face.pupils.scale() / 40);
  // Grid lines 0.2 apart, or further (in steps of 0.1) where that would be closer than 10 pixels.
  const double spacing = std::max(0.2, 0.1 * std::ceil(10 / face.pupils.scale() / 0.1));
  for (const auto& path : detail::face_grid(field, spacing))
    detail::draw_polyline(out, in_pixels(face, path), false, {{255, 255, 255}, 0.55, 0.8 * line});
  for (const auto& outline : detail::region_outlines(field))
    detail::draw_polyline(out, in_pixels(face, outline.path), true, {detail::region_colour(outline.region), 1, line});
  return out;
}

FaceWarp::FaceWarp(Image image, ImageFace face, const Fdt& table, WarpOptions options)
    : image_(std::move(image)),
      face_(std::move(face)),
      table_(table),
      options_(options),
      field_(DeformationField(face_.anchors(), table_, options_.intensity, options_.field), face_, options_.step),
      check_(field_.check()) {
  if (image_.width != face_.width || image_.height != face_.height)
    throw InvalidArgument({}, fmt::format("the face was located in a {}x{} image, not in this {}x{} one", face_.width,
                                          face_.height, image_.width, image_.height));
}

Image FaceWarp::picture(double fraction) const {
  Image warped = warp_image(image_, fraction == 1 ? field_ : field_.scaled(fraction));
  if (options_.grid)
    warped = draw_field_overlay(
        warped, face_, DeformationField(face_.anchors(), table_, options_.intensity * fraction, options_.field));
  if (!options_.side_by_side) return warped;
  const Image neutral =
      options_.grid ? draw_field_overlay(image_, face_, DeformationField(face_.anchors(), Fdt{}, 1, options_.field)) : image_;
  return side_by_side(neutral, warped);
}

Image side_by_side(const Image& left, const Image& right, int gap) {
  if (left.width != right.width || left.height != right.height || left.channels != right.channels || gap < 0)
    throw InvalidArgument({}, "side_by_side takes two images of one size and channel count");
  Image out = blank_image(2 * left.width + gap, left.height, left.channels, 255);
  const std::size_t row = std::size_t(left.width) * std::size_t(left.channels);
  for (int y = 0; y < left.height; ++y) {
    std::copy_n(left.at(0, y), row, out.at(0, y));
    std::copy_n(right.at(0, y), row, out.at(left.width + gap, y));
  }
  return out;
}

}  // namespace fapkit
