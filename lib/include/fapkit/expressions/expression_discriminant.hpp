#pragma once
// A linear discriminant over labelled pairs' table motions (docs/recognition.md): what a model
// trained on labelled people (expression_training.hpp) adds to its tables. A table's features
// are the motions it gives the layout's region landmarks where it was fitted: at its reference
// neutral's point of each landmark's name (a pair's table: the subject's own neutral), and for
// a landmark its reference lacks, at the model's mean neutral (the pairs' neutral landmarks in
// their pupil frames, averaged; fdt_landmark_displacements). Evaluating every table on the mean
// neutral instead makes each map extrapolate to another face, and on noisy fits that swamps the
// expressions (synthetic population, docs/recognition.md). x then y, each times
// sqrt(1 / the landmarks of its region), so that every region counts once. The discriminant is
// shrinkage LDA: per label the mean feature vector, one within-label covariance pooled over the
// labels, shrunk toward a multiple of the identity by the Ledoit-Wolf estimate of the share
// (chosen from the data), and the label of largest posterior (priors: the labels' shares of
// the pairs). Stored as text a person can read (format_discriminant_xml).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/expressions/labelled_pairs.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

struct ExpressionDiscriminant {
  std::string layout;                 // the layout's name: pairs of other layouts cannot be scored
  std::vector<std::size_t> landmarks; // the region landmarks the features use, by index
  LandmarkFrame neutral;              // the mean neutral (pupil frame), every landmark of the layout
  std::vector<double> weights;        // per entry of `landmarks`: sqrt(1 / landmarks of its region)
  double shrinkage = 0;               // the share of the identity target, 0..1
  std::size_t pairs = 0;
  std::vector<std::string> labels;    // in name order
  std::vector<std::size_t> label_pairs;
  std::vector<std::vector<double>> coefficients;  // per label: Sigma^-1 mean, 2 per landmark
  std::vector<double> offsets;                    // per label: -mean . Sigma^-1 mean / 2 + log prior
  // Per label its pairs' mean features, and the most that mean leaves unexplained of one of its
  // own pairs (discriminant_unexplained): how far noise and people's variety take a pair of that
  // label. Both empty when read from a version 1 file, which lacks them.
  std::vector<std::vector<double>> means;
  std::vector<double> worst_unexplained;
};

// Throws InvalidArgument for no pair, pairs of several layouts, tables that are not the pairs'
// (labelled_pair_tables), or fewer than two labels.
ExpressionDiscriminant train_expression_discriminant(std::span<const LabelledPair> pairs, std::span<const Fdt> tables);

// The features of a table (see above).
std::vector<double> discriminant_features(const ExpressionDiscriminant& discriminant, const LandmarkLayout& layout,
                                          const Fdt& table);
// Per label (discriminant.labels' order) its score for the table, coefficients . features +
// offset: its log posterior up to one constant for all labels, so that the difference of two
// labels' scores is the log of their posteriors' ratio (which stays finite where the
// posteriors themselves round to 0 and 1).
std::vector<double> discriminant_scores(const ExpressionDiscriminant& discriminant, const LandmarkLayout& layout,
                                        const Fdt& table);
// Per label (discriminant.labels' order) its posterior probability for the table.
std::vector<double> discriminant_posteriors(const ExpressionDiscriminant& discriminant, const LandmarkLayout& layout,
                                            const Fdt& table);

// Per label (discriminant.labels' order) how much of the table's motion the label's mean motion
// leaves unexplained: |x - s m| / |x| over the features x, m the label's mean and s >= 0 the
// best scale (recognition.hpp's distance), 1 for a table that does not move. Empty when the
// discriminant has no means (version 1).
std::vector<double> discriminant_unexplained(const ExpressionDiscriminant& discriminant, const LandmarkLayout& layout,
                                             const Fdt& table);

// The discriminant as XML (docs/recognition.md), numbers in their shortest exact form, and back.
// parse throws ParseError at the text's line.
std::string format_discriminant_xml(const ExpressionDiscriminant& discriminant);
ExpressionDiscriminant parse_discriminant_xml(std::string_view text, const std::string& source = {});

}  // namespace fapkit
