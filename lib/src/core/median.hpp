#pragma once
// The median of a list of numbers: the frame choices of streams and tracks, the neutral frame, the
// trained tables.
#include <algorithm>
#include <vector>

namespace fapkit::detail {

// Sorts `values` (not empty); the middle value, or the mean of the two middle ones.
inline double median(std::vector<double>& values) {
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

}  // namespace fapkit::detail
