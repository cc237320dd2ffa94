#pragma once
// Checking a .fap file against the format and the FAP table (specs/faps.xml).
// Errors (the file is not valid):
//   E-IO, E-PARSE (malformed: the reader stops there), E-FRAME-ORDER (frame numbers not
//   increasing), E-ROTATION (a rotation FAP beyond +-pi: 314159 AU), E-VISEME,
//   E-EXPRESSION (FAP 1 / FAP 2 record fields outside their ranges), E-FRAME-COUNT (a
//   stream in memory with fewer frames than its header declares).
// Warnings (valid, but peers may disagree):
//   the reader's W-* codes (fap_reader.hpp), W-UNIDIRECTIONAL (a unidirectional FAP below
//   0: real files do this, e.g. Xface's lift_cheek), W-RANGE (beyond the FAP's default
//   coding range, range x quant step).
// Each code is reported once per FAP and file, with the number of times it occurred.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

enum class Severity { warning, error };

struct Finding {
  Severity severity = Severity::error;
  std::string code;
  SourceLocation where;  // the first occurrence
  std::string message;
  long long occurrences = 1;
};

struct ValidationReport {
  std::string file;
  FapHeader header;
  FapDialect dialect;
  long long frames = 0;
  std::vector<Finding> findings;

  long long errors() const;
  long long warnings() const;
  // strict: warnings count as errors.
  bool valid(bool strict = false) const;
};

// Collects the findings of frame-level checks, merging repeats of one code for one FAP.
class FrameChecker {
 public:
  explicit FrameChecker(std::vector<Finding>& findings) : findings_(findings) {}
  // where: the frame's data line (or the file alone for streams in memory).
  void check(const FapFrame& frame, const SourceLocation& where);

 private:
  void report(Severity severity, const char* code, int fap, const SourceLocation& where, std::string message);

  std::vector<Finding>& findings_;
  std::map<std::pair<std::string, int>, std::size_t> first_finding_;  // (code, FAP) -> findings_ index
  bool have_previous_ = false;
  long long previous_number_ = 0;
};

// Never throws for bad input: malformed files give an E-PARSE / E-IO finding.
ValidationReport validate_fap_file(const std::string& path);
ValidationReport validate_fap_stream(const FapStream& stream, const std::string& name);

// One line: "<file>: valid, 108 frames, 3 warnings" / "<file>: invalid: <first error>".
std::string summary_line(const ValidationReport& report, bool strict = false);

}  // namespace fapkit
