#include "landmark_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>

#include "command.hpp"

namespace fapkit::cli {
namespace {

// "1280x720" as a size; nullopt when it is not one.
std::optional<ImageSize> parse_image_size(const std::string& text) {
  double width = 0, height = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf%c", &width, &x, &height, &rest) != 3 || (x != 'x' && x != 'X') ||
      !(width > 0) || !(height > 0))
    return std::nullopt;
  return ImageSize{width, height};
}

}  // namespace

void LandmarkOptions::add_to(CLI::App& command) {
  command.add_option("--layout", layout,
                     fmt::format("Landmark layout: {}, or a layout file (default: from the file's point count)",
                                 fmt::join(layout_names(), ", ")));
  command.add_option("--pupils", pupils,
                     "Whose pupils normalise an expressive set: own (the paper; the head may move) or neutral (sets "
                     "already in one frame)")
      ->check(CLI::IsMember({"own", "neutral"}))
      ->capture_default_str();
  command.add_option("--min-confidence", min_confidence, "OpenFace rows below this confidence are skipped")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  command.add_flag("--2d", flat, "OpenFace: the 2D image landmarks, not the frontalised 3D ones");
  command.add_option("--image-size", image_size, "MediaPipe: the image's WIDTHxHEIGHT in pixels (e.g. 1280x720)")
      ->check(CLI::Validator(
          [](std::string& text) { return parse_image_size(text) ? std::string() : "expected WIDTHxHEIGHT, e.g. 1280x720"; },
          "WxH"));
}

LandmarkInput LandmarkOptions::input(const RegionSet& regions) const {
  LandmarkInput input;
  input.read.warnings = print_warning;
  input.read.min_confidence = min_confidence;
  input.read.frontalise = !flat;
  input.layout = layout;
  input.regions = regions;
  if (!image_size.empty()) input.read.image_size = parse_image_size(image_size);
  return input;
}

LandmarkFitOptions LandmarkOptions::fit() const {
  LandmarkFitOptions options;
  options.pupils = pupils == "neutral" ? PupilSource::neutral : PupilSource::own;
  return options;
}

}  // namespace fapkit::cli
