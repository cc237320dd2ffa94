#pragma once
// What the landmark readers share: comma-separated fields with their columns, numbers parsed
// whole with a located complaint, and warnings.
#include <string>
#include <string_view>
#include <vector>

#include "core/text_input.hpp"
#include "fapkit/core/error.hpp"

namespace fapkit::detail {

// A comma-separated field (split_fields in core/text_input.hpp).
using Field = Token;

// A UTF-8 byte order mark, which some editors put before a CSV header (detect_file_kind skips it
// too), removed.
inline std::string_view without_bom(std::string_view line) {
  return line.starts_with("\xEF\xBB\xBF") ? line.substr(3) : line;
}

// The field as a finite number; otherwise ParseError at (file, line, the field's column) saying
// that `what` (e.g. "x_3") should be a number.
// Hands a warning to the sink, when there is one.
void warn(const WarningSink& sink, const char* code, SourceLocation where, std::string message);

double number_field(const Field& field, const std::string& file, int line, std::string_view what);
// A number that counts (a frame number, a face id): its integer part. Values beyond +-2^53, where
// doubles stop holding every integer, are refused like a number that is not one.
long long count_field(const Field& field, const std::string& file, int line, std::string_view what);

}  // namespace fapkit::detail
