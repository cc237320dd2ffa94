#pragma once
// Lines carried by a dense field, for pictures of it (the SVG render, the raster overlay). Points
// stay in the pupil frame; callers put them on their page.
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/model/deformation_field.hpp"

namespace fapkit::detail {

inline constexpr double line_piece = 0.02;  // pupil-frame length of the pieces lines are cut into

// The path cut into pieces no longer than `piece`, each point carried by the field.
std::vector<Vec2> carried_path(const DeformationField& field, const std::vector<Vec2>& path, bool closed, double piece);
// The lines of a grid over [low, high], `spacing` apart both ways, each carried by the field.
std::vector<std::vector<Vec2>> carried_grid(const DeformationField& field, Vec2 low, Vec2 high, double spacing,
                                            double piece);

// Figure 8's grid over a face: lines `spacing` apart over the field's anchors widened by 0.3, carried.
std::vector<std::vector<Vec2>> face_grid(const DeformationField& field, double spacing = 0.2);

struct RegionOutline {
  int region = 0;
  std::vector<Vec2> path;  // closed
};
// Each region's outline (a padded hull of its anchors, 0.07 around them), carried by the field.
std::vector<RegionOutline> region_outlines(const DeformationField& field);

}  // namespace fapkit::detail
