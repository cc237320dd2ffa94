#pragma once
// Warping a face image by an FDT, as the paper's Figure 8 transforms a neutral face into a smile:
// the face is found from its landmarks (a layout's regions and pupil rule), the table becomes a
// dense field in the landmarks' pupil frame (deformation_field.hpp), the field is sampled on a
// lattice of pixels, checked for folds, and the image is resampled backwards: each output pixel
// takes the colour of the point the field carries onto it, found by Newton's method on the
// lattice's bilinear field, read with bilinear interpolation. The output has the input's size.
#include "fapkit/model/deformation_field.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/pictures/image_face.hpp"
#include "fapkit/pictures/pixel_field.hpp"

namespace fapkit {

// The image resampled through the field: out(q) = image(field.source(q)), bilinear, edges clamped.
// Throws InvalidArgument when the sizes differ.
Image warp_image(const Image& image, const PixelField& field);

struct WarpOptions {
  double intensity = 1;
  FieldOptions field;
  double step = 0;            // lattice spacing in pixels; 0: from the face (PixelField)
  bool grid = false;          // draw_field_overlay on the pictures
  bool side_by_side = false;  // the neutral image (with its overlay) on the left
};

// One table on one face image, prepared once: the field, its lattice and its fold check; then the
// pictures at the full intensity or any fraction of it (an animation's frames).
class FaceWarp {
 public:
  // Throws InvalidArgument when the image's size is not the face's.
  FaceWarp(Image image, ImageFace face, const Fdt& table, WarpOptions options = {});

  const FieldCheck& check() const { return check_; }
  const ImageFace& face() const { return face_; }
  // The picture at `fraction` of the intensity (1: the table at options.intensity).
  Image picture(double fraction = 1) const;

 private:
  Image image_;
  ImageFace face_;
  Fdt table_;
  WarpOptions options_;
  PixelField field_;
  FieldCheck check_;
};

}  // namespace fapkit
