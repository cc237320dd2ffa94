#include "fapkit/expressions/labelled_pairs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "fapkit/core/io.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "landmarks/fields.hpp"

namespace fapkit {
namespace fs = std::filesystem;

namespace {

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    lines.push_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::vector<fs::path> sorted_entries(const fs::path& folder, bool directories) {
  std::vector<fs::path> entries;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error))
    if (directories ? entry.is_directory() : entry.is_regular_file()) entries.push_back(entry.path());
  if (error) throw IoError({folder.string(), 0, 0}, fmt::format("cannot list {}: {}", folder.string(), error.message()));
  std::sort(entries.begin(), entries.end());
  return entries;
}

}  // namespace

std::vector<LabelledPairFiles> read_labelled_pairs(const std::string& csv) {
  const std::string text = read_file(csv);
  const fs::path folder = fs::path(csv).parent_path();
  const std::vector<std::string_view> lines = lines_of(text);
  std::vector<detail::Field> fields;
  if (lines.empty()) throw ParseError({csv, 1, 1}, "no header: expected subject,neutral,expressive,label");
  detail::split_fields(detail::without_bom(lines[0]), fields);
  std::array<int, 4> column{-1, -1, -1, -1};
  constexpr std::array<std::string_view, 4> names{"subject", "neutral", "expressive", "label"};
  for (std::size_t f = 0; f < fields.size(); ++f)
    for (std::size_t n = 0; n < names.size(); ++n)
      if (fields[f].text == names[n]) column[n] = int(f);
  for (std::size_t n = 0; n < names.size(); ++n)
    if (column[n] < 0)
      throw ParseError({csv, 1, 1}, fmt::format("the header has no column {}: expected subject,neutral,expressive,label", names[n]));
  std::vector<LabelledPairFiles> pairs;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const int line = int(l + 1);
    detail::split_fields(lines[l], fields);
    if (fields.size() == 1 && fields[0].text.empty()) continue;  // a blank line
    std::array<std::string, 4> value;
    for (std::size_t n = 0; n < names.size(); ++n) {
      if (std::size_t(column[n]) >= fields.size())
        throw ParseError({csv, line, 1}, fmt::format("the row has {} fields, no {}", fields.size(), names[n]));
      const detail::Field& field = fields[std::size_t(column[n])];
      if (field.text.empty()) throw ParseError({csv, line, field.column}, fmt::format("the {} is empty", names[n]));
      value[n] = std::string(field.text);
    }
    const auto resolved = [&](const std::string& path) {
      return fs::path(path).is_absolute() ? path : (folder / path).lexically_normal().string();
    };
    pairs.push_back({value[0], resolved(value[1]), resolved(value[2]), value[3], {csv, line, 1}});
  }
  return pairs;
}

std::string ckplus_emotion(int code) {
  static constexpr std::array<const char*, 7> emotions{"anger", "contempt", "disgust", "fear", "happy", "sadness", "surprise"};
  if (code < 1 || code > 7) throw InvalidArgument({}, fmt::format("CK+ has no emotion code {} (1..7)", code));
  return emotions[std::size_t(code - 1)];
}

std::vector<LabelledPairFiles> ckplus_pairs(const std::string& root) {
  const fs::path emotion_root = fs::path(root) / "Emotion", landmark_root = fs::path(root) / "Landmarks";
  if (!fs::is_directory(emotion_root)) throw IoError({root, 0, 0}, fmt::format("{} has no Emotion folder (CK+ layout)", root));
  std::vector<LabelledPairFiles> pairs;
  for (const fs::path& subject : sorted_entries(emotion_root, true))
    for (const fs::path& sequence : sorted_entries(subject, true))
      for (const fs::path& file : sorted_entries(sequence, false)) {
        if (!file.filename().string().ends_with("_emotion.txt")) continue;
        const std::string text = read_file(file.string());
        char* end = nullptr;
        const double code = std::strtod(text.c_str(), &end);
        const int rounded = int(std::lround(code));
        if (end == text.c_str() || code != double(rounded) || rounded < 1 || rounded > 7)
          throw ParseError({file.string(), 1, 1}, "expected one CK+ emotion code 1..7");
        const fs::path landmarks = landmark_root / subject.filename() / sequence.filename();
        std::vector<fs::path> frames;
        if (fs::is_directory(landmarks))
          for (const fs::path& frame : sorted_entries(landmarks, false))
            if (frame.filename().string().ends_with("_landmarks.txt")) frames.push_back(frame);
        if (frames.empty())
          throw ParseError({file.string(), 1, 1}, fmt::format("no landmark files in {}", landmarks.string()));
        pairs.push_back({subject.filename().string(), frames.front().string(), frames.back().string(),
                         ckplus_emotion(rounded), {file.string(), 1, 1}});
      }
  return pairs;
}

std::vector<LabelledPairFiles> labelled_pair_files(const std::string& path) {
  return fs::is_directory(path) ? ckplus_pairs(path) : read_labelled_pairs(path);
}

std::vector<LabelledPair> read_labelled_pair_sets(std::span<const LabelledPairFiles> files, const LandmarkInput& input) {
  std::vector<LabelledPair> pairs;
  pairs.reserve(files.size());
  for (const LabelledPairFiles& file : files) {
    LandmarkPair pair = fit_landmark_pair(file.neutral, file.expressive, {input, {}, {}});
    pairs.push_back({file.subject, file.label, std::move(pair.neutral.frame), std::move(pair.expressive.frame),
                     std::move(pair.neutral.layout)});
  }
  return pairs;
}

std::vector<Fdt> labelled_pair_tables(std::span<const LabelledPair> pairs, const LandmarkFitOptions& fit) {
  std::vector<Fdt> tables;
  tables.reserve(pairs.size());
  for (const LabelledPair& pair : pairs) {
    Fdt table = LandmarkFdtFitter(pair.neutral, pair.layout, fit).fit_table(pair.expressive);
    table.expression = pair.label;
    table.points = FittedPoints::dense;
    tables.push_back(std::move(table));
  }
  return tables;
}

LandmarkFrame mean_neutral(std::span<const LabelledPair> pairs) {
  if (pairs.empty()) throw InvalidArgument({}, "no labelled pair");
  const LandmarkLayout& layout = pairs.front().layout;
  const std::size_t count = pairs.front().neutral.points.size();
  std::vector<Vec2> sum(count);
  std::vector<std::size_t> seen(count, 0);
  for (const LabelledPair& pair : pairs) {
    if (pair.layout.name != layout.name || pair.neutral.points.size() != count)
      throw InvalidArgument({}, fmt::format("pairs of layouts {} and {}: one model needs one layout", layout.name,
                                            pair.layout.name));
    const PupilFrame pupils = landmark_pupil_frame(pair.neutral, pair.layout);
    for (std::size_t i = 0; i < count; ++i)
      if (pair.neutral.points[i]) sum[i] = sum[i] + pupils.forward(*pair.neutral.points[i]), ++seen[i];
  }
  LandmarkFrame mean;
  mean.points.resize(count);
  mean.where = {"mean neutral", 0, 0};
  for (std::size_t i = 0; i < count; ++i)
    if (seen[i] > 0) mean.points[i] = (1.0 / double(seen[i])) * sum[i];
  return mean;
}

}  // namespace fapkit
