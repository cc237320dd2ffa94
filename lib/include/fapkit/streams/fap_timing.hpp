#pragma once
// When a frame happens. Frame numbers are frame indices at the header's rate, or
// millisecond timestamps where the reader found them (SEMAINE); the first frame is t = 0.
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

struct FapTimeBase {
  long long first_number = 0;
  double fps = 25;
  bool milliseconds = false;

  double seconds(long long number) const {
    double offset = static_cast<double>(number - first_number);
    return milliseconds ? offset / 1000.0 : offset / fps;
  }
  // From the first frame's start to the last frame's end.
  double duration(long long last_number) const { return seconds(last_number) + 1.0 / fps; }
};

inline FapTimeBase time_base(const FapStream& stream) {
  return {stream.frames.empty() ? 0 : stream.frames.front().number, stream.header.fps,
          stream.dialect.millisecond_frames};
}

}  // namespace fapkit
