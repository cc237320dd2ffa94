#pragma once
// The --face and --regions options that every command working on a face shares.
#include <CLI/CLI.hpp>
#include <string>

#include "fapkit/face.hpp"
#include "fapkit/regions.hpp"

namespace fapkit::cli {

struct ModelOptions {
  std::string face = "default";
  std::string regions;  // empty: the built-in regions

  void add_to(CLI::App& command, bool with_regions = true);
  // Loads and checks the face (warnings to stderr); throws on a face with problems.
  Face load_face() const;
  RegionSet load_regions() const;
};

}  // namespace fapkit::cli
