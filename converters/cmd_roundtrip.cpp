// fapkit roundtrip IN.fap: FAP -> FDT -> FAP on the same face, and the error it makes.
#include <fmt/core.h>

#include "command.hpp"
#include "number_checks.hpp"
#include "stream_options.hpp"
#include "fit_options.hpp"
#include "frame_options.hpp"
#include "model_options.hpp"
#include "fapkit/conversion/evaluation.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string input;
  FrameOptions which;
  FitCommandOptions fit;
  std::string format = "table";
  std::optional<double> max_error;
  ModelOptions model;
};

int run(const Options& options) {
  const FaceRig rig = options.model.load_rig();
  const FapToFdtConverter to_fdt(rig, options.fit.convert_options());
  FapReader reader(options.input, StreamInputOptions{}.read_options());
  const ChosenFrame chosen = choose_frame(reader, to_fdt, options.which.choice(), options.which.index());
  const RoundTrip trip = round_trip(chosen.frame, to_fdt, FdtToFapConverter(rig));

  if (options.format == "csv") {
    fmt::print("fap,name,original,result,error\n");
    for (const auto& row : trip.rows)
      fmt::print("{},{},{},{},{}\n", row.fap, fap_info(row.fap).name, row.original, row.result, row.error());
  } else {
    fmt::print("{}: {} ({} in-plane FAPs)\n", options.input, options.which.describe(chosen), trip.rows.size());
    fmt::print("{:>4} {:<24} {:>9} {:>9} {:>8}\n", "fap", "name", "original", "result", "error");
    for (const auto& row : trip.rows)
      fmt::print("{:>4} {:<24} {:>9} {:>9} {:>8}\n", row.fap, fap_info(row.fap).name, row.original, row.result,
                 row.error());
    fmt::print("per region relative RMS error (-: the frame moves none of its FAPs):");
    for (int region = 1; region <= region_count; ++region) {
      const std::optional<double> error = trip.region_relative_error[static_cast<std::size_t>(region - 1)];
      fmt::print(" {}:{}", region, error ? fmt::format("{:.2f}%", 100 * *error) : "-");
    }
    fmt::print("\nRMS error {:.3f} over RMS value {:.3f}: relative error {:.3f}%\n", trip.rms_error, trip.rms_original,
               100 * trip.relative_error());
  }
  if (options.max_error && trip.relative_error() > *options.max_error) {
    fmt::print(stderr, "{}: relative error {:.4f} is above {}\n", options.input, trip.relative_error(),
               *options.max_error);
    return 1;
  }
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("input", options->input, "FAP stream")->required();
  options->which.add_to(command);
  command.add_option("--format", options->format, "table or csv")->capture_default_str()->check(CLI::IsMember({"table", "csv"}));
  command.add_option("--max-error", options->max_error, "Exit 1 when the relative RMS error is above this (0.02 = 2%)")
      ->check(non_negative_number());
  options->model.add_to(command);
  options->fit.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"roundtrip", "FAP -> FDT -> FAP on one face, with the error per FAP", setup};

}  // namespace
}  // namespace fapkit::cli
