#pragma once
// The paper's own procedure on landmark sets: a subject's neutral and expressive sets, each
// normalised by its pupils (translation, roll and scale removed; yaw and pitch are not: for 2D
// input a turned or nodding head shows up as deformation, so compare sets of the same pose or
// give 3D input, which the readers frontalise), then per region one quadratic map fitted by least
// squares on every landmark the layout puts in that region. Several subjects' tables give the
// mean +- std table (mean_fdt).
#include <optional>
#include <span>
#include <vector>

#include "fapkit/core/enum_names.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/normalize.hpp"
#include "fapkit/model/quadratic_map.hpp"

namespace fapkit {

// Whose pupils normalise an expressive set.
enum class PupilSource {
  // The neutral set's, carried onto the expressive set by the similarity that best matches the
  // two sets' rigid landmarks (LandmarkLayout::rigid; aligned_pupil_frame): the head may move
  // between the sets, and a dozen landmarks place the frame where the pupils' four eye corners
  // (own) let their noise move every point of the face together.
  aligned,
  own,      // its own (the paper)
  neutral,  // the neutral set's: for sets already in one frame (registered images, frontalised
            // 3D), where any estimate from the expressive set would only add its noise
};
inline constexpr EnumName<PupilSource> pupil_source_names[] = {
    {PupilSource::aligned, "aligned"}, {PupilSource::own, "own"}, {PupilSource::neutral, "neutral"}};
constexpr std::span<const EnumName<PupilSource>> enum_names(PupilSource) { return pupil_source_names; }

struct LandmarkFitOptions {
  // As for FAP streams (ConvertOptions): lip and lid contours lie in thin bands, so singular
  // values below largest / max_condition are dropped (reported per region).
  FitOptions fit{.rank_tolerance = 1e-10, .max_condition = 1e8};
  // Unset: own, the paper's, for a fitted table (a table a discriminant was trained on is
  // fitted so again); a pair classified by the nearest table takes PairClassifyOptions' default,
  // a pair's action units default_au_pupils.
  std::optional<PupilSource> pupils{};
};

// Fits tables of one neutral set against many expressive sets (a subject's photos, the frames
// of a track). The neutral set is normalised and each region's factorisation done once; a set
// then costs a few small products per region. Thread-safe (nothing changes after construction).
class LandmarkFdtFitter {
 public:
  // Throws ParseError (at the neutral set's place) when it does not fit the layout
  // (check_landmarks).
  LandmarkFdtFitter(const LandmarkFrame& neutral, LandmarkLayout layout, LandmarkFitOptions options = {});

  // The table of neutral -> expressive with the fit report per region (points, rank, condition,
  // residual in normalised units, model), and the neutral's region landmarks as its reference
  // (named by landmark_name). table.expression stays empty. Throws ParseError (at
  // the expressive set's place) when it does not fit the layout.
  FrameFdt fit(const LandmarkFrame& expressive) const;
  // The maps alone.
  Fdt fit_table(const LandmarkFrame& expressive) const;

  // The set's landmarks normalised as fit() normalises them (empty where the set has none).
  std::vector<std::optional<Vec2>> normalised(const LandmarkFrame& frame) const;
  // In-plane motion of a set: the root of the summed squared normalised displacements of the
  // region landmarks from the neutral's.
  double displacement(const LandmarkFrame& frame) const;

  const LandmarkLayout& layout() const { return layout_; }
  const PupilFrame& neutral_pupils() const { return pupils_; }
  const std::vector<std::optional<Vec2>>& neutral() const { return neutral_; }

 private:
  template <class Visit>
  void fit_regions(const LandmarkFrame& expressive, Visit&& visit) const;

  LandmarkLayout layout_;
  LandmarkFitOptions options_;
  PupilFrame pupils_;
  LandmarkFrame neutral_set_;  // as given: what aligned pupils match
  std::vector<std::optional<Vec2>> neutral_;
  std::array<std::vector<int>, region_count> members_;  // region landmarks the neutral set has
  std::vector<QuadraticFitter> fitters_;                 // one per region, over members_
  std::array<RegionReference, region_count> reference_;  // the neutral's members_, named
};

// LandmarkFdtFitter(neutral, layout, options).fit(expressive).
FrameFdt fit_landmark_fdt(const LandmarkFrame& neutral, const LandmarkFrame& expressive, const LandmarkLayout& layout,
                          const LandmarkFitOptions& options = {});

}  // namespace fapkit
