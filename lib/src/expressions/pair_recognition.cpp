#include "fapkit/expressions/pair_recognition.hpp"

#include <algorithm>
#include <cmath>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_set.hpp"

namespace fapkit {

std::vector<std::optional<Vec2>> landmark_pair_motion(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                                      const LandmarkLayout& layout, PupilSource pupils) {
  check_landmarks(neutral, layout);
  check_landmarks(expressive, layout);
  const PupilFrame from = landmark_pupil_frame(neutral, layout);
  const PupilFrame to = pupils == PupilSource::neutral ? from
                        : pupils == PupilSource::own   ? landmark_pupil_frame(expressive, layout)
                                                       : aligned_pupil_frame(expressive, neutral, layout);
  std::vector<std::optional<Vec2>> motion(neutral.points.size());
  for (std::size_t i = 0; i < neutral.points.size() && i < expressive.points.size(); ++i)
    if (neutral.points[i] && expressive.points[i] && i < layout.landmarks.size() && layout.landmarks[i].region > 0)
      motion[i] = to.forward(*expressive.points[i]) - from.forward(*neutral.points[i]);
  return motion;
}

namespace {

// The point `index` of a comparison: its displacements, and where it is and its share of the
// noise where a noise is given.
WeightedMotion weighted_motion(Vec2 input, Vec2 table, std::size_t index, const MotionNoise* noise) {
  WeightedMotion point{input, table};
  if (noise) {
    if (index < noise->at.size() && noise->at[index]) point.at = *noise->at[index];
    if (index < noise->variance_share.size()) point.variance_share = noise->variance_share[index];
  }
  return point;
}

std::optional<AlignedNoise> noise_of(const MotionNoise* noise) {
  return noise ? std::optional<AlignedNoise>(noise->noise) : std::nullopt;
}

}  // namespace

std::optional<PairNoise> pair_motion_noise(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                           const LandmarkLayout& layout) {
  const auto noise = rigid_landmark_noise(expressive, neutral, layout);
  if (!noise) return std::nullopt;
  const PupilFrame frame = landmark_pupil_frame(neutral, layout);
  std::vector<std::optional<Vec2>> at(neutral.points.size());
  for (std::size_t i = 0; i < at.size(); ++i)
    if (neutral.points[i]) at[i] = frame.forward(*neutral.points[i]);
  PairNoise pair{{*noise, at, {}}, {*noise, feature_point_values(at, layout), {}}};
  for (const std::size_t count : feature_point_landmark_counts(layout))
    pair.by_point.variance_share.push_back(count > 0 ? 1.0 / double(count) : 1.0);
  return pair;
}

IntensityFit fit_landmark_intensity(const std::vector<std::optional<Vec2>>& motion,
                                    const std::vector<std::optional<Vec2>>& table, const LandmarkLayout& layout,
                                    PointWeights weights, const MotionNoise* noise) {
  const std::size_t count = std::min(motion.size(), table.size());
  const auto both = [&](std::size_t i) { return i < layout.landmarks.size() && motion[i] && table[i]; };
  std::vector<WeightedMotion> points;
  std::vector<int> regions;
  for (std::size_t i = 0; i < count; ++i)
    if (both(i)) {
      points.push_back(weighted_motion(*motion[i], *table[i], i, noise));
      regions.push_back(layout.landmarks[i].region);
    }
  return fit_weighted_intensity(std::move(points), regions, weights, noise_of(noise));
}

IntensityFit fit_feature_point_intensity(const std::vector<std::optional<Vec2>>& motion,
                                         const std::vector<std::optional<Vec2>>& table,
                                         const std::bitset<feature_point_count>& known, PointWeights weights,
                                         const MotionNoise* noise) {
  std::vector<WeightedMotion> points;
  std::vector<int> regions;
  for (std::size_t point = 0; point < motion.size() && point < table.size(); ++point) {
    const int region = default_regions().owner(int(point));
    if (known[point] && motion[point] && table[point] && region > 0) {
      points.push_back(weighted_motion(*motion[point], *table[point], point, noise));
      regions.push_back(region);
    }
  }
  return fit_weighted_intensity(std::move(points), regions, weights, noise_of(noise));
}

PairClassifier::PairClassifier(ExpressionLibrary library, PairClassifyOptions options)
    : library_(std::move(library)), options_(options), fap_carried_(fap_carried_points(default_rig())) {}

Classification PairClassifier::classify(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                        const LandmarkLayout& layout) const {
  const std::vector<std::optional<Vec2>> motion = landmark_pair_motion(neutral, expressive, layout, options_.pupils);
  double largest = 0;
  for (const auto& d : motion)
    if (d) largest = std::max(largest, norm(*d));
  // With aligned pupils the rigid landmarks' residual is the motion's measurement noise; the own
  // pupils add their frame's error to every point, which only the residual's median sees.
  const std::optional<PairNoise> noise =
      options_.pupils == PupilSource::aligned ? pair_motion_noise(neutral, expressive, layout) : std::nullopt;
  const MotionNoise* by_landmark = noise ? &noise->by_landmark : nullptr;
  const MotionNoise* by_point = noise ? &noise->by_point : nullptr;
  const std::vector<std::optional<Vec2>> motion_by_point = feature_point_values(motion, layout);
  std::vector<ExpressionMatch> matches;
  for (const Fdt& table : library_.tables()) {
    const std::vector<std::optional<Vec2>> displacements = fdt_landmark_displacements(table, neutral, layout);
    const IntensityFit fit =
        table.points == FittedPoints::fap
            ? fit_feature_point_intensity(motion_by_point, feature_point_values(displacements, layout), fap_carried_,
                                          options_.classify.weights, by_point)
            : fit_landmark_intensity(motion, displacements, layout, options_.classify.weights, by_landmark);
    matches.push_back({table.expression, fit.distance, fit.intensity, fit.points, unknown_limit(fit, table_spread(table))});
  }
  return ranked_classification(std::move(matches), largest, options_.classify);
}

}  // namespace fapkit
