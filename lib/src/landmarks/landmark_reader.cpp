#include "fapkit/landmarks/landmark_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/line_source.hpp"
#include "core/file_kind_registry.hpp"
#include "faces/face_file_kinds.hpp"
#include "fapkit/core/file_kind.hpp"
#include "core/text_input.hpp"
#include "landmarks/fields.hpp"
#include "landmarks/openface_csv.hpp"
#include "landmarks/single_sets.hpp"

namespace fapkit {
namespace {

// A file that holds one set is read whole; beyond this it is no landmark set.
constexpr std::size_t max_single_set_bytes = 64 << 20;

constexpr std::string_view expected_formats =
    "a .pts file (\"version: 1\", \"n_points: N\", '{'), lines of \"x y\", a CSV with the header \"fp,x,y\" or "
    "\"frame,fp,x,y\", an OpenFace CSV (\"frame, ..., x_0, ...\"), or a MediaPipe landmark list (\"landmark {\" "
    "blocks or JSON)";

bool is_skipped_at_start(std::string_view line) {
  const std::string_view content = detail::trim(line);
  return content.empty() || content.front() == '#';
}

constexpr std::string_view txt_extensions[] = {".txt"};
constexpr std::string_view csv_extensions[] = {".csv"};
constexpr FileKind pts_kind{"landmarks_pts", FileFamily::landmarks, int(LandmarkFormat::pts), "a landmark set (.pts)", {}};
constexpr FileKind xy_kind{"landmarks_xy", FileFamily::landmarks, int(LandmarkFormat::xy), "a landmark set (x y lines)",
                           txt_extensions};
constexpr FileKind sequence_kind{"landmarks_sequence", FileFamily::landmarks, int(LandmarkFormat::fp_sequence),
                                 "a feature-point landmark sequence (frame,fp,x,y)", csv_extensions};
constexpr FileKind openface_kind{"landmarks_openface", FileFamily::landmarks, int(LandmarkFormat::openface),
                                 "an OpenFace landmark track (CSV)", csv_extensions};
constexpr FileKind mediapipe_text_kind{"landmarks_mediapipe_text", FileFamily::landmarks,
                                       int(LandmarkFormat::mediapipe_text), "MediaPipe landmarks (text)", {}};
constexpr FileKind mediapipe_json_kind{"landmarks_mediapipe_json", FileFamily::landmarks,
                                       int(LandmarkFormat::mediapipe_json), "MediaPipe landmarks (JSON)", {}};

// "x y" lines: the first two say so (a damaged FAP header of two numbers has a mask line next).
detail::Sniffed sniff_xy(const detail::FileHead& head) {
  auto is_point = [](std::string_view text) {
    const auto tokens = detail::tokenize(text);
    return tokens.size() == 2 && detail::parse_double(tokens[0].text) && detail::parse_double(tokens[1].text);
  };
  const bool points = is_point(head.first_line) && (head.next_line.empty() || is_point(head.next_line));
  return points ? detail::Sniffed{detail::Evidence::numbers} : detail::Sniffed{};
}

}  // namespace

namespace detail {

extern "C" void fapkit_register_landmark_file_kinds(FileKindRegistry& registry) {
  registry.add(pts_kind, [](const FileHead& head) {
    if (head.header == "{") return Sniffed{Evidence::first_line, 1};  // a .pts file without header lines
    return first_line_starts_with(head, {"version:", "n_points:", "npoints:"});  // npoints: OpenFace's
  });
  registry.add(xy_kind, sniff_xy);
  registry.add(sequence_kind, [](const FileHead& head) { return first_line_starts_with(head, {"frame,fp,"}); });
  // FeatureExtraction's header starts "frame,", FaceLandmarkImg's "face,".
  registry.add(openface_kind, [](const FileHead& head) { return first_line_starts_with(head, {"frame,", "face,"}); });
  registry.add(mediapipe_text_kind, [](const FileHead& head) { return first_line_starts_with(head, {"landmark{"}); });
  registry.add(mediapipe_json_kind, [](const FileHead& head) {
    const bool json = head.header != "{" && (head.header.starts_with('{') || head.header.starts_with('['));
    return json ? Sniffed{Evidence::first_line, 1} : Sniffed{};
  });
}

}  // namespace detail

LandmarkFormat detect_landmark_format(std::string_view start, const std::string& name) {
  const FileKind& kind = detect_file_kind(start);
  if (kind.family == FileFamily::landmarks) return LandmarkFormat(kind.format);
  if (&kind == &detail::face_csv_kind) return LandmarkFormat::fp_csv;  // a face CSV is a feature-point set
  require_family(kind, FileFamily::landmarks, name);  // a file of another kind says what it is
  bool comments = false;
  for (const detail::TextLine& line : detail::split_lines(start)) {
    if (is_skipped_at_start(line.text)) {
      comments = comments || !detail::trim(line.text).empty();
      continue;
    }
    throw ParseError({name, line.number, 1}, fmt::format("not a landmark file: expected {}", expected_formats));
  }
  throw ParseError({name, 1, 0}, fmt::format("{}: expected {}", comments ? "only comments" : "empty", expected_formats));
}

struct LandmarkReader::Impl {
  Impl(std::istream& in, std::string name_, LandmarkReadOptions options_)
      : name(std::move(name_)), options(std::move(options_)), source(in, name, max_landmark_line_length) {
    start();
  }
  Impl(const std::string& path, LandmarkReadOptions options_)
      : name(path), options(std::move(options_)), source(detail::open_input(path, file), name, max_landmark_line_length) {
    // Pictures and videos are binary: told by their first bytes before any line is read.
    const FileKind& kind = path == "-" ? unknown_file_kind() : detect_file_kind_of(path);
    if (kind.family == FileFamily::image || kind.family == FileFamily::video) {
      if (!options.detector) require_family(kind, FileFamily::landmarks, name);
      detected = options.detector(path, options);
      format = LandmarkFormat::detected;
      return;
    }
    start();
  }

