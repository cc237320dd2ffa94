// fapkit fdt show FILE [--format table|csv|xml]
// fapkit fdt mean A.fdt B.fdt ... -o OUT [--format ...]
// fapkit fdt compare A B [--face FACE] [--regions FILE] [--tolerance T]
#include <fmt/core.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "fapkit/conversion/evaluation.hpp"
#include "fapkit/model/fdt.hpp"
#include "model_options.hpp"

namespace fapkit::cli {

namespace {

struct FdtOptions {
  std::string file;
  std::string show_format = "table";
  std::optional<int> decimals;
  std::vector<std::string> inputs;
  std::string output;
  std::string mean_format;
  std::vector<std::string> pair;
  std::optional<double> tolerance;
  bool fap_points = false;
  ModelOptions model;
};

const std::vector<std::string> format_names{"table", "csv", "xml"};

int show(const FdtOptions& options) {
  const Fdt table = read_fdt(options.file);
  const FdtFormat format = *parse_fdt_format(options.show_format);
  fmt::print("{}", options.decimals ? format_fdt(table, format, *options.decimals) : format_fdt(table, format));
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

// Tables are compared by what they do to the face's points, not by parameter distance: a
// badly conditioned region can have wild parameters and the right displacements.
int compare(const FdtOptions& options) {
  const Fdt a = read_fdt(options.pair[0]);
  const Fdt b = read_fdt(options.pair[1]);
  const FdtDifference difference = compare_fdt(a, b, options.model.load_rig(), options.fap_points);
  fmt::print("RMS distance between the positions the two tables give {} {} points (normalised units, 1 = half the pupil distance):\n",
             difference.points, options.fap_points ? "FAP-carried owned" : "owned");
  for (int region = 1; region <= region_count; ++region)
    fmt::print("  region {:>2}: {:.4f}\n", region, difference.region_rms[static_cast<std::size_t>(region - 1)]);
  fmt::print("all regions: {:.4f}\n", difference.rms);
  if (options.tolerance && difference.rms > *options.tolerance) {
    fmt::print(stderr, "fapkit: {} and {} differ by {:.4f}, above the tolerance {}\n", options.pair[0], options.pair[1],
               difference.rms, *options.tolerance);
    return 1;
  }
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
  show_command->add_option("--decimals", options->decimals, "Round every number to this many decimals (default: exact)")
      ->check(CLI::Range(0, 12));

  CLI::App* mean_command =
      command.add_subcommand("mean", "The mean table over subjects, with the sample std (n - 1) of every parameter");
  mean_command->add_option("FILES", options->inputs, "Per-subject tables of one expression")->required();
  mean_command->add_option("-o,--output", options->output, "Where to write it; - is standard output")->required();
  mean_command->add_option("--format", options->mean_format, "Output format (default: by the extension; xml for -)")
      ->check(CLI::IsMember(format_names));

  CLI::App* compare_command =
      command.add_subcommand("compare", "How far apart two tables move the points of a face, per region");
  compare_command->add_option("FILES", options->pair, "The two tables")->required()->expected(2);
  compare_command->add_option("--tolerance", options->tolerance, "Exit 1 when the RMS distance is above this");
  compare_command->add_flag("--fap-points", options->fap_points, "Only points that an in-plane FAP moves");
  options->model.add_to(*compare_command);

  return [=]() -> int {
    if (show_command->parsed()) return show(*options);
    if (compare_command->parsed()) return compare(*options);
    return mean(*options);
  };
}

const Registration registration{"fdt", "Facial Deformation Tables: show, mean, compare", setup_fdt};

}  // namespace

}  // namespace fapkit::cli
