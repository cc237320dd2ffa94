#include "fapkit/expressions/au_emotions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fapkit/expressions/action_units.hpp"

namespace fapkit {

std::span<const EmotionPrototype> emfacs_prototypes() {
  static const std::vector<EmotionPrototype> prototypes{
      {"happiness", {6, 12}, false},
      {"sadness", {1, 4, 15}, false},
      {"surprise", {1, 2, 5, 26}, false},
      {"fear", {1, 2, 4, 5, 7, 20, 26}, false},
      {"anger", {4, 5, 7, 23}, false},
      {"disgust", {9, 15, 16}, false},
      {"contempt", {12, 14}, true},
  };
  return prototypes;
}

ActionUnitEmotionClassifier::ActionUnitEmotionClassifier(const ExpressionLibrary& units, FaceRig rig, ClassifyOptions options)
    : estimator_(units, std::move(rig), options.weights), options_(options) {
  const std::vector<std::string>& names = estimator_.units();
  for (const EmotionPrototype& prototype : emfacs_prototypes()) {
    auto& indices = prototype_units_.emplace_back();
    for (int unit : prototype.units) {
      const auto at = std::find(names.begin(), names.end(), action_unit_code(unit));
      if (at == names.end())
        throw InvalidArgument({units.origin()}, fmt::format("{} needs {}, which the action-unit library lacks",
                                                            prototype.emotion, action_unit_code(unit)));
      indices.push_back(std::size_t(at - names.begin()));
    }
  }
}

Classification ActionUnitEmotionClassifier::classify(const PointMotion& input) const {
  const AuEstimate left = estimator_.estimate(input, FaceSide::left);
  const AuEstimate right = estimator_.estimate(input, FaceSide::right);
  const std::size_t n = left.intensity.size();
  double aa = 0;
  for (std::size_t i = 0; i < n; ++i) aa += left.intensity[i] * left.intensity[i] + right.intensity[i] * right.intensity[i];
  Classification result;
  result.motion = input.largest();
  result.neutral = result.motion < options_.neutral_threshold;
  const auto prototypes = emfacs_prototypes();
  for (std::size_t k = 0; k < prototypes.size(); ++k) {
    const std::vector<std::size_t>& units = prototype_units_[k];
    // One side's sum over the prototype's units; a prototype on both sides sums both.
    const auto on = [&](const AuEstimate& side) {
      double sum = 0;
      for (std::size_t i : units) sum += side.intensity[i];
      return sum;
    };
    std::vector<std::pair<double, double>> candidates;  // (a . p, p . p)
    const double count = double(units.size());
    if (prototypes[k].one_side) candidates = {{on(left), count}, {on(right), count}};
    else candidates = {{on(left) + on(right), 2 * count}};
    ExpressionMatch best{std::string(prototypes[k].emotion), 1, 0, left.points + right.points};
    for (const auto& [ap, pp] : candidates) {
      const double s = std::max(0.0, ap / pp);
      // |a - s p|^2 = aa - 2 s a.p + s^2 p.p
      const double distance = aa > 0 ? std::sqrt(std::max(0.0, aa - 2 * s * ap + s * s * pp) / aa) : 1.0;
      if (distance < best.distance) best.distance = distance, best.intensity = s;
    }
    result.ranking.push_back(best);
  }
  std::stable_sort(result.ranking.begin(), result.ranking.end(),
                   [](const ExpressionMatch& a, const ExpressionMatch& b) { return a.distance < b.distance; });
  return result;
}

}  // namespace fapkit
