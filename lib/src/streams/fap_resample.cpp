#include "fapkit/streams/fap_resample.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "fapkit/core/error.hpp"

namespace fapkit {
namespace {

constexpr double time_slack = 1e-9;  // seconds: an output this close to an input frame takes it

void check_rate(double fps) {
  if (!(fps > 0) || !std::isfinite(fps))
    throw InvalidArgument({}, fmt::format("frame rate must be a positive number, not {}", fps));
}

}  // namespace

Resampler::Resampler(double stream_fps, bool millisecond_frames, double fps, Emit emit)
    : time_{0, stream_fps, millisecond_frames}, fps_(fps), emit_(std::move(emit)) {
  check_rate(fps);
}

void Resampler::load(const FapFrame& frame, Held& held) {
  held.written = frame;
  set_so_far_ |= frame.mask;
  held.known = set_so_far_;
  held.pose = frame;
  resolver_.resolve(held.pose);
}

void Resampler::emit_before(double limit, bool between) {
  const double t0 = time_.seconds(at_.written.number);
  const double t1 = between ? time_.seconds(after_.written.number) : t0;
  for (;; ++next_) {
    const double t = static_cast<double>(next_) / fps_;
    if (between ? !(t + time_slack < limit) : t > limit + time_slack) return;
    FapFrame frame;
    frame.number = next_;
    const FapFrame& before = at_.written;
    if (before.has(1)) frame.set(1, before.value(1)), frame.viseme = before.viseme;
    if (before.has(2)) frame.set(2, before.value(2)), frame.expression = before.expression;
    const double weight = between && t1 > t0 ? (t - t0) / (t1 - t0) : 0;
    for (int fap = 3; fap <= fap_count; ++fap) {
      if (!at_.known.test(static_cast<std::size_t>(fap))) continue;
      const double v0 = at_.pose.value(fap);
      const double v1 = between ? after_.pose.value(fap) : v0;
      frame.set(fap, std::nearbyint(v0 + weight * (v1 - v0)));
    }
    emit_(frame);
  }
}

void Resampler::add(const FapFrame& frame) {
  if (finished_) throw InvalidArgument({}, "resampler: a frame after finish");
  if (held_ == 0) {
    time_.first_number = frame.number;
    load(frame, at_);
    held_ = 1;
    return;
  }
  if (held_ == 2) std::swap(at_, after_);
  load(frame, after_);
  held_ = 2;
  // Every output before this frame's time lies between the two frames held.
  emit_before(time_.seconds(after_.written.number), true);
}

void Resampler::finish() {
  if (finished_ || held_ == 0) {
    finished_ = true;
    return;
  }
  if (held_ == 2) std::swap(at_, after_);
  emit_before(time_.seconds(at_.written.number), false);  // up to the last frame, from it alone
  finished_ = true;
}

FapHeader resampled_header(const FapHeader& header, double fps) {
  FapHeader out;
  out.present = true;
  out.name = header.name;
  out.fps = fps;
  return out;
}

FapStream resample(const FapStream& stream, double fps) {
  FapStream out;
  out.header = resampled_header(stream.header, fps);
  Resampler resampler(stream.header.fps, stream.dialect.millisecond_frames, fps,
                      [&](const FapFrame& frame) { out.frames.push_back(frame); });
  for (const FapFrame& frame : stream.frames) resampler.add(frame);
  resampler.finish();
  return out;
}

void resample(const StoredFapStream& stream, double fps, const std::function<void(const FapFrame&)>& emit) {
  Resampler resampler(stream.header.fps, stream.dialect.millisecond_frames, fps, emit);
  FapFrame frame;
  for (std::size_t i = 0; i < stream.frames.size(); ++i) {
    stream.frames.get(i, frame);
    resampler.add(frame);
  }
  resampler.finish();
}

bool millisecond_frames_of(const std::string& path) {
  FapReader reader(path, {.warnings = {}, .unmasked = std::nullopt});
  FapFrame frame;
  while (reader.next(frame)) {
  }
  return reader.dialect().millisecond_frames;
}

void resample_file(const std::string& path, double fps, const ReadOptions& read,
                   const std::function<void(const FapHeader&)>& start, const Resampler::Emit& emit) {
  if (path == "-") throw InvalidArgument({path}, "standard input cannot be read twice: resample a stored stream of it");
  const bool milliseconds = millisecond_frames_of(path);
  FapReader reader(path, read);
  Resampler resampler(reader.header().fps, milliseconds, fps, emit);
  start(resampled_header(reader.header(), fps));
  FapFrame frame;
  while (reader.next(frame)) resampler.add(frame);
  resampler.finish();
}

}  // namespace fapkit
