// A prepared face (FaceRig) and the conversions on it: FAP values to FDTs for one frame or
// many, FDTs to FAP values, animations, frame choice in a stream file, table comparison.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>
#include <mutex>

#include "bindings.hpp"
#include "expression_data.hpp"
#include "large_buffer.hpp"
#include "picture_data.hpp"
#include "face_data.hpp"
#include "fapkit/conversion/evaluation.hpp"
#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/track_to_fap.hpp"
#include "fapkit/operations/streams_to_fdt.hpp"
#include "fapkit/tracking/media_landmarks.hpp"
#include "table_data.hpp"

namespace fapkit::python {

bool track_source_option(TrackSourceOptions& source, const std::string& name, const py::handle& value) {
  if (name == "neutral_frame") source.neutral_frame = py::cast<std::size_t>(value);
  else if (name == "neutral_file") source.neutral_file = py::cast<std::string>(value);
  else if (name == "fps") source.fps = py::cast<double>(value);
  else return false;
  return true;
}

TrackFapOptions track_fap_options(const py::dict& options, const RegionSet& regions, const WarningSink& warnings) {
  LandmarkRequest landmarks;
  TrackFapOptions track;
  read_keywords(options, "track_to_fap", landmarks, [&](const std::string& name, const py::handle& value) {
    if (track_source_option(track.source, name, value)) return true;
    if (name == "direct") track.route = py::cast<bool>(value) ? TrackRoute::direct : TrackRoute::transfer;
    else if (name == "name") track.name = py::cast<std::string>(value);
    else return false;
    return true;
  });
  track.source.input = landmarks.input(regions, warnings);
  track.fit = landmarks.fit;
  return track;
}

namespace {


RegionSet regions_at(const std::optional<std::string>& path) {
  return path ? load_regions(*path) : default_regions();
}

class Rig {
 public:
  Rig(const std::string& face_path, const std::optional<std::string>& regions_path)
      : Rig(load_checked(face_path), regions_path) {}
  Rig(const std::string& name, const ValueArray& points, const std::optional<std::string>& regions_path)
      : Rig(face_from_python(name, points), regions_path) {}

  // values: (68,) or (frames, 68); mask alike, or None (every FAP 3..68 set).
  // out: where to write, (frames, 16, 12) float64 C-contiguous (a fresh array when None):
  // reusing one spares the page faults of fresh memory, which cost more than the fits.
  py::array fap_to_fdt(const ValueArray& values, const std::optional<MaskArray>& mask, bool shared_points,
                       std::optional<py::array_t<double>> out_array, std::optional<double> min_jacobian) {
    const bool one = values.ndim() == 1;
    if (!(one ? values.shape(0) == fap_count : values.ndim() == 2 && values.shape(1) == fap_count))
      throw InvalidArgument({}, "values must be an array of 68 FAP values, or of frames x 68");
    const py::ssize_t frames = one ? 1 : values.shape(0);
    if (mask && (mask->size() != values.size() || mask->ndim() != values.ndim()))
      throw InvalidArgument({}, "mask must have the shape of values");
    std::vector<py::ssize_t> shape{frames, region_count, quadratic_parameter_count};
    if (one) shape.erase(shape.begin());
    // A fresh result in huge pages: its page faults cost more than the fits (every parameter is written below).
    py::array_t<double> out =
        out_array ? *out_array
                  : owned_array(LargeVector<double>(std::size_t(frames) * region_count * quadratic_parameter_count), shape);
    const bool fits = out.ndim() == py::ssize_t(shape.size()) &&
                      std::equal(shape.begin(), shape.end(), out.shape()) &&
                      (out.flags() & py::array::c_style) && out.writeable();
    if (!fits) throw InvalidArgument({}, "out must be a writable C-contiguous float64 array of frames x 16 x 12");
    {
      const double* value = values.data();
      const bool* masked = mask ? mask->data() : nullptr;
      double* into = out.mutable_data();
      py::gil_scoped_release released;
      const std::lock_guard<std::mutex> lock(mutex_);
      const FapToFdtConverter& converter = converter_for(shared_points, min_jacobian);
      FapFrame frame;
      for (py::ssize_t i = 0; i < frames; ++i) {
        frame.mask.reset();
        for (int fap = 1; fap <= fap_count; ++fap) {
          const py::ssize_t at = i * fap_count + fap - 1;
          if (masked ? masked[at] : fap > 2) frame.set(fap, value[at]);
        }
        const Fdt table = converter.convert_table(frame);
        for (const QuadraticMap& map : table.regions) {
          std::copy(map.a.begin(), map.a.end(), into);
          std::copy(map.b.begin(), map.b.end(), into + map.a.size());
          into += quadratic_parameter_count;
        }
      }
    }
    return out;
  }

