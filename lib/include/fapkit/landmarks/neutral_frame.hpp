#pragma once
// Which frame of a track is its neutral face when none is given: people usually begin a
// recording at rest, so among the first seconds the frame least deformed against the others.
#include <cstddef>
#include <span>

#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {

struct NeutralChoice {
  std::size_t index = 0;   // into the candidates
  double deformation = 0;  // its RMS distance from the median shape, normalised units
};

// Each candidate normalised by its own pupils; the median shape is the per-coordinate median of
// the region landmarks over the candidates; the neutral is the candidate nearest it (RMS over
// those landmarks; the first of equals). In-plane only: translation, roll and scale do not count.
// Throws InvalidArgument for no candidates, ParseError for a candidate that does not fit the
// layout (check_landmarks).
NeutralChoice choose_neutral(std::span<const LandmarkFrame> candidates, const LandmarkLayout& layout);

}  // namespace fapkit
