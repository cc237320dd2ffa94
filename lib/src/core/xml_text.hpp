#pragma once
// Text inside XML documents (the SVG and HTML pictures, the discriminant's XML).
#include <string>
#include <string_view>

namespace fapkit::detail {

// Escapes the characters XML (and HTML) give a meaning to: & < > " '.
inline std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace fapkit::detail
