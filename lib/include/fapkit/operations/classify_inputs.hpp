#pragma once
// `fapkit classify` as one operation: which expression FAP streams (their plateau, or each
// segment), tables and landmark pairs show, by the library's tables, a trained model or emotion
// prototypes over estimated action units. The input's kind is told here, the classifier chosen
// here, and the report lines written here; the command and the Python module only call it.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/core/enum_names.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/expressions/au_emotions.hpp"
#include "fapkit/expressions/expression_model.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/operations/landmark_request.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit {

enum class ClassifyBy {
  expressions,  // the library's tables (or a model's)
  aus,          // emotion prototypes (EMFACS, CK+'s criteria where they differ) over estimated action units
};
inline constexpr EnumName<ClassifyBy> classify_by_names[] = {{ClassifyBy::expressions, "expressions"}, {ClassifyBy::aus, "aus"}};
constexpr std::span<const EnumName<ClassifyBy>> enum_names(ClassifyBy) { return classify_by_names; }

struct ClassifyRequest {
  std::vector<std::string> inputs;  // FAP streams ("-": standard input) and FDTs
  std::vector<std::array<std::string, 2>> pairs;  // landmark files (images, videos): NEUTRAL EXPRESSIVE
  std::string library;  // a folder of tables; empty: the built-in library
  std::string model;    // a folder `expressions train` wrote, instead of a library
  ClassifyBy by = ClassifyBy::expressions;
  bool all = false;     // each segment of a stream, not only its plateau
  std::size_t min_frames = SegmentOptions{}.min_frames;  // the shortest segment
  double threshold = ClassifyOptions{}.neutral_threshold;  // neutral below; also what starts a segment
  std::optional<double> unknown_above;  // empty: each table's own limit
  PointWeights weights = ClassifyOptions{}.weights;
  std::optional<UnmaskedPolicy> unmasked;  // how a stream's frames fill FAPs they do not set
  LandmarkRequest landmarks;

  ClassifyOptions classify_options() const {
    return {.weights = weights, .neutral_threshold = threshold, .unknown_above = unknown_above};
  }
};

// What one input showed.
struct ClassifiedInput {
  enum class Part { pair, table, plateau, segment, no_segment, frame };
  std::string input;  // the file (a segment: "FILE[first..last]")
  std::string what;   // which frames, table or pair, in words
  Part part = Part::table;
  std::size_t first = 0, last = 0;  // a stream's frames (from 0); see StreamMatch
  std::optional<std::array<std::size_t, 2>> plateau;  // the frames a stream's classification took
  Classification result;
};
std::string_view part_name(ClassifiedInput::Part part);

// One request's classifier, built once: the tables, model or prototypes on the rig. Throws
// InvalidRequest for a library or model with by aus, or both, InvalidArgument for a threshold
// that is not above 0, and what loading the library or the model throws.
class InputClassifier {
 public:
  InputClassifier(const ClassifyRequest& request, FaceRig rig);

  Classification classify(const FapFrame& frame) const;
  Classification classify(const Fdt& table) const;
  Classification classify(const LandmarkPair& pair) const;

  const FaceRig& rig() const { return rig_; }
  const ClassifyOptions& options() const { return options_; }

 private:
  FaceRig rig_;
  ClassifyOptions options_;
  std::optional<ExpressionModel> model_;  // with a discriminant, it ranks tables and streams' frames
  std::optional<ExpressionClassifier> tables_;
  std::optional<ExpressionModelClassifier> pairs_;
  std::optional<ActionUnitEmotionClassifier> units_;
  PupilSource au_pupils_ = default_au_pupils;  // how units_ normalise a pair
  std::optional<FapToFdtConverter> to_table_;
  std::optional<LandmarkLayout> layout_;  // the discriminant's
  bool discriminates() const { return model_ && model_->discriminant && !units_; }
};

// The pairs in order, then each input in order. A landmark file, image or video given as an input
// (not in a pair) is an InvalidRequest; a file of another kind throws as require_family.
// Warnings (the readers', the tracker's) go to `warnings`.
std::vector<ClassifiedInput> classify_inputs(const ClassifyRequest& request, const FaceRig& rig,
                                             const WarningSink& warnings = {});

// The report: for a table the verdict line and the ranking, or one CSV row under the header.
std::string classification_report(const ClassifiedInput& input, const ClassifyOptions& options);
inline constexpr const char* classification_csv_header = "input,expression,distance,intensity,second,second_distance\n";
std::string classification_csv_row(const ClassifiedInput& input);

}  // namespace fapkit
