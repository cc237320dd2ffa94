#include "fapkit/faces/face_label.hpp"

#include <filesystem>

namespace fapkit {

std::string face_label(const std::string& name, const std::string& path) {
  if (path == default_face_path) return name + " (built in)";
  return name + " (" + std::filesystem::path(path).filename().string() + ")";
}

}  // namespace fapkit
