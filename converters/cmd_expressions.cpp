// fapkit expressions list [--library DIR]
// fapkit expressions build CORPUS -o DIR [--table-i FILE]
// fapkit expressions build-aus CORPUS -o DIR
// fapkit expressions evaluate CORPUS [--table-i FILE] [--into FILE.md]
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

#include "command.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/library_build.hpp"
#include "fapkit/expressions/recognition_evaluation.hpp"
#include "model_options.hpp"

namespace fapkit::cli {

namespace {

struct Options {
  std::string library;
  std::string corpus, table_i = "samples/smile.fdt";
  std::string output, into;
};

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
  std::filesystem::create_directories(options.output);
  for (const LibraryFile& file : library_files(tables)) {
    write_file_atomic((std::filesystem::path(options.output) / file.name).string(), file.text);
    fmt::print(stderr, "{}/{}\n", options.output, file.name);
  }
  return 0;
}

int build(const Options& options) {
  const FaceRig& rig = default_rig();
  return write_tables(options, build_library_tables(samples(options, rig), rig));
}

int build_aus(const Options& options) {
  const FaceRig& rig = default_rig();
  return write_tables(options, build_action_unit_tables(load_action_unit_samples({options.corpus, {}}, rig, print_warning), rig));
}

int evaluate(const Options& options) {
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
    sub->add_option("CORPUS", options->corpus, "The corpus folder holding xface/ and greta/")->required();
    sub->add_option("--table-i", options->table_i, "Table I of the paper")->capture_default_str();
  };
  CLI::App* build_command = command.add_subcommand("build", "Build the expression library from its sources");
  add_sources(build_command);
  build_command->add_option("-o,--output", options->output, "Folder for the .fdt files")->required();

  CLI::App* build_aus_command =
      command.add_subcommand("build-aus", "Build the action-unit library (specs/aus) from its sources");
  build_aus_command->add_option("CORPUS", options->corpus, "The corpus folder holding greta/")->required();
  build_aus_command->add_option("-o,--output", options->output, "Folder for the .fdt files")->required();

  CLI::App* evaluate_command =
      command.add_subcommand("evaluate", "Leave-one-source-out recognition over the library's sources (Markdown)");
  add_sources(evaluate_command);
  evaluate_command->add_option("--into", options->into,
                               "Replace the generated section of this Markdown file instead of printing");

  return [=]() -> int {
    if (list_command->parsed()) return list(*options);
    if (build_command->parsed()) return build(*options);
    if (build_aus_command->parsed()) return build_aus(*options);
    return evaluate(*options);
  };
}

const Registration registration{"expressions", "The expression library: list, build, build-aus, evaluate", setup};

}  // namespace

}  // namespace fapkit::cli
