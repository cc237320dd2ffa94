#pragma once
// The options every command that reads landmark files shares: --layout, --pupils,
// --min-confidence, --2d, --image-size.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"

namespace fapkit::cli {

struct LandmarkOptions {
  std::optional<std::string> layout;
  std::string pupils = "own";
  double min_confidence = LandmarkReadOptions{}.min_confidence;
  bool flat = false;
  std::string image_size;

  void add_to(CLI::App& command);
  // Warnings go to stderr.
  LandmarkInput input(const RegionSet& regions) const;
  LandmarkFitOptions fit() const;
};

}  // namespace fapkit::cli
