#include "fapkit/expressions/expression_training.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "fapkit/core/io.hpp"
#include "fapkit/core/output_path.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "core/json_text.hpp"
#include "core/median.hpp"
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

std::string file_stem_for(const std::string& label) {
  std::string stem = label;
  for (char& c : stem)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
  return stem.empty() ? "_" : stem;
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

ExpressionLibrary train_expression_library(std::span<const LabelledPair> pairs, std::span<const Fdt> tables,
                                           const std::string& origin, const LandmarkFitOptions& fit, bool with_std) {
  if (pairs.size() != tables.size())
    throw InvalidArgument({}, fmt::format("{} pairs but {} tables", pairs.size(), tables.size()));
  const LandmarkFrame neutral = mean_neutral(pairs);
  const LandmarkLayout& layout = pairs.front().layout;
  // The mean neutral is in its pupil frame already: its own pupils are the frame's.
  LandmarkFitOptions at_mean = fit;
  at_mean.pupils = PupilSource::neutral;
  const LandmarkFdtFitter fitter(neutral, layout, at_mean);
  const auto moved_by = [&](const std::vector<std::optional<Vec2>>& displacement) {
    LandmarkFrame moved = neutral;
    moved.where = {"mean neutral, moved", 0, 0};
    for (std::size_t i = 0; i < moved.points.size(); ++i)
      if (moved.points[i] && displacement[i]) moved.points[i] = *moved.points[i] + *displacement[i];
    return moved;
  };
  std::map<std::string, std::vector<std::size_t>> by_label;
  for (std::size_t i = 0; i < tables.size(); ++i) by_label[tables[i].expression].push_back(i);
  std::vector<Fdt> means;
  for (const auto& [label, members] : by_label) {
    std::vector<std::vector<double>> xs(neutral.points.size()), ys(neutral.points.size());
    std::vector<Fdt> refitted;
    for (std::size_t i : members) {
      const std::vector<std::optional<Vec2>> d = fdt_landmark_displacements(tables[i], neutral, layout);
      for (std::size_t k = 0; k < d.size(); ++k)
        if (d[k]) xs[k].push_back(d[k]->x), ys[k].push_back(d[k]->y);
      if (with_std && members.size() > 1) refitted.push_back(fitter.fit_table(moved_by(d)));
    }
    std::vector<std::optional<Vec2>> typical(neutral.points.size());
    for (std::size_t k = 0; k < typical.size(); ++k)
      if (!xs[k].empty()) typical[k] = Vec2{detail::median(xs[k]), detail::median(ys[k])};
    Fdt table = fitter.fit(moved_by(typical)).table;
    if (!refitted.empty()) table.std_dev = mean_fdt(refitted).std_dev;
    table.expression = label;
    table.subjects = int(members.size());
    table.points = FittedPoints::dense;
    table.note = fmt::format("fitted on the mean neutral of {} labelled landmark pairs against their tables' mean motion there",
                             pairs.size());
    means.push_back(std::move(table));
  }
  return ExpressionLibrary(std::move(means), origin);
}

std::vector<std::string> write_expression_library(const ExpressionLibrary& library, const std::string& folder) {
  prepare_output_folder(folder);
  std::set<std::string> taken;
  std::vector<std::string> paths;
  for (const Fdt& table : library.tables()) {
    const std::string stem = file_stem_for(table.expression);
    std::string name = stem;
    for (int n = 2; taken.count(name); ++n) name = fmt::format("{}-{}", stem, n);
    taken.insert(name);
    paths.push_back((fs::path(folder) / (name + ".fdt")).string());
    write_file_atomic(paths.back(), format_fdt(table, FdtFormat::xml));
  }
  return paths;
}

void check_pair_tables(std::span<const LabelledPair> pairs, std::span<const Fdt> tables) {
  if (pairs.size() != tables.size())
    throw InvalidArgument({}, fmt::format("{} pairs but {} tables", pairs.size(), tables.size()));
}

PairEvaluation evaluate_leave_one_subject_out(std::span<const LabelledPair> pairs, std::span<const Fdt> tables,
                                              const PairClassifyOptions& options, const LandmarkFitOptions& fit) {
  return evaluate_leave_one_subject_out(
      pairs, fold_trainer(pairs, tables, [&](const std::vector<LabelledPair>& fold, const std::vector<Fdt>& fold_tables) {
        return PairClassifier(train_expression_library(fold, fold_tables, "leave-one-subject-out", fit, false), options);
      }));
}

PairEvaluation evaluate_leave_one_subject_out(std::span<const LabelledPair> pairs, const FoldTrainer& train) {
  PairEvaluation evaluation;
  std::set<std::string> labels, subjects;
  for (const LabelledPair& pair : pairs) labels.insert(pair.label), subjects.insert(pair.subject);
  evaluation.labels.assign(labels.begin(), labels.end());
  evaluation.confusion.assign(labels.size(), std::vector<std::size_t>(labels.size(), 0));
  evaluation.pairs.assign(labels.size(), 0);
  const auto index_of = [&](const std::string& label) {
    return std::size_t(std::lower_bound(evaluation.labels.begin(), evaluation.labels.end(), label) - evaluation.labels.begin());
  };
  for (const std::string& subject : subjects) {
    std::vector<std::size_t> training;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (pairs[i].subject != subject) training.push_back(i);
    if (training.empty()) {  // one subject only: nothing to train on, nothing recognised
      for (const LabelledPair& pair : pairs) ++evaluation.pairs[index_of(pair.label)];
      continue;
    }
    const PairClassify classify = train(training);
    for (const LabelledPair& pair : pairs) {
      if (pair.subject != subject) continue;
      ++evaluation.pairs[index_of(pair.label)];
      const Classification result = classify(pair);
      if (result.neutral) ++evaluation.neutral;
      else if (result.unknown) ++evaluation.unknown;
      else if (result.tied() > 1) ++evaluation.tied;
      else {
        const std::string& named = result.ranking.front().expression;
        ++evaluation.confusion[index_of(pair.label)][index_of(named)];
        if (named == pair.label) ++evaluation.recognised;
      }
    }
  }
  evaluation.total = pairs.size();
  return evaluation;
}

std::string format_pair_evaluation_json(const PairEvaluation& evaluation) {
  std::string labels, confusion;
  for (std::size_t i = 0; i < evaluation.labels.size(); ++i) {
    labels += fmt::format("{}{}", i ? ", " : "", detail::json_string(evaluation.labels[i]));
    std::string row;
    for (std::size_t j = 0; j < evaluation.confusion[i].size(); ++j) row += fmt::format("{}{}", j ? ", " : "", evaluation.confusion[i][j]);
    confusion += fmt::format("{}[{}]", i ? ", " : "", row);
  }
  return fmt::format("{{\"recognised\": {}, \"total\": {}, \"accuracy\": {:.4f}, \"labels\": [{}], \"confusion\": [{}]}}\n",
                     evaluation.recognised, evaluation.total, evaluation.accuracy(), labels, confusion);
}

std::string format_pair_evaluation_markdown(const PairEvaluation& evaluation) {
  std::string text = fmt::format("### Leave-one-subject-out: {} of {} pairs recognised ({:.0f}%)\n\n", evaluation.recognised,
                                 evaluation.total, 100 * evaluation.accuracy());
  if (evaluation.neutral + evaluation.unknown + evaluation.tied > 0)
    text += fmt::format("Named no label: {} neutral, {} unknown, {} tied.\n\n", evaluation.neutral, evaluation.unknown,
                        evaluation.tied);
  text += "Confusion matrix (rows: the pair's label; columns: recognised as)\n\n|  |";
  for (const std::string& label : evaluation.labels) text += fmt::format(" {} |", label);
  text += " accuracy |\n|---|";
  for (std::size_t i = 0; i < evaluation.labels.size(); ++i) text += "---:|";
  text += "---:|\n";
  for (std::size_t i = 0; i < evaluation.labels.size(); ++i) {
    text += fmt::format("| {} |", evaluation.labels[i]);
    for (std::size_t count : evaluation.confusion[i]) text += fmt::format(" {} |", count);
    const std::size_t right = evaluation.confusion[i][i], all = evaluation.pairs[i];
    text += fmt::format(" {} of {} ({:.0f}%) |\n", right, all, all > 0 ? 100.0 * double(right) / double(all) : 0.0);
  }
  return text;
}

}  // namespace fapkit
