#include "fapkit/core/error.hpp"

#include <fmt/format.h>

namespace fapkit {

std::string to_string(const SourceLocation& where) {
  std::string text = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) {
    text += fmt::format(":{}", where.line);
    if (where.column > 0) text += fmt::format(":{}", where.column);
  }
  return text;
}

Error::Error(SourceLocation where, const std::string& message)
    : std::runtime_error(to_string(where) + ": " + message), where_(std::move(where)), message_(message) {}

std::string to_string(const Warning& warning) {
  return fmt::format("{}: warning [{}]: {}", to_string(warning.where), warning.code, warning.message);
}

}  // namespace fapkit
