#pragma once
// One face followed through the frames of a video. The face is searched in the whole frame on
// the first frame, after it was lost, and every `detect_every` frames; on the other frames only
// around its previous box (the box doubled, resampled so that the face is about 110 pixels wide),
// which is fast and gives each frame the detector's margin as its confidence. The 68 landmarks
// are then placed by the shape predictor in the box found, and smoothed over time with a One
// Euro filter per coordinate (scale-free: coordinates in face widths).
#include <optional>
#include <string>
#include <vector>

#include "fapkit/tracking/face_detector.hpp"
#include "fapkit/tracking/one_euro.hpp"

namespace fapkit {

struct FaceTrackerOptions {
  std::string model = default_shape_model;
  // 0: the whole frame is searched only on the first frame and when the face is lost; N: also
  // every N frames (1: every frame, no tracking).
  int detect_every = 0;
  bool smooth = true;
  // In face widths and hertz: still points settle at 1.5 Hz, a point moving at one face width a
  // second is followed at 1.5 + 8 Hz.
  OneEuroParameters smoothing{1.5, 8.0, 1.0};
  // Frames wider than this are searched downscaled to it (the detector finds faces of 80 pixels
  // and more at that scale); the landmarks are placed at full resolution.
  int search_width = 640;
};

struct TrackedFace {
  long long frame = 0;  // 0-based
  double time = 0;      // seconds
  bool success = false;
  double confidence = 0;  // detection_confidence of the frame's margin; 0 without a face
  bool detected = false;  // the whole frame was searched on this frame
  FaceBox box;
  std::vector<Vec2> points;  // 68 pixels when success, else empty
};

class FaceTracker {
 public:
  // Loads the model (FaceDetector's errors).
  explicit FaceTracker(const FaceTrackerOptions& options = {});
  // The face in the next frame (grey or colour); frames come in order with rising times.
  TrackedFace track(const Image& frame, long long index, double time);

 private:
  std::optional<FaceDetection> search_whole(const Image& frame) const;
  std::optional<FaceDetection> search_near(const Image& frame, const FaceBox& previous) const;
  void smooth(TrackedFace& face, bool restart);

  FaceTrackerOptions options_;
  FaceDetector detector_;
  std::optional<FaceBox> previous_;
  std::vector<OneEuroFilter> filters_;  // x and y of each landmark
  double unit_ = 1;                     // the face's width in pixels when its filters started
};

}  // namespace fapkit
