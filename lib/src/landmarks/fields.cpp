#include "landmarks/fields.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/text_input.hpp"

namespace fapkit::detail {

void split_fields(std::string_view line, std::vector<Field>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t first = start, last = end;
    while (first < last && (line[first] == ' ' || line[first] == '\t' || line[first] == '\r')) ++first;
    while (last > first && (line[last - 1] == ' ' || line[last - 1] == '\t' || line[last - 1] == '\r')) --last;
    fields.push_back({line.substr(first, last - first), int(first) + 1});
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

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
