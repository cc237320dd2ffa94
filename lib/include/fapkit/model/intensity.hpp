#pragma once
// How much of a table an expression shows: every map blended toward the identity,
// P_identity + s (P - P_identity). 0 is neutral, 1 the table as it was measured, above 1 an
// exaggeration of the same motion. A negative s runs every region's motion backwards through
// neutral, an expression no face showed, so it is refused: one rule for every caller (FAP
// animation, image warps, landmark synthesis) rather than each deciding.
namespace fapkit {

// Throws InvalidArgument for an intensity below 0, or not finite.
void check_intensity(double intensity);

}  // namespace fapkit
