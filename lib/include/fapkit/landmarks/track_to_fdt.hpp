#pragma once
// A tracked landmark sequence to Facial Deformation Tables (fapkit track2fdt), as fap2fdt does
// for FAP streams: the table of every frame, of the apex (the frame of largest in-plane
// displacement from the neutral), or of the plateau (the per-landmark median of the normalised
// sets of the contiguous frames around the apex whose displacement is at least a fraction of
// the apex's).
#include <iosfwd>
#include <string>

#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/track_source.hpp"
#include "fapkit/model/fdt_sequence.hpp"

namespace fapkit {

enum class TrackFdtChoice { apex, plateau };

struct TrackFdtOptions {
  TrackSourceOptions source;
  LandmarkFitOptions fit;
  double plateau_fraction = 0.8;
  // The plateau is looked for within this many frames on each side of the apex.
  std::size_t plateau_half_window = 1500;
  // track_to_fdt_frames: threads fitting and formatting frames (0: one per core).
  unsigned threads = 0;
};

struct TrackFdt {
  FrameFdt fdt;
  TrackInfo track;
  std::size_t apex = 0, first = 0, last = 0;  // frame indices; first..last the plateau (apex..apex for the apex)
  long long apex_number = 0;             // the apex frame's own number
  bool cut = false;                      // the plateau reached the search window
};

// The apex's or the plateau's table. The plateau reads the track twice (not standard input).
// Throws as TrackSource does; InvalidArgument for a plateau of standard input.
TrackFdt track_to_fdt(const std::string& track, TrackFdtChoice choice, const TrackFdtOptions& options);

// Every frame's table into an FDT sequence (fdt_sequence.hpp), in constant memory: frames are
// read ahead in chunks and fitted and formatted on `threads` threads, written in order (the
// same bytes for any thread count); the caller finishes the writer.
TrackInfo track_to_fdt_frames(const std::string& track, FdtSequenceWriter& writer, const TrackFdtOptions& options);

}  // namespace fapkit
