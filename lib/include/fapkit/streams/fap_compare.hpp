#pragma once
// How far apart two FAP streams are, FAP by FAP, over the frames both have (matched by
// frame number). Unmasked low-level FAPs are resolved first (fap_unmasked.hpp), so a FAP
// one stream holds and the other repeats compares equal. The streams are read in step, a
// frame of each at a time, so two files of any length compare in constant memory.
#include <string>
#include <vector>

#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_stream.hpp"
#include "fapkit/streams/fap_unmasked.hpp"

namespace fapkit {

struct FapDifference {
  int fap = 0;
  double rms = 0;  // FAP units, over the common frames
  double max = 0;  // largest absolute difference
  long long worst_frame = 0;  // frame number where max occurs
};

struct FrameDifference {
  long long number = 0;
  int fap = 0;  // the FAP that differs most in this frame
  double difference = 0;
};

struct FapComparison {
  long long frames_a = 0, frames_b = 0, common_frames = 0;
  std::vector<FapDifference> faps;            // FAPs set in either stream, in FAP order
  std::vector<FrameDifference> worst_frames;  // up to worst_frame_count, largest first (ties: earlier first)
  long long record_mismatches = 0;            // frames whose FAP 1 / FAP 2 records differ
  double max_difference = 0;

  // True when there are common frames and nothing differs by more than tolerance.
  bool within(double tolerance) const {
    return common_frames > 0 && record_mismatches == 0 && max_difference <= tolerance;
  }
};

inline constexpr std::size_t worst_frame_count = 5;

// Frame numbers must increase in each stream (InvalidArgument otherwise; the reader refuses
// files where they do not).
FapComparison compare_fap_streams(const FapStream& a, const FapStream& b,
                                  UnmaskedPolicy policy = default_unmasked_policy);
// Reads both files ("-" = standard input, for one of them) frame by frame; options' warning
// sink gets both readers' warnings (its unmasked policy is not used: policy is), and
// W-FPS-MISMATCH when the headers' frame rates differ (frames are still matched by number).
FapComparison compare_fap_files(const std::string& a, const std::string& b, const ReadOptions& options = {},
                                UnmaskedPolicy policy = default_unmasked_policy);

}  // namespace fapkit
