#include "fapkit/streams/fap_validate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/faces/spec.hpp"

namespace fapkit {
namespace {

constexpr double half_turn_au = 314159;  // pi rad in AU (1e-5 rad)

bool in(int value, int low, int high) { return value >= low && value <= high; }

}  // namespace

long long ValidationReport::errors() const {
  long long n = 0;
  for (const Finding& f : findings) n += f.severity == Severity::error;
  return n;
}

long long ValidationReport::warnings() const {
  return static_cast<long long>(findings.size()) - errors();
}

bool ValidationReport::valid(bool strict) const { return errors() == 0 && (!strict || warnings() == 0); }

void FrameChecker::report(Severity severity, const char* code, int fap, const SourceLocation& where,
                          std::string message) {
  auto key = std::make_pair(std::string(code), fap);
  auto found = first_finding_.find(key);
  if (found != first_finding_.end()) {
    ++findings_[found->second].occurrences;
    return;
  }
  first_finding_.emplace(std::move(key), findings_.size());
  findings_.push_back(Finding{severity, code, where, std::move(message), 1});
}

void FrameChecker::check(const FapFrame& frame, const SourceLocation& where) {
  if (have_previous_ && frame.number <= previous_number_)
    report(Severity::error, "E-FRAME-ORDER", 0, where,
           fmt::format("frame number {} does not increase (previous frame {})", frame.number, previous_number_));
  have_previous_ = true;
  previous_number_ = frame.number;

  if (frame.has(1) && frame.viseme) {
    const Viseme& v = *frame.viseme;
    if (!in(v.select1, 0, 14) || !in(v.select2, 0, 14) || !in(v.blend, 0, 63) || !in(v.def, 0, 1))
      report(Severity::error, "E-VISEME", 1, where,
             fmt::format("frame {}: viseme {} {} {} {}: expected select 0..14, blend 0..63, def 0/1", frame.number,
                         v.select1, v.select2, v.blend, v.def));
  }
  if (frame.has(2) && frame.expression) {
    const Expression& e = *frame.expression;
    if (!in(e.select1, 0, 6) || !in(e.select2, 0, 6) || !in(e.intensity1, 0, 63) || !in(e.intensity2, 0, 63) ||
        !in(e.init_face, 0, 1) || !in(e.def, 0, 1))
      report(Severity::error, "E-EXPRESSION", 2, where,
             fmt::format("frame {}: expression {} {} {} {} {} {}: expected select 0..6, intensity 0..63, "
                         "init_face and def 0/1",
                         frame.number, e.select1, e.intensity1, e.select2, e.intensity2, e.init_face, e.def));
  }

  for (int fap = 3; fap <= fap_count; ++fap) {
    if (!frame.has(fap)) continue;
    const FapInfo& info = fap_info(fap);
    const double value = frame.value(fap);
    if (info.motion == Motion::rotation && std::abs(value) > half_turn_au) {
      report(Severity::error, "E-ROTATION", fap, where,
             fmt::format("frame {}: {} (FAP {}) = {} AU is beyond +-pi (314159 AU)", frame.number, info.name, fap, value));
      continue;
    }
    if (!info.bidirectional && value < 0)
      report(Severity::warning, "W-UNIDIRECTIONAL", fap, where,
             fmt::format("frame {}: {} (FAP {}) = {}: unidirectional FAPs are not negative", frame.number, info.name,
                         fap, value));
    const double plausible = static_cast<double>(info.range) * info.quant_step;
    if (plausible > 0 && std::abs(value) > plausible)
      report(Severity::warning, "W-RANGE", fap, where,
             fmt::format("frame {}: {} (FAP {}) = {} is beyond its coding range +-{}", frame.number, info.name, fap,
                         value, plausible));
  }
}

namespace {

void add_warning(ValidationReport& report, const Warning& warning) {
  report.findings.push_back(Finding{Severity::warning, warning.code, warning.where, warning.message, 1});
}

void add_error(ValidationReport& report, const char* code, const Error& error) {
  report.findings.push_back(Finding{Severity::error, code, error.where(), error.message(), 1});
}

}  // namespace

ValidationReport validate_fap_file(const std::string& path) {
  ValidationReport report;
  report.file = path;
  try {
    ReadOptions options;
    options.warnings = [&](const Warning& w) { add_warning(report, w); };
    FapReader reader(path, options);
    report.header = reader.header();
    FrameChecker checker(report.findings);
    FapFrame frame;
    while (reader.next(frame)) checker.check(frame, {path, reader.line(), 0});
    report.frames = reader.frames_read();
    report.dialect = reader.dialect();
  } catch (const ParseError& error) {
    add_error(report, "E-PARSE", error);
  } catch (const Error& error) {
    add_error(report, "E-IO", error);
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
    bool truncated = *stream.header.declared_frames > report.frames;
    report.findings.push_back(Finding{truncated ? Severity::error : Severity::warning,
                                      truncated ? "E-FRAME-COUNT" : "W-FRAME-COUNT", {name},
                                      fmt::format("header declares {} frames, the stream has {}",
                                                  *stream.header.declared_frames, report.frames),
                                      1});
  }
  return report;
}

std::string summary_line(const ValidationReport& report, bool strict) {
  if (report.valid(strict))
    return fmt::format("{}: valid, {} frames, {} warnings", report.file, report.frames, report.warnings());
  auto first = std::find_if(report.findings.begin(), report.findings.end(), [&](const Finding& f) {
    return strict || f.severity == Severity::error;
  });
  return fmt::format("{}: invalid: {}: [{}] {} ({} errors, {} warnings)", report.file, to_string(first->where),
                     first->code, first->message, report.errors(), report.warnings());
}

}  // namespace fapkit
