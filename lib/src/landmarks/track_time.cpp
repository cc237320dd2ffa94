#include "fapkit/landmarks/track_time.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fapkit {

TrackRate track_rate(std::span<const LandmarkFrame> frames) {
  TrackRate rate;
  std::vector<double> steps;
  for (std::size_t i = 1; i < frames.size() && i <= timestamp_frames; ++i) {
    if (!frames[i].time || !frames[i - 1].time) {
      rate.note = "the track has no timestamps";
      return rate;
    }
    steps.push_back(*frames[i].time - *frames[i - 1].time);
  }
  if (steps.empty()) {
    rate.note = frames.empty() || !frames.front().time ? "the track has no timestamps" : "one frame has no rate";
    return rate;
  }
  // The mean step over the span: timestamps written to a millisecond (OpenFace) alternate 33
  // and 34 ms at 30 fps, so no single step is the rate.
  const double step = (*frames[steps.size()].time - *frames.front().time) / double(steps.size());
  const auto regular = std::count_if(steps.begin(), steps.end(), [&](double s) { return std::abs(s - step) <= 0.25 * step; });
  if (!(step > 0) || double(regular) < 0.9 * double(steps.size())) {
    rate.note = "the timestamps do not advance in regular steps";
    return rate;
  }
  // Millisecond timestamps leave the mean a little off a whole rate: 29.999 is 30.
  const double fps = std::abs(1 / step - std::round(1 / step)) < 0.01 ? std::round(1 / step) : 1 / step;
  if (fps < 1 || fps > 240) {
    rate.note = fmt::format("the timestamps advance {:.4g} s a frame ({:.4g} fps), not a video's rate", step, fps);
    return rate;
  }
  rate.fps = fps;
  rate.from_timestamps = true;
  return rate;
}

std::size_t frames_in(double seconds, double fps, std::size_t available) {
  const double count = std::floor(seconds * fps);
  if (!(count >= 1)) return std::min<std::size_t>(1, available);
  return std::min(available, count >= double(available) ? available : std::size_t(count));
}

}  // namespace fapkit
