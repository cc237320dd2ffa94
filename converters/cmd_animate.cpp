// fapkit animate SCRIPT -o OUT.fap [--face FACE] [--fps N] [--library DIR]: a timeline of
// expressions (docs/animation-scripts.md) as a FAP stream, written a frame at a time.
#include <filesystem>
#include <memory>
#include <string>

#include "command.hpp"
#include "fapkit/expressions/animation_script.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "model_options.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string script, output, library, dialect = "mpeg4";
  double fps = AnimationOptions{}.fps;
  ModelOptions model;
};

int run(const Options& options) {
  const AnimationScript script = read_animation_script(options.script);
  const ExpressionLibrary library = expression_library(options.library);
  const FdtToFapConverter converter(options.model.load_rig());
  ScriptAnimator animator(script, library, converter, options.fps);
  FapHeader header;
  header.present = true;
  header.name = options.script == "-" ? "animate" : std::filesystem::path(options.script).stem().string();
  header.fps = options.fps;
  WriteOptions write;
  write.dialect = parse_output_dialect(options.dialect);
  write.warnings = print_warning;
  FapWriter writer(options.output, header, write);
  FapFrame frame;
  while (animator.next(frame)) writer.write(frame);
  writer.finish();
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("script", options->script, "Animation script (- for stdin)")->required();
  command.add_option("-o,--output", options->output, "Output FAP stream (- for stdout)")->required();
  command.add_option("--fps", options->fps, "Frames per second")->capture_default_str()->check(CLI::PositiveNumber);
  add_library_option(command, options->library);
  command.add_option("--dialect", options->dialect, "mpeg4 or greta")->capture_default_str()->check(CLI::IsMember({"mpeg4", "greta"}));
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"animate", "Animate a timeline of expressions (an animation script) as a FAP stream", setup};

}  // namespace
}  // namespace fapkit::cli
