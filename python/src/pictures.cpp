// Pictures from Python: face images as numpy arrays (height x width x channels, uint8), read and
// written as PNG/JPEG, warped by a table as `fapkit warp` does; SVG renders and the player.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "picture_data.hpp"

#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/pictures/player.hpp"
#include "fapkit/pictures/render.hpp"
#include "fapkit/operations/render_file.hpp"
#include "fapkit/operations/warp_image.hpp"
#include "fapkit/pictures/warp.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/tracking/media_landmarks.hpp"
#include "expression_data.hpp"
#include "table_data.hpp"

namespace fapkit::python {
namespace {

using ByteArray = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;
Image image_from_python(const ByteArray& array) {
  const bool grey = array.ndim() == 2;
  if (!(grey || (array.ndim() == 3 && array.shape(2) >= 1 && array.shape(2) <= 4)) || array.shape(0) == 0 ||
      array.shape(1) == 0)
    throw InvalidArgument({}, "an image must be a height x width (grey) or height x width x 1-4 array of uint8");
  Image image;
  image.height = int(array.shape(0));
  image.width = int(array.shape(1));
  image.channels = grey ? 1 : int(array.shape(2));
  image.pixels.assign(array.data(), array.data() + array.size());
  return image;
}

py::array_t<std::uint8_t> image_to_python(Image&& image) {
  std::vector<py::ssize_t> shape{image.height, image.width, image.channels};
  return owned_array(std::move(image.pixels), shape);
}

// (n, 2) pixels, x right and y down as image tools give them (NaN: a point the set lacks), as
// a set in fapkit's frame (y up), which is how the landmark readers give sets.
LandmarkFrame pixel_frame(const ValueArray& points) {
  if (points.ndim() != 2 || points.shape(1) != 2) throw InvalidArgument({}, "landmarks must be an array of n points x 2");
  LandmarkFrame frame;
  frame.where = {"landmarks"};
  for (py::ssize_t i = 0; i < points.shape(0); ++i) {
    const double x = points.data()[2 * i], y = points.data()[2 * i + 1];
    if (std::isnan(x) || std::isnan(y)) frame.points.emplace_back();
    else frame.points.push_back(Vec2{x, -y});
  }
  return frame;
}

py::tuple warp(const ByteArray& pixels, const std::optional<ValueArray>& landmarks,
               const std::optional<std::string>& landmark_file, const std::optional<std::string>& layout,
               const py::object& fdt, double intensity, double reach, bool grid, bool side_by_side, bool allow_folds,
               const std::string& shape_model) {
  Image image = image_from_python(pixels);
  const Fdt table = fdt_of(fdt);
  Warnings warnings;
  Image picture;
  FieldCheck check;
  {
    py::gil_scoped_release released;
    const auto located = [&] {
      if (landmark_file) {
        // An image as its own landmark file: the face tracker finds them, as `fapkit warp` does.
        FaceTrackerOptions tracker;
        tracker.model = shape_model;
        return read_image_face(*landmark_file, image.width, image.height, layout, warnings.sink(),
                               face_tracker_detector(tracker));
      }
      const LandmarkFrame frame = pixel_frame(*landmarks);
      const LandmarkLayout chosen = resolve_layout(layout, LandmarkFormat::xy, frame);
      check_landmarks(frame, chosen);
      return locate_face(frame, chosen, image.width, image.height);
    };
    ImageFace face = located();
    WarpOptions options;
    options.intensity = intensity;
    options.field.reach = reach;
    options.grid = grid;
    options.side_by_side = side_by_side;
    const FaceWarp prepared(std::move(image), std::move(face), table, options);
    check = prepared.check();
    try {
      check_warp_folds(check, intensity, allow_folds, {}, warnings.sink());
    } catch (const FoldRefused& refused) {
      throw FoldRefused(refused.where(), refused.message() + ": lower intensity, or allow_folds=True");
    }
    picture = prepared.picture();
  }
  warnings.emit();
  const double infinity = std::numeric_limits<double>::infinity();
  py::dict report(py::arg("min_jacobian") = check.min_jacobian,
                  py::arg("worst") = py::make_tuple(check.worst.x, check.worst.y),
                  py::arg("fold_free_intensity") =
                      std::isinf(check.fold_free_scale) ? infinity : check.fold_free_scale * intensity,
                  py::arg("max_displacement") = check.max_displacement, py::arg("folds") = check.folds(),
                  py::arg("fold_refusal") = check.folds() ? fold_refusal(check, intensity) : std::string());
  return py::make_tuple(image_to_python(std::move(picture)), report);
}

// The faces of an image and their 68 landmarks (pixels, x right, y down), largest first, as
// (faces, 68, 2); no face: (0, 68, 2).
py::array_t<double> detect_landmarks(const ByteArray& pixels, bool all_faces, const std::string& model) {
  const Image image = image_from_python(pixels);
  std::vector<double> points;
  py::ssize_t faces = 0;
  {
    py::gil_scoped_release released;
    const FaceDetector detector(model);
    try {
      for (const DetectedFace& face : detect_image_faces(detector, image, "image", all_faces)) {
        for (const Vec2& p : face.points) points.insert(points.end(), {p.x, p.y});
        ++faces;
      }
    } catch (const ParseError&) {  // no face: an empty array, not an error
    }
  }
  return owned_array(std::move(points), {faces, 68, 2});
}

}  // namespace

void bind_pictures(py::module_& module) {
  module.def("_read_image", [](const std::string& path) {
    Image image;
    {
      py::gil_scoped_release released;
      image = read_image(path);
    }
    return image_to_python(std::move(image));
  });
  module.def("_write_png", [](const ByteArray& pixels, const std::string& path) {
    const Image image = image_from_python(pixels);
    py::gil_scoped_release released;
    write_png(image, path);
  });
  module.def("_detect_landmarks", &detect_landmarks, py::arg("image"), py::arg("all_faces"), py::arg("model"));
  module.def("_warp", &warp, py::arg("image"), py::arg("landmarks"), py::arg("landmark_file"), py::arg("layout"),
             py::arg("table"), py::arg("intensity"), py::arg("reach"), py::arg("grid"), py::arg("side_by_side"),
             py::arg("allow_folds") = false, py::arg("shape_model") = std::string(default_shape_model));
  module.def(
      "_warp_image_file",
      [](const std::string& image, const std::string& landmarks, const std::string& table, const std::string& output,
         const std::optional<std::string>& layout, double intensity, double reach, bool grid, bool side_by_side,
         int animate, const std::optional<double>& fps, bool allow_folds, const std::string& shape_model) {
        WarpImageRequest request;
        request.image = image, request.landmarks = landmarks, request.table = table, request.output = output;
        request.layout = layout, request.warp.intensity = intensity, request.warp.field.reach = reach;
        request.warp.grid = grid, request.warp.side_by_side = side_by_side, request.animate = animate;
        request.fps = fps, request.allow_folds = allow_folds, request.shape_model = shape_model;
        Warnings warnings;
        WarpImageReport report;
        {
          py::gil_scoped_release released;
          report = warp_image_file(request, warnings.sink());
        }
        warnings.emit();
        return report.summary();
      },
      py::arg("image"), py::arg("landmarks"), py::arg("table"), py::arg("output"), py::arg("layout"),
      py::arg("intensity"), py::arg("reach"), py::arg("grid"), py::arg("side_by_side"), py::arg("animate"),
      py::arg("fps"), py::arg("allow_folds"), py::arg("shape_model"));
}

}  // namespace fapkit::python

