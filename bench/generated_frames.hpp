#pragma once
// The frames the benchmarks feed on: every low-level FAP set, random values.
#include <random>

#include "fapkit/streams/fap_stream.hpp"

namespace fapkit::bench {

inline FapFrame random_frame(long long number, std::mt19937& random, int largest_value) {
  std::uniform_int_distribution<int> value(-largest_value, largest_value);
  FapFrame frame;
  frame.number = number;
  for (int fap = 3; fap <= fap_count; ++fap) frame.set(fap, value(random));
  return frame;
}

}  // namespace fapkit::bench
