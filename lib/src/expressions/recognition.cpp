#include "fapkit/expressions/recognition.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/core/error.hpp"

namespace fapkit {

namespace {

using PointSet = std::bitset<feature_point_count>;

PointSet owned_points(const FaceRig& rig) {
  PointSet owned;
  for (int region = 1; region <= region_count; ++region)
    for (int point : rig.owned(region)) owned.set(std::size_t(point));
  return owned;
}

}  // namespace

PointSet fap_carried_points(const FaceRig& rig) {
  PointSet carried;
  for (int fap : rig.in_plane_faps())
    for (const FapStep& step : rig.steps(fap)) carried.set(std::size_t(step.point));
  return carried & owned_points(rig);
}

double PointMotion::largest() const {
  double largest = 0;
  for (std::size_t p = 0; p < known.size(); ++p)
    if (known[p]) largest = std::max(largest, norm(displacement[p]));
  return largest;
}

double PointMotion::rms(const std::bitset<feature_point_count>& on) const {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t p = 0; p < known.size(); ++p)
    if (known[p] && on[p]) sum += dot(displacement[p], displacement[p]), ++count;
  return count > 0 ? std::sqrt(sum / double(count)) : 0.0;
}

PointSet known_points(const FaceRig& rig, const Fdt& table) {
  return table.points == FittedPoints::fap ? fap_carried_points(rig) : owned_points(rig);
}

PointMotion table_motion(const FaceRig& rig, const Fdt& table) {
  PointMotion motion;
  motion.known = known_points(rig, table);
  const RigMotion moved(rig, table);
  for (std::size_t p = 0; p < motion.known.size(); ++p)
    if (motion.known[p]) motion.displacement[p] = moved(int(p));
  return motion;
}

PointMotion frame_motion(const FaceRig& rig, const FapFrame& frame) {
  PointMotion motion;
  motion.known = observable_points(frame) & owned_points(rig);
  for (int fap : rig.in_plane_faps()) {
    if (!frame.has(fap)) continue;
    for (const FapStep& step : rig.steps(fap))
      if (motion.known[std::size_t(step.point)])
        motion.displacement[std::size_t(step.point)] = motion.displacement[std::size_t(step.point)] +
                                                        frame.value(fap) * step.normalised;
  }
  return motion;
}

namespace {

// How many deviations of the noise the input's projection on the table's motion stands out, in
// the noise's own metric: with the noise's covariance C, v' C^-1 u / sqrt(v' C^-1 v), which is
// standard normal where the input is noise alone. C = variance (D + B B'): D the points' own
// shares, B the alignment's four errors (a shift in x and in y, a scale, a turn about its centre)
// as each moves the points, scaled to unit variance; C^-1 by Woodbury's identity, through the
// 4 x 4 matrix I + B' D^-1 B.
double projection_deviations(std::span<const WeightedMotion> points, const AlignedNoise& noise) {
  using Vector4 = Eigen::Vector4d;
  double vu = 0, vv = 0;
  Vector4 bv = Vector4::Zero(), bu = Vector4::Zero();
  Eigen::Matrix4d inner = Eigen::Matrix4d::Identity();
  const bool aligned = noise.points > 0 && noise.spread > 0;
  const double by_count = aligned ? 1 / std::sqrt(double(noise.points)) : 0, by_spread = aligned ? 1 / std::sqrt(noise.spread) : 0;
  for (const WeightedMotion& p : points) {
    const double share = p.variance_share;
    vu += dot(p.table, p.input) / share, vv += dot(p.table, p.table) / share;
    if (!aligned) continue;
    const Vec2 r = p.at - noise.centre;
    // The point's displacement under each unit error: columns of its two rows of B.
    Eigen::Matrix<double, 2, 4> b;
    b << by_count, 0, by_spread * r.x, -by_spread * r.y,  //
        0, by_count, by_spread * r.y, by_spread * r.x;
    bv += b.transpose() * Eigen::Vector2d(p.table.x, p.table.y) / share;
    bu += b.transpose() * Eigen::Vector2d(p.input.x, p.input.y) / share;
    inner += b.transpose() * b / share;
  }
  if (aligned) {
    const Eigen::LDLT<Eigen::Matrix4d> solve(inner);
    vu -= bv.dot(solve.solve(bu));
    vv -= bv.dot(solve.solve(bv));
  }
  return vv > 0 ? vu / std::sqrt(noise.variance * vv) : 0;
}

}  // namespace

