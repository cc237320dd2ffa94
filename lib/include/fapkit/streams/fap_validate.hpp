#pragma once
// Checking a .fap file against the format and the FAP table (specs/faps.xml). The codes,
// their severities and meanings are those of stream_codes.hpp: the reader's, the checks of
// the values (E-FRAME-ORDER, E-ROTATION, E-VISEME, E-EXPRESSION, W-UNIDIRECTIONAL, W-RANGE;
// real files have negative unidirectional FAPs, e.g. Xface's lift_cheek, so that is a
// warning), E-PARSE where the reader stopped, E-IO, and E-FRAME-COUNT for a stream in memory
// with fewer frames than its header declares.
// Each code is reported once per FAP and file, with the number of times it occurred.
#include <array>
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/streams/fap_stream.hpp"
#include "fapkit/streams/stream_codes.hpp"

namespace fapkit {

struct Finding {
  StreamCode code = StreamCode::parse;
  SourceLocation where;  // the first occurrence
  std::string message;
  long long occurrences = 1;

  Severity severity() const { return severity_of(code); }
  std::string_view id() const { return code_id(code); }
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

// Never throws for bad input: malformed files give an E-PARSE / E-IO finding.
ValidationReport validate_fap_file(const std::string& path);
ValidationReport validate_fap_stream(const FapStream& stream, const std::string& name);

// One line: "<file>: valid, 108 frames, 3 warnings" / "<file>: invalid: <first error>".
std::string summary_line(const ValidationReport& report, bool strict = false);
// "<file:line:column>: warning [W-CRLF]: <message> (3 times)".
std::string finding_line(const Finding& finding);

// The report as one JSON object: {"path", "valid", "frames", "errors": [...], "warnings":
// [...]}, each finding {"code", "line", "column", "message", "occurrences"} (line and column
// 0 where unknown). strict: warnings count as errors for "valid".
std::string to_json(const ValidationReport& report, bool strict = false);

// One code over many files: how many files have it, how often it occurs in all, and where
// it was found first (in the order the reports were added).
struct CodeTally {
  StreamCode code = StreamCode::parse;
  long long files = 0, occurrences = 0;
  Finding first;
};

class FindingTally {
 public:
  void add(const ValidationReport& report);
  // The codes found, in the order of the table (stream_codes.hpp).
  std::vector<CodeTally> by_code() const;

 private:
  std::array<CodeTally, stream_code_count> tallies_{};
};

// "W-CRLF: 8 files, 8 occurrences; first <file:line:column>: <message>".
std::string tally_line(const CodeTally& tally);

}  // namespace fapkit
