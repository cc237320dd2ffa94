// fapkit fdt show FILE [--format table|csv|xml]
// fapkit fdt mean A.fdt B.fdt ... -o OUT [--format ...]
#include <fmt/core.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "fapkit/fdt.hpp"

namespace fapkit::cli {

namespace {

struct FdtOptions {
  std::string file;
  std::string show_format = "table";
  std::vector<std::string> inputs;
  std::string output;
  std::string mean_format;
};

const std::vector<std::string> format_names{"table", "csv", "xml"};

int show(const FdtOptions& options) {
  const Fdt table = read_fdt(options.file);
  fmt::print("{}", format_fdt(table, *parse_fdt_format(options.show_format)));
  return 0;
}

int mean(const FdtOptions& options) {
  std::vector<Fdt> tables;
  for (const std::string& input : options.inputs) tables.push_back(read_fdt(input));
  std::optional<FdtFormat> format;
  if (!options.mean_format.empty()) format = parse_fdt_format(options.mean_format);
  write_fdt(mean_fdt(tables), options.output, format);
  return 0;
}

Action setup_fdt(CLI::App& command) {
  command.require_subcommand(1);
  auto options = std::make_shared<FdtOptions>();

  CLI::App* show_command = command.add_subcommand("show", "Print a Facial Deformation Table (.fdt, .csv or .txt)");
  show_command->add_option("FILE", options->file, "The table; - reads standard input")->required();
  show_command->add_option("--format", options->show_format, "How to print it")
      ->check(CLI::IsMember(format_names))
      ->capture_default_str();

  CLI::App* mean_command =
      command.add_subcommand("mean", "The mean table over subjects, with the sample std (n - 1) of every parameter");
  mean_command->add_option("FILES", options->inputs, "Per-subject tables of one expression")->required();
  mean_command->add_option("-o,--output", options->output, "Where to write it; - is standard output")->required();
  mean_command->add_option("--format", options->mean_format, "Output format (default: by the extension; xml for -)")
      ->check(CLI::IsMember(format_names));

  return [=]() -> int {
    if (show_command->parsed()) return show(*options);
    return mean(*options);
  };
}

const Registration registration{"fdt", "Facial Deformation Tables: show, mean", setup_fdt};

}  // namespace

}  // namespace fapkit::cli
