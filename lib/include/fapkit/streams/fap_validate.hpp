#pragma once
// Checking a .fap file against the format and the FAP table (specs/faps.xml). The codes,
// their severities and meanings are those of stream_codes.hpp: the reader's, the checks of
// the values (E-FRAME-ORDER, E-ROTATION, E-VISEME, E-EXPRESSION, W-UNIDIRECTIONAL, W-RANGE;
// real files have negative unidirectional FAPs, e.g. Xface's lift_cheek, so that is a
// warning), E-PARSE where the reader stopped, E-IO, and E-FRAME-COUNT for a stream in memory
// with fewer frames than its header declares.
// Each code is reported once per FAP and file, with the number of times it occurred.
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

}  // namespace fapkit
