// fapkit render INPUT -o OUT.svg [--face FACE] [--frame N | --apex | --plateau] [--labels] [--field]: a
// picture of a face, of an FDT on a face (--field: through its dense field), of one frame of a
// FAP stream on a face, or of a landmark set (one set of a track: --frame N), as SVG.
#include <memory>

#include "command.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/core/output_path.hpp"
#include "fapkit/operations/render_file.hpp"
#include "landmark_options.hpp"
#include "model_options.hpp"
#include "number_checks.hpp"

namespace fapkit::cli {
namespace {

struct RenderCommandOptions {
  std::string input, output;
  ModelOptions model;
  LandmarkOptions landmarks;
  std::optional<std::size_t> frame;
  bool apex = false, plateau = false, labels = false, field = false;
};

int render(const RenderCommandOptions& o) {
  check_output_path(o.output, {".svg"}, "an SVG picture");
  RenderRequest request;
  request.face = o.model.face;
  if (!o.model.regions.empty()) request.regions = o.model.regions;
  request.landmarks = o.landmarks.request();
  request.choice = o.plateau ? FrameChoice::plateau : o.apex ? FrameChoice::apex : FrameChoice::index;
  request.frame = o.frame;
  request.labels = o.labels;
  request.field = o.field;
  write_file_atomic(o.output, render_file_svg(o.input, request, print_warning));
  return 0;
}

Action setup_render(CLI::App& command) {
  auto options = std::make_shared<RenderCommandOptions>();
  command.add_option("INPUT", options->input,
                     "A face file, an FDT (.fdt, .xml, .csv, .txt), a FAP stream (.fap) or a landmark file")
      ->required();
  command.add_option("-o,--output", options->output, "SVG file to write (- = stdout)")->required();
  options->model.add_to(command);
  auto* frame = command.add_option("--frame", options->frame,
                                   "Frame of a FAP stream or set of a landmark track, counted from 0 (default 0)")
                    ->check(whole_number_from(0));
  auto* apex = command.add_flag("--apex", options->apex, "The stream's frame of largest in-plane displacement")->excludes(frame);
  command.add_flag("--plateau", options->plateau, "The per-FAP median of the stream's frames near the apex")
      ->excludes(frame, apex);
  command.add_flag("--labels", options->labels, "Write each feature point's id (each landmark's index) beside it");
  command.add_flag("--field", options->field,
                   "An FDT drawn through its dense field: contours and a grid over the face bend smoothly with it");
  options->landmarks.add_to(command);
  return [options] { return render(*options); };
}

const Registration registration{"render", "Draw a face, an FDT, a FAP frame or a landmark set as SVG", setup_render};

}  // namespace
}  // namespace fapkit::cli
