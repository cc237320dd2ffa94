// fapkit portrait -o OUT.png [--face FACE] [--size N] [--landmarks OUT.pts]: a shaded drawing of
// a face's feature points as a PNG, with its landmarks (every feature point, in pixels, in the
// "fp" layout's order) as a .pts file: a face image the project makes itself, for warp.
#include <filesystem>
#include <memory>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "number_checks.hpp"
#include "model_options.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/landmarks/pts_writer.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/pictures/portrait.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string output, landmarks;
  ModelOptions model;
  int size = 512;
};

// OUT.png's landmarks go to OUT.pts unless --landmarks names them; standard output has no
// name to put .pts on.
std::string landmarks_path(const Options& o) {
  if (!o.landmarks.empty()) return o.landmarks;
  if (o.output == "-") throw UsageError("-o - writes the PNG to standard output: give --landmarks FILE.pts for its landmarks");
  return std::filesystem::path(o.output).replace_extension(".pts").string();
}

int run(const Options& o) {
  check_output_path(o.output, {".png"}, "a PNG image");
  const std::string landmarks = landmarks_path(o);
  check_output_path(landmarks, {".pts"}, "landmarks as .pts");
  if (landmarks == "-" && o.output == "-") throw UsageError("the PNG and the landmarks cannot both go to standard output");
  const Portrait portrait = draw_portrait(o.model.load_face(), o.size);
  const std::string pts = format_pts(portrait.landmarks);
  write_png(portrait.image, o.output);
  write_file_atomic(landmarks, pts);
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("-o,--output", options->output, "PNG to write (- = stdout, with --landmarks)")->required();
  command.add_option("--landmarks", options->landmarks,
                     "Where the landmarks go (.pts, every feature point: --layout fp); default: OUTPUT with .pts");
  command.add_option("--size", options->size, "Width and height in pixels")->check(whole_number_in(64, 8192))->capture_default_str();
  options->model.add_to(command, false);
  return [options] { return run(*options); };
}

const Registration registration{"portrait", "Draw a face as a shaded PNG portrait with its landmarks (.pts)", setup};

}  // namespace
}  // namespace fapkit::cli
