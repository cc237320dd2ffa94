#pragma once
// Action-unit intensities estimated from motion (fapkit aus; docs/action-units.md): the
// non-negative combination of the units' point motions nearest the input's motion,
//   minimise sum_p w_p |u_p - sum_i a_i v_ip|^2 over a_i >= 0,
// over the points both the input and the tables know, each point weighted as classify weighs
// it (PointWeights: per region by default, so every region counts once). Solved exactly by
// Lawson and Hanson's active-set method on the 20 x 20 normal equations. The residual is what
// is left, relative to the input's motion: |u - V a| / |u| (0: the units explain all of it, 1:
// none), weighted the same way.
#include <bitset>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {

// Which points an estimate uses: all, or one side's (x > 0 in the pupil frame is the subject's
// left) with the midline points on both, for one-sided units (contempt's AU12 + AU14).
enum class FaceSide { both, left, right };

struct AuEstimate {
  std::vector<double> intensity;  // per unit, in the library's order; 1 = the table as it is
  double residual = 1;            // |u - V a| / |u|; 1 when the input does not move
  double motion = 0;              // PointMotion::largest of the input
  std::size_t points = 0;         // points the input and the tables both know
};

// An estimated unit is called present from this intensity on: 0.2 of the table's full
// intensity, FACS's A (trace) on the r / 5 reading of the 0-5 scale (docs/action-units.md).
inline constexpr double au_presence_threshold = 0.2;
// The codes of the units present in an estimate ("AU06+AU12"; "" when none is).
std::string present_units(const AuEstimate& estimate, const std::vector<std::string>& units);

struct UnitPair {
  std::string first, second;
  double cosine = 0;  // of their weighted motions over the points the tables know (< 0: opposed)
};

// Prepares the units' motions on the rig once. estimate() keeps the normal matrix of the last
// set of known points: not thread-safe (one estimator per thread).
class ActionUnitEstimator {
 public:
  ActionUnitEstimator(const ExpressionLibrary& units, FaceRig rig, PointWeights weights = PointWeights::per_region);

  AuEstimate estimate(const PointMotion& input, FaceSide side = FaceSide::both) const;
  AuEstimate estimate(const FapFrame& frame) const { return estimate(frame_motion(rig_, frame)); }
  AuEstimate estimate(const Fdt& table) const { return estimate(table_motion(rig_, table)); }

  // The units' codes, in the order of AuEstimate::intensity.
  const std::vector<std::string>& units() const { return names_; }
  const FaceRig& rig() const { return rig_; }
  // Unit pairs whose motions lie nearly on one line (|cosine| >= threshold): pointing the same
  // way, their sum can be traded between them at little cost; pointing opposite ways (an eye
  // opened and closed), they cancel and only the net shows. Either way an estimate cannot tell
  // them apart.
  std::vector<UnitPair> inseparable(double threshold = 0.9) const;

 private:
  struct Normal;
  const Normal& normal(const std::bitset<feature_point_count>& common, FaceSide side) const;

  FaceRig rig_;
  PointWeights weights_;
  std::vector<std::string> names_;
  std::vector<PointMotion> motions_;
  std::bitset<feature_point_count> known_;  // points every table knows
  std::bitset<feature_point_count> left_, right_;
  mutable std::shared_ptr<Normal> cached_;
};

// A table fitted on landmarks of `layout`, as motion that knows only the points the layout
// gives (its landmarks' and derived feature points): elsewhere the table's maps extrapolate
// (a 68-point set has no cheek points 5.x, no nostril wings 9.1/9.2, no chin boss 2.10), and an
// estimate should not read AU6 or AU9 out of an extrapolation. The "fp" layout gives every
// point: the table's own motion.
PointMotion layout_table_motion(const FaceRig& rig, const Fdt& table, const LandmarkLayout& layout);

// The CSV of `fapkit aus --format csv`: "input,frame,AU01,...,AU43,residual" (the units'
// codes), then per estimate the input (quoted when it holds a comma or quote), the frame number
// (empty for a table or a pair), each intensity to 3 decimals and the residual to 4. Appends.
void append_au_csv_header(std::string& out, const std::vector<std::string>& units);
void append_au_csv_row(std::string& out, std::string_view input, std::string_view frame, const AuEstimate& estimate);

// Lawson-Hanson non-negative least squares on normal equations: the a >= 0 minimising
// a'Ga/2 - b'a for a symmetric positive semi-definite G (n x n, row-major).
std::vector<double> nonnegative_least_squares(const std::vector<double>& gram, const std::vector<double>& rhs);

}  // namespace fapkit
