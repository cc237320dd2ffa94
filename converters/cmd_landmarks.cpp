// fapkit landmarks IMAGE... [-o OUT] [--all-faces] [--shape-model FILE]: the faces of photographs
// and their 68 landmarks (dlib). One image gives a .pts file (its largest face); several images,
// --all-faces or an output named .csv, a CSV "image,face,landmark,x,y" (pixels, faces largest
// first from 0).
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "command.hpp"
#include "fapkit/core/csv_field.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/core/output_path.hpp"
#include "fapkit/landmarks/pts_writer.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/tracking/media_landmarks.hpp"
#include "landmark_options.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::vector<std::string> images;
  std::string output = "-";
  bool all_faces = false;
  std::string model = default_shape_model;
};

int run(const Options& o) {
  const bool csv = o.images.size() > 1 || o.all_faces || std::filesystem::path(o.output).extension() == ".csv";
  if (csv)
    check_output_path(o.output, {".csv"}, "a CSV image,face,landmark,x,y for several images or --all-faces");
  else
    check_output_path(o.output, {".pts", ".csv"}, "one image's landmarks as .pts, or as a CSV");
  const FaceDetector detector(o.model);
  std::string out = csv ? "image,face,landmark,x,y\n" : "";
  for (const std::string& path : o.images) {
    const Image image = read_image(path);
    const std::vector<DetectedFace> faces = detect_image_faces(detector, image, path, o.all_faces);
    const FaceBox& box = faces.front().detection.box;
    fmt::print(stderr, "{}: {}x{}, {} face{}; {}: {:.0f}x{:.0f} pixels at ({:.0f}, {:.0f}), confidence {:.2f}\n", path,
               image.width, image.height, faces.size(), faces.size() == 1 ? "" : "s", o.all_faces ? "the largest" : "taken",
               box.width(), box.height(), box.left, box.top, detection_confidence(faces.front().detection.score));
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (!csv) {
        out = format_pts({faces[f].points.begin(), faces[f].points.end()});
        break;
      }
      for (std::size_t i = 0; i < faces[f].points.size(); ++i)
        out += fmt::format("{},{},{},{},{}\n", csv_field(path), f, i, faces[f].points[i].x, faces[f].points[i].y);
    }
  }
  write_file_atomic(o.output, out);
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("IMAGE", options->images, "Photographs (PNG, JPEG)")->required();
  command.add_option("-o,--output", options->output,
                     "One image: a .pts file of its largest face; several (or --all-faces, or a name ending .csv): a "
                     "CSV image,face,landmark,x,y (default: standard output)");
  command.add_flag("--all-faces", options->all_faces, "Every face found, largest first (CSV)");
  add_model_option(command, options->model, true);
  return [options] { return run(*options); };
}

const Registration registration{"landmarks", "Find faces in photographs and their 68 landmarks (dlib)", setup};

}  // namespace
}  // namespace fapkit::cli
