// fapkit fap2fdt IN.fap|FOLDER... -o OUT.fdt: FAP frames to Facial Deformation Tables. Several
// streams (a folder: every *.fap below it) are read and converted in parallel; when any fails,
// the others are still reported and no table is written.
#include <fmt/core.h>

#include <optional>

#include "batch_run.hpp"
#include "command.hpp"
#include "number_checks.hpp"
#include "stream_options.hpp"
#include "enum_option.hpp"
#include "fit_options.hpp"
#include "frame_options.hpp"
#include "model_options.hpp"
#include "fapkit/conversion/stream_to_fdt_sequence.hpp"
#include "fapkit/model/expression_name.hpp"
#include "fapkit/model/fdt_sequence.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::vector<std::string> inputs;
  std::string output;
  FrameOptions which;
  FitCommandOptions fit;
  bool all = false, quiet = false;
  std::optional<FdtSequenceFormat> sequence_format;  // --all
  std::optional<int> decimals;
  std::string expression;
  ModelOptions model;
  unsigned jobs = 0;
};

// The expression's name: --expression, else the first input's name; standard input has none,
// so the stream's own name (its header's) stands for it.
std::string default_expression(const Options& options, const FapHeader& first_header) {
  if (!options.expression.empty()) return options.expression;
  if (options.inputs.front() == "-") {
    if (first_header.name.empty()) throw UsageError("a stream on standard input has no name: give --expression");
    return expression_from_file(first_header.name);
  }
  return expression_from_file(options.inputs.front());
}

// Every frame of one stream as an FDT sequence (fdt_sequence.hpp), in constant memory, fitted
// and formatted on --jobs threads.
int convert_all(const Options& options, const std::vector<std::string>& inputs, const FaceRig& rig) {
  if (inputs.size() != 1) throw InvalidArgument({}, "--all takes one input stream");
  FapReader reader(inputs.front(), StreamInputOptions{}.read_options());
  FdtSequenceOptions sequence;
  sequence.format = options.sequence_format.value_or(fdt_sequence_format_for_path(options.output));
  sequence.decimals = options.decimals;
  FdtSequenceWriter writer(options.output, sequence);
  convert_stream_to_sequence(reader, rig, writer, {.convert = options.fit.convert_options(), .threads = options.jobs});
  writer.finish();
  return 0;
}

int run(const Options& options) {
  const FaceRig rig = options.model.load_rig();
  const std::vector<std::string> inputs = fap_inputs(options.inputs);
  if (options.all) return convert_all(options, inputs, rig);
  check_fdt_output_path(options.output);

  // One converter per worker thread, made on first use: a converter is not thread-safe.
  std::vector<std::optional<FapToFdtConverter>> converters(batch_workers(options.jobs, inputs.size()));
  std::vector<Fdt> tables(inputs.size());
  auto convert_one = [&](std::size_t item, FileOutput& output, unsigned worker) {
    if (!converters[worker]) converters[worker].emplace(rig, options.fit.convert_options());
    const FapToFdtConverter& converter = *converters[worker];
    FapReader reader(inputs[item], StreamInputOptions{}.read_options(output.warning_sink()));
    const ChosenFrame chosen = choose_frame(reader, converter, options.which.choice(), options.which.index());
    FrameFdt fdt = converter.convert(chosen.frame);
    if (!options.quiet) output.err += fit_report(inputs[item], options.which.describe(chosen), fdt);
    fdt.table.expression = default_expression(options, reader.header());
    tables[item] = std::move(fdt.table);
  };
  std::size_t failed = count_failed(run_files(inputs, convert_one, options.jobs));
  if (failed > 0) {
    if (inputs.size() > 1)
      fmt::print(stderr, "{}{} of {} inputs failed; {} not written\n", error_prefix, failed, inputs.size(), options.output);
    return 1;
  }
  Fdt result = tables.size() == 1 ? tables.front() : mean_fdt(tables);
  write_fdt(result, options.output);
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("inputs", options->inputs, "FAP streams or folders of them (several: the mean and std table)")
      ->required();
  command.add_option("-o,--output", options->output, "Output table (.fdt, .csv, .txt; - for stdout)")->required();
  auto* all = command.add_flag("--all", options->all, "Every frame: a CSV of frame,region,a1..b6 rows, or .npy (fitted on --jobs threads)");
  for (CLI::Option* choice : options->which.add_to(command)) all->excludes(choice);
  add_enum_option(command, "--format", options->sequence_format, "--all: the sequence's format (default: npy for -o *.npy)")
      ->needs(all);
  command.add_option("--decimals", options->decimals, "--all, csv: fixed decimals, not the shortest exact form")
      ->check(whole_number_in(0, max_fdt_decimals))
      ->needs(all);
  command.add_option("--expression", options->expression, "Expression name (default: the first input's name)");
  command.add_flag("-q,--quiet", options->quiet, "No fit report on stderr");
  options->model.add_to(command);
  options->fit.add_to(command);
  add_jobs_option(command, options->jobs);
  return [options] { return run(*options); };
}

const Registration registration{"fap2fdt", "Convert FAP streams to a Facial Deformation Table", setup};

}  // namespace
}  // namespace fapkit::cli
