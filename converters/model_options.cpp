#include "model_options.hpp"

#include <fmt/core.h>


#include "command.hpp"
#include "fapkit/faces/face_label.hpp"

namespace fapkit::cli {

void ModelOptions::add_to(CLI::App& command, bool with_regions) {
  command.add_option("--face", face, "Neutral face: a face file, or 'default' for the built-in one")
      ->capture_default_str();
  if (with_regions) command.add_option("--regions", regions, "Regions file (default: the built-in regions)");
}

Face ModelOptions::load_face() const {
  Face loaded = fapkit::load_face(face, print_warning);
  check_face(loaded);
  return loaded;
}

RegionSet ModelOptions::load_regions() const {
  return regions.empty() ? default_regions() : fapkit::load_regions(regions);
}

FaceRig ModelOptions::load_rig() const { return FaceRig(load_face(), load_regions()); }

std::string ModelOptions::describe_face(const Face& loaded) const {
  return face_label(loaded.name, face);
}

}  // namespace fapkit::cli
