#include "fapkit/expressions/pair_evaluation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "core/json_text.hpp"
#include "fapkit/expressions/expression_training.hpp"

namespace fapkit {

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
