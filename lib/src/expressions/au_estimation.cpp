#include "fapkit/expressions/au_estimation.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/core/csv_field.hpp"
#include "fapkit/expressions/pair_recognition.hpp"
#include "fapkit/faces/spec.hpp"
#include "fapkit/landmarks/landmark_set.hpp"

namespace fapkit {

namespace {

using PointSet = std::bitset<feature_point_count>;

// Above 1 by less than this is the table's own motion read back (its fold-bound blend against
// its FAPs), not a stronger display: held at 1 without counting.
constexpr double clip_tolerance = 0.005;

}  // namespace

std::vector<double> nonnegative_least_squares(const std::vector<double>& gram, const std::vector<double>& rhs) {
  const std::size_t n = rhs.size();
  std::vector<double> a(n, 0.0);
  double scale = 0;
  for (double b : rhs) scale = std::max(scale, std::abs(b));
  if (scale == 0) return a;
  const double tolerance = 1e-12 * scale;
  std::vector<bool> passive(n, false);
  const auto gradient = [&](std::size_t j) {
    double w = rhs[j];
    for (std::size_t k = 0; k < n; ++k) w -= gram[j * n + k] * a[k];
    return w;
  };
  // The unconstrained solution on the passive set.
  const auto solve = [&]() {
    std::vector<std::size_t> set;
    for (std::size_t j = 0; j < n; ++j)
      if (passive[j]) set.push_back(j);
    Eigen::MatrixXd g(set.size(), set.size());
    Eigen::VectorXd b(set.size());
    for (std::size_t r = 0; r < set.size(); ++r) {
      b(Eigen::Index(r)) = rhs[set[r]];
      for (std::size_t c = 0; c < set.size(); ++c) g(Eigen::Index(r), Eigen::Index(c)) = gram[set[r] * n + set[c]];
    }
    const Eigen::VectorXd x = g.ldlt().solve(b);
    std::vector<double> z(n, 0.0);
    for (std::size_t r = 0; r < set.size(); ++r) z[set[r]] = x(Eigen::Index(r));
    return z;
  };
  for (std::size_t outer = 0; outer < 3 * n + 3; ++outer) {
    std::size_t best = n;
    double largest = tolerance;
    for (std::size_t j = 0; j < n; ++j)
      if (!passive[j] && gram[j * n + j] > 0) {
        const double w = gradient(j);
        if (w > largest) largest = w, best = j;
      }
    if (best == n) break;
    passive[best] = true;
    for (std::size_t inner = 0; inner < 3 * n + 3; ++inner) {
      const std::vector<double> z = solve();
      double step = 1;
      bool feasible = true;
      for (std::size_t j = 0; j < n; ++j)
        if (passive[j] && z[j] <= 0) {
          feasible = false;
          step = std::min(step, a[j] / (a[j] - z[j]));
        }
      if (feasible) {
        a = z;
        break;
      }
      for (std::size_t j = 0; j < n; ++j) {
        a[j] += step * (z[j] - a[j]);
        if (passive[j] && a[j] <= tolerance * 1e-3) passive[j] = false, a[j] = 0;
      }
    }
  }
  for (double& value : a) value = std::max(0.0, value);
  return a;
}

namespace {

// One signed measure: a point's displacement along (out, up), "out" away from the midline (+x on
// the subject's left, -x on the right). A lateral measure has a left and a right point; a
// midline measure one point, on both sides.
struct MeasureDef {
  std::string_view name;
  std::string_view left, right;  // feature points; right empty: a midline measure
  double out = 0, up = 0;
};

// The motions FACS names for the units (reference: facs-action-units.md §1a, §2), on points a
// 68-point set gives (and the cheek, which FAP streams carry).
constexpr std::array<MeasureDef, 19> measure_defs{{
    {"inner brow raised", "4.1", "4.2", 0, 1},        // AU1 up, AU4 and AU9 down
    {"middle brow raised", "4.3", "4.4", 0, 1},       // AU1 and AU2 up, AU4 down
    {"outer brow raised", "4.5", "4.6", 0, 1},        // AU2 up
    {"inner brow drawn in", "4.1", "4.2", -1, 0},     // AU4 pulls the brows together
    {"upper lid raised", "3.1", "3.2", 0, 1},         // AU5 up, AU7 and AU43 down
    {"lower lid raised", "3.3", "3.4", 0, 1},         // AU6, AU7, AU9: the eye narrowed from below
    {"cheek raised", "5.3", "5.4", 0, 1},             // AU6 (not in 68 points)
    {"lip corner raised", "8.3", "8.4", 0, 1},        // AU12, AU14 up; AU15 down
    {"lip corner pulled out", "8.3", "8.4", 1, 0},    // AU12, AU20 out; AU14, AU18 in
    {"nostril raised", "9.5", "9.4", 0, 1},           // AU9: the nose base pulled up
    {"upper lip side raised", "8.5", "8.6", 0, 1},    // AU10 arches the upper lip
    {"lower lip side raised", "8.7", "8.8", 0, 1},    // AU23, AU24 close the lips from the sides; AU17 at the middle
    {"nose tip raised", "9.3", "", 0, 1},             // AU9
    {"nose base raised", "9.15", "", 0, 1},           // AU9
    {"upper lip raised", "8.1", "", 0, 1},            // AU10 (and AU9 with it)
    {"upper inner lip raised", "2.2", "", 0, 1},      // AU10, AU25
    {"lower inner lip raised", "2.3", "", 0, 1},      // AU25, AU16, AU26 down
    {"lower lip raised", "8.2", "", 0, 1},            // AU17 up; AU16, AU26 down
    {"chin raised", "2.1", "", 0, 1},                 // AU17 up; AU26, AU27 down
}};

struct Measure {
  int point = 0;
  double out = 0, up = 0;  // out already signed for the side
  FaceSide side = FaceSide::both;  // both: a midline measure
};

const std::vector<Measure>& measures() {
  static const std::vector<Measure> all = [] {
    std::vector<Measure> list;
    for (const MeasureDef& def : measure_defs) {
      if (def.right.empty()) {
        list.push_back({feature_point_index(def.left), 0, def.up, FaceSide::both});
        continue;
      }
      list.push_back({feature_point_index(def.left), def.out, def.up, FaceSide::left});
      list.push_back({feature_point_index(def.right), -def.out, def.up, FaceSide::right});
    }
    return list;
  }();
  return all;
}

double measure_of(const Measure& measure, const PointMotion& motion) {
  const Vec2 d = motion.displacement[std::size_t(measure.point)];
  return measure.out * d.x + measure.up * d.y;
}

// The measures an estimate of `side` may use: its own side's and the midline's.
std::uint64_t side_rows(FaceSide side) {
  std::uint64_t rows = 0;
  for (std::size_t m = 0; m < measures().size(); ++m)
    if (side == FaceSide::both || measures()[m].side == FaceSide::both || measures()[m].side == side) rows |= std::uint64_t(1) << m;
  return rows;
}

PointMotion by_feature_point(const std::vector<std::optional<Vec2>>& values, const LandmarkLayout& layout) {
  PointMotion points;
  const std::vector<std::optional<Vec2>> by_point = feature_point_values(values, layout);
  for (std::size_t point = 0; point < by_point.size(); ++point)
    if (by_point[point]) points.displacement[point] = *by_point[point], points.known.set(point);
  return points;
}

// The feature points of a landmark set in its own pupil frame.
RigPoints neutral_positions(const LandmarkFrame& set, const LandmarkLayout& layout) {
  const PupilFrame pupils = landmark_pupil_frame(set, layout);
  std::vector<std::optional<Vec2>> normalised(set.points.size());
  for (std::size_t i = 0; i < set.points.size(); ++i)
    if (set.points[i]) normalised[i] = pupils.forward(*set.points[i]);
  return by_feature_point(normalised, layout).displacement;
}

}  // namespace

FaceUnits face_units(const RigPoints& at) {
  const auto p = [&](const char* id) { return at[std::size_t(feature_point_index(id))]; };
  FaceUnits units;
  units.eye_corners = norm(p("3.7") - p("3.12"));
  units.ens = -p("9.15").y;  // the pupils are at y = 0
  units.mns = p("9.15").y - 0.5 * (p("2.2").y + p("2.3").y);
  units.mw = norm(p("8.3") - p("8.4"));
  return units;
}

struct ActionUnitEstimator::Normal {
  std::uint64_t rows = 0;
  std::vector<std::size_t> used;  // measure indices
  std::vector<double> gram;       // n x n
};

ActionUnitEstimator::ActionUnitEstimator(const ExpressionLibrary& units, FaceRig rig, AuOptions options)
    : rig_(std::move(rig)), options_(options) {
  static_assert(measure_defs.size() * 2 <= 64, "the measures are kept in a 64-bit set");
  units_ = face_units(rig_.neutral());
  eye_corners_ = units_.eye_corners;
  // Each unit as its FAPs move the face (unrounded) where a FAP moves a point: what a stream made
  // of it carries, so that a unit comes back from its own stream even where its table, held to
  // the fold bound, leaves its points a little off the FAP axes. Elsewhere (the nose base, the
  // nostrils, which no FAP moves but landmarks see) the table's own motion.
  const FdtToFapConverter to_faps(rig_);
  for (const Fdt& table : units.tables()) {
    names_.push_back(table.expression);
    const PointMotion carried = frame_motion(rig_, to_faps.convert(table));
    Fdt dense = table;
    dense.points = FittedPoints::dense;
    PointMotion motion = table_motion(rig_, dense);
    for (std::size_t p = 0; p < feature_point_count; ++p)
      if (carried.known[p]) motion.displacement[p] = carried.displacement[p];
    std::vector<double>& column = columns_.emplace_back();
    for (const Measure& measure : measures()) column.push_back(measure_of(measure, motion) / eye_corners_);
  }
}

const ActionUnitEstimator::Normal& ActionUnitEstimator::normal(std::uint64_t rows) const {
  for (const auto& kept : cached_)
    if (kept->rows == rows) return *kept;
  auto made = std::make_shared<Normal>();
  made->rows = rows;
  for (std::size_t m = 0; m < measures().size(); ++m)
    if (rows >> m & 1) made->used.push_back(m);
  const std::size_t n = columns_.size();
  made->gram.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j) {
      double sum = 0;
      for (std::size_t m : made->used) sum += columns_[i][m] * columns_[j][m];
      made->gram[i * n + j] = made->gram[j * n + i] = sum;
    }
  // Both sides and each side alternate frame by frame: keep a few sets of measures.
  if (cached_.size() >= 4) cached_.erase(cached_.begin());
  cached_.push_back(std::move(made));
  return *cached_.back();
}

