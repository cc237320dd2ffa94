#include "core/text_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace fapkit::detail {

std::vector<TextLine> split_lines(std::string_view text) {
  std::vector<TextLine> lines;
  int number = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line = text.substr(start, end - start);
    while (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({number++, line});
    start = end + 1;
  }
  return lines;
}

std::vector<Token> tokenize(std::string_view line, std::string_view separators) {
  std::vector<Token> tokens;
  std::size_t start = 0;
  while ((start = line.find_first_not_of(separators, start)) != std::string_view::npos) {
    std::size_t end = std::min(line.find_first_of(separators, start), line.size());
    tokens.push_back({line.substr(start, end - start), int(start) + 1});
    start = end;
  }
  return tokens;
}

void split_fields(std::string_view line, std::vector<Token>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    const std::string_view raw = line.substr(start, end - start);
    const std::string_view text = trim(raw);
    const std::size_t lead = text.empty() ? 0 : static_cast<std::size_t>(text.data() - raw.data());
    fields.push_back({text, static_cast<int>(start + lead) + 1});
    if (end == line.size()) return;
    start = end + 1;
  }
}

std::vector<Token> split_fields(std::string_view line) {
  std::vector<Token> fields;
  split_fields(line, fields);
  return fields;
}

std::string_view trim(std::string_view text) {
  constexpr std::string_view blanks = " \t\r\n";
  std::size_t first = text.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(blanks) - first + 1);
}

std::string shown(std::string_view token) {
  std::string text;
  for (unsigned char c : token.substr(0, 40)) {
    if (c >= 0x20 && c < 0x7f) text += static_cast<char>(c);
    else text += fmt::format("\\x{:02x}", c);
  }
  if (token.size() > 40) text += "...";
  return "'" + text + "'";
}

std::optional<double> parse_double(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  double value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

namespace {
template <class Integer>
std::optional<Integer> parse_integer(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  Integer value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}
}  // namespace

namespace {

// The leading digits (up to 8) of the 8 bytes at p, and their count: eight bytes at a time, as
// a stream's numbers are short (fast_float's and simdjson's eight-digit parse).
inline int leading_digits(const char* p, std::uint32_t& value) {
  std::uint64_t bytes;
  std::memcpy(&bytes, p, 8);
  if constexpr (std::endian::native != std::endian::little) bytes = __builtin_bswap64(bytes);
  const std::uint64_t digits = bytes ^ 0x3030303030303030;  // '0'..'9' -> 0..9
  // Bit 7 of a byte: it is not a digit (above 9 once its own bit 7 is dropped, or bit 7 set).
  const std::uint64_t not_digit = (((digits & 0x7f7f7f7f7f7f7f7f) + 0x7676767676767676) | digits) & 0x8080808080808080;
  const int count = not_digit ? std::countr_zero(not_digit) / 8 : 8;
  if (count == 0) return 0;
  // Leading zeros in place of the bytes after the digits, then pairs, then fours.
  std::uint64_t x = digits << (8 * (8 - count));
  x = x * 10 + (x >> 8);
  x = (((x & 0x000000ff000000ff) * (100 + (1000000ull << 32))) +
       (((x >> 16) & 0x000000ff000000ff) * (1 + (10000ull << 32)))) >> 32;
  value = static_cast<std::uint32_t>(x);
  return count;
}

}  // namespace

bool scan_long(const char*& p, const char* end, long long& value, bool sign) {
  if (p == end || (*p == '-' ? !sign : static_cast<unsigned char>(*p - '0') > 9)) return false;
  // Numbers of up to 7 digits with a byte after them (a stream's values), eight bytes at a time;
  // the rest as from_chars reads them.
  if (const char* digits = p + (*p == '-'); end - digits >= 8) {
    std::uint32_t magnitude = 0;
    if (const int count = leading_digits(digits, magnitude); count > 0 && count < 8) {
      value = *p == '-' ? -static_cast<long long>(magnitude) : static_cast<long long>(magnitude);
      p = digits + count;
      return true;
    }
  }
  auto [stop, error] = std::from_chars(p, end, value);
  if (error != std::errc()) return false;
  p = stop;
  return true;
}

std::optional<int> parse_int(std::string_view text) { return parse_integer<int>(text); }
std::optional<long long> parse_long(std::string_view text) { return parse_integer<long long>(text); }

SourceLocation location_at(std::string_view text, std::size_t offset, const std::string& file) {
  if (offset > text.size()) return {file};
  std::string_view before = text.substr(0, offset);
  std::size_t line_start = before.rfind('\n');
  int line = int(std::count(before.begin(), before.end(), '\n')) + 1;
  int column = int(line_start == std::string_view::npos ? offset : offset - line_start - 1) + 1;
  return {file, line, column};
}

XmlInput::XmlInput(std::string_view text, std::string file) : file_(std::move(file)), text_(text) {
  pugi::xml_parse_result result = document_.load_buffer(text.data(), text.size());
  if (!result)
    throw ParseError(location_at(text_, std::size_t(std::max<ptrdiff_t>(result.offset, 0)), file_),
                     fmt::format("malformed XML: {}", result.description()));
  if (!root()) throw ParseError({file_}, "no XML element in the file");
}

SourceLocation XmlInput::where(pugi::xml_node node) const {
  // pugixml gives the offset of an element's name; point at its '<'.
  ptrdiff_t offset = node.offset_debug() - (node.type() == pugi::node_element ? 1 : 0);
  if (offset < 0) return {file_};
  return location_at(text_, std::size_t(offset), file_);
}

void XmlInput::fail(pugi::xml_node node, const std::string& message) const {
  std::string element = fmt::format("<{}", node.name());
  if (pugi::xml_attribute first = node.first_attribute())
    element += fmt::format(" {}=\"{}\"", first.name(), first.value());
  throw ParseError(where(node), fmt::format("{}>: {}", element, message));
}

std::string_view XmlInput::text(pugi::xml_node node, const char* attribute) const {
  pugi::xml_attribute found = node.attribute(attribute);
  if (!found) fail(node, fmt::format("attribute {} is missing", attribute));
  return found.value();
}

double XmlInput::number(pugi::xml_node node, const char* attribute) const {
  std::string_view value = text(node, attribute);
  if (auto parsed = parse_double(trim(value))) return *parsed;
  fail(node, fmt::format("{}=\"{}\" is not a number", attribute, value));
}

int XmlInput::integer(pugi::xml_node node, const char* attribute) const {
  std::string_view value = text(node, attribute);
  if (auto parsed = parse_int(trim(value))) return *parsed;
  fail(node, fmt::format("{}=\"{}\" is not an integer", attribute, value));
}

}  // namespace fapkit::detail
