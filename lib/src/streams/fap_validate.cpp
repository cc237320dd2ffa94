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
  for (const Finding& f : findings) n += f.severity() == Severity::error;
  return n;
}

long long ValidationReport::warnings() const {
  return static_cast<long long>(findings.size()) - errors();
}

bool ValidationReport::valid(bool strict) const { return errors() == 0 && (!strict || warnings() == 0); }

void FrameChecker::report(StreamCode code, int fap, const SourceLocation& where, const std::string& detail) {
  auto key = std::make_pair(code, fap);
  auto found = first_finding_.find(key);
  if (found != first_finding_.end()) {
    ++findings_[found->second].occurrences;
    return;
  }
  first_finding_.emplace(std::move(key), findings_.size());
  findings_.push_back(Finding{code, where, code_message(code, detail), 1});
}

void FrameChecker::check(const FapFrame& frame, const SourceLocation& where) {
  if (have_previous_ && frame.number <= previous_number_)
    report(StreamCode::frame_order, 0, where, fmt::format("frame {} after frame {}", frame.number, previous_number_));
  have_previous_ = true;
  previous_number_ = frame.number;

  if (frame.has(1) && frame.viseme) {
    const Viseme& v = *frame.viseme;
    if (!in(v.select1, 0, 14) || !in(v.select2, 0, 14) || !in(v.blend, 0, 63) || !in(v.def, 0, 1))
      report(StreamCode::viseme, 1, where,
             fmt::format("frame {}: viseme {} {} {} {}", frame.number, v.select1, v.select2, v.blend, v.def));
  }
  if (frame.has(2) && frame.expression) {
    const Expression& e = *frame.expression;
    if (!in(e.select1, 0, 6) || !in(e.select2, 0, 6) || !in(e.intensity1, 0, 63) || !in(e.intensity2, 0, 63) ||
        !in(e.init_face, 0, 1) || !in(e.def, 0, 1))
      report(StreamCode::expression, 2, where,
             fmt::format("frame {}: expression {} {} {} {} {} {}", frame.number, e.select1, e.intensity1, e.select2,
                         e.intensity2, e.init_face, e.def));
  }

  for (int fap = 3; fap <= fap_count; ++fap) {
    if (!frame.has(fap)) continue;
    const FapInfo& info = fap_info(fap);
    const double value = frame.value(fap);
    if (info.motion == Motion::rotation && std::abs(value) > half_turn_au) {
      report(StreamCode::rotation, fap, where,
             fmt::format("frame {}: {} (FAP {}) = {} AU", frame.number, info.name, fap, value));
      continue;
    }
    if (!info.bidirectional && value < 0)
      report(StreamCode::unidirectional, fap, where,
             fmt::format("frame {}: {} (FAP {}) = {}", frame.number, info.name, fap, value));
    const double plausible = static_cast<double>(info.range) * info.quant_step;
    if (plausible > 0 && std::abs(value) > plausible)
      report(StreamCode::range, fap, where,
             fmt::format("frame {}: {} (FAP {}) = {}, range +-{}", frame.number, info.name, fap, value, plausible));
  }
}

namespace {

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
    FapReader reader(path, options);
    report.header = reader.header();
    FrameChecker checker(report.findings);
    FapFrame frame;
    while (reader.next(frame)) checker.check(frame, {path, reader.line(), 0});
    report.frames = reader.frames_read();
    report.dialect = reader.dialect();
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

std::string summary_line(const ValidationReport& report, bool strict) {
  if (report.valid(strict))
    return fmt::format("{}: valid, {} frames, {} warnings", report.file, report.frames, report.warnings());
  auto first = std::find_if(report.findings.begin(), report.findings.end(), [&](const Finding& f) {
    return strict || f.severity() == Severity::error;
  });
  return fmt::format("{}: invalid: {}: [{}] {} ({} errors, {} warnings)", report.file, to_string(first->where),
                     first->id(), first->message, report.errors(), report.warnings());
}

}  // namespace fapkit
