#include "fapkit/streams/fap_summary.hpp"

#include <algorithm>

#include "fapkit/streams/fap_timing.hpp"

namespace fapkit {

void FapSummaryBuilder::add(const FapFrame& frame) {
  if (!summary_.first_number) summary_.first_number = frame.number;
  summary_.last_number = frame.number;
  ++summary_.frames;
  for (int fap = 1; fap <= fap_count; ++fap) {
    if (!frame.has(fap)) continue;
    if ((fap == 1 && frame.viseme) || (fap == 2 && frame.expression)) {
      ++(fap == 1 ? summary_.viseme_records : summary_.expression_records);
      continue;
    }
    FapValueRange& range = ranges_[static_cast<std::size_t>(fap)];
    double value = frame.value(fap);
    range.min = range.frames == 0 ? value : std::min(range.min, value);
    range.max = range.frames == 0 ? value : std::max(range.max, value);
    ++range.frames;
  }
}

FapSummary FapSummaryBuilder::finish(const FapHeader& header, const FapDialect& dialect) const {
  FapSummary summary = summary_;
  if (summary.first_number) {
    FapTimeBase time{*summary.first_number, header.fps, dialect.millisecond_frames};
    summary.duration_seconds = time.duration(*summary.last_number);
  }
  for (int fap = 1; fap <= fap_count; ++fap) {
    FapValueRange range = ranges_[static_cast<std::size_t>(fap)];
    if (range.frames == 0) continue;
    range.fap = fap;
    summary.faps.push_back(range);
  }
  return summary;
}

FapSummary summarize(const FapStream& stream) {
  FapSummaryBuilder builder;
  for (const FapFrame& frame : stream.frames) builder.add(frame);
  return builder.finish(stream.header, stream.dialect);
}

}  // namespace fapkit
