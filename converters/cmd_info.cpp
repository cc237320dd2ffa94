// fapkit info FILE|FOLDER...: what FAP streams are and hold, one block per file in input order
// (a folder: every *.fap below it, sorted).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iterator>
#include <memory>

#include "batch_run.hpp"
#include "command.hpp"
#include "stream_options.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_summary.hpp"
#include "fapkit/faces/spec.hpp"

namespace fapkit::cli {
namespace {

void describe(const std::string& path, FileOutput& output) {
  auto out = std::back_inserter(output.out);
  FapReader reader(path, StreamInputOptions{}.read_options(output.warning_sink()));
  FapSummaryBuilder builder;
  FapFrame frame;
  while (reader.next(frame)) builder.add(frame);
  const FapHeader& header = reader.header();
  const FapDialect& dialect = reader.dialect();
  const FapSummary summary = builder.finish(header, dialect);

  fmt::format_to(out, "file: {}\n", path);
  fmt::format_to(out, "dialect: {}\n", dialect_name(dialect));
  if (header.present) {
    fmt::format_to(out, "version: {}\n", header.version);
    fmt::format_to(out, "name: {}\n", header.name);
    fmt::format_to(out, "fps: {}\n", header.fps);
  } else {
    fmt::format_to(out, "version: none (no header)\nfps: {} (assumed)\n", header.fps);
  }
  std::string declared = header.declared_frames ? fmt::format(" (header declares {})", *header.declared_frames) : "";
  fmt::format_to(out, "frames: {}{}\n", summary.frames, declared);
  if (summary.first_number)
    fmt::format_to(out, "frame numbers: {}..{}{}\n", *summary.first_number, *summary.last_number,
                   dialect.millisecond_frames ? " (milliseconds)" : "");
  fmt::format_to(out, "duration: {:.3f} s\n", summary.duration_seconds);
  fmt::format_to(out, "FAP 1/2: {}\n", high_level_forms(dialect));
  fmt::format_to(out, "masked FAPs: {}\n", summary.faps.size());
  for (const FapValueRange& range : summary.faps)
    fmt::format_to(out, "  {:2} {:<22} frames {:<8} min {:<10} max {}\n", range.fap, fap_info(range.fap).name,
                   range.frames, range.min, range.max);
  auto found = quirks(dialect);
  fmt::format_to(out, "quirks: {}\n", found.empty() ? "none" : fmt::format("{}", fmt::join(found, "; ")));
}

struct Options {
  std::vector<std::string> inputs;
  unsigned jobs = 0;
};

int run(const Options& options) {
  const std::vector<std::string> files = fap_stream_paths(options.inputs);
  auto results = run_files(
      files, [&](std::size_t item, FileOutput& output, unsigned) { describe(files[item], output); }, options.jobs,
      "\n");
  std::size_t failed = count_failed(results);
  if (files.size() > 1) fmt::print(stderr, "{} files, {} failed\n", files.size(), failed);
  return failed == 0 ? 0 : 1;
}

Action setup_info(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("files", options->inputs, "FAP files or folders of them (- = standard input)")->required();
  add_jobs_option(command, options->jobs);
  return [options] { return run(*options); };
}

const Registration registration{"info", "Describe FAP streams: dialect, frames, FAP ranges, quirks", setup_info};

}  // namespace
}  // namespace fapkit::cli
