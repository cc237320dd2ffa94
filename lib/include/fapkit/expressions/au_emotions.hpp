#pragma once
// Emotion from action units (fapkit classify --by aus; docs/action-units.md): the EMFACS
// prototypes (Ekman and Friesen's EMFACS, as the FACS literature quotes its prototype table)
//   happiness 6+12, sadness 1+4+15, surprise 1+2+5+26, fear 1+2+4+5+7+20+26, anger 4+5+7+23,
//   disgust 9+15+16, contempt 12+14 on one side,
// matched against an input's estimated intensities as classify matches tables against point
// motion: units are estimated on each side of the face (FaceSide::left and right, the midline
// on both), the 2 x 20 intensities a form a vector, each prototype p is its units at 1 on both
// sides (contempt: on one side, the nearer), and the distance is |a - s p| / |a| with the
// s >= 0 nearest (s is the prototype's intensity). Ranked nearest first, as Classification.
#include <span>
#include <string_view>
#include <vector>

#include "fapkit/expressions/au_estimation.hpp"
#include "fapkit/expressions/recognition.hpp"

namespace fapkit {

struct EmotionPrototype {
  std::string_view emotion;
  std::vector<int> units;  // FACS numbers
  bool one_side = false;   // the units on one side only (either)
};

// The seven EMFACS prototypes above, in that order.
std::span<const EmotionPrototype> emfacs_prototypes();

class ActionUnitEmotionClassifier {
 public:
  // units: the action-unit library; its tables must hold every unit a prototype names.
  // Throws InvalidArgument naming a missing unit.
  ActionUnitEmotionClassifier(const ExpressionLibrary& units, FaceRig rig, ClassifyOptions options = {});

  // Not thread-safe (the estimator keeps its last normal equations).
  Classification classify(const PointMotion& input) const;
  Classification classify(const FapFrame& frame) const { return classify(frame_motion(estimator_.rig(), frame)); }
  Classification classify(const Fdt& table) const { return classify(table_motion(estimator_.rig(), table)); }

  const ActionUnitEstimator& estimator() const { return estimator_; }

 private:
  ActionUnitEstimator estimator_;
  ClassifyOptions options_;
  std::vector<std::vector<std::size_t>> prototype_units_;  // estimator indices per prototype
};

}  // namespace fapkit
