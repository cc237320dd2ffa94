// The expression library from Python: its tables, recognition of tables, frames and streams,
// FAP 2 expansion and animation scripts, on a prepared face.
#include "expression_data.hpp"

#include <filesystem>

#include "fapkit/expressions/animation_script.hpp"
#include "fapkit/expressions/expression_model.hpp"
#include "fapkit/expressions/fap2_expansion.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "table_data.hpp"

namespace fapkit::python {
namespace {

std::string_view part_name(StreamMatch::Part part) {
  switch (part) {
    case StreamMatch::Part::plateau: return "plateau";
    case StreamMatch::Part::segment: return "segment";
    case StreamMatch::Part::no_segment: return "no_segment";
  }
  return "";
}

}  // namespace

py::dict classification_to_python(const Classification& result) {
  py::list ranking;
  for (const ExpressionMatch& match : result.ranking)
    ranking.append(py::dict(py::arg("expression") = match.expression, py::arg("distance") = match.distance,
                            py::arg("intensity") = match.intensity, py::arg("points") = match.points));
  return py::dict(py::arg("neutral") = result.neutral, py::arg("unknown") = result.unknown,
                  py::arg("tied") = result.tied(), py::arg("motion") = result.motion, py::arg("margin") = result.margin(),
                  py::arg("ranking") = ranking);
}

ExpressionRequest::ExpressionRequest(const std::optional<std::string>& folder, double neutral_threshold,
                                     const std::string& weights)
    : library(folder ? load_expression_library(*folder) : builtin_expression_library()),
      options{.weights = parse_enum_or_throw<PointWeights>(weights, "weights"), .neutral_threshold = neutral_threshold} {
  if (!(neutral_threshold > 0)) throw InvalidArgument({}, "neutral_threshold must be above 0");
}

py::dict classify_table(const FaceRig& rig, const Fdt& table, const ExpressionRequest& request) {
  Classification result;
  {
    py::gil_scoped_release released;
    result = ExpressionClassifier(request.library, rig, request.options).classify(table);
  }
  return classification_to_python(result);
}

py::dict classify_frame(const FaceRig& rig, const FapFrame& frame, const ExpressionRequest& request) {
  Classification result;
  {
    py::gil_scoped_release released;
    result = ExpressionClassifier(request.library, rig, request.options).classify(frame);
  }
  return classification_to_python(result);
}

py::list classify_stream(const FaceRig& rig, const std::string& path, bool segments, const ExpressionRequest& request,
                         std::size_t min_frames) {
  if (segments && min_frames == 0) throw InvalidArgument({}, "min_frames must be at least 1");
  Warnings warnings;
  std::vector<StreamMatch> matches;
  {
    py::gil_scoped_release released;
    const ExpressionClassifier classifier(request.library, rig, request.options);
    FapReader reader(path, {warnings.sink(), std::nullopt});
    if (segments)
      matches = classify_segments(reader, classifier,
                                  {.threshold = request.options.neutral_threshold, .min_frames = min_frames,
                                   .plateau = expression_plateau});
    else
      matches.push_back(classify_plateau(reader, classifier));
  }
  warnings.emit();
  py::list parts;
  for (const StreamMatch& match : matches) {
    const bool has_plateau = match.part != StreamMatch::Part::no_segment;
    parts.append(py::dict(py::arg("part") = std::string(part_name(match.part)), py::arg("first") = match.first,
                          py::arg("last") = match.last,
                          py::arg("plateau") = has_plateau ? py::object(py::make_tuple(match.plateau.first, match.plateau.last))
                                                           : py::object(py::none()),
                          py::arg("apex_number") = match.apex_number,
                          py::arg("classification") = classification_to_python(match.result)));
  }
  return parts;
}

py::dict expand_fap2(const FaceRig& rig, const std::string& path, const std::optional<std::string>& folder,
                     const std::string& combine) {
  Warnings warnings;
  FapStream stream;
  {
    const ExpressionCombine how = parse_enum_or_throw<ExpressionCombine>(combine, "combine");
    py::gil_scoped_release released;
    const ExpressionLibrary library = folder ? load_expression_library(*folder) : builtin_expression_library();
    const FdtToFapConverter converter(rig);
    const Fap2Expander expander(library, converter, how);
    FapReader reader(path, {warnings.sink(), std::nullopt});
    stream.header = reader.header();
    FapFrame frame;
    while (reader.next(frame)) stream.frames.push_back(expander.expand(frame, {reader.name(), reader.line()}));
  }
  warnings.emit();
  return stream_to_python(stream);
}

py::dict animate_script(const FaceRig& rig, const std::string& path, const std::optional<std::string>& folder,
                        double fps) {
  if (!(fps > 0)) throw InvalidArgument({}, "fps must be above 0");
  FapStream stream;
  {
    py::gil_scoped_release released;
    const ExpressionLibrary library = folder ? load_expression_library(*folder) : builtin_expression_library();
    const AnimationScript script = read_animation_script(path);
    const FdtToFapConverter converter(rig);
    ScriptAnimator animator(script, library, converter, fps);
    stream.header.present = true;
    stream.header.fps = fps;
    stream.header.name = std::filesystem::path(path).stem().string();
    FapFrame frame;
    while (animator.next(frame)) stream.frames.push_back(frame);
  }
  return stream_to_python(stream);
}

py::dict evaluation_to_python(const PairEvaluation& evaluation) {
  py::list labels, confusion;
  for (const std::string& label : evaluation.labels) labels.append(label);
  for (const auto& row : evaluation.confusion) {
    py::list counts;
    for (std::size_t count : row) counts.append(count);
    confusion.append(counts);
  }
  return py::dict(py::arg("recognised") = evaluation.recognised, py::arg("total") = evaluation.total,
                  py::arg("accuracy") = evaluation.accuracy(), py::arg("labels") = labels,
                  py::arg("confusion") = confusion);
}

void bind_expressions(py::module_& module) {
  module.def(
      "_train_expressions",
      [](const std::string& pairs, const std::optional<std::string>& output) {
        std::optional<ExpressionModel> model;
        {
          py::gil_scoped_release released;
          const LandmarkInput input = LandmarkInput();
          const std::vector<LabelledPair> sets = read_labelled_pair_sets(labelled_pair_files(pairs), input);
          const std::vector<Fdt> tables = labelled_pair_tables(sets);
          model = train_expression_model(sets, tables, output.value_or(pairs));
          if (output) write_expression_model(*model, *output);
        }
        py::list tables;
        for (const Fdt& table : model->tables.tables()) tables.append(fdt_to_python(table));
        return py::make_tuple(tables, model->discriminant.has_value());
      },
      py::arg("pairs"), py::arg("output"));
  module.def(
      "_evaluate_expressions",
      [](const std::string& pairs, bool nearest_table) {
        PairEvaluation evaluation;
        {
          py::gil_scoped_release released;
          const LandmarkInput input = LandmarkInput();
          const std::vector<LabelledPair> sets = read_labelled_pair_sets(labelled_pair_files(pairs), input);
          const std::vector<Fdt> tables = labelled_pair_tables(sets);
          evaluation = nearest_table ? evaluate_leave_one_subject_out(sets, tables)
                                     : evaluate_model_leave_one_subject_out(sets, tables);
        }
        return evaluation_to_python(evaluation);
      },
      py::arg("pairs"), py::arg("nearest_table"));
  module.def(
      "_classify_pair",
      [](const std::string& neutral, const std::string& expressive, const std::optional<std::string>& folder,
         bool model, double threshold) {
        if (!(threshold > 0)) throw InvalidArgument({}, "neutral_threshold must be above 0");
        Classification result;
        {
          py::gil_scoped_release released;
          const LandmarkPairOptions options = LandmarkPairOptions();
          const LandmarkPair pair = fit_landmark_pair(neutral, expressive, options);
          ExpressionModel chosen = model ? load_expression_model(*folder)
                                         : ExpressionModel{expression_library(folder.value_or("")), {}};
          const ExpressionModelClassifier classifier(std::move(chosen), {.classify = {.neutral_threshold = threshold}});
          result = classifier.classify(pair.neutral.frame, pair.expressive.frame, pair.neutral.layout);
        }
        return classification_to_python(result);
      },
      py::arg("neutral"), py::arg("expressive"), py::arg("folder"), py::arg("model"), py::arg("threshold"));
  module.def("_action_units", &action_unit_codes);
  module.def("_action_unit_defaults", &action_unit_defaults);
  // The six basic expressions in FAP 2's numbering, neutral left out.
  module.attr("expressions") = std::vector<std::string>(mpeg4_expressions.begin() + 1, mpeg4_expressions.end());
  module.def("_expression_library", [](const std::optional<std::string>& folder) {
    const ExpressionLibrary library = folder ? load_expression_library(*folder) : builtin_expression_library();
    py::list tables;
    for (const Fdt& table : library.tables()) tables.append(fdt_to_python(table));
    return py::make_tuple(tables, library.origin());
  });
}

}  // namespace fapkit::python
