// Landmark sets as (n, 2) arrays (NaN where a set lacks a point) and the paper's procedure on
// them: a neutral and an expressive set of one layout -> an FDT with its fit report.
#include <fmt/core.h>

#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/track_time.hpp"
#include "fapkit/operations/apply_table_file.hpp"
#include "fapkit/operations/landmark_pairs_table.hpp"
#include "fapkit/operations/track_table.hpp"
#include "fapkit/tracking/media_landmarks.hpp"
#include "expression_data.hpp"
#include "table_data.hpp"

namespace fapkit::python {
namespace {

using PointArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> points_of(const LandmarkFrame& frame) {
  std::vector<double> points(frame.points.size() * 2, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < frame.points.size(); ++i)
    if (const auto& p = frame.points[i]) {
      points[2 * i] = p->x;
      points[2 * i + 1] = p->y;
    }
  return owned_array(std::move(points), {py::ssize_t(frame.points.size()), 2});
}

// (n, 2) or (n, 3) in image coordinates (y down: flipped here) or fapkit's (y up); z unused.
LandmarkFrame frame_of(const PointArray& points, bool y_down, const char* what) {
  if (points.ndim() != 2 || (points.shape(1) != 2 && points.shape(1) != 3))
    throw InvalidArgument({}, std::string(what) + " must be an array of n points x 2 (or x 3)");
  LandmarkFrame frame;
  frame.where = {what};
  const double* data = points.data();
  const auto width = points.shape(1);
  for (py::ssize_t i = 0; i < points.shape(0); ++i) {
    const double x = data[i * width], y = data[i * width + 1];
    if (std::isnan(x) || std::isnan(y))
      frame.points.emplace_back();
    else
      frame.points.push_back(Vec2{x, y_down ? -y : y});
  }
  return frame;
}

py::dict read_set(const std::string& path, const std::optional<std::string>& layout, std::size_t index) {
  Warnings warnings;
  LandmarkFileSet set;
  {
    py::gil_scoped_release released;
    LandmarkInput input;
    input.read.warnings = warnings.sink();
    input.layout = layout;
    set = read_landmark_set(path, input, index);
  }
  warnings.emit();
  py::dict result;
  result["points"] = points_of(set.frame);
  result["layout"] = set.layout.name;
  result["format"] = std::string(to_string(set.format));
  result["frame_number"] = set.frame.number;
  result["time"] = set.frame.time;
  result["sets"] = set.frames;
  return result;
}

py::dict pair_to_fdt(const PointArray& neutral, const PointArray& expressive, const std::optional<std::string>& layout,
                     bool y_down, std::optional<double> min_jacobian) {
  LandmarkFitOptions options;
  if (min_jacobian) options.fit.min_jacobian = *min_jacobian;
  const LandmarkFrame from = frame_of(neutral, y_down, "neutral"), to = frame_of(expressive, y_down, "expressive");
  FrameFdt fdt;
  std::string layout_name;
  {
    py::gil_scoped_release released;
    const LandmarkLayout chosen = resolve_layout(layout, LandmarkFormat::xy, from);
    layout_name = chosen.name;
    fdt = LandmarkFdtFitter(from, chosen, options).fit(to);
  }
  const py::list report = fit_report_to_python(fdt.report);
  py::dict result;
  result["table"] = fdt_to_python(fdt.table);
  result["report"] = report;
  result["layout"] = layout_name;
  return result;
}

// fapkit landmarks2fdt: pairs of files (neutral, expressive) with keyword options
// (landmark_request_option's, frame, expression, regions) -> the table and each pair's report.
py::dict pair_files_to_fdt(const std::vector<std::pair<std::string, std::string>>& pairs, const py::dict& options) {
  LandmarkPairsRequest request;
  read_keywords(options, "landmarks_to_fdt", request.landmarks, [&](const std::string& name, const py::handle& value) {
    if (name == "frame") request.frame = py::cast<std::size_t>(value);
    else if (name == "expression") request.expression = py::cast<std::string>(value);
    else if (name == "regions") request.regions = py::cast<std::string>(value);
    else return false;
    return true;
  });
  Warnings warnings;
  LandmarkPairsTable result;
  {
    py::gil_scoped_release released;
    result = landmark_pairs_table(pairs, request, warnings.sink());
  }
  warnings.emit();
  py::list reports;
  for (const LandmarkPair& pair : result.pairs) reports.append(fit_report_to_python(pair.fdt.report));
  py::dict out;
  out["table"] = fdt_to_python(result.table);
  out["reports"] = reports;
  return out;
}

// A landmark set deformed by a table (apply_fdt), in the coordinates it came in.
py::array_t<double> apply_table(const py::object& fdt, const PointArray& points, const std::optional<std::string>& layout,
                                double intensity, bool y_down) {
  const Fdt table = fdt_of(fdt);
  const LandmarkFrame set = frame_of(points, y_down, "points");
  LandmarkFrame moved;
  {
    py::gil_scoped_release released;
    moved = apply_fdt(table, set, resolve_layout(layout, LandmarkFormat::xy, set), intensity);
  }
  if (y_down)
    for (auto& p : moved.points)
      if (p) p->y = -p->y;
  return points_of(moved);
}

// fapkit fdt apply on a landmark file (an image through the tracker), with keyword options
// (landmark_request_option's); with an output, the moved set written there as the command
// writes it. Returns the moved set in the coordinates asked for.
py::array_t<double> apply_table_to_file(const py::object& fdt, const std::string& landmarks,
                                        const std::optional<std::string>& output, double intensity, bool y_down,
                                        const py::dict& options) {
  const Fdt table = fdt_of(fdt);
  ApplyTableRequest request;
  request.intensity = intensity;
  read_keywords(options, "apply_fdt", request.landmarks, [](const std::string&, const py::handle&) { return false; });
  Warnings warnings;
  LandmarkFrame moved;
  {
    py::gil_scoped_release released;
    moved = (output ? apply_table_file(table, landmarks, *output, request, warnings.sink())
                    : apply_table_to_landmarks(table, landmarks, request, warnings.sink()))
                .moved;
  }
  warnings.emit();
  if (y_down)
    for (auto& p : moved.points)
      if (p) p->y = -p->y;
  return points_of(moved);
}

// Every usable set of a landmark file (a track), as (frames, n, 2) with the frame numbers, the
// times where the file has them (NaN otherwise) and the head rotations (NaN where absent).
py::dict read_track(const std::string& path, bool frontalise, const FaceTrackerOptions& tracker,
                    std::optional<long long> face_id) {
  Warnings warnings;
  std::vector<LandmarkFrame> frames;
  std::string format;
  long long skipped = 0;
  {
    py::gil_scoped_release released;
    LandmarkReadOptions options;
    options.warnings = warnings.sink();
    options.frontalise = frontalise;
    options.face_id = face_id;
    options.detector = face_tracker_detector(tracker);  // images and videos: the built-in face tracker
    LandmarkReader reader(path, options);
    format = std::string(to_string(reader.format()));
    LandmarkFrame frame;
    while (reader.next(frame)) frames.push_back(frame);
    skipped = reader.skipped();
  }
  warnings.emit();
  if (frames.empty()) throw ParseError({path}, "the file holds no usable landmark set");
  const std::size_t count = frames.front().points.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> points, times, head;
  std::vector<std::int64_t> numbers;
  for (const LandmarkFrame& frame : frames) {
    if (frame.points.size() != count)
      throw ParseError(frame.where, "the sets of a track must have one point count");
    for (const auto& p : frame.points) {
      points.push_back(p ? p->x : nan);
      points.push_back(p ? p->y : nan);
    }
    numbers.push_back(frame.number);
    times.push_back(frame.time.value_or(nan));
    head.push_back(frame.head ? frame.head->pitch : nan);
    head.push_back(frame.head ? frame.head->yaw : nan);
    head.push_back(frame.head ? frame.head->roll : nan);
  }
  const auto n = static_cast<py::ssize_t>(frames.size());
  py::dict result;
  result["points"] = owned_array(std::move(points), {n, py::ssize_t(count), 2});
  result["frame_numbers"] = owned_array(std::move(numbers), {n});
  result["times"] = owned_array(std::move(times), {n});
  result["head_rotation"] = owned_array(std::move(head), {n, 3});
  const TrackRate rate = track_rate(frames);
  result["fps"] = rate.fps;
  result["fps_note"] = rate.note;
  result["format"] = format;
  result["skipped"] = skipped;
  return result;
}

}  // namespace

TrackTableRequest track_table_request(const py::dict& options) {
  TrackTableRequest request;
  read_keywords(options, "track_to_fdt", request.landmarks, [&](const std::string& name, const py::handle& value) {
    if (track_source_option(request.source, name, value)) return true;
    if (name == "frame") {
      if (py::isinstance<py::int_>(value)) request.choice = FrameChoice::index, request.index = py::cast<std::size_t>(value);
      else request.choice = parse_enum_or_throw<FrameChoice>(py::cast<std::string>(value), "frame");
    } else if (name == "expression") request.expression = py::cast<std::string>(value);
    else if (name == "regions") request.regions = py::cast<std::string>(value);
    else if (name == "jobs") request.jobs = py::cast<unsigned>(value);
    else return false;
    return true;
  });
  return request;
}

namespace {

// fapkit track2fdt's operation: the chosen frame's table of a track file (or landmark file,
// image, video), named.
py::dict track_to_fdt(const std::string& path, const py::dict& options) {
  const TrackTableRequest request = track_table_request(options);
  Warnings warnings;
  TrackFdt result;
  {
    py::gil_scoped_release released;
    result = track_table(path, request, warnings.sink());
  }
  warnings.emit();
  py::dict data;
  data["table"] = fdt_to_python(result.fdt.table);
  data["frame_index"] = result.chosen.index;
  data["frame_number"] = result.chosen.frame.number;
  data["frames"] = result.track.frames;
  data["neutral_index"] = result.track.neutral.index;
  data["fps"] = result.track.rate.fps;
  data["report"] = fit_report_to_python(result.fdt.report);
  if (result.chosen.plateau)
    data["plateau"] = py::make_tuple(result.chosen.plateau->first, result.chosen.plateau->last, result.chosen.plateau->cut);
  return data;
}

}  // namespace

void bind_landmarks(py::module_& module) {
  // The tracker's options as the library defines them (defaults included), for track_video.
  py::class_<FaceTrackerOptions>(module, "TrackerOptions")
      .def(py::init<>())
      .def_readwrite("model", &FaceTrackerOptions::model)
      .def_readwrite("min_face", &FaceTrackerOptions::min_face)
      .def_readwrite("every", &FaceTrackerOptions::detect_every)
      .def_readwrite("follow", &FaceTrackerOptions::follow)
      .def_readwrite("face_index", &FaceTrackerOptions::face_index)
      .def_readwrite("flow", &FaceTrackerOptions::flow)
      .def_readwrite("smooth", &FaceTrackerOptions::smooth);
  module.def("_read_landmark_track", &read_track, py::arg("path"), py::arg("frontalise"), py::arg("tracker"),
             py::arg("face_id") = py::none());
  module.attr("default_shape_model") = default_shape_model;
  module.def("_read_landmarks", &read_set, py::arg("path"), py::arg("layout"), py::arg("index"));
  module.def("_landmarks_to_fdt", &pair_to_fdt, py::arg("neutral"), py::arg("expressive"), py::arg("layout"),
             py::arg("y_down"), py::arg("min_jacobian") = py::none());
  module.def("_landmark_files_to_fdt", &pair_files_to_fdt, py::arg("pairs"), py::arg("options"));
  module.def("_layout_names", &layout_names);
  module.def("_track_to_fdt", &track_to_fdt, py::arg("path"), py::arg("options"));
  module.def("_apply_fdt_to_file", &apply_table_to_file, py::arg("table"), py::arg("landmarks"), py::arg("output"),
             py::arg("intensity"), py::arg("y_down"), py::arg("options"));
  module.def("_apply_fdt", &apply_table, py::arg("table"), py::arg("points"), py::arg("layout"), py::arg("intensity"),
             py::arg("y_down"));
}

}  // namespace fapkit::python
