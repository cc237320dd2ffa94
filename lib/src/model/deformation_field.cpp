#include "fapkit/model/deformation_field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fapkit/core/error.hpp"
#include "fapkit/model/fold.hpp"
#include "fapkit/model/intensity.hpp"

namespace fapkit {
namespace {

constexpr double cutoff_reaches = 6;     // phi(6 s) = exp(-18) / 6^1.75 < 1e-9
constexpr double coincident = 1e-9;      // in reaches: closer than this is "at the anchor"
constexpr double bone_clearance = 0.02;  // in reaches: bones of two regions closer than this meet
constexpr double longest_bone = 2;       // in reaches: a longer span between anchors is not a bone
// phi's power of s / r. The inverse square (2) turns from one region to the next within the
// middle of their gap: the field's slope there is twice the mean, and two neighbours moving
// against each other by half their gap fold it. Lower powers spread the turn over the gap but
// let a region reach further behind its neighbour (a barely open mouth's upper lip pulls on the
// inside of the lower lip, which moves the other way). 1.75: measured with the library's tables
// on the default portrait (its feature points and dlib's landmarks) and a photograph (docs/warp.md).
constexpr double kernel_power = 1.75;
// Inside another region's hull a region's weight is damped by exp(-depth / damping), depth the
// distance to that hull's edge and damping this many reaches: a region's reach stops at its
// neighbour's landmarks (an opening mouth's upper lip stays out of the lower lip). The identity's
// weight is damped so inside every hull: the skin between a region's landmarks moves with them.
constexpr double hull_damping = 0.25;
// In reaches: an anchor the table does not know, this near the hull of those it knows, is held
// as they are (the damping's distance: where a neighbour's reach stops).
constexpr double near_known = hull_damping;

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Squared distance between segments ab and cd (either may have no length).
double squared_gap(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0;
  return std::min({squared_distance_to_segment(a, c, d), squared_distance_to_segment(b, c, d),
                   squared_distance_to_segment(c, a, b), squared_distance_to_segment(d, a, b)});
}

}  // namespace

std::array<std::vector<NamedPoint>, region_count> anchor_points(const std::vector<FieldAnchor>& anchors) {
  std::array<std::vector<NamedPoint>, region_count> named;
  for (const FieldAnchor& anchor : anchors)
    if (anchor.region >= 1 && anchor.region <= region_count)
      named[std::size_t(anchor.region - 1)].push_back({anchor.name, anchor.position});
  return named;
}

DeformationField::DeformationField(std::vector<FieldAnchor> anchors, const Fdt& table, double intensity,
                                   FieldOptions options)
    : anchors_(std::move(anchors)), intensity_(intensity), options_(options) {
  check_intensity(intensity);
  if (!(options.reach > 0) || !std::isfinite(options.reach))
    throw InvalidArgument({}, fmt::format("the field's reach must be positive, not {}", options.reach));
  const double inf = std::numeric_limits<double>::infinity();
  low_ = {inf, inf}, high_ = {-inf, -inf};
  for (const FieldAnchor& anchor : anchors_) {
    if (anchor.region < 1 || anchor.region > region_count)
      throw InvalidArgument({}, fmt::format("a field anchor in region {}: regions are 1..16", anchor.region));
    if (!finite(anchor.position)) throw InvalidArgument({}, "a field anchor is not finite");
    low_ = {std::min(low_.x, anchor.position.x), std::min(low_.y, anchor.position.y)};
    high_ = {std::max(high_.x, anchor.position.x), std::max(high_.y, anchor.position.y)};
  }
  if (anchors_.empty()) low_ = high_ = {0, 0};
  transfer_ = transfer_table(table, anchor_points(anchors_));
  build_skeleton();
  const double margin = cutoff_reaches * options.reach;
  low_ = low_ - Vec2{margin, margin}, high_ = high_ + Vec2{margin, margin};
}

void DeformationField::build_skeleton() {
  // Per region, the convex hull of its held anchors (known, or near those) and their minimum
  // spanning tree (Prim), as segments; a lone anchor is a segment of no length.
  std::vector<Bone> bones;
  for (int region = 1; region <= region_count; ++region) {
    std::vector<Vec2> points;
    for (const FieldAnchor& anchor : anchors_)
      if (anchor.region == region && anchor.known) points.push_back(anchor.position);
    // An unknown anchor within a quarter reach of the known ones' hull is held too: there the
    // map barely extrapolates (the upper lip's 8.9 and 8.10 on its cupid's bow, between the
    // known 8.1 and 8.5 / 8.6, which left unheld stayed behind them: the outline zigzagged).
    std::vector<Vec2>& hull = hulls_[std::size_t(region - 1)];
    hull = convex_hull(points);
    const std::size_t known = points.size();
    if (!hull.empty())
      for (const FieldAnchor& anchor : anchors_)
        if (anchor.region == region && !anchor.known &&
            norm(anchor.position - nearest_in_hull(hull, anchor.position)) <= near_known * options_.reach)
          points.push_back(anchor.position);
    if (points.size() > known) hull = convex_hull(points);
    if (points.size() == 1) bones.push_back({points[0], points[0], region});
    if (points.size() < 2) continue;
    std::vector<bool> in(points.size(), false);
    std::vector<double> best(points.size(), std::numeric_limits<double>::infinity());
    std::vector<std::size_t> from(points.size(), 0);
    best[0] = 0;
    for (std::size_t added = 0; added < points.size(); ++added) {
      std::size_t next = points.size();
      for (std::size_t i = 0; i < points.size(); ++i)
        if (!in[i] && (next == points.size() || best[i] < best[next])) next = i;
      in[next] = true;
      if (added > 0) bones.push_back({points[from[next]], points[next], region});
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec2 d = points[i] - points[next];
        if (!in[i] && dot(d, d) < best[i]) best[i] = dot(d, d), from[i] = next;
      }
    }
  }
  // A minimum spanning tree joins far anchors too (region 3's nose bridge to its hairline point,
  // across the glabella between the brows, off the midline): along such a span the region's
  // landmarks say nothing of its motion, and holding it there folds the skin its neighbours move
  // onto it. Spans over longest_bone reaches are left out; their ends stay as points.
  const double longest = longest_bone * options_.reach;
  std::vector<Bone> joined;
  for (const Bone& bone : bones) {
    if (norm(bone.b - bone.a) <= longest) {
      joined.push_back(bone);
      continue;
    }
    joined.push_back({bone.a, bone.a, bone.region});
    joined.push_back({bone.b, bone.b, bone.region});
  }
  bones = std::move(joined);
  // Where a bone meets or crosses another region's (a closed mouth's lip lines, which share
  // their points), the two regions' weights would both be infinite along one bone and not the
  // other: the field would jump. Such bones are left out; their ends stay as points.
  const double touch2 = bone_clearance * bone_clearance * options_.reach * options_.reach;
  std::vector<bool> crossed(bones.size(), false);
  for (std::size_t i = 0; i < bones.size(); ++i)
    for (std::size_t j = i + 1; j < bones.size(); ++j)
      if (bones[i].region != bones[j].region &&
          squared_gap(bones[i].a, bones[i].b, bones[j].a, bones[j].b) < touch2) {
        // A lone point is not broken further.
        crossed[i] = crossed[i] || !(bones[i].a == bones[i].b);
        crossed[j] = crossed[j] || !(bones[j].a == bones[j].b);
      }
  skeleton_.clear();
  for (std::size_t i = 0; i < bones.size(); ++i) {
    if (!crossed[i]) {
      skeleton_.push_back(bones[i]);
      continue;
    }
    skeleton_.push_back({bones[i].a, bones[i].a, bones[i].region});
    skeleton_.push_back({bones[i].b, bones[i].b, bones[i].region});
  }
}

