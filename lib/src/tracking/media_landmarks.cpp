#include "fapkit/tracking/media_landmarks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <memory>
#include <mutex>

#include "fapkit/core/error.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/tracking/video_track.hpp"

namespace fapkit {
namespace {

// Below this many pixels on its shorter side a picture is searched enlarged twice, so that faces
// of 40 pixels and more are found.
constexpr int small_picture = 400;

class ImageLandmarks final : public DetectedLandmarks {
 public:
  ImageLandmarks(const std::string& path, std::shared_ptr<const FaceDetector> detector)
      : path_(path), detector_(std::move(detector)) {}
  bool next(LandmarkFrame& frame) override {
    if (done_) return false;
    done_ = true;
    const std::vector<DetectedFace> faces = detect_image_faces(*detector_, read_image(path_), path_);
    frame = landmark_frame_of(faces.front().points, path_);
    frame.confidence = detection_confidence(faces.front().detection.score);
    return true;
  }
  long long skipped() const override { return 0; }

 private:
  std::string path_;
  std::shared_ptr<const FaceDetector> detector_;
  bool done_ = false;
};

class VideoLandmarks final : public DetectedLandmarks {
 public:
  VideoLandmarks(const std::string& path, const FaceTrackerOptions& options, const LandmarkReadOptions& read)
      : track_(path, options), read_(read) {}
  bool next(LandmarkFrame& frame) override {
    TrackedFace face;
    while (track_.next(face)) {
      if (face.success && face.confidence >= read_.min_confidence) {
        frame = landmark_frame_of(face.points, track_.name(), face.frame + 1);
        frame.time = face.time;
        frame.confidence = face.confidence;
        // As for OpenFace's 3D landmarks: the head's rotation undone before the expression is
        // read, and given as the frame's head pose.
        if (face.pose) {
          frame.head = face.pose->rotation;
          if (read_.frontalise)
            for (std::size_t i = 0; i < frame.points.size(); ++i)
              frame.points[i] = Vec2{face.pose->frontal[i].x, face.pose->frontal[i].y};
        }
        ++given_;
        return true;
      }
      ++(face.success ? unsure_ : faceless_);
    }
    if (given_ == 0)
      throw ParseError({track_.name()}, fmt::format("no face found in any of its {} frames{}", track_.frames_read(),
                                                    track_.faces_found() > 0 ? " with the confidence asked for" : ""));
    if (skipped() > 0 && read_.warnings) {
      std::vector<std::string> why;
      if (faceless_ > 0) why.push_back(fmt::format("{} without a face", faceless_));
      if (unsure_ > 0) why.push_back(fmt::format("{} below confidence {:g}", unsure_, read_.min_confidence));
      read_.warnings({"W-LANDMARKS-SKIPPED", {track_.name()},
                      fmt::format("{} of {} frames left out: {}", skipped(), track_.frames_read(), fmt::join(why, ", "))});
    }
    return false;
  }
  long long skipped() const override { return faceless_ + unsure_; }

 private:
  VideoTrack track_;
  LandmarkReadOptions read_;
  long long faceless_ = 0, unsure_ = 0, given_ = 0;
};

}  // namespace

LandmarkFrame landmark_frame_of(const std::vector<Vec2>& pixels, const std::string& name, long long number) {
  LandmarkFrame frame;
  frame.number = number;
  frame.where = {name};
  frame.points.reserve(pixels.size());
  for (const Vec2& p : pixels) frame.points.push_back(Vec2{p.x, -p.y});
  return frame;
}

std::vector<DetectedFace> detect_image_faces(const FaceDetector& detector, const Image& image, const std::string& name,
                                             bool all) {
  DetectOptions options;
  if (std::min(image.width, image.height) < small_picture) options.upsample = 1;
  std::vector<DetectedFace> faces = detector.detect(image, options);
  if (faces.empty()) throw ParseError({name}, fmt::format("no face found in the {}x{} image", image.width, image.height));
  if (!all) faces.resize(1);
  return faces;
}

LandmarkDetector face_tracker_detector(const FaceTrackerOptions& options) {
  // The model, loaded once for every image the detector reads (from any thread).
  struct Loaded {
    std::mutex mutex;
    std::shared_ptr<const FaceDetector> detector;
  };
  auto loaded = std::make_shared<Loaded>();
  return [options, loaded](const std::string& path, const LandmarkReadOptions& read) -> std::unique_ptr<DetectedLandmarks> {
    if (detect_file_kind_of(path).family == FileFamily::video) return std::make_unique<VideoLandmarks>(path, options, read);
    const std::lock_guard lock(loaded->mutex);
    if (!loaded->detector) loaded->detector = std::make_shared<const FaceDetector>(options.model);
    return std::make_unique<ImageLandmarks>(path, loaded->detector);
  };
}

}  // namespace fapkit
