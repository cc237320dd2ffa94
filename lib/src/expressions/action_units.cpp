#include "fapkit/expressions/action_units.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>

#include "fapkit/model/fdt.hpp"

namespace fapkit {

namespace {

// Names as FACS gives them (Ekman, Friesen and Hager 2002).
constexpr std::array<ActionUnitInfo, 20> units{{
    {1, "Inner brow raiser"},   {2, "Outer brow raiser"},   {4, "Brow lowerer"},        {5, "Upper lid raiser"},
    {6, "Cheek raiser"},        {7, "Lid tightener"},       {9, "Nose wrinkler"},       {10, "Upper lip raiser"},
    {12, "Lip corner puller"},  {14, "Dimpler"},            {15, "Lip corner depressor"}, {16, "Lower lip depressor"},
    {17, "Chin raiser"},        {20, "Lip stretcher"},      {23, "Lip tightener"},      {24, "Lip pressor"},
    {25, "Lips part"},          {26, "Jaw drop"},           {27, "Mouth stretch"},      {43, "Eyes closed"},
}};

}  // namespace

std::span<const ActionUnitInfo> library_action_units() { return units; }

std::string action_unit_code(int number) { return fmt::format("AU{:02}", number); }

std::vector<std::string> library_action_unit_codes() {
  std::vector<std::string> codes;
  for (const ActionUnitInfo& unit : units) codes.push_back(action_unit_code(unit.number));
  return codes;
}

std::optional<std::size_t> library_action_unit_index(int number) {
  if (number == 45) number = 43;
  for (std::size_t i = 0; i < units.size(); ++i)
    if (units[i].number == number) return i;
  return std::nullopt;
}

std::optional<int> action_unit_number(std::string_view name) {
  if (name.size() < 3 || name.substr(0, 2) != "AU") return std::nullopt;
  const char* first = name.data() + 2;
  const char* last = name.data() + name.size();
  const std::size_t digits = name.find_first_not_of("0123456789", 2);
  if (digits != std::string_view::npos) last = name.data() + digits;
  if (first == last || last - first > 3) return std::nullopt;
  int number = 0;
  std::from_chars(first, last, number);
  return number;
}

const ExpressionLibrary& builtin_action_unit_library() {
  static const ExpressionLibrary library = embedded_library("aus/", "the built-in action-unit library");
  return library;
}

}  // namespace fapkit
