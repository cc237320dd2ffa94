// Streams as numpy arrays: values (frames x 68, FAP n in column n - 1), mask (frames x 68,
// bool), frame numbers, the header and the FAP 1 / FAP 2 records; reading whole or in chunks
// of frames (constant memory), writing, validating.
#include <filesystem>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "enum_names.hpp"
#include "large_buffer.hpp"
#include "fapkit/streams/fap_compare.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_validate.hpp"
#include "fapkit/streams/fap_writer.hpp"

namespace fapkit::python {
namespace {

constexpr py::ssize_t columns = fap_count;

// Frames gathered in flat arrays while the GIL is released.
struct FrameColumns {
  LargeVector<double> values;
  LargeVector<std::uint8_t> mask;  // 0/1 bytes: numpy's bool layout
  LargeVector<std::int64_t> numbers;
  std::vector<std::array<long long, 5>> visemes;      // frame index, select1, select2, blend, def
  std::vector<std::array<long long, 7>> expressions;  // frame index, select1, intensity1, select2, intensity2, init_face, def

  void reserve(std::size_t frames) {
    values.reserve(frames * fap_count);
    mask.reserve(frames * fap_count);
    numbers.reserve(frames);
  }

  void add(const FapFrame& frame) {
    const auto index = static_cast<long long>(numbers.size());
    numbers.push_back(frame.number);
    values.insert(values.end(), frame.values.begin() + 1, frame.values.end());
    const std::size_t at = mask.size();
    mask.resize(at + fap_count);
    for (int fap = 1; fap <= fap_count; ++fap) mask[at + std::size_t(fap - 1)] = frame.has(fap);
    if (const auto& v = frame.viseme) visemes.push_back({index, v->select1, v->select2, v->blend, v->def});
    if (const auto& e = frame.expression)
      expressions.push_back({index, e->select1, e->intensity1, e->select2, e->intensity2, e->init_face, e->def});
  }
  std::size_t size() const { return numbers.size(); }

  py::dict to_python() {
    const auto frames = static_cast<py::ssize_t>(numbers.size());
    py::dict result;
    result["values"] = owned_array(std::move(values), {frames, columns});
    result["mask"] = owned_bool_array(std::move(mask), {frames, columns});
    result["frame_numbers"] = owned_array(std::move(numbers), {frames});
    result["visemes"] = visemes;
    result["expressions"] = expressions;
    return result;
  }
};

}  // namespace

py::dict stream_to_python(const FapStream& stream) {
  FrameColumns columns;
  columns.reserve(stream.frames.size());
  for (const FapFrame& frame : stream.frames) columns.add(frame);
  py::dict result = columns.to_python();
  result["fps"] = stream.header.fps;
  result["name"] = stream.header.name;
  return result;
}

namespace {

// What a header's frame count lets a reader reserve: no more than the file can hold (a
// frame takes at least a 136-byte mask line and a frame number), so a false claim costs nothing.
std::size_t frames_to_reserve(const FapHeader& header, const std::string& path) {
  std::error_code failed;
  const auto size = path == "-" ? 0 : std::filesystem::file_size(path, failed);
  if (failed || !header.declared_frames || *header.declared_frames <= 0) return 0;
  return std::min<std::size_t>(std::size_t(*header.declared_frames), std::size_t(size / 138));
}

py::dict header_dict(const FapHeader& header) {
  py::dict result;
  result["version"] = header.version;
  result["name"] = header.name;
  result["fps"] = header.fps;
  result["declared_frames"] = header.declared_frames;
  result["has_header"] = header.present;
  return result;
}

void add_dialect(py::dict& result, const FapDialect& dialect) {
  result["dialect"] = dialect_name(dialect);
  result["quirks"] = quirks(dialect);
}

py::dict read_whole(const std::string& path, const std::optional<std::string>& unmasked) {
  Warnings warnings;
  FrameColumns columns;
  FapHeader header;
  FapDialect dialect;
  {
    py::gil_scoped_release released;
    FapReader reader(path, {warnings.sink(), enum_named<UnmaskedPolicy>(unmasked, "unmasked")});
    columns.reserve(frames_to_reserve(reader.header(), path));
    FapFrame frame;
    while (reader.next(frame)) columns.add(frame);
    header = reader.header();
    dialect = reader.dialect();
  }
  warnings.emit();
  py::dict result = columns.to_python();
  result["header"] = header_dict(header);
  add_dialect(result, dialect);
  return result;
}

// Chunks of at most `frames` frames, each a dict like read_whole's without the header.
class ChunkReader {
 public:
  ChunkReader(const std::string& path, std::size_t frames, const std::optional<std::string>& unmasked)
      : frames_(frames) {
    if (frames == 0) throw InvalidArgument({}, "chunk_frames must be at least 1");
    py::gil_scoped_release released;
    reader_ = std::make_unique<FapReader>(path, ReadOptions{warnings_.sink(), enum_named<UnmaskedPolicy>(unmasked, "unmasked")});
  }

  py::dict next() {
    FrameColumns columns;
    {
      py::gil_scoped_release released;
      columns.reserve(frames_);
      FapFrame frame;
      while (!finished_ && columns.size() < frames_) {
        if (reader_->next(frame))
          columns.add(frame);
        else
          finished_ = true;
      }
    }
    warnings_.emit();
    warnings_ = {};
    if (columns.size() == 0) throw py::stop_iteration();
    const std::size_t frames = columns.size();
    py::dict chunk = columns.to_python();
    chunk["first_index"] = read_;
    read_ += frames;
    return chunk;
  }