AuEstimate ActionUnitEstimator::estimate(const PointMotion& input, FaceSide side, double dead_band) const {
  std::uint64_t rows = side_rows(side);
  for (std::size_t m = 0; m < measures().size(); ++m)
    if (!input.known[std::size_t(measures()[m].point)]) rows &= ~(std::uint64_t(1) << m);
  const Normal& normal_equations = normal(rows);
  const std::size_t n = columns_.size();
  AuEstimate result;
  result.motion = input.largest();
  result.points = normal_equations.used.size();
  result.intensity.assign(n, 0.0);
  std::vector<double> value(measures().size(), 0.0);
  double mm = 0;
  for (std::size_t m : normal_equations.used) {
    value[m] = measure_of(measures()[m], input) / eye_corners_;
    mm += value[m] * value[m];
  }
  if (mm == 0) {
    result.residual = 0;  // nothing moves: nothing is left to explain
    return result;
  }
  std::vector<double> b(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t m : normal_equations.used) b[i] += columns_[i][m] * value[m];
  result.intensity = nonnegative_least_squares(normal_equations.gram, b);
  // A unit whose motion at its estimate (the length of its measures) stays inside the dead band
  // is noise: it is left out and the rest solved again, until every unit kept moves beyond it.
  // The length, not the largest measure: jitter projected on any one unit has the same size,
  // while a unit that moves several points shows on all of them.
  if (dead_band > 0) {
    std::vector<double> gram = normal_equations.gram, rhs = b;
    for (int round = 0; round < 4; ++round) {
      bool dropped = false;
      for (std::size_t i = 0; i < n; ++i) {
        if (result.intensity[i] <= 0 || gram[i * n + i] == 0) continue;
        if (result.intensity[i] * std::sqrt(normal_equations.gram[i * n + i]) >= dead_band) continue;
        for (std::size_t j = 0; j < n; ++j) gram[i * n + j] = gram[j * n + i] = 0;
        rhs[i] = 0, dropped = true;
      }
      if (!dropped) break;
      result.intensity = nonnegative_least_squares(gram, rhs);
    }
  }
  // A table read back through its FAPs' motion can come out a rounding above 1: held silently.
  for (double& a : result.intensity)
    if (a > 1) result.clipped += a > 1 + clip_tolerance, a = 1;
  double left = 0;
  for (std::size_t m : normal_equations.used) {
    double r = value[m];
    for (std::size_t i = 0; i < n; ++i) r -= result.intensity[i] * columns_[i][m];
    left += r * r;
  }
  result.residual = std::sqrt(left / mm);
  return result;
}

