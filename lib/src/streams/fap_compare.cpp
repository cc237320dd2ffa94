#include "fapkit/streams/fap_compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>

#include "fapkit/core/error.hpp"
#include "fapkit/streams/stream_codes.hpp"

namespace fapkit {
namespace {

// The sums of one comparison, fed the frames both streams have, in order.
class Differences {
 public:
  // a, b: the two streams' frames of one number, unmasked FAPs resolved; masks: what the
  // two set as written.
  void add(const FapFrame& a, const FapFrame& b, const std::bitset<fap_count + 1>& masks) {
    ++common_;
    set_in_either_ |= masks;
    if (a.viseme != b.viseme || a.expression != b.expression) ++record_mismatches_;
    FrameDifference worst{a.number, 0, 0};
    for (int fap = 1; fap <= fap_count; ++fap) {
      const auto n = static_cast<std::size_t>(fap);
      const double d = std::abs(a.values[n] - b.values[n]);
      squares_[n] += d * d;
      if (d > per_fap_[n].max) per_fap_[n].max = d, per_fap_[n].worst_frame = a.number;
      if (d > worst.difference) worst.difference = d, worst.fap = fap;
    }
    if (worst.difference > 0) keep_if_worst(worst);
  }

  FapComparison finish(long long frames_a, long long frames_b) const {
    FapComparison result;
    result.frames_a = frames_a;
    result.frames_b = frames_b;
    result.common_frames = common_;
    result.record_mismatches = record_mismatches_;
    for (int fap = 1; fap <= fap_count; ++fap) {
      const auto n = static_cast<std::size_t>(fap);
      if (!set_in_either_.test(n)) continue;
      FapDifference d = per_fap_[n];
      d.fap = fap;
      d.rms = common_ ? std::sqrt(squares_[n] / static_cast<double>(common_)) : 0;
      result.max_difference = std::max(result.max_difference, d.max);
      result.faps.push_back(d);
    }
    result.worst_frames = worst_;
    return result;
  }

 private:
  // The worst_frame_count largest, largest first; of equal ones the earlier frame first.
  void keep_if_worst(const FrameDifference& frame) {
    if (worst_.size() == worst_frame_count && frame.difference <= worst_.back().difference) return;
    auto at = std::upper_bound(worst_.begin(), worst_.end(), frame,
                               [](const FrameDifference& x, const FrameDifference& y) { return x.difference > y.difference; });
    worst_.insert(at, frame);
    if (worst_.size() > worst_frame_count) worst_.pop_back();
  }

  long long common_ = 0, record_mismatches_ = 0;
  std::array<double, fap_count + 1> squares_{};
  std::array<FapDifference, fap_count + 1> per_fap_{};
  std::bitset<fap_count + 1> set_in_either_;
  std::vector<FrameDifference> worst_;
};

// Both streams a frame at a time, matched by frame number (numbers increase in each, as the
// reader ensures): constant memory whatever their length. Each stream's frames are resolved
// in its own order, so that `hold` sees every earlier frame of it.
template <class NextA, class NextB>
FapComparison compare_in_step(NextA&& next_a, NextB&& next_b, UnmaskedPolicy policy) {
  UnmaskedResolver resolve_a(policy), resolve_b(policy);
  Differences differences;
  FapFrame a, b;
  long long frames_a = 0, frames_b = 0;
  bool more_a = next_a(a), more_b = next_b(b);
  while (more_a || more_b) {
    const bool take_a = more_a && (!more_b || a.number <= b.number);
    const bool take_b = more_b && (!more_a || b.number <= a.number);
    const std::bitset<fap_count + 1> masks = a.mask | b.mask;
    if (take_a) resolve_a.resolve(a);
    if (take_b) resolve_b.resolve(b);
    if (take_a && take_b) differences.add(a, b, masks);
    if (take_a) ++frames_a, more_a = next_a(a);
    if (take_b) ++frames_b, more_b = next_b(b);
  }
  return differences.finish(frames_a, frames_b);
}

// A stream in memory, frame by frame; its numbers must increase.
auto frames_of(const FapStream& stream, const char* which) {
  return [&stream, which, i = std::size_t{0}](FapFrame& frame) mutable {
    if (i == stream.frames.size()) return false;
    if (i > 0 && stream.frames[i].number <= stream.frames[i - 1].number)
      throw InvalidArgument({}, fmt::format("stream {}: frame number {} does not increase (previous {})", which,
                                            stream.frames[i].number, stream.frames[i - 1].number));
    frame = stream.frames[i++];
    return true;
  };
}

}  // namespace

FapComparison compare_fap_streams(const FapStream& a, const FapStream& b, UnmaskedPolicy policy) {
  return compare_in_step(frames_of(a, "A"), frames_of(b, "B"), policy);
}

FapComparison compare_fap_files(const std::string& a, const std::string& b, const ReadOptions& options,
                                UnmaskedPolicy policy) {
  ReadOptions as_written = options;
  as_written.unmasked.reset();  // resolved here, after the masks are compared
  FapReader reader_a(a, as_written);
  FapReader reader_b(b, as_written);
  if (reader_a.header().fps != reader_b.header().fps && options.warnings)
    options.warnings(make_warning(StreamCode::fps_mismatch, {b},
                                  fmt::format("{} fps in {}, {} fps here; resample one to the other's rate to compare "
                                              "them in time",
                                              reader_a.header().fps, a, reader_b.header().fps)));
  return compare_in_step([&](FapFrame& frame) { return reader_a.next(frame); },
                         [&](FapFrame& frame) { return reader_b.next(frame); }, policy);
}

}  // namespace fapkit
