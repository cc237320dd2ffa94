// fapkit classify INPUT... [--pair NEUTRAL EXPRESSIVE]... [--library DIR | --model DIR]
// [--format table|csv] [--face FACE] [--all] [--by expressions|aus] [--unknown-above X]: which
// expression of the library a FAP stream (its plateau, or each segment with --all), an FDT or a
// landmark pair (the subject's own neutral deformed by each table; a model's discriminant) shows;
// --by aus: which emotion prototype (EMFACS, CK+'s criteria where they differ) its estimated
// action units show (au_emotions.hpp).
#include <fmt/core.h>

#include <array>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "fapkit/core/csv_field.hpp"
#include "number_checks.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "stream_options.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/expressions/au_emotions.hpp"
#include "fapkit/expressions/expression_model.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "landmark_options.hpp"
#include "model_options.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::vector<std::string> inputs;
  std::vector<std::array<std::string, 2>> pairs;
  LandmarkOptions landmarks;
  std::string library, model_folder, format = "table", by = "expressions";
  StreamInputOptions stream;
  bool all = false;
  double threshold = ClassifyOptions{}.neutral_threshold;
  std::optional<double> unknown_above;
  ModelOptions model;
};

struct Row {
  std::string input, what;  // what: which frames or table
  Classification result;
};

// The two ways to classify: the library's tables, or emotion prototypes over estimated AUs.
struct Classifier {
  FaceRig rig;
  std::optional<ExpressionClassifier> tables;
  std::optional<ActionUnitEmotionClassifier> units;
  // A model with a discriminant ranks tables and streams' frames by it (rank_by_discriminant).
  const ExpressionModel* model = nullptr;
  std::optional<FapToFdtConverter> to_table;

  Classification classify(const FapFrame& frame) const {
    if (units) return units->classify(frame);
    if (!discriminates()) return tables->classify(frame);
    return classify(to_table->convert(frame).table);
  }
  Classification classify(const Fdt& table) const {
    if (units) return units->classify(table);
    if (!discriminates()) return tables->classify(table);
    return rank_by_discriminant(*model, table, builtin_layout(model->discriminant->layout), tables->classify(table),
                                tables->options());
  }
  bool discriminates() const { return model && model->discriminant; }
};

void print_table(const Row& row, const ClassifyOptions& options) {
  const Classification& r = row.result;
  if (r.neutral)
    fmt::print("{}: neutral (no known point moves {} or more; the largest moves {:.4f}); {}\n", row.input,
               options.neutral_threshold, r.motion, row.what);
  else if (r.unknown)
    fmt::print("{}: unknown (no table explains the motion: {}); {}\n", row.input,
               options.unknown_above ? fmt::format("the nearest distance is above {}", *options.unknown_above)
               : r.ranking.empty() || r.ranking.front().limit < 0
                   ? std::string("the nearest table's part of it does not stand out of its noise")
                   : fmt::format("the nearest distance is above its limit {:.4f}, from the table's spread and the "
                                 "input's noise",
                                 r.ranking.front().limit),
               row.what);
  else if (r.tied() > 1)
    fmt::print("{}: tie between {}; {}\n", row.input, r.verdict(), row.what);
  else
    fmt::print("{}: {}; {}\n", row.input, r.verdict(), row.what);
  fmt::print("  {:<12} {:>8} {:>9} {:>6}\n", "expression", "distance", "intensity", "points");
  for (const ExpressionMatch& match : r.ranking)
    fmt::print("  {:<12} {:>8.4f} {:>9.3f} {:>6}\n", match.expression, match.distance, match.intensity, match.points);
  if (!r.neutral && r.ranking.size() > 1) fmt::print("  margin to the second: {:.4f}\n", r.margin());
}

void print_csv(const Row& row) {
  const Classification& r = row.result;
  const ExpressionMatch& best = r.ranking.front();
  // A neutral input has distance 0 and intensity 0; its second is the nearest table.
  const ExpressionMatch* second = r.neutral ? &best : r.ranking.size() > 1 ? &r.ranking[1] : nullptr;
  fmt::print("{},{},{:.4f},{:.3f},{},{}\n", csv_field(row.input), csv_field(r.verdict()), r.neutral ? 0.0 : best.distance,
             r.neutral ? 0.0 : best.intensity, second ? csv_field(second->expression) : "",
             second ? fmt::format("{:.4f}", second->distance) : "");
}

void classify_stream(const Options& options, const std::string& input, const Classifier& classifier,
                     std::vector<Row>& rows) {
  const FrameClassifier classify = [&](const FapFrame& frame) { return classifier.classify(frame); };
  FapReader reader(input, options.stream.read_options());
  if (!options.all) {
    StreamMatch match = classify_plateau(reader, classifier.rig, classify);
    rows.push_back({input,
                    fmt::format("plateau median of frames {}..{} around the apex, frame {}", match.first, match.last,
                                match.apex_number),
                    std::move(match.result)});
    return;
  }
  const SegmentOptions segments{.threshold = options.threshold};
  for (StreamMatch& match : classify_segments(reader, classifier.rig, classify, segments)) {
    if (match.part == StreamMatch::Part::no_segment) {
      rows.push_back({input,
                      fmt::format("no segment: no run of {} or more frames moves {} or more", segments.min_frames,
                                  options.threshold),
                      std::move(match.result)});
      continue;
    }
    rows.push_back({fmt::format("{}[{}..{}]", input, match.first, match.last),
                    fmt::format("segment of frames {}..{}, plateau {}..{}", match.first, match.last,
                                match.plateau.first, match.plateau.last),
                    std::move(match.result)});
  }
}

