// Faces as a name, an (84, 3) array of feature points (NaN where a point is absent, rows in
// the order of feature_point_ids()), the declared FAPU and the problems that make it unusable.
#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "face_data.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/faces/face_label.hpp"

namespace fapkit::python {

py::dict face_to_python(const Face& face) {
  std::vector<double> points(std::size_t(feature_point_count) * 3, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < face.points.size(); ++i)
    if (const auto& p = face.points[i]) {
      points[3 * i] = p->x;
      points[3 * i + 1] = p->y;
      points[3 * i + 2] = p->z;
    }
  py::dict result;
  result["name"] = face.name;
  result["source"] = face.source;
  result["points"] = owned_array(std::move(points), {feature_point_count, 3});
  try {
    const FapuDistances units = fapu(face);
    result["fapu"] = py::dict(py::arg("IRISD0") = units.irisd0, py::arg("ES0") = units.es0,
                              py::arg("ENS0") = units.ens0, py::arg("MNS0") = units.mns0, py::arg("MW0") = units.mw0);
  } catch (const InvalidArgument&) {
    result["fapu"] = py::none();  // not measurable: the problems say which points are missing
  }
  result["fapu_declared"] = face.declared_fapu.has_value();
  std::vector<std::string> problems;
  for (const FaceProblem& problem : face_problems(face)) problems.push_back(problem.message);
  result["problems"] = problems;
  return result;
}

Face face_from_python(const std::string& name, py::array_t<double, py::array::c_style | py::array::forcecast> points) {
  if (points.ndim() != 2 || points.shape(0) != feature_point_count || (points.shape(1) != 3 && points.shape(1) != 2))
    throw InvalidArgument({}, "face points must be an array of 84 x 3 (or 84 x 2), NaN where a point is absent");
  Face face;
  face.name = name;
  const auto width = points.shape(1);
  const double* data = points.data();
  for (py::ssize_t i = 0; i < feature_point_count; ++i) {
    const double* row = data + i * width;
    if (std::isnan(row[0]) || std::isnan(row[1])) continue;
    face.points[std::size_t(i)] = Vec3{row[0], row[1], width == 3 && !std::isnan(row[2]) ? row[2] : 0.0};
  }
  return face;
}

namespace {

py::dict load(const std::string& path) {
  Warnings warnings;
  Face face;
  {
    py::gil_scoped_release released;
    face = load_face(path, warnings.sink());
  }
  warnings.emit();
  return face_to_python(face);
}

std::vector<std::string> point_ids() {
  std::vector<std::string> ids;
  for (const auto& point : feature_point_table()) ids.push_back(point.id);
  return ids;
}

}  // namespace

void bind_faces(py::module_& module) {
  module.def("_load_face", &load, py::arg("path"));
  module.def("_feature_point_ids", &point_ids);
  module.def("_face_label", &face_label, py::arg("name"), py::arg("path"));
  module.def("_check_face_points", [](const std::string& name, py::array_t<double> points) {
    return face_to_python(face_from_python(name, points));
  });
}

}  // namespace fapkit::python