IntensityFit fit_weighted_intensity(std::span<const WeightedMotion> points, const std::optional<AlignedNoise>& noise) {
  double uu = 0, uv = 0, vv = 0, weight = 0;
  IntensityFit fit;
  fit.points = points.size();
  for (const WeightedMotion& p : points) {
    uu += p.weight * dot(p.input, p.input), uv += p.weight * dot(p.input, p.table), vv += p.weight * dot(p.table, p.table);
    weight += p.weight;
  }
  if (uu == 0) return fit;
  fit.intensity = vv > 0 ? std::max(0.0, uv / vv) : 0.0;
  // The residual summed point by point: uu - 2 s uv + s^2 vv would lose half the digits to
  // cancellation for a near-perfect match.
  double left = 0;
  std::vector<double> residuals;
  residuals.reserve(points.size());
  for (const WeightedMotion& p : points) {
    const Vec2 r = p.input - fit.intensity * p.table;
    left += p.weight * dot(r, r);
    residuals.push_back(dot(r, r));
  }
  fit.distance = std::sqrt(left / uu);
  // |r|^2 of 2-D Gaussian noise of variance sigma^2 per coordinate has the median 2 ln 2 sigma^2.
  const auto middle = residuals.begin() + std::ptrdiff_t(residuals.size() / 2);
  std::nth_element(residuals.begin(), middle, residuals.end());
  const double residual_sigma2 = *middle / (2 * std::log(2.0));
  fit.noise_share = 2 * residual_sigma2 * weight / uu;
  // Whether the table's motion is in the input, against the measured noise where given (a motion
  // no table explains is then no noise), else the residual's, the same at every point.
  const AlignedNoise against = noise ? *noise : AlignedNoise{residual_sigma2, 0, {}, 0};
  fit.deviations = against.variance > 0 ? projection_deviations(points, against) : 0;
  fit.significant = uv > 0 && (against.variance == 0 || fit.deviations >= significant_z);
  return fit;
}

ScaledMatch scaled_match(std::span<const double> input, std::span<const double> reference) {
  if (input.size() != reference.size())
    throw InvalidArgument({}, fmt::format("{} input values but {} reference values", input.size(), reference.size()));
  double xx = 0, xm = 0, mm = 0;
  for (std::size_t i = 0; i < input.size(); ++i)
    xx += input[i] * input[i], xm += input[i] * reference[i], mm += reference[i] * reference[i];
  ScaledMatch match;
  if (!(xx > 0)) return match;
  match.scale = mm > 0 ? std::max(0.0, xm / mm) : 0.0;
  double left = 0;
  for (std::size_t i = 0; i < input.size(); ++i) {
    const double r = input[i] - match.scale * reference[i];
    left += r * r;
  }
  match.distance = std::sqrt(left / xx);
  return match;
}

std::vector<double> region_weights(std::span<const int> point_regions) {
  std::array<int, region_count + 1> per_region{};
  for (int region : point_regions) ++per_region.at(std::size_t(region));
  std::vector<double> weights;
  weights.reserve(point_regions.size());
  for (int region : point_regions) weights.push_back(1.0 / per_region[std::size_t(region)]);
  return weights;
}

IntensityFit fit_weighted_intensity(std::vector<WeightedMotion> points, std::span<const int> point_regions,
                                    PointWeights weights, const std::optional<AlignedNoise>& noise) {
  if (weights == PointWeights::per_region) {
    const std::vector<double> shares = region_weights(point_regions);
    for (std::size_t k = 0; k < points.size(); ++k) points[k].weight = shares[k];
  }
  return fit_weighted_intensity(points, noise);
}

IntensityFit fit_intensity(const FaceRig& rig, const PointMotion& input, const PointMotion& table, PointWeights weights) {
  const PointSet common = input.known & table.known;
  std::vector<WeightedMotion> points;
  std::vector<int> regions;
  for (std::size_t p = 0; p < common.size(); ++p)
    if (common[p]) {
      points.push_back({input.displacement[p], table.displacement[p]});
      regions.push_back(rig.regions().owner(int(p)));
    }
  return fit_weighted_intensity(std::move(points), regions, weights);
}

double table_spread(const Fdt& table) {
  std::vector<double> distances;
  for (const FdtSource& source : table.sources)
    if (source.distance) distances.push_back(*source.distance);
  if (distances.empty()) return default_spread;
  std::sort(distances.begin(), distances.end());
  const std::size_t half = distances.size() / 2;
  return distances.size() % 2 == 1 ? distances[half] : (distances[half - 1] + distances[half]) / 2;
}

double unknown_limit(const IntensityFit& fit, double spread) {
  if (!fit.significant) return -1;
  const double d = std::min(spread, 0.999);
  const double rho2 = d * d / (1 - d * d);
  return std::sqrt(rho2 * (1 - fit.distance * fit.distance) + noise_allowance * fit.noise_share);
}

double Classification::margin() const { return ranking.size() < 2 ? 0.0 : ranking[1].distance - ranking[0].distance; }

std::size_t Classification::tied() const {
  std::size_t count = 0;
  while (count < ranking.size() && ranking[count].distance - ranking.front().distance <= tie_tolerance) ++count;
  return count;
}

