// fapkit classify INPUT... [--pair NEUTRAL EXPRESSIVE]... [--library DIR | --model DIR]
// [--format table|csv] [--face FACE] [--all] [--by expressions|aus] [--unknown-above X]: which
// expression of the library a FAP stream (its plateau, or each segment with --all), an FDT or a
// landmark pair (the subject's own neutral deformed by each table; a model's discriminant) shows;
// --by aus: which emotion prototype (EMFACS, CK+'s criteria where they differ) its estimated
// action units show (au_emotions.hpp).
#include <fmt/core.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "enum_option.hpp"
#include "fapkit/operations/classify_inputs.hpp"
#include "landmark_options.hpp"
#include "model_options.hpp"
#include "number_checks.hpp"
#include "stream_options.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  ClassifyRequest request;
  LandmarkOptions landmarks;
  StreamInputOptions stream;
  std::string format = "table";
  ModelOptions model;
};

int run(Options options) {
  ClassifyRequest& request = options.request;
  request.unmasked = options.stream.unmasked;
  request.landmarks = options.landmarks.request();
  const std::vector<ClassifiedInput> rows = classify_inputs(request, options.model.load_rig(), print_warning);
  if (options.format == "csv") fmt::print("{}", classification_csv_header);
  for (const ClassifiedInput& row : rows)
    fmt::print("{}", options.format == "csv" ? classification_csv_row(row)
                                             : classification_report(row, request.classify_options()));
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  auto* inputs = command.add_option("inputs", options->request.inputs, "FAP streams (their plateau) or FDTs");
  auto* pairs = command.add_option("--pair", options->request.pairs,
                                   "A landmark pair: NEUTRAL EXPRESSIVE files (a sequence given twice: a frame of the rest "
                                   "it opens with, and its apex); repeatable");
  options->landmarks.add_to(command);
  auto* library = command.add_option("--library", options->request.library,
                                     "A folder of .fdt expression tables (default: the built-in library)");
  command.add_option("--model", options->request.model,
                     "A model folder that `fapkit expressions train` wrote: its discriminant ranks pairs, tables and streams; "
                     "its tables give the intensities")
      ->excludes(library);
  add_enum_option(command, "--by", options->request.by,
                  "expressions: the library's tables; aus: emotion prototypes (EMFACS, CK+'s criteria where they differ) "
                  "over estimated action units (not with --library or --model)");
  command.callback([inputs, pairs] {
    if (inputs->count() == 0 && pairs->count() == 0) throw CLI::RequiredError("INPUT or --pair");
  });
  command.add_option("--format", options->format, "table or csv")
      ->capture_default_str()
      ->check(CLI::IsMember({"table", "csv"}));
  add_enum_option(command, "--weights", options->request.weights,
                  "How the points count: per_region (every region once) or per_point");
  command.add_flag("--all", options->request.all, "Each segment of a stream (a run of frames that move), not only its plateau");
  options->stream.add_unmasked_option(command, "How to read FAPs a frame does not set (default: unknown, left out)");
  command.add_option("--threshold", options->request.threshold,
                     "Neutral below this motion (normalised units; also what starts a segment)")
      ->capture_default_str()
      ->check(positive_number());
  command.add_option("--unknown-above", options->request.unknown_above,
                     "Unknown when the nearest distance is above this (the share of the motion left unexplained) for "
                     "every table (default: each table's own limit, from its sources' spread and the input's noise)")
      ->check(positive_number());
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"classify", "Which expression of the library a stream or a table shows", setup};

}  // namespace
}  // namespace fapkit::cli
