// fapkit validate FILE|FOLDER... [--strict]: one summary line per file on stdout, the files
// of a folder (every *.fap below it) in sorted order; several files end with a count on
// stderr. Exit 0 when all are valid.
#include <fmt/core.h>

#include <memory>

#include "batch_run.hpp"
#include "command.hpp"
#include "fapkit/streams/fap_validate.hpp"

namespace fapkit::cli {
namespace {

std::string finding_line(const Finding& finding) {
  std::string repeats = finding.occurrences > 1 ? fmt::format(" ({} times)", finding.occurrences) : "";
  return fmt::format("{}: {} [{}]: {}{}\n", to_string(finding.where),
                     finding.severity() == Severity::error ? "error" : "warning", finding.id(), finding.message, repeats);
}

struct Options {
  std::vector<std::string> inputs;
  bool strict = false;
  unsigned jobs = 0;
};

int run(const Options& options) {
  const std::vector<std::string> files = fap_inputs(options.inputs);
  std::vector<char> valid(files.size(), false);
  auto results = run_files(
      files,
      [&](std::size_t item, FileOutput& output, unsigned) {
        ValidationReport report = validate_fap_file(files[item]);
        for (const Finding& finding : report.findings) output.err += finding_line(finding);
        output.out = summary_line(report, options.strict) + "\n";
        valid[item] = report.valid(options.strict);
      },
      options.jobs);
  std::size_t valid_count = 0;
  for (std::size_t i = 0; i < files.size(); ++i) valid_count += results[i].ok && valid[i];
  if (files.size() > 1)
    fmt::print(stderr, "{} files: {} valid, {} invalid\n", files.size(), valid_count, files.size() - valid_count);
  return valid_count == files.size() ? 0 : 1;
}

Action setup_validate(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("files", options->inputs, "FAP files or folders of them (- = standard input)")->required();
  command.add_flag("--strict", options->strict, "Treat warnings as errors");
  add_jobs_option(command, options->jobs);
  return [options] { return run(*options); };
}

const Registration registration{"validate", "Check FAP files against the format and the FAP table", setup_validate};

}  // namespace
}  // namespace fapkit::cli
