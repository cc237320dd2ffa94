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
  read_keywords(options, "train_expressions or evaluate_expressions", request.landmarks,
                [&](const std::string& name, const py::handle& value) {
                  if (name != "nearest_table") return false;
                  request.nearest_table = py::cast<bool>(value);
                  return true;
                });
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

namespace {

// As the command's --min-jacobian and --exact, which exclude each other (exact() drops the
// cross-validation and the bound), in either order.
void set_fit_rule(LandmarkRequest& request, bool exact, const py::handle& value) {
  const bool was_exact = !request.fit.fit.cross_validate;
  const bool was_bound = request.fit.fit.min_jacobian != default_min_jacobian;
  if (exact ? was_bound : was_exact) throw InvalidArgument({}, "exact and min_jacobian exclude each other");
  if (!exact) request.fit.fit.min_jacobian = py::cast<double>(value);
  else if (py::cast<bool>(value)) request.fit.fit = request.fit.fit.exact();
}

struct LandmarkKeyword {
  std::string_view name;
  void (*set)(LandmarkRequest&, const py::handle&);
};

// Every keyword of how landmark files, images and videos are read and fitted, with the command's
// option it stands for: the one list the bindings read and _landmark_options() shows.
const LandmarkKeyword landmark_keywords[] = {
    {"layout", [](LandmarkRequest& r, const py::handle& v) { r.layout = py::cast<std::string>(v); }},  // --layout
    {"pupils", [](LandmarkRequest& r, const py::handle& v) {  // --pupils
       r.fit.pupils = parse_enum_or_throw<PupilSource>(py::cast<std::string>(v), "pupils");
     }},
    {"shape_model", [](LandmarkRequest& r, const py::handle& v) { r.tracker.model = py::cast<std::string>(v); }},
    {"min_confidence", [](LandmarkRequest& r, const py::handle& v) { r.read.min_confidence = py::cast<double>(v); }},
    {"flat", [](LandmarkRequest& r, const py::handle& v) { r.read.frontalise = !py::cast<bool>(v); }},  // --2d
    {"face_id", [](LandmarkRequest& r, const py::handle& v) { r.read.face_id = py::cast<long long>(v); }},
    {"image_size", [](LandmarkRequest& r, const py::handle& v) {
       const auto [width, height] = py::cast<std::pair<double, double>>(v);
       if (!(width > 0) || !(height > 0)) throw InvalidArgument({}, "image_size is (width, height) in pixels, both above 0");
       r.read.image_size = ImageSize{width, height};
     }},
    {"min_jacobian", [](LandmarkRequest& r, const py::handle& v) { set_fit_rule(r, false, v); }},
    {"exact", [](LandmarkRequest& r, const py::handle& v) { set_fit_rule(r, true, v); }},
    {"min_face", [](LandmarkRequest& r, const py::handle& v) { r.tracker.min_face = py::cast<double>(v); }},
    {"every", [](LandmarkRequest& r, const py::handle& v) { r.tracker.detect_every = py::cast<int>(v); }},
    {"follow", [](LandmarkRequest& r, const py::handle& v) { r.tracker.follow = py::cast<int>(v); }},
    {"face_index", [](LandmarkRequest& r, const py::handle& v) { r.tracker.face_index = py::cast<int>(v); }},
    {"flow", [](LandmarkRequest& r, const py::handle& v) { r.tracker.flow = py::cast<bool>(v); }},      // --no-flow
    {"smooth", [](LandmarkRequest& r, const py::handle& v) { r.tracker.smooth = py::cast<bool>(v); }},  // --no-smooth
};

}  // namespace

bool landmark_request_option(LandmarkRequest& request, const std::string& name, const py::handle& value) {
  for (const LandmarkKeyword& keyword : landmark_keywords)
    if (keyword.name == name) {
      keyword.set(request, value);
      return true;
    }
  return false;
}

std::vector<std::string> landmark_request_options() {
  std::vector<std::string> names;
  for (const LandmarkKeyword& keyword : landmark_keywords) names.emplace_back(keyword.name);
  return names;
}

ClassifyRequest classify_request(const py::dict& options) {
  ClassifyRequest request;
  read_keywords(options, "classify", request.landmarks, [&](const std::string& name, const py::handle& value) {
    if (name == "library") request.library = py::cast<std::string>(value);
    else if (name == "model") request.model = py::cast<std::string>(value);
    else if (name == "by") request.by = parse_enum_or_throw<ClassifyBy>(py::cast<std::string>(value), "by");
    else if (name == "all") request.all = py::cast<bool>(value);
    else if (name == "threshold") request.threshold = py::cast<double>(value);
    else if (name == "unknown_above") request.unknown_above = py::cast<double>(value);
    else if (name == "weights") request.weights = parse_enum_or_throw<PointWeights>(py::cast<std::string>(value), "weights");
    else if (name == "min_frames") request.min_frames = py::cast<std::size_t>(value);
    else if (name == "unmasked") request.unmasked = parse_enum_or_throw<UnmaskedPolicy>(py::cast<std::string>(value), "unmasked");
    else return false;
    return true;
  });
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
  module.def("_landmark_options", &landmark_request_options);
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
