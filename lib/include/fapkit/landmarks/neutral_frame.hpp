#pragma once
// Which frame of a track is its neutral face when none is given: people usually begin a
// recording at rest, so the rest the track opens with. Not the frame nearest the median of the
// first seconds: a smile that starts within the first second holds the median of the first
// two, and the neutral so found smiles (the corpus video, whose mouth corners then came out
// lowered at the smile's apex).
#include <cstddef>
#include <span>

#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {

struct NeutralChoice {
  std::size_t index = 0;   // into the candidates
  double deformation = 0;  // its RMS distance from the rest's median shape, normalised units
  std::size_t resting = 1;  // the candidates that open the track at rest
};

// Each candidate normalised by its own pupils (region landmarks; distances are RMS over them).
// The opening shape is the per-coordinate median of the first three candidates; the rest is the
// run of candidates from the first that stay near it: within three typical steps (the median
// distance between consecutive candidates: a tracker's jitter) or a quarter of the distance to
// the farthest candidate (a first candidate already beyond that: the first three); the neutral is
// the frame of the rest nearest the rest's median shape (the first of equals). A track at rest throughout gives
// the candidate nearest the median of all. In-plane only: translation, roll and scale do not count.
// Throws InvalidArgument for no candidates, ParseError for a candidate that does not fit the
// layout (check_landmarks).
NeutralChoice choose_neutral(std::span<const LandmarkFrame> candidates, const LandmarkLayout& layout);

}  // namespace fapkit
