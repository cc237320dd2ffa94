// The commands that turn one file into another, as the fapkit command runs them (the same
// library operation, the same bytes): fapkit.cluster runs them on a cluster's workers, one
// file a task. Each writes its output whole or not at all and returns the warnings it met
// (code, text) rather than emitting them, so that a batch can record them per input.
#include "bindings.hpp"
#include "enum_names.hpp"
#include "expression_data.hpp"
#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/conversion/stream_to_fdt_sequence.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/faces/regions.hpp"
#include "fapkit/landmarks/track_to_fap.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/fdt_sequence.hpp"
#include "fapkit/streams/fap_convert.hpp"
#include "fapkit/operations/track_video_file.hpp"

namespace fapkit::python {
namespace {

// Warnings as (code, text) pairs.
class WarningList {
 public:
  WarningSink sink() {
    return [this](const Warning& warning) { collected_.emplace_back(warning.code, to_string(warning)); };
  }
  py::list to_python() const {
    py::list list;
    for (const auto& [code, text] : collected_) list.append(py::make_tuple(code, text));
    return list;
  }

 private:
  std::vector<std::pair<std::string, std::string>> collected_;
};

FaceRig rig_of(const std::string& face_path, const std::optional<std::string>& regions_path) {
  Face face = load_face(face_path);
  check_face(face);
  return FaceRig(face, regions_path ? load_regions(*regions_path) : default_regions());
}

WriteOptions write_options(const std::string& dialect, WarningList& warnings) {
  WriteOptions write;
  write.dialect = parse_enum_or_throw<FapOutputDialect>(dialect, "dialect");
  write.warnings = warnings.sink();
  return write;
}

py::list convert_file(const std::string& input, const std::string& output, const std::string& dialect,
                      std::optional<double> fps, bool keep_frame_numbers) {
  WarningList warnings;
  {
    py::gil_scoped_release released;
    FapConvertOptions options;
    options.read.warnings = warnings.sink();
    options.write = write_options(dialect, warnings);
    options.write.keep_frame_numbers = keep_frame_numbers;
    options.fps = fps;
    convert_fap_file(input, output, options);
  }
  return warnings.to_python();
}

// A face prepared once per worker for the commands that convert on a face.
class FileCommands {
 public:
  FileCommands(const std::string& face, const std::optional<std::string>& regions) : rig_(rig_of(face, regions)) {}

  // Each of fps .. intensity: None takes AnimationOptions' default, as fdt2fap does.
  py::list animate_fdt(const std::string& input, const std::string& output, std::optional<double> fps,
                       std::optional<double> onset, std::optional<double> hold, std::optional<double> offset,
                       std::optional<double> intensity, const std::string& dialect) const {
    AnimationOptions animation;
    animation.fps = fps.value_or(animation.fps);
    animation.onset = onset.value_or(animation.onset);
    animation.hold = hold.value_or(animation.hold);
    animation.offset = offset.value_or(animation.offset);
    animation.intensity = intensity.value_or(animation.intensity);
    WarningList warnings;
    {
      py::gil_scoped_release released;
      animate_fdt_file(input, output, rig_, animation, write_options(dialect, warnings));
    }
    return warnings.to_python();
  }

  py::list stream_to_fdt_sequence(const std::string& input, const std::string& output,
                                  const std::optional<std::string>& format, std::optional<int> decimals,
                                  bool shared_points, std::optional<double> min_jacobian, unsigned threads) const {
    WarningList warnings;
    {
      py::gil_scoped_release released;
      ReadOptions read;
      read.warnings = warnings.sink();
      FapReader reader(input, read);
      FdtSequenceOptions sequence;
      sequence.format = format ? parse_enum_or_throw<FdtSequenceFormat>(*format, "format")
                               : fdt_sequence_format_for_path(output);
      sequence.decimals = decimals;
      FdtSequenceWriter writer(output, sequence);
      ConvertOptions convert;
      convert.use_shared_points = shared_points;
      if (min_jacobian) convert.fit.min_jacobian = *min_jacobian;
      convert_stream_to_sequence(reader, rig_, writer, {.convert = convert, .threads = threads});
      writer.finish();
    }
    return warnings.to_python();
  }

  // fapkit track2fap's file: options as fapkit.track_to_fap takes them (track_fap_options).
  py::list track_to_fap_file(const std::string& track, const std::string& output, const py::dict& options) const {
    WarningList warnings;
    const TrackFapOptions track_options = track_fap_options(options, rig_.regions(), warnings.sink());
    {
      py::gil_scoped_release released;
      const TrackFapSummary summary = track_to_fap(track, output, rig_, track_options);
      if (summary.beyond > 0)
        warnings.sink()({"W-TRACK-RANGE", {output},
                         std::to_string(summary.beyond) + " values beyond their FAP's coding range clamped to it"});
    }
    return warnings.to_python();
  }

  // fapkit track2fdt's file: options as fapkit.track_to_fdt takes them (track_table_request);
  // `all`: every frame, a sequence.
  py::list track_to_fdt_file(const std::string& track, const std::string& output, const py::dict& options,
                             bool all) const {
    WarningList warnings;
    const TrackTableRequest request = track_table_request(options);
    {
      py::gil_scoped_release released;
      if (all) {
        FdtSequenceWriter writer(output, {fdt_sequence_format_for_path(output), std::nullopt});
        track_tables(track, writer, request, warnings.sink());
        writer.finish();
      } else {
        write_fdt(track_table(track, request, warnings.sink()).fdt.table, output);
      }
    }
    return warnings.to_python();
  }

 private:
  FaceRig rig_;
};

// fapkit track: the operation's summary, as numbers and as the command's line.
py::dict track_video(const std::string& video, const std::string& output, const FaceTrackerOptions& tracker,
                     bool all_faces) {
  TrackRequest request{tracker, all_faces};
  TrackSummary summary;
  {
    py::gil_scoped_release released;
    summary = track_video_file(video, output, request);
  }
  py::dict result;
  result["frames"] = summary.frames;
  result["found"] = summary.found;
  result["faces"] = summary.faces;
  result["summary"] = track_summary_text(video, summary, all_faces);
  return result;
}

}  // namespace

void bind_file_commands(py::module_& module) {
  module.def("_convert_file", &convert_file, py::arg("input"), py::arg("output"), py::arg("dialect"), py::arg("fps"),
             py::arg("keep_frame_numbers"));
  module.def("_track_video", &track_video, py::arg("video"), py::arg("output"), py::arg("tracker"),
             py::arg("all_faces"));
  py::class_<FileCommands>(module, "_FileCommands")
      .def(py::init<const std::string&, const std::optional<std::string>&>(), py::arg("face"), py::arg("regions"))
      .def("animate_fdt", &FileCommands::animate_fdt, py::arg("input"), py::arg("output"), py::arg("fps"),
           py::arg("onset"), py::arg("hold"), py::arg("offset"), py::arg("intensity"), py::arg("dialect"))
      .def("stream_to_fdt_sequence", &FileCommands::stream_to_fdt_sequence, py::arg("input"), py::arg("output"),
           py::arg("format"), py::arg("decimals"), py::arg("shared_points"), py::arg("min_jacobian"), py::arg("threads"))
      .def("track_to_fap", &FileCommands::track_to_fap_file, py::arg("track"), py::arg("output"), py::arg("options"))
      .def("track_to_fdt", &FileCommands::track_to_fdt_file, py::arg("track"), py::arg("output"), py::arg("options"),
           py::arg("all"));
}

}  // namespace fapkit::python
