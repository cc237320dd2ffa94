#include "output_names.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "fapkit/core/error.hpp"

namespace fapkit::cli {

void check_output_name(const std::string& path, std::initializer_list<std::string_view> extensions, std::string_view what) {
  if (path == "-") return;
  std::string extension = std::filesystem::path(path).extension().string();
  if (extension.empty()) return;
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (std::find(extensions.begin(), extensions.end(), extension) != extensions.end()) return;
  throw InvalidArgument({path}, fmt::format("this command writes {} ({}); a {} name would say another format", what,
                                            fmt::join(extensions, " or "), extension));
}

void check_fap_output_name(const std::string& path) { check_output_name(path, {".fap"}, "a FAP stream"); }

}  // namespace fapkit::cli
