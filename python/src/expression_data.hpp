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

}  // namespace fapkit::python