  // Reads up to the first meaningful line, which tells the format.
  void start() {
    std::string head;
    while (read_line()) {
      head.append(line == 1 ? detail::without_bom(line_text) : line_text).push_back('\n');
      if (is_skipped_at_start(line_text)) continue;
      format = options.format ? *options.format : detect_landmark_format(head, name);
      break;
    }
    if (!format) format = detect_landmark_format(head, name);  // throws: empty or only comments
    if (*format == LandmarkFormat::openface || *format == LandmarkFormat::fp_sequence) {
      detail::split_fields(detail::without_bom(line_text), fields);
      if (*format == LandmarkFormat::openface)
        openface.emplace(fields, name, line, options);
      else
        feature_points.emplace(fields, name, line, true);
    } else {
      single_text = std::move(head);
    }
  }

  bool read_line() {
    std::string_view text;
    bool newline = false;
    const auto status = source.next(text, newline);
    if (status == detail::LineSource::Status::end) return false;
    ++line;
    if (status == detail::LineSource::Status::too_long)
      throw ParseError({name, line, int(max_landmark_line_length) + 1},
                       fmt::format("line longer than {} bytes", max_landmark_line_length));
    line_text = text;
    return true;
  }

  // A row of a sequence, or false at the end; checks its field count.
  bool read_row(std::size_t expected) {
    while (read_line()) {
      if (detail::trim(line_text).empty()) continue;
      detail::split_fields(line_text, fields);
      if (fields.size() != expected)
        throw ParseError({name, line, int(line_text.size()) + 1},
                         fmt::format("expected {} comma-separated fields like the header, found {}", expected,
                                     fields.size()));
      return true;
    }
    return false;
  }

  bool next_single(LandmarkFrame& frame) {
    if (single_done) return false;
    single_done = true;
    while (read_line()) {
      single_text.append(line_text).push_back('\n');
      if (single_text.size() > max_single_set_bytes)
        throw ParseError({name, line, 0}, fmt::format("more than {} MiB: too large for one landmark set", max_single_set_bytes >> 20));
    }
    switch (*format) {
      case LandmarkFormat::pts: frame = detail::parse_pts(single_text, name, options); break;
      case LandmarkFormat::xy: frame = detail::parse_xy(single_text, name); break;
      case LandmarkFormat::fp_csv: frame = detail::parse_fp_csv(single_text, name); break;
      case LandmarkFormat::mediapipe_text: frame = detail::parse_mediapipe_text(single_text, name, options); break;
      case LandmarkFormat::mediapipe_json: frame = detail::parse_mediapipe_json(single_text, name, options); break;
      default: break;
    }
    single_text.clear();
    return true;
  }

