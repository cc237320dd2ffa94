#pragma once
// Changing a stream's frame rate.
#include <functional>

#include "fapkit/streams/fap_frame_store.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

// The stream at fps frames per second: output frame k (numbered k) is at t = k / fps, for
// every t up to the last input frame (fapkit/fap_timing.hpp gives the input's times).
// Low-level FAPs are interpolated linearly between the input frames around t and rounded
// to integers (FAP values are integers); a FAP is
// set from the first input frame that sets it on, unmasked input frames holding its last
// value. FAP 1 and FAP 2 are events: each output frame takes them from the latest input
// frame at or before t. Throws InvalidArgument unless fps is a positive number.
FapStream resample(const FapStream& stream, double fps);
// The same from a compact stream, each output frame handed to emit as it is made: only the
// two input frames around the output time are held beside the input.
void resample(const StoredFapStream& stream, double fps, const std::function<void(const FapFrame&)>& emit);
// The header of the resampled stream: the name, the new rate.
FapHeader resampled_header(const FapHeader& header, double fps);

}  // namespace fapkit
