// fapkit fdt2fap IN.fdt -o OUT.fap: an animation of a Facial Deformation Table on a face.
#include <memory>

#include "command.hpp"
#include "progress.hpp"
#include "fapkit/core/output_path.hpp"
#include "number_checks.hpp"
#include "stream_options.hpp"
#include "model_options.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string input, output;
  AnimationOptions animation;
  ModelOptions model;
  StreamOutputOptions output_format;
};

int run(const Options& options) {
  check_fap_output_path(options.output);
  const FaceRig rig = options.model.load_rig();
  std::unique_ptr<ProgressBar> bar;
  animate_fdt_file(options.input, options.output, rig, options.animation, options.output_format.write_options(),
                   [&](std::size_t done, std::size_t total) {
                     if (!bar) bar = std::make_unique<ProgressBar>(total, "frames");
                     bar->show(done);
                   });
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  auto& animation = options->animation;
  command.add_option("input", options->input, "Facial Deformation Table (.fdt, .csv, .txt)")->required();
  command.add_option("-o,--output", options->output, "Output FAP stream (- for stdout)")->required();
  command.add_option("--fps", animation.fps, "Frames per second")->capture_default_str()->check(positive_number());
  command.add_option("--onset", animation.onset, "Seconds from neutral to the apex")->capture_default_str()->check(non_negative_number());
  command.add_option("--hold", animation.hold, "Seconds at the apex")->capture_default_str()->check(non_negative_number());
  command.add_option("--offset", animation.offset, "Seconds back to neutral")->capture_default_str()->check(non_negative_number());
  command.add_option("--intensity", animation.intensity, "How much of the table: 0 neutral, 1 the table as it is, above 1 exaggerated (below 0 refused)")
      ->capture_default_str()
      ->check(number());
  options->output_format.add_to(command);
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"fdt2fap", "Animate a Facial Deformation Table as a FAP stream", setup};

}  // namespace
}  // namespace fapkit::cli
