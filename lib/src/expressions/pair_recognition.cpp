#include "fapkit/expressions/pair_recognition.hpp"

#include <algorithm>
#include <cmath>

#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_set.hpp"

namespace fapkit {

std::vector<std::optional<Vec2>> landmark_pair_motion(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                                      const LandmarkLayout& layout, PupilSource pupils) {
  check_landmarks(neutral, layout);
  check_landmarks(expressive, layout);
  const PupilFrame from = landmark_pupil_frame(neutral, layout);
  const PupilFrame to = pupils == PupilSource::own ? landmark_pupil_frame(expressive, layout) : from;
  std::vector<std::optional<Vec2>> motion(neutral.points.size());
  for (std::size_t i = 0; i < neutral.points.size() && i < expressive.points.size(); ++i)
    if (neutral.points[i] && expressive.points[i] && i < layout.landmarks.size() && layout.landmarks[i].region > 0)
      motion[i] = to.forward(*expressive.points[i]) - from.forward(*neutral.points[i]);
  return motion;
}

IntensityFit fit_landmark_intensity(const std::vector<std::optional<Vec2>>& motion,
                                    const std::vector<std::optional<Vec2>>& table, const LandmarkLayout& layout,
                                    PointWeights weights) {
  const std::size_t count = std::min(motion.size(), table.size());
  const auto both = [&](std::size_t i) { return i < layout.landmarks.size() && motion[i] && table[i]; };
  std::vector<WeightedMotion> points;
  std::vector<int> regions;
  for (std::size_t i = 0; i < count; ++i)
    if (both(i)) {
      points.push_back({*motion[i], *table[i]});
      regions.push_back(layout.landmarks[i].region);
    }
  if (weights == PointWeights::per_region) {
    const std::vector<double> shares = region_weights(regions);
    for (std::size_t k = 0; k < points.size(); ++k) points[k].weight = shares[k];
  }
  return fit_weighted_intensity(points);
}

PairClassifier::PairClassifier(ExpressionLibrary library, PairClassifyOptions options)
    : library_(std::move(library)), options_(options) {}

Classification PairClassifier::classify(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                        const LandmarkLayout& layout) const {
  const std::vector<std::optional<Vec2>> motion = landmark_pair_motion(neutral, expressive, layout, options_.pupils);
  double largest = 0;
  for (const auto& d : motion)
    if (d) largest = std::max(largest, norm(*d));
  std::vector<ExpressionMatch> matches;
  for (const Fdt& table : library_.tables()) {
    const IntensityFit fit = fit_landmark_intensity(motion, fdt_landmark_displacements(table, neutral, layout), layout,
                                                    options_.classify.weights);
    matches.push_back({table.expression, fit.distance, fit.intensity, fit.points, unknown_limit(fit, table_spread(table))});
  }
  return ranked_classification(std::move(matches), largest, options_.classify);
}

}  // namespace fapkit
