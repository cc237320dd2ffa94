#include "fapkit/streams/fap_validate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>

#include "fapkit/streams/fap_reader.hpp"
#include "core/json_text.hpp"
#include "streams/frame_checks.hpp"

namespace fapkit {

long long ValidationReport::errors() const {
  long long n = 0;
  for (const Finding& f : findings) n += f.severity() == Severity::error;
  return n;
}

long long ValidationReport::warnings() const {
  return static_cast<long long>(findings.size()) - errors();
}

bool ValidationReport::valid(bool strict) const { return errors() == 0 && (!strict || warnings() == 0); }

namespace {

// Every check of every frame, merging repeats of one code for one FAP into one finding.
class FrameChecker {
 public:
  explicit FrameChecker(std::vector<Finding>& findings) : findings_(findings) {
    for (auto& per_fap : first_) per_fap.fill(none);
  }

  // where: the frame's data line (or the file alone for streams in memory).
  void check(const FapFrame& frame, const SourceLocation& where) {
    auto report = [&](StreamCode code, int fap, auto&& detail) {
      std::size_t& first = first_[static_cast<std::size_t>(code)][static_cast<std::size_t>(fap)];
      if (first != none) {
        ++findings_[first].occurrences;
        return;
      }
      first = findings_.size();
      findings_.push_back(Finding{code, where, code_message(code, detail()), 1});
    };
    detail::check_errors(frame, previous_, report);
    detail::check_value_warnings(frame, report);
    previous_ = frame.number;
  }

 private:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::vector<Finding>& findings_;
  std::array<std::array<std::size_t, fap_count + 1>, stream_code_count> first_;  // (code, FAP) -> finding
  std::optional<long long> previous_;
};

// The reader's warnings carry the ids of its codes.
void add_warning(ValidationReport& report, const Warning& warning) {
  report.findings.push_back(Finding{find_stream_code(warning.code).value(), warning.where, warning.message, 1});
}

void add_error(ValidationReport& report, StreamCode code, const Error& error) {
  report.findings.push_back(Finding{code, error.where(), error.message(), 1});
}

}  // namespace

ValidationReport validate_fap_file(const std::string& path) {
  ValidationReport report;
  report.file = path;
  try {
    ReadOptions options;
    options.warnings = [&](const Warning& w) { add_warning(report, w); };
    options.check_content = false;  // checked here, so that every problem is reported
    FapReader reader(path, options);
    report.header = reader.header();
    FrameChecker checker(report.findings);
    FapFrame frame;
    while (reader.next(frame)) checker.check(frame, {path, reader.line(), 0});
    report.frames = reader.frames_read();
    report.dialect = reader.dialect();
  } catch (const StreamError& error) {
    add_error(report, error.code(), error);
  } catch (const ParseError& error) {
    add_error(report, StreamCode::parse, error);
  } catch (const Error& error) {
    add_error(report, StreamCode::io, error);
  }
  return report;
}

ValidationReport validate_fap_stream(const FapStream& stream, const std::string& name) {
  ValidationReport report;
  report.file = name;
  report.header = stream.header;
  report.dialect = stream.dialect;
  report.frames = static_cast<long long>(stream.frames.size());
  FrameChecker checker(report.findings);
  for (const FapFrame& frame : stream.frames) checker.check(frame, {name});
  // As the reader judges files: fewer frames than declared is a truncation.
  if (stream.header.declared_frames && *stream.header.declared_frames != report.frames) {
    StreamCode code = *stream.header.declared_frames > report.frames ? StreamCode::frame_count_short
                                                                      : StreamCode::frame_count;
    report.findings.push_back(Finding{
        code, {name},
        code_message(code, fmt::format("header declares {} frames, the stream has {}", *stream.header.declared_frames,
                                       report.frames)),
        1});
  }
  return report;
}

namespace {
// "1 error", "2 errors".
std::string counted(std::size_t count, std::string_view thing) {
  return fmt::format("{} {}{}", count, thing, count == 1 ? "" : "s");
}
}  // namespace

std::string summary_line(const ValidationReport& report, bool strict) {
  if (report.valid(strict))
    return fmt::format("{}: valid, {}, {}", report.file, counted(report.frames, "frame"),
                       counted(report.warnings(), "warning"));
  auto first = std::find_if(report.findings.begin(), report.findings.end(), [&](const Finding& f) {
    return strict || f.severity() == Severity::error;
  });
  return fmt::format("{}: invalid: {}: [{}] {} ({}, {})", report.file, to_string(first->where), first->id(),
                     first->message, counted(report.errors(), "error"), counted(report.warnings(), "warning"));
}

std::string finding_line(const Finding& finding) {
  std::string repeats = finding.occurrences > 1 ? fmt::format(" ({} times)", finding.occurrences) : "";
  return fmt::format("{}: {} [{}]: {}{}", to_string(finding.where),
                     finding.severity() == Severity::error ? "error" : "warning", finding.id(), finding.message, repeats);
}

namespace {
std::string json_findings(const ValidationReport& report, Severity severity) {
  std::string out = "[";
  for (const Finding& f : report.findings) {
    if (f.severity() != severity) continue;
    if (out.size() > 1) out += ", ";
    out += fmt::format(R"({{"code": {}, "line": {}, "column": {}, "message": {}, "occurrences": {}}})",
                       detail::json_string(f.id()), f.where.line, f.where.column, detail::json_string(f.message),
                       f.occurrences);
  }
  return out + "]";
}
}  // namespace

std::string to_json(const ValidationReport& report, bool strict) {
  return fmt::format(R"({{"path": {}, "valid": {}, "frames": {}, "errors": {}, "warnings": {}}})",
                     detail::json_string(report.file), report.valid(strict), report.frames,
                     json_findings(report, Severity::error), json_findings(report, Severity::warning));
}

void FindingTally::add(const ValidationReport& report) {
  std::array<bool, stream_code_count> in_file{};
  for (const Finding& f : report.findings) {
    const auto n = static_cast<std::size_t>(f.code);
    CodeTally& tally = tallies_[n];
    if (tally.occurrences == 0) {
      tally.code = f.code;
      tally.first = f;
    }
    tally.occurrences += f.occurrences;
    if (!in_file[n]) ++tally.files, in_file[n] = true;
  }
}

std::vector<CodeTally> FindingTally::by_code() const {
  std::vector<CodeTally> found;
  for (const CodeTally& tally : tallies_)
    if (tally.occurrences > 0) found.push_back(tally);
  return found;
}

std::string tally_line(const CodeTally& tally) {
  return fmt::format("{}: {} file{}, {} occurrence{}; first {}: {}", code_id(tally.code), tally.files,
                     tally.files == 1 ? "" : "s", tally.occurrences, tally.occurrences == 1 ? "" : "s",
                     to_string(tally.first.where), tally.first.message);
}

}  // namespace fapkit
