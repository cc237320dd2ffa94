#pragma once
// Expression tables trained on labelled people (docs/recognition.md): each label's pairs' tables
// give its mean +- std table, named by the label, written as a library folder. Recognition of a
// pair is PairClassifier's (pair_recognition.hpp): the subject's own neutral deformed by each
// table; its leave-one-subject-out evaluation is pair_evaluation.hpp's.
#include <span>
#include <string>
#include <vector>

#include "fapkit/expressions/labelled_pairs.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"

namespace fapkit {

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

}  // namespace fapkit
