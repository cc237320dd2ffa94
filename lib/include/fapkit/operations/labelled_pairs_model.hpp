#pragma once
// `fapkit expressions train` and `expressions evaluate --pairs | --ckplus` as operations:
// labelled people (a pairs CSV or CK+'s distribution folder) read as the request's landmark
// options read them (images and videos through the face tracker), each pair's own table fitted
// with its fit options, then one model trained on them all, or each subject named by a model
// trained on the others. The command and Python's fapkit.train_expressions and
// fapkit.evaluate_expressions call these.
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/expressions/expression_model.hpp"
#include "fapkit/expressions/labelled_pairs.hpp"
#include "fapkit/expressions/pair_evaluation.hpp"
#include "fapkit/operations/landmark_request.hpp"

namespace fapkit {

// Where the labelled pairs are listed: a file is a pairs CSV, a folder CK+'s layout
// (labelled_pair_files), or either kind insisted on.
enum class LabelledSource { detect, csv, ckplus };

struct LabelledPairsRequest {
  std::string source;
  LabelledSource kind = LabelledSource::detect;
  LandmarkRequest landmarks;
  // evaluate: each pair named by the nearest table alone, not by the model's discriminant.
  bool nearest_table = false;
};

// The request's pairs, read, with each pair's own table (labelled_pair_tables).
struct LabelledPairsRead {
  std::vector<LabelledPair> pairs;
  std::vector<Fdt> tables;
};
LabelledPairsRead read_labelled_pairs_of(const LabelledPairsRequest& request, const WarningSink& warnings = {});

// The model of every pair; `origin` names it (the folder it will be written to).
ExpressionModel train_labelled_model(const LabelledPairsRequest& request, const std::string& origin,
                                     const WarningSink& warnings = {});

// Trains and writes the model into `folder` (refused, as a folder that cannot be one, before any
// pair is read).
struct WrittenModel {
  ExpressionModel model;
  std::vector<std::string> files;  // the paths written
};
WrittenModel write_labelled_model(const LabelledPairsRequest& request, const std::string& folder,
                                  const WarningSink& warnings = {});

// Leave-one-subject-out over the request's pairs.
PairEvaluation evaluate_labelled_pairs(const LabelledPairsRequest& request, const WarningSink& warnings = {});

}  // namespace fapkit
