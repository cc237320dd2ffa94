#pragma once
// Emotion from action units (fapkit classify --by aus; docs/action-units.md): prototypes after
// EMFACS (Ekman and Friesen's, as the FACS literature quotes its table), changed where CK+'s
// published emotion criteria (Lucey et al. 2010) differ:
//   joy 6+12 or 12; sadness 1+4+15 or 6+15; surprise 1+2+5B+26 (AU5 no stronger than B, no AU4)
//   or 1+2+5B+27; fear 1+2+4+5+7+20+26 or 1+2+4+5+20+25 (CK+: 1+2+4 must be present);
//   anger 4+5+7+23+24 (CK+: 23 and 24 present); disgust 9, 10 or 9+10 (CK+ and FACS 2002:
//   either; EMFACS's 9+15+16 is left out); contempt 12, 14 or 12+14 on one side only.
// Matched against an input's estimated intensities as classify matches tables against point
// motion: units are estimated on each side of the face (FaceSide::left and right, the midline
// on both), the 2 x 20 intensities a form a vector, each alternative p of a prototype is its
// units at their intensity on both sides (contempt: on one side), and the distance is
// |a - s p| / |a| with the s >= 0 nearest (s is the prototype's intensity), the nearest
// alternative counting. Ranked, neutral and unknown by ranked_classification, as everywhere.
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "fapkit/expressions/au_estimation.hpp"
#include "fapkit/expressions/recognition.hpp"

namespace fapkit {

struct EmotionPrototype {
  std::string_view emotion;  // the expression library's names: joy, sadness, ...
  // Each alternative: (FACS number, intensity) pairs; 1 = full, 0.4 = B.
  std::vector<std::vector<std::pair<int, double>>> alternatives;
  bool one_side = false;  // the units on one side only (either)
};

// The seven prototypes above, in that order.
std::span<const EmotionPrototype> emotion_prototypes();

class ActionUnitEmotionClassifier {
 public:
  // units: the action-unit library; its tables must hold every unit a prototype names.
  // Throws InvalidArgument naming a missing unit.
  ActionUnitEmotionClassifier(const ExpressionLibrary& units, FaceRig rig, ClassifyOptions options = {},
                              AuOptions au_options = {});

  // Not thread-safe (the estimator keeps its last normal equations).
  Classification classify(const SidedAuEstimate& units) const;
  Classification classify(const PointMotion& input, double dead_band = 0) const {
    return classify(estimator_.estimate_sides(input, dead_band));
  }
  Classification classify(const FapFrame& frame) const { return classify(frame_motion(estimator_.rig(), frame)); }
  Classification classify(const Fdt& table) const { return classify(table_motion(estimator_.rig(), table)); }
  // A landmark pair read directly, with the estimator's landmark dead band.
  Classification classify(const LandmarkFrame& neutral, const LandmarkFrame& expressive, const LandmarkLayout& layout,
                          PupilSource pupils = default_au_pupils) const {
    return classify(estimator_.estimate_pair(neutral, expressive, layout, pupils));
  }

  const ActionUnitEstimator& estimator() const { return estimator_; }
  const ClassifyOptions& options() const { return options_; }

 private:
  ActionUnitEstimator estimator_;
  ClassifyOptions options_;
  // Per prototype, per alternative: (estimator index, intensity).
  std::vector<std::vector<std::vector<std::pair<std::size_t, double>>>> prototype_units_;
};

}  // namespace fapkit
