#pragma once
// A tracked landmark sequence read for conversion: its layout, frame rate and neutral decided
// from its first frames, then every usable frame from the first, a frame at a time. Only the
// first frames (timestamp_frames) are held, so a track of any length streams in constant memory.
#include <memory>
#include <optional>
#include <string>

#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/landmarks/track_time.hpp"

namespace fapkit {

struct TrackSourceOptions {
  LandmarkInput input;
  std::optional<std::size_t> neutral_frame;  // index of the track's usable frames (0-based)
  std::optional<std::string> neutral_file;   // a file of its own, whose neutral is taken (read_neutral_set)
  std::optional<double> fps;                 // overrides the timestamps
};

struct TrackNeutral {
  LandmarkFrame frame;
  std::string file;        // the track, or the neutral file
  std::size_t index = 0;   // of that file's usable frames
  bool chosen = false;     // picked from the rest the first seconds open with (neutral_frame.hpp)
  double deformation = 0;  // when chosen: its RMS distance from the rest's median shape
  std::size_t candidates = 1;  // frames the choice looked at
  std::size_t resting = 1;     // when chosen: the candidates at rest
};

// What a conversion read: the layout, the neutral, the rate, the frames given and the rows the
// reader skipped.
struct TrackInfo {
  std::string layout;
  TrackNeutral neutral;
  TrackRate rate;
  std::size_t frames = 0;
  long long skipped = 0;
};

class TrackSource {
 public:
  // Reads the first frames. Throws ParseError (a malformed file, no usable frame, a neutral whose
  // layout differs from the track's), IoError, InvalidArgument (a neutral frame past the end, fps
  // not positive).
  TrackSource(const std::string& path, const TrackSourceOptions& options);
  ~TrackSource();
  TrackSource(const TrackSource&) = delete;
  TrackSource& operator=(const TrackSource&) = delete;

  const LandmarkLayout& layout() const;
  LandmarkFormat format() const;
  const TrackNeutral& neutral() const;
  const TrackRate& rate() const;  // fps given, from timestamps, or the default with a note
  const std::string& name() const;

  // The next usable frame of the track, from its first; false at the end.
  bool next(LandmarkFrame& frame);
  std::size_t frames_read() const;  // given so far
  long long skipped() const;        // rows the reader left out so far
  TrackInfo info() const;           // as far as the track was read

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The neutral of a file: its only set, or the rest a sequence opens with (neutral_frame.hpp), as TrackSource chooses it.
LandmarkFileSet read_neutral_set(const std::string& path, const LandmarkInput& input);

}  // namespace fapkit
