#pragma once
// Action-unit intensities estimated from motion (fapkit aus; docs/action-units.md), read from
// the appearance changes FACS describes on the points a 68-landmark tracker sees. Each input
// (a FAP frame, an FDT, a landmark pair) becomes point motion in the pupil frame; from it a few
// signed measures are taken, each a motion FACS names for some unit: the inner, middle and outer
// brow raised, the inner brows drawn together, the upper and lower lids raised, the cheek
// raised, the lip corners raised and pulled out, the nostrils and nose tip raised, the upper
// lip's middle and sides raised, the lips' inner and outer lines and the chin raised (per side
// where the points come in pairs). Each unit's table gives its measures at full intensity, and
// the intensities are the non-negative combination of those columns nearest the input's
// measures,
//   minimise sum_m |M_m - sum_i a_i A_mi|^2 over a_i >= 0,
// over the measures whose points the input knows, each in units of the face's eye-corner
// distance (so every measure counts alike). For landmark inputs a unit that moves no point
// beyond a dead band (0.005 of the eye-corner distance: tracker jitter) is absent. An intensity above 1 is held
// at 1 (AuEstimate::clipped says how many were), so the result is on au2fap's 0..1 scale.
// The residual is |M - A a| / |M| over the measures used.
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {

// How a landmark pair's expressive set is normalised for action units unless asked otherwise:
// by its own pupils, the paper's way. The units' synthetic displays on 68 landmarks move the
// outline at eye level with the cheeks, which aligned pupils (PupilSource::aligned) would take
// for head motion.
inline constexpr PupilSource default_au_pupils = PupilSource::own;

// Which measures an estimate uses: all, or one side's (x > 0 in the pupil frame is the subject's
// left) with the midline measures on both, for units FACS scores per side (R12, L14).
enum class FaceSide { both, left, right };

struct AuEstimate {
  std::vector<double> intensity;  // per unit, in the library's order; 1 = the table as it is
  double residual = 1;            // |M - A a| / |M|; 0 when nothing moves
  double motion = 0;              // PointMotion::largest of the input
  std::size_t points = 0;         // measures the estimate used
  int clipped = 0;                // units whose estimate came out above 1 (by more than 0.005) and is held at 1
};

// An estimate of the whole face and of each side (the L and R columns of fapkit aus).
struct SidedAuEstimate {
  AuEstimate both, left, right;
};

// An estimated unit is called present from this intensity on: 0.2 of the table's full
// intensity, FACS's A (trace) on the r / 5 reading of the 0-5 scale (docs/action-units.md).
inline constexpr double au_presence_threshold = 0.2;
// The codes of the units present in an estimate ("AU06+AU12"; "" when none is).
std::string present_units(const AuEstimate& estimate, const std::vector<std::string>& units);

// FACS's letter for an intensity on the 0..1 scale: "" below au_presence_threshold, else A
// (trace) .. E (maximum), the nearest of 0.2, 0.4, 0.6, 0.8, 1 (the r / 5 reading; FACS's own
// intervals are not equal, docs/action-units.md).
std::string_view facs_letter(double intensity);

// How intensities are printed: 0..1 of the table's full intensity, or FACS's letters.
enum class AuScale { unit, facs };
inline constexpr EnumName<AuScale> au_scale_names[] = {{AuScale::unit, "unit"}, {AuScale::facs, "facs"}};
constexpr std::span<const EnumName<AuScale>> enum_names(AuScale) { return au_scale_names; }

struct AuOptions {
  // A unit of a landmark input whose motion at its estimate (the length of its measures) is
  // shorter than this share of the eye-corner distance (the outer corners, 3.12 to 3.7) is
  // absent, and the others are solved without it: 0.005 (0.45 mm on a 90 mm face) is about the
  // frame-to-frame jitter of a still face tracked by OpenFace (0.2-0.3 px at 67 px between the
  // outer eye corners, 0.003-0.0045); 0.008 already silences the half-closed blinks of such a
  // clip. FAP streams and tables are not banded.
  double landmark_dead_band = 0.005;
  AuScale scale = AuScale::unit;
};

// A face's own sizes that AU motions scale with, in the pupil frame's units (MPEG-4's FAP units
// where 68 landmarks show them): the outer eye corners' distance, the eye-nose separation
// (pupils to the nose base 9.15), the mouth-nose separation (9.15 to the lips' meeting line) and
// the mouth width (8.4 to 8.3).
struct FaceUnits {
  double eye_corners = 0, ens = 0, mns = 0, mw = 0;
  bool valid() const { return eye_corners > 0 && ens > 0 && mns > 0 && mw > 0; }
};
FaceUnits face_units(const RigPoints& neutral);

struct UnitPair {
  std::string first, second;
  double cosine = 0;  // of their measure columns (< 0: opposed)
};

// Prepares the units' measures on the rig once. estimate() keeps the normal matrices of the last
// few sets of measures: not thread-safe (one estimator per thread).
class ActionUnitEstimator {
 public:
  ActionUnitEstimator(const ExpressionLibrary& units, FaceRig rig, AuOptions options = {});

  // dead_band: in units of the eye-corner distance (0 for FAP frames and tables).
  AuEstimate estimate(const PointMotion& input, FaceSide side = FaceSide::both, double dead_band = 0) const;
  AuEstimate estimate(const FapFrame& frame) const { return estimate(frame_motion(rig_, frame)); }
  AuEstimate estimate(const Fdt& table) const { return estimate(table_motion(rig_, table)); }
  SidedAuEstimate estimate_sides(const PointMotion& input, double dead_band = 0) const;
  // A landmark pair read directly (landmark_point_motion), each point's motion scaled from the
  // neutral's face units to the rig's (FaceUnits: the brows and nose by the eye-nose separation,
  // the lips by the mouth's width and its distance to the nose), with the options' dead band.
  // `pupils` normalise the expressive set (landmark_point_motion).
  SidedAuEstimate estimate_pair(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                const LandmarkLayout& layout, PupilSource pupils = default_au_pupils) const;

  // The units' codes, in the order of AuEstimate::intensity.
  const std::vector<std::string>& units() const { return names_; }
  const FaceRig& rig() const { return rig_; }
  const AuOptions& options() const { return options_; }
  // Unit pairs whose measure columns lie nearly on one line (|cosine| >= threshold) over the
  // measures a 68-point set gives: pointing the same way, their sum can be traded between them;
  // opposite (an eye opened and closed), they cancel and only the net shows.
  std::vector<UnitPair> inseparable(double threshold = 0.9) const;

 private:
  struct Normal;
  const Normal& normal(std::uint64_t rows) const;

  FaceRig rig_;
  AuOptions options_;
  FaceUnits units_;                      // the rig's
  double eye_corners_ = 1;               // the rig's eye-corner distance, normalised units
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;  // per unit, its measures at full intensity
  mutable std::vector<std::shared_ptr<Normal>> cached_;  // the last few sets of measures' normal equations
};

// A landmark pair as point motion, read directly (no fit): each landmark that is a feature point,
// and each derived point (the mean of its landmarks), moves by its displacement, the neutral in
// its own pupil frame and the expressive as `pupils` says (landmark_pair_motion; own: the eye
// corners' midpoints for 68 points), so that a head turned in the picture plane or a face nearer
// the camera moves nothing. Knows the feature points the layout gives. Throws ParseError as
// landmark_pair_motion.
PointMotion landmark_point_motion(const LandmarkFrame& neutral, const LandmarkFrame& expressive, const LandmarkLayout& layout,
                                  PupilSource pupils = default_au_pupils);

// The units FACS scores per side (R/L prefixes) and fapkit aus gives L and R columns for: the
// brow, lid and lip-corner units 1, 2, 4, 5, 6, 7, 12, 14, 15, 20 and 43.
bool action_unit_sided(std::string_view code);

// The CSV of `fapkit aus --format csv`: "input,frame,AU01,...,AU43,AU01L,AU01R,...,residual"
// (the units' codes, then the sided units' L and R columns), then per estimate the input (quoted
// when it holds a comma or quote), the frame number (empty for a table or a pair), each
// intensity to 3 decimals (or its FACS letter) and the residual to 4. Appends. au2fap reads it
// (the plain kind: input, residual and the side columns are skipped).
void append_au_csv_header(std::string& out, const std::vector<std::string>& units);
void append_au_csv_row(std::string& out, std::string_view input, std::string_view frame, const SidedAuEstimate& estimate,
                       const std::vector<std::string>& units, AuScale scale = AuScale::unit);

// Lawson-Hanson non-negative least squares on normal equations: the a >= 0 minimising
// a'Ga/2 - b'a for a symmetric positive semi-definite G (n x n, row-major).
std::vector<double> nonnegative_least_squares(const std::vector<double>& gram, const std::vector<double>& rhs);

}  // namespace fapkit
