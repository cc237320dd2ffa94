#pragma once
// A deformation field drawn over a face image: region outlines and a grid carried by the field.
#include "fapkit/model/deformation_field.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/pictures/image_face.hpp"

namespace fapkit {

// Figure 8's overlay, drawn into a colour copy of the image: each region's outline (around its
// landmarks) and a grid over the face, both carried by `field` (pass an identity field for the
// neutral face).
Image draw_field_overlay(const Image& image, const ImageFace& face, const DeformationField& field);

}  // namespace fapkit
