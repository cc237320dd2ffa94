#pragma once
// The FAP values a library table gives the built-in face, for the tests that check a table
// against FACS's description of what it moves.
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/faces/spec.hpp"

namespace fapkit::test {

// Rounded as a .fap file carries them.
inline std::map<int, long> fap_values(const Fdt& table) {
  const FapFrame frame = FdtToFapConverter(default_rig()).convert(table);
  std::map<int, long> values;
  for (int fap = 3; fap <= fap_count; ++fap)
    if (frame.has(fap)) values[fap] = std::lround(frame.value(fap));
  return values;
}

// "name=value " for every value of at least 10 in absolute value, for messages.
inline std::string describe(const std::map<int, long>& values) {
  std::string text;
  for (const auto& [fap, value] : values)
    if (std::abs(value) >= 10) text += fap_info(fap).name + "=" + std::to_string(value) + " ";
  return text;
}

}  // namespace fapkit::test
