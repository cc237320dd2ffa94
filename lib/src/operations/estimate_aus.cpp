#include "fapkit/operations/estimate_aus.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/landmarks/track_to_fdt.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit {
namespace {

struct Rows {
  const std::function<void(const AuRow&)>& visit;
  std::size_t made = 0;
  long long clipped = 0;
  std::string first_clipped;

  void add(AuRow row) {
    const SidedAuEstimate& e = row.estimate;
    if (e.both.clipped + e.left.clipped + e.right.clipped > 0 && clipped++ == 0)
      first_clipped = row.frame.empty() ? row.input : row.input + " frame " + row.frame;
    ++made;
    visit(row);
  }
};

void stream_input(const AusRequest& request, const std::string& input, const ActionUnitEstimator& estimator,
                  const WarningSink& warnings, Rows& rows) {
  ReadOptions read;
  read.warnings = warnings;
  FapReader reader(input, read);
  if (request.all) {
    FapFrame frame;
    while (reader.next(frame))
      rows.add({input, std::to_string(frame.number), fmt::format("frame {}", frame.number),
                estimator.estimate_sides(frame_motion(estimator.rig(), frame))});
    return;
  }
  const FapToFdtConverter converter(estimator.rig());
  const ChosenFrame chosen = choose_frame(reader, converter, FrameChoice::plateau, 0, expression_plateau);
  rows.add({input, std::to_string(chosen.frame.number),
            fmt::format("plateau median of frames {}..{} around the apex, frame {}", chosen.plateau->first,
                        chosen.plateau->last, chosen.frame.number),
            estimator.estimate_sides(frame_motion(estimator.rig(), chosen.frame))});
}

// A track's frames are read against its neutral directly (ActionUnitEstimator::estimate_pair).
void track_input(const AusRequest& request, const std::string& input, const ActionUnitEstimator& estimator,
                 const WarningSink& warnings, Rows& rows) {
  TrackFdtOptions track;
  track.source.input = request.landmarks.input(estimator.rig().regions(), warnings);
  track.source.neutral_frame = request.neutral_frame;
  track.source.neutral_file = request.neutral_file;
  track.source.fps = request.fps;
  track.fit = request.landmarks.fit;
  const PupilSource pupils = request.landmarks.fit.pupils.value_or(default_au_pupils);
  if (request.all) {
    TrackSource source(input, track.source);
    const LandmarkFrame neutral = source.neutral().frame;
    LandmarkFrame frame;
    while (source.next(frame))
      rows.add({input, std::to_string(frame.number), fmt::format("frame {}", frame.number),
                estimator.estimate_pair(neutral, frame, source.layout(), pupils)});
    return;
  }
  const TrackSource source(input, track.source);
  track.choice = FrameChoice::plateau;
  const TrackFdt result = track_to_fdt(input, track);
  const PlateauOf<LandmarkFrame>& plateau = *result.chosen.plateau;
  rows.add({input, std::to_string(plateau.median.number),
            fmt::format("plateau median of frames {}..{} around frame {}", plateau.first, plateau.last, plateau.apex),
            estimator.estimate_pair(source.neutral().frame, plateau.median, source.layout(), pupils)});
}

}  // namespace

std::size_t estimate_aus_inputs(const AusRequest& request, const FaceRig& rig, const std::function<void(const AuRow&)>& visit,
                                const WarningSink& warnings) {
  if (request.all && !request.pairs.empty())
    throw InvalidRequest({}, "a pair is one neutral and one expressive set: every frame is for streams and tracks");
  // Kinds first: an input of another kind is refused before any work.
  std::vector<FileFamily> families;
  for (const std::string& input : request.inputs) {
    // Standard input is read as a stream: it cannot be read twice to tell its kind.
    const FileKind& kind = input == "-" ? file_kind_named("fap_stream") : detect_file_kind_of(input);
    // A video is a track through the face tracker; a single image has no neutral to move from.
    if (kind.family != FileFamily::fdt && kind.family != FileFamily::landmarks && kind.family != FileFamily::video)
      require_family(kind, FileFamily::stream, input);
    families.push_back(kind.family);
  }
  const ActionUnitEstimator estimator(builtin_action_unit_library(), rig, request.au);
  Rows rows{visit, 0, 0, {}};
  const LandmarkPairOptions pair_options = request.landmarks.pair_options(rig.regions(), warnings);
  for (const auto& [neutral, expressive] : request.pairs) {
    const LandmarkPair pair = fit_landmark_pair(neutral, expressive, pair_options);
    rows.add({expressive, "", fmt::format("{} against {}, layout {}", pair.describe(), neutral, pair.neutral.layout.name),
              estimator.estimate_pair(pair.neutral.frame, pair.expressive.frame, pair.neutral.layout,
                                      request.landmarks.fit.pupils.value_or(default_au_pupils))});
  }
  for (std::size_t i = 0; i < request.inputs.size(); ++i) {
    const std::string& input = request.inputs[i];
    if (families[i] == FileFamily::fdt) {
      const Fdt table = read_fdt(input);
      rows.add({input, "", fmt::format("table, fitted on {} points", table.points ? to_string(*table.points) : "all"),
                estimator.estimate_sides(table_motion(rig, table))});
    } else if (families[i] == FileFamily::stream) {
      stream_input(request, input, estimator, warnings, rows);
    } else {
      track_input(request, input, estimator, warnings, rows);
    }
  }
  if (rows.clipped > 0 && warnings)
    warnings({"W-AU-CLIPPED", {rows.first_clipped, 0, 0},
              fmt::format("{} estimate{} had a unit above the table's full intensity, held at 1 (the first here)",
                          rows.clipped, rows.clipped == 1 ? "" : "s")});
  return rows.made;
}

std::string au_report(const AuRow& row, const std::vector<std::string>& units, AuScale scale) {
  const SidedAuEstimate& estimate = row.estimate;
  std::string text = fmt::format("{}: {}\n", row.input, row.what);
  text += fmt::format("  {:<6} {:>9} {:>6} {:>6}  {}\n", "unit", scale == AuScale::facs ? "FACS" : "intensity", "left",
                      "right", "FACS name");
  const auto shown = [&](double intensity) {
    return scale == AuScale::facs ? std::string(facs_letter(intensity)) : fmt::format("{:.3f}", intensity);
  };
  for (std::size_t i = 0; i < estimate.both.intensity.size(); ++i) {
    const std::string& code = units[i];
    const bool sided = action_unit_sided(code);
    const double largest = std::max({estimate.both.intensity[i], sided ? estimate.left.intensity[i] : 0.0,
                                     sided ? estimate.right.intensity[i] : 0.0});
    if (largest < 0.0005) continue;
    std::string_view name;
    for (const ActionUnitInfo& unit : library_action_units())
      if (action_unit_code(unit.number) == code) name = unit.name;
    text += fmt::format("  {:<6} {:>9} {:>6} {:>6}  {}\n", code, shown(estimate.both.intensity[i]),
                        sided ? shown(estimate.left.intensity[i]) : "", sided ? shown(estimate.right.intensity[i]) : "",
                        name);
  }
  const std::string present = present_units(estimate.both, units);
  text += fmt::format("  present (intensity {} or more): {}\n", au_presence_threshold, present.empty() ? "none" : present);
  text += fmt::format("  residual {:.4f} of the input's measures ({} measures; the largest point moves {:.4f})\n",
                      estimate.both.residual, estimate.both.points, estimate.both.motion);
  return text;
}

}  // namespace fapkit
