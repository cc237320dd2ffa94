// fapkit warp IMAGE [--landmarks FILE] FDT -o OUT.png [--layout L] [--intensity X] [--grid]
// [--side-by-side] [--animate N [--fps F]]: a face image deformed by a table (the paper's Figure 8
// on a photograph); with --animate a looping GIF (-o OUT.gif) or numbered PNGs. The fold check
// goes to stderr; a field that folds the image is refused.
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "number_checks.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/model/expression_name.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/pictures/gif.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/pictures/warp.hpp"
#include "fapkit/tracking/media_landmarks.hpp"
#include "landmark_options.hpp"
#include "progress.hpp"

namespace fapkit::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::string image, landmarks, table, output;
  std::optional<std::string> layout;
  std::string model = default_shape_model;
  WarpOptions warp;
  int animate = 0;
  std::optional<double> fps;
  bool allow_folds = false, quiet = false;
};

// OUT.png -> OUT-007.png.
std::string frame_path(const std::string& output, int index) {
  const fs::path path(output);
  return (path.parent_path() / fmt::format("{}-{:03d}{}", path.stem().string(), index, path.extension().string())).string();
}

bool is_gif(const std::string& output) {
  std::string extension = fs::path(output).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return extension == ".gif";
}

constexpr double default_fps = 12.5;

// Neutral to the full intensity and back (2N - 2 frames), so that the loop has no jump.
void write_clip(const FaceWarp& warp, const Options& o) {
  GifEncoder gif({.delay = int(std::lround(100 / o.fps.value_or(default_fps)))});
  const int last = o.animate - 1;
  ProgressBar bar(std::size_t(2 * last), "pictures");
  for (int k = 0; k < 2 * last; ++k) {
    gif.add(warp.picture(double(k <= last ? k : 2 * last - k) / last));
    bar.show(std::size_t(k + 1));
  }
  bar.clear();
  write_file_atomic(o.output, gif.finish());
}

int run(const Options& o) {
  if (o.animate > 0)
    check_output_path(o.output, {".gif", ".png"}, "a GIF, or numbered PNG images");
  else
    check_output_path(o.output, {".png"}, "a PNG image");
  const Fdt table = read_fdt(o.table);
  Image image = read_image(o.image);
  // Without --landmarks the face tracker finds them in the image.
  FaceTrackerOptions tracker;
  tracker.model = o.model;
  ImageFace face = read_image_face(o.landmarks.empty() ? o.image : o.landmarks, image.width, image.height, o.layout,
                                   print_warning, face_tracker_detector(tracker));
  const FaceWarp warp(std::move(image), std::move(face), table, o.warp);
  const FieldCheck& check = warp.check();
  const std::string expression = table.expression.empty() ? expression_from_file(o.table) : table.expression;
  if (!o.quiet)
    fmt::print(stderr,
               "{}: {} at intensity {:g}: largest displacement {:.2f} px; Jacobian determinant >= {:.3f} (at pixel "
               "{:.0f}, {:.0f}); fold-free {}\n",
               o.image, expression, o.warp.intensity, check.max_displacement, check.min_jacobian, check.worst.x,
               check.worst.y, fold_free_range(check, o.warp.intensity));
  if (check.folds()) {
    const std::string what = fold_refusal(check, o.warp.intensity);
    if (!o.allow_folds) throw InvalidArgument({o.table}, what + ": lower --intensity, or --allow-folds");
    Warning fold;  // member by member: GCC 12 warns falsely on the aggregate temporary
    fold.code = "W-WARP-FOLD", fold.where.file = o.table, fold.message = what;
    print_warning(fold);
  }
  if (o.animate == 0) {
    write_png(warp.picture(), o.output);
    return 0;
  }
  if (is_gif(o.output))
    write_clip(warp, o);
  else {
    ProgressBar bar(std::size_t(o.animate), "pictures");
    for (int k = 0; k < o.animate; ++k) {
      write_png(warp.picture(double(k) / (o.animate - 1)), frame_path(o.output, k));
      bar.show(std::size_t(k + 1));
    }
  }
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("IMAGE", options->image, "Face image (PNG or JPEG)")->required();
  command.add_option("FDT", options->table, "The table (.fdt, .xml, .csv, .txt)")->required();
  command.add_option("--landmarks", options->landmarks,
                     "The image's landmarks in pixels (.pts, CK+ text, OpenFace CSV, MediaPipe; default: found in "
                     "the image by the face tracker)");
  add_model_option(command, options->model);
  command.add_option("-o,--output", options->output,
                     "PNG to write (- = stdout); with --animate, a GIF (OUT.gif) or OUT-000.png, OUT-001.png, ... "
                     "beside it")
      ->required();
  add_layout_option(command, options->layout);
  command.add_option("--intensity", options->warp.intensity, "How much of the table: 0 neutral, 1 the table as it is, above 1 exaggerated (below 0 refused)")
      ->check(number())
      ->capture_default_str();
  command.add_option("--reach", options->warp.field.reach,
                     "How far the field reaches from the landmarks, in half pupil distances")
      ->check(number_in(0.05, 5))
      ->capture_default_str();
  command.add_flag("--grid", options->warp.grid, "Draw the region outlines and a grid carried by the field (Figure 8)");
  command.add_flag("--side-by-side", options->warp.side_by_side, "Write the neutral image and the warped one side by side");
  command.add_option("--animate", options->animate,
                     "N pictures from neutral to the full intensity: -o OUT.gif loops them forth and back "
                     "(2N - 2 frames), -o OUT.png numbers them OUT-000.png ...")
      ->check(whole_number_in(2, 1000));
  command.add_option("--fps", options->fps, fmt::format("Frames a second of the GIF (default {:g}; GIF delays are in 1/100 s)", default_fps))
      ->check(number_in(1, 50));
  command.add_flag("--allow-folds", options->allow_folds, "Write the picture even where the field folds the image");
  command.add_flag("-q,--quiet", options->quiet, "No report on stderr");
  return [options] {
    if (options->animate > 0 && options->output == "-") {
      throw UsageError("--animate writes a GIF or numbered files: give -o a file name");
    }
    if (options->fps && !(options->animate > 0 && is_gif(options->output))) {
      throw UsageError("--fps sets the rate of an animated GIF: give --animate N and -o OUT.gif");
    }
    return run(*options);
  };
}

const Registration registration{"warp", "Deform a face image by a Facial Deformation Table (the paper's Figure 8)", setup};

}  // namespace
}  // namespace fapkit::cli
