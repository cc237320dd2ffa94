#pragma once
// Small .fap texts for the FAP stream tests.
#include <initializer_list>
#include <string>

namespace fapkit::test {

// A mask line setting these FAPs; length 68 or 69 entries.
inline std::string mask_line(std::initializer_list<int> faps, int length = 68) {
  std::string line;
  for (int n = 1; n <= length; ++n) {
    bool set = false;
    for (int f : faps) set = set || f == n;
    line += set ? "1" : "0";
    if (n < length) line += ' ';
  }
  return line;
}

}  // namespace fapkit::test
