#include "fapkit/streams/fap_resample.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fapkit/core/error.hpp"
#include "fapkit/streams/fap_timing.hpp"
#include "fapkit/streams/fap_unmasked.hpp"

namespace fapkit {
namespace {

void check_rate(double fps) {
  if (!(fps > 0) || !std::isfinite(fps))
    throw InvalidArgument({}, fmt::format("frame rate must be a positive number, not {}", fps));
}

// An input frame as written, as a whole pose (the FAPs set so far resolved by `hold`), and
// which FAPs were set at or before it.
struct Held {
  FapFrame written, pose;
  std::bitset<fap_count + 1> known;
};

// The output frames in order from count input frames got by get(i, frame). Only the two
// input frames around the output time are held: memory beyond the input stays constant.
template <class Get, class Emit>
void resample_frames(std::size_t count, Get&& get, const FapTimeBase& time, double fps, Emit&& emit) {
  if (count == 0) return;
  UnmaskedResolver resolver(UnmaskedPolicy::hold);
  std::bitset<fap_count + 1> set_so_far;
  std::size_t loaded = 0;
  auto load = [&](Held& held) {
    get(loaded++, held.written);
    set_so_far |= held.written.mask;
    held.known = set_so_far;
    held.pose = held.written;
    resolver.resolve(held.pose);
  };
  Held at, after;  // input frames `index` and `index + 1` (the latter while there is one)
  std::size_t index = 0;
  load(at);
  if (count > 1) load(after);

  FapFrame last;
  get(count - 1, last);
  const double end = time.seconds(last.number);
  for (long long k = 0;; ++k) {
    const double t = static_cast<double>(k) / fps;
    if (t > end + 1e-9) break;
    while (index + 1 < count && time.seconds(after.written.number) <= t + 1e-9) {
      std::swap(at, after);
      ++index;
      if (index + 1 < count) load(after);
    }
    const FapFrame& before = at.written;
    FapFrame frame;
    frame.number = k;
    if (before.has(1)) frame.set(1, before.value(1)), frame.viseme = before.viseme;
    if (before.has(2)) frame.set(2, before.value(2)), frame.expression = before.expression;
    const bool between = index + 1 < count;
    double weight = 0;
    if (between) {
      double t0 = time.seconds(at.written.number), t1 = time.seconds(after.written.number);
      weight = t1 > t0 ? (t - t0) / (t1 - t0) : 0;
    }
    for (int fap = 3; fap <= fap_count; ++fap) {
      if (!at.known.test(static_cast<std::size_t>(fap))) continue;
      double v0 = at.pose.value(fap);
      double v1 = between ? after.pose.value(fap) : v0;
      frame.set(fap, std::nearbyint(v0 + weight * (v1 - v0)));
    }
    emit(frame);
  }
}

}  // namespace

FapHeader resampled_header(const FapHeader& header, double fps) {
  FapHeader out;
  out.present = true;
  out.name = header.name;
  out.fps = fps;
  return out;
}

FapStream resample(const FapStream& stream, double fps) {
  check_rate(fps);
  FapStream out;
  out.header = resampled_header(stream.header, fps);
  resample_frames(
      stream.frames.size(), [&](std::size_t i, FapFrame& frame) { frame = stream.frames[i]; }, time_base(stream), fps,
      [&](const FapFrame& frame) { out.frames.push_back(frame); });
  return out;
}

void resample(const StoredFapStream& stream, double fps, const std::function<void(const FapFrame&)>& emit) {
  check_rate(fps);
  const FapTimeBase time{stream.frames.empty() ? 0 : stream.frames.number(0), stream.header.fps,
                         stream.dialect.millisecond_frames};
  resample_frames(
      stream.frames.size(), [&](std::size_t i, FapFrame& frame) { stream.frames.get(i, frame); }, time, fps, emit);
}

}  // namespace fapkit
