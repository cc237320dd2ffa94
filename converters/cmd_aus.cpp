// fapkit aus INPUT... [--pair NEUTRAL EXPRESSIVE]... [--format table|csv] [--scale unit|facs] [--all] [--face FACE]:
// action-unit intensities estimated from a FAP stream (its plateau, or every frame with --all),
// an FDT, a landmark pair or a landmark track (its plateau, or every frame): the non-negative
// combination of the AU tables' appearance measures nearest the input's (docs/action-units.md).
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "enum_option.hpp"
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
  AuScale scale = AuOptions{}.scale;
  bool all = false;
  ModelOptions model;
};

class Printer {
 public:
  Printer(const ActionUnitEstimator& estimator, bool csv, AuScale scale) : estimator_(estimator), csv_(csv), scale_(scale) {
    if (!csv_) return;
    append_au_csv_header(line_, estimator_.units());
    std::fwrite(line_.data(), 1, line_.size(), stdout);
  }
  // frame: the frame number, or empty for a table.
  void row(const std::string& input, const std::string& frame, const std::string& what, const SidedAuEstimate& estimate) {
    clipped_ += estimate.both.clipped + estimate.left.clipped + estimate.right.clipped > 0;
    if (clipped_ == 1 && first_clipped_.empty()) first_clipped_ = frame.empty() ? input : input + " frame " + frame;
    if (csv_) {
      line_.clear();
      append_au_csv_row(line_, input, frame, estimate, estimator_.units(), scale_);
      std::fwrite(line_.data(), 1, line_.size(), stdout);
      return;
    }
    fmt::print("{}: {}\n", input, what);
    fmt::print("  {:<6} {:>9} {:>6} {:>6}  {}\n", "unit", scale_ == AuScale::facs ? "FACS" : "intensity", "left", "right",
               "FACS name");
    const auto units = library_action_units();
    const auto shown = [&](double intensity) {
      return scale_ == AuScale::facs ? std::string(facs_letter(intensity)) : fmt::format("{:.3f}", intensity);
    };
    for (std::size_t i = 0; i < estimate.both.intensity.size(); ++i) {
      const std::string& code = estimator_.units()[i];
      const bool sided = action_unit_sided(code);
      const double largest = std::max({estimate.both.intensity[i], sided ? estimate.left.intensity[i] : 0.0,
                                       sided ? estimate.right.intensity[i] : 0.0});
      if (largest < 0.0005) continue;
      std::string_view name;
      for (const ActionUnitInfo& unit : units)
        if (action_unit_code(unit.number) == code) name = unit.name;
      fmt::print("  {:<6} {:>9} {:>6} {:>6}  {}\n", code, shown(estimate.both.intensity[i]),
                 sided ? shown(estimate.left.intensity[i]) : "", sided ? shown(estimate.right.intensity[i]) : "", name);
    }
    const std::string present = present_units(estimate.both, estimator_.units());
    fmt::print("  present (intensity {} or more): {}\n", au_presence_threshold, present.empty() ? "none" : present);
    fmt::print("  residual {:.4f} of the input's measures ({} measures; the largest point moves {:.4f})\n",
               estimate.both.residual, estimate.both.points, estimate.both.motion);
  }
  // W-AU-CLIPPED: estimates above the scale are held at 1, said once.
  void finish() const {
    if (clipped_ > 0)
      print_warning({"W-AU-CLIPPED", {first_clipped_, 0, 0},
                     fmt::format("{} estimate{} had a unit above the table's full intensity, held at 1 (the first here)",
                                 clipped_, clipped_ == 1 ? "" : "s")});
  }

 private:
  const ActionUnitEstimator& estimator_;
  bool csv_;
  AuScale scale_;
  std::string line_;
  long long clipped_ = 0;
  std::string first_clipped_;
};

