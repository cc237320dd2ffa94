#pragma once
// Faces between C++ and the Python package's plain data (name + (84, 3) points array).
#include "bindings.hpp"
#include "fapkit/faces/face.hpp"

namespace fapkit::python {

py::dict face_to_python(const Face& face);
Face face_from_python(const std::string& name, py::array_t<double, py::array::c_style | py::array::forcecast> points);

}  // namespace fapkit::python
