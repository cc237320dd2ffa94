#pragma once
// A drawn face: a shaded portrait of a face's frontal feature points (head, hair, ears, neck, brows,
// eyes with irises, nose, lips), so that warps can be shown and tested on an image the project
// makes itself, with its landmarks known exactly. Drawn with anti-aliased shapes built from the
// points (smooth curves through them), no fonts, no randomness: the same face gives the same
// pixels.
#include <optional>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/pictures/image_face.hpp"

namespace fapkit {

struct Portrait {
  Image image;  // RGB, size x size
  // By dense feature-point index: each present point of the face in the image's pixels (the
  // "fp" landmark layout).
  std::vector<std::optional<Vec2>> landmarks;
};

// Throws InvalidArgument for a size below 64 or above 8192, or when the face lacks a point the
// drawing is built from (the message lists them).
Portrait draw_portrait(const Face& face, int size = 512);
// The portrait's face as a warp sees it: its landmarks in the "fp" layout.
ImageFace portrait_face(const Portrait& portrait);

}  // namespace fapkit
