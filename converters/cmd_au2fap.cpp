// fapkit au2fap AUS -o OUT.fap [--face FACE] [--fps N]: action-unit intensities per frame
// (OpenFace, py-feat or frame,AU01,... CSV) to a FAP stream, the action-unit tables blended by
// intensity (docs/action-units.md).
#include <fmt/core.h>

#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "number_checks.hpp"
#include "model_options.hpp"
#include "fapkit/expressions/action_unit_blend.hpp"
#include "fapkit/expressions/action_units.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string input, output;
  std::optional<double> fps;
  ModelOptions model;
};

int run(const Options& options) {
  const ActionUnitBlender blender(builtin_action_unit_library(), options.model.load_rig());
  const AuFileReport report = au_file_to_fap(options.input, options.output, blender, {options.fps, print_warning});
  fmt::print(stderr, "{}\n", au_file_summary(report, options.input, options.output));
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("input", options->input, "AU intensities: OpenFace CSV, py-feat CSV or frame,AU01,... CSV")->required();
  command.add_option("-o,--output", options->output, "Output FAP stream (- for stdout)")->required();
  command.add_option("--fps", options->fps, "Frames per second (default: the file's timestamps, else 25)")
      ->check(positive_number());
  options->model.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"au2fap", "Action-unit intensities to a FAP stream through the AU tables", setup};

}  // namespace
}  // namespace fapkit::cli
