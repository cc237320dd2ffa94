#include "landmarks/fields.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/text_input.hpp"

namespace fapkit::detail {

void warn(const WarningSink& sink, const char* code, SourceLocation where, std::string message) {
  if (!sink) return;
  Warning warning;
  warning.code = code;
  warning.where = std::move(where);
  warning.message = std::move(message);
  sink(warning);
}

double number_field(const Field& field, const std::string& file, int line, std::string_view what) {
  if (auto value = parse_double(field.text)) return *value;
  throw ParseError({file, line, field.column},
                   fmt::format("expected a number for {}, found {}", what, field.text.empty() ? "nothing" : shown(field.text)));
}

long long count_field(const Field& field, const std::string& file, int line, std::string_view what) {
  constexpr double largest = 9007199254740992.0;  // 2^53
  const double value = number_field(field, file, line, what);
  if (!(std::abs(value) <= largest))
    throw ParseError({file, line, field.column}, fmt::format("{} {} is out of range", what, shown(field.text)));
  return static_cast<long long>(value);
}

}  // namespace fapkit::detail