  py::dict header() const { return header_dict(reader_->header()); }

 private:
  std::size_t frames_;
  std::size_t read_ = 0;
  bool finished_ = false;
  Warnings warnings_;
  std::unique_ptr<FapReader> reader_;
};

void write_stream(const std::string& path, py::array_t<double, py::array::c_style | py::array::forcecast> values,
                  std::optional<py::array_t<bool, py::array::c_style | py::array::forcecast>> mask, double fps,
                  const std::string& dialect, const std::string& name,
                  std::optional<py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>> frame_numbers) {
  if (values.ndim() != 2 || values.shape(1) != columns)
    throw InvalidArgument({path}, "values must be an array of frames x 68 (FAP n in column n - 1)");
  const auto frames = values.shape(0);
  if (mask && (mask->ndim() != 2 || mask->shape(0) != frames || mask->shape(1) != columns))
    throw InvalidArgument({path}, "mask must have the shape of values");
  if (frame_numbers && (frame_numbers->ndim() != 1 || frame_numbers->shape(0) != frames))
    throw InvalidArgument({path}, "frame_numbers must hold one number per frame");
  FapHeader header;
  header.present = true;
  header.name = name;
  header.fps = fps;
  WriteOptions options;
  options.dialect = parse_enum_or_throw<FapOutputDialect>(dialect, "dialect");
  Warnings warnings;
  options.warnings = warnings.sink();
  {
    const double* value = values.data();
    const bool* masked = mask ? mask->data() : nullptr;
    const std::int64_t* number = frame_numbers ? frame_numbers->data() : nullptr;
    py::gil_scoped_release released;
    FapWriter writer(path, header, options);
    for (py::ssize_t i = 0; i < frames; ++i)
      writer.write(frame_of_row(value + i * columns, masked ? masked + i * columns : nullptr, number ? number[i] : i));
    writer.finish();
  }
  warnings.emit();
}

py::dict validate(const std::string& path) {
  ValidationReport report;
  {
    py::gil_scoped_release released;
    report = validate_fap_file(path);
  }
  py::list findings;
  for (const Finding& finding : report.findings) {
    py::dict item;
    item["code"] = std::string(finding.id());
    item["severity"] = finding.severity() == Severity::error ? "error" : "warning";
    item["file"] = finding.where.file;
    item["line"] = finding.where.line;
    item["column"] = finding.where.column;
    item["message"] = finding.message;
    item["occurrences"] = finding.occurrences;
    item["text"] = finding_line(finding);
    findings.append(item);
  }
  py::dict result;
  result["file"] = report.file;
  result["frames"] = report.frames;
  result["findings"] = findings;
  result["summary"] = summary_line(report);
  result["strict_summary"] = summary_line(report, true);
  return result;
}

// fapkit compare: the per-FAP differences over the frames both streams have.
py::dict compare(const std::string& a, const std::string& b, double tolerance) {
  if (!(tolerance >= 0)) throw InvalidArgument({}, "tolerance must be 0 or more");
  Warnings warnings;
  FapComparison comparison;
  {
    py::gil_scoped_release released;
    ReadOptions options;
    options.warnings = warnings.sink();
    comparison = compare_fap_files(a, b, options);
  }
  warnings.emit();
  py::list faps, worst;
  for (const FapDifference& d : comparison.faps)
    faps.append(py::dict(py::arg("fap") = d.fap, py::arg("rms") = d.rms, py::arg("max") = d.max,
                         py::arg("worst_frame") = d.max > 0 ? py::object(py::int_(d.worst_frame)) : py::object(py::none())));
  for (const FrameDifference& f : comparison.worst_frames)
    worst.append(py::dict(py::arg("number") = f.number, py::arg("fap") = f.fap, py::arg("difference") = f.difference));
  return py::dict(py::arg("frames_a") = comparison.frames_a, py::arg("frames_b") = comparison.frames_b,
                  py::arg("common_frames") = comparison.common_frames, py::arg("faps") = faps,
                  py::arg("worst_frames") = worst, py::arg("record_mismatches") = comparison.record_mismatches,
                  py::arg("max_difference") = comparison.max_difference,
                  py::arg("within") = comparison.within(tolerance));
}

// The C++ streaming reader alone, frame by frame into one FapFrame: the baseline that
// bench/bench_python.py compares read_fap with.
std::size_t stream_frames(const std::string& path) {
  py::gil_scoped_release released;
  FapReader reader(path);
  FapFrame frame;
  std::size_t frames = 0;
  while (reader.next(frame)) ++frames;
  return frames;
}

}  // namespace

void bind_streams(py::module_& module) {
  module.attr("fap_count") = fap_count;
  module.def("_stream_frames", &stream_frames, py::arg("path"));
  module.def("_read_fap", &read_whole, py::arg("path"), py::arg("unmasked") = py::none());
  py::class_<ChunkReader>(module, "_ChunkReader")
      .def(py::init<const std::string&, std::size_t, const std::optional<std::string>&>(), py::arg("path"),
           py::arg("chunk_frames"), py::arg("unmasked") = py::none())
      .def("next", &ChunkReader::next)
      .def("header", &ChunkReader::header);
  module.def("_write_fap", &write_stream, py::arg("path"), py::arg("values"), py::arg("mask"), py::arg("fps"),
             py::arg("dialect"), py::arg("name"), py::arg("frame_numbers"));
  module.def("_validate", &validate, py::arg("path"));
  module.def("_compare", &compare, py::arg("a"), py::arg("b"), py::arg("tolerance"));
}

}  // namespace fapkit::python
