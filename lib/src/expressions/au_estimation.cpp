#include "fapkit/expressions/au_estimation.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/core/csv_field.hpp"

namespace fapkit {

namespace {

using PointSet = std::bitset<feature_point_count>;

// A point this close to x = 0 (normalised units: half the pupil distance is 1) is on the midline.
constexpr double midline = 1e-6;

}  // namespace

struct ActionUnitEstimator::Normal {
  PointSet common;
  FaceSide side = FaceSide::both;
  std::vector<int> points;
  std::vector<double> weight;    // per point of `points`
  std::vector<Vec2> motion;      // motion[unit * points + k]: unit's motion at points[k]
  std::vector<double> gram;      // n x n
};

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

ActionUnitEstimator::ActionUnitEstimator(const ExpressionLibrary& units, FaceRig rig, PointWeights weights)
    : rig_(std::move(rig)), weights_(weights) {
  known_.set();
  // Each unit as its FAPs move the face (unrounded): what a stream made of it carries, so that a
  // unit comes back from its own stream even where its table, held to the fold bound, leaves its
  // points a little off the FAP axes.
  const FdtToFapConverter to_faps(rig_);
  for (const Fdt& table : units.tables()) {
    names_.push_back(table.expression);
    motions_.push_back(frame_motion(rig_, to_faps.convert(table)));
    known_ &= motions_.back().known;
  }
  for (std::size_t p = 0; p < feature_point_count; ++p) {
    if (!known_[p]) continue;
    const double x = rig_.neutral(int(p)).x;
    if (x >= -midline) left_.set(p);
    if (x <= midline) right_.set(p);
  }
}

const ActionUnitEstimator::Normal& ActionUnitEstimator::normal(const PointSet& common, FaceSide side) const {
  if (cached_ && cached_->common == common && cached_->side == side) return *cached_;
  auto made = std::make_shared<Normal>();
  made->common = common, made->side = side;
  std::array<int, region_count + 1> per_region{};
  for (std::size_t p = 0; p < common.size(); ++p)
    if (common[p]) ++per_region[std::size_t(rig_.regions().owner(int(p)))], made->points.push_back(int(p));
  for (int p : made->points)
    made->weight.push_back(weights_ == PointWeights::per_region ? 1.0 / per_region[std::size_t(rig_.regions().owner(p))] : 1.0);
  const std::size_t n = motions_.size(), m = made->points.size();
  made->motion.resize(n * m);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < m; ++k) made->motion[i * m + k] = motions_[i].displacement[std::size_t(made->points[k])];
  made->gram.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j) {
      double sum = 0;
      for (std::size_t k = 0; k < m; ++k) sum += made->weight[k] * dot(made->motion[i * m + k], made->motion[j * m + k]);
      made->gram[i * n + j] = made->gram[j * n + i] = sum;
    }
  cached_ = std::move(made);
  return *cached_;
}

AuEstimate ActionUnitEstimator::estimate(const PointMotion& input, FaceSide side) const {
  PointSet common = input.known & known_;
  if (side == FaceSide::left) common &= left_;
  if (side == FaceSide::right) common &= right_;
  const Normal& normal_equations = normal(common, side);
  const std::size_t n = motions_.size(), m = normal_equations.points.size();
  AuEstimate result;
  result.motion = input.largest();
  result.points = m;
  result.intensity.assign(n, 0.0);
  std::vector<Vec2> u(m);
  double uu = 0;
  for (std::size_t k = 0; k < m; ++k) {
    u[k] = input.displacement[std::size_t(normal_equations.points[k])];
    uu += normal_equations.weight[k] * dot(u[k], u[k]);
  }
  if (uu == 0) {
    result.residual = 0;  // nothing moves: nothing is left to explain
    return result;
  }
  std::vector<double> b(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < m; ++k) b[i] += normal_equations.weight[k] * dot(normal_equations.motion[i * m + k], u[k]);
  result.intensity = nonnegative_least_squares(normal_equations.gram, b);
  // The residual summed point by point (no cancellation for a near-perfect fit).
  double left = 0;
  for (std::size_t k = 0; k < m; ++k) {
    Vec2 r = u[k];
    for (std::size_t i = 0; i < n; ++i)
      if (result.intensity[i] > 0) r = r - result.intensity[i] * normal_equations.motion[i * m + k];
    left += normal_equations.weight[k] * dot(r, r);
  }
  result.residual = std::sqrt(left / uu);
  return result;
}

PointMotion layout_table_motion(const FaceRig& rig, const Fdt& table, const LandmarkLayout& layout) {
  PointMotion motion = table_motion(rig, table);
  if (layout.by_feature_point()) return motion;
  PointSet given;
  for (const LayoutLandmark& landmark : layout.landmarks)
    if (landmark.feature_point >= 0) given.set(std::size_t(landmark.feature_point));
  for (const DerivedPoint& point : layout.derived)
    if (point.feature_point >= 0) given.set(std::size_t(point.feature_point));
  motion.known &= given;
  for (std::size_t p = 0; p < motion.known.size(); ++p)
    if (!motion.known[p]) motion.displacement[p] = {};
  return motion;
}

std::string present_units(const AuEstimate& estimate, const std::vector<std::string>& units) {
  std::string present;
  for (std::size_t i = 0; i < estimate.intensity.size() && i < units.size(); ++i)
    if (estimate.intensity[i] >= au_presence_threshold) present += (present.empty() ? "" : "+") + units[i];
  return present;
}

void append_au_csv_header(std::string& out, const std::vector<std::string>& units) {
  out += "input,frame";
  for (const std::string& unit : units) out += "," + unit;
  out += ",residual\n";
}

void append_au_csv_row(std::string& out, std::string_view input, std::string_view frame, const AuEstimate& estimate) {
  auto at = std::back_inserter(out);
  out += csv_field(input);
  out += ',';
  out += frame;
  for (double value : estimate.intensity) fmt::format_to(at, ",{:.3f}", value + 0.0);
  fmt::format_to(at, ",{:.4f}\n", estimate.residual);
}

std::vector<UnitPair> ActionUnitEstimator::inseparable(double threshold) const {
  const Normal& all = normal(known_, FaceSide::both);
  const std::size_t n = motions_.size();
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
