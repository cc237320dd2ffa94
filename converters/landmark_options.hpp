#pragma once
// The options every command that reads landmark files shares (--layout, --pupils,
// --min-confidence, --2d, --face-id, --image-size, --min-jacobian, --model: images and videos are read
// through the face tracker), and those of the commands that read tracks
// (--neutral-frame | --neutral, --fps).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/landmarks/track_source.hpp"
#include "fapkit/operations/landmark_request.hpp"
#include "fapkit/tracking/face_detector.hpp"
#include "fapkit/tracking/face_tracker.hpp"
#include "fit_options.hpp"

namespace fapkit::cli {

// --layout alone, for commands that take no other landmark option.
void add_layout_option(CLI::App& command, std::optional<std::string>& layout);
// --image-size WxH (MediaPipe's fractions), and its parse: nullopt when the text is no size.
void add_image_size_option(CLI::App& command, std::string& image_size);
std::optional<ImageSize> parse_image_size(const std::string& text);
// --shape-model, in every command: the shape predictor's model file, for finding landmarks in
// images (--model is classify's trained model). The tracker's own commands (landmarks, track)
// also take it as --model, the name they first had.
void add_model_option(CLI::App& command, std::string& model, bool also_as_model = false);
// --min-face, --every, --follow, --face-index, --no-smooth: how a video's face is tracked.
void add_tracker_options(CLI::App& command, FaceTrackerOptions& tracker);

struct LandmarkOptions {
  std::optional<std::string> layout;
  std::optional<PupilSource> pupils{};
  double min_confidence = LandmarkReadOptions{}.min_confidence;
  bool flat = false;
  std::optional<long long> face_id;
  std::string image_size;
  FitRegularisationOptions regularisation;
  // Images and videos given for landmark files: --shape-model; the commands that read tracks add
  // add_tracker_options.
  FaceTrackerOptions tracker;

  void add_to(CLI::App& command);
  LandmarkRequest request() const;
  // Warnings go to stderr.
  LandmarkInput input(const RegionSet& regions) const;
  LandmarkFitOptions fit() const;
};

struct TrackOptions {
  std::optional<std::size_t> neutral_frame;
  std::string neutral_file;
  std::optional<double> fps;

  void add_to(CLI::App& command);
  TrackSourceOptions source(LandmarkInput input) const;
};

// On stderr: the track's frames, layout, neutral and rate, and a warning (W-TRACK-FPS) when the
// rate is not from the timestamps nor given.
void print_track(const std::string& track, const TrackInfo& info, bool fps_given);

}  // namespace fapkit::cli
