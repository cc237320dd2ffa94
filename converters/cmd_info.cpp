// fapkit info FILE...: what a FAP stream is and holds.
#include <fmt/core.h>

#include <memory>

#include "command.hpp"
#include "fapkit/fap_reader.hpp"
#include "fapkit/fap_summary.hpp"
#include "fapkit/spec.hpp"

namespace fapkit::cli {
namespace {

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string text;
  for (const auto& part : parts) text += (text.empty() ? "" : separator) + part;
  return text;
}

std::string high_level_forms(const FapDialect& d) {
  std::vector<std::string> forms;
  if (d.viseme_records) forms.push_back("FAP 1 as viseme records");
  if (d.viseme_single) forms.push_back("FAP 1 as single values");
  if (d.expression_records) forms.push_back("FAP 2 as expression records");
  if (d.expression_single) forms.push_back("FAP 2 as single values");
  return forms.empty() ? "not set" : join(forms, ", ");
}

void describe(const std::string& path) {
  ReadOptions options;
  options.warnings = print_warning;
  FapReader reader(path, options);
  FapSummaryBuilder builder;
  FapFrame frame;
  while (reader.next(frame)) builder.add(frame);
  const FapHeader& header = reader.header();
  const FapDialect& dialect = reader.dialect();
  const FapSummary summary = builder.finish(header, dialect);

  fmt::print("file: {}\n", path);
  fmt::print("dialect: {}\n", dialect_name(dialect));
  if (header.present) {
    fmt::print("version: {}\n", header.version);
    fmt::print("name: {}\n", header.name);
    fmt::print("fps: {}\n", header.fps);
  } else {
    fmt::print("version: none (no header)\nfps: {} (assumed)\n", header.fps);
  }
  std::string declared = header.declared_frames ? fmt::format(" (header declares {})", *header.declared_frames) : "";
  fmt::print("frames: {}{}\n", summary.frames, declared);
  if (summary.first_number)
    fmt::print("frame numbers: {}..{}{}\n", *summary.first_number, *summary.last_number,
               dialect.millisecond_frames ? " (milliseconds)" : "");
  fmt::print("duration: {:.3f} s\n", summary.duration_seconds);
  fmt::print("FAP 1/2: {}\n", high_level_forms(dialect));
  fmt::print("masked FAPs: {}\n", summary.faps.size());
  for (const FapValueRange& range : summary.faps)
    fmt::print("  {:2} {:<22} frames {:<8} min {:<10} max {}\n", range.fap, fap_info(range.fap).name, range.frames,
               range.min, range.max);
  auto found = quirks(dialect);
  fmt::print("quirks: {}\n", found.empty() ? "none" : join(found, "; "));
}

Action setup_info(CLI::App& command) {
  auto files = std::make_shared<std::vector<std::string>>();
  command.add_option("files", *files, "FAP files (- = standard input)")->required();
  return [files] {
    for (std::size_t i = 0; i < files->size(); ++i) {
      if (i > 0) fmt::print("\n");
      describe((*files)[i]);
    }
    return 0;
  };
}

const Registration registration{"info", "Describe FAP streams: dialect, frames, FAP ranges, quirks", setup_info};

}  // namespace
}  // namespace fapkit::cli
