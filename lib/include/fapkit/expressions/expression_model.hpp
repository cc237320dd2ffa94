#pragma once
// A model trained on labelled people (`fapkit expressions train`, docs/recognition.md): one mean
// +- std table per label (expression_training.hpp) and a discriminant over the pairs' table
// motions (expression_discriminant.hpp), in a folder: the tables as .fdt files, the
// discriminant as discriminant.xml. A landmark pair or a table is named by the discriminant;
// the tables give the intensity, and where the named label's mean motion explains less of the
// pair's than the limit and than it did of each of its own training pairs, the answer is unknown.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fapkit/expressions/expression_discriminant.hpp"
#include "fapkit/expressions/expression_training.hpp"
#include "fapkit/expressions/pair_evaluation.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/pair_recognition.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"

namespace fapkit {

struct ExpressionModel {
  ExpressionLibrary tables;
  std::optional<ExpressionDiscriminant> discriminant;  // none with fewer than two labels
};

// The tables (train_expression_library) and, with two labels or more, the discriminant.
ExpressionModel train_expression_model(std::span<const LabelledPair> pairs, std::span<const Fdt> tables,
                                       const std::string& origin, const LandmarkFitOptions& fit = {},
                                       bool with_std = true);

inline constexpr const char* discriminant_file_name = "discriminant.xml";
// write_expression_library and discriminant.xml; returns the paths written.
std::vector<std::string> write_expression_model(const ExpressionModel& model, const std::string& folder);
// The folder's tables and its discriminant.xml where there is one (a plain library folder is a
// model without a discriminant). Throws as load_expression_library, ParseError for a bad
// discriminant.xml.
ExpressionModel load_expression_model(const std::string& folder);

// Classifies pairs and tables by a model. Thread-safe.
class ExpressionModelClassifier {
 public:
  ExpressionModelClassifier(ExpressionModel model, PairClassifyOptions options = {}, LandmarkFitOptions fit = {});

  // With a discriminant: the ranking is by its posterior, each match's distance the log of the
  // likeliest label's posterior over its own (nats, 0 for the likeliest; the margin is the
  // second's) and intensity the label's table's fitted one (PairClassifier); neutral is the tables'
  // (PairClassifier), unknown the named label's discriminant_unexplained above both
  // ClassifyOptions::unknown_above and the label's worst_unexplained (the tables' verdict for a
  // version 1 discriminant, which has no means). Without: PairClassifier's answer. Throws as PairClassifier, and
  // InvalidArgument for a pair of another layout than the discriminant's.
  Classification classify(const LandmarkFrame& neutral, const LandmarkFrame& expressive, const LandmarkLayout& layout) const;

  const ExpressionModel& model() const { return model_; }

 private:
  ExpressionModel model_;
  PairClassifier tables_;
  LandmarkFitOptions fit_;
};

// A table ranked by a model's discriminant, as ExpressionModelClassifier ranks a pair's table:
// distances log posterior ratios, intensities and neutral from `by_tables` (the model's tables' own
// classification of the same input), unknown as there. A table fitted on landmarks is read
// where it was fitted (its reference); any other table (a FAP stream's, on a face) through the
// model's mean neutral (expression_discriminant.hpp). Without a discriminant, `by_tables`.
// Throws InvalidArgument for a layout other than the discriminant's.
Classification rank_by_discriminant(const ExpressionModel& model, const Fdt& table, const LandmarkLayout& layout,
                                    Classification by_tables, const ClassifyOptions& options);

// Leave-one-subject-out as evaluate_leave_one_subject_out, each fold a whole model
// (train_expression_model) classifying by its discriminant.
PairEvaluation evaluate_model_leave_one_subject_out(std::span<const LabelledPair> pairs, std::span<const Fdt> tables,
                                                    const PairClassifyOptions& options = {}, const LandmarkFitOptions& fit = {});

}  // namespace fapkit
