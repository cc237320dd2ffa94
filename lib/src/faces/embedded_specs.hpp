#pragma once
#include <string_view>
#include <vector>

namespace fapkit::detail {
// The text of a file of specs/ (by its path below specs/, e.g. "faps.xml",
// "layouts/ibug68.xml"), embedded at build time; empty when there is no such file.
std::string_view embedded_spec(std::string_view name);

// The same, for the tables the library cannot do without (the FAP table, the default face, the
// regions, the layouts): throws Error naming specs/<name> when it is missing or empty.
std::string_view required_embedded_spec(std::string_view name);

// The names of the embedded files whose path starts with `folder` ("expressions/"), in the
// order of the embedded table (sorted by path).
std::vector<std::string_view> embedded_spec_names(std::string_view folder);
}  // namespace fapkit::detail
