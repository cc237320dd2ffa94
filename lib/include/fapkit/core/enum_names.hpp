#pragma once
// The names of an enum's values, from one table per enum: what the library prints, what the
// command line and the Python module accept, and the list they offer, so that no caller maps
// strings to values by hand. A header that defines an enum gives its table as
//   inline constexpr EnumName<UnmaskedPolicy> unmasked_policy_names[] = {{UnmaskedPolicy::hold, "hold"}, ...};
//   constexpr std::span<const EnumName<UnmaskedPolicy>> enum_names(UnmaskedPolicy) { return unmasked_policy_names; }
// and to_string, parse_enum and enum_name_list then work for it.
#include <concepts>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "fapkit/core/error.hpp"

namespace fapkit {

template <class Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

// An enum with a table, found by argument-dependent lookup of enum_names(Enum).
template <class Enum>
concept NamedEnum = std::is_enum_v<Enum> && requires(Enum value) {
  { enum_names(value) } -> std::convertible_to<std::span<const EnumName<Enum>>>;
};

template <NamedEnum Enum>
constexpr std::span<const EnumName<Enum>> enum_table() {
  return enum_names(Enum{});
}

// The value's name; "?" for a value the table lacks (a cast from an integer).
template <NamedEnum Enum>
constexpr std::string_view to_string(Enum value) {
  for (const EnumName<Enum>& entry : enum_table<Enum>())
    if (entry.value == value) return entry.name;
  return "?";
}

// The value of a name, exactly as the table spells it; nothing for another text.
template <NamedEnum Enum>
constexpr std::optional<Enum> parse_enum(std::string_view name) {
  for (const EnumName<Enum>& entry : enum_table<Enum>())
    if (entry.name == name) return entry.value;
  return std::nullopt;
}

// Every name, in the table's order.
template <NamedEnum Enum>
std::vector<std::string> enum_name_list() {
  std::vector<std::string> names;
  for (const EnumName<Enum>& entry : enum_table<Enum>()) names.emplace_back(entry.name);
  return names;
}

// "\"hold\" or \"zero\"", "\"add\", \"frame\" or \"expression\"": the names for a message.
template <NamedEnum Enum>
std::string enum_choices_text() {
  std::string text;
  const auto table = enum_table<Enum>();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i > 0) text += i + 1 == table.size() ? " or " : ", ";
    text.append("\"").append(table[i].name).append("\"");
  }
  return text;
}

// The value of a name; InvalidArgument "<what> must be <the names>, not \"<name>\"" otherwise.
template <NamedEnum Enum>
Enum parse_enum_or_throw(std::string_view name, std::string_view what) {
  if (const std::optional<Enum> value = parse_enum<Enum>(name)) return *value;
  throw InvalidArgument({}, std::string(what) + " must be " + enum_choices_text<Enum>() + ", not \"" +
                                std::string(name) + "\"");
}

}  // namespace fapkit
