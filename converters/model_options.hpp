#pragma once
// The --face and --regions options that every command working on a face shares.
#include <CLI/CLI.hpp>
#include <string>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/faces/regions.hpp"

namespace fapkit::cli {

struct ModelOptions {
  std::string face{default_face_path};
  std::string regions;  // empty: the built-in regions

  void add_to(CLI::App& command, bool with_regions = true);
  // Loads and checks the face (warnings to stderr); throws on a face with problems.
  Face load_face() const;
  RegionSet load_regions() const;
  // The checked face and the regions, prepared for conversion.
  FaceRig load_rig() const;
  // How the face is named in legends and reports: its name and file, or "(built in)".
  std::string describe_face(const Face& loaded) const;
};

}  // namespace fapkit::cli
