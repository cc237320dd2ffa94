#include "fapkit/tracking/landmark_flow.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "fapkit/core/error.hpp"
#include "fapkit/model/point_alignment.hpp"

namespace fapkit {
namespace {

// Level coordinates: a level's pixel k covers pixels 2k and 2k + 1 of the level below, so a
// point p below is (p + 0.5) / 2 - 0.5 there, and a motion halves.
Vec2 up(Vec2 p) { return {(p.x + 0.5) / 2 - 0.5, (p.y + 0.5) / 2 - 0.5}; }

// Bilinear; the caller keeps p inside [0, width - 1) x [0, height - 1).
double sample(const GreyPyramid::Level& level, Vec2 p) {
  const int x = int(p.x), y = int(p.y);
  const double fx = p.x - x, fy = p.y - y;
  const float* row = level.values.data() + std::size_t(y) * std::size_t(level.width) + std::size_t(x);
  const float* next = row + level.width;
  return (1 - fy) * ((1 - fx) * row[0] + fx * row[1]) + fy * ((1 - fx) * next[0] + fx * next[1]);
}

// Whether the patch of half-width `reach` around p, and one pixel more for its gradients, lies
// inside the level.
bool inside(const GreyPyramid::Level& level, Vec2 p, int reach) {
  const double margin = reach + 1;
  return p.x >= margin && p.y >= margin && p.x < level.width - 1 - margin && p.y < level.height - 1 - margin;
}

Vec2 applied(const LinearMap& m, Vec2 p) { return {m[0] * p.x + m[1] * p.y, m[2] * p.x + m[3] * p.y}; }
double determinant(const LinearMap& m) { return m[0] * m[3] - m[1] * m[2]; }
// The caller keeps the determinant away from 0.
LinearMap inverted(const LinearMap& m) {
  const double det = determinant(m);
  return {m[3] / det, -m[1] / det, -m[2] / det, m[0] / det};
}

// A patch's intensities and gradients, and its structure tensor.
struct Template {
  std::vector<double> value, dx, dy;
  double xx = 0, xy = 0, yy = 0;  // the structure tensor
};

// The patch sampled on the grid `linear` maps from the other frame's pixels: offset o there is
// centre + linear o here; its gradients are along that grid.
Template patch_template(const GreyPyramid::Level& level, Vec2 centre, int window, const LinearMap& linear) {
  Template t;
  const auto at = [&](double i, double j) { return sample(level, centre + applied(linear, {i, j})); };
  for (int j = -window; j <= window; ++j)
    for (int i = -window; i <= window; ++i) {
      const double gx = (at(i + 1, j) - at(i - 1, j)) / 2, gy = (at(i, j + 1) - at(i, j - 1)) / 2;
      t.value.push_back(at(i, j));
      t.dx.push_back(gx);
      t.dy.push_back(gy);
      t.xx += gx * gx, t.xy += gx * gy, t.yy += gy * gy;
    }
  return t;
}

double smaller_eigenvalue(const Template& t) {
  const double half_trace = (t.xx + t.yy) / 2, det = t.xx * t.yy - t.xy * t.xy;
  return half_trace - std::sqrt(std::max(0.0, half_trace * half_trace - det));
}

// The grey crop [x0, x0 + width) x [y0, y0 + height) of a one-channel image.
Image crop(const Image& grey, int x0, int y0, int width, int height) {
  Image out;
  out.width = width, out.height = height, out.channels = 1;
  out.pixels.resize(std::size_t(width) * std::size_t(height));
  for (int y = 0; y < height; ++y)
    std::copy_n(grey.at(x0, y0 + y), width, out.pixels.begin() + std::ptrdiff_t(y) * width);
  return out;
}

double eyes_distance(std::span<const Vec2> points) { return norm(points[45] - points[36]); }

}  // namespace

GreyPyramid grey_pyramid(const Image& grey, int levels) {
  if (grey.channels != 1) throw InvalidArgument({}, "a grey pyramid takes a one-channel image");
  if (levels < 1) throw InvalidArgument({}, "a pyramid has at least one level");
  GreyPyramid pyramid;
  GreyPyramid::Level base;
  base.width = grey.width, base.height = grey.height;
  base.values.resize(grey.pixels.size());
  std::transform(grey.pixels.begin(), grey.pixels.end(), base.values.begin(), [](std::uint8_t v) { return v / 255.0f; });
  pyramid.levels.push_back(std::move(base));
  while (int(pyramid.levels.size()) < levels) {
    const GreyPyramid::Level& below = pyramid.levels.back();
    if (below.width < 2 || below.height < 2) break;
    GreyPyramid::Level level;
    level.width = below.width / 2, level.height = below.height / 2;
    level.values.resize(std::size_t(level.width) * std::size_t(level.height));
    for (int y = 0; y < level.height; ++y)
      for (int x = 0; x < level.width; ++x)
        level.values[std::size_t(y) * std::size_t(level.width) + std::size_t(x)] =
            (below.at(2 * x, 2 * y) + below.at(2 * x + 1, 2 * y) + below.at(2 * x, 2 * y + 1) +
             below.at(2 * x + 1, 2 * y + 1)) /
            4;
    pyramid.levels.push_back(std::move(level));
  }
  return pyramid;
}

std::optional<Vec2> follow_patch(const GreyPyramid& before, const GreyPyramid& after, Vec2 from, Vec2 guess,
                                 const LandmarkFlowOptions& options, const LinearMap& linear) {
  // The template is `before` sampled where `after`'s grid maps back to.
  if (!(std::abs(determinant(linear)) > 1e-6)) return std::nullopt;
  const LinearMap back = inverted(linear);
  // The template's grid reaches this far from its centre (its gradients one step more).
  const int reach = int(std::ceil((options.window + 1) * std::max({std::abs(back[0]) + std::abs(back[1]),
                                                                    std::abs(back[2]) + std::abs(back[3])})));
  const int levels = int(std::min(before.levels.size(), after.levels.size()));
  if (levels == 0) return std::nullopt;
  // The patch's centre on each level, and the motion in the top level's pixels (from the guess),
  // doubled on the way down.
  std::vector<Vec2> centres{from};
  for (int l = 1; l < levels; ++l) centres.push_back(up(centres.back()));
  Vec2 motion = std::ldexp(1.0, 1 - levels) * (guess - from);
  const int window = options.window;
  const double count = double((2 * window + 1) * (2 * window + 1));
  for (int l = levels - 1; l >= 0; --l) {
    const GreyPyramid::Level &a = before.levels[std::size_t(l)], &b = after.levels[std::size_t(l)];
    const Vec2 centre = centres[std::size_t(l)];
    if (!inside(a, centre, reach)) return std::nullopt;
    const Template t = patch_template(a, centre, window, back);
    const double tensor = t.xx * t.yy - t.xy * t.xy;
    if (l == 0 && smaller_eigenvalue(t) / count < options.min_texture) return std::nullopt;
    if (!(tensor > 0)) return std::nullopt;
    for (int iteration = 0; iteration < 20; ++iteration) {
      const Vec2 at = centre + motion;
      if (!inside(b, at, window)) return std::nullopt;
      double ex = 0, ey = 0;
      std::size_t k = 0;
      for (int j = -window; j <= window; ++j)
        for (int i = -window; i <= window; ++i, ++k) {
          const double error = sample(b, {at.x + i, at.y + j}) - t.value[k];
          ex += t.dx[k] * error, ey += t.dy[k] * error;
        }
      // The template's gradients stand for the moved patch's (the inverse compositional step).
      const Vec2 step{(t.yy * ex - t.xy * ey) / tensor, (t.xx * ey - t.xy * ex) / tensor};
      motion = motion - step;
      if (norm(step) < 0.01) break;
    }
    if (l > 0) motion = 2 * motion;
  }
  return from + motion;
}

std::vector<Vec2> LandmarkFlow::refine(const Image& grey, std::span<const Vec2> detected) {
  if (grey.channels != 1) throw InvalidArgument({}, "landmark flow takes grey frames");
  std::vector<Vec2> out(detected.begin(), detected.end());
  followed_ = 0;
  if (detected.size() != 68) return out;
  if (!anchor_ || anchor_->grey.width != grey.width || anchor_->grey.height != grey.height) {
    anchor_ = Anchor{grey, out, out};
    return out;
  }
  const Anchor& anchor = *anchor_;
  const double eyes = eyes_distance(detected);
  if (!(eyes > 0)) return out;
  // How the face turned and grew since the anchor, by the detector's points; the anchor's points
  // moved so are the guesses.
  Vec2 was, is;
  for (std::size_t i = 0; i < detected.size(); ++i) was = was + anchor.detected[i], is = is + detected[i];
  was = (1.0 / double(detected.size())) * was, is = (1.0 / double(detected.size())) * is;
  const LinearMap linear = least_squares_similarity(anchor.detected, was, detected, is).value_or(identity_map);
  const LinearMap inverse = inverted(linear);
  const auto moved = [&](Vec2 p) { return is + applied(linear, p - was); };
  const auto moved_back = [&](Vec2 p) { return was + applied(inverse, p - is); };
  LandmarkFlowOptions options = options_;
  options.window = std::max(2, int(std::lround(options.window_share * eyes)));
  // Levels down to an eyes' distance of about 24 pixels at the top, at least two.
  const int levels = 1 + std::max(1, int(std::floor(std::log2(eyes / 24))));
  // The pixels the patches of both frames reach: the anchor's points and this frame's guesses,
  // grown by the top level's patch and the gate.
  const double scale = std::sqrt(std::abs(determinant(linear)));
  const double reach = (options.window + 3) * std::pow(2.0, levels - 1) * std::max(1.0, 1 / scale) + options.gate * eyes;
  double x0 = grey.width, y0 = grey.height, x1 = 0, y1 = 0;
  for (std::size_t i = 0; i < detected.size(); ++i)
    for (const Vec2 p : {anchor.points[i], detected[i], moved(anchor.points[i])}) {
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
  const int left = std::clamp(int(std::floor(x0 - reach)), 0, grey.width - 1);
  const int top = std::clamp(int(std::floor(y0 - reach)), 0, grey.height - 1);
  const int right = std::clamp(int(std::ceil(x1 + reach)), left + 1, grey.width);
  const int bottom = std::clamp(int(std::ceil(y1 + reach)), top + 1, grey.height);
  const Vec2 origin{double(left), double(top)};
  const GreyPyramid before = grey_pyramid(crop(anchor.grey, left, top, right - left, bottom - top), levels);
  const GreyPyramid after = grey_pyramid(crop(grey, left, top, right - left, bottom - top), levels);
  for (std::size_t i = 0; i < detected.size(); ++i) {
    const Vec2 from = anchor.points[i];
    const std::optional<Vec2> there = follow_patch(before, after, from - origin, moved(from) - origin, options, linear);
    if (!there || norm(*there + origin - detected[i]) > options.gate * eyes) continue;
    // Backwards from where it went, started where the face's motion takes it back to.
    const std::optional<Vec2> back =
        follow_patch(after, before, *there, moved_back(*there + origin) - origin, options, inverse);
    if (!back || norm(*back + origin - from) > options.max_return) continue;
    out[i] = *there + origin;
    ++followed_;
  }
  const double roll = std::atan2(linear[2], linear[0]);
  if (std::abs(std::log(scale)) > std::log(options_.max_scale) || std::abs(roll) > options_.max_roll)
    anchor_ = Anchor{grey, out, std::vector<Vec2>(detected.begin(), detected.end())};
  return out;
}

}  // namespace fapkit
