#include "bindings.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/model/deformation_field.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit::python {

void Warnings::emit() const {
  if (collected_.empty()) return;
  const py::object category = py::module_::import("fapkit").attr("FapWarning");
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const Warning& warning : collected_)
    warn(category(to_string(warning), warning.code, warning.where.file, warning.where.line, warning.where.column),
         py::none(), 2);
}

void register_errors() {
  py::register_exception_translator([](std::exception_ptr pointer) {
    if (!pointer) return;
    auto raise = [](const char* name, const Error& error) {
      const py::object type = py::module_::import("fapkit").attr(name);
      const SourceLocation& where = error.where();
      const py::object instance = type(error.what(), where.file, where.line, where.column, error.message());
      PyErr_SetObject(type.ptr(), instance.ptr());
    };
    try {
      std::rethrow_exception(pointer);
    } catch (const ParseError& error) {
      raise("ParseError", error);
    } catch (const IoError& error) {
      raise("FapIOError", error);
    } catch (const InvalidArgument& error) {
      raise("InvalidArgument", error);
    } catch (const Error& error) {
      raise("FapkitError", error);
    }
  });
}

}  // namespace fapkit::python

PYBIND11_MODULE(_fapkit, module) {
  using namespace fapkit::python;
  module.doc() = "The C++ core of the fapkit package; use the names that `import fapkit` gives.";
  register_errors();
  bind_streams(module);
  bind_faces(module);
  bind_tables(module);
  bind_conversion(module);
  bind_landmarks(module);
  bind_expressions(module);
  bind_pictures(module);
  bind_file_commands(module);
  // The library's option structs' defaults, which the Python signatures take rather than
  // writing the numbers again.
  const fapkit::AnimationOptions animation;
  module.def("_defaults", [animation] {
    return py::dict(py::arg("fps") = fapkit::FapHeader{}.fps, py::arg("onset") = animation.onset,
                    py::arg("hold") = animation.hold, py::arg("offset") = animation.offset,
                    py::arg("intensity") = animation.intensity, py::arg("reach") = fapkit::FieldOptions{}.reach);
  });
}
