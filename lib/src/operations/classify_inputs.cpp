#include "fapkit/operations/classify_inputs.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "fapkit/core/csv_field.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

std::string_view part_name(ClassifiedInput::Part part) {
  switch (part) {
    case ClassifiedInput::Part::pair: return "pair";
    case ClassifiedInput::Part::table: return "table";
    case ClassifiedInput::Part::plateau: return "plateau";
    case ClassifiedInput::Part::segment: return "segment";
    case ClassifiedInput::Part::no_segment: return "no_segment";
    case ClassifiedInput::Part::frame: return "frame";
  }
  return "";
}

InputClassifier::InputClassifier(const ClassifyRequest& request, FaceRig rig)
    : rig_(std::move(rig)), options_(request.classify_options()) {
  if (!(request.threshold > 0)) throw InvalidArgument({}, fmt::format("the neutral threshold must be above 0, not {}", request.threshold));
  if (request.unknown_above && !(*request.unknown_above > 0))
    throw InvalidArgument({}, fmt::format("the unknown distance must be above 0, not {}", *request.unknown_above));
  if (!request.library.empty() && !request.model.empty())
    throw InvalidRequest({}, "give a library or a model, not both");
  if (request.by == ClassifyBy::aus) {
    if (!request.library.empty() || !request.model.empty())
      throw InvalidRequest({}, "classifying by action units reads them against fixed prototypes: it takes no library or model");
    units_.emplace(builtin_action_unit_library(), rig_, options_);
    au_pupils_ = request.landmarks.fit.pupils.value_or(default_au_pupils);
    return;
  }
  if (!request.model.empty()) model_ = load_expression_model(request.model);
  const ExpressionLibrary library = model_ ? model_->tables : expression_library(request.library);
  tables_.emplace(library, rig_, options_);
  pairs_.emplace(model_ ? *model_ : ExpressionModel{library, {}},
                 PairClassifyOptions{options_, request.landmarks.fit.pupils.value_or(default_pair_pupils)},
                 request.landmarks.fit);
  if (discriminates()) {
    to_table_.emplace(rig_);
    // A table or a stream's frame is ranked on the model's own layout, "fp" as well as the
    // embedded ones.
    const std::string& name = model_->discriminant->layout;
    const std::vector<std::string> known = layout_names();
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw InvalidArgument({}, fmt::format("the model was trained on layout {}, which is not built in: it ranks landmark "
                                            "pairs only, not tables or streams",
                                            name));
    layout_ = load_layout(name, rig_.regions());
  }
}

Classification InputClassifier::classify(const FapFrame& frame) const {
  if (units_) return units_->classify(frame);
  if (!discriminates()) return tables_->classify(frame);
  return classify(to_table_->convert(frame).table);
}

Classification InputClassifier::classify(const Fdt& table) const {
  if (units_) return units_->classify(table);
  if (!discriminates()) return tables_->classify(table);
  return rank_by_discriminant(*model_, table, *layout_, tables_->classify(table), options_);
}

Classification InputClassifier::classify(const LandmarkPair& pair) const {
  // Action units are read from the pair's landmarks directly; the tables deform the subject's
  // own neutral (the follow-up's procedure), a model's discriminant ranks the pair's table.
  if (units_) return units_->classify(pair.neutral.frame, pair.expressive.frame, pair.neutral.layout, au_pupils_);
  return pairs_->classify(pair.neutral.frame, pair.expressive.frame, pair.neutral.layout);
}

namespace {

void classify_stream(const ClassifyRequest& request, const std::string& input, const InputClassifier& classifier,
                     const WarningSink& warnings, std::vector<ClassifiedInput>& rows) {
  const FrameClassifier classify = [&](const FapFrame& frame) { return classifier.classify(frame); };
  ReadOptions read;
  read.warnings = warnings;
  read.unmasked = request.unmasked;
  FapReader reader(input, read);
  if (!request.all) {
    StreamMatch match = classify_plateau(reader, classifier.rig(), classify);
    rows.push_back({input,
                    fmt::format("plateau median of frames {}..{} around the apex, frame {}", match.first, match.last,
                                match.apex_number),
                    ClassifiedInput::Part::plateau, match.first, match.last,
                    std::array{match.plateau.first, match.plateau.last}, std::move(match.result)});
    return;
  }
  const SegmentOptions segments{.threshold = request.threshold, .min_frames = request.min_frames};
  for (StreamMatch& match : classify_segments(reader, classifier.rig(), classify, segments)) {
    if (match.part == StreamMatch::Part::no_segment) {
      rows.push_back({input,
                      fmt::format("no segment: no run of {} or more frames moves {} or more", segments.min_frames,
                                  request.threshold),
                      ClassifiedInput::Part::no_segment, match.first, match.last, std::nullopt, std::move(match.result)});
      continue;
    }
    rows.push_back({fmt::format("{}[{}..{}]", input, match.first, match.last),
                    fmt::format("segment of frames {}..{}, plateau {}..{}", match.first, match.last, match.plateau.first,
                                match.plateau.last),
                    ClassifiedInput::Part::segment, match.first, match.last,
                    std::array{match.plateau.first, match.plateau.last}, std::move(match.result)});
  }
}

}  // namespace

