#pragma once
// Expression tables trained on labelled people, and their leave-one-subject-out evaluation
// (docs/recognition.md). Labelled pairs (a subject's neutral and expressive landmark files and
// what the expressive one shows) come from a CSV or from CK+'s own distribution layout; each
// pair gives its table (LandmarkFdtFitter: the fit of docs/fitting.md, reference neutral
// included), and each label's tables give its mean +- std table (mean_fdt), named by the label.
// Recognition of a pair is PairClassifier's (pair_recognition.hpp): the subject's own neutral
// deformed by each table.
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/pair_recognition.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {

// A labelled pair as files.
struct LabelledPairFiles {
  std::string subject, neutral, expressive, label;
  SourceLocation where;  // the CSV row, or the CK+ emotion file
};

// The rows of a CSV with the header `subject,neutral,expressive,label` (columns in any order;
// fields are not quoted, so they hold no comma); paths are relative to the CSV's folder, labels
// free text (trimmed). Throws IoError, ParseError at the row for a missing column or an empty
// field.
std::vector<LabelledPairFiles> read_labelled_pairs(const std::string& csv);

// CK+'s distribution layout under `root`: every Emotion/Sxxx/yyy/Sxxx_yyy_NNNNNNNN_emotion.txt
// (one code: 1 anger, 2 contempt, 3 disgust, 4 fear, 5 happy, 6 sadness, 7 surprise) labels the
// sequence Landmarks/Sxxx/yyy/, whose first frame (file names sorted) is the neutral and last
// the apex; the subject is Sxxx. In path order. Throws IoError, ParseError at an emotion file
// with another code or a sequence without landmark files.
std::vector<LabelledPairFiles> ckplus_pairs(const std::string& root);
// The CK+ emotion a code names ("anger" for 1); throws InvalidArgument outside 1..7.
std::string ckplus_emotion(int code);

// A folder is CK+'s layout (ckplus_pairs), a file a pairs CSV (read_labelled_pairs).
std::vector<LabelledPairFiles> labelled_pair_files(const std::string& path);

// A labelled pair read.
struct LabelledPair {
  std::string subject, label;
  LandmarkFrame neutral, expressive;
  LandmarkLayout layout;
};

// Each pair's files read as classify --pair reads them (fit_landmark_pair: a sequence's least
// deformed early frame against its apex). Throws what fit_landmark_pair throws.
std::vector<LabelledPair> read_labelled_pair_sets(std::span<const LabelledPairFiles> files, const LandmarkInput& input);

// Each pair's own table, fitted with `fit` (FittedPoints::dense, expression = its label).
std::vector<Fdt> labelled_pair_tables(std::span<const LabelledPair> pairs, const LandmarkFitOptions& fit = {});

// The pairs' neutral sets, each in its own pupil frame, averaged landmark by landmark: the
// model's mean neutral. Throws InvalidArgument for no pair or pairs of several layouts.
LandmarkFrame mean_neutral(std::span<const LabelledPair> pairs);

// One table per label, named by the label, in name order, subjects = its pairs. The pairs' own
// tables (labelled_pair_tables) were fitted on different faces, so their parameters are not
// averaged as they are (a map evaluated away from the points it was fitted on extrapolates):
// each is applied to the pairs' mean neutral (fdt_landmark_displacements, through its reference),
// the displacements are averaged per label by their per-landmark median (a few tables that
// extrapolate far on the mean neutral do not move it), and the label's table is fitted (with `fit`) on the
// mean neutral against the mean neutral so moved; its reference is the mean neutral. With
// `with_std`, the per-parameter standard deviation over the pairs' tables refitted there the same
// way. Throws InvalidArgument for no pair, or as mean_neutral.
ExpressionLibrary train_expression_library(std::span<const LabelledPair> pairs, std::span<const Fdt> tables,
                                           const std::string& origin, const LandmarkFitOptions& fit = {},
                                           bool with_std = true);

// Writes one XML .fdt per table into `folder` (created), each whole or not at all: the file name
// is the label with every character other than a letter, digit, '-' or '_' as '_' (the table
// keeps its label as its expression name, which load_expression_library reads back); a name
// that two labels would share gets "-2", "-3", ... Returns the files' paths.
std::vector<std::string> write_expression_library(const ExpressionLibrary& library, const std::string& folder);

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
