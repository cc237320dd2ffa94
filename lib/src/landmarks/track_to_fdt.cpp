#include "fapkit/landmarks/track_to_fdt.hpp"

#include <algorithm>

#include "core/median.hpp"
#include "core/ordered_chunks.hpp"
#include "fapkit/model/fdt_sequence.hpp"

namespace fapkit {
namespace {

using detail::median;

// The per-landmark median of the normalised sets of a run, as a set placed in the neutral's
// image frame (so that either pupil source normalises it back), numbered as the apex.
LandmarkFrame median_set(const LandmarkFdtFitter& fitter, const std::vector<const LandmarkFrame*>& run,
                         const LandmarkFrame& apex) {
  std::vector<std::vector<std::optional<Vec2>>> sets;
  for (const LandmarkFrame* frame : run) sets.push_back(fitter.normalised(*frame));
  LandmarkFrame median_set = apex;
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

TrackFdt track_to_fdt(const std::string& track, const TrackFdtOptions& options) {
  TrackSource source(track, options.source);
  const LandmarkFdtFitter fitter(source.neutral().frame, source.layout(), options.fit);
  FrameChooser<LandmarkFrame> chooser(
      [&fitter](const LandmarkFrame& frame) { return fitter.displacement(frame); },
      [&fitter](const std::vector<const LandmarkFrame*>& run, const LandmarkFrame& apex) {
        return median_set(fitter, run, apex);
      },
      options.choice, options.index, options.plateau);
  LandmarkFrame frame;
  while (source.next(frame)) chooser.add(frame);
  TrackFdt result;
  result.track = source.info();
  result.chosen = chooser.result(track);
  result.fdt = fitter.fit(result.chosen.frame);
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
