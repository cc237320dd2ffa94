// fapkit render INPUT [-o OUT.svg] [--face FACE] [--frame N | --apex] [--labels]: a picture
// of a face, of an FDT on a face, or of one frame of a FAP stream on a face, as SVG.
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "command.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/pictures/render.hpp"
#include "model_options.hpp"

namespace fapkit::cli {
namespace {

namespace fs = std::filesystem;

struct RenderCommandOptions {
  std::string input, output;
  ModelOptions model;
  std::optional<std::size_t> frame;
  bool apex = false, labels = false;
};

int render(const RenderCommandOptions& o) {
  const FileKind kind = o.input == default_face_path ? FileKind::face_xml : detect_file_kind_of(o.input);
  const FileFamily family = file_kind_info(kind).family;
  Legend legend{fs::path(o.input).filename().string(), {}, {}, {}};
  Scene scene;
  if (family == FileFamily::stream || family == FileFamily::fdt) {
    const FaceRig rig = o.model.load_rig();
    legend.face = o.model.describe_face(rig.face());
    if (family == FileFamily::fdt) {
      const Fdt table = read_fdt(o.input);
      legend.expression = table.expression;
      scene = fdt_scene(rig, table);
    } else {
      FapReader reader(o.input, {print_warning, default_unmasked_policy});
      const ChosenFrame chosen = choose_frame(reader, FapToFdtConverter(rig), o.apex ? FrameChoice::apex : FrameChoice::index,
                                              o.frame.value_or(0));
      legend.frame = fmt::format("{} of {} (number {}){}", chosen.index, chosen.stream_frames, chosen.frame.number,
                                 o.apex ? ", apex" : "");
      legend.expression = reader.header().name;
      scene = frame_scene(rig, chosen.frame);
    }
  } else {
    // Not checked: a picture is how one finds what is wrong with a face. A file of another
    // kind is refused by the face reader, which names what it is.
    const Face face = load_face(o.input, print_warning);
    legend.face = ModelOptions{o.input, {}}.describe_face(face);
    scene = face_scene(face);
  }
  const std::string output = o.output.empty() ? fs::path(o.input).replace_extension(".svg").string() : o.output;
  write_file_atomic(output, render_svg(scene, legend, {o.labels}, o.model.load_regions()));
  return 0;
}

Action setup_render(CLI::App& command) {
  auto options = std::make_shared<RenderCommandOptions>();
  command.add_option("INPUT", options->input, "A face file, an FDT (.fdt, .xml, .csv, .txt) or a FAP stream (.fap)")
      ->required();
  command.add_option("-o,--output", options->output, "SVG file to write (- = stdout); default: INPUT with .svg");
  options->model.add_to(command);
  auto* frame = command.add_option("--frame", options->frame, "Frame of a FAP stream, counted from 0 (default 0)")
                    ->check(CLI::NonNegativeNumber);
  command.add_flag("--apex", options->apex, "The stream's frame of largest in-plane displacement")->excludes(frame);
  command.add_flag("--labels", options->labels, "Write each feature point's id beside it");
  return [options] { return render(*options); };
}

const Registration registration{"render", "Draw a face, an FDT or a FAP frame as SVG", setup_render};

}  // namespace
}  // namespace fapkit::cli
