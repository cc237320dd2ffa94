#pragma once
// The expression bindings that work on a prepared face; conversion.cpp binds them as methods
// of the Python Rig.
#include <optional>
#include <string>

#include "bindings.hpp"
#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit::python {

// The library (a folder of .fdt files, or the built-in one) and how to classify against it.
// weights: "per_region" or "per_point"; anything else, or a threshold <= 0, is InvalidArgument.
struct ExpressionRequest {
  ExpressionRequest(const std::optional<std::string>& folder, double neutral_threshold, const std::string& weights);
  ExpressionLibrary library;
  ClassifyOptions options;
};

// A classification as a dict: neutral, motion, margin, ranking (expression, distance,
// intensity, points; nearest first).
py::dict classification_to_python(const Classification& result);
py::dict classify_table(const FaceRig& rig, const Fdt& table, const ExpressionRequest& request);
py::dict classify_frame(const FaceRig& rig, const FapFrame& frame, const ExpressionRequest& request);
// The stream's plateau, or with `segments` each segment: dicts of part ("plateau", "segment",
// "no_segment"), first, last, plateau (first, last) or None, apex_number, classification.
py::list classify_stream(const FaceRig& rig, const std::string& path, bool segments, const ExpressionRequest& request,
                         std::size_t min_frames);
// FAP 2 records of a stream file replaced by the library's low-level FAPs (fapkit expand).
py::dict expand_fap2(const FaceRig& rig, const std::string& path, const std::optional<std::string>& folder,
                     const std::string& combine);
// An animation script's frames (fapkit animate).
py::dict animate_script(const FaceRig& rig, const std::string& path, const std::optional<std::string>& folder,
                        double fps);

// Action units (action_units.cpp): the library's unit codes; intensities (20,) or (frames, 20)
// to FAP values (68,) or (frames, 68) as au2fap blends them; intensities estimated as aus does,
// as a dict of intensity, left, right, residual and clipped, from FAP values, a table, a
// stream's plateau (every frame with `all`) or a landmark pair; and the emotion they show, as
// classify --by aus does (a classification dict as above).
py::list action_unit_codes();
// The defaults of the options aus and classify --by aus take (AuOptions, ClassifyOptions).
py::dict action_unit_defaults();
py::dict estimate_aus_pair(const FaceRig& rig, const std::string& neutral, const std::string& expressive, double dead_band);
// threshold and unknown_above as ClassifyOptions's neutral_threshold and unknown_above.
ClassifyOptions aus_classify_options(double threshold, std::optional<double> unknown_above);
py::dict classify_aus_frame(const FaceRig& rig, const FapFrame& frame, const ClassifyOptions& options);
py::dict classify_aus_table(const FaceRig& rig, const Fdt& table, const ClassifyOptions& options);
py::dict classify_aus_stream(const FaceRig& rig, const std::string& path, const ClassifyOptions& options);
py::dict classify_aus_pair(const FaceRig& rig, const std::string& neutral, const std::string& expressive,
                           const ClassifyOptions& options, double dead_band);
py::array au_to_fap(const FaceRig& rig, const py::array_t<double, py::array::c_style | py::array::forcecast>& intensities);
py::dict estimate_aus_frames(const FaceRig& rig, const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
                             const std::optional<py::array_t<bool, py::array::c_style | py::array::forcecast>>& mask);
py::dict estimate_aus_table(const FaceRig& rig, const Fdt& table);
py::dict estimate_aus_stream(const FaceRig& rig, const std::string& path, bool all);

}  // namespace fapkit::python
