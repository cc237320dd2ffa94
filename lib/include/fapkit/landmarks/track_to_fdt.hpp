#pragma once
// A tracked landmark sequence to Facial Deformation Tables (fapkit track2fdt), as fap2fdt does
// for FAP streams: the table of every frame, or of one chosen by the frame chooser
// (core/frame_chooser.hpp) as fap2fdt chooses it: an index, the apex (the frame of largest
// in-plane displacement from the neutral), or the plateau (the per-landmark median of the
// normalised sets of the contiguous frames around the apex whose displacement is at least a
// fraction of the apex's). One pass, in constant memory.
#include <iosfwd>
#include <string>

#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/core/frame_chooser.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/track_source.hpp"
#include "fapkit/model/fdt_sequence.hpp"

namespace fapkit {

struct TrackFdtOptions {
  TrackSourceOptions source;
  LandmarkFitOptions fit;
  FrameChoice choice = FrameChoice::apex;
  std::size_t index = 0;  // FrameChoice::index: of the track's usable frames, from 0
  PlateauOptions plateau;
  // track_to_fdt_frames: threads fitting and formatting frames (0: one per core).
  unsigned threads = 0;
};

struct TrackFdt {
  FrameFdt fdt;
  TrackInfo track;
  ChosenOf<LandmarkFrame> chosen;  // the set fitted: a plateau's median set is numbered as its apex
};

// The chosen frame's table. Throws as TrackSource and FrameChooser do.
TrackFdt track_to_fdt(const std::string& track, const TrackFdtOptions& options);

// Every frame's table into an FDT sequence (fdt_sequence.hpp), in constant memory: frames are
// read ahead in chunks and fitted and formatted on `threads` threads, written in order (the
// same bytes for any thread count); the caller finishes the writer.
TrackInfo track_to_fdt_frames(const std::string& track, FdtSequenceWriter& writer, const TrackFdtOptions& options);

}  // namespace fapkit
