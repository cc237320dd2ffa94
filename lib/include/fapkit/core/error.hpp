#pragma once
// Errors and warnings. Bad input raises a typed exception that says where (file, line,
// column) and what was expected; tolerated quirks become Warning values handed to a sink,
// so that they never change what is computed.
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

namespace fapkit {

struct SourceLocation {
  // A constructor rather than an aggregate: GCC 12 at -O2 and above takes the aggregate
  // Warning{code, {file}, message} for one whose string may be destroyed uninitialised
  // (-Wmaybe-uninitialized, a false positive).
  SourceLocation(std::string file_ = {}, int line_ = 0, int column_ = 0)
      : file(std::move(file_)), line(line_), column(column_) {}

  std::string file;  // empty when the input has no name (a string in memory)
  int line = 0;      // 1-based; 0 = the input as a whole
  int column = 0;    // 1-based; 0 = the whole line
};

// "file:line:column" with the parts that are known: "line 3" without a file, empty when
// neither is (an Error's text is then its message alone).
std::string to_string(const SourceLocation& where);

class Error : public std::runtime_error {
 public:
  Error(SourceLocation where, const std::string& message);
  const SourceLocation& where() const noexcept { return where_; }
  const std::string& message() const noexcept { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// The input is malformed or out of range.
class ParseError : public Error {
 public:
  using Error::Error;
};

// A file could not be opened, read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

// The arguments of a call make no sense (two faces with no common points, ...).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

// A request whose options or inputs do not go together (a library with a classifier that takes
// none, a landmark file where pairs are asked for): the command line's usage error, exit 2.
class InvalidRequest : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

struct Warning {
  std::string code;  // stable identifier, e.g. "W-CRLF"
  SourceLocation where;
  std::string message;
};

std::string to_string(const Warning& warning);

using WarningSink = std::function<void(const Warning&)>;

}  // namespace fapkit
