// The expression library from Python: its tables, recognition of tables, frames and streams,
// FAP 2 expansion and animation scripts, on a prepared face.
#include "expression_data.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "fapkit/expressions/animation_script.hpp"
#include "fapkit/expressions/expression_model.hpp"
#include "fapkit/expressions/fap2_expansion.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/operations/labelled_pairs_model.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "table_data.hpp"

namespace fapkit::python {
namespace {

// train's and evaluate's request: the pairs' file or folder, landmark_request_option's keywords
// and nearest_table.
LabelledPairsRequest labelled_pairs_request(const std::string& source, const py::dict& options) {
  LabelledPairsRequest request;
  request.source = source;
  for (const auto& [key, value] : options) {
    const std::string name = py::cast<std::string>(key);
    if (value.is_none()) continue;
    if (name == "nearest_table") request.nearest_table = py::cast<bool>(value);
    else if (!landmark_request_option(request.landmarks, name, value))
      throw InvalidArgument({}, fmt::format("training and evaluation take no option {}", name));
  }
  return request;
}

}  // namespace

py::dict classification_to_python(const Classification& result) {
  py::list ranking;
  for (const ExpressionMatch& match : result.ranking)
    ranking.append(py::dict(py::arg("expression") = match.expression, py::arg("distance") = match.distance,
                            py::arg("intensity") = match.intensity, py::arg("points") = match.points,
                            py::arg("limit") = match.limit));
  return py::dict(py::arg("neutral") = result.neutral, py::arg("unknown") = result.unknown,
                  py::arg("tied") = result.tied(), py::arg("verdict") = result.verdict(), py::arg("motion") = result.motion,
                  py::arg("margin") = result.margin(), py::arg("ranking") = ranking);
}

bool landmark_request_option(LandmarkRequest& request, const std::string& name, const py::handle& value) {
  if (name == "layout") request.layout = py::cast<std::string>(value);
  else if (name == "pupils") request.fit.pupils = parse_enum_or_throw<PupilSource>(py::cast<std::string>(value), "pupils");
  else if (name == "shape_model") request.tracker.model = py::cast<std::string>(value);
  else if (name == "min_confidence") request.read.min_confidence = py::cast<double>(value);
  else if (name == "flat") request.read.frontalise = !py::cast<bool>(value);
  else if (name == "face_id") request.read.face_id = py::cast<long long>(value);
  else if (name == "min_jacobian") request.fit.fit.min_jacobian = py::cast<double>(value);
  else if (name == "min_face") request.tracker.min_face = py::cast<double>(value);
  else if (name == "every") request.tracker.detect_every = py::cast<int>(value);
  else if (name == "follow") request.tracker.follow = py::cast<int>(value);
  else if (name == "face_index") request.tracker.face_index = py::cast<int>(value);
  else if (name == "flow") request.tracker.flow = py::cast<bool>(value);
  else if (name == "smooth") request.tracker.smooth = py::cast<bool>(value);
  else return false;
  return true;
}

ClassifyRequest classify_request(const py::dict& options) {
  ClassifyRequest request;
  for (const auto& [key, value] : options) {
    const std::string name = py::cast<std::string>(key);
    if (value.is_none()) continue;
    if (name == "library") request.library = py::cast<std::string>(value);
    else if (name == "model") request.model = py::cast<std::string>(value);
    else if (name == "by") request.by = parse_enum_or_throw<ClassifyBy>(py::cast<std::string>(value), "by");
    else if (name == "all") request.all = py::cast<bool>(value);
    else if (name == "threshold") request.threshold = py::cast<double>(value);
    else if (name == "unknown_above") request.unknown_above = py::cast<double>(value);
    else if (name == "weights") request.weights = parse_enum_or_throw<PointWeights>(py::cast<std::string>(value), "weights");
    else if (name == "min_frames") request.min_frames = py::cast<std::size_t>(value);
    else if (name == "unmasked") request.unmasked = parse_enum_or_throw<UnmaskedPolicy>(py::cast<std::string>(value), "unmasked");
    else if (!landmark_request_option(request.landmarks, name, value))
      throw InvalidArgument({}, fmt::format("classify takes no option {}", name));
  }
  return request;
}

py::list classify_inputs(const FaceRig& rig, const ClassifyRequest& request) {
  Warnings warnings;
  std::vector<ClassifiedInput> rows;
  {
    py::gil_scoped_release released;
    rows = classify_inputs(request, rig, warnings.sink());
  }
  warnings.emit();
  py::list parts;
  for (const ClassifiedInput& row : rows)
    parts.append(py::dict(py::arg("input") = row.input, py::arg("what") = row.what,
                          py::arg("part") = std::string(part_name(row.part)), py::arg("first") = row.first,
                          py::arg("last") = row.last,
                          py::arg("plateau") = row.plateau ? py::object(py::make_tuple((*row.plateau)[0], (*row.plateau)[1]))
                                                           : py::object(py::none()),
                          py::arg("classification") = classification_to_python(row.result)));
  return parts;
}

py::dict classify_table(const FaceRig& rig, const Fdt& table, const ClassifyRequest& request) {
  Classification result;
  {
    py::gil_scoped_release released;
    result = InputClassifier(request, rig).classify(table);
  }
  return classification_to_python(result);
}

py::dict classify_frame(const FaceRig& rig, const FapFrame& frame, const ClassifyRequest& request) {
  Classification result;
  {
    py::gil_scoped_release released;
    result = InputClassifier(request, rig).classify(frame);
  }
  return classification_to_python(result);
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
      [](const std::string& pairs, const std::optional<std::string>& output, const py::dict& options) {
        const LabelledPairsRequest request = labelled_pairs_request(pairs, options);
        Warnings warnings;
        std::optional<ExpressionModel> model;
        {
          py::gil_scoped_release released;
          model = output ? write_labelled_model(request, *output, warnings.sink()).model
                         : train_labelled_model(request, pairs, warnings.sink());
        }
        warnings.emit();
        py::list tables;
        for (const Fdt& table : model->tables.tables()) tables.append(fdt_to_python(table));
        return py::make_tuple(tables, model->discriminant.has_value());
      },
      py::arg("pairs"), py::arg("output"), py::arg("options"));
  module.def(
      "_evaluate_expressions",
      [](const std::string& pairs, const py::dict& options) {
        const LabelledPairsRequest request = labelled_pairs_request(pairs, options);
        Warnings warnings;
        PairEvaluation evaluation;
        {
          py::gil_scoped_release released;
          evaluation = evaluate_labelled_pairs(request, warnings.sink());
        }
        warnings.emit();
        return evaluation_to_python(evaluation);
      },
      py::arg("pairs"), py::arg("options"));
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
