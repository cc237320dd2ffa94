#include "fapkit/landmarks/landmark_fdt.hpp"

#include <cmath>

#include "fapkit/landmarks/landmark_set.hpp"

namespace fapkit {
namespace {

std::vector<std::optional<Vec2>> normalise(const LandmarkFrame& frame, const PupilFrame& pupils) {
  std::vector<std::optional<Vec2>> points(frame.points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (frame.points[i]) points[i] = pupils.forward(*frame.points[i]);
  return points;
}

PupilFrame checked_pupil_frame(const LandmarkFrame& frame, const LandmarkLayout& layout) {
  check_landmarks(frame, layout);
  return landmark_pupil_frame(frame, layout);
}

}  // namespace

LandmarkFdtFitter::LandmarkFdtFitter(const LandmarkFrame& neutral, LandmarkLayout layout, LandmarkFitOptions options)
    : layout_(std::move(layout)), options_(options), pupils_(checked_pupil_frame(neutral, layout_)),
      neutral_set_(neutral), neutral_(normalise(neutral, pupils_)) {
  for (std::size_t i = 0; i < neutral_.size(); ++i)
    if (neutral_[i] && layout_.landmarks[i].region > 0) members_[std::size_t(layout_.landmarks[i].region - 1)].push_back(int(i));
  for (std::size_t k = 0; k < members_.size(); ++k) {
    std::vector<Vec2> sources;
    for (int i : members_[k]) {
      sources.push_back(*neutral_[std::size_t(i)]);
      reference_[k].push_back({landmark_name(layout_, std::size_t(i)), sources.back()});
    }
    fitters_.emplace_back(sources, options_.fit);
  }
}

std::vector<std::optional<Vec2>> LandmarkFdtFitter::normalised(const LandmarkFrame& frame) const {
  check_landmarks(frame, layout_);
  switch (options_.pupils.value_or(PupilSource::own)) {
    case PupilSource::neutral: return normalise(frame, pupils_);
    case PupilSource::aligned: return normalise(frame, aligned_pupil_frame(frame, neutral_set_, layout_));
    case PupilSource::own: break;
  }
  return normalise(frame, landmark_pupil_frame(frame, layout_));
}

template <class Visit>
void LandmarkFdtFitter::fit_regions(const LandmarkFrame& expressive, Visit&& visit) const {
  const auto moved = normalised(expressive);
  std::vector<Vec2> targets;
  for (std::size_t k = 0; k < members_.size(); ++k) {
    const auto& members = members_[k];
    targets.clear();
    bool complete = true;
    for (int i : members) {
      if (std::size_t(i) < moved.size() && moved[std::size_t(i)]) targets.push_back(*moved[std::size_t(i)]);
      else complete = false;
    }
    if (complete) {
      visit(int(k) + 1, fitters_[k], targets, reference_[k]);
      continue;
    }
    // A feature-point set may lack points the neutral has: fit the ones both have.
    std::vector<Vec2> sources;
    RegionReference reference;
    targets.clear();
    for (std::size_t position = 0; position < members.size(); ++position) {
      const std::size_t i = std::size_t(members[position]);
      if (i < moved.size() && moved[i])
        sources.push_back(*neutral_[i]), targets.push_back(*moved[i]), reference.push_back(reference_[k][position]);
    }
    visit(int(k) + 1, QuadraticFitter(sources, options_.fit), targets, reference);
  }
}

FrameFdt LandmarkFdtFitter::fit(const LandmarkFrame& expressive) const {
  FrameFdt result;
  result.table.points = FittedPoints::dense;
  fit_regions(expressive, [&](int region, const QuadraticFitter& fitter, const std::vector<Vec2>& targets,
                              const RegionReference& reference) {
    const FitResult fit = fitter.fit(targets);
    result.table.region(region) = fit.map;
    result.table.reference[std::size_t(region - 1)] = reference;
    result.report[std::size_t(region - 1)] = region_report(region, fit);
  });
  return result;
}

Fdt LandmarkFdtFitter::fit_table(const LandmarkFrame& expressive) const {
  Fdt table;
  table.points = FittedPoints::dense;
  fit_regions(expressive, [&](int region, const QuadraticFitter& fitter, const std::vector<Vec2>& targets,
                              const RegionReference& reference) {
    table.region(region) = fitter.solve(targets);
    table.reference[std::size_t(region - 1)] = reference;
  });
  return table;
}

double LandmarkFdtFitter::displacement(const LandmarkFrame& frame) const {
  const auto moved = normalised(frame);
  double sum = 0;
  for (const auto& members : members_)
    for (int i : members)
      if (std::size_t(i) < moved.size() && moved[std::size_t(i)]) {
        const Vec2 d = *moved[std::size_t(i)] - *neutral_[std::size_t(i)];
        sum += dot(d, d);
      }
  return std::sqrt(sum);
}

FrameFdt fit_landmark_fdt(const LandmarkFrame& neutral, const LandmarkFrame& expressive, const LandmarkLayout& layout,
                          const LandmarkFitOptions& options) {
  return LandmarkFdtFitter(neutral, layout, options).fit(expressive);
}

}  // namespace fapkit
