#include "fapkit/expressions/expression_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "fapkit/core/io.hpp"

namespace fapkit {
namespace fs = std::filesystem;

ExpressionModel train_expression_model(std::span<const LabelledPair> pairs, std::span<const Fdt> tables,
                                       const std::string& origin, const LandmarkFitOptions& fit, bool with_std) {
  ExpressionModel model{train_expression_library(pairs, tables, origin, fit, with_std), {}};
  if (model.tables.tables().size() >= 2) model.discriminant = train_expression_discriminant(pairs, tables);
  return model;
}

std::vector<std::string> write_expression_model(const ExpressionModel& model, const std::string& folder) {
  std::vector<std::string> paths = write_expression_library(model.tables, folder);
  if (model.discriminant) {
    paths.push_back((fs::path(folder) / discriminant_file_name).string());
    write_file_atomic(paths.back(), format_discriminant_xml(*model.discriminant));
  }
  // An older model's tables and discriminant that this one does not have would be read back
  // with it: they go.
  std::set<fs::path> written;
  for (const std::string& path : paths) written.insert(fs::path(path).filename());
  for (const auto& entry : fs::directory_iterator(folder)) {
    const fs::path& file = entry.path();
    const bool model_file = file.extension() == ".fdt" || file.filename() == discriminant_file_name;
    if (model_file && entry.is_regular_file() && !written.count(file.filename())) fs::remove(file);
  }
  return paths;
}

ExpressionModel load_expression_model(const std::string& folder) {
  ExpressionModel model{load_expression_library(folder), {}};
  const fs::path file = fs::path(folder) / discriminant_file_name;
  if (fs::exists(file)) model.discriminant = parse_discriminant_xml(read_file(file.string()), file.string());
  return model;
}

ExpressionModelClassifier::ExpressionModelClassifier(ExpressionModel model, PairClassifyOptions options, LandmarkFitOptions fit)
    : model_(std::move(model)), tables_(model_.tables, options), fit_(fit) {}

Classification ExpressionModelClassifier::classify(const LandmarkFrame& neutral, const LandmarkFrame& expressive,
                                                   const LandmarkLayout& layout) const {
  Classification by_tables = tables_.classify(neutral, expressive, layout);
  if (!model_.discriminant) return by_tables;
  return rank_by_discriminant(model_, LandmarkFdtFitter(neutral, layout, fit_).fit_table(expressive), layout,
                              std::move(by_tables), tables_.options().classify);
}

Classification rank_by_discriminant(const ExpressionModel& model, const Fdt& table, const LandmarkLayout& layout,
                                    Classification by_tables, const ClassifyOptions& options) {
  if (!model.discriminant) return by_tables;
  const ExpressionDiscriminant& discriminant = *model.discriminant;
  // Each label's distance is how much less likely than the likeliest it is, the log of their
  // posteriors' ratio (nats): 1 - posterior rounds to 0 and 1 on nearly every pair, and says
  // nothing of how sure the discriminant is; the log ratio does, and the margin is the second's.
  const std::vector<double> scores = discriminant_scores(discriminant, layout, table);
  const double top = *std::max_element(scores.begin(), scores.end());
  const std::vector<double> unexplained = discriminant_unexplained(discriminant, layout, table);
  std::vector<ExpressionMatch> matches;
  for (std::size_t k = 0; k < scores.size(); ++k) {
    ExpressionMatch match{discriminant.labels[k], top - scores[k], 0, 0};
    for (const ExpressionMatch& fit : by_tables.ranking)
      if (fit.expression == match.expression) match.intensity = fit.intensity, match.points = fit.points;
    matches.push_back(std::move(match));
  }
  Classification result = ranked_classification(std::move(matches), by_tables.motion, options);
  result.neutral = by_tables.neutral;
  // The label's own spread: nothing explains the motion when the named label's mean motion
  // leaves more of it unexplained than it left of any of the label's own training pairs (noise
  // and people's variety leave that much); a version 1 discriminant has no means, and the tables
  // decide.
  if (unexplained.empty() || result.ranking.empty()) {
    result.unknown = by_tables.unknown;
  } else {
    const auto named = std::size_t(std::find(discriminant.labels.begin(), discriminant.labels.end(),
                                             result.ranking.front().expression) -
                                   discriminant.labels.begin());
    // The label's spread is its pairs' worst; below default_spread a label whose pairs all lie
    // near its mean would call unknown what noise alone moves a little further.
    result.unknown = !result.neutral && unexplained[named] > options.unknown_above.value_or(std::max(
                                                                 default_spread, discriminant.worst_unexplained[named]));
  }
  return result;
}

PairEvaluation evaluate_model_leave_one_subject_out(std::span<const LabelledPair> pairs, std::span<const Fdt> tables,
                                                    const PairClassifyOptions& options, const LandmarkFitOptions& fit) {
  return evaluate_leave_one_subject_out(
      pairs, fold_trainer(pairs, tables, [&](const std::vector<LabelledPair>& fold, const std::vector<Fdt>& fold_tables) {
        return ExpressionModelClassifier(train_expression_model(fold, fold_tables, "leave-one-subject-out", fit, false),
                                         options, fit);
      }));
}

}  // namespace fapkit
