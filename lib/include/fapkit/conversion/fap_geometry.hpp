#pragma once
// FAPs to feature-point positions and back, on a prepared face. A translation FAP moves its
// feature points by value x their step (FaceRig::steps: FAPU along the FAP's axis and sign);
// head rotations (48-50) and eyeball rotations (23-26) are rigid channels, returned apart and
// never applied to the points.
#include <bitset>
#include <span>

#include "fapkit/conversion/face_rig.hpp"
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

// The rigid channels of a frame; a FAP absent from the frame has value 0.
RigidMotion rigid_motion(const FapFrame& frame);

struct DisplacedFace {
  Face face;  // the rig's face with every translation FAP of the frame applied
  RigidMotion rigid;
};

// Applies a frame's low-level translation FAPs to the rig's face; FAPs whose points are
// absent move nothing. High-level FAPs (1, 2), pupil dilation and tongue roll move no point.
DisplacedFace apply_faps(const FaceRig& rig, const FapFrame& frame);

struct RecoveredFaps {
  FapFrame exact;    // the values as measured
  FapFrame rounded;  // the same, rounded to integers
};
// The FAP values that move the rig's face to `displaced`: each FAP's displacement of its
// points along its step, over the step's length (the mean over its points where it moves
// several). Only the translation FAPs listed are set, and only where both faces have the
// points; values are not clamped to a FAP's direction or range. Throws InvalidArgument for
// a FAP that is no translation.
RecoveredFaps recover_faps(const FaceRig& rig, const Face& displaced, std::span<const int> faps);
// The same for rig.in_plane_faps().
RecoveredFaps recover_faps(const FaceRig& rig, const Face& displaced);

// The feature points (by dense index) a frame observes: those with at least one in-plane
// FAP present in the frame, whatever its value (a FAP present with value 0 says that the
// point stays put; a point no present FAP can move is unknown, not fixed).
std::bitset<feature_point_count> observable_points(const FapFrame& frame);

}  // namespace fapkit
