#pragma once
// An option whose value is one of an enum's names (fapkit/core/enum_names.hpp): CLI11 checks the
// name against the enum's table, --help lists the names and the default, and the command gets
// the enum itself.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <optional>
#include <string>

#include "fapkit/core/enum_names.hpp"

namespace fapkit::cli {

// Accepts exactly the table's names; refuses other text with the list.
template <NamedEnum Enum>
CLI::Validator enum_name_check() {
  const std::string names = fmt::format("{{{}}}", fmt::join(enum_name_list<Enum>(), ","));
  return CLI::Validator(
      [names](std::string& text) -> std::string {
        return parse_enum<Enum>(text) ? std::string() : text + " is not one of " + names;
      },
      names);
}

// Value is Enum, or std::optional<Enum> for an option that may be left out.
template <NamedEnum Enum, class Value>
CLI::Option* add_enum_option(CLI::App& command, const std::string& name, Value& value, const std::string& description) {
  CLI::Option* option = command.add_option_function<std::string>(
      name, [&value](const std::string& text) { value = *parse_enum<Enum>(text); }, description);
  return option->check(enum_name_check<Enum>());
}

template <NamedEnum Enum>
CLI::Option* add_enum_option(CLI::App& command, const std::string& name, Enum& value, const std::string& description) {
  return add_enum_option<Enum, Enum>(command, name, value, description)->default_str(std::string(to_string(value)));
}

template <NamedEnum Enum>
CLI::Option* add_enum_option(CLI::App& command, const std::string& name, std::optional<Enum>& value,
                             const std::string& description) {
  return add_enum_option<Enum, std::optional<Enum>>(command, name, value, description);
}

}  // namespace fapkit::cli
