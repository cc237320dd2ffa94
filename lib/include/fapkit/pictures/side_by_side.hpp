#pragma once
// Two pictures of one size beside each other (warp --side-by-side: the neutral face and the warped one).
#include "fapkit/pictures/image.hpp"

namespace fapkit {

// left | right, with a white gap of `gap` pixels; the same size and channels. Throws InvalidArgument otherwise.
Image side_by_side(const Image& left, const Image& right, int gap = 8);

}  // namespace fapkit
