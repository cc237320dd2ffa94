#pragma once
// Changing a stream's frame rate.
#include <bitset>
#include <functional>
#include <string>

#include "fapkit/streams/fap_frame_store.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_stream.hpp"
#include "fapkit/streams/fap_timing.hpp"
#include "fapkit/streams/fap_unmasked.hpp"

namespace fapkit {

// The stream at fps frames per second: output frame k (numbered k) is at t = k / fps, for
// every t up to the last input frame (fapkit/fap_timing.hpp gives the input's times).
// Low-level FAPs are interpolated linearly between the input frames around t and rounded
// to integers (FAP values are integers); a FAP is
// set from the first input frame that sets it on, unmasked input frames holding its last
// value. FAP 1 and FAP 2 are events: each output frame takes them from the latest input
// frame at or before t. Throws InvalidArgument unless fps is a positive number.
FapStream resample(const FapStream& stream, double fps);
// The same from a compact stream, each output frame handed to emit as it is made.
void resample(const StoredFapStream& stream, double fps, const std::function<void(const FapFrame&)>& emit);
// The header of the resampled stream: the name, the new rate.
FapHeader resampled_header(const FapHeader& header, double fps);

// The resampling above, a frame at a time in constant memory: input frames go in in stream
// order, output frames come out through emit as soon as the input passes their time; finish()
// emits the rest. The time base needs the stream's rate and whether its frame numbers are
// millisecond timestamps, which a reader knows only at the end (millisecond_frames_of).
class Resampler {
 public:
  using Emit = std::function<void(const FapFrame&)>;
  // Throws InvalidArgument unless fps is a positive number.
  Resampler(double stream_fps, bool millisecond_frames, double fps, Emit emit);
  void add(const FapFrame& frame);
  void finish();

 private:
  // An input frame as written, as a whole pose (the FAPs set so far resolved by hold), and
  // which FAPs were set at or before it.
  struct Held {
    FapFrame written, pose;
    std::bitset<fap_count + 1> known;
  };
  void load(const FapFrame& frame, Held& held);
  // Emits the output frames before `limit` seconds (within 1e-9), from at_ and, when between,
  // after_.
  void emit_before(double limit, bool between);

  FapTimeBase time_;
  double fps_;
  Emit emit_;
  UnmaskedResolver resolver_{UnmaskedPolicy::hold};
  std::bitset<fap_count + 1> set_so_far_;
  Held at_, after_;
  std::size_t held_ = 0;  // input frames in at_, after_ (0..2)
  long long next_ = 0;    // the next output frame
  bool finished_ = false;
};

// Whether a stream file's frame numbers are millisecond timestamps: one pass of the reader,
// without its warnings (FapDialect::millisecond_frames). Throws what the reader throws.
bool millisecond_frames_of(const std::string& path);

// A stream file resampled in constant memory: millisecond_frames_of, then the file read again a
// frame at a time (its warnings to read.warnings) through a Resampler. `start` gets the
// resampled header before the first frame reaches emit. Not for standard input, which cannot
// be read twice (InvalidArgument): resample a StoredFapStream of it.
void resample_file(const std::string& path, double fps, const ReadOptions& read,
                   const std::function<void(const FapHeader&)>& start, const Resampler::Emit& emit);

}  // namespace fapkit
