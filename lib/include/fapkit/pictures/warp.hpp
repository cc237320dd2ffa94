#pragma once
// Warping a face image by an FDT, as the paper's Figure 8 transforms a neutral face into a smile:
// the face is found from its landmarks (a layout's regions and pupil rule), the table becomes a
// dense field in the landmarks' pupil frame (deformation_field.hpp), the field is sampled on a
// lattice of pixels, checked for folds, and the image is resampled backwards: each output pixel
// takes the colour of the point the field carries onto it, found by Newton's method on the
// lattice's bilinear field, read with bilinear interpolation. The output has the input's size.
#include <optional>
#include <string>
#include <vector>

#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/deformation_field.hpp"
#include "fapkit/model/normalize.hpp"
#include "fapkit/pictures/image.hpp"

namespace fapkit {

// A face located in an image of width x height pixels by a set of landmarks. Pixels are y down;
// the pupil frame is that of the landmarks in fapkit's frame (x, -y).
struct ImageFace {
  int width = 0, height = 0;
  PupilFrame pupils;
  std::vector<std::optional<Vec2>> pixels;  // by landmark index, in pixels
  std::vector<int> regions;                 // by landmark index: the layout's region, 0 for none
  std::vector<std::string> names;           // by landmark index: landmark_name

  Vec2 to_normalised(Vec2 pixel) const { return pupils.forward({pixel.x, -pixel.y}); }
  Vec2 to_pixel(Vec2 normalised) const {
    const Vec2 p = pupils.inverse(normalised);
    return {p.x, -p.y};
  }
  // The landmarks that are in a region, in the pupil frame: what shapes the field.
  std::vector<FieldAnchor> anchors() const;
};

// The set's face in an image (the set as the landmark readers give it: check_landmarks passed).
// Throws ParseError at frame.where when a landmark lies outside the image by more than half a
// pixel: the file belongs to another image, or to this one at another size.
ImageFace locate_face(const LandmarkFrame& frame, const LandmarkLayout& layout, int width, int height);

// The first set of a landmark file in image pixels, as a face in an image of width x height:
// .pts, CK+ text, OpenFace CSV (its 2D landmarks) or MediaPipe (fractions of this image's size).
// `layout` as resolve_layout takes it. Feature-point CSVs, in fapkit's frame rather than pixels,
// are refused. With a detector, the path may be the image itself (LandmarkReadOptions::detector).
// Throws ParseError or IoError.
ImageFace read_image_face(const std::string& path, int width, int height, const std::optional<std::string>& layout = {},
                          const WarningSink& warnings = {}, const LandmarkDetector& detector = {});

// Where a table moves the face's landmarks, in pixels: each region landmark by its region's
// motion (region_transfer.hpp, with the face's anchors as the target; scaled by `intensity`), the
// others not at all. The field moves them the same way.
std::vector<std::optional<Vec2>> moved_landmarks(const ImageFace& face, const Fdt& table, double intensity = 1);

// What the fold check found: the field as the warp applies it (the lattice, bilinear between its
// nodes), over the cells that meet the image. Exact for that field: within a cell the Jacobian
// determinant is affine, so its least value is at a corner. Folds of the dense field finer than
// the lattice step do not reach the image and are not seen.
struct FieldCheck {
  double min_jacobian = 1;  // smallest determinant of the forward map's Jacobian
  Vec2 worst;               // where, in pixels
  // The field scaled by any factor below this stays free of folds (every determinant stays
  // positive); infinity when no factor folds it. The field folds when it is 1 or less.
  double fold_free_scale = 0;
  double max_displacement = 0;  // pixels
  bool folds() const { return fold_free_scale <= 1; }
};

// A field in pixels: its forward displacement sampled on a square lattice that covers the image
// (with a margin), interpolated bilinearly between nodes.
class PixelField {
 public:
  // step: lattice spacing in pixels; 0 chooses it from the face's size: a 32nd of half the pupil
  // distance (0.5 to 8 pixels), so that the check sees the same field at any image size.
  PixelField(const DeformationField& field, const ImageFace& face, double step = 0);

  // Where the content at `pixel` goes, minus pixel.
  Vec2 displacement(Vec2 pixel) const;
  // The point the field carries onto `pixel` (the backward map), by Newton's method from `guess`
  // (default: pixel - displacement(pixel)).
  Vec2 source(Vec2 pixel, std::optional<Vec2> guess = {}) const;
  FieldCheck check() const;
  // The same field with every displacement times t (intensity t, exactly: see blend).
  PixelField scaled(double t) const;

  int width() const { return width_; }
  int height() const { return height_; }
  double step() const { return step_; }

 private:
  Vec2 node(int i, int j) const { return d_[std::size_t(j) * std::size_t(nx_) + std::size_t(i)]; }
  // Displacement and its derivatives at a pixel.
  void sample(Vec2 pixel, Vec2& d, Vec2& ddx, Vec2& ddy) const;

  int width_ = 0, height_ = 0;
  double step_ = 1, x0_ = 0, y0_ = 0;  // node (i, j) is at (x0 + i step, y0 + j step)
  int nx_ = 0, ny_ = 0;
  std::vector<Vec2> d_;
  // Pixels outside this box keep their place (the field moves nothing onto them).
  Vec2 moving_low_, moving_high_;
};

// The image resampled through the field: out(q) = image(field.source(q)), bilinear, edges clamped.
// Throws InvalidArgument when the sizes differ.
Image warp_image(const Image& image, const PixelField& field);

// Figure 8's overlay, drawn into a colour copy of the image: each region's outline (around its
// landmarks) and a grid over the face, both carried by `field` (pass an identity field for the
// neutral face).
Image draw_field_overlay(const Image& image, const ImageFace& face, const DeformationField& field);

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

// left | right, with a white gap of `gap` pixels; the same size and channels. Throws InvalidArgument otherwise.
Image side_by_side(const Image& left, const Image& right, int gap = 8);

}  // namespace fapkit