// Calls visit(weights) with the 17 weights at q (identity first), normalised.
template <class Visit>
void DeformationField::visit_weights(Vec2 q, Visit&& visit) const {
  // Each region's distance: to the nearest of its bones.
  std::array<double, region_count + 1> r2;
  r2.fill(std::numeric_limits<double>::infinity());
  for (const Bone& bone : skeleton_) {
    double& nearest = r2[std::size_t(bone.region)];
    nearest = std::min(nearest, squared_distance_to_segment(q, bone.a, bone.b));
  }
  // How deep q lies in each region's hull (0 outside it).
  std::array<double, region_count + 1> depth{};
  double total_depth = 0;
  for (std::size_t k = 1; k < depth.size(); ++k) {
    const std::vector<Vec2>& hull = hulls_[k - 1];
    if (hull.size() < 3) continue;
    bool inside = true;
    double edge2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < hull.size() && inside; ++i) {
      const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
      inside = cross(a, b, q) >= 0;
      edge2 = std::min(edge2, squared_distance_to_segment(q, a, b));
    }
    if (inside) depth[k] = std::sqrt(edge2), total_depth += depth[k];
  }
  std::array<double, region_count + 1> w{};
  const double s2 = options_.reach * options_.reach, cut2 = cutoff_reaches * cutoff_reaches * s2;
  const double damping = hull_damping * options_.reach;
  const double at2 = coincident * coincident * s2;
  // On the skeleton: its region alone (regions whose bones coincide there share equally).
  bool on_skeleton = false;
  for (std::size_t k = 1; k < w.size(); ++k)
    if (r2[k] <= at2) w[k] = 1, on_skeleton = true;
  if (!on_skeleton) {
    w[0] = std::exp(-total_depth / damping);
    for (std::size_t k = 1; k < w.size(); ++k)
      if (r2[k] <= cut2)
        w[k] = std::pow(s2 / r2[k], 0.5 * kernel_power) * std::exp(-0.5 * r2[k] / s2 - (total_depth - depth[k]) / damping);
  }
  double sum = 0;
  for (double v : w) sum += v;
  for (double& v : w) v /= sum;
  visit(w);
}

std::array<double, region_count + 1> DeformationField::weights(Vec2 q) const {
  std::array<double, region_count + 1> out{};
  visit_weights(q, [&](const auto& w) { out = w; });
  return out;
}

Vec2 DeformationField::displacement(Vec2 q) const {
  if (q.x < low_.x || q.y < low_.y || q.x > high_.x || q.y > high_.y) return {0, 0};
  Vec2 d;
  visit_weights(q, [&](const auto& w) {
    for (int k = 1; k <= region_count; ++k)
      if (w[std::size_t(k)] > 0) d = d + w[std::size_t(k)] * transfer_.regions[std::size_t(k - 1)].displacement(q);
  });
  return intensity_ * d;
}

}  // namespace fapkit
