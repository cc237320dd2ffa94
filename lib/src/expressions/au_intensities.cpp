#include "fapkit/expressions/au_intensities.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/line_source.hpp"
#include "core/text_input.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "landmarks/fields.hpp"

namespace fapkit {

namespace {

using detail::Field;

constexpr std::size_t longest_line = 1 << 16;  // an OpenFace row with every block is about 10 KB
constexpr int none = -1;

struct AuColumn {
  int column = 0;       // field index
  std::size_t unit = 0;  // library index
  double scale = 1;     // file value x scale = intensity
  double high = 1;      // the file's scale: 0..high
};

}  // namespace

std::string_view to_string(AuCsvKind kind) {
  switch (kind) {
    case AuCsvKind::openface: return "openface";
    case AuCsvKind::pyfeat: return "pyfeat";
    case AuCsvKind::plain: return "plain";
  }
  return "";
}

struct AuIntensityReader::Impl {
  std::string name;
  std::unique_ptr<std::ifstream> file;
  std::optional<detail::LineSource> lines;
  AuCsvKind kind = AuCsvKind::plain;
  std::vector<std::string> header;
  std::vector<Field> fields;
  std::vector<AuColumn> columns;
  std::vector<int> units;
  int frame = none, timestamp = none, success = none, face_score = none, face_id = none;
  int line = 0;
  long long rows = 0;
  std::optional<long long> previous, first_face;
  WarningSink warnings;
  long long other_faces = 0;
  int first_other = 0;

  bool read_line(std::string_view& text) {
    bool newline = false;
    const auto status = lines->next(text, newline);
    if (status == detail::LineSource::Status::end) return false;
    ++line;
    if (status == detail::LineSource::Status::too_long)
      throw ParseError({name, line, 1}, fmt::format("line longer than {} bytes", longest_line));
    return true;
  }

  void read_header() {
    std::string_view text;
    if (!read_line(text)) throw ParseError({name, 1, 1}, "empty file: expected a header of action-unit columns");
    detail::split_fields(detail::without_bom(text), fields);
    bool openface = false, pyfeat = false;
    for (const Field& field : fields) {
      header.emplace_back(field.text);
      if (field.text.ends_with("_r") && action_unit_number(field.text)) openface = true;
      if (field.text == "FaceScore" || field.text == "FaceRectX") pyfeat = true;
    }
    kind = openface ? AuCsvKind::openface : pyfeat ? AuCsvKind::pyfeat : AuCsvKind::plain;
    const bool has_frame = std::any_of(fields.begin(), fields.end(), [](const Field& f) { return f.text == "frame"; });
    if (kind == AuCsvKind::plain && !has_frame)
      throw ParseError({name, 1, 1},
                       "not an action-unit CSV: expected OpenFace's AU01_r.. columns, py-feat's (FaceScore, AU01..) "
                       "or frame,AU01,AU02,...");
    std::vector<std::string> unused;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const Field& field = fields[i];
      const int column = int(i);
      if (field.text == "frame") { frame = column; continue; }
      if (field.text == "timestamp") { timestamp = column; continue; }
      if (field.text == "success") { success = column; continue; }
      if (field.text == "FaceScore") { face_score = column; continue; }
      if (field.text == "face_id") { face_id = column; continue; }
      // fapkit aus's own CSV: its input and residual, and the per-side columns (AU12L, AU12R) of the
      // units whose bilateral column is read.
      if (kind == AuCsvKind::plain && (field.text == "input" || field.text == "residual")) continue;
      const std::optional<int> au = action_unit_number(field.text);
      const std::size_t digits_end = std::min(field.text.find_first_not_of("0123456789", 2), field.text.size());
      const std::string_view suffix = au ? field.text.substr(digits_end) : std::string_view{};
      if (kind == AuCsvKind::plain && au && (suffix == "L" || suffix == "R")) continue;
      const bool is_unit = au && (kind == AuCsvKind::openface ? suffix == "_r" : suffix.empty());
      if (!is_unit) {
        if (kind == AuCsvKind::plain)
          throw ParseError({name, 1, field.column},
                           fmt::format("unknown column {}: a plain action-unit CSV holds frame, then AU01, AU02, ...",
                                       detail::shown(field.text)));
        continue;  // OpenFace's and py-feat's other blocks
      }
      const std::optional<std::size_t> unit = library_action_unit_index(*au);
      if (!unit) {
        if (kind == AuCsvKind::plain)
          throw ParseError({name, 1, field.column},
                           fmt::format("{} has no table in the action-unit library", detail::shown(field.text)));
        unused.emplace_back(field.text);
        continue;
      }
      for (const AuColumn& earlier : columns)
        if (earlier.unit == *unit && kind == AuCsvKind::plain)
          throw ParseError({name, 1, field.column}, fmt::format("{} is given twice", detail::shown(field.text)));
      const double high = kind == AuCsvKind::openface ? 5 : 1;
      columns.push_back({column, *unit, 1 / high, high});
      units.push_back(*au);
    }
    if (columns.empty()) throw ParseError({name, 1, 1}, "no action-unit column the library has a table for");
    if (!unused.empty() && warnings) {
      std::string list;
      for (const std::string& u : unused) list += (list.empty() ? "" : ", ") + u;
      warnings({"W-AU-UNUSED", {name, 1, 0}, fmt::format("columns {} ignored: the action-unit library has no table for them", list)});
    }
  }

