#pragma once
// Which expression of a library a landmark pair shows, the way the paper's follow-up (Obaid et
// al., DICTA 2009) recognises people: the subject's own neutral set is deformed by each table
// (landmark_apply.hpp: each region's map evaluated where the table was fitted, through its
// reference neutral), at the intensity s >= 0 that brings it nearest the expressive set (least
// squares over the landmarks' displacements), and compared with the expressive set. No fit is
// made and nothing is carried to another face.
//
// The displacements are in pupil-normalised units: the neutral's landmarks in the neutral's
// pupil frame, the expressive's in the neutral's aligned on their rigid landmarks
// (PupilSource::aligned), its own (PupilSource::own) or the neutral's. The distance is
// recognition.hpp's, |u - s v| / |u| with u the observed and v the table's displacement, each
// landmark weighing 1 / (the landmarks of its region the pair has) under PointWeights::per_region,
// so that every region counts once.
#include <bitset>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {

// How a pair is normalised to be named by the nearest table: aligned, the pair's motion without
// the noise that the expressive set's own four eye corners put into every point
// (docs/recognition.md, "Aligned pupils").
inline constexpr PupilSource default_pair_pupils = PupilSource::aligned;

struct PairClassifyOptions {
  ClassifyOptions classify;
  PupilSource pupils = default_pair_pupils;
};

// The observed motion of a pair: each region landmark's normalised displacement, by landmark
// index (empty where either set lacks it or it is in no region). Throws ParseError (at the set's
// place) for a set that does not fit the layout.
std::vector<std::optional<Vec2>> landmark_pair_motion(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                                      const LandmarkLayout& layout, PupilSource pupils = PupilSource::own);

// The noise a motion was measured with, where something measured it (a pair's rigid landmarks:
// rigid_landmark_noise), and what the significance test needs of the motion's points beside it:
// where they are in the noise's frame and each one's share of its variance (1 / k for the mean
// of k landmarks), by the motion's index; shares left empty are 1.
struct MotionNoise {
  AlignedNoise noise;
  std::vector<std::optional<Vec2>> at;
  std::vector<double> variance_share;
};

// The noise of a pair's motion with aligned pupils, as its rigid landmarks show it
// (rigid_landmark_noise), for the motion by landmark index (landmark_pair_motion) and by feature
// point (feature_point_values of it); none where the layout's rigid landmarks cannot say.
struct PairNoise {
  MotionNoise by_landmark, by_point;
};
std::optional<PairNoise> pair_motion_noise(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                           const LandmarkLayout& layout);

// The intensity and distance of one table's displacements `table` against the observed `motion`
// (both by landmark index, as above), weighted as `weights` says over the layout's regions.
// `noise` (none: null) as for fit_weighted_intensity.
IntensityFit fit_landmark_intensity(const std::vector<std::optional<Vec2>>& motion,
                                    const std::vector<std::optional<Vec2>>& table, const LandmarkLayout& layout,
                                    PointWeights weights = PointWeights::per_region,
                                    const MotionNoise* noise = nullptr);

// The same over feature points, both motions by dense feature-point index (landmark_set.hpp's
// feature_point_values: the layout's feature-point landmarks and derived points, a derived point
// the mean of its landmarks), only those in `known`, each in the region that owns it.
IntensityFit fit_feature_point_intensity(const std::vector<std::optional<Vec2>>& motion,
                                         const std::vector<std::optional<Vec2>>& table,
                                         const std::bitset<feature_point_count>& known,
                                         PointWeights weights = PointWeights::per_region,
                                         const MotionNoise* noise = nullptr);

// Classifies pairs by a library's tables. A table fitted on the points FAPs move
// (FittedPoints::fap: the shipped library) knows those points only, and its maps elsewhere
// extrapolate (along a jaw line, between two lip points, at the eye corners): it is compared on
// the feature points FAPs move that the layout gives (fit_feature_point_intensity), as a FAP
// frame is (recognition.hpp, known_points). Any other table is compared on every region
// landmark (fit_landmark_intensity). With aligned pupils, whether a table's motion is in the
// pair is judged against the noise its rigid landmarks show (rigid_landmark_noise) where the
// layout names them, and the error their alignment leaves, not against what the table leaves
// unexplained: a motion no table explains is then no noise. Thread-safe.
class PairClassifier {
 public:
  explicit PairClassifier(ExpressionLibrary library, PairClassifyOptions options = {});
  // Classification::motion is the largest observed displacement. Throws as landmark_pair_motion.
  Classification classify(const LandmarkFrame& neutral, const LandmarkFrame& expressive, const LandmarkLayout& layout) const;

  const ExpressionLibrary& library() const { return library_; }
  const PairClassifyOptions& options() const { return options_; }

 private:
  ExpressionLibrary library_;
  PairClassifyOptions options_;
  std::bitset<feature_point_count> fap_carried_;  // the default rig's: what a FAP-fitted table knows
};

}  // namespace fapkit
