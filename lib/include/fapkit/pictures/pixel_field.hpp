#pragma once
// A deformation field sampled in pixels on a lattice over an image, its backward map and its fold
// check.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/model/deformation_field.hpp"
#include "fapkit/pictures/image_face.hpp"

namespace fapkit {

// What the fold check found: the field as the warp applies it (the lattice, bilinear between its
// nodes) over the cells that meet the image, and the dense field at pixel resolution in the cells
// where it changes faster than the lattice shows (PixelField::check). Within a cell of either the
// Jacobian determinant is affine, so its least value is at a corner.
struct FieldCheck {
  double min_jacobian = 1;  // smallest determinant of the forward map's Jacobian
  Vec2 worst;               // where, in pixels
  double resolution = 0;    // pixels between the samples whose cell gave min_jacobian
  double jump = 0;          // pixels: the displacement's largest change between two of those samples
  // The lattice's least determinant in the cell of worst: positive where the field folds only
  // between pixels, a step that the lattice smooths into a crease.
  double lattice_jacobian = 1;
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
  // The fold check the warp refuses by: lattice_check, and in the lattice's cells where the field
  // bends (a second difference between nodes of a quarter of a pixel-resolution spacing or more:
  // a step the lattice spreads over a cell) or squeezes the picture to half or less, the dense
  // field sampled again at pixel resolution (the step divided into whole parts of a pixel or
  // less), so that a step that folds between neighbouring pixels is seen. A step of a cell's
  // motion that cancels within the cell, leaving its nodes' differences alone, is not seen. A
  // lattice of a pixel or finer is checked as it is.
  FieldCheck check() const;
  // The lattice alone: exact for the field the warp applies, blind to folds of the dense field
  // between its nodes.
  FieldCheck lattice_check() const;
  // The same field with every displacement times t (intensity t, exactly: see blend). It is
  // checked at pixel resolution in the cells chosen for this one.
  PixelField scaled(double t) const;

  int width() const { return width_; }
  int height() const { return height_; }
  double step() const { return step_; }

 private:
  Vec2 node(int i, int j) const { return d_[std::size_t(j) * std::size_t(nx_) + std::size_t(i)]; }
  // Displacement and its derivatives at a pixel.
  void sample(Vec2 pixel, Vec2& d, Vec2& ddx, Vec2& ddy) const;
  bool meets_image(Vec2 low, double size) const;
  void choose_fast_cells(int subdivision);

  int width_ = 0, height_ = 0;
  double step_ = 1, x0_ = 0, y0_ = 0;  // node (i, j) is at (x0 + i step, y0 + j step)
  int nx_ = 0, ny_ = 0;
  std::vector<Vec2> d_;
  // Pixels outside this box keep their place (the field moves nothing onto them).
  Vec2 moving_low_, moving_high_;

  // What check() samples again: the dense field (times dense_scale_) and the cells, j (nx - 1) + i
  // for cell (i, j), each divided into subdivision_ squared parts.
  struct Dense {
    DeformationField field;
    ImageFace face;
  };
  std::shared_ptr<const Dense> dense_;
  double dense_scale_ = 1;
  int subdivision_ = 1;
  std::vector<std::size_t> fast_cells_;
};

// A determinant as the reports print it: three decimals, or two significant digits for one that
// three decimals would show as 0.000 or -0.000 (a field that folds just barely).
std::string determinant_text(double determinant);
// How far the check lets the field go at `intensity`: "up to intensity X", or "at any intensity".
std::string fold_free_range(const FieldCheck& check, double intensity);
// Why a field that folds is refused: where it folds, how much the displacement changes there
// between neighbouring samples (and what the lattice smooths it to), and fold_free_range. The
// caller adds the remedy in its own words (an option, an argument).
std::string fold_refusal(const FieldCheck& check, double intensity);

}  // namespace fapkit
