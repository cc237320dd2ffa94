#include "faces/embedded_specs.hpp"

#include <string>

#include "fapkit/core/error.hpp"

namespace fapkit::detail {

std::string_view required_embedded_spec(std::string_view name) {
  const std::string_view text = embedded_spec(name);
  if (text.empty()) throw Error({"specs/" + std::string(name)}, "not embedded in the library, or empty");
  return text;
}

}  // namespace fapkit::detail
