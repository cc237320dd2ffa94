#pragma once
// One face followed through the frames of a video. The whole frame is searched on the first
// frame, after the face was lost, and every `detect_every` frames, at the scale that finds faces
// down to `min_face` pixels; on the other frames the face is searched only around its previous
// box (the box doubled, resampled so that the face is about 110 pixels wide). Where the detector
// misses it there (blur, a hand, a turn) the face is followed from its previous landmarks for up
// to `follow` frames. The 68 landmarks are placed by the shape predictor, checked (face_shape.hpp:
// the predictor's agreement with itself from a second start, the shape's plausibility as a face)
// into the frame's confidence, refined by optical flow where it is sure (landmark_flow.hpp), and
// smoothed over time with a One Euro filter per coordinate (scale-free: coordinates in face
// widths); the head's pose is estimated from them (head_pose.hpp).
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fapkit/tracking/face_detector.hpp"
#include "fapkit/tracking/head_pose.hpp"
#include "fapkit/tracking/landmark_flow.hpp"
#include "fapkit/tracking/one_euro.hpp"

namespace fapkit {

struct FaceTrackerOptions {
  std::string model = default_shape_model;
  // The smallest face the whole-frame search finds, as the width of the detector's box in pixels
  // (about 2.3 times the pupils' distance): the frame is searched resampled by
  // detector_window / min_face. Halving it quadruples the time of a whole-frame search.
  double min_face = 36;
  // 0: the whole frame is searched only on the first frame and when the face is lost; N: also
  // every N frames (1: every frame). A scheduled search that misses the face falls back on the
  // search around its box, so it never finds less.
  int detect_every = 0;
  // Frames in a row the face is followed from its previous landmarks where the detector misses
  // it, before it is called lost.
  int follow = 12;
  // The face a track starts on (at the start and after the face was lost): the Nth largest of
  // those the whole-frame search is sure of, from 0. Once tracked, a face keeps its identity.
  int face_index = 0;
  // The landmarks refined by optical flow from the track's anchor frame (landmark_flow.hpp), where
  // it is sure: motions smaller than the shape predictor's error, and a steadier track.
  bool flow = true;
  bool smooth = true;
  // In face widths and hertz: still points settle at 3 Hz, a point moving at one face width a
  // second is followed at 3 + 8 Hz. With the optical flow the landmarks are steady enough that a
  // lower cutoff mostly delays an expression: at 1.5 Hz the lip corners of the corpus photograph
  // smiling at half size (tests/cli/test_tracking_cli.cpp) lagged so that their FAPs correlated
  // 0.70 to 0.87 with the smile, at 3 Hz 0.79 to 0.93; the corpus video's landmark jitter (mean
  // second difference) is then 0.0043 of the eye distance, 0.0033 at 1.5 Hz, 0.0114 unsmoothed.
  OneEuroParameters smoothing{3.0, 8.0, 1.0};
};

// Below this confidence a detection or a followed face is taken for no face.
inline constexpr double face_confidence_floor = 0.5;

// What a frame's confidence is made of, each a factor that is 1 where the landmarks are surely
// right and falls smoothly to 0 (face_tracker.cpp gives the bounds):
struct ConfidenceEvidence {
  // The detector's margin at the face's own scale; none for a face followed from its landmarks.
  std::optional<double> margin;
  // A followed face: the likeness of its appearance to the last frame the detector saw it in
  // (patch_likeness); other texture under the shape is not alike.
  std::optional<double> likeness;
  // A face tracked from the previous frame: how far its shape moved (shape_motion); a detection
  // that jumps in size or place is another thing than the face.
  std::optional<double> motion;
  // How far the shape predictor moves when started again from the box its own shape stands in
  // (shape_difference): a face's shape is a fixed point.
  double restart = 0;
  // The shape's distance from the predictor's mean face (shape_residual).
  double residual = 0;
};
double track_confidence(const ConfidenceEvidence& evidence);

struct TrackedFace {
  long long frame = 0;  // 0-based
  double time = 0;      // seconds
  bool success = false;
  // 0..1, how sure the landmarks are right (face_tracker.cpp, track_confidence); 0 without a face
  double confidence = 0;
  bool detected = false;  // the whole frame was searched on this frame
  bool followed = false;  // the detector missed the face: followed from its previous landmarks
  FaceBox box;
  std::vector<Vec2> points;  // 68 pixels when success, else empty
  std::optional<HeadPose> pose;  // of the points, when success
};

// What the tracker of one of several faces is told (MultiFaceTracker): where the others are, so
// that it never takes theirs, and where its own face starts.
struct TrackingContext {
  std::span<const FaceBox> elsewhere;  // the other faces' boxes: a detection centred in one is theirs
  // A face not yet tracked starts on this detection (one of sure_faces: placed as the tracker of
  // one face places what its whole-frame search found), not by a whole-frame search.
  std::optional<FaceDetection> start;
  bool restart = true;  // false: a face once lost is not searched for again (its track ends)
};

class FaceTracker {
 public:
  // Loads the model (FaceDetector's errors). Throws InvalidArgument for options out of range.
  explicit FaceTracker(const FaceTrackerOptions& options = {});
  // With a detector of its own already loaded (several trackers share one; the options' model is
  // not read).
  FaceTracker(const FaceTrackerOptions& options, std::shared_ptr<const FaceDetector> detector);
  // The face in the next frame (grey or colour); frames come in order with rising times.
  TrackedFace track(const Image& frame, long long index, double time, const TrackingContext& context = {});
  // The faces a whole-frame search is sure enough of to start a track on, largest first.
  std::vector<FaceDetection> sure_faces(const Image& frame) const;

 private:
  struct Candidate {
    FaceBox box;
    std::optional<double> margin;  // the detector's, at the face's own scale; none when followed
  };
  struct Followed;
  struct Placed {
    Candidate candidate;
    std::vector<Vec2> points;
    double confidence = 0;
  };
  // The faces of the whole frame (each searched again around its box, at the scale tracking
  // searches at, so that every box is of one kind), placed, above the floor, largest first.
  std::vector<Placed> search_whole(const Image& frame) const;
  std::optional<FaceDetection> search_near(const Image& frame, const FaceBox& previous) const;
  // The landmarks in the candidate's box and their confidence; `previous` is the face tracked
  // up to this frame.
  Placed place(const Image& frame, const Candidate& candidate, const Followed* previous = nullptr) const;
  void smooth(TrackedFace& face, bool restart);

  FaceTrackerOptions options_;
  std::shared_ptr<const FaceDetector> detector_;
  struct Followed {
    FaceBox box;
    std::vector<Vec2> points;  // as the predictor placed them, unsmoothed
    int misses = 0;            // frames in a row the detector missed it
    std::vector<double> look;  // face_patch on the last frame the detector saw it in
  };
  std::optional<Followed> face_;
  LandmarkFlow flow_;
  std::vector<OneEuroFilter> filters_;  // x and y of each landmark
  double unit_ = 1;                     // the face's width in pixels when its filters started
};

}  // namespace fapkit