int run(const Options& options) {
  const FaceRig rig = options.model.load_rig();
  const ClassifyOptions classify_options{
      .weights = PointWeights::per_region, .neutral_threshold = options.threshold, .unknown_above = options.unknown_above};
  Classifier classifier{rig, {}, {}, nullptr, {}};
  std::optional<ExpressionModel> model;
  if (!options.model_folder.empty()) model = load_expression_model(options.model_folder);
  const ExpressionLibrary library = model ? model->tables : expression_library(options.library);
  if (options.by == "aus") classifier.units.emplace(builtin_action_unit_library(), rig, classify_options);
  else classifier.tables.emplace(library, rig, classify_options);
  if (model && model->discriminant && !classifier.units) {
    classifier.model = &*model;
    classifier.to_table.emplace(rig);
  }
  std::optional<ExpressionModelClassifier> pairs;
  if (!classifier.units && !options.pairs.empty())
    pairs.emplace(model ? *model : ExpressionModel{library, {}},
                  PairClassifyOptions{classify_options, options.landmarks.fit().pupils}, options.landmarks.fit());
  if (options.format == "csv") fmt::print("input,expression,distance,intensity,second,second_distance\n");
  for (const auto& [neutral, expressive] : options.pairs) {
    const LandmarkPair pair = fit_landmark_pair(neutral, expressive, {options.landmarks.input(rig.regions()), options.landmarks.fit(), {}});
    Classification result;
    if (classifier.units) {
      // Action units read from the pair's landmarks directly.
      result = classifier.units->classify(pair.neutral.frame, pair.expressive.frame, pair.neutral.layout);
    } else {
      // The follow-up's procedure: the subject's own neutral deformed by each table (and a
      // model's discriminant over the pair's table).
      result = pairs->classify(pair.neutral.frame, pair.expressive.frame, pair.neutral.layout);
    }
    const Row row{expressive, fmt::format("{} against {}, layout {}", pair.describe(), neutral, pair.neutral.layout.name),
                  result};
    options.format == "csv" ? print_csv(row) : print_table(row, classify_options);
  }
  for (const std::string& input : options.inputs) {
    std::vector<Row> rows;
    const FileKind& kind = input == "-" ? file_kind_named("fap_stream") : detect_file_kind_of(input);
    if (kind.family == FileFamily::fdt) {
      const Fdt table = read_fdt(input);
      rows.push_back({input, fmt::format("table, fitted on {} points", table.points ? to_string(*table.points) : "all"),
                      classifier.classify(table)});
    } else {
      // Landmarks alone show no motion: they are classified against their own neutral.
      const FileFamily family = kind.family;
      if (family == FileFamily::landmarks || family == FileFamily::image || family == FileFamily::video)
        throw UsageError(fmt::format("{} is {}: classify takes landmarks as pairs, --pair NEUTRAL {}", input,
                                     kind.description, input));
      require_family(kind, FileFamily::stream, input);
      classify_stream(options, input, classifier, rows);
    }
    for (const Row& row : rows) options.format == "csv" ? print_csv(row) : print_table(row, classify_options);
  }
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  auto* inputs = command.add_option("inputs", options->inputs, "FAP streams (their plateau) or FDTs");
  auto* pairs = command.add_option("--pair", options->pairs,
                                   "A landmark pair: NEUTRAL EXPRESSIVE files (a sequence given twice: a frame of the rest "
                                   "it opens with, and its apex); repeatable");
  options->landmarks.add_to(command);
  auto* library = command.add_option("--library", options->library,
                                     "A folder of .fdt expression tables (default: the built-in library)");
  auto* model = command.add_option("--model", options->model_folder,
                     "A model folder that `fapkit expressions train` wrote: its discriminant ranks pairs, tables and streams; "
                     "its tables give the intensities")
      ->excludes(library);
  command.add_option("--by", options->by,
                     "expressions: the library's tables; aus: emotion prototypes (EMFACS, CK+'s criteria where they differ) "
                     "over estimated action units (not with --library or --model)")
      ->capture_default_str()
      ->check(CLI::IsMember({"expressions", "aus"}));
  command.callback([options, inputs, pairs, library, model] {
    if (inputs->count() == 0 && pairs->count() == 0) throw CLI::RequiredError("INPUT or --pair");
    if (options->by == "aus" && (library->count() > 0 || model->count() > 0))
      throw CLI::ValidationError(library->count() > 0 ? "--library" : "--model",
                                 "--by aus reads action units against fixed prototypes: it takes no library or model");
  });
  command.add_option("--format", options->format, "table or csv")
      ->capture_default_str()
      ->check(CLI::IsMember({"table", "csv"}));
  command.add_flag("--all", options->all, "Each segment of a stream (a run of frames that move), not only its plateau");
  options->stream.add_unmasked_option(command, "How to read FAPs a frame does not set (default: unknown, left out)");
  command.add_option("--threshold", options->threshold,
                     "Neutral below this motion (normalised units; also what starts a segment)")
      ->capture_default_str()
      ->check(positive_number());
  command.add_option("--unknown-above", options->unknown_above,
                     "Unknown when the nearest distance is above this (the share of the motion left unexplained) for "
                     "every table (default: each table's own limit, from its sources' spread and the input's noise)")
      ->check(positive_number());
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"classify", "Which expression of the library a stream or a table shows", setup};

}  // namespace
}  // namespace fapkit::cli