  bool next_openface(LandmarkFrame& frame) {
    while (read_row(openface->fields()))
      if (openface->decode(fields, line, frame)) return true;
    openface->finish(frames);
    return false;
  }

  // Rows of one frame are consecutive; the row after them (of the next frame) waits in `pending`.
  bool next_feature_points(LandmarkFrame& frame) {
    if (!pending && !read_row(feature_points->fields())) return false;
    pending = false;
    const int first_line = line;
    frame.number = frame_number();
    frame.time.reset();
    feature_points->begin(frame);
    feature_points->add(fields, line, frame);
    while (read_row(feature_points->fields())) {
      const long long number = frame_number();
      if (number == frame.number) {
        feature_points->add(fields, line, frame);
        continue;
      }
      if (number < frame.number)
        throw ParseError({name, line, fields[0].column},
                         fmt::format("frame {} after frame {} (from line {}): a frame's rows are consecutive and frame "
                                     "numbers increase",
                                     number, frame.number, first_line));
      pending = true;
      break;
    }
    return true;
  }

  long long frame_number() const {
    const auto number = detail::parse_int(fields[0].text);
    if (!number || *number < 0)
      throw ParseError({name, line, fields[0].column},
                       fmt::format("expected a frame number (0, 1, ...), found {}", detail::shown(fields[0].text)));
    return *number;
  }

  std::unique_ptr<std::ifstream> file;
  std::string name;
  LandmarkReadOptions options;
  detail::LineSource source;
  std::optional<LandmarkFormat> format;
  int line = 0;
  std::string_view line_text;
  std::vector<detail::Field> fields;
  std::string single_text;
  bool single_done = false, pending = false;
  std::optional<detail::OpenFaceRows> openface;
  std::optional<detail::FeaturePointRows> feature_points;
  std::unique_ptr<DetectedLandmarks> detected;
  long long frames = 0;
};

LandmarkReader::LandmarkReader(std::istream& in, std::string name, LandmarkReadOptions options)
    : impl_(std::make_unique<Impl>(in, std::move(name), std::move(options))) {}
LandmarkReader::LandmarkReader(const std::string& path, LandmarkReadOptions options)
    : impl_(std::make_unique<Impl>(path, std::move(options))) {}
LandmarkReader::~LandmarkReader() = default;

LandmarkFormat LandmarkReader::format() const { return *impl_->format; }

bool LandmarkReader::next(LandmarkFrame& frame) {
  bool got = false;
  switch (*impl_->format) {
    case LandmarkFormat::openface: got = impl_->next_openface(frame); break;
    case LandmarkFormat::fp_sequence: got = impl_->next_feature_points(frame); break;
    case LandmarkFormat::detected: got = impl_->detected->next(frame); break;
    default: got = impl_->next_single(frame); break;
  }
  if (!got) return false;
  // Huge coordinates can overflow on the way (MediaPipe's scaling, OpenFace's frontalisation).
  for (const auto& p : frame.points)
    if (p && !(std::isfinite(p->x) && std::isfinite(p->y)))
      throw ParseError(frame.where, "a coordinate is too large: the set's points must be finite");
  ++impl_->frames;
  return true;
}

long long LandmarkReader::frames_read() const { return impl_->frames; }
long long LandmarkReader::skipped() const {
  if (impl_->detected) return impl_->detected->skipped();
  return impl_->openface ? impl_->openface->skipped() : 0;
}
const std::string& LandmarkReader::name() const { return impl_->name; }

std::vector<LandmarkFrame> parse_landmarks(std::string_view text, const std::string& name,
                                           const LandmarkReadOptions& options) {
  std::istringstream in{std::string(text)};
  LandmarkReader reader(in, name, options);
  std::vector<LandmarkFrame> frames;
  LandmarkFrame frame;
  while (reader.next(frame)) frames.push_back(frame);
  return frames;
}

std::size_t LandmarkFrame::count() const {
  return std::size_t(std::count_if(points.begin(), points.end(), [](const auto& p) { return p.has_value(); }));
}

}  // namespace fapkit