  py::tuple fdt_to_fap(const py::object& fdt) const {
    const Fdt table = fdt_of(fdt);
    FapFrame frame;
    {
      py::gil_scoped_release released;
      frame = FdtToFapConverter(rig_).convert(table);
    }
    return frame_arrays(frame);
  }

  py::dict animate(const py::object& fdt, double fps, double onset, double hold, double offset, double intensity) const {
    const Fdt table = fdt_of(fdt);
    FapStream stream;
    {
      py::gil_scoped_release released;
      stream = animate_fdt(table, FdtToFapConverter(rig_), {fps, onset, hold, offset, intensity});
    }
    return stream_to_python(stream);
  }

  // fapkit fap2fdt's operation: the table of one frame of each stream (their mean for several),
  // and per stream how its frame was chosen and fitted.
  py::dict streams_to_fdt(const std::vector<std::string>& paths, const std::string& choice, std::size_t index,
                          bool shared_points, std::optional<double> min_jacobian, bool exact,
                          const std::string& expression, unsigned jobs) const {
    if (exact && min_jacobian) throw InvalidArgument({}, "exact and min_jacobian exclude each other");
    StreamsToFdtRequest request{.inputs = paths,
                                .choice = parse_enum_or_throw<FrameChoice>(choice, "frame"),
                                .index = index,
                                .convert = {},
                                .expression = expression,
                                .jobs = jobs};
    request.convert.use_shared_points = shared_points;
    if (min_jacobian) request.convert.fit.min_jacobian = *min_jacobian;
    if (exact) request.convert.fit = request.convert.fit.exact();
    StreamsToFdtResult result;
    {
      py::gil_scoped_release released;
      result = fapkit::streams_to_fdt(rig_, request);
    }
    Warnings warnings;
    for (const StreamFit& fit : result.fits)
      for (const Warning& warning : fit.warnings) warnings.sink()(warning);
    warnings.emit();
    for (const StreamFit& fit : result.fits)
      if (fit.error) std::rethrow_exception(fit.error);
    py::list fits;
    for (const StreamFit& fit : result.fits) {
      py::dict one;
      one["input"] = fit.input;
      one["frame_index"] = fit.chosen.index;
      one["frame_number"] = fit.chosen.frame.number;
      one["stream_frames"] = fit.chosen.stream_frames;
      one["report"] = fit_report_to_python(fit.fdt.report);
      if (fit.chosen.plateau)
        one["plateau"] = py::make_tuple(fit.chosen.plateau->first, fit.chosen.plateau->last, fit.chosen.plateau->cut);
      fits.append(one);
    }
    py::dict data;
    data["table"] = fdt_to_python(*result.table);
    data["fits"] = fits;
    return data;
  }

  // A track file through the library's track -> FAP pipeline (TrackFapSource), as fapkit
  // track2fap reads it: the same options (landmark_request_option's, and neutral_frame,
  // neutral_file, fps, direct, name), the same neutral choice, layout, rate and frames.
  py::dict track_file_to_fap(const std::string& path, const py::dict& options) const {
    Warnings warnings;
    const TrackFapOptions track = track_fap_options(options, rig_.regions(), warnings.sink());
    FapStream stream;
    {
      py::gil_scoped_release released;
      TrackFapSource source(path, rig_, track);
      stream = drained(source, source.header());
    }
    warnings.emit();
    return stream_to_python(stream);
  }

