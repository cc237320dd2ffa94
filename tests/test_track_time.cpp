// fapkit/landmarks/track_time.hpp: a track's frame rate from its timestamps, and its first seconds.
#include <cmath>
#include <vector>

#include "fapkit/landmarks/track_time.hpp"
#include "support.hpp"

using namespace fapkit;

namespace {

// Frames stamped at these times (seconds); a negative time leaves the frame without one.
std::vector<LandmarkFrame> stamped(const std::vector<double>& times) {
  std::vector<LandmarkFrame> frames(times.size());
  for (std::size_t i = 0; i < times.size(); ++i)
    if (times[i] >= 0) frames[i].time = times[i];
  return frames;
}

std::vector<double> steps_of(double step, int count) {
  std::vector<double> times;
  for (int i = 0; i < count; ++i) times.push_back(i * step);
  return times;
}

}  // namespace

TEST_CASE("timestamps rounded to milliseconds at 30 fps give 30 exactly") {
  std::vector<double> times;
  for (int i = 0; i < 90; ++i) times.push_back(std::round(i * 1000.0 / 30) / 1000);  // 33 and 34 ms steps
  const TrackRate rate = track_rate(stamped(times));
  CHECK(rate.from_timestamps);
  CHECK(rate.fps == 30);
  CHECK(rate.note.empty());
}

TEST_CASE("a rate off a whole number is kept as it is, one dropped frame in twenty does not spoil it") {
  CHECK(track_rate(stamped(steps_of(1 / 12.5, 40))).fps == doctest::Approx(12.5));
  std::vector<double> dropped = steps_of(0.04, 40);
  for (std::size_t i = 20; i < dropped.size(); ++i) dropped[i] += 0.04;  // one step of 80 ms in 39
  const TrackRate rate = track_rate(stamped(dropped));
  CHECK(rate.from_timestamps);
  CHECK(rate.fps == doctest::Approx(1 / (0.04 * 40 / 39)).epsilon(1e-9));
}

TEST_CASE("no usable timestamps: the default rate and a note saying why") {
  const std::vector<std::pair<std::vector<double>, std::string>> cases = {
      {{-1, -1, -1}, "the track has no timestamps"},
      {{0, 0.033, -1}, "the track has no timestamps"},
      {{0.5}, "one frame has no rate"},
      {{0, 0.01, 0.2, 0.21, 0.5, 0.52}, "the timestamps do not advance in regular steps"},
      {steps_of(0.001, 20), "not a video's rate"},  // millisecond steps: 1000 fps
  };
  for (const auto& [times, note] : cases) {
    CAPTURE(note);
    const TrackRate rate = track_rate(stamped(times));
    CHECK_FALSE(rate.from_timestamps);
    CHECK(rate.fps == default_track_fps);
    CHECK(rate.note.find(note) != std::string::npos);
  }
  CHECK(track_rate(stamped({})).note == "the track has no timestamps");
}

TEST_CASE("the first seconds: whole frames at the rate, at least one, never more than there are") {
  CHECK(frames_in(neutral_search_seconds, 30, 1000) == 60);
  CHECK(frames_in(2, 30, 45) == 45);
  CHECK(frames_in(0.01, 30, 10) == 1);
  CHECK(frames_in(2, 30, 0) == 0);
  CHECK(frames_in(1.5, 25, 100) == 37);
}
