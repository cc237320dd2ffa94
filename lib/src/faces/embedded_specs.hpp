#pragma once
#include <string_view>

namespace fapkit::detail {
// The text of a file of specs/ (by its path below specs/, e.g. "faps.xml",
// "layouts/ibug68.xml"), embedded at build time; empty when there is no such file.
std::string_view embedded_spec(std::string_view name);
}  // namespace fapkit::detail
