// fapkit expressions list [--library DIR]
// fapkit expressions build CORPUS -o DIR [--table-i FILE]
// fapkit expressions build-aus CORPUS -o DIR
// fapkit expressions evaluate CORPUS [--table-i FILE] [--into FILE.md]
// fapkit expressions train --pairs PAIRS.csv | --ckplus DIR -o MODEL_DIR
// fapkit expressions evaluate --pairs PAIRS.csv | --ckplus DIR --leave-one-subject-out [--format markdown|json]
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/expressions/expression_model.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/operations/labelled_pairs_model.hpp"
#include "tools/library_build.hpp"
#include "tools/recognition_evaluation.hpp"
#include "landmark_options.hpp"
#include "library_option.hpp"

namespace fapkit::cli {

namespace {

struct Options {
  std::string library;
  std::string corpus, table_i;  // empty: the library's built-in copy
  std::string output, into;
  // Labelled pairs (train, evaluate --leave-one-subject-out).
  std::string pairs, ckplus, format = "markdown";
  bool leave_one_subject_out = false, nearest_table = false;
  LandmarkOptions landmarks;
};

LabelledPairsRequest pairs_request(const Options& options) {
  LabelledPairsRequest request;
  request.source = options.pairs.empty() ? options.ckplus : options.pairs;
  request.kind = options.pairs.empty() ? LabelledSource::ckplus : LabelledSource::csv;
  request.landmarks = options.landmarks.request();
  request.nearest_table = options.nearest_table;
  return request;
}

int train(const Options& options) {
  for (const std::string& path : write_labelled_model(pairs_request(options), options.output, print_warning).files)
    fmt::print(stderr, "{}\n", path);
  return 0;
}

int evaluate_pairs(const Options& options) {
  const PairEvaluation evaluation = evaluate_labelled_pairs(pairs_request(options), print_warning);
  fmt::print("{}", options.format == "json" ? format_pair_evaluation_json(evaluation)
                                            : format_pair_evaluation_markdown(evaluation));
  return 0;
}

int list(const Options& options) {
  const ExpressionLibrary library = expression_library(options.library);
  fmt::print("{}:\n", library.origin());
  for (const Fdt& table : library.tables()) {
    fmt::print("  {:<10} {} source{}, fitted on {} points{}\n", table.expression, table.subjects.value_or(1),
               table.subjects.value_or(1) == 1 ? "" : "s", table.points ? to_string(*table.points) : "unstated",
               table.std_dev ? ", with std" : "");
    for (const FdtSource& source : table.sources)
      fmt::print("      {} ({}{}{})\n", source.id, source.kind, source.licence.empty() ? "" : "; ", source.licence);
  }
  return 0;
}

std::vector<LibrarySample> samples(const Options& options, const FaceRig& rig) {
  return load_library_samples({options.corpus, options.table_i}, rig, print_warning);
}

int write_tables(const Options& options, const std::vector<Fdt>& tables) {
  prepare_output_folder(options.output);
  for (const LibraryFile& file : library_files(tables)) {
    write_file_atomic((std::filesystem::path(options.output) / file.name).string(), file.text);
    fmt::print(stderr, "{}/{}\n", options.output, file.name);
  }
  return 0;
}

int build(const Options& options) {
  check_output_folder_target(options.output);
  const FaceRig& rig = default_rig();
  return write_tables(options, build_library_tables(samples(options, rig), rig));
}

int build_aus(const Options& options) {
  check_output_folder_target(options.output);
  const FaceRig& rig = default_rig();
  return write_tables(options, build_action_unit_tables(load_action_unit_samples({options.corpus, {}}, rig, print_warning), rig));
}

int evaluate(const Options& options) {
  if (options.leave_one_subject_out) return evaluate_pairs(options);
  const FaceRig& rig = default_rig();
  const std::vector<LibrarySample> sources = samples(options, rig);
  const RecognitionEvaluation chosen = evaluate_recognition(sources, rig);
  const RecognitionEvaluation per_point = evaluate_recognition(sources, rig, {.weights = PointWeights::per_point});
  const std::string section = format_recognition_evaluation(chosen, &per_point);
  if (options.into.empty()) {
    fmt::print("{}", section);
    return 0;
  }
  write_file_atomic(options.into, with_generated_section(read_file(options.into), section, options.into));
  return 0;
}

Action setup(CLI::App& command) {
  command.require_subcommand(1);
  auto options = std::make_shared<Options>();

  CLI::App* list_command = command.add_subcommand("list", "The tables of an expression library and their sources");
  add_library_option(*list_command, options->library);

  const auto add_sources = [&](CLI::App* sub) {
    return sub->add_option("CORPUS", options->corpus, "The corpus folder holding xface/ and greta/");
  };
  const auto add_table_i = [&](CLI::App* sub) {
    sub->add_option("--table-i", options->table_i, "Table I of the paper (default: samples/smile.fdt, built in)");
  };
  // --pairs or --ckplus, one of them.
  const auto add_labelled = [&](CLI::App* sub) {
    auto* pairs = sub->add_option("--pairs", options->pairs,
                                  "A CSV of labelled pairs: subject,neutral,expressive,label (paths relative to it)");
    auto* ckplus = sub->add_option("--ckplus", options->ckplus,
                                   "A CK+ distribution folder (Landmarks/, Emotion/): first frame neutral, last the apex");
    pairs->excludes(ckplus);
    options->landmarks.add_to(*sub);
    return std::pair{pairs, ckplus};
  };
  CLI::App* build_command = command.add_subcommand("build", "Build the expression library from its sources");
  add_sources(build_command)->required();
  add_table_i(build_command);
  build_command->add_option("-o,--output", options->output, "Folder for the .fdt files")->required();

  CLI::App* build_aus_command =
      command.add_subcommand("build-aus", "Build the action-unit library (specs/aus) from its sources");
  build_aus_command->add_option("CORPUS", options->corpus, "The corpus folder holding greta/")->required();
  build_aus_command->add_option("-o,--output", options->output, "Folder for the .fdt files")->required();

  CLI::App* evaluate_command =
      command.add_subcommand("evaluate",
                             "Leave-one-source-out recognition over the library's sources, or leave-one-subject-out over "
                             "labelled pairs");
  auto* corpus = add_sources(evaluate_command);
  corpus->description("The corpus folder holding xface/ and greta/ (the leave-one-source-out evaluation; required "
                      "without --pairs or --ckplus)");
  add_table_i(evaluate_command);
  const auto [evaluate_pairs_option, evaluate_ckplus] = add_labelled(evaluate_command);
  auto* loso = evaluate_command->add_flag("--leave-one-subject-out", options->leave_one_subject_out,
                                          "Over --pairs or --ckplus: each subject classified by tables trained on the "
                                          "others (implied by --pairs and --ckplus)");
  evaluate_command->add_flag("--nearest-table", options->nearest_table,
                             "Name each pair by the nearest table alone, not by the model's discriminant");
  evaluate_command->add_option("--format", options->format, "markdown or json (--leave-one-subject-out)")
      ->capture_default_str()
      ->check(CLI::IsMember({"markdown", "json"}));
  corpus->excludes(loso);
  corpus->excludes(evaluate_pairs_option);
  corpus->excludes(evaluate_ckplus);
  // Labelled pairs are evaluated leave-one-subject-out whether or not the flag says so.
  evaluate_command->callback([=, pairs_option = evaluate_pairs_option, ckplus_option = evaluate_ckplus] {
    const bool labelled = pairs_option->count() + ckplus_option->count() > 0;
    if (loso->count() > 0 && !labelled) throw CLI::RequiredError("--pairs or --ckplus");
    if (!labelled && corpus->count() == 0) throw CLI::RequiredError("CORPUS (or --pairs or --ckplus)");
    options->leave_one_subject_out = labelled;
  });

  CLI::App* train_command =
      command.add_subcommand("train", "Tables trained on labelled landmark pairs: one mean +- std table per label");
  const auto [train_pairs, train_ckplus] = add_labelled(train_command);
  train_command->add_option("-o,--output", options->output, "The model folder: one .fdt per label")->required();
  train_command->callback([pairs_option = train_pairs, ckplus_option = train_ckplus] {
    if (pairs_option->count() + ckplus_option->count() == 0) throw CLI::RequiredError("--pairs or --ckplus");
  });
  evaluate_command->add_option("--into", options->into,
                               "Replace the generated section of this Markdown file instead of printing");

  return [=]() -> int {
    if (list_command->parsed()) return list(*options);
    if (build_command->parsed()) return build(*options);
    if (build_aus_command->parsed()) return build_aus(*options);
    if (train_command->parsed()) return train(*options);
    return evaluate(*options);
  };
}

const Registration registration{"expressions", "The expression library: list, build, build-aus, train, evaluate", setup};

}  // namespace

}  // namespace fapkit::cli