  // A track (frames, n, 2) in fapkit's frame with its head rotations (frames, 3: pitch, yaw,
  // roll in radians, NaN where unknown) or None, through the same pipeline.
  py::dict track_to_fap(const ValueArray& track, const std::optional<ValueArray>& head, std::size_t neutral_index,
                        const std::optional<std::string>& layout, bool direct, double fps) const {
    if (track.ndim() != 3 || track.shape(2) != 2)
      throw InvalidArgument({}, "a track must be an array of frames x points x 2");
    const py::ssize_t frames = track.shape(0), count = track.shape(1);
    if (head && (head->ndim() != 2 || head->shape(0) != frames || head->shape(1) != 3))
      throw InvalidArgument({}, "head rotations must be an array of frames x 3");
    if (neutral_index >= std::size_t(frames)) throw InvalidArgument({}, "the neutral frame is past the track's end");
    auto frame_at = [&](py::ssize_t i) {
      LandmarkFrame frame;
      frame.number = i;
      frame.where = {"track frame " + std::to_string(i)};
      const double* row = track.data() + i * count * 2;
      for (py::ssize_t k = 0; k < count; ++k)
        if (std::isnan(row[2 * k]) || std::isnan(row[2 * k + 1]))
          frame.points.emplace_back();
        else
          frame.points.push_back(Vec2{row[2 * k], row[2 * k + 1]});
      if (const double* pose = head ? head->data() + i * 3 : nullptr;
          pose && !std::isnan(pose[0]) && !std::isnan(pose[1]) && !std::isnan(pose[2]))
        frame.head = HeadRotation{pose[0], pose[1], pose[2]};
      return frame;
    };
    FapStream stream;
    {
      py::gil_scoped_release released;
      const LandmarkFrame neutral = frame_at(py::ssize_t(neutral_index));
      py::ssize_t next = 0;
      TrackFapSource source(
          [&](LandmarkFrame& frame) {
            if (next == frames) return false;
            frame = frame_at(next++);
            return true;
          },
          neutral, resolve_layout(layout, LandmarkFormat::xy, neutral), rig_,
          direct ? TrackRoute::direct : TrackRoute::transfer);
      FapHeader header;
      header.present = true;
      header.fps = fps;
      stream = drained(source, header);
    }
    return stream_to_python(stream);
  }

  py::dict compare(const py::object& a, const py::object& b, bool fap_points_only) const {
    const FdtDifference difference = compare_fdt(fdt_of(a), fdt_of(b), rig_, fap_points_only);
    py::dict result;
    result["rms"] = difference.rms;
    result["points"] = difference.points;
    result["region_rms"] = std::vector<double>(difference.region_rms.begin(), difference.region_rms.end());
    return result;
  }

  const FaceRig& face_rig() const { return rig_; }

  // One frame of FAP values (68,) and its mask (None: every FAP 3..68 set), as fap_to_fdt reads them.
  static FapFrame frame_of(const ValueArray& values, const std::optional<MaskArray>& mask) {
    if (values.ndim() != 1 || values.shape(0) != fap_count) throw InvalidArgument({}, "values must be an array of 68 FAP values");
    if (mask && (mask->ndim() != 1 || mask->shape(0) != fap_count)) throw InvalidArgument({}, "mask must have the shape of values");
    return frame_of_row(values.data(), mask ? mask->data() : nullptr, 0);
  }

  py::dict info() const {
    std::vector<double> neutral(std::size_t(feature_point_count) * 2, std::numeric_limits<double>::quiet_NaN());
    for (int point = 0; point < feature_point_count; ++point)
      if (rig_.has(point)) {
        neutral[2 * std::size_t(point)] = rig_.neutral(point).x;
        neutral[2 * std::size_t(point) + 1] = rig_.neutral(point).y;
      }
    py::dict result;
    result["face"] = face_to_python(rig_.face());
    result["neutral"] = owned_array(std::move(neutral), {feature_point_count, 2});
    result["representable_faps"] = rig_.representable_faps();
    result["pupil_scale"] = rig_.pupils().scale();
    return result;
  }

