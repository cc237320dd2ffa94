#pragma once
// Text inside JSON documents (the player's embedded data, validate --format json).
#include <fmt/format.h>

#include <string>
#include <string_view>

namespace fapkit::detail {

// A JSON string literal. <, > and & are written as \u escapes too, so that the text can sit
// in a <script> element of a page that is also well-formed XML without closing it.
inline std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (byte < 0x20 || c == '<' || c == '>' || c == '&')
      out += fmt::format("\\u{:04x}", byte);
    else
      out += c;
  }
  return out + "\"";
}

}  // namespace fapkit::detail
