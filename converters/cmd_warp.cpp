// fapkit warp IMAGE [--landmarks FILE] FDT -o OUT.png [--layout L] [--intensity X] [--grid]
// [--side-by-side] [--animate N [--fps F]]: a face image deformed by a table (the paper's Figure 8
// on a photograph; operations/warp_image.hpp); with --animate a looping GIF (-o OUT.gif) or
// numbered PNGs. The fold check goes to stderr; a field that folds the image is refused.
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "command.hpp"
#include "fapkit/operations/warp_image.hpp"
#include "landmark_options.hpp"
#include "number_checks.hpp"
#include "progress.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  WarpImageRequest request;
  bool quiet = false;
};

int run(const Options& o) {
  std::unique_ptr<ProgressBar> bar;
  warp_image_file(
      o.request, print_warning,
      [&](const WarpImageReport& report) {
        if (!o.quiet) fmt::print(stderr, "{}\n", report.summary());
      },
      [&](std::size_t done, std::size_t total) {
        if (!bar) bar = std::make_unique<ProgressBar>(total, "pictures");
        bar->show(done);
      });
  return 0;
}

bool names_gif(const std::string& output) {
  std::string extension = std::filesystem::path(output).extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".gif";
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  WarpImageRequest& r = options->request;
  command.add_option("IMAGE", r.image, "Face image (PNG or JPEG)")->required();
  command.add_option("FDT", r.table, "The table (.fdt, .xml, .csv, .txt)")->required();
  command.add_option("--landmarks", r.landmarks,
                     "The image's landmarks in pixels (.pts, CK+ text, OpenFace CSV, MediaPipe; default: found in "
                     "the image by the face tracker)");
  add_model_option(command, r.shape_model);
  command.add_option("-o,--output", r.output,
                     "PNG to write (- = stdout); with --animate, a GIF (OUT.gif) or OUT-000.png, OUT-001.png, ... "
                     "beside it")
      ->required();
  add_layout_option(command, r.layout);
  command.add_option("--intensity", r.warp.intensity, "How much of the table: 0 neutral, 1 the table as it is, above 1 exaggerated (below 0 refused)")
      ->check(number())
      ->capture_default_str();
  command.add_option("--reach", r.warp.field.reach, "How far the field reaches from the landmarks, in half pupil distances")
      ->check(number_in(0.05, 5))
      ->capture_default_str();
  command.add_flag("--grid", r.warp.grid, "Draw the region outlines and a grid carried by the field (Figure 8)");
  command.add_flag("--side-by-side", r.warp.side_by_side, "Write the neutral image and the warped one side by side");
  command.add_option("--animate", r.animate,
                     "N pictures from neutral to the full intensity: -o OUT.gif loops them forth and back "
                     "(2N - 2 frames), -o OUT.png numbers them OUT-000.png ...")
      ->check(whole_number_in(2, 1000));
  command.add_option("--fps", r.fps, fmt::format("Frames a second of the GIF (default {:g}; GIF delays are in 1/100 s)", default_clip_fps))
      ->check(number_in(1, 50));
  command.add_flag("--allow-folds", r.allow_folds, "Write the picture even where the field folds the image");
  command.add_flag("-q,--quiet", options->quiet, "No report on stderr");
  return [options] {
    const WarpImageRequest& request = options->request;
    // Options that do not go together are usage errors here (exit 2); the operation refuses them too.
    if (request.animate > 0 && request.output == "-")
      throw UsageError("--animate writes a GIF or numbered files: give -o a file name");
    if (request.fps && !(request.animate > 0 && names_gif(request.output)))
      throw UsageError("--fps sets the rate of an animated GIF: give --animate N and -o OUT.gif");
    return run(*options);
  };
}

const Registration registration{"warp", "Deform a face image by a Facial Deformation Table (the paper's Figure 8)", setup};

}  // namespace
}  // namespace fapkit::cli