 private:
  Rig(Face face, const std::optional<std::string>& regions_path)
      : rig_(face, regions_at(regions_path)) {}

  static Face load_checked(const std::string& path) {
    Face face = load_face(path);
    check_face(face);
    return face;
  }
  // The converter of one set of fit options, made on first use (callers hold mutex_).
  const FapToFdtConverter& converter_for(bool shared_points, std::optional<double> min_jacobian) {
    const std::pair<bool, double> key{shared_points, min_jacobian.value_or(-1)};
    auto found = converters_.find(key);
    if (found == converters_.end()) {
      ConvertOptions options;
      options.use_shared_points = shared_points;
      if (min_jacobian) options.fit.min_jacobian = *min_jacobian;
      found = converters_.emplace(key, FapToFdtConverter(rig_, options)).first;
    }
    return found->second;
  }


  static FapStream drained(TrackFapSource& source, FapHeader header) {
    FapStream stream;
    stream.header = std::move(header);
    FapFrame frame;
    while (source.next(frame)) stream.frames.push_back(frame);
    return stream;
  }

  static py::tuple frame_arrays(const FapFrame& frame) {
    std::vector<double> values(static_cast<std::size_t>(fap_count));
    py::array_t<bool> mask(static_cast<py::ssize_t>(fap_count));
    bool* bits = mask.mutable_data();
    for (int fap = 1; fap <= fap_count; ++fap) {
      values[std::size_t(fap - 1)] = frame.value(fap);
      bits[fap - 1] = frame.has(fap);
    }
    return py::make_tuple(owned_array(std::move(values), {py::ssize_t(fap_count)}), mask);
  }

