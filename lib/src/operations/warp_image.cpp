#include "fapkit/operations/warp_image.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "fapkit/core/io.hpp"
#include "fapkit/core/output_path.hpp"
#include "fapkit/model/expression_name.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/pictures/gif.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/pictures/image_face.hpp"
#include "fapkit/tracking/media_landmarks.hpp"

namespace fapkit {
namespace {

namespace fs = std::filesystem;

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

void check_request(const WarpImageRequest& r) {
  if (r.animate != 0 && (r.animate < 2 || r.animate > 1000))
    throw InvalidArgument({}, fmt::format("an animation has 2 to 1000 pictures, not {}", r.animate));
  if (r.animate > 0 && r.output == "-")
    throw InvalidArgument({}, "an animation is a GIF or numbered files: give the output a file name");
  if (r.fps && !(r.animate > 0 && is_gif(r.output)))
    throw InvalidArgument({}, "a rate is the rate of an animated GIF: animate N pictures into OUT.gif");
  if (r.fps && !(*r.fps >= 1 && *r.fps <= 50)) throw InvalidArgument({}, fmt::format("a GIF's rate is 1 to 50, not {:g}", *r.fps));
  if (r.animate > 0)
    check_output_path(r.output, {".gif", ".png"}, "a GIF, or numbered PNG images");
  else
    check_output_path(r.output, {".png"}, "a PNG image");
}

}  // namespace

std::string WarpImageReport::summary() const {
  return fmt::format(
      "{}: {} at intensity {:g}: largest displacement {:.2f} px; Jacobian determinant >= {} (at pixel {:.0f}, "
      "{:.0f}); fold-free {}",
      image, expression, intensity, check.max_displacement, determinant_text(check.min_jacobian), check.worst.x, check.worst.y,
      fold_free_range(check, intensity));
}

void check_warp_folds(const FieldCheck& check, double intensity, bool allow_folds, const std::string& table,
                      const WarningSink& warnings) {
  if (!check.folds()) return;
  const std::string what = fold_refusal(check, intensity);
  if (!allow_folds) throw FoldRefused({table}, what);
  Warning fold;  // member by member: GCC 12 warns falsely on the aggregate temporary
  fold.code = "W-WARP-FOLD", fold.where.file = table, fold.message = what;
  if (warnings) warnings(fold);
}

WarpImageReport warp_image_file(const WarpImageRequest& r, const WarningSink& warnings,
                                const std::function<void(const WarpImageReport&)>& checked,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
  check_request(r);
  const Fdt table = read_fdt(r.table);
  Image image = read_image(r.image);
  FaceTrackerOptions tracker;
  tracker.model = r.shape_model;
  ImageFace face = read_image_face(r.landmarks.empty() ? r.image : r.landmarks, image.width, image.height, r.layout,
                                   warnings, face_tracker_detector(tracker));
  const FaceWarp warp(std::move(image), std::move(face), table, r.warp);
  WarpImageReport report{r.image, table.expression.empty() ? expression_from_file(r.table) : table.expression,
                         r.warp.intensity, warp.check()};
  if (checked) checked(report);
  check_warp_folds(report.check, r.warp.intensity, r.allow_folds, r.table, warnings);
  const auto told = [&](std::size_t done, std::size_t total) {
    if (progress) progress(done, total);
  };
  if (r.animate == 0) {
    write_png(warp.picture(), r.output);
    return report;
  }
  if (is_gif(r.output)) {
    // Neutral to the full intensity and back (2N - 2 frames), so that the loop has no jump.
    GifEncoder gif({.delay = int(std::lround(100 / r.fps.value_or(default_clip_fps)))});
    const int last = r.animate - 1;
    for (int k = 0; k < 2 * last; ++k) {
      gif.add(warp.picture(double(k <= last ? k : 2 * last - k) / last));
      told(std::size_t(k + 1), std::size_t(2 * last));
    }
    write_file_atomic(r.output, gif.finish());
    return report;
  }
  for (int k = 0; k < r.animate; ++k) {
    write_png(warp.picture(double(k) / (r.animate - 1)), frame_path(r.output, k));
    told(std::size_t(k + 1), std::size_t(r.animate));
  }
  return report;
}

}  // namespace fapkit
