#pragma once
// Labelled people: a subject's neutral and expressive landmark files and what the expressive one
// shows, from a CSV or from CK+'s own distribution layout; each pair read, its own table fitted
// (LandmarkFdtFitter: the fit of docs/fitting.md, reference neutral included), and the pairs' mean
// neutral. What expression_training.hpp trains on and pair_evaluation.hpp evaluates with.
#include <span>
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/fdt.hpp"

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

}  // namespace fapkit
