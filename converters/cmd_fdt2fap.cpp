// fapkit fdt2fap IN.fdt -o OUT.fap: an animation of a Facial Deformation Table on a face.
#include "command.hpp"
#include "stream_options.hpp"
#include "model_options.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/streams/fap_writer.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string input, output;
  AnimationOptions animation;
  ModelOptions model;
  StreamOutputOptions output_format;
};

int run(const Options& options) {
  Fdt table = read_fdt(options.input);
  FapStream stream = animate_fdt(table, FdtToFapConverter(options.model.load_rig()), options.animation);
  write_fap_file(options.output, stream, options.output_format.write_options());
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  auto& animation = options->animation;
  command.add_option("input", options->input, "Facial Deformation Table (.fdt, .csv, .txt)")->required();
  command.add_option("-o,--output", options->output, "Output FAP stream (- for stdout)")->required();
  command.add_option("--fps", animation.fps, "Frames per second")->capture_default_str()->check(CLI::PositiveNumber);
  command.add_option("--onset", animation.onset, "Seconds from neutral to the apex")->capture_default_str()->check(CLI::NonNegativeNumber);
  command.add_option("--hold", animation.hold, "Seconds at the apex")->capture_default_str()->check(CLI::NonNegativeNumber);
  command.add_option("--offset", animation.offset, "Seconds back to neutral")->capture_default_str()->check(CLI::NonNegativeNumber);
  command.add_option("--intensity", animation.intensity, "Blend toward neutral: 0 none, 1 the table")->capture_default_str();
  options->output_format.add_to(command);
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"fdt2fap", "Animate a Facial Deformation Table as a FAP stream", setup};

}  // namespace
}  // namespace fapkit::cli
