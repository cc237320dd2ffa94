#pragma once
// One set of face landmarks as the readers give it: frontal 2D points in fapkit's frame (+x the
// image's right = the subject's left for a non-mirrored image, +y up; image coordinates are
// flipped, 3D tracker output is frontalised first), with what a tracker adds: frame number,
// time, head rotation and gaze.
#include <optional>
#include <vector>

#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/core/geometry.hpp"

namespace fapkit {

// Head rotation in radians, signed as FAPs 48-50 count: pitch down, yaw to the subject's left,
// roll with the top of the head toward the subject's right.
struct HeadRotation {
  double pitch = 0, yaw = 0, roll = 0;
  friend bool operator==(const HeadRotation&, const HeadRotation&) = default;
};

struct LandmarkFrame {
  long long number = 0;         // as the file numbers it (OpenFace counts from 1); 0 for a single set
  std::optional<double> time;   // seconds, where the file has timestamps
  // By landmark index; empty entries are points the set lacks (feature-point files give any
  // subset; the other formats give every point).
  std::vector<std::optional<Vec2>> points;
  std::optional<HeadRotation> head;
  // How sure the source was of the set (0..1): OpenFace's confidence column, the face tracker's;
  // none for a set that was given or computed.
  std::optional<double> confidence;
  // Eye rotations relative to the head (FAPs 23-26), where the file has gaze.
  std::optional<EyeAngles> left_eye, right_eye;
  SourceLocation where;  // the set's line (a row of a sequence), for messages

  std::size_t count() const;  // points present
};

}  // namespace fapkit