std::vector<ClassifiedInput> classify_inputs(const ClassifyRequest& request, const FaceRig& rig,
                                             const WarningSink& warnings) {
  // Kinds first: an input that is no stream or table is refused before any work.
  std::vector<const FileKind*> kinds;
  for (const std::string& input : request.inputs) {
    const FileKind& kind = input == "-" ? file_kind_named("fap_stream") : detect_file_kind_of(input);
    const FileFamily family = kind.family;
    if (family == FileFamily::landmarks || family == FileFamily::image || family == FileFamily::video)
      throw InvalidRequest({}, fmt::format("{} is {}: classify takes landmarks as pairs, --pair NEUTRAL {}", input,
                                           kind.description, input));
    if (family != FileFamily::fdt) require_family(kind, FileFamily::stream, input);
    kinds.push_back(&kind);
  }
  if (request.all && request.min_frames == 0) throw InvalidArgument({}, "a segment is at least 1 frame long, not 0");
  const InputClassifier classifier(request, rig);
  std::vector<ClassifiedInput> rows;
  const LandmarkPairOptions pair_options = request.landmarks.pair_options(rig.regions(), warnings);
  for (const auto& [neutral, expressive] : request.pairs) {
    const LandmarkPair pair = fit_landmark_pair(neutral, expressive, pair_options);
    rows.push_back({expressive,
                    fmt::format("{} against {}, layout {}", pair.describe(), neutral, pair.neutral.layout.name),
                    ClassifiedInput::Part::pair, 0, 0, std::nullopt, classifier.classify(pair)});
  }
  for (std::size_t i = 0; i < request.inputs.size(); ++i) {
    const std::string& input = request.inputs[i];
    if (kinds[i]->family == FileFamily::fdt) {
      const Fdt table = read_fdt(input);
      rows.push_back({input, fmt::format("table, fitted on {} points", table.points ? to_string(*table.points) : "all"),
                      ClassifiedInput::Part::table, 0, 0, std::nullopt, classifier.classify(table)});
    } else {
      classify_stream(request, input, classifier, warnings, rows);
    }
  }
  return rows;
}

std::string classification_report(const ClassifiedInput& row, const ClassifyOptions& options) {
  const Classification& r = row.result;
  std::string text;
  if (r.neutral)
    text = fmt::format("{}: neutral (no known point moves {} or more; the largest moves {:.4f}); {}\n", row.input,
                       options.neutral_threshold, r.motion, row.what);
  else if (r.unknown)
    text = fmt::format("{}: unknown (no table explains the motion: {}); {}\n", row.input,
                       options.unknown_above ? fmt::format("the nearest distance is above {}", *options.unknown_above)
                       : r.ranking.empty() || r.ranking.front().limit < 0
                           ? std::string("the nearest table's part of it does not stand out of its noise")
                           : fmt::format("the nearest distance is above its limit {:.4f}, from the table's spread and "
                                         "the input's noise",
                                         r.ranking.front().limit),
                       row.what);
  else if (r.tied() > 1)
    text = fmt::format("{}: tie between {}; {}\n", row.input, r.verdict(), row.what);
  else
    text = fmt::format("{}: {}; {}\n", row.input, r.verdict(), row.what);
  text += fmt::format("  {:<12} {:>8} {:>9} {:>6}\n", "expression", "distance", "intensity", "points");
  for (const ExpressionMatch& match : r.ranking)
    text += fmt::format("  {:<12} {:>8.4f} {:>9.3f} {:>6}\n", match.expression, match.distance, match.intensity, match.points);
  if (!r.neutral && r.ranking.size() > 1) text += fmt::format("  margin to the second: {:.4f}\n", r.margin());
  return text;
}

std::string classification_csv_row(const ClassifiedInput& row) {
  const Classification& r = row.result;
  const ExpressionMatch& best = r.ranking.front();
  // A neutral input has distance 0 and intensity 0; its second is the nearest table.
  const ExpressionMatch* second = r.neutral ? &best : r.ranking.size() > 1 ? &r.ranking[1] : nullptr;
  return fmt::format("{},{},{:.4f},{:.3f},{},{}\n", csv_field(row.input), csv_field(r.verdict()),
                     r.neutral ? 0.0 : best.distance, r.neutral ? 0.0 : best.intensity,
                     second ? csv_field(second->expression) : "", second ? fmt::format("{:.4f}", second->distance) : "");
}

}  // namespace fapkit
