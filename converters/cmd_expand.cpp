// fapkit expand IN.fap -o OUT.fap [--library DIR] [--face FACE] [--combine add|frame|expression]:
// FAP 2 (expression) records become the library's low-level FAPs; a stream without FAP 2 is
// copied unchanged.
#include <fmt/core.h>

#include <fstream>
#include <memory>
#include <string>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "enum_option.hpp"
#include "stream_options.hpp"
#include "library_option.hpp"
#include "model_options.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/expressions/fap2_expansion.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string input, output, library;
  ExpressionCombine combine = ExpressionCombine::add;
  ModelOptions model;
  StreamOutputOptions output_format;
};

// Byte for byte, through a temporary file and a rename like every output.
void copy_unchanged(const std::string& input, const std::string& output) {
  std::ifstream in(input, std::ios::binary);
  if (!in) throw IoError({input}, "cannot read the stream again to copy it");
  AtomicOutput out(output);
  out.stream() << in.rdbuf();
  out.commit();
}

int run(const Options& options) {
  check_fap_output_path(options.output);
  const ExpressionLibrary library = expression_library(options.library);
  const FdtToFapConverter converter(options.model.load_rig());
  const Fap2Expander expander(library, converter, options.combine);
  FapReader reader(options.input, StreamInputOptions{}.read_options());
  FapWriter writer(options.output, reader.header(), options.output_format.write_options());
  long long expanded = 0, visemes = 0;
  FapFrame frame;
  while (reader.next(frame)) {
    expanded += Fap2Expander::carries_fap2(frame);
    visemes += frame.has(1);
    writer.write(expander.expand(frame, {reader.name(), reader.line()}));
  }
  if (visemes > 0)
    fmt::print(stderr, "fapkit: FAP 1 (viseme) kept in {} frame{}: there is no viseme table to expand it with\n", visemes,
               visemes == 1 ? "" : "s");
  if (expanded == 0 && options.input != "-" && options.output != "-") {
    copy_unchanged(options.input, options.output);  // the writer, never finished, leaves nothing behind
    fmt::print(stderr, "fapkit: no frame carries FAP 2: {} copied unchanged\n", options.input);
    return 0;
  }
  writer.finish();
  fmt::print(stderr, "fapkit: FAP 2 expanded in {} of {} frames\n", expanded, reader.frames_read());
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("input", options->input, "FAP stream (- for stdin)")->required();
  command.add_option("-o,--output", options->output, "Output FAP stream (- for stdout)")->required();
  add_library_option(command, options->library);
  add_enum_option(command, "--combine", options->combine,
                  "Where the frame sets a FAP the expression sets: add them, or let the frame or the expression win");
  options->output_format.add_to(command);
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"expand", "Expand FAP 2 (expression) into low-level FAPs from the expression library", setup};

}  // namespace
}  // namespace fapkit::cli
