// Facial Deformation Tables as plain data: (expression, subjects, parameters (16, 12),
// std (16, 12) or None, points or None), read and written in every FDT format.
#include "bindings.hpp"
#include "enum_names.hpp"
#include "table_data.hpp"

namespace fapkit::python {

py::list fit_report_to_python(const std::array<RegionFitReport, region_count>& report) {
  py::list rows;
  for (const RegionFitReport& region : report)
    rows.append(py::dict(py::arg("region") = region.region, py::arg("points") = region.points,
                         py::arg("rank") = region.rank, py::arg("condition") = region.condition,
                         py::arg("rms_residual") = region.rms_residual,
                         py::arg("model") = std::string(to_string(region.model)), py::arg("bounded") = region.bounded,
                         py::arg("min_jacobian") = region.min_jacobian, py::arg("ridge") = region.ridge,
                         py::arg("damping") = region.damping, py::arg("unfolding") = region.unfolding));
  return rows;
}

py::tuple fdt_to_python(const Fdt& table) {
  std::vector<double> parameters, spread;
  for (const QuadraticMap& map : table.regions)
    for (double value : map.parameters()) parameters.push_back(value);
  py::object std_dev = py::none();
  if (table.std_dev) {
    for (const auto& row : *table.std_dev) spread.insert(spread.end(), row.begin(), row.end());
    std_dev = owned_array(std::move(spread), {region_count, quadratic_parameter_count});
  }
  const py::object points = table.points ? py::object(py::str(std::string(to_string(*table.points)))) : py::none();
  py::object reference = py::none();
  if (has_reference(table)) {
    py::list regions;
    for (const RegionReference& region : table.reference) {
      py::list named;
      for (const ReferencePoint& point : region) named.append(py::make_tuple(point.name, point.position.x, point.position.y));
      regions.append(named);
    }
    reference = regions;
  }
  return py::make_tuple(table.expression, table.subjects,
                        owned_array(std::move(parameters), {region_count, quadratic_parameter_count}), std_dev,
                        points, reference);
}

namespace {
void copy_rows(const ParameterArray& array, const char* what, std::array<FdtParameters, region_count>& rows) {
  if (array.ndim() != 2 || array.shape(0) != region_count || array.shape(1) != quadratic_parameter_count)
    throw InvalidArgument({}, std::string(what) + " must be an array of 16 regions x 12 parameters (a1..a6, b1..b6)");
  const double* data = array.data();
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (std::size_t j = 0; j < std::size_t(quadratic_parameter_count); ++j)
      rows[k][j] = data[k * std::size_t(quadratic_parameter_count) + j];
}
}  // namespace

Fdt fdt_from_python(const std::string& expression, std::optional<int> subjects, const ParameterArray& parameters,
                    const std::optional<ParameterArray>& std_dev, const std::optional<std::string>& points,
                    const ReferenceList& reference) {
  Fdt table;
  table.expression = expression;
  table.subjects = subjects;
  if (points) {
    table.points = parse_enum_or_throw<FittedPoints>(*points, "points");
  }
  std::array<FdtParameters, region_count> rows{};
  copy_rows(parameters, "parameters", rows);
  for (std::size_t k = 0; k < rows.size(); ++k) table.regions[k] = QuadraticMap::from_parameters(rows[k]);
  if (std_dev) {
    table.std_dev.emplace();
    copy_rows(*std_dev, "std", *table.std_dev);
  }
  if (reference) {
    if (reference->size() != std::size_t(region_count))
      throw InvalidArgument({}, "reference must hold 16 lists of (name, x, y), one per region");
    for (std::size_t k = 0; k < reference->size(); ++k)
      for (const auto& [name, x, y] : (*reference)[k]) table.reference[k].push_back({name, {x, y}});
  }
  return table;
}

Fdt fdt_of(const py::handle& table) {
  if (!py::hasattr(table, "parameters")) return fdt_from_python({}, std::nullopt, py::cast<ParameterArray>(table), std::nullopt);
  const py::object std_dev = table.attr("std"), subjects = table.attr("subjects"), points = table.attr("points");
  return fdt_from_python(py::cast<std::string>(table.attr("expression")),
                         subjects.is_none() ? std::nullopt : std::optional<int>(py::cast<int>(subjects)),
                         py::cast<ParameterArray>(table.attr("parameters")),
                         std_dev.is_none() ? std::nullopt : std::optional<ParameterArray>(py::cast<ParameterArray>(std_dev)),
                         points.is_none() ? std::nullopt : std::optional<std::string>(py::cast<std::string>(points)),
                         py::cast<ReferenceList>(table.attr("reference")));
}

void bind_tables(py::module_& module) {
  module.def("_load_fdt", [](const std::string& path) {
    Fdt table;
    {
      py::gil_scoped_release released;
      table = read_fdt(path);
    }
    return fdt_to_python(table);
  });
  module.def("_save_fdt", [](const std::string& path, const std::string& expression, std::optional<int> subjects,
                             const ParameterArray& parameters, const std::optional<ParameterArray>& std_dev,
                             const std::optional<std::string>& points, const std::optional<std::string>& format,
                             const ReferenceList& reference) {
    const Fdt table = fdt_from_python(expression, subjects, parameters, std_dev, points, reference);
    py::gil_scoped_release released;
    write_fdt(table, path, enum_named<FdtFormat>(format, "format"));
  });
  module.def("_format_fdt", [](const std::string& expression, std::optional<int> subjects,
                               const ParameterArray& parameters, const std::optional<ParameterArray>& std_dev,
                               const std::optional<std::string>& points, const std::string& format,
                               const ReferenceList& reference) {
    return format_fdt(fdt_from_python(expression, subjects, parameters, std_dev, points, reference), parse_enum_or_throw<FdtFormat>(format, "format"));
  });
  module.def("_fdt_formats", &enum_name_list<FdtFormat>);
  module.attr("region_count") = region_count;
  module.attr("parameter_names") = std::vector<std::string>(quadratic_parameter_names.begin(), quadratic_parameter_names.end());
  module.def("_identity_map", [] {
    const QuadraticMap identity = QuadraticMap::identity();
    std::vector<double> parameters(identity.a.begin(), identity.a.end());
    parameters.insert(parameters.end(), identity.b.begin(), identity.b.end());
    return parameters;
  });
}

}  // namespace fapkit::python
