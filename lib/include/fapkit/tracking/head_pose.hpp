#pragma once
// The head's rotation from the 68 landmarks of one frame, and the landmarks turned back to a
// frontal view. The 3D face is fapkit's default face: the positions of the feature points that
// the ibug68 layout's landmarks are (44 of them). A scaled orthographic camera is fitted to those
// landmarks by least squares (with Eigen; its polar decomposition makes the fit a scaled rotation): its
// rotation is the pose, as FAPs 48-50 sign it. Frontalising keeps each landmark's own 2D
// position (so the expression stays in it) and gives it the model's depth (a landmark that is no
// feature point that of the nearest one that is), then undoes the rotation: what OpenFace's 3D
// landmarks give after R^T (P - T).
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"

namespace fapkit {

struct HeadPose {
  HeadRotation rotation;  // radians, FAPs 48-50's signs (landmark_frame.hpp)
  Vec2 centre;            // pixels: the fitted model's centre in the image
  // Per landmark: its position in the head's frame, in pixels about `centre` (x the subject's
  // left, y up, z toward the camera): frontal, with the expression kept.
  std::vector<Vec3> frontal;
};

// The pose of 68 landmarks (pixels, y down). Throws InvalidArgument for another count.
HeadPose estimate_head_pose(const std::vector<Vec2>& pixels);

}  // namespace fapkit
