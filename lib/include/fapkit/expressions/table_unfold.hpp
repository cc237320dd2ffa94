#pragma once
// The fold bound of the shipped tables on a face: a region's map may shrink an area of the face
// to a quarter, not turn it over. The expression and action-unit libraries are built to it
// (lib/tools/library_build.hpp), and au2fap keeps the sum of its units to it.
#include <array>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

// The library's tables do not fold: each region's map keeps its Jacobian determinant at or
// above this over the hull of the region's points on the built-in face. Fits are damped to it
// (FitOptions::min_jacobian); a region whose source points themselves turn over is blended
// toward identity until it holds.
inline constexpr double library_min_jacobian = 0.25;

using RegionHulls = std::array<std::vector<Vec2>, region_count>;
// Per region, the hull of its owned points on the rig: where its map acts.
RegionHulls region_hulls(const FaceRig& rig);
// Blends each region that folds toward identity until it keeps library_min_jacobian over its
// hull; says which regions kept how much ("" when none had to).
std::string unfold(Fdt& table, const RegionHulls& hulls);

}  // namespace fapkit
