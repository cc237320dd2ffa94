// fapkit validate FILE|FOLDER... [--strict] [--verbose] [--format text|json]: one summary line
// per file on stdout, the files of a folder (every *.fap below it) in sorted order. One file:
// its findings on stderr. Several: the findings summarised by code on stderr (files,
// occurrences, the first place of each; --verbose: every file's findings instead), then a
// count. --format json: a JSON array on stdout, one record per file. Exit 0 when all are valid.
#include <fmt/core.h>

#include <memory>

#include "batch_run.hpp"
#include "command.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_validate.hpp"

namespace fapkit::cli {
namespace {

const std::vector<std::string> formats = {"text", "json"};

struct Options {
  std::vector<std::string> inputs;
  bool strict = false, verbose = false;
  std::string format = "text";
  unsigned jobs = 0;
};

int run(const Options& options) {
  const std::vector<std::string> files = fap_stream_paths(options.inputs);
  const bool json = options.format == "json";
  const bool every_finding = !json && (files.size() == 1 || options.verbose);
  std::vector<ValidationReport> reports(files.size());
  if (json) fmt::print("[\n");
  auto results = run_files(
      files,
      [&](std::size_t item, FileOutput& output, unsigned) {
        ValidationReport& report = reports[item];
        report = validate_fap_file(files[item]);
        if (every_finding)
          for (const Finding& finding : report.findings) output.err += finding_line(finding) + "\n";
        output.out = json ? to_json(report, options.strict) : summary_line(report, options.strict) + "\n";
      },
      options.jobs, json ? ",\n" : "");
  if (json) fmt::print("\n]\n");
  std::fflush(stdout);

  FindingTally tally;
  std::size_t valid_count = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    valid_count += results[i].ok && reports[i].valid(options.strict);
    tally.add(reports[i]);
  }
  if (files.size() > 1) {
    if (!every_finding && !json)
      for (const CodeTally& code : tally.by_code()) fmt::print(stderr, "{}\n", tally_line(code));
    fmt::print(stderr, "{} files: {} valid, {} invalid\n", files.size(), valid_count, files.size() - valid_count);
  }
  return valid_count == files.size() ? 0 : 1;
}

Action setup_validate(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("files", options->inputs, "FAP files or folders of them (- = standard input)")->required();
  command.add_flag("--strict", options->strict, "Treat warnings as errors");
  command.add_flag("-v,--verbose", options->verbose, "Several files: every file's findings, not a summary by code");
  command.add_option("--format", options->format, "text: summary lines; json: one record per file")
      ->capture_default_str()
      ->check(CLI::IsMember(formats));
  add_jobs_option(command, options->jobs);
  return [options] { return run(*options); };
}

const Registration registration{"validate", "Check FAP files against the format and the FAP table", setup_validate};

}  // namespace
}  // namespace fapkit::cli
