#include "fapkit/landmarks/track_to_fap.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/streams/fap_writer.hpp"

namespace fapkit {
namespace {

constexpr double radians_per_au = 1e-5;

// The set with its points replaced by the fitter's normalised ones.
LandmarkFrame normalised_set(const LandmarkFrame& frame, const LandmarkFdtFitter& fitter) {
  LandmarkFrame normalised = frame;
  normalised.points = fitter.normalised(frame);
  return normalised;
}

void set_rotations(const LandmarkFrame& frame, FapFrame& faps) {
  if (frame.head) {
    faps.set(48, frame.head->pitch / radians_per_au);
    faps.set(49, frame.head->yaw / radians_per_au);
    faps.set(50, frame.head->roll / radians_per_au);
  }
  if (frame.left_eye) faps.set(23, frame.left_eye->yaw / radians_per_au), faps.set(25, frame.left_eye->pitch / radians_per_au);
  if (frame.right_eye) faps.set(24, frame.right_eye->yaw / radians_per_au), faps.set(26, frame.right_eye->pitch / radians_per_au);
}

}  // namespace

TrackToFap::TrackToFap(const LandmarkFrame& neutral, const LandmarkLayout& layout, FaceRig target, TrackRoute route,
                       LandmarkFitOptions fit)
    : fitter_(neutral, layout, fit), target_(target), route_(route) {
  if (route_ == TrackRoute::transfer) {
    const Face observed = landmark_face(neutral, layout);
    for (int fap : target_.rig().representable_faps())
      for (const std::string& id : fap_info(fap).feature_points)
        if (observed.at(id) && (faps_.empty() || faps_.back() != fap)) faps_.push_back(fap);
    return;
  }
  Face subject = landmark_face(normalised_set(neutral, fitter_), layout, "tracked subject");
  subject.source = neutral.where.file;
  subject_.emplace(subject, target.regions());
  faps_ = subject_->in_plane_faps();
}

FapFrame TrackToFap::convert(const LandmarkFrame& frame) const {
  FapFrame faps;
  if (route_ == TrackRoute::transfer) {
    const FapFrame all = target_.convert(fitter_.fit_table(frame));
    for (int fap : faps_) faps.set(fap, all.value(fap));
  } else {
    const Face moved = landmark_face(normalised_set(frame, fitter_), fitter_.layout());
    for (int fap : faps_) {
      double sum = 0;
      int steps = 0;
      for (const FapStep& step : subject_->steps(fap)) {
        const auto& point = moved.points[std::size_t(step.point)];
        const double length = dot(step.normalised, step.normalised);
        if (!point || !(length > 0)) continue;
        const Vec2 displacement = subject_->pupils().forward(frontal(*point)) - subject_->neutral(step.point);
        sum += dot(displacement, step.normalised) / length, ++steps;
      }
      if (steps) faps.set(fap, sum / steps);
    }
  }
  set_rotations(frame, faps);
  return faps;
}

void FapValueLimiter::apply(FapFrame& frame) {
  for (int fap = 3; fap <= fap_count; ++fap) {
    if (!frame.has(fap)) continue;
    const FapInfo& info = fap_info(fap);
    double value = std::round(frame.value(fap));
    const double limit = double(info.range) * info.quant_step;
    if (limit > 0 && std::abs(value) > limit) value = std::clamp(value, -limit, limit), ++beyond_;
    if (const double kept = realisable_value(fap, value); kept != value) value = kept, ++negative_;
    frame.set(fap, value + 0.0);  // + 0.0 turns -0 into 0
  }
}

struct TrackFapSource::Impl {
  Impl(LandmarkFrames frames, const LandmarkFrame& neutral, const LandmarkLayout& layout, const FaceRig& target,
       TrackRoute route, LandmarkFitOptions fit)
      : frames(std::move(frames)), converter(neutral, layout, target, route, fit) {}

  std::unique_ptr<TrackSource> track;  // a track file's; null for frames from elsewhere
  FapHeader header;
  LandmarkFrames frames;
  TrackToFap converter;
  FapValueLimiter limiter;
  std::optional<FapFrame> last_eyes;
  long long given = 0;
  bool head = false, eyes = false;
};

TrackFapSource::TrackFapSource(const std::string& track, const FaceRig& target, const TrackFapOptions& options) {
  auto source = std::make_unique<TrackSource>(track, options.source);
  TrackSource& frames = *source;
  impl_ = std::make_unique<Impl>([&frames](LandmarkFrame& frame) { return frames.next(frame); },
                                 source->neutral().frame, source->layout(), target, options.route, options.fit);
  impl_->header.present = true;
  impl_->header.name = options.name.empty() ? std::filesystem::path(track).stem().string() : options.name;
  impl_->header.fps = source->rate().fps;
  impl_->track = std::move(source);
}

TrackFapSource::TrackFapSource(LandmarkFrames frames, const LandmarkFrame& neutral, const LandmarkLayout& layout,
                               const FaceRig& target, TrackRoute route, LandmarkFitOptions fit)
    : impl_(std::make_unique<Impl>(std::move(frames), neutral, layout, target, route, fit)) {}

TrackFapSource::~TrackFapSource() = default;

bool TrackFapSource::next(FapFrame& faps) {
  LandmarkFrame frame;
  if (!impl_->frames(frame)) return false;
  faps = impl_->converter.convert(frame);
  // A frame without gaze holds the eyes where they were: players differ on unmasked FAPs.
  if (faps.has(23) || faps.has(24)) impl_->last_eyes = faps;
  else if (impl_->last_eyes)
    for (int fap : {23, 24, 25, 26})
      if (impl_->last_eyes->has(fap)) faps.set(fap, impl_->last_eyes->value(fap));
  impl_->head = impl_->head || faps.has(48);
  impl_->eyes = impl_->eyes || faps.has(23) || faps.has(24);
  impl_->limiter.apply(faps);
  faps.number = impl_->given++;
  return true;
}

TrackFapSummary TrackFapSource::summary() const {
  TrackFapSummary summary;
  if (impl_->track) summary.track = impl_->track->info();
  summary.in_plane_faps = impl_->converter.in_plane_faps();
  summary.head = impl_->head;
  summary.eyes = impl_->eyes;
  summary.negative = impl_->limiter.negative();
  summary.beyond = impl_->limiter.beyond();
  return summary;
}

FapHeader TrackFapSource::header() const { return impl_->header; }

TrackFapSummary track_to_fap(const std::string& track, const std::string& output, const FaceRig& target,
                             const TrackFapOptions& options) {
  TrackFapSource source(track, target, options);
  FapWriter writer(output, source.header());
  FapFrame faps;
  while (source.next(faps)) writer.write(faps);
  writer.finish();
  return source.summary();
}

}  // namespace fapkit
