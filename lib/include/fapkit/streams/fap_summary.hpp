#pragma once
// What a stream holds: frames, duration, and the range of every FAP it sets (fapkit info).
// Built frame by frame, so it works on streams of any length.
#include <array>
#include <optional>
#include <vector>

#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

struct FapValueRange {
  int fap = 0;
  long long frames = 0;  // frames that set it
  double min = 0, max = 0;
};

struct FapSummary {
  long long frames = 0;
  std::optional<long long> first_number, last_number;
  double duration_seconds = 0;
  std::vector<FapValueRange> faps;  // FAPs set at least once, in FAP order (single values)
  long long viseme_records = 0, expression_records = 0;
};

class FapSummaryBuilder {
 public:
  void add(const FapFrame& frame);
  // header / dialect: the stream's time base (fps, millisecond frame numbers).
  FapSummary finish(const FapHeader& header, const FapDialect& dialect) const;

 private:
  FapSummary summary_;
  std::array<FapValueRange, fap_count + 1> ranges_{};
};

FapSummary summarize(const FapStream& stream);

}  // namespace fapkit
