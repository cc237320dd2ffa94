#pragma once
// Shared by the binding files: fapkit's errors become the Python exceptions of the fapkit
// package (fapkit.ParseError is a ValueError with file, line and column), and warnings
// collected while the GIL is released go to Python's warnings module afterwards.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit::python {

namespace py = pybind11;

// Collects warnings where Python cannot be called (the GIL released); emit() hands them to
// warnings.warn as fapkit.FapWarning, with their code and place.
class Warnings {
 public:
  WarningSink sink() {
    return [this](const Warning& warning) { collected_.push_back(warning); };
  }
  void emit() const;

 private:
  std::vector<Warning> collected_;
};

// Registers the translation of fapkit::Error and its subclasses.
void register_errors();

// A C-contiguous array that owns the vector it views (no copy).
template <class T, class Allocator>
py::array_t<T> owned_array(std::vector<T, Allocator>&& data, std::vector<py::ssize_t> shape) {
  using Vector = std::vector<T, Allocator>;
  auto* owner = new Vector(std::move(data));
  py::capsule release(owner, [](void* pointer) { delete static_cast<Vector*>(pointer); });
  return py::array_t<T>(shape, owner->data(), release);
}

// The same for 0/1 bytes viewed as numpy's bool.
template <class Allocator>
py::array owned_bool_array(std::vector<std::uint8_t, Allocator>&& data, std::vector<py::ssize_t> shape) {
  using Vector = std::vector<std::uint8_t, Allocator>;
  auto* owner = new Vector(std::move(data));
  py::capsule release(owner, [](void* pointer) { delete static_cast<Vector*>(pointer); });
  return py::array(py::dtype("bool"), shape, {}, owner->data(), release);
}

// One frame from a row of 68 values and its mask row (null: FAPs 3..68 set; FAP 1 and 2 need a
// mask).
inline FapFrame frame_of_row(const double* values, const bool* mask, long long number) {
  FapFrame frame;
  frame.number = number;
  for (int fap = 1; fap <= fap_count; ++fap)
    if (mask ? mask[fap - 1] : fap > 2) frame.set(fap, values[fap - 1]);
  return frame;
}

// A stream as the dict the Python FapStream is made from: values, mask, frame_numbers,
// visemes, expressions, fps, name.
py::dict stream_to_python(const FapStream& stream);

void bind_streams(py::module_& module);
void bind_faces(py::module_& module);
void bind_tables(py::module_& module);
void bind_conversion(py::module_& module);
void bind_landmarks(py::module_& module);
void bind_expressions(py::module_& module);
void bind_pictures(py::module_& module);
void bind_file_commands(py::module_& module);

}  // namespace fapkit::python
