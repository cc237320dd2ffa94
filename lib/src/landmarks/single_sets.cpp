#include "landmarks/single_sets.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/json_input.hpp"
#include "core/text_input.hpp"

namespace fapkit::detail {
namespace {

// Image coordinates (y down) in fapkit's frame (y up): only y changes sign, since +x of a
// non-mirrored image already points to the subject's left.
Vec2 from_image(double x, double y) { return {x, -y}; }

[[noreturn]] void fail_at(const std::string& file, int line, int column, const std::string& message) {
  throw ParseError({file, line, column}, message);
}

bool is_name(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// Numbers of a whitespace-separated coordinate line: two, or three when allowed.
std::vector<double> coordinates(const TextLine& line, const std::string& file, std::size_t most) {
  const auto tokens = tokenize(line.text, " \t\r");
  if (tokens.size() < 2 || tokens.size() > most)
    fail_at(file, line.number, tokens.empty() ? 1 : tokens.front().column,
            fmt::format("expected {} numbers \"x y{}\", found {} field{}", most == 2 ? "two" : "two or three",
                        most == 2 ? "" : " [z]", tokens.size(), tokens.size() == 1 ? "" : "s"));
  std::vector<double> values;
  for (const Token& token : tokens) {
    auto value = parse_double(token.text);
    if (!value) fail_at(file, line.number, token.column, fmt::format("expected a number, found {}", shown(token.text)));
    values.push_back(*value);
  }
  return values;
}

}  // namespace

LandmarkFrame parse_pts(std::string_view text, const std::string& file, const LandmarkReadOptions& options) {
  LandmarkFrame frame;
  std::optional<long long> declared;
  int declared_line = 0, open_line = 0;
  enum class State { header, points, after, other_block } state = State::header;
  std::size_t columns = 0;
  bool warned_block = false;
  const auto lines = split_lines(text);
  for (const TextLine& line : lines) {
    const std::string_view content = trim(line.text);
    if (content.empty()) continue;
    switch (state) {
      case State::header: {
        if (content == "{") {
          state = State::points;
          open_line = line.number;
          break;
        }
        const std::size_t colon = content.find(':');
        if (colon == std::string_view::npos || !is_name(trim(content.substr(0, colon))))
          fail_at(file, line.number, 1, "expected a header line \"name: value\" (version:, n_points:) or '{'");
        const std::string_view key = trim(content.substr(0, colon));
        if (key == "n_points" || key == "npoints") {
          auto count = parse_int(trim(content.substr(colon + 1)));
          if (!count || *count < 0) fail_at(file, line.number, int(colon) + 2, "expected a point count after n_points:");
          declared = *count;
          declared_line = line.number;
        }
        break;
      }
      case State::points: {
        if (content == "}") {
          state = State::after;
          frame.where = {file, line.number, 0};
          break;
        }
        const auto values = coordinates(line, file, 3);
        if (columns == 0) {
          columns = values.size();
          if (columns == 3)
            warn(options.warnings, "W-PTS-3D", {file, line.number, 0}, "points with three coordinates: z is not used");
        } else if (values.size() != columns) {
          fail_at(file, line.number, 1, fmt::format("expected {} numbers like the lines before", columns));
        }
        frame.points.emplace_back(from_image(values[0], values[1]));
        break;
      }
      case State::after:
        if (content.back() != ':' || !is_name(trim(content.substr(0, content.size() - 1))))
          fail_at(file, line.number, 1, "expected the end of the file or another block (\"name:\" then '{ ... }')");
        if (!warned_block) {
          warn(options.warnings, "W-PTS-BLOCK", {file, line.number, 0},
               fmt::format("block {} after the points skipped", shown(content)));
          warned_block = true;
        }
        state = State::other_block;
        break;
      case State::other_block:
        if (content == "}") state = State::after;
        break;
    }
  }
  const int last = lines.empty() ? 1 : lines.back().number;
  if (state == State::header) fail_at(file, last, 0, "expected '{' opening the points of a .pts file");
  if (state == State::points || state == State::other_block)
    fail_at(file, last, 0, fmt::format("the block opened at line {} is not closed by '}}'", open_line));
  if (frame.points.empty()) fail_at(file, frame.where.line, 0, "the points block is empty");
  if (declared && std::size_t(*declared) != frame.points.size())
    fail_at(file, frame.where.line, 0,
            fmt::format("n_points (line {}) declares {} points, the block holds {}", declared_line, *declared,
                        frame.points.size()));
  return frame;
}

LandmarkFrame parse_xy(std::string_view text, const std::string& file) {
  LandmarkFrame frame;
  for (const TextLine& line : split_lines(text)) {
    if (trim(line.text).empty()) continue;
    const auto values = coordinates(line, file, 2);
    frame.points.emplace_back(from_image(values[0], values[1]));
    frame.where = {file, line.number, 0};
  }
  if (frame.points.empty()) fail_at(file, 1, 0, "no \"x y\" line");
  return frame;
}

FeaturePointRows::FeaturePointRows(const std::vector<Field>& header, const std::string& file, int line, bool with_frame)
    : file_(file), first_(with_frame ? 1 : 0) {
  const std::vector<std::string_view> expected = with_frame ? std::vector<std::string_view>{"frame", "fp", "x", "y"}
                                                            : std::vector<std::string_view>{"fp", "x", "y"};
  const bool with_z = header.size() == expected.size() + 1 && header.back().text == "z";
  bool matches = header.size() == expected.size() || with_z;
  for (std::size_t i = 0; matches && i < expected.size(); ++i) matches = header[i].text == expected[i];
  if (!matches)
    fail_at(file, line, 1, fmt::format("expected the header \"{},x,y\" or \"{},x,y,z\"", with_frame ? "frame,fp" : "fp",
                                       with_frame ? "frame,fp" : "fp"));
  fields_ = header.size();
}

void FeaturePointRows::begin(LandmarkFrame& frame) {
  frame.points.assign(feature_point_count, std::nullopt);
  lines_.fill(0);
}

void FeaturePointRows::add(const std::vector<Field>& row, int line, LandmarkFrame& frame) {
  const Field& id = row[first_];
  const int point = feature_point_index(id.text);
  if (point < 0)
    fail_at(file_, line, id.column, fmt::format("expected a feature point id (\"2.1\" .. \"11.6\"), found {}", shown(id.text)));
  if (lines_[std::size_t(point)] > 0)
    fail_at(file_, line, id.column,
            fmt::format("feature point {} is given twice in one set (first at line {})", id.text, lines_[std::size_t(point)]));
  lines_[std::size_t(point)] = line;
  const double x = number_field(row[first_ + 1], file_, line, "x");
  const double y = number_field(row[first_ + 2], file_, line, "y");
  if (row.size() > first_ + 3) number_field(row[first_ + 3], file_, line, "z");
  frame.points[std::size_t(point)] = Vec2{x, y};
  frame.where = {file_, line, 0};
}

LandmarkFrame parse_fp_csv(std::string_view text, const std::string& file) {
  const auto lines = split_lines(text);
  std::vector<Field> fields;
  auto next = lines.begin();
  while (next != lines.end() && trim(next->text).empty()) ++next;
  if (next == lines.end()) fail_at(file, 1, 0, "expected the header \"fp,x,y\"");
  split_fields(next->text, fields);
  FeaturePointRows rows(fields, file, next->number, false);
  LandmarkFrame frame;
  rows.begin(frame);
  for (++next; next != lines.end(); ++next) {
    if (trim(next->text).empty()) continue;
    split_fields(next->text, fields);
    if (fields.size() != rows.fields())
      fail_at(file, next->number, 1, fmt::format("expected {} fields like the header, found {}", rows.fields(), fields.size()));
    rows.add(fields, next->number, frame);
  }
  if (frame.count() == 0) fail_at(file, lines.back().number, 0, "no feature point row after the header");
  return frame;
}

namespace {

// Normalised coordinates in pixels (y down), then in fapkit's frame.
struct ImageScale {
  double width = 1, height = 1;
  ImageScale(const LandmarkReadOptions& options, const std::string& file) {
    if (options.image_size) {
      width = options.image_size->width, height = options.image_size->height;
    } else {
      warn(options.warnings, "W-MEDIAPIPE-ASPECT", {file},
           "no image size given: x and y are taken as fractions of a square image");
    }
  }
  Vec2 operator()(double x, double y) const { return from_image(x * width, y * height); }
};

// The protobuf text format as MediaPipe writes a NormalizedLandmarkList: names, ':', '{', '}',
// numbers; '#' comments to the end of the line.
class ProtoText {
 public:
  struct Token {
    std::string_view text;
    int line = 0, column = 0;
  };
  ProtoText(std::string_view text, const std::string& file) : file_(file) {
    const auto lines = split_lines(text);
    for (const TextLine& line : lines) {
      std::string_view rest = line.text;
      if (std::size_t hash = rest.find('#'); hash != std::string_view::npos) rest = rest.substr(0, hash);
      std::size_t at = 0;
      while (at < rest.size()) {
        const char c = rest[at];
        if (c == ' ' || c == '\t' || c == '\r') {
          ++at;
          continue;
        }
        std::size_t end = at + 1;
        if (c != '{' && c != '}' && c != ':')
          while (end < rest.size() && std::string_view(" \t\r{}:").find(rest[end]) == std::string_view::npos) ++end;
        tokens_.push_back({rest.substr(at, end - at), line.number, int(at) + 1});
        at = end;
      }
    }
    end_line_ = lines.empty() ? 1 : lines.back().number;
  }
  bool done() const { return next_ >= tokens_.size(); }
  const Token& take(std::string_view expected) {
    if (done()) fail_at(file_, end_line_, 0, fmt::format("expected {}, found the end of the file", expected));
    return tokens_[next_++];
  }
  [[noreturn]] void fail(const Token& token, std::string_view expected) const {
    fail_at(file_, token.line, token.column, fmt::format("expected {}, found {}", expected, shown(token.text)));
  }

