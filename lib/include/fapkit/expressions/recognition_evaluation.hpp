#pragma once
// Leave-one-source-out evaluation of recognition over the library's own sources: each source
// is classified by the library rebuilt without it, so that no source recognises itself.
// Sources left out of the library (happy-for, hate, pride, beg) are classified by the whole
// library and reported apart: they say what the library makes of expressions it was not built
// for, not how accurate it is.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/expressions/library_build.hpp"

namespace fapkit {

struct HeldOutResult {
  std::string source;  // its id
  std::string label;   // what the source calls it
  std::string truth;   // the library expression it is an example of (empty: outside the library)
  std::string predicted;  // the nearest table's expression, or "neutral"
  double distance = 1, intensity = 0;
  std::string second;
  double second_distance = 1;
  bool truth_has_table = true;  // false: the held-out source was its expression's only one
};

struct RecognitionEvaluation {
  ClassifyOptions options;
  std::vector<HeldOutResult> held_out;  // the library's sources, in the source list's order
  std::vector<HeldOutResult> outside;   // the sources left out of the library
  // confusion[truth][predicted]: truth and predicted 1..6 in mpeg4_expressions order,
  // predicted 0 = neutral.
  std::array<std::array<int, 7>, 7> confusion{};

  int count(int expression) const;    // held-out sources of that expression (1..6)
  int correct(int expression) const;  // of them, recognised
  int total_correct() const;
  int total() const { return static_cast<int>(held_out.size()); }
};

RecognitionEvaluation evaluate_recognition(std::span<const LibrarySample> samples, const FaceRig& rig,
                                           const ClassifyOptions& options = {});

// The evaluation as Markdown (the generated part of docs/recognition.md): the per-source
// results, the confusion matrix and the accuracy per expression; with `other`, one line on how
// the same evaluation came out with its point weights.
std::string format_recognition_evaluation(const RecognitionEvaluation& evaluation,
                                          const RecognitionEvaluation* other = nullptr);

}  // namespace fapkit