SidedAuEstimate ActionUnitEstimator::estimate_sides(const PointMotion& input, double dead_band) const {
  return {estimate(input, FaceSide::both, dead_band), estimate(input, FaceSide::left, dead_band),
          estimate(input, FaceSide::right, dead_band)};
}

SidedAuEstimate ActionUnitEstimator::estimate_pair(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                                   const LandmarkLayout& layout, PupilSource pupils) const {
  PointMotion motion = landmark_point_motion(neutral, expressive, layout, pupils);
  // FACS's intensities are the face's own: a brow raised by a share of the subject's eye-nose
  // separation is raised as much as the rig's by the same share. So each point's motion is
  // scaled by the rig's FAP unit over the subject's, as MPEG-4 scales FAPs: the brows' height and
  // the nose by the eye-nose separation, the mouth by its width (x) and the mouth-nose separation (y); the
  // lids stay in the pupil frame's units (the iris, IRISD's measure, is no landmark).
  const FaceUnits subject = face_units(neutral_positions(neutral, layout));
  if (subject.valid())
    for (std::size_t p = 0; p < feature_point_count; ++p) {
      if (!motion.known[p]) continue;
      const int group = feature_point_table()[p].group;
      Vec2& d = motion.displacement[p];
      if (group == 4) d.y *= units_.ens / subject.ens;  // brows drawn together move by ES: the frame's unit
      if (group == 9) d = (units_.ens / subject.ens) * d;
      if (group == 2 || group == 8) d = Vec2{units_.mw / subject.mw * d.x, units_.mns / subject.mns * d.y};
    }
  return estimate_sides(motion, options_.landmark_dead_band);
}

