#pragma once
// FAPs to feature-point positions and back. A translation FAP moves its feature point by
// value x FAPU along its axis and sign (fap_info()); head rotations (48-50) and eyeball
// rotations (23-26) are rigid channels, returned apart and never applied to the points.
#include <bitset>
#include <span>
#include <vector>

#include "fapkit/faces/face.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

// Angles in radians, positive as the standard's FAP directions: pitch = down, yaw = to the
// subject's left, roll = top of the head toward the subject's right.
struct EyeAngles {
  double pitch = 0, yaw = 0;
  friend bool operator==(const EyeAngles&, const EyeAngles&) = default;
};
struct RigidMotion {
  double head_pitch = 0, head_yaw = 0, head_roll = 0;  // FAPs 48, 49, 50
  EyeAngles left_eye, right_eye;                       // FAPs 25/23 and 26/24
  friend bool operator==(const RigidMotion&, const RigidMotion&) = default;
};

struct DisplacedFace {
  Face face;  // the neutral face with every translation FAP of the frame applied
  RigidMotion rigid;
};

// True for FAPs that translate a point within the frontal plane (axis x or y).
bool is_in_plane(int fap);

// Applies a frame's low-level translation FAPs to a neutral face, in the units fapu(neutral)
// gives; FAPs whose point is absent move nothing. High-level FAPs (1, 2), pupil dilation and
// tongue roll do not move points. Throws InvalidArgument when the face has no FAPU.
DisplacedFace apply_faps(const Face& neutral, const FapFrame& frame);

// The in-plane translation FAPs whose feature points the face has, ascending.
std::vector<int> in_plane_faps(const Face& face);

struct RecoveredFaps {
  FapFrame exact;    // the values as measured
  FapFrame rounded;  // the same, rounded to integers
};
// The FAP values that move `neutral` to `displaced`: each FAP's displacement of its point
// along its axis and sign, over its unit (the mean over its points where it moves several).
// Only the translation FAPs listed are set, and only those whose points both faces have;
// values are not clamped to a FAP's direction or range. Throws InvalidArgument for a FAP
// that is no translation.
RecoveredFaps recover_faps(const Face& neutral, const Face& displaced, std::span<const int> faps);
// The same for in_plane_faps(neutral).
RecoveredFaps recover_faps(const Face& neutral, const Face& displaced);

// The feature points (by dense index) a frame observes: those with at least one in-plane
// FAP present in the frame, whatever its value (a FAP present with value 0 says that the
// point stays put; a point no present FAP can move is unknown, not fixed).
std::bitset<feature_point_count> observable_points(const FapFrame& frame);

}  // namespace fapkit
