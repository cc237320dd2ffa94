#pragma once
// The pictures that work on a prepared face; conversion.cpp binds them as methods of the Python
// Rig: SVG renders of a face, a table or a frame, and the HTML player of a stream.
#include <optional>
#include <string>

#include "bindings.hpp"
#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit::python {

using ValueArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using MaskArray = py::array_t<bool, py::array::c_style | py::array::forcecast>;
using NumberArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

// What `fapkit render` draws. A table (through its dense field with `field`), or one frame's
// FAP values, or with neither the face alone; `title` and `face_label` (empty: the face's name)
// go into the legend.
std::string render_picture(const FaceRig& rig, const std::optional<Fdt>& table, const std::optional<FapFrame>& frame,
                           bool field, bool labels, const std::string& title, const std::string& face_label);
// fapkit render of a file (operations/render_file.hpp) on the prepared face, with keyword options:
// frame (an index, "apex" or "plateau"), labels, field and landmark_request_option's.
std::string render_file(const FaceRig& rig, const std::string& path, const py::dict& options,
                        const std::string& face_label);
// The player page of a .fap file (read in one pass), or of frames given as arrays (values and
// mask frames x 68, frame numbers).
std::string player_of_file(const FaceRig& rig, const std::string& path, const std::string& title);
std::string player_of_arrays(const FaceRig& rig, const ValueArray& values, const std::optional<MaskArray>& mask,
                             const NumberArray& numbers, double fps, const std::string& title);

}  // namespace fapkit::python
