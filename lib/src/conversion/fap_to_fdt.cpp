#include "fapkit/conversion/fap_to_fdt.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace fapkit {
namespace {
std::size_t at(int index) { return static_cast<std::size_t>(index); }
}  // namespace

RegionFitReport region_report(int region, const FitResult& fit) {
  return {region,      fit.points,      fit.rank,  fit.condition, fit.rms_residual, fit.model,
          fit.bounded, fit.min_jacobian, fit.ridge, fit.damping,   fit.unfolding};
}

std::optional<Warning> fold_warning(const FrameFdt& fdt, const SourceLocation& where) {
  std::string regions;
  for (const RegionFitReport& region : fdt.report)
    if (region.fold_limited()) regions += (regions.empty() ? "" : ", ") + std::to_string(region.region);
  if (regions.empty()) return std::nullopt;
  return Warning{"W-FIT-FOLD", where,
                 fmt::format("the fit of region{} {} folded between its points and was damped to keep det J >= its bound",
                             regions.find(',') == std::string::npos ? "" : "s", regions)};
}

FapToFdtConverter::FapToFdtConverter(FaceRig rig, ConvertOptions options)
    : rig_(std::move(rig)),
      options_(options),
      pupil_points_{feature_point_index(left_pupil_id), feature_point_index(right_pupil_id)} {
  check_fit_options(options_.fit);  // the fitters are made later, per set of observed points
  for (int region = 1; region <= region_count; ++region) {
    auto& candidates = candidates_[at(region - 1)];
    candidates = rig_.owned(region);
    if (options_.use_shared_points)
      candidates.insert(candidates.end(), rig_.shared(region).begin(), rig_.shared(region).end());
    if (candidates.size() > 64)
      throw InvalidArgument({}, "region " + std::to_string(region) + " has more than 64 points");
  }
}

void FapToFdtConverter::targets(const FapFrame& frame, RigPoints& moved) const {
  moved = rig_.neutral();
  for (int fap : rig_.in_plane_faps()) {
    if (!frame.has(fap)) continue;
    for (const FapStep& step : rig_.steps(fap))
      moved[at(step.point)] = moved[at(step.point)] + frame.value(fap) * step.normalised;
  }
}

std::array<bool, feature_point_count> FapToFdtConverter::observed(const FapFrame& frame) const {
  std::array<bool, feature_point_count> seen{};
  for (int fap : rig_.in_plane_faps())
    if (frame.has(fap))
      for (const FapStep& step : rig_.steps(fap)) seen[at(step.point)] = true;
  // In-plane FAPs never move the pupils, and the normalisation pins them: a shared pupil is
  // a known fixed point in every frame.
  for (int pupil : pupil_points_) seen[at(pupil)] = true;
  return seen;
}

const FapToFdtConverter::ObservedFit& FapToFdtConverter::fitter(int region, std::uint64_t observed_key,
                                                                 std::span<const int> points) const {
  auto& last = last_[at(region - 1)];
  if (last.second && last.first == observed_key) return *last.second;
  auto& cache = fitters_[at(region - 1)];
  auto found = cache.find(observed_key);
  if (found == cache.end()) {
    std::vector<Vec2> sources;
    RegionReference reference;
    sources.reserve(points.size());
    for (int point : points) {
      sources.push_back(rig_.neutral(point));
      reference.push_back({feature_point_table()[at(point)].id, sources.back()});
    }
    found = cache.emplace(observed_key, ObservedFit{QuadraticFitter(sources, options_.fit), std::move(reference)}).first;
  }
  last = {observed_key, &found->second};
  return found->second;
}

template <class Visit>
void FapToFdtConverter::fit_regions(const FapFrame& frame, Visit&& visit) const {
  RigPoints moved;
  targets(frame, moved);
  // Which points are observed depends on the mask alone: found again when it changes.
  if (!observed_mask_ || *observed_mask_ != frame.mask) {
    observed_mask_.reset();
    const auto seen = observed(frame);
    for (int region = 1; region <= region_count; ++region) {
      // The fit takes the region's observed candidates; the key names that subset for the cache.
      ObservedPoints& subset = observed_points_[at(region - 1)];
      subset.count = 0;
      subset.key = 0;
      const auto& candidates = candidates_[at(region - 1)];
      for (std::size_t position = 0; position < candidates.size(); ++position) {
        const int point = candidates[position];
        if (!seen[at(point)]) continue;
        subset.key |= std::uint64_t{1} << position;
        subset.points[subset.count++] = point;
      }
    }
    observed_mask_ = frame.mask;
  }
  std::array<Vec2, 64> goal;
  for (int region = 1; region <= region_count; ++region) {
    const ObservedPoints& subset = observed_points_[at(region - 1)];
    for (std::size_t i = 0; i < subset.count; ++i) goal[i] = moved[at(subset.points[i])];
    visit(region, fitter(region, subset.key, {subset.points.data(), subset.count}),
          std::span<const Vec2>(goal.data(), subset.count));
  }
}

FrameFdt FapToFdtConverter::convert(const FapFrame& frame) const {
  FrameFdt result;
  result.table.points = FittedPoints::fap;
  fit_regions(frame, [&](int region, const ObservedFit& observed, std::span<const Vec2> goal) {
    FitResult fit = observed.fitter.fit(goal);
    result.table.region(region) = fit.map;
    result.table.reference[at(region - 1)] = observed.reference;
    result.report[at(region - 1)] = region_report(region, fit);
  });
  return result;
}

Fdt FapToFdtConverter::convert_table(const FapFrame& frame) const {
  Fdt table;
  table.points = FittedPoints::fap;
  fit_regions(frame, [&](int region, const ObservedFit& observed, std::span<const Vec2> goal) {
    table.region(region) = observed.fitter.solve(goal);
  });
  return table;
}

double FapToFdtConverter::displacement(const FapFrame& frame) const {
  RigPoints moved;
  targets(frame, moved);
  double sum = 0;
  for (int point = 0; point < feature_point_count; ++point) {
    const Vec2 delta = moved[at(point)] - rig_.neutral(point);
    sum += dot(delta, delta);
  }
  return std::sqrt(sum);
}

}  // namespace fapkit
