#pragma once
// The paper's pose and scale normalisation: a similarity that puts the pupil midpoint at
// the origin and the pupils at (-1, 0) and (1, 0).
#include "fapkit/core/geometry.hpp"

namespace fapkit {

// p1 is the pupil on the image's left, the subject's right eye (MPEG-4 FP 3.6); p2 is
// FP 3.5. Input coordinates are y-up (MPEG-4 model coordinates, frontal projection); the
// transform is a rotation, a uniform scale and a translation, never a reflection, so y
// stays up: a point below the midpoint by half the pupil distance lands on (0, -1).
// Image coordinates (y down) must be flipped before.
class PupilFrame {
 public:
  // Throws InvalidArgument when a pupil is not finite or the pupils coincide.
  PupilFrame(Vec2 p1, Vec2 p2);

  Vec2 forward(Vec2 model) const;       // model coordinates -> normalised
  Vec2 inverse(Vec2 normalised) const;  // normalised -> model coordinates

  Vec2 origin() const { return midpoint_; }  // the pupil midpoint, in model coordinates
  double scale() const { return scale_; }    // model units per normalised unit: half the pupil distance
  Vec2 axis() const { return axis_; }        // unit vector p1 -> p2, in model coordinates

 private:
  Vec2 midpoint_;
  Vec2 axis_;
  double scale_ = 1;
};

}  // namespace fapkit
