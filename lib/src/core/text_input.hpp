#pragma once
// Helpers shared by the readers of faces and regions: lines and tokens that remember their
// position, numbers parsed whole, and XML input whose complaints say file:line:column.
#include <optional>
#include <pugixml.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/core/error.hpp"

namespace fapkit::detail {

struct TextLine {
  int number = 0;         // 1-based
  std::string_view text;  // without the line break (and the CRs before it)
};
std::vector<TextLine> split_lines(std::string_view text);

struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};
// Tokens separated by any of the separator characters (runs count as one): for formats of
// words and numbers between blanks, never for CSV.
std::vector<Token> tokenize(std::string_view line, std::string_view separators = " \t");
// The fields of a CSV line: split at every comma, so empty fields count ("a,,b" has 3 and a line
// of n commas n + 1), each trimmed, its column that of its first character (or of its place,
// when empty). The second form reuses `fields`.
std::vector<Token> split_fields(std::string_view line);
void split_fields(std::string_view line, std::vector<Token>& fields);

std::string_view trim(std::string_view text);
// A token for a message, quoted: printable and short even when the input is garbage.
std::string shown(std::string_view token);
// The whole text as a number, or nothing ("1.5x", "", "nan" are not numbers).
std::optional<double> parse_double(std::string_view text);
// A whole number in decimal digits with an optional sign ("+-1", "1.0", "" are not); nothing
// when it does not fit.
std::optional<int> parse_int(std::string_view text);
std::optional<long long> parse_long(std::string_view text);
// The same grammar at the start of [p, end) for readers that scan a line without tokenising it
// (fap_reader's data lines): the digits, after a '-' where `sign` allows one, become `value` and
// p moves past them; false, p unmoved, when no digit starts there or the number does not fit.
bool scan_long(const char*& p, const char* end, long long& value, bool sign);

SourceLocation location_at(std::string_view text, std::size_t offset, const std::string& file);

// A parsed XML document. Every complaint names the element at fault and where it is.
class XmlInput {
 public:
  XmlInput(std::string_view text, std::string file);  // throws ParseError when malformed

  pugi::xml_node root() const { return document_.document_element(); }
  const std::string& file() const { return file_; }
  SourceLocation where(pugi::xml_node node) const;
  [[noreturn]] void fail(pugi::xml_node node, const std::string& message) const;

  std::string_view text(pugi::xml_node node, const char* attribute) const;  // required
  double number(pugi::xml_node node, const char* attribute) const;          // required, finite
  int integer(pugi::xml_node node, const char* attribute) const;            // required

 private:
  std::string file_;
  std::string_view text_;
  pugi::xml_document document_;
};

}  // namespace fapkit::detail
