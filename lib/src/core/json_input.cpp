#include "core/json_input.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>

#include "core/text_input.hpp"

namespace fapkit::detail {
namespace {

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  JsonValue document() {
    skip_space();
    JsonValue value = parse_value(0);
    skip_space();
    if (at_ < text_.size()) fail("end of the document after the top-level value");
    return value;
  }

 private:
  [[noreturn]] void fail(std::string_view expected) const {
    std::string found = at_ < text_.size() ? fmt::format("'{}'", text_[at_]) : "the end of the file";
    throw ParseError(location_at(text_, at_, file_), fmt::format("malformed JSON: expected {}, found {}", expected, found));
  }

  void skip_space() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\n' || text_[at_] == '\r'))
      ++at_;
  }

  bool take(char c) {
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }

  JsonValue parse_value(int depth) {
    if (depth > max_json_depth) fail(fmt::format("at most {} nested arrays and objects", max_json_depth));
    JsonValue value;
    value.offset = at_;
    if (at_ >= text_.size()) fail("a value");
    const char c = text_[at_];
    if (c == '{') {
      value.kind = JsonValue::Kind::object;
      ++at_;
      skip_space();
      if (take('}')) return value;
      do {
        skip_space();
        if (at_ >= text_.size() || text_[at_] != '"') fail("a member name in double quotes");
        std::string name = parse_string();
        skip_space();
        if (!take(':')) fail("':' after the member name");
        skip_space();
        value.members.push_back({std::move(name), parse_value(depth + 1)});
        skip_space();
      } while (take(','));
      if (!take('}')) fail("',' or '}'");
    } else if (c == '[') {
      value.kind = JsonValue::Kind::array;
      ++at_;
      skip_space();
      if (take(']')) return value;
      do {
        skip_space();
        value.items.push_back(parse_value(depth + 1));
        skip_space();
      } while (take(','));
      if (!take(']')) fail("',' or ']'");
    } else if (c == '"') {
      value.kind = JsonValue::Kind::string;
      value.text = parse_string();
    } else if (literal("true")) {
      value.kind = JsonValue::Kind::boolean;
      value.number = 1;
    } else if (literal("false")) {
      value.kind = JsonValue::Kind::boolean;
    } else if (literal("null")) {
      value.kind = JsonValue::Kind::null;
    } else {
      value.kind = JsonValue::Kind::number;
      value.number = parse_number();
    }
    return value;
  }

  bool literal(std::string_view word) {
    if (text_.substr(at_, word.size()) != word) return false;
    at_ += word.size();
    return true;
  }

  // JSON's number grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  double parse_number() {
    const std::size_t start = at_;
    auto digits = [&] {
      const std::size_t first = at_;
      while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') ++at_;
      return at_ > first;
    };
    take('-');
    if (!take('0') && !digits()) fail("a value (number, string, object, array, true, false or null)");
    if (take('.') && !digits()) fail("digits after the decimal point");
    if (take('e') || take('E')) {
      if (!take('+')) take('-');
      if (!digits()) fail("digits in the exponent");
    }
    double number = 0;
    const auto [end, error] = std::from_chars(text_.data() + start, text_.data() + at_, number);
    if (error != std::errc() || end != text_.data() + at_ || !std::isfinite(number)) {
      at_ = start;
      fail("a number that fits a double");
    }
    return number;
  }

  // Escapes are kept as their letters: names and the strings data files hold are ASCII.
  std::string parse_string() {
    ++at_;  // the opening quote
    std::string out;
    while (true) {
      if (at_ >= text_.size()) fail("'\"' closing the string");
      const char c = text_[at_];
      if (static_cast<unsigned char>(c) < 0x20) fail("'\"' closing the string (control characters must be escaped)");
      ++at_;
      if (c == '"') return out;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= text_.size()) fail("an escape after '\\'");
      const char escape = text_[at_++];
      if (escape == 'u') {
        for (int i = 0; i < 4; ++i, ++at_)
          if (at_ >= text_.size() || !std::isxdigit(static_cast<unsigned char>(text_[at_])))
            fail("four hexadecimal digits after \\u");
        out += '?';
      } else if (std::string_view("\"\\/bfnrt").find(escape) != std::string_view::npos) {
        out += escape;
      } else {
        --at_;
        fail("an escape: \\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\uXXXX");
      }
    }
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t at_ = 0;
};

}  // namespace

const JsonValue* JsonValue::member(std::string_view name) const {
  for (const auto& [key, value] : members)
    if (key == name) return &value;
  return nullptr;
}

std::string_view to_string(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::null: return "null";
    case JsonValue::Kind::boolean: return "a boolean";
    case JsonValue::Kind::number: return "a number";
    case JsonValue::Kind::string: return "a string";
    case JsonValue::Kind::array: return "an array";
    case JsonValue::Kind::object: return "an object";
  }
  return "?";
}

JsonInput::JsonInput(std::string_view text, std::string file)
    : file_(std::move(file)), text_(text), root_(Parser(text_, file_).document()) {}

SourceLocation JsonInput::where(const JsonValue& value) const { return location_at(text_, value.offset, file_); }

void JsonInput::fail(const JsonValue& value, const std::string& message) const { throw ParseError(where(value), message); }

}  // namespace fapkit::detail