 private:
  const std::string& file_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  int end_line_ = 1;
};

constexpr std::string_view landmark_fields[] = {"x", "y", "z", "visibility", "presence"};

}  // namespace

LandmarkFrame parse_mediapipe_text(std::string_view text, const std::string& file, const LandmarkReadOptions& options) {
  ProtoText tokens(text, file);
  const ImageScale scale(options, file);
  LandmarkFrame frame;
  while (!tokens.done()) {
    const auto& block = tokens.take("'landmark {'");
    if (block.text != "landmark") tokens.fail(block, "'landmark {'");
    if (const auto& open = tokens.take("'{'"); open.text != "{") tokens.fail(open, "'{' after landmark");
    std::array<std::optional<double>, std::size(landmark_fields)> values;
    while (true) {
      const auto& name = tokens.take("a field (x, y, z, visibility, presence) or '}'");
      if (name.text == "}") {
        frame.where = {file, name.line, 0};
        break;
      }
      const auto known = std::find(std::begin(landmark_fields), std::end(landmark_fields), name.text);
      if (known == std::end(landmark_fields)) tokens.fail(name, "a field (x, y, z, visibility, presence) or '}'");
      auto& value = values[std::size_t(known - std::begin(landmark_fields))];
      if (value) fail_at(file, name.line, name.column, fmt::format("field {} is given twice in one landmark", name.text));
      if (const auto& colon = tokens.take("':'"); colon.text != ":") tokens.fail(colon, "':' after the field name");
      const auto& number = tokens.take("a number");
      value = parse_double(number.text);
      if (!value) tokens.fail(number, "a number");
    }
    if (!values[0] || !values[1])
      fail_at(file, block.line, block.column,
              fmt::format("landmark {} has no {}", frame.points.size(), values[0] ? "y" : "x"));
    frame.points.emplace_back(scale(*values[0], *values[1]));
  }
  if (frame.points.empty()) fail_at(file, 1, 0, "expected 'landmark {' blocks");
  return frame;
}

LandmarkFrame parse_mediapipe_json(std::string_view text, const std::string& file, const LandmarkReadOptions& options) {
  const JsonInput json(text, file);
  const JsonValue* list = &json.root();
  if (list->kind == JsonValue::Kind::object) {
    list = list->member("landmark");
    if (!list) json.fail(json.root(), "expected a member \"landmark\" (a NormalizedLandmarkList)");
  }
  if (list->kind != JsonValue::Kind::array)
    json.fail(*list, fmt::format("expected an array of landmarks, found {}", to_string(list->kind)));
  if (list->items.empty()) json.fail(*list, "the landmark array is empty");
  const ImageScale scale(options, file);
  LandmarkFrame frame;
  for (const JsonValue& item : list->items) {
    if (item.kind != JsonValue::Kind::object)
      json.fail(item, fmt::format("expected a landmark object {{\"x\": .., \"y\": ..}}, found {}", to_string(item.kind)));
    std::array<double, 2> xy{};
    for (std::size_t axis = 0; axis < 2; ++axis) {
      const JsonValue* value = item.member(landmark_fields[axis]);
      if (!value) json.fail(item, fmt::format("landmark {} has no \"{}\"", frame.points.size(), landmark_fields[axis]));
      if (value->kind != JsonValue::Kind::number)
        json.fail(*value, fmt::format("expected a number for \"{}\", found {}", landmark_fields[axis], to_string(value->kind)));
      xy[axis] = value->number;
    }
    frame.points.emplace_back(scale(xy[0], xy[1]));
    frame.where = json.where(item);
  }
  frame.where.column = 0;
  return frame;
}

}  // namespace fapkit::detail
