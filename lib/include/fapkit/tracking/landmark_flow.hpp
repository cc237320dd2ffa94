#pragma once
// Landmarks refined by optical flow from an anchor frame. The shape predictor places each frame's
// landmarks afresh, with an error of several percent of the eyes' distance that changes from frame
// to frame and does not follow motions smaller than itself (a smile on a small face moves the lip
// corners by two or three pixels). The texture around a landmark moves with the skin, and
// pyramidal Lucas-Kanade (translation only, as in Bouguet's description of OpenCV's tracker)
// measures that motion to a tenth of a pixel where the patch has texture in two directions.
// Each point is followed from the anchor frame (the first frame of the track), not from frame to
// frame, so errors do not add up: the detector's error at the anchor stays, constant, and the
// motion is the skin's. A point is taken from the flow only where the flow is sure: a patch with
// texture in both directions, a flow that comes back to where it started when run backwards, and
// a place near the detector's (the flow of a patch whose appearance changed, teeth showing or
// the head turning, goes astray); the others keep the detector's. The anchor's patches are
// compared turned and scaled as the detector's points say the face turned and grew since (their
// least-squares similarity), and the anchor moves to the current frame when the face's size or
// roll changed beyond what that still matches.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/pictures/image.hpp"

namespace fapkit {

struct LandmarkFlowOptions {
  // The patch's half-width at every pyramid level, in that level's pixels: follow_patch takes it
  // as it is; LandmarkFlow sets it to window_share of the outer eye corners' distance (at least
  // 2), so that a patch covers as much of every face.
  int window = 5;
  double window_share = 0.11;
  // The flow is taken where it comes back within this many pixels when run backwards.
  double max_return = 0.5;
  // ... where the patch's weaker gradient direction is at least this strong (the structure
  // tensor's smaller eigenvalue per pixel, for intensities in 0..1): not a flat patch or an edge.
  double min_texture = 1e-4;
  // ... and within this fraction of the outer eye corners' distance of the detector's point.
  double gate = 0.2;
  // The anchor moves on when the eyes' distance changed by more than this factor since it, or
  // the line through the eyes turned by more than this many radians.
  double max_scale = 1.15;
  double max_roll = 0.14;
};

// A grey image as intensities in 0..1, and the same halved level by level (each pixel the mean
// of four).
struct GreyPyramid {
  struct Level {
    int width = 0, height = 0;
    std::vector<float> values;
    float at(int x, int y) const { return values[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  };
  std::vector<Level> levels;
};
// The pyramid of `grey` (one channel) with `levels` levels (at least 1).
GreyPyramid grey_pyramid(const Image& grey, int levels);

// A row-major 2x2 linear map {a, b, c, d}: (x, y) -> (a x + b y, c x + d y).
using LinearMap = std::array<double, 4>;
inline constexpr LinearMap identity_map{1, 0, 0, 1};

// Where the patch around `from` in `before` went in `after`: pyramidal Lucas-Kanade started at
// `guess`, from the top level down, the patch compared as `linear` maps it (the face's rotation
// and scale between the frames: a translation then remains). None where the patch is too flat
// (min_texture) or leaves the image.
std::optional<Vec2> follow_patch(const GreyPyramid& before, const GreyPyramid& after, Vec2 from, Vec2 guess,
                                 const LandmarkFlowOptions& options = {}, const LinearMap& linear = identity_map);

class LandmarkFlow {
 public:
  explicit LandmarkFlow(const LandmarkFlowOptions& options = {}) : options_(options) {}
  // The current frame (grey) and the detector's landmarks on it (68 points, ibug68 order): the
  // landmarks to report. Anchors on the first frame after reset() and when the face's size or
  // roll moved on.
  std::vector<Vec2> refine(const Image& grey, std::span<const Vec2> detected);
  // The next frame starts anew (a face found again, another face).
  void reset() { anchor_.reset(); }
  // Points of the last refine() taken from the flow.
  std::size_t followed() const { return followed_; }

 private:
  struct Anchor {
    Image grey;
    std::vector<Vec2> points;    // reported on the anchor frame
    std::vector<Vec2> detected;  // the detector's there
  };
  LandmarkFlowOptions options_;
  std::optional<Anchor> anchor_;
  std::size_t followed_ = 0;
};

}  // namespace fapkit