PointMotion landmark_point_motion(const LandmarkFrame& neutral, const LandmarkFrame& expressive, const LandmarkLayout& layout,
                                  PupilSource pupils) {
  return by_feature_point(landmark_pair_motion(neutral, expressive, layout, pupils), layout);
}

std::string present_units(const AuEstimate& estimate, const std::vector<std::string>& units) {
  std::string present;
  for (std::size_t i = 0; i < estimate.intensity.size() && i < units.size(); ++i)
    if (estimate.intensity[i] >= au_presence_threshold) present += (present.empty() ? "" : "+") + units[i];
  return present;
}

std::string_view facs_letter(double intensity) {
  static constexpr std::array<std::string_view, 5> letters{"A", "B", "C", "D", "E"};
  if (!(intensity >= au_presence_threshold)) return "";
  const long step = std::lround(std::min(intensity, 1.0) * 5);
  return letters[std::size_t(std::clamp(step, 1L, 5L) - 1)];
}

bool action_unit_sided(std::string_view code) {
  static constexpr std::array<std::string_view, 11> sided{"AU01", "AU02", "AU04", "AU05", "AU06", "AU07",
                                                          "AU12", "AU14", "AU15", "AU20", "AU43"};
  return std::find(sided.begin(), sided.end(), code) != sided.end();
}

void append_au_csv_header(std::string& out, const std::vector<std::string>& units) {
  out += "input,frame";
  for (const std::string& unit : units) out += "," + unit;
  for (const std::string& unit : units)
    if (action_unit_sided(unit)) out += "," + unit + "L," + unit + "R";
  out += ",residual\n";
}

void append_au_csv_row(std::string& out, std::string_view input, std::string_view frame, const SidedAuEstimate& estimate,
                       const std::vector<std::string>& units, AuScale scale) {
  auto at = std::back_inserter(out);
  out += csv_field(input);
  out += ',';
  out += frame;
  const auto value = [&](double intensity) {
    if (scale == AuScale::facs) {
      out += ',';
      out += facs_letter(intensity);
    } else {
      fmt::format_to(at, ",{:.3f}", intensity + 0.0);
    }
  };
  for (double intensity : estimate.both.intensity) value(intensity);
  for (std::size_t i = 0; i < units.size() && i < estimate.both.intensity.size(); ++i)
    if (action_unit_sided(units[i])) value(estimate.left.intensity[i]), value(estimate.right.intensity[i]);
  fmt::format_to(at, ",{:.4f}\n", estimate.both.residual);
}

std::vector<UnitPair> ActionUnitEstimator::inseparable(double threshold) const {
  // The measures whose points a 68-point set gives.
  const LandmarkLayout& layout = builtin_layout("ibug68");
  PointSet given;
  for (const LayoutLandmark& landmark : layout.landmarks)
    if (landmark.feature_point >= 0) given.set(std::size_t(landmark.feature_point));
  for (const DerivedPoint& point : layout.derived)
    if (point.feature_point >= 0) given.set(std::size_t(point.feature_point));
  std::uint64_t rows = 0;
  for (std::size_t m = 0; m < measures().size(); ++m)
    if (given[std::size_t(measures()[m].point)]) rows |= std::uint64_t(1) << m;
  const Normal& all = normal(rows);
  const std::size_t n = columns_.size();
  std::vector<UnitPair> pairs;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double gii = all.gram[i * n + i], gjj = all.gram[j * n + j];
      if (gii <= 0 || gjj <= 0) continue;
      const double cosine = all.gram[i * n + j] / std::sqrt(gii * gjj);
      if (std::abs(cosine) >= threshold) pairs.push_back({names_[i], names_[j], cosine});
    }
  return pairs;
}

}  // namespace fapkit
