#include "fapkit/model/expression_name.hpp"

#include <filesystem>

namespace fapkit {

std::string expression_from_file(const std::string& path) {
  if (path.empty() || path == "-") return {};
  std::filesystem::path file(path);
  if (!file.has_filename()) file = file.parent_path();  // a folder given as "joy/"
  return file.stem().string();
}

}  // namespace fapkit