std::string Classification::verdict() const {
  if (neutral) return "neutral";
  if (unknown || ranking.empty()) return "unknown";
  std::string names = ranking.front().expression;
  for (std::size_t i = 1; i < tied(); ++i) names += "|" + ranking[i].expression;
  return names;
}

Classification ranked_classification(std::vector<ExpressionMatch> matches, double motion, const ClassifyOptions& options) {
  Classification result;
  result.motion = motion;
  result.neutral = motion < options.neutral_threshold;
  result.ranking = std::move(matches);
  std::stable_sort(result.ranking.begin(), result.ranking.end(), [](const ExpressionMatch& a, const ExpressionMatch& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.expression < b.expression);
  });
  result.unknown = !result.neutral && (result.ranking.empty() || result.ranking.front().distance >
                                                                     options.unknown_above.value_or(result.ranking.front().limit));
  return result;
}

ExpressionClassifier::ExpressionClassifier(const ExpressionLibrary& library, FaceRig rig, ClassifyOptions options)
    : rig_(std::move(rig)), options_(options) {
  for (const Fdt& table : library.tables()) tables_.push_back({table.expression, table_motion(rig_, table), table_spread(table)});
}

Classification ExpressionClassifier::classify(const PointMotion& input) const {
  std::vector<ExpressionMatch> matches;
  for (const Table& table : tables_) {
    const IntensityFit fit = fit_intensity(rig_, input, table.motion, options_.weights);
    matches.push_back({table.name, fit.distance, fit.intensity, fit.points, unknown_limit(fit, table.spread)});
  }
  return ranked_classification(std::move(matches), input.largest(), options_);
}

SegmentFinder::SegmentFinder(const FapToFdtConverter& converter, SegmentOptions options, Visit visit)
    : converter_(&converter), options_(options), visit_(std::move(visit)) {}

void SegmentFinder::add(const FapFrame& frame) {
  const bool moving = frame_motion(converter_->rig(), frame).largest() >= options_.threshold;
  if (moving && !open_) {
    open_.emplace(*converter_, options_.plateau);
    first_ = frames_;
  }
  if (!moving && open_) close();
  if (open_) open_->add(frame);
  ++frames_;
}

void SegmentFinder::finish() {
  if (open_) close();
}

void SegmentFinder::close() {
  const std::size_t length = frames_ - first_;
  if (length >= options_.min_frames) {
    Segment segment{first_, frames_ - 1, open_->result()};
    // The finder counts the segment's frames from 0; the stream counts from its start.
    segment.plateau.apex += first_, segment.plateau.first += first_, segment.plateau.last += first_;
    visit_(segment);
  }
  open_.reset();
}

StreamMatch classify_plateau(FapReader& reader, const ExpressionClassifier& classifier) {
  return classify_plateau(reader, classifier.rig(), [&](const FapFrame& frame) { return classifier.classify(frame); });
}

std::vector<StreamMatch> classify_segments(FapReader& reader, const ExpressionClassifier& classifier,
                                           const SegmentOptions& options) {
  return classify_segments(
      reader, classifier.rig(), [&](const FapFrame& frame) { return classifier.classify(frame); }, options);
}

StreamMatch classify_plateau(FapReader& reader, const FaceRig& rig, const FrameClassifier& classify) {
  const FapToFdtConverter converter(rig);
  ChosenFrame chosen = choose_frame(reader, converter, FrameChoice::plateau, 0, expression_plateau);
  StreamMatch match;
  match.first = chosen.plateau->first, match.last = chosen.plateau->last;
  match.apex_number = chosen.frame.number;
  match.result = classify(chosen.frame);
  match.plateau = std::move(*chosen.plateau);
  return match;
}

std::vector<StreamMatch> classify_segments(FapReader& reader, const FaceRig& rig, const FrameClassifier& classify,
                                           const SegmentOptions& options) {
  const FapToFdtConverter converter(rig);
  std::vector<StreamMatch> matches;
  SegmentFinder finder(converter, options, [&](const Segment& segment) {
    StreamMatch& match = matches.emplace_back();
    match.part = StreamMatch::Part::segment;
    match.first = segment.first, match.last = segment.last;
    match.plateau = segment.plateau;
    match.result = classify(segment.plateau.median);
  });
  // The apex too: for a stream without a segment, how far from neutral it gets.
  ApexFinder apex(converter);
  FapFrame frame;
  while (reader.next(frame)) finder.add(frame), apex.add(frame);
  finder.finish();
  if (matches.empty() && !apex.empty()) {
    StreamMatch& match = matches.emplace_back();
    match.part = StreamMatch::Part::no_segment;
    match.first = match.last = apex.index();
    match.apex_number = apex.frame().number;
    match.result = classify(apex.frame());
    match.result.neutral = true;
  }
  return matches;
}

}  // namespace fapkit
