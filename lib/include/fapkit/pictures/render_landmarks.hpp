#pragma once
// A landmark set as SVG, in the frame the readers give (y up, the subject's right on the image's
// left): each landmark a marker in its region's colour (grey where it is in no region), the
// landmarks that are feature points ringed, each region's outline around its landmarks, and the
// pupils the layout gives the set (crosses). Element classes: "landmark" (one per point present,
// id "landmark-<index>"), "fp-landmark" (the ring of a feature-point landmark), "pupil" (ids
// "pupil-3.6", "pupil-3.5"), "region" (id "region-<n>"), "region-number", "label"; the legend is
// the group with id "legend".
#include <string>

#include "fapkit/faces/regions.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/pictures/render.hpp"

namespace fapkit {

// Throws ParseError (at the set's place) when the layout gives the set no pupils.
std::string render_landmarks_svg(const LandmarkFrame& frame, const LandmarkLayout& layout, const Legend& legend,
                                 const RenderOptions& options = {}, const RegionSet& regions = default_regions());

}  // namespace fapkit
