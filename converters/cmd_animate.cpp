// fapkit animate SCRIPT -o OUT.fap [--face FACE] [--fps N] [--library DIR]: a timeline of
// expressions (docs/animation-scripts.md) as a FAP stream, written a frame at a time.
#include <filesystem>
#include <memory>
#include <string>

#include "command.hpp"
#include "counted_stream.hpp"
#include "fapkit/core/output_path.hpp"
#include "number_checks.hpp"
#include "fapkit/expressions/animation_script.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "model_options.hpp"
#include "stream_options.hpp"
#include "library_option.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string script, output, library;
  double fps = AnimationOptions{}.fps;
  ModelOptions model;
  StreamOutputOptions output_format;
};

int run(const Options& options) {
  check_fap_output_path(options.output);
  const AnimationScript script = read_animation_script(options.script);
  const ExpressionLibrary library = expression_library(options.library);
  const FdtToFapConverter converter(options.model.load_rig());
  ScriptAnimator animator(script, library, converter, options.fps);
  FapHeader header;
  header.present = true;
  header.name = options.script == "-" ? "animate" : std::filesystem::path(options.script).stem().string();
  header.fps = options.fps;
  write_counted_stream(animator, options.output, header, options.output_format.write_options());
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("script", options->script, "Animation script (- for stdin)")->required();
  command.add_option("-o,--output", options->output, "Output FAP stream (- for stdout)")->required();
  command.add_option("--fps", options->fps, "Frames per second")->capture_default_str()->check(positive_number());
  add_library_option(command, options->library);
  options->output_format.add_to(command);
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"animate", "Animate a timeline of expressions (an animation script) as a FAP stream", setup};

}  // namespace
}  // namespace fapkit::cli