namespace fapkit::python {

std::string render_picture(const FaceRig& rig, const std::optional<Fdt>& table, const std::optional<FapFrame>& frame,
                           bool field, bool labels, const std::string& title, const std::string& face_label) {
  if (field && !table) throw InvalidArgument({}, "field=True draws a table: give one");
  Legend legend{title, {}, {}, face_label.empty() ? rig.face().name : face_label};
  py::gil_scoped_release released;
  Scene scene;
  if (table) {
    legend.expression = table->expression;
    scene = field ? fdt_field_scene(rig, *table) : fdt_scene(rig, *table);
  } else if (frame) {
    legend.frame = "given";
    scene = frame_scene(rig, *frame);
  } else {
    scene = face_scene(rig.face());
  }
  return render_svg(scene, legend, {labels}, rig.regions());
}

std::string render_file(const FaceRig& rig, const std::string& path, const py::dict& options,
                        const std::string& face_label) {
  RenderRequest request;
  read_keywords(options, "render_svg", request.landmarks, [&](const std::string& name, const py::handle& value) {
    if (name == "frame") {
      if (py::isinstance<py::int_>(value)) request.frame = py::cast<std::size_t>(value);
      else request.choice = parse_enum_or_throw<FrameChoice>(py::cast<std::string>(value), "frame");
    } else if (name == "labels") request.labels = py::cast<bool>(value);
    else if (name == "field") request.field = py::cast<bool>(value);
    else return false;
    return true;
  });
  Warnings warnings;
  std::string svg;
  {
    py::gil_scoped_release released;
    svg = render_file_svg(path, request, rig, face_label, warnings.sink());
  }
  warnings.emit();
  return svg;
}

std::string player_of_file(const FaceRig& rig, const std::string& path, const std::string& title) {
  Warnings warnings;
  std::string page;
  {
    py::gil_scoped_release released;
    FapReader reader(path, {warnings.sink(), {}});
    std::ostringstream out;
    PlayerOptions options;
    options.title = title;
    write_player_page(reader, rig, out, options);
    page = std::move(out).str();
  }
  warnings.emit();
  return page;
}

std::string player_of_arrays(const FaceRig& rig, const ValueArray& values, const std::optional<MaskArray>& mask,
                             const NumberArray& numbers, double fps, const std::string& title) {
  if (values.ndim() != 2 || values.shape(1) != fap_count)
    throw InvalidArgument({}, "values must be an array of frames x 68 (FAP n in column n - 1)");
  const auto frames = values.shape(0);
  if (mask && (mask->ndim() != 2 || mask->shape(0) != frames || mask->shape(1) != fap_count))
    throw InvalidArgument({}, "mask must have the shape of values");
  if (numbers.ndim() != 1 || numbers.shape(0) != frames)
    throw InvalidArgument({}, "frame_numbers must hold one number per frame");
  if (!(fps > 0)) throw InvalidArgument({}, "fps must be above 0");
  FapHeader header;
  header.fps = fps;
  header.name = title;
  const double* value = values.data();
  const bool* masked = mask ? mask->data() : nullptr;
  const std::int64_t* number = numbers.data();
  py::gil_scoped_release released;
  std::ostringstream out;
  PlayerOptions options;
  options.title = title;
  PlayerPageWriter writer(out, rig, header, options);
  for (py::ssize_t i = 0; i < frames; ++i)
    writer.add(frame_of_row(value + i * fap_count, masked ? masked + i * fap_count : nullptr, number[i]));
  writer.finish();
  return std::move(out).str();
}

}  // namespace fapkit::python
