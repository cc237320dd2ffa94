#pragma once
// A small JSON reader for data files: a document becomes a tree of values that remember where
// they start, so that a reader that finds a value of the wrong kind can say file:line:column.
// Numbers are doubles; nesting deeper than max_json_depth is refused (bounded stack).
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fapkit/core/error.hpp"

namespace fapkit::detail {

inline constexpr int max_json_depth = 64;

struct JsonMember;

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  double number = 0;   // number, boolean (0/1)
  std::string text;    // string
  std::vector<JsonValue> items;                         // array
  std::vector<JsonMember> members;  // object, in file order
  std::size_t offset = 0;  // where the value starts in the text

  // The member by name (the first one), nullptr when absent or not an object.
  const JsonValue* member(std::string_view name) const;
};

// A named member of an object. Not a std::pair: a pair of an incomplete JsonValue inside
// JsonValue itself is ill-formed (clang refuses it).
struct JsonMember {
  std::string name;
  JsonValue value;
};

std::string_view to_string(JsonValue::Kind kind);  // "null", "a number", "an object", ...

class JsonInput {
 public:
  // Throws ParseError (file:line:column, what was expected) when the text is not JSON.
  JsonInput(std::string_view text, std::string file);

  const JsonValue& root() const { return root_; }
  SourceLocation where(const JsonValue& value) const;
  [[noreturn]] void fail(const JsonValue& value, const std::string& message) const;

 private:
  std::string file_;
  std::string_view text_;
  JsonValue root_;
};

}  // namespace fapkit::detail
