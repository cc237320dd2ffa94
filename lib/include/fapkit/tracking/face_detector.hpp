#pragma once
// Faces in a picture and their 68 landmarks (the iBUG 300-W layout, `ibug68`), with dlib: its
// frontal face detector (HOG features and a linear classifier, built in) and its shape predictor
// (an ensemble of regression trees, Kazemi and Sullivan 2014), whose trained model Debian ships
// in the package libdlib-data. Points are image pixels, x right, y down, as .pts files count.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/core/geometry.hpp"
#include "fapkit/pictures/image.hpp"

namespace fapkit {

// Where Debian's libdlib-data installs the 68-point model.
inline constexpr const char* default_shape_model = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

struct FaceBox {
  double left = 0, top = 0, right = 0, bottom = 0;  // pixels
  double width() const { return right - left; }
  double height() const { return bottom - top; }
  Vec2 centre() const { return {(left + right) / 2, (top + bottom) / 2}; }
  double area() const { return width() * height(); }
  bool contains(Vec2 p) const { return p.x >= left && p.x <= right && p.y >= top && p.y <= bottom; }
};

struct FaceDetection {
  FaceBox box;
  double score = 0;  // the classifier's margin: 0 is its threshold, larger is surer
};

struct DetectedFace {
  FaceDetection detection;
  std::vector<Vec2> points;  // 68, pixels
};

// The detector's margin as a confidence in 0..1: a logistic that gives 0.5 at a margin of -0.5
// (the lowest a tracked face is searched with) and 0.73 at the detector's own threshold, so that
// the OpenFace convention (below 0.7: a failed detection) lands near that threshold.
double detection_confidence(double score);

// The side of the detector's scanning window in pixels: the smallest face box it finds in a
// picture searched at its own size.
inline constexpr double detector_window = 80;

struct DetectOptions {
  // Faces smaller than the detector's window are found on the picture enlarged this many times
  // by two (dlib's pyramid); each doubling costs about four times the time.
  int upsample = 0;
  double threshold = 0;  // the margin a detection needs
  std::optional<FaceBox> region;  // set: only this part of the image is searched
  // The image (or region) resampled by this factor before the search: below 1 faster, faces
  // below 80 / scale pixels are missed. Boxes come back in the image's pixels.
  double scale = 1;
};

// The shape predictor's model file is absent: a program says how its user names another.
class MissingShapeModel : public IoError {
 public:
  using IoError::IoError;
};

class FaceDetector {
 public:
  // Loads the shape predictor's model. Throws MissingShapeModel when the file is absent (naming the
  // package libdlib-data, which provides the default) or ParseError when it is not such a model.
  explicit FaceDetector(const std::string& model = default_shape_model);
  ~FaceDetector();
  FaceDetector(FaceDetector&&) noexcept;
  FaceDetector& operator=(FaceDetector&&) noexcept;

  // The faces of an image (any channels; colour is read as its luma), largest first.
  std::vector<FaceDetection> find(const Image& image, const DetectOptions& options = {}) const;
  // The 68 landmarks of the face in `box`, the box as the detector gives it.
  std::vector<Vec2> landmarks(const Image& image, const FaceBox& box) const;
  // Both: every face with its landmarks, largest first.
  std::vector<DetectedFace> detect(const Image& image, const DetectOptions& options = {}) const;
  // The model's mean shape, where its regression starts: the 68 points in units of the
  // detector's box (0, 0 its top left, 1, 1 its bottom right).
  const std::vector<Vec2>& mean_shape() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// An image as one grey channel (the luma of Rec. 601, as JPEG's YCbCr has it; alpha dropped);
// grey images are returned as they are.
Image to_grey(const Image& image);

}  // namespace fapkit
