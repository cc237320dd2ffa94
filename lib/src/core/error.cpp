#include "fapkit/core/error.hpp"

#include <fmt/format.h>

namespace fapkit {

std::string to_string(const SourceLocation& where) {
  std::string text = where.file;
  if (where.line > 0) {
    text += where.file.empty() ? fmt::format("line {}", where.line) : fmt::format(":{}", where.line);
    if (where.column > 0) text += fmt::format(":{}", where.column);
  }
  return text;
}

namespace {

// "file:line: message", or the message alone where no file or line is known: a placeholder
// such as "<input>" would stand where the reader expects a file name.
std::string located(const SourceLocation& where, const std::string& message) {
  const std::string place = to_string(where);
  return place.empty() ? message : place + ": " + message;
}

}  // namespace

Error::Error(SourceLocation where, const std::string& message)
    : std::runtime_error(located(where, message)), where_(std::move(where)), message_(message) {}

std::string to_string(const Warning& warning) {
  return located(warning.where, fmt::format("warning [{}]: {}", warning.code, warning.message));
}

}  // namespace fapkit