  FaceRig rig_;
  // By (shared points, min_jacobian or -1). The converters cache factorisations and are not
  // thread-safe: one caller at a time.
  std::map<std::pair<bool, double>, FapToFdtConverter> converters_;
  std::mutex mutex_;
};

}  // namespace

void bind_conversion(py::module_& module) {
  py::class_<Rig>(module, "_Rig")
      .def(py::init<const std::string&, const std::optional<std::string>&>(), py::arg("face"), py::arg("regions"))
      .def(py::init<const std::string&, const ValueArray&, const std::optional<std::string>&>(), py::arg("name"),
           py::arg("points"), py::arg("regions"))
      .def("fap_to_fdt", &Rig::fap_to_fdt, py::arg("values"), py::arg("mask"), py::arg("shared_points"),
           py::arg("out") = py::none(), py::arg("min_jacobian") = py::none())
      .def("fdt_to_fap", &Rig::fdt_to_fap, py::arg("table"))
      .def("animate", &Rig::animate, py::arg("table"), py::arg("fps"), py::arg("onset"),
           py::arg("hold"), py::arg("offset"), py::arg("intensity"))
      .def("streams_to_fdt", &Rig::streams_to_fdt, py::arg("paths"), py::arg("choice"), py::arg("index"),
           py::arg("shared_points"), py::arg("min_jacobian"), py::arg("exact"), py::arg("expression"), py::arg("jobs"))
      .def("track_to_fap", &Rig::track_to_fap, py::arg("track"), py::arg("head"), py::arg("neutral_index"),
           py::arg("layout"), py::arg("direct"), py::arg("fps"))
      .def("track_file_to_fap", &Rig::track_file_to_fap, py::arg("path"), py::arg("options"))
      .def("compare", &Rig::compare, py::arg("a"), py::arg("b"), py::arg("fap_points_only"))
      .def("info", &Rig::info)
      .def(
          "classify_table",
          [](const Rig& rig, const py::object& table, const py::dict& options) {
            return classify_table(rig.face_rig(), fdt_of(table), classify_request(options));
          },
          py::arg("table"), py::arg("options"))
      .def(
          "classify_frame",
          [](const Rig& rig, const ValueArray& values, const std::optional<MaskArray>& mask, const py::dict& options) {
            return classify_frame(rig.face_rig(), Rig::frame_of(values, mask), classify_request(options));
          },
          py::arg("values"), py::arg("mask"), py::arg("options"))
      .def(
          "classify_inputs",
          [](const Rig& rig, const std::vector<std::string>& inputs, const std::vector<std::array<std::string, 2>>& pairs,
             const py::dict& options) {
            ClassifyRequest request = classify_request(options);
            request.inputs = inputs;
            request.pairs = pairs;
            return classify_inputs(rig.face_rig(), request);
          },
          py::arg("inputs"), py::arg("pairs"), py::arg("options"))
      .def(
          "au_to_fap", [](const Rig& rig, const ValueArray& intensities) { return au_to_fap(rig.face_rig(), intensities); },
          py::arg("intensities"))
      .def(
          "au_file_to_fap",
          [](const Rig& rig, const std::string& input, const std::string& output, std::optional<double> fps) {
            return au_file_to_fap(rig.face_rig(), input, output, fps);
          },
          py::arg("input"), py::arg("output"), py::arg("fps"))
      .def(
          "estimate_aus_frames",
          [](const Rig& rig, const ValueArray& values, const std::optional<MaskArray>& mask) {
            return estimate_aus_frames(rig.face_rig(), values, mask);
          },
          py::arg("values"), py::arg("mask"))
      .def(
          "estimate_aus_table",
          [](const Rig& rig, const py::object& table) { return estimate_aus_table(rig.face_rig(), fdt_of(table)); },
          py::arg("table"))
      .def(
          "estimate_aus_inputs",
          [](const Rig& rig, const std::vector<std::string>& inputs, const std::vector<std::array<std::string, 2>>& pairs,
             const py::dict& options) {
            AusRequest request = aus_request(options);
            request.inputs = inputs;
            request.pairs = pairs;
            return estimate_aus_inputs(rig.face_rig(), request);
          },
          py::arg("inputs"), py::arg("pairs"), py::arg("options"))
      .def(
          "expand_fap2",
          [](const Rig& rig, const std::string& path, const std::optional<std::string>& library,
             const std::string& combine) { return expand_fap2(rig.face_rig(), path, library, combine); },
          py::arg("path"), py::arg("library"), py::arg("combine"))
      .def(
          "animate_script",
          [](const Rig& rig, const std::string& path, const std::optional<std::string>& library, double fps) {
            return animate_script(rig.face_rig(), path, library, fps);
          },
          py::arg("path"), py::arg("library"), py::arg("fps"))
      .def(
          "render",
          [](const Rig& rig, const py::object& fdt, const std::optional<ValueArray>& values,
             const std::optional<MaskArray>& mask, bool field, bool labels, const std::string& title,
             const std::string& face_label) {
            std::optional<Fdt> table;
            if (!fdt.is_none()) table = fdt_of(fdt);
            std::optional<FapFrame> frame;
            if (values) frame = Rig::frame_of(*values, mask);
            return render_picture(rig.face_rig(), table, frame, field, labels, title, face_label);
          },
          py::arg("table"), py::arg("values"), py::arg("mask"), py::arg("field"), py::arg("labels"), py::arg("title"),
          py::arg("face_label"))
      .def(
          "render_file",
          [](const Rig& rig, const std::string& path, const py::dict& options, const std::string& face_label) {
            return render_file(rig.face_rig(), path, options, face_label);
          },
          py::arg("path"), py::arg("options"), py::arg("face_label"))
      .def(
          "player_of_file",
          [](const Rig& rig, const std::string& path, const std::string& title) {
            return player_of_file(rig.face_rig(), path, title);
          },
          py::arg("path"), py::arg("title"))
      .def(
          "player_of_arrays",
          [](const Rig& rig, const ValueArray& values, const std::optional<MaskArray>& mask, const NumberArray& numbers,
             double fps, const std::string& title) {
            return player_of_arrays(rig.face_rig(), values, mask, numbers, fps, title);
          },
          py::arg("values"), py::arg("mask"), py::arg("frame_numbers"), py::arg("fps"), py::arg("title"));
}

}  // namespace fapkit::python
