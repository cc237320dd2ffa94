// fapkit fdt show FILE [--format table|csv|xml]
// fapkit fdt mean A.fdt B.fdt ... -o OUT [--format ...]
// fapkit fdt compare A B [--face FACE] [--regions FILE] [--tolerance T]
// fapkit fdt apply TABLE LANDMARKS -o OUT [--intensity X] [--layout L]: a landmark set deformed
//   by a table, written in the format it was read in
#include <fmt/core.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "number_checks.hpp"
#include "enum_option.hpp"
#include "fapkit/conversion/evaluation.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/operations/apply_table_file.hpp"
#include "fapkit/model/fdt.hpp"
#include "landmark_options.hpp"
#include "model_options.hpp"

namespace fapkit::cli {

namespace {

struct FdtOptions {
  std::string file;
  FdtFormat show_format = FdtFormat::table;
  std::optional<int> decimals;
  std::vector<std::string> inputs;
  std::string output;
  std::optional<FdtFormat> mean_format;
  std::vector<std::string> pair;
  std::optional<double> tolerance;
  bool fap_points = false;
  ModelOptions model;
  std::string landmarks;
  double intensity = 1;
  std::optional<std::string> layout;
  std::string image_size;
  std::string shape_model = default_shape_model;
};

int show(const FdtOptions& options) {
  const Fdt table = read_fdt(options.file);
  fmt::print("{}", options.decimals ? format_fdt(table, options.show_format, *options.decimals)
                                    : format_fdt(table, options.show_format));
  return 0;
}

int mean(const FdtOptions& options) {
  check_fdt_output_path(options.output, options.mean_format);
  std::vector<Fdt> tables;
  for (const std::string& input : options.inputs) tables.push_back(read_fdt(input));
  write_fdt(mean_fdt(tables), options.output, options.mean_format);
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
    fmt::print(stderr, "{}{} and {} differ by {:.4f}, above the tolerance {}\n", error_prefix, options.pair[0], options.pair[1],
               difference.rms, *options.tolerance);
    return 1;
  }
  return 0;
}

int apply(const FdtOptions& options) {
  ApplyTableRequest request;
  request.landmarks.layout = options.layout;
  if (!options.image_size.empty()) request.landmarks.read.image_size = parse_image_size(options.image_size);
  request.landmarks.tracker.model = options.shape_model;
  request.intensity = options.intensity;
  apply_table_file(read_fdt(options.file), options.landmarks, options.output, request, print_warning);
  return 0;
}

Action setup_fdt(CLI::App& command) {
  command.require_subcommand(1);
  auto options = std::make_shared<FdtOptions>();

  CLI::App* show_command = command.add_subcommand("show", "Print a Facial Deformation Table (.fdt, .csv or .txt)");
  show_command->add_option("FILE", options->file, "The table; - reads standard input")->required();
  add_enum_option(*show_command, "--format", options->show_format, "How to print it");
  show_command->add_option("--decimals", options->decimals, "Round every number to this many decimals (default: exact)")
      ->check(whole_number_in(0, max_fdt_decimals));

  CLI::App* mean_command =
      command.add_subcommand("mean", "The mean table over subjects, with the sample std (n - 1) of every parameter");
  mean_command->add_option("FILES", options->inputs, "Per-subject tables of one expression")->required();
  mean_command->add_option("-o,--output", options->output, "Where to write it; - is standard output")->required();
  add_enum_option(*mean_command, "--format", options->mean_format, "Output format (default: by the extension; xml for -)");

  CLI::App* compare_command =
      command.add_subcommand("compare", "How far apart two tables move the points of a face, per region");
  compare_command->add_option("FILES", options->pair, "The two tables")->required()->expected(2);
  compare_command->add_option("--tolerance", options->tolerance, "Exit 1 when the RMS distance is above this (default: report only)")
      ->check(non_negative_number());
  compare_command->add_flag("--fap-points", options->fap_points, "Only points that an in-plane FAP moves");
  options->model.add_to(*compare_command);

  CLI::App* apply_command = command.add_subcommand(
      "apply", "A landmark set deformed by a table (expression synthesis on a person's own landmarks), written in "
               "the format it was read in");
  apply_command->add_option("TABLE", options->file, "The table (.fdt, .csv, .txt)")->required();
  apply_command->add_option("LANDMARKS", options->landmarks, "A landmark file (.pts, CK+ text, OpenFace CSV, MediaPipe, "
                                                             "feature-point CSV; a photograph: its face's landmarks, "
                                                             "written as .pts); a sequence gives its first set")
      ->required();
  apply_command->add_option("-o,--output", options->output, "Where to write the deformed set; - is standard output")
      ->required();
  apply_command->add_option("--intensity", options->intensity, "How much of the table: 0 neutral, 1 the table as it is, above 1 exaggerated (below 0 refused)")
      ->capture_default_str()
      ->check(number());
  add_layout_option(*apply_command, options->layout);
  add_image_size_option(*apply_command, options->image_size);
  add_model_option(*apply_command, options->shape_model);

  return [=]() -> int {
    if (apply_command->parsed()) return apply(*options);
    if (show_command->parsed()) return show(*options);
    if (compare_command->parsed()) return compare(*options);
    return mean(*options);
  };
}

const Registration registration{"fdt", "Facial Deformation Tables: show, mean, compare, apply", setup_fdt};

}  // namespace

}  // namespace fapkit::cli
