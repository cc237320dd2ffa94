#include "fapkit/landmarks/track_to_fdt.hpp"

#include <algorithm>

#include "core/median.hpp"
#include "core/ordered_chunks.hpp"
#include "fapkit/model/fdt_sequence.hpp"

namespace fapkit {
namespace {

using detail::median;

// The per-landmark median of the normalised sets of frames first..last, as a set placed in the
// neutral's image frame (so that either pupil source normalises it back).
LandmarkFrame plateau_median(const std::string& track, const TrackFdtOptions& options, const LandmarkFdtFitter& fitter,
                             std::size_t first, std::size_t last) {
  TrackSource source(track, options.source);
  std::vector<std::vector<std::optional<Vec2>>> sets;
  LandmarkFrame frame, apex_frame;
  for (std::size_t index = 0; index <= last && source.next(frame); ++index)
    if (index >= first) sets.push_back(fitter.normalised(frame)), apex_frame = frame;
  LandmarkFrame median_set = apex_frame;
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < median_set.points.size(); ++i) {
    xs.clear(), ys.clear();
    for (const auto& set : sets)
      if (i < set.size() && set[i]) xs.push_back(set[i]->x), ys.push_back(set[i]->y);
    median_set.points[i] = xs.empty() ? std::nullopt
                                      : std::optional<Vec2>(fitter.neutral_pupils().inverse({median(xs), median(ys)}));
  }
  return median_set;
}

}  // namespace

TrackFdt track_to_fdt(const std::string& track, TrackFdtChoice choice, const TrackFdtOptions& options) {
  if (choice == TrackFdtChoice::plateau && track == "-")
    throw InvalidArgument({track}, "the plateau reads the track twice: give a file, not standard input");
  TrackSource source(track, options.source);
  const LandmarkFdtFitter fitter(source.neutral().frame, source.layout(), options.fit);
  TrackFdt result;
  std::vector<double> sizes;
  LandmarkFrame frame, apex_frame;
  while (source.next(frame)) {
    sizes.push_back(fitter.displacement(frame));
    if (sizes.size() == 1 || sizes.back() > sizes[result.apex]) result.apex = sizes.size() - 1, apex_frame = frame;
  }
  result.track = source.info();
  result.apex_number = apex_frame.number;
  result.first = result.last = result.apex;
  if (choice == TrackFdtChoice::apex) {
    result.fdt = fitter.fit(apex_frame);
    return result;
  }
  const double threshold = options.plateau_fraction * sizes[result.apex];
  const std::size_t reach = options.plateau_half_window;
  while (result.first > 0 && result.apex - result.first < reach && sizes[result.first - 1] >= threshold) --result.first;
  while (result.last + 1 < sizes.size() && result.last - result.apex < reach && sizes[result.last + 1] >= threshold)
    ++result.last;
  result.cut = (result.first > 0 && result.apex - result.first == reach && sizes[result.first - 1] >= threshold) ||
               (result.last + 1 < sizes.size() && result.last - result.apex == reach && sizes[result.last + 1] >= threshold);
  result.fdt = fitter.fit(plateau_median(track, options, fitter, result.first, result.last));
  return result;
}

TrackInfo track_to_fdt_frames(const std::string& track, FdtSequenceWriter& writer, const TrackFdtOptions& options) {
  TrackSource source(track, options.source);
  const LandmarkFdtFitter fitter(source.neutral().frame, source.layout(), options.fit);  // thread-safe
  const FdtSequenceFormatter& formatter = writer.formatter();
  constexpr std::size_t chunk_frames = 512;
  // Rows carry the frame's 0-based index over the usable frames, as fap2fdt --all's do (not
  // the track's own numbering, which OpenFace starts at 1).
  struct IndexedFrame {
    LandmarkFrame frame;
    long long index = 0;
  };
  long long next_index = 0;
  detail::run_ordered_chunks<IndexedFrame>(
      chunk_frames, options.threads,
      [&](IndexedFrame& item) {
        if (!source.next(item.frame)) return false;
        item.index = next_index++;
        return true;
      },
      [&](unsigned, const IndexedFrame& item, std::string& text) {
        formatter.append(text, item.index, fitter.fit_table(item.frame));
      },
      [&](const std::string& text, long long frames) { writer.write_formatted(text, frames); });
  return source.info();
}

}  // namespace fapkit
