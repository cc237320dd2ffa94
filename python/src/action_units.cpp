// Action units from Python: intensities to FAP values (au2fap's blend), and intensities
// estimated from FAP values, tables and streams (aus), on a prepared face.
#include <pybind11/numpy.h>

#include "expression_data.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/expressions/action_unit_blend.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/expressions/au_estimation.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit::python {

namespace {

py::dict estimates_to_python(const std::vector<AuEstimate>& estimates, bool one) {
  const std::size_t n = library_action_unit_count;
  std::vector<double> intensity(estimates.size() * n), residual(estimates.size());
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    std::copy(estimates[i].intensity.begin(), estimates[i].intensity.end(), intensity.begin() + std::ptrdiff_t(i * n));
    residual[i] = estimates[i].residual;
  }
  std::vector<py::ssize_t> shape{py::ssize_t(estimates.size()), py::ssize_t(n)};
  if (one) shape.erase(shape.begin());
  py::object residuals = one ? py::object(py::float_(residual.front()))
                             : py::object(owned_array(std::move(residual), {py::ssize_t(estimates.size())}));
  return py::dict(py::arg("intensity") = owned_array(std::move(intensity), shape), py::arg("residual") = residuals);
}

}  // namespace

py::list action_unit_codes() {
  py::list codes;
  for (const ActionUnitInfo& unit : library_action_units()) codes.append(action_unit_code(int(unit.number)));
  return codes;
}

py::array au_to_fap(const FaceRig& rig, const py::array_t<double, py::array::c_style | py::array::forcecast>& intensities) {
  const std::size_t n = library_action_unit_count;
  const bool one = intensities.ndim() == 1;
  if (!(one ? intensities.shape(0) == py::ssize_t(n) : intensities.ndim() == 2 && intensities.shape(1) == py::ssize_t(n)))
    throw InvalidArgument({}, "intensities must be an array of 20 action units (fapkit.ACTION_UNITS), or of frames x 20");
  const py::ssize_t frames = one ? 1 : intensities.shape(0);
  std::vector<double> values(std::size_t(frames) * fap_count, 0.0);
  {
    const double* in = intensities.data();
    py::gil_scoped_release released;
    const ActionUnitBlender blender(builtin_action_unit_library(), rig);
    for (py::ssize_t i = 0; i < frames; ++i) {
      const BlendedFrame frame = blender.frame({in + i * py::ssize_t(n), n});
      for (int fap = 3; fap <= fap_count; ++fap)
        if (frame.faps.has(fap)) values[std::size_t(i) * fap_count + std::size_t(fap - 1)] = frame.faps.value(fap);
    }
  }
  std::vector<py::ssize_t> shape{frames, fap_count};
  if (one) shape.erase(shape.begin());
  return owned_array(std::move(values), shape);
}

py::dict estimate_aus_frames(const FaceRig& rig, const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
                             const std::optional<py::array_t<bool, py::array::c_style | py::array::forcecast>>& mask) {
  const bool one = values.ndim() == 1;
  if (!(one ? values.shape(0) == fap_count : values.ndim() == 2 && values.shape(1) == fap_count))
    throw InvalidArgument({}, "values must be an array of 68 FAP values, or of frames x 68");
  if (mask && (mask->size() != values.size() || mask->ndim() != values.ndim()))
    throw InvalidArgument({}, "mask must have the shape of values");
  const py::ssize_t frames = one ? 1 : values.shape(0);
  std::vector<AuEstimate> estimates;
  {
    const double* value = values.data();
    const bool* masked = mask ? mask->data() : nullptr;
    py::gil_scoped_release released;
    const ActionUnitEstimator estimator(builtin_action_unit_library(), rig);
    for (py::ssize_t i = 0; i < frames; ++i)
      estimates.push_back(estimator.estimate(frame_of_row(value + i * fap_count, masked ? masked + i * fap_count : nullptr, i)));
  }
  return estimates_to_python(estimates, one);
}

py::dict estimate_aus_table(const FaceRig& rig, const Fdt& table) {
  std::vector<AuEstimate> estimates;
  {
    py::gil_scoped_release released;
    estimates.push_back(ActionUnitEstimator(builtin_action_unit_library(), rig).estimate(table));
  }
  return estimates_to_python(estimates, true);
}

py::dict estimate_aus_stream(const FaceRig& rig, const std::string& path, bool all) {
  Warnings warnings;
  std::vector<AuEstimate> estimates;
  {
    py::gil_scoped_release released;
    const ActionUnitEstimator estimator(builtin_action_unit_library(), rig);
    FapReader reader(path, {warnings.sink(), std::nullopt});
    if (all) {
      FapFrame frame;
      while (reader.next(frame)) estimates.push_back(estimator.estimate(frame));
    } else {
      const FapToFdtConverter converter(rig);
      estimates.push_back(estimator.estimate(choose_frame(reader, converter, FrameChoice::plateau, 0, expression_plateau).frame));
    }
  }
  warnings.emit();
  return estimates_to_python(estimates, !all);
}

}  // namespace fapkit::python
