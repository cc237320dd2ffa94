#pragma once
// Time in landmark tracks: the frame rate their timestamps give, and which frames make up the
// first seconds, where a track's neutral is looked for.
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "fapkit/landmarks/landmark_frame.hpp"

namespace fapkit {

// Assumed for a track whose timestamps give no usable rate (OpenFace's default for image
// sequences).
inline constexpr double default_track_fps = 30;
// The neutral frame of a track is looked for in its first seconds.
inline constexpr double neutral_search_seconds = 2;
// Timestamps are read from the first frames only, so that a track need not be held.
inline constexpr std::size_t timestamp_frames = 300;

struct TrackRate {
  double fps = default_track_fps;
  bool from_timestamps = false;
  std::string note;  // why the timestamps were not used, when they were not
};

// The rate of the frames' timestamps: 1 / their mean step over the first timestamp_frames frames,
// used when at least 90% of the steps lie within 25% of it (timestamps rounded to milliseconds
// vary by 3% at 30 fps; a dropped frame doubles a step) and the rate is a video's (1..240 fps),
// a rate within 0.01 of a whole number taken as that number;
// otherwise default_track_fps with a note (no timestamps, irregular steps, or an implausible
// rate such as the 1000 fps of a track written with millisecond steps).
TrackRate track_rate(std::span<const LandmarkFrame> frames);

// How many of the first frames lie within the first `seconds` at `fps` (at least one).
std::size_t frames_in(double seconds, double fps, std::size_t available);

}  // namespace fapkit
