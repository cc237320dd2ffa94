#pragma once
// The face formats' file kinds (registered in face_formats.cpp). The landmark readers take a face
// CSV as a feature-point set, so they name its kind.
#include "fapkit/core/file_kind.hpp"

namespace fapkit::detail {

extern const FileKind face_csv_kind;

}  // namespace fapkit::detail