  double field_number(int column, std::string_view what) const {
    return detail::number_field(fields[std::size_t(column)], name, line, what);
  }

  bool next(AuIntensityFrame& out) {
    std::string_view text;
    while (read_line(text)) {
      if (detail::trim(text).empty()) continue;
      detail::split_fields(text, fields);
      if (fields.size() != header.size())
        throw ParseError({name, line, 1}, fmt::format("{} fields where the header has {}", fields.size(), header.size()));
      if (face_id != none) {
        const long long id = detail::count_field(fields[std::size_t(face_id)], name, line, "face_id");
        if (!first_face) first_face = id;
        if (id != *first_face) {
          if (other_faces++ == 0) first_other = line;
          continue;
        }
      }
      long long number_here = rows;
      if (frame != none) number_here = detail::count_field(fields[std::size_t(frame)], name, line, "frame");
      if (kind == AuCsvKind::pyfeat && previous && number_here == *previous && frame != none) {
        if (other_faces++ == 0) first_other = line;  // a second face of the frame
        continue;
      }
      if (previous && number_here != *previous + 1) {
        const Field& at = fields[std::size_t(frame)];
        throw ParseError({name, line, at.column},
                         number_here > *previous + 1
                             ? fmt::format("frames missing: frame {} follows frame {}", number_here, *previous)
                             : fmt::format("frame {} after frame {}: frames must count up by one", number_here, *previous));
      }
      previous = number_here;
      ++rows;
      out.number = number_here;
      out.line = line;
      out.time = timestamp != none ? field_number(timestamp, "timestamp") : 0.0;
      out.face = true;
      if (success != none) out.face = field_number(success, "success") != 0;
      if (face_score != none) {
        const auto score = detail::parse_double(fields[std::size_t(face_score)].text);
        out.face = score && std::isfinite(*score);
      }
      out.intensity.fill(0);
      if (!out.face) return true;
      for (const AuColumn& column : columns) {
        const Field& field = fields[std::size_t(column.column)];
        const std::string& what = header[std::size_t(column.column)];
        const double value = detail::number_field(field, name, line, what);
        if (!(value >= 0 && value <= column.high))
          throw ParseError({name, line, field.column},
                           fmt::format("{} {} is outside the {} scale 0..{}", what, detail::shown(field.text),
                                       kind == AuCsvKind::openface ? "OpenFace" : kind == AuCsvKind::pyfeat ? "py-feat" : "intensity",
                                       column.high));
        double& intensity = out.intensity[column.unit];
        intensity = std::max(intensity, value * column.scale);  // AU43 and AU45 share a table
      }
      return true;
    }
    if (other_faces > 0 && warnings) {
      warnings({"W-AU-OTHER-FACES", {name, first_other, 0},
                fmt::format("{} row{} of other faces skipped (the first face is read)", other_faces, other_faces == 1 ? "" : "s")});
      other_faces = 0;
    }
    return false;
  }
};

AuIntensityReader::AuIntensityReader(const std::string& path, const WarningSink& warnings) : impl_(std::make_unique<Impl>()) {
  impl_->name = path;
  impl_->warnings = warnings;
  std::istream& in = detail::open_input(path, impl_->file);
  impl_->lines.emplace(in, impl_->name, longest_line);
  impl_->read_header();
}

AuIntensityReader::~AuIntensityReader() = default;

AuCsvKind AuIntensityReader::kind() const { return impl_->kind; }
const std::string& AuIntensityReader::name() const { return impl_->name; }
const std::vector<int>& AuIntensityReader::units() const { return impl_->units; }
bool AuIntensityReader::next(AuIntensityFrame& frame) { return impl_->next(frame); }

}  // namespace fapkit
