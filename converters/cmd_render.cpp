// fapkit render INPUT -o OUT.svg [--face FACE] [--frame N | --apex | --plateau] [--labels] [--field]: a
// picture of a face, of an FDT on a face (--field: through its dense field), of one frame of a
// FAP stream on a face, or of a landmark set (one set of a track: --frame N), as SVG.
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "number_checks.hpp"
#include "stream_options.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/pictures/render.hpp"
#include "fapkit/pictures/render_landmarks.hpp"
#include "landmark_options.hpp"
#include "model_options.hpp"

namespace fapkit::cli {
namespace {

namespace fs = std::filesystem;

struct RenderCommandOptions {
  std::string input, output;
  ModelOptions model;
  LandmarkOptions landmarks;
  std::optional<std::size_t> frame;
  bool apex = false, plateau = false, labels = false, field = false;
};

// A landmark set: the layout's points, regions and pupils.
std::string render_landmarks(const RenderCommandOptions& o, Legend legend) {
  const RegionSet regions = o.model.load_regions();
  const LandmarkFileSet set = read_landmark_set(o.input, o.landmarks.input(regions), o.frame.value_or(0));
  if (set.frames > 1 || o.frame)
    legend.frame = fmt::format("set {} (frame {}, line {})", set.index, set.frame.number, set.frame.where.line);
  legend.face = fmt::format("layout {} ({} points)", set.layout.name, set.frame.count());
  return render_landmarks_svg(set.frame, set.layout, legend, {o.labels}, regions);
}

int render(const RenderCommandOptions& o) {
  check_output_path(o.output, {".svg"}, "an SVG picture");
  const FileKind& kind = o.input == default_face_path ? file_kind_named("face_xml") : detect_file_kind_of(o.input);
  const FileFamily family = kind.family;
  if (o.field && family != FileFamily::fdt) {
    throw UsageError(fmt::format("--field draws an FDT; {} is {}", o.input, kind.description));
  }
  Legend legend{fs::path(o.input).filename().string(), {}, {}, {}};
  if (family == FileFamily::landmarks) {
    if (o.apex || o.plateau) {
      throw UsageError(fmt::format("--{} is for FAP streams; a landmark track's set is chosen with --frame N",
                                   o.apex ? "apex" : "plateau"));
    }
    write_file_atomic(o.output, render_landmarks(o, legend));
    return 0;
  }
  Scene scene;
  if (family == FileFamily::stream || family == FileFamily::fdt) {
    const FaceRig rig = o.model.load_rig();
    legend.face = o.model.describe_face(rig.face());
    if (family == FileFamily::fdt) {
      const Fdt table = read_fdt(o.input);
      legend.expression = table.expression;
      scene = o.field ? fdt_field_scene(rig, table) : fdt_scene(rig, table);
    } else {
      FapReader reader(o.input, StreamInputOptions{default_unmasked_policy}.read_options());
      const FrameChoice choice = o.plateau ? FrameChoice::plateau : o.apex ? FrameChoice::apex : FrameChoice::index;
      const ChosenFrame chosen = choose_frame(reader, FapToFdtConverter(rig), choice, o.frame.value_or(0));
      legend.frame = fmt::format("{} of {} (number {}){}", chosen.index, chosen.stream_frames, chosen.frame.number,
                                 chosen.plateau ? fmt::format(", plateau median of frames {}..{}", chosen.plateau->first,
                                                              chosen.plateau->last)
                                 : o.apex       ? std::string(", apex")
                                                : std::string());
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
  write_file_atomic(o.output, render_svg(scene, legend, {o.labels}, o.model.load_regions()));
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
