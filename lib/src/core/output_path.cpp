#include "fapkit/core/output_path.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "fapkit/core/error.hpp"

namespace fapkit {

namespace fs = std::filesystem;

void check_output_folder(const std::string& path) {
  if (path == "-") return;
  const fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) return;
  std::error_code error;
  if (fs::is_directory(folder, error)) return;
  const bool exists = fs::exists(folder, error);
  throw InvalidArgument({path}, exists ? fmt::format("{} is not a folder", folder.string())
                                       : fmt::format("the folder {} does not exist (make it first)", folder.string()));
}

void check_output_folder_target(const std::string& folder) {
  check_output_folder(folder);
  std::error_code error;
  if (fs::exists(folder, error) && !fs::is_directory(folder, error))
    throw InvalidArgument({folder}, "this is a file, not a folder to write the tables into");
}

void prepare_output_folder(const std::string& folder) {
  check_output_folder_target(folder);
  std::error_code error;
  if (fs::is_directory(folder, error)) return;
  fs::create_directory(folder, error);
  if (error) throw IoError({folder}, fmt::format("cannot make the folder: {}", error.message()));
}

void check_output_path(const std::string& path, std::span<const std::string_view> extensions, std::string_view what) {
  if (path == "-") return;
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (!extension.empty() && std::find(extensions.begin(), extensions.end(), extension) == extensions.end())
    throw InvalidArgument({path}, fmt::format("this command writes {} ({}); a {} name would say another format", what,
                                              fmt::join(extensions, " or "), extension));
  check_output_folder(path);
}

void check_output_path(const std::string& path, std::initializer_list<std::string_view> extensions, std::string_view what) {
  check_output_path(path, std::span<const std::string_view>(extensions.begin(), extensions.size()), what);
}

void check_fap_output_path(const std::string& path) { check_output_path(path, {".fap"}, "a FAP stream"); }

}  // namespace fapkit