void stream_input(const Options& options, const std::string& input, const ActionUnitEstimator& estimator, Printer& printer) {
  FapReader reader(input, StreamInputOptions{}.read_options());
  if (options.all) {
    FapFrame frame;
    while (reader.next(frame))
      printer.row(input, std::to_string(frame.number), fmt::format("frame {}", frame.number),
                  estimator.estimate_sides(frame_motion(estimator.rig(), frame)));
    return;
  }
  const FapToFdtConverter converter(estimator.rig());
  const ChosenFrame chosen = choose_frame(reader, converter, FrameChoice::plateau, 0, expression_plateau);
  printer.row(input, std::to_string(chosen.frame.number),
              fmt::format("plateau median of frames {}..{} around the apex, frame {}", chosen.plateau->first,
                          chosen.plateau->last, chosen.frame.number),
              estimator.estimate_sides(frame_motion(estimator.rig(), chosen.frame)));
}

// A track's frames are read against its neutral directly (ActionUnitEstimator::estimate_pair).
void track_input(const Options& options, const std::string& input, const ActionUnitEstimator& estimator, Printer& printer) {
  TrackFdtOptions track;
  track.source = options.tracking.source(options.landmarks.input(estimator.rig().regions()));
  track.fit = options.landmarks.fit();
  if (options.all) {
    TrackSource source(input, track.source);
    const LandmarkFrame neutral = source.neutral().frame;
    LandmarkFrame frame;
    while (source.next(frame))
      printer.row(input, std::to_string(frame.number), fmt::format("frame {}", frame.number),
                  estimator.estimate_pair(neutral, frame, source.layout()));
    return;
  }
  const TrackSource source(input, track.source);
  track.choice = FrameChoice::plateau;
  const TrackFdt result = track_to_fdt(input, track);
  const PlateauOf<LandmarkFrame>& plateau = *result.chosen.plateau;
  printer.row(input, std::to_string(plateau.median.number),
              fmt::format("plateau median of frames {}..{} around frame {}", plateau.first, plateau.last, plateau.apex),
              estimator.estimate_pair(source.neutral().frame, plateau.median, source.layout()));
}

int run(const Options& options) {
  const ActionUnitEstimator estimator(builtin_action_unit_library(), options.model.load_rig());
  Printer printer(estimator, options.format == "csv", options.scale);
  for (const auto& [neutral, expressive] : options.pairs) {
    const LandmarkPair pair =
        fit_landmark_pair(neutral, expressive, {options.landmarks.input(estimator.rig().regions()), options.landmarks.fit(), {}});
    printer.row(expressive, "", fmt::format("{} against {}, layout {}", pair.describe(), neutral, pair.neutral.layout.name),
                estimator.estimate_pair(pair.neutral.frame, pair.expressive.frame, pair.neutral.layout));
  }
  for (const std::string& input : options.inputs) {
    // Standard input is read as a stream: it cannot be read twice to tell its kind.
    const FileKind& kind = input == "-" ? file_kind_named("fap_stream") : detect_file_kind_of(input);
    const FileFamily family = kind.family;
    if (family == FileFamily::fdt) {
      const Fdt table = read_fdt(input);
      printer.row(input, "", fmt::format("table, fitted on {} points", table.points ? to_string(*table.points) : "all"),
                  estimator.estimate_sides(table_motion(estimator.rig(), table)));
    } else if (family == FileFamily::landmarks) {
      track_input(options, input, estimator, printer);
    } else {
      require_family(kind, FileFamily::stream, input);
      stream_input(options, input, estimator, printer);
    }
  }
  std::fflush(stdout);
  printer.finish();
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  auto* inputs = command.add_option("inputs", options->inputs, "FAP streams, FDTs or landmark tracks");
  auto* pairs = command.add_option("--pair", options->pairs,
                                   "A landmark pair: NEUTRAL EXPRESSIVE files (the apex against the neutral); repeatable");
  auto* all = command.add_flag("--all", options->all, "Every frame of a stream or track, not only its plateau (not with --pair)");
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
  add_enum_option(command, "--scale", options->scale,
                     "unit: 0..1 of each unit's table at full intensity (FACS's E; what au2fap reads), estimates above 1 "
                  "held at 1 with W-AU-CLIPPED; facs: FACS's letters A (trace, 0.2) .. E (maximum, 1), empty below A");
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"aus", "Action-unit intensities (0..1, or FACS A-E with --scale facs) a stream, table, pair or track shows", setup};

}  // namespace
}  // namespace fapkit::cli
