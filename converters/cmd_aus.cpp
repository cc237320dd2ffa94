// fapkit aus INPUT... [--pair NEUTRAL EXPRESSIVE]... [--format table|csv] [--scale unit|facs] [--all] [--face FACE]:
// action-unit intensities estimated from a FAP stream (its plateau, or every frame with --all),
// an FDT, a landmark pair or a landmark track (its plateau, or every frame): the non-negative
// combination of the AU tables' appearance measures nearest the input's (docs/action-units.md).
#include <fmt/core.h>

#include <cstdio>
#include <memory>
#include <string>

#include "command.hpp"
#include "enum_option.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/operations/estimate_aus.hpp"
#include "landmark_options.hpp"
#include "model_options.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  AusRequest request;
  LandmarkOptions landmarks;
  TrackOptions tracking;
  std::string format = "table";
  ModelOptions model;
};

int run(Options options) {
  AusRequest& request = options.request;
  request.landmarks = options.landmarks.request();
  request.neutral_frame = options.tracking.neutral_frame;
  if (!options.tracking.neutral_file.empty()) request.neutral_file = options.tracking.neutral_file;
  request.fps = options.tracking.fps;
  const FaceRig rig = options.model.load_rig();
  const bool csv = options.format == "csv";
  const std::vector<std::string> units = library_action_unit_codes();
  std::string line;
  if (csv) {
    append_au_csv_header(line, units);
    std::fwrite(line.data(), 1, line.size(), stdout);
  }
  estimate_aus_inputs(
      request, rig,
      [&](const AuRow& row) {
        line.clear();
        if (csv)
          append_au_csv_row(line, row.input, row.frame, row.estimate, units, request.au.scale);
        else
          line = au_report(row, units, request.au.scale);
        std::fwrite(line.data(), 1, line.size(), stdout);
      },
      [](const Warning& warning) {
        // Warnings come after the rows they are about.
        std::fflush(stdout);
        print_warning(warning);
      });
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  auto* inputs = command.add_option("inputs", options->request.inputs, "FAP streams, FDTs or landmark tracks");
  auto* pairs = command.add_option("--pair", options->request.pairs,
                                   "A landmark pair: NEUTRAL EXPRESSIVE files (the apex against the neutral); repeatable");
  auto* all = command.add_flag("--all", options->request.all, "Every frame of a stream or track, not only its plateau (not with --pair)");
  command.callback([inputs, pairs, all] {
    if (inputs->count() == 0 && pairs->count() == 0) throw CLI::RequiredError("INPUT or --pair");
    if (all->count() > 0 && pairs->count() > 0)
      throw CLI::ValidationError("--all", "a pair is one neutral and one expressive set: --all takes streams and tracks");
  });
  options->landmarks.add_to(command);
  options->tracking.add_to(command);
  command.add_option("--format", options->format, "table or csv")
      ->capture_default_str()
      ->check(CLI::IsMember({"table", "csv"}));
  add_enum_option(command, "--scale", options->request.au.scale,
                     "unit: 0..1 of each unit's table at full intensity (FACS's E; what au2fap reads), estimates above 1 "
                  "held at 1 with W-AU-CLIPPED; facs: FACS's letters A (trace, 0.2) .. E (maximum, 1), empty below A");
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"aus", "Action-unit intensities (0..1, or FACS A-E with --scale facs) a stream, table, pair or track shows", setup};

}  // namespace
}  // namespace fapkit::cli
