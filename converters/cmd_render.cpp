// fapkit render INPUT [-o OUT.svg] [--face FACE] [--frame N | --apex] [--labels]: a picture
// of a face, of an FDT on a face, or of one frame of a FAP stream on a face, as SVG.
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "command.hpp"
#include "fapkit/conversion/convert.hpp"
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
  std::optional<long long> frame;
  bool apex = false, labels = false;
};

enum class InputKind { face, fdt, fap };

// Faces and FDTs share extensions; their content tells them apart.
InputKind kind_of(const std::string& path) {
  const std::string extension = fs::path(path).extension().string();
  if (extension == ".fap") return InputKind::fap;
  if (extension == ".fdt") return InputKind::fdt;
  if (extension == ".xml") return read_file(path).find("<fdt") != std::string::npos ? InputKind::fdt : InputKind::face;
  if (extension == ".csv") return read_file(path).starts_with("region,") ? InputKind::fdt : InputKind::face;
  if (extension == ".txt")  // a Greta *_FDPs.txt face, or an FDT text table
    return read_file(path).find("#START") != std::string::npos ? InputKind::face : InputKind::fdt;
  return InputKind::face;
}

std::string face_legend(const Face& face, const std::string& path) {
  return path == "default" ? face.name + " (built in)" : face.name + " (" + fs::path(path).filename().string() + ")";
}

std::size_t chosen_frame(const RenderCommandOptions& o, const FapStream& stream, const Face& face,
                         const RegionSet& regions) {
  if (o.apex) {
    const auto apex = apex_frame(stream, FapToFdtConverter(face, regions));
    if (!apex) throw InvalidArgument({o.input}, "the stream has no frames");
    return *apex;
  }
  const long long index = o.frame.value_or(0);
  if (index < 0 || std::size_t(index) >= stream.frames.size())
    throw InvalidArgument({o.input}, fmt::format("--frame {} is outside the stream's frames 0..{}", index,
                                                 stream.frames.size() - 1));
  return std::size_t(index);
}

int render(const RenderCommandOptions& o) {
  const InputKind kind = kind_of(o.input);
  const RegionSet regions = o.model.load_regions();
  Legend legend{fs::path(o.input).filename().string(), {}, {}, {}};
  Scene scene;
  if (kind == InputKind::face) {
    // Not checked: a picture is how one finds what is wrong with a face.
    const Face face = load_face(o.input, print_warning);
    legend.face = face_legend(face, o.input);
    scene = face_scene(face);
  } else {
    const Face face = o.model.load_face();
    legend.face = face_legend(face, o.model.face);
    if (kind == InputKind::fdt) {
      const Fdt table = read_fdt(o.input);
      legend.expression = table.expression;
      scene = fdt_scene(face, table, regions);
    } else {
      const FapStream stream = read_fap_file(o.input, {print_warning, default_unmasked_policy});
      const std::size_t index = chosen_frame(o, stream, face, regions);
      const FapFrame& frame = stream.frames[index];
      legend.frame = fmt::format("{} of {} (number {}){}", index, stream.frames.size(), frame.number,
                                 o.apex ? ", apex" : "");
      legend.expression = stream.header.name;
      scene = frame_scene(face, frame, regions);
    }
  }
  const std::string output = o.output.empty() ? fs::path(o.input).replace_extension(".svg").string() : o.output;
  write_file_atomic(output, render_svg(scene, legend, {o.labels}, regions));
  return 0;
}

Action setup_render(CLI::App& command) {
  auto options = std::make_shared<RenderCommandOptions>();
  command.add_option("INPUT", options->input, "A face file, an FDT (.fdt, .xml, .csv, .txt) or a FAP stream (.fap)")
      ->required();
  command.add_option("-o,--output", options->output, "SVG file to write (- = stdout); default: INPUT with .svg");
  options->model.add_to(command);
  auto* frame = command.add_option("--frame", options->frame, "Frame of a FAP stream, counted from 0 (default 0)");
  command.add_flag("--apex", options->apex, "The stream's frame of largest in-plane displacement")->excludes(frame);
  command.add_flag("--labels", options->labels, "Write each feature point's id beside it");
  return [options] { return render(*options); };
}

const Registration registration{"render", "Draw a face, an FDT or a FAP frame as SVG", setup_render};

}  // namespace
}  // namespace fapkit::cli
