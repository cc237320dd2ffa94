#pragma once
// An enum's value from the name a Python caller gave, by the enum's one table
// (fapkit/core/enum_names.hpp); an unknown name raises fapkit.InvalidArgument naming the choices.
#include <optional>
#include <string>
#include <string_view>

#include "fapkit/core/enum_names.hpp"

namespace fapkit::python {

// The value of a name, or none for None (a name given as it must be: parse_enum_or_throw).
template <NamedEnum Enum>
std::optional<Enum> enum_named(const std::optional<std::string>& name, std::string_view what) {
  if (!name) return std::nullopt;
  return parse_enum_or_throw<Enum>(*name, what);
}

}  // namespace fapkit::python
