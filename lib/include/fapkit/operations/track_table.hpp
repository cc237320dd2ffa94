#pragma once
// `fapkit track2fdt` as one operation: a tracked landmark sequence (a track file, a landmark file,
// an image or a video) to the Facial Deformation Table of one chosen frame, named, or to the
// table of every frame. The command and Python's fapkit.track_to_fdt call it; the track's reading
// (LandmarkRequest), its neutral and rate, the frame chosen and the table's name are decided here.
#include <cstddef>
#include <optional>
#include <string>

#include "fapkit/core/error.hpp"
#include "fapkit/core/frame_chooser.hpp"
#include "fapkit/landmarks/track_to_fdt.hpp"
#include "fapkit/model/fdt_sequence.hpp"
#include "fapkit/operations/landmark_request.hpp"

namespace fapkit {

struct TrackTableRequest {
  LandmarkRequest landmarks;
  // The track's neutral and rate (its input is set from `landmarks`); no neutral given: chosen from
  // the rest the track opens with.
  TrackSourceOptions source;
  FrameChoice choice = FrameChoice::apex;
  std::size_t index = 0;  // FrameChoice::index: of the track's usable frames, from 0
  // The table's expression; empty: the track's file name (model/expression_name.hpp).
  std::string expression;
  std::optional<std::string> regions;  // a regions file; none: the built-in regions
  unsigned jobs = 0;                   // track_tables: threads (0: one per core)

  // The library's options for this request, warnings of the reading going to `warnings`.
  TrackFdtOptions fdt_options(const WarningSink& warnings) const;
};

// The chosen frame's table, named. Throws InvalidRequest for a neutral frame and a neutral file
// together, and what track_to_fdt throws.
TrackFdt track_table(const std::string& track, const TrackTableRequest& request, const WarningSink& warnings = {});

// Every frame's table into `writer` (which the caller finishes), in constant memory.
TrackInfo track_tables(const std::string& track, FdtSequenceWriter& writer, const TrackTableRequest& request,
                       const WarningSink& warnings = {});

}  // namespace fapkit
