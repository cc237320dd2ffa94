#include "fapkit/expressions/au_emotions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fapkit/expressions/action_units.hpp"
#include "fapkit/expressions/pair_recognition.hpp"
#include "fapkit/landmarks/landmark_set.hpp"

namespace fapkit {

std::span<const EmotionPrototype> emotion_prototypes() {
  static const std::vector<EmotionPrototype> prototypes{
      {"joy", {{{6, 1}, {12, 1}}, {{12, 1}}}, false},
      {"sadness", {{{1, 1}, {4, 1}, {15, 1}}, {{6, 1}, {15, 1}}}, false},
      {"surprise", {{{1, 1}, {2, 1}, {5, 0.4}, {26, 1}}, {{1, 1}, {2, 1}, {5, 0.4}, {27, 1}}}, false},
      {"fear", {{{1, 1}, {2, 1}, {4, 1}, {5, 1}, {7, 1}, {20, 1}, {26, 1}}, {{1, 1}, {2, 1}, {4, 1}, {5, 1}, {20, 1}, {25, 1}}}, false},
      {"anger", {{{4, 1}, {5, 1}, {7, 1}, {23, 1}, {24, 1}}}, false},
      {"disgust", {{{9, 1}}, {{10, 1}}, {{9, 1}, {10, 1}}}, false},
      {"contempt", {{{12, 1}}, {{14, 1}}, {{12, 1}, {14, 1}}}, true},
  };
  return prototypes;
}

ActionUnitEmotionClassifier::ActionUnitEmotionClassifier(const ExpressionLibrary& units, FaceRig rig, ClassifyOptions options,
                                                         AuOptions au_options)
    : estimator_(units, std::move(rig), au_options), options_(options) {
  const std::vector<std::string>& names = estimator_.units();
  for (const EmotionPrototype& prototype : emotion_prototypes()) {
    auto& alternatives = prototype_units_.emplace_back();
    for (const auto& alternative : prototype.alternatives) {
      auto& indices = alternatives.emplace_back();
      for (const auto& [unit, intensity] : alternative) {
        const auto at = std::find(names.begin(), names.end(), action_unit_code(unit));
        if (at == names.end())
          throw InvalidArgument({units.origin()}, fmt::format("{} needs {}, which the action-unit library lacks",
                                                              prototype.emotion, action_unit_code(unit)));
        indices.emplace_back(std::size_t(at - names.begin()), intensity);
      }
    }
  }
}

namespace {

// a = (left, right): an estimate's units on both sides.
std::vector<double> sided_units(const SidedAuEstimate& units) {
  std::vector<double> a(units.left.intensity);
  a.insert(a.end(), units.right.intensity.begin(), units.right.intensity.end());
  return a;
}

}  // namespace

std::vector<ActionUnitEmotionClassifier::PrototypeMatch> ActionUnitEmotionClassifier::match_prototypes(
    const SidedAuEstimate& units) const {
  const std::size_t n = units.left.intensity.size();
  const std::vector<double> a = sided_units(units);
  std::vector<PrototypeMatch> matches;
  const auto prototypes = emotion_prototypes();
  for (std::size_t k = 0; k < prototypes.size(); ++k) {
    PrototypeMatch best{{std::string(prototypes[k].emotion), 1, 0, units.left.points + units.right.points}, {}};
    for (const auto& alternative : prototype_units_[k]) {
      const std::vector<std::vector<std::size_t>> sides =
          prototypes[k].one_side ? std::vector<std::vector<std::size_t>>{{0}, {n}} : std::vector<std::vector<std::size_t>>{{0, n}};
      for (const std::vector<std::size_t>& offsets : sides) {
        std::vector<double> p(2 * n, 0.0);
        for (std::size_t offset : offsets)
          for (const auto& [unit, intensity] : alternative) p[offset + unit] = intensity;
        const ScaledMatch match = scaled_match(a, p);
        if (match.distance < best.match.distance || best.units.empty()) {
          if (match.distance < best.match.distance) best.match.distance = match.distance, best.match.intensity = match.scale;
          best.units = std::move(p);
        }
      }
    }
    matches.push_back(std::move(best));
  }
  return matches;
}

Classification ActionUnitEmotionClassifier::classify(const SidedAuEstimate& units) const {
  std::vector<ExpressionMatch> matches;
  for (PrototypeMatch& prototype : match_prototypes(units)) matches.push_back(std::move(prototype.match));
  return ranked_classification(std::move(matches), units.both.motion, options_);
}

Classification ActionUnitEmotionClassifier::classify(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                                     const LandmarkLayout& layout, PupilSource pupils) const {
  const SidedAuEstimate units = estimator_.estimate_pair(neutral, expressive, layout, pupils);
  const std::vector<PrototypeMatch> prototypes = match_prototypes(units);
  std::vector<ExpressionMatch> matches;
  for (const PrototypeMatch& prototype : prototypes) matches.push_back(prototype.match);
  Classification result = ranked_classification(std::move(matches), units.both.motion, options_);
  if (result.neutral || result.unknown || result.ranking.empty() || options_.unknown_above) return result;
  const std::optional<PairNoise> noise = pair_motion_noise(neutral, expressive, layout);
  if (!noise) return result;
  const auto named = std::find_if(prototypes.begin(), prototypes.end(), [&](const PrototypeMatch& prototype) {
    return prototype.match.expression == result.ranking.front().expression;
  });
  std::vector<double> direction = named->units;
  double length = 0;
  for (double v : direction) length += v * v;
  if (!(length > 0)) return result;
  for (double& v : direction) v /= std::sqrt(length);
  const auto projection = [&](const SidedAuEstimate& estimate) {
    const std::vector<double> a = sided_units(estimate);
    double sum = 0;
    for (std::size_t i = 0; i < a.size() && i < direction.size(); ++i) sum += a[i] * direction[i];
    return sum;
  };
  // Noise alone, at the size the rigid landmarks measure (in the neutral's pupil units), on the
  // neutral set, read as the pair is.
  std::mt19937 random(31);
  const double sigma = std::sqrt(std::max(noise->by_landmark.noise.variance, 0.0)) *
                       landmark_pupil_frame(neutral, layout).scale();
  std::normal_distribution<double> gauss(0, sigma > 0 ? sigma : 1);
  double mean = 0, square = 0;
  for (int draw = 0; draw < au_noise_draws; ++draw) {
    LandmarkFrame noisy = neutral;
    for (auto& point : noisy.points)
      if (point && sigma > 0) *point = *point + Vec2{gauss(random), gauss(random)};
    const double t = projection(estimator_.estimate_pair(neutral, noisy, layout, pupils));
    mean += t / au_noise_draws, square += t * t / au_noise_draws;
  }
  const double deviation = std::sqrt(std::max(square - mean * mean, 0.0) * au_noise_draws / (au_noise_draws - 1));
  const double above = projection(units) - mean;
  result.unknown = deviation > 0 ? above < significant_z * deviation : !(above > 0);
  return result;
}

}  // namespace fapkit
