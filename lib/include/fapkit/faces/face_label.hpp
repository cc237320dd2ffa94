#pragma once
// How a face is named in legends and reports: its name and the file it came from, or
// "(built in)" for the built-in face.
#include <string>

#include "fapkit/faces/face.hpp"

namespace fapkit {

// name: the face's own (Face::name); path: what it was loaded from (default_face_path for the
// built-in face).
std::string face_label(const std::string& name, const std::string& path);

}  // namespace fapkit
