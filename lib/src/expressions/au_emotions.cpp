#include "fapkit/expressions/au_emotions.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "fapkit/expressions/action_units.hpp"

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

Classification ActionUnitEmotionClassifier::classify(const SidedAuEstimate& units) const {
  const std::vector<double>& left = units.left.intensity;
  const std::vector<double>& right = units.right.intensity;
  const std::size_t n = left.size();
  // a = (left, right); p = an alternative's units on the sides it is shown on.
  std::vector<double> a(2 * n, 0.0);
  std::copy(left.begin(), left.end(), a.begin());
  std::copy(right.begin(), right.end(), a.begin() + std::ptrdiff_t(n));
  std::vector<ExpressionMatch> matches;
  const auto prototypes = emotion_prototypes();
  for (std::size_t k = 0; k < prototypes.size(); ++k) {
    ExpressionMatch best{std::string(prototypes[k].emotion), 1, 0, units.left.points + units.right.points};
    for (const auto& alternative : prototype_units_[k]) {
      const std::vector<std::vector<std::size_t>> sides =
          prototypes[k].one_side ? std::vector<std::vector<std::size_t>>{{0}, {n}} : std::vector<std::vector<std::size_t>>{{0, n}};
      for (const std::vector<std::size_t>& offsets : sides) {
        std::vector<double> p(2 * n, 0.0);
        for (std::size_t offset : offsets)
          for (const auto& [unit, intensity] : alternative) p[offset + unit] = intensity;
        const ScaledMatch match = scaled_match(a, p);
        if (match.distance < best.distance) best.distance = match.distance, best.intensity = match.scale;
      }
    }
    matches.push_back(std::move(best));
  }
  return ranked_classification(std::move(matches), units.both.motion, options_);
}

}  // namespace fapkit
