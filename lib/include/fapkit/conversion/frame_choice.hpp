#pragma once
// Which frame of a FAP stream to convert: an index, the apex, or the plateau around the apex,
// by the one frame chooser (core/frame_chooser.hpp) with the in-plane displacement of a FAP
// frame (FapToFdtConverter::displacement) and the per-FAP median of a run (each FAP over the
// frames of the run that set it), numbered as the apex.
#include <cstddef>

#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/core/frame_chooser.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

using Plateau = PlateauOf<FapFrame>;
using ChosenFrame = ChosenOf<FapFrame>;

// The per-FAP median of a run of frames, numbered as `apex`.
FapFrame median_fap_frame(const std::vector<const FapFrame*>& run, const FapFrame& apex);

class ApexFinder : public ApexFinderOf<FapFrame> {
 public:
  explicit ApexFinder(const FapToFdtConverter& converter)
      : ApexFinderOf([&converter](const FapFrame& frame) { return converter.displacement(frame); }) {}
};

class PlateauFinder : public PlateauFinderOf<FapFrame> {
 public:
  explicit PlateauFinder(const FapToFdtConverter& converter, PlateauOptions options = {})
      : PlateauFinderOf([&converter](const FapFrame& frame) { return converter.displacement(frame); },
                        median_fap_frame, options) {}
};

// Reads the reader to the end of its stream (so that an error anywhere in it is reported) and
// returns the chosen frame. Throws InvalidArgument for an empty stream or an index past the
// last frame, located at the reader's file.
ChosenFrame choose_frame(FapReader& reader, const FapToFdtConverter& converter, FrameChoice choice,
                         std::size_t index = 0, const PlateauOptions& plateau = {});
// The same over a stream in memory.
ChosenFrame choose_frame(const FapStream& stream, const FapToFdtConverter& converter, FrameChoice choice,
                         std::size_t index = 0, const PlateauOptions& plateau = {});

}  // namespace fapkit
