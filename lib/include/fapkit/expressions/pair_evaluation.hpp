#pragma once
// How well labelled people are recognised: leave-one-subject-out over labelled pairs, by the
// nearest table or by any classifier trained on a fold, its confusion matrix, as JSON or Markdown
// (docs/recognition.md).
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fapkit/expressions/labelled_pairs.hpp"
#include "fapkit/expressions/pair_recognition.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"

namespace fapkit {

// Leave-one-subject-out: each subject's pairs classified by the tables trained on every other
// subject's pairs (a label no other subject shows has no table then).
struct PairEvaluation {
  std::vector<std::string> labels;                   // every label of the pairs, in name order
  std::vector<std::vector<std::size_t>> confusion;   // [true label][recognised label]
  std::vector<std::size_t> pairs;                    // per label
  std::size_t recognised = 0, total = 0;
  // Pairs whose verdict was no label: neutral, unknown or a tie (they count as not recognised
  // and are in no column of the confusion matrix).
  std::size_t neutral = 0, unknown = 0, tied = 0;
  double accuracy() const { return total > 0 ? double(recognised) / double(total) : 0.0; }
};
// By the nearest table (PairClassifier), the fold's tables trained with `fit` (no std).
PairEvaluation evaluate_leave_one_subject_out(std::span<const LabelledPair> pairs, std::span<const Fdt> tables,
                                              const PairClassifyOptions& options = {}, const LandmarkFitOptions& fit = {});
// By whatever `train` makes of a fold's training pairs (their indices in `pairs`).
using PairClassify = std::function<Classification(const LabelledPair&)>;
using FoldTrainer = std::function<PairClassify(const std::vector<std::size_t>& training)>;
PairEvaluation evaluate_leave_one_subject_out(std::span<const LabelledPair> pairs, const FoldTrainer& train);

// A FoldTrainer over the pairs' own tables (labelled_pair_tables): a fold's pairs and tables go
// to `train(pairs, tables)`, and the classifier it returns (anything with classify(neutral,
// expressive, layout)) names the left-out pairs. The views must outlive the evaluation. Throws
// InvalidArgument for pairs and tables of different counts.
void check_pair_tables(std::span<const LabelledPair> pairs, std::span<const Fdt> tables);
template <class Train>
FoldTrainer fold_trainer(std::span<const LabelledPair> pairs, std::span<const Fdt> tables, Train train) {
  check_pair_tables(pairs, tables);
  return [pairs, tables, train](const std::vector<std::size_t>& indices) {
    std::vector<LabelledPair> fold_pairs;
    std::vector<Fdt> fold_tables;
    for (std::size_t i : indices) fold_pairs.push_back(pairs[i]), fold_tables.push_back(tables[i]);
    auto classifier = std::make_shared<decltype(train(fold_pairs, fold_tables))>(train(fold_pairs, fold_tables));
    return PairClassify([classifier](const LabelledPair& pair) {
      return classifier->classify(pair.neutral, pair.expressive, pair.layout);
    });
  };
}

// {"recognised": N, "total": M, "accuracy": P, "labels": [...], "confusion": [[...]]} and a newline.
std::string format_pair_evaluation_json(const PairEvaluation& evaluation);
// Accuracy, per-label accuracy and the confusion matrix as Markdown.
std::string format_pair_evaluation_markdown(const PairEvaluation& evaluation);

}  // namespace fapkit
