// fapkit aus INPUT... [--pair NEUTRAL EXPRESSIVE]... [--format table|csv] [--all] [--face FACE]:
// action-unit intensities estimated from a FAP stream (its plateau, or every frame with --all),
// an FDT, a landmark pair or a landmark track (its plateau, or every frame): the non-negative
// combination of the AU tables' point motions nearest the input's (docs/action-units.md).
#include <fmt/core.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "stream_options.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/expressions/au_estimation.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/landmarks/track_to_fdt.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "landmark_options.hpp"
#include "model_options.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::vector<std::string> inputs;
  std::vector<std::array<std::string, 2>> pairs;
  LandmarkOptions landmarks;
  TrackOptions tracking;
  std::string format = "table";
  bool all = false;
  ModelOptions model;
};

class Printer {
 public:
  Printer(const ActionUnitEstimator& estimator, bool csv) : estimator_(estimator), csv_(csv) {
    if (!csv_) return;
    append_au_csv_header(line_, estimator_.units());
    std::fwrite(line_.data(), 1, line_.size(), stdout);
  }
  // frame: the frame number, or empty for a table.
  void row(const std::string& input, const std::string& frame, const std::string& what, const AuEstimate& estimate) {
    if (csv_) {
      line_.clear();
      append_au_csv_row(line_, input, frame, estimate);
      std::fwrite(line_.data(), 1, line_.size(), stdout);
      return;
    }
    fmt::print("{}: {}\n", input, what);
    fmt::print("  {:<6} {:>9}  {}\n", "unit", "intensity", "FACS name");
    const auto units = library_action_units();
    for (std::size_t i = 0; i < estimate.intensity.size(); ++i) {
      if (estimate.intensity[i] < 0.0005) continue;
      const std::string& code = estimator_.units()[i];
      std::string_view name;
      for (const ActionUnitInfo& unit : units)
        if (action_unit_code(unit.number) == code) name = unit.name;
      fmt::print("  {:<6} {:>9.3f}  {}\n", code, estimate.intensity[i], name);
    }
    const std::string present = present_units(estimate, estimator_.units());
    fmt::print("  present (intensity {} or more): {}\n", au_presence_threshold, present.empty() ? "none" : present);
    fmt::print("  residual {:.4f} of the input's motion ({} points; the largest moves {:.4f})\n", estimate.residual,
               estimate.points, estimate.motion);
  }

 private:
  const ActionUnitEstimator& estimator_;
  bool csv_;
  std::string line_;
};

void stream_input(const Options& options, const std::string& input, const ActionUnitEstimator& estimator, Printer& printer) {
  FapReader reader(input, StreamInputOptions{}.read_options());
  if (options.all) {
    FapFrame frame;
    while (reader.next(frame))
      printer.row(input, std::to_string(frame.number), fmt::format("frame {}", frame.number), estimator.estimate(frame));
    return;
  }
  const FapToFdtConverter converter(estimator.rig());
  const ChosenFrame chosen = choose_frame(reader, converter, FrameChoice::plateau, 0, expression_plateau);
  printer.row(input, std::to_string(chosen.frame.number),
              fmt::format("plateau median of frames {}..{} around the apex, frame {}", chosen.plateau->first,
                          chosen.plateau->last, chosen.frame.number),
              estimator.estimate(chosen.frame));
}

void track_input(const Options& options, const std::string& input, const ActionUnitEstimator& estimator, Printer& printer) {
  TrackFdtOptions track;
  track.source = options.tracking.source(options.landmarks.input(estimator.rig().regions()));
  track.fit = options.landmarks.fit();
  if (options.all) {
    TrackSource source(input, track.source);
    const LandmarkFdtFitter fitter(source.neutral().frame, source.layout(), track.fit);
    LandmarkFrame frame;
    while (source.next(frame)) {
      Fdt table = fitter.fit_table(frame);
      table.points = FittedPoints::dense;
      printer.row(input, std::to_string(frame.number), fmt::format("frame {}", frame.number),
                  estimator.estimate(layout_table_motion(estimator.rig(), table, source.layout())));
    }
    return;
  }
  const LandmarkLayout layout = TrackSource(input, track.source).layout();
  track.choice = FrameChoice::plateau;
  TrackFdt result = track_to_fdt(input, track);
  result.fdt.table.points = FittedPoints::dense;
  const PlateauOf<LandmarkFrame>& plateau = *result.chosen.plateau;
  printer.row(input, std::to_string(plateau.median.number),
              fmt::format("plateau median of frames {}..{} around frame {}", plateau.first, plateau.last, plateau.apex),
              estimator.estimate(layout_table_motion(estimator.rig(), result.fdt.table, layout)));
}

int run(const Options& options) {
  const ActionUnitEstimator estimator(builtin_action_unit_library(), options.model.load_rig());
  Printer printer(estimator, options.format == "csv");
  for (const auto& [neutral, expressive] : options.pairs) {
    const LandmarkPair pair =
        fit_landmark_pair(neutral, expressive, {options.landmarks.input(estimator.rig().regions()), options.landmarks.fit(), {}});
    Fdt table = pair.fdt.table;
    table.points = FittedPoints::dense;
    printer.row(expressive, "", fmt::format("{} against {}, layout {}", pair.describe(), neutral, pair.neutral.layout.name),
                estimator.estimate(layout_table_motion(estimator.rig(), table, pair.neutral.layout)));
  }
  for (const std::string& input : options.inputs) {
    // Standard input is read as a stream: it cannot be read twice to tell its kind.
    const FileKind& kind = input == "-" ? file_kind_named("fap_stream") : detect_file_kind_of(input);
    const FileFamily family = kind.family;
    if (family == FileFamily::fdt) {
      const Fdt table = read_fdt(input);
      printer.row(input, "", fmt::format("table, fitted on {} points", table.points ? to_string(*table.points) : "all"),
                  estimator.estimate(table));
    } else if (family == FileFamily::landmarks) {
      track_input(options, input, estimator, printer);
    } else {
      require_family(kind, FileFamily::stream, input);
      stream_input(options, input, estimator, printer);
    }
  }
  std::fflush(stdout);
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  auto* inputs = command.add_option("inputs", options->inputs, "FAP streams, FDTs or landmark tracks");
  auto* pairs = command.add_option("--pair", options->pairs,
                                   "A landmark pair: NEUTRAL EXPRESSIVE files (the apex against the neutral); repeatable");
  command.callback([inputs, pairs] {
    if (inputs->count() == 0 && pairs->count() == 0) throw CLI::RequiredError("INPUT or --pair");
  });
  options->landmarks.add_to(command);
  options->tracking.add_to(command);
  command.add_option("--format", options->format, "table or csv")
      ->capture_default_str()
      ->check(CLI::IsMember({"table", "csv"}));
  command.add_flag("--all", options->all, "Every frame of a stream or track, not only its plateau");
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"aus", "Action-unit intensities a stream, table, pair or track shows", setup};

}  // namespace
}  // namespace fapkit::cli
