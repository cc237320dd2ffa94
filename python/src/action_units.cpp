// Action units from Python: intensities to FAP values (au2fap's blend), intensities estimated
// from FAP values, tables, streams and landmark pairs (aus), and the emotion they show
// (classify --by aus), on a prepared face, with the library's option structs' defaults.
#include <fmt/format.h>
#include <pybind11/numpy.h>

#include "expression_data.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/core/enum_names.hpp"
#include "fapkit/expressions/action_unit_blend.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/expressions/au_emotions.hpp"
#include "fapkit/expressions/au_estimation.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit::python {

namespace {

py::dict estimates_to_python(const std::vector<SidedAuEstimate>& estimates, bool one) {
  const std::size_t n = library_action_unit_count;
  std::vector<double> both(estimates.size() * n), left(both.size()), right(both.size()), residual(estimates.size());
  long long clipped = 0;
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    const auto at = std::ptrdiff_t(i * n);
    std::copy(estimates[i].both.intensity.begin(), estimates[i].both.intensity.end(), both.begin() + at);
    std::copy(estimates[i].left.intensity.begin(), estimates[i].left.intensity.end(), left.begin() + at);
    std::copy(estimates[i].right.intensity.begin(), estimates[i].right.intensity.end(), right.begin() + at);
    residual[i] = estimates[i].both.residual;
    clipped += estimates[i].both.clipped + estimates[i].left.clipped + estimates[i].right.clipped > 0;
  }
  std::vector<py::ssize_t> shape{py::ssize_t(estimates.size()), py::ssize_t(n)};
  if (one) shape.erase(shape.begin());
  py::object residuals = one ? py::object(py::float_(residual.front()))
                             : py::object(owned_array(std::move(residual), {py::ssize_t(estimates.size())}));
  return py::dict(py::arg("intensity") = owned_array(std::move(both), shape), py::arg("left") = owned_array(std::move(left), shape),
                  py::arg("right") = owned_array(std::move(right), shape), py::arg("residual") = residuals,
                  py::arg("clipped") = clipped);
}

}  // namespace

py::list action_unit_codes() {
  py::list codes;
  for (const std::string& code : library_action_unit_codes()) codes.append(code);
  return codes;
}

py::dict action_unit_defaults() {
  const AuOptions au;
  const ClassifyOptions classify;
  return py::dict(py::arg("dead_band") = au.landmark_dead_band, py::arg("scale") = std::string(to_string(au.scale)),
                  py::arg("presence") = au_presence_threshold, py::arg("threshold") = classify.neutral_threshold,
                  py::arg("unknown_above") = classify.unknown_above);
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

py::dict au_file_to_fap(const FaceRig& rig, const std::string& input, const std::string& output,
                        std::optional<double> fps) {
  Warnings warnings;
  AuFileReport report;
  std::string summary;
  {
    py::gil_scoped_release released;
    const ActionUnitBlender blender(builtin_action_unit_library(), rig);
    report = au_file_to_fap(input, output, blender, {fps, warnings.sink()});
    summary = au_file_summary(report, input, output);
  }
  warnings.emit();
  return py::dict(py::arg("kind") = std::string(to_string(report.kind)), py::arg("fps") = report.fps,
                  py::arg("frames") = report.frames, py::arg("held") = report.held,
                  py::arg("unfolded_frames") = report.unfolded_frames, py::arg("clamped_values") = report.clamped_values,
                  py::arg("summary") = summary);
}

py::dict estimate_aus_frames(const FaceRig& rig, const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
                             const std::optional<py::array_t<bool, py::array::c_style | py::array::forcecast>>& mask) {
  const bool one = values.ndim() == 1;
  if (!(one ? values.shape(0) == fap_count : values.ndim() == 2 && values.shape(1) == fap_count))
    throw InvalidArgument({}, "values must be an array of 68 FAP values, or of frames x 68");
  if (mask && (mask->size() != values.size() || mask->ndim() != values.ndim()))
    throw InvalidArgument({}, "mask must have the shape of values");
  const py::ssize_t frames = one ? 1 : values.shape(0);
  std::vector<SidedAuEstimate> estimates;
  {
    const double* value = values.data();
    const bool* masked = mask ? mask->data() : nullptr;
    py::gil_scoped_release released;
    const ActionUnitEstimator estimator(builtin_action_unit_library(), rig);
    for (py::ssize_t i = 0; i < frames; ++i) {
      const FapFrame frame = frame_of_row(value + i * fap_count, masked ? masked + i * fap_count : nullptr, i);
      estimates.push_back(estimator.estimate_sides(frame_motion(rig, frame)));
    }
  }
  return estimates_to_python(estimates, one);
}

py::dict estimate_aus_table(const FaceRig& rig, const Fdt& table) {
  std::vector<SidedAuEstimate> estimates;
  {
    py::gil_scoped_release released;
    estimates.push_back(ActionUnitEstimator(builtin_action_unit_library(), rig).estimate_sides(table_motion(rig, table)));
  }
  return estimates_to_python(estimates, true);
}

AusRequest aus_request(const py::dict& options) {
  AusRequest request;
  read_keywords(options, "estimate_aus", request.landmarks, [&](const std::string& name, const py::handle& value) {
    if (name == "all") request.all = py::cast<bool>(value);
    else if (name == "dead_band") request.au.landmark_dead_band = py::cast<double>(value);
    else if (name == "neutral_frame") request.neutral_frame = py::cast<std::size_t>(value);
    else if (name == "neutral_file") request.neutral_file = py::cast<std::string>(value);
    else if (name == "fps") request.fps = py::cast<double>(value);
    else return false;
    return true;
  });
  return request;
}

py::dict estimate_aus_inputs(const FaceRig& rig, const AusRequest& request) {
  Warnings warnings;
  std::vector<SidedAuEstimate> estimates;
  {
    py::gil_scoped_release released;
    estimate_aus_inputs(request, rig, [&](const AuRow& row) { estimates.push_back(row.estimate); }, warnings.sink());
  }
  warnings.emit();
  return estimates_to_python(estimates, !request.all && estimates.size() == 1);
}

}  // namespace fapkit::python
