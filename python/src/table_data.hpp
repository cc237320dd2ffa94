#pragma once
// FDTs between C++ and the Python package's plain data.
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "bindings.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit::python {

using ParameterArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// (expression, subjects, parameters (16, 12), std (16, 12) or None, points "fap"/"dense" or None,
// reference: 16 lists of (name, x, y), or None for a table without one).
py::tuple fdt_to_python(const Fdt& table);
// One dict per region: region, points, rank, condition, rms_residual, model, bounded,
// min_jacobian, damping.
py::list fit_report_to_python(const std::array<RegionFitReport, region_count>& report);
using ReferenceList = std::optional<std::vector<std::vector<std::tuple<std::string, double, double>>>>;
// Throws InvalidArgument for arrays of another shape, points other than "fap", "dense", None, or
// a reference that is not 16 lists of (name, x, y).
Fdt fdt_from_python(const std::string& expression, std::optional<int> subjects, const ParameterArray& parameters,
                    const std::optional<ParameterArray>& std_dev, const std::optional<std::string>& points = std::nullopt,
                    const ReferenceList& reference = std::nullopt);
// A table handed over from Python whole: a fapkit.Fdt with every field it holds (expression,
// subjects, parameters, std, points, reference), or a (16, 12) array of parameters alone. A
// table's fields decide more than its maps (the points it was fitted on say which points a warp
// or a comparison holds it to), so no binding takes the parameters apart from them.
Fdt fdt_of(const py::handle& table);

}  // namespace fapkit::python
