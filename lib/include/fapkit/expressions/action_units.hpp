#pragma once
// FACS action units in the library's form: one Facial Deformation Table per action unit, each at
// the intensity its source calls full (specs/aus/*.fdt, built by scripts/build-expressions from
// Greta's AU lexicon and, where it has none, FACS's published description; docs/action-units.md).
// A table's expression name is the unit's code, "AU01" ... "AU43".
#include <optional>
#include <span>
#include <string>
#include <vector>
#include <string_view>

#include "fapkit/expressions/library.hpp"

namespace fapkit {

struct ActionUnitInfo {
  int number = 0;          // the FACS number
  std::string_view name;   // FACS's name ("Lip corner puller")
};

// The action units the library has a table for, ascending: 1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15,
// 16, 17, 20, 23, 24, 25, 26, 27, 43.
std::span<const ActionUnitInfo> library_action_units();

// "AU01", "AU12", "AU43": two digits at least, as OpenFace and py-feat write them.
std::string action_unit_code(int number);
// The codes of library_action_units(), in that order: the order of every estimate's intensities.
std::vector<std::string> library_action_unit_codes();

// The library unit (an index into library_action_units()) that carries FACS unit `number`:
// itself, or AU43 for AU45 (a blink is AU43's closure held for a few frames; one frame cannot
// tell them apart). nullopt for a unit the library lacks.
std::optional<std::size_t> library_action_unit_index(int number);

// The FACS number in a column name "AU12", "AU012", "AU12_r" (the suffix is the caller's to
// check); nullopt when the name is not AU followed by digits.
std::optional<int> action_unit_number(std::string_view name);

// specs/aus/*.fdt, embedded; parsed once; its tables in library_action_units() order are the
// tables of action_unit_code(number).
const ExpressionLibrary& builtin_action_unit_library();

}  // namespace fapkit
