#include "landmark_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>

#include "command.hpp"
#include "number_checks.hpp"
#include "enum_option.hpp"
#include "fapkit/tracking/media_landmarks.hpp"

namespace fapkit::cli {

std::optional<ImageSize> parse_image_size(const std::string& text) {
  double width = 0, height = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf%c", &width, &x, &height, &rest) != 3 || (x != 'x' && x != 'X') ||
      !(width > 0) || !(height > 0))
    return std::nullopt;
  return ImageSize{width, height};
}

void add_image_size_option(CLI::App& command, std::string& image_size) {
  command.add_option("--image-size", image_size, "MediaPipe: the image's WIDTHxHEIGHT in pixels (e.g. 1280x720)")
      ->check(CLI::Validator(
          [](std::string& text) { return parse_image_size(text) ? std::string() : "expected WIDTHxHEIGHT, e.g. 1280x720"; },
          "WxH"));
}

void add_layout_option(CLI::App& command, std::optional<std::string>& layout) {
  command.add_option("--layout", layout,
                     fmt::format("Landmark layout: {}, or a layout file (default: from the file's point count)",
                                 fmt::join(layout_names(), ", ")));
}

void add_model_option(CLI::App& command, std::string& model, bool also_as_model) {
  command.add_option(also_as_model ? "--shape-model,--model" : "--shape-model", model, "For images and videos: dlib's 68-landmark shape predictor model (Debian: libdlib-data)")
      ->capture_default_str();
}

void add_tracker_options(CLI::App& command, FaceTrackerOptions& tracker) {
  command.add_option("--min-face", tracker.min_face,
                     "For videos: the smallest face found, as the face box's width in pixels (about 2.3 pupil "
                     "distances); smaller costs time")
      ->check(CLI::Range(8.0, 1e6))
      ->capture_default_str();
  command.add_option("--every", tracker.detect_every,
                     "For videos: search the whole frame every N frames too (default 0: only on the first frame and "
                     "when the face is lost; 1: every frame)")
      ->check(whole_number_from(0));
  command.add_option("--follow", tracker.follow,
                     "For videos: frames a face the detector misses is followed from its landmarks before it is lost")
      ->check(whole_number_from(0))
      ->capture_default_str();
  command.add_option("--face-index", tracker.face_index,
                     "For videos: the face a track starts on, 0 the largest (then kept, never swapped for another)")
      ->check(whole_number_from(0))
      ->capture_default_str();
  command.add_flag("--no-flow{false}", tracker.flow,
                   "For videos: the landmarks as the shape predictor places them, not refined by optical flow");
  command.add_flag("--no-smooth{false}", tracker.smooth, "For videos: no temporal smoothing (One Euro filter) of the landmarks");
}

void LandmarkOptions::add_to(CLI::App& command) {
  add_layout_option(command, layout);
  add_enum_option(command, "--pupils", pupils,
                  "Whose pupils normalise an expressive set: aligned (the neutral's, carried by the sets' rigid "
                  "landmarks; the head may move), own (the paper) or neutral (sets already in one frame). "
                  "Default: aligned to name a pair by the nearest table, own to fit a table or read action units");
  command.add_option("--min-confidence", min_confidence, "OpenFace rows below this confidence are skipped")
      ->check(number_in(0, 1))
      ->capture_default_str();
  command.add_flag("--2d", flat, "OpenFace: the 2D image landmarks, not the frontalised 3D ones");
  command.add_option("--face-id", face_id,
                     "OpenFace tracks of several faces (track --all-faces): this face_id's rows (default: the first "
                     "row's face)")
      ->check(whole_number_from(0));
  add_image_size_option(command, image_size);
  regularisation.add_to(command);
  add_model_option(command, tracker.model);
}

LandmarkRequest LandmarkOptions::request() const {
  LandmarkRequest request;
  request.layout = layout;
  request.read.min_confidence = min_confidence;
  request.read.frontalise = !flat;
  request.read.face_id = face_id;
  if (!image_size.empty()) request.read.image_size = parse_image_size(image_size);
  request.fit.pupils = pupils;
  request.fit.fit = regularisation.apply(request.fit.fit);
  request.tracker = tracker;
  return request;
}

LandmarkInput LandmarkOptions::input(const RegionSet& regions) const { return request().input(regions, print_warning); }

LandmarkFitOptions LandmarkOptions::fit() const { return request().fit; }

void TrackOptions::add_to(CLI::App& command) {
  auto* index = command.add_option("--neutral-frame", neutral_frame,
                                   "The track's neutral: this frame (0-based over its usable frames)")
                    ->check(whole_number_from(0));
  auto* file = command.add_option("--neutral", neutral_file, "The neutral: a landmark file of its own");
  index->excludes(file);
  command.add_option("--fps", fps, "Frame rate (default: from the track's timestamps, else 30)")
      ->check(positive_number());
}

TrackSourceOptions TrackOptions::source(LandmarkInput input) const {
  TrackSourceOptions options;
  options.input = std::move(input);
  options.neutral_frame = neutral_frame;
  if (!neutral_file.empty()) options.neutral_file = neutral_file;
  options.fps = fps;
  return options;
}

void print_track(const std::string& track, const TrackInfo& info, bool fps_given) {
  const TrackNeutral& neutral = info.neutral;
  std::string which = neutral.file == track ? fmt::format("frame {}", neutral.index) : neutral.file;
  if (neutral.file != track && neutral.candidates > 1) which += fmt::format(", its frame {}", neutral.index);
  which += neutral.frame.where.line > 0
               ? fmt::format(" (number {}, line {})", neutral.frame.number, neutral.frame.where.line)
               : fmt::format(" (number {})", neutral.frame.number);
  if (neutral.chosen)
    which += fmt::format(
        ": the track opens at rest for {} of the first {} frames; of them the least deformed, {:.3g} normalised units "
        "from their median shape",
        neutral.resting, neutral.candidates, neutral.deformation);
  fmt::print(stderr, "{}: {} frames ({} rows skipped), layout {}, {:.6g} fps{}\nneutral: {}\n", track, info.frames,
             info.skipped, info.layout, info.rate.fps, info.rate.from_timestamps ? " from the timestamps" : "", which);
  if (!fps_given && !info.rate.from_timestamps)
    print_warning({"W-TRACK-FPS", {track}, fmt::format("{}: {} fps assumed (give --fps)", info.rate.note, info.rate.fps)});
}

}  // namespace fapkit::cli
