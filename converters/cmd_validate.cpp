// fapkit validate FILE... [--strict]: one summary line per file; exit 0 when all are valid.
#include <fmt/core.h>

#include <memory>

#include "command.hpp"
#include "fapkit/fap_validate.hpp"

namespace fapkit::cli {
namespace {

void print_finding(const Finding& finding) {
  std::string repeats = finding.occurrences > 1 ? fmt::format(" ({} times)", finding.occurrences) : "";
  fmt::print(stderr, "{}: {} [{}]: {}{}\n", to_string(finding.where),
             finding.severity == Severity::error ? "error" : "warning", finding.code, finding.message, repeats);
}

Action setup_validate(CLI::App& command) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto strict = std::make_shared<bool>(false);
  command.add_option("files", *files, "FAP files (- = standard input)")->required();
  command.add_flag("--strict", *strict, "Treat warnings as errors");
  return [files, strict] {
    bool all_valid = true;
    for (const std::string& file : *files) {
      ValidationReport report = validate_fap_file(file);
      for (const Finding& finding : report.findings) print_finding(finding);
      fmt::print("{}\n", summary_line(report, *strict));
      all_valid = all_valid && report.valid(*strict);
    }
    return all_valid ? 0 : 1;
  };
}

const Registration registration{"validate", "Check FAP files against the format and the FAP table", setup_validate};

}  // namespace
}  // namespace fapkit::cli
