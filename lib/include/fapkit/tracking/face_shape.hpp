#pragma once
// 68-point face shapes and what they tell of a face: the similarity (scale, rotation, shift) that
// best carries one shape onto another, the detector box a shape stands in, how far a shape is
// from any face the predictor's mean shape can be turned into, how far it moved from a previous
// frame's, and the face's appearance under it.
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/tracking/face_detector.hpp"

namespace fapkit {

// p -> (a -b; b a) p + shift: a scale and a rotation, then a shift.
struct Similarity {
  double a = 1, b = 0;
  Vec2 shift;
  Vec2 operator()(Vec2 p) const { return {a * p.x - b * p.y + shift.x, b * p.x + a * p.y + shift.y}; }
  double scale() const;
  double angle() const;  // radians, counter-clockwise in x-right, y-down pixels is clockwise on screen
};

// The least-squares similarity carrying `from` onto `to` (the same number of points, at least 2).
Similarity align_shapes(const std::vector<Vec2>& from, const std::vector<Vec2>& to);

// The outer eye corners' distance (landmarks 36 and 45): the unit of the 300-W challenge.
double outer_eye_distance(const std::vector<Vec2>& shape);

// The detector box that the shape predictor would start from to give `shape`: the box in which
// the mean shape (FaceDetector::mean_shape, box units) fits the shape best by scale and shift.
FaceBox box_of_shape(const std::vector<Vec2>& shape, const std::vector<Vec2>& mean);

// The shape's distance from the mean shape after the best similarity: the RMS of the residuals
// over the mean's outer eye distance. A face of any pose the predictor knows, with any
// expression, stays below about 0.15; a set of points that is no face lies well above.
double shape_residual(const std::vector<Vec2>& shape, const std::vector<Vec2>& mean);

// The mean distance of two shapes' corresponding points over the first's outer eye distance.
double shape_difference(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

// How far a shape moved from the previous frame's, in steps a face can take between two frames:
// the largest of its change of scale over 25%, its shift over half the previous box's width,
// and its rotation over 20 degrees (1: the most a face plausibly moves in a frame).
double shape_motion(const std::vector<Vec2>& previous, const std::vector<Vec2>& shape, double box_width);

// The face's appearance: a grey image's pixels sampled on a square grid over the inner face
// (the mean shape's box, less its margins, carried onto the shape by the best similarity, so
// that it turns and scales with the face), normalised to zero mean and unit variance.
std::vector<double> face_patch(const Image& grey, const std::vector<Vec2>& shape, const std::vector<Vec2>& mean);
// The normalised cross-correlation of two patches, -1..1 (0 when either is flat).
double patch_likeness(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace fapkit
