// fapkit fap2fdt IN.fap|FOLDER... -o OUT.fdt: FAP frames to Facial Deformation Tables
// (operations/streams_to_fdt.hpp). Several streams (a folder: every *.fap below it) are read and
// converted in parallel; when any fails, the others are still reported and no table is written.
#include <fmt/core.h>

#include <memory>
#include <optional>

#include "advice.hpp"
#include "batch_run.hpp"
#include "command.hpp"
#include "number_checks.hpp"
#include "stream_options.hpp"
#include "enum_option.hpp"
#include "fit_options.hpp"
#include "frame_options.hpp"
#include "model_options.hpp"
#include "progress.hpp"
#include "fapkit/conversion/stream_to_fdt_sequence.hpp"
#include "fapkit/operations/streams_to_fdt.hpp"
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
  if (options.all) return convert_all(options, fap_stream_paths(options.inputs), rig);
  check_fdt_output_path(options.output);
  StreamsToFdtRequest request{.inputs = options.inputs,
                              .choice = options.which.choice(),
                              .index = options.which.index(),
                              .convert = options.fit.convert_options(),
                              .expression = options.expression,
                              .jobs = options.jobs};
  std::unique_ptr<ProgressBar> bar;
  StreamsToFdtProgress progress;
  progress.completed = [&](const StreamFit& fit) {
    if (bar) bar->clear();
    for (const Warning& warning : fit.warnings) fmt::print(stderr, "{}\n", warning_text(warning));
    if (fit.error) {
      try {
        std::rethrow_exception(fit.error);
      } catch (const std::exception& error) {
        fmt::print(stderr, "{}{}\n", error_prefix, error_text(error));
      }
    } else if (!options.quiet) {
      fmt::print(stderr, "{}", fit_report(fit.input, options.which.describe(fit.chosen), fit.fdt));
    }
  };
  progress.progress = [&](std::size_t done, std::size_t total) {
    if (!bar) bar = std::make_unique<ProgressBar>(total);
    bar->show(done);
  };
  const StreamsToFdtResult result = streams_to_fdt(rig, request, progress);
  bar.reset();
  if (result.failed > 0) {
    if (result.fits.size() > 1)
      fmt::print(stderr, "{}{} of {} inputs failed; {} not written\n", error_prefix, result.failed, result.fits.size(),
                 options.output);
    return 1;
  }
  write_fdt(*result.table, options.output);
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
