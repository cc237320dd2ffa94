#pragma once
// The expression bindings that work on a prepared face; conversion.cpp binds them as methods
// of the Python Rig.
#include <fmt/format.h>

#include <optional>
#include <string>
#include <string_view>

#include "bindings.hpp"
#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/operations/classify_inputs.hpp"
#include "fapkit/operations/estimate_aus.hpp"
#include "fapkit/landmarks/track_to_fap.hpp"
#include "fapkit/operations/landmark_request.hpp"
#include "fapkit/operations/track_table.hpp"

namespace fapkit::python {

// A classification as a dict: neutral, unknown, tied, verdict, motion, margin, ranking
// (expression, distance, intensity, points, limit; nearest first).
py::dict classification_to_python(const Classification& result);
// One keyword option of how landmark files, images and videos are read and fitted (layout,
// pupils, shape_model, min_confidence, flat, face_id, image_size (width, height), min_jacobian or
// exact, and the tracker's min_face, every, follow, face_index, flow, smooth), set on `request`;
// false for a key that is none of these.
bool landmark_request_option(LandmarkRequest& request, const std::string& name, const py::handle& value);
// The keywords landmark_request_option takes.
std::vector<std::string> landmark_request_options();
// Each keyword option that is not None: `take(name, value)` first (true: taken), then the
// landmark reading's keywords (landmark_request_option); any other is InvalidArgument ("`call`
// takes no option NAME").
template <class Take>
void read_keywords(const py::dict& options, std::string_view call, LandmarkRequest& landmarks, Take&& take) {
  for (const auto& [key, value] : options) {
    const std::string name = py::cast<std::string>(key);
    if (value.is_none() || take(name, value) || landmark_request_option(landmarks, name, value)) continue;
    throw InvalidArgument({}, fmt::format("{} takes no option {}", call, name));
  }
}
// One keyword option of a track's neutral and rate (neutral_frame, neutral_file, fps), set on
// `source`; false for a key that is none of these.
bool track_source_option(TrackSourceOptions& source, const std::string& name, const py::handle& value);
// `fapkit track2fdt`'s request from keyword options (landmark_request_option's, neutral_frame,
// neutral_file, fps, frame: "apex", "plateau" or an index, expression, regions, jobs); None keeps the
// default, an unknown key is InvalidArgument.
TrackTableRequest track_table_request(const py::dict& options);
// `fapkit track2fap`'s options from keyword options (landmark_request_option's, neutral_frame,
// neutral_file, fps, direct, name), the track read on `regions` with its warnings to `warnings`.
TrackFapOptions track_fap_options(const py::dict& options, const RegionSet& regions, const WarningSink& warnings);
// `fapkit classify`'s request from keyword options (library, model, by, all, threshold,
// unknown_above, weights, min_frames, unmasked, layout, pupils, shape_model); a key left out, or
// None, keeps ClassifyRequest's default. An unknown key is InvalidArgument.
ClassifyRequest classify_request(const py::dict& options);
// classify_inputs' rows: dicts of input, what, part, first, last, plateau (first, last) or None,
// classification.
py::list classify_inputs(const FaceRig& rig, const ClassifyRequest& request);
// One table or frame in memory, by the request's classifier.
py::dict classify_table(const FaceRig& rig, const Fdt& table, const ClassifyRequest& request);
py::dict classify_frame(const FaceRig& rig, const FapFrame& frame, const ClassifyRequest& request);
// FAP 2 records of a stream file replaced by the library's low-level FAPs (fapkit expand).
py::dict expand_fap2(const FaceRig& rig, const std::string& path, const std::optional<std::string>& folder,
                     const std::string& combine);
// An animation script's frames (fapkit animate).
py::dict animate_script(const FaceRig& rig, const std::string& path, const std::optional<std::string>& folder,
                        double fps);

// Action units (action_units.cpp): the library's unit codes; intensities (20,) or (frames, 20)
// to FAP values (68,) or (frames, 68) as au2fap blends them; intensities estimated as aus does,
// as a dict of intensity, left, right, residual and clipped, from FAP values, a table, a
// stream's plateau (every frame with `all`) or a landmark pair.
py::list action_unit_codes();
// The defaults of the options aus and classify --by aus take (AuOptions, ClassifyOptions).
py::dict action_unit_defaults();
py::array au_to_fap(const FaceRig& rig, const py::array_t<double, py::array::c_style | py::array::forcecast>& intensities);
// fapkit au2fap: an AU CSV to a FAP stream file; its report (kind, fps, frames, held,
// unfolded_frames, clamped_values, summary: the command's line).
py::dict au_file_to_fap(const FaceRig& rig, const std::string& input, const std::string& output,
                        std::optional<double> fps);
py::dict estimate_aus_frames(const FaceRig& rig, const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
                             const std::optional<py::array_t<bool, py::array::c_style | py::array::forcecast>>& mask);
py::dict estimate_aus_table(const FaceRig& rig, const Fdt& table);
// `fapkit aus`'s request from keyword options (all, dead_band, layout, shape_model,
// neutral_frame, neutral_file, fps); None keeps AusRequest's default, an unknown key is
// InvalidArgument. The estimates of its inputs: one (intensity (20,)) unless `all`.
AusRequest aus_request(const py::dict& options);
py::dict estimate_aus_inputs(const FaceRig& rig, const AusRequest& request);

}  // namespace fapkit::python
