#include "fapkit/pictures/side_by_side.hpp"

#include <algorithm>

#include "fapkit/core/error.hpp"
#include "pictures/raster.hpp"

namespace fapkit {

Image side_by_side(const Image& left, const Image& right, int gap) {
  if (left.width != right.width || left.height != right.height || left.channels != right.channels || gap < 0)
    throw InvalidArgument({}, "side_by_side takes two images of one size and channel count");
  Image out = blank_image(2 * left.width + gap, left.height, left.channels, 255);
  const std::size_t row = std::size_t(left.width) * std::size_t(left.channels);
  for (int y = 0; y < left.height; ++y) {
    std::copy_n(left.at(0, y), row, out.at(0, y));
    std::copy_n(right.at(0, y), row, out.at(left.width + gap, y));
  }
  return out;
}

}  // namespace fapkit
