#pragma once
// The fold bound of the shipped tables on a face: a region's map may shrink an area of the face
// to a quarter, not turn it over. The expression and action-unit libraries are built to it
// (lib/tools/library_build.hpp), and au2fap keeps the sum of its units to it.
#include <array>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/fit_limits.hpp"

namespace fapkit {

using RegionHulls = std::array<std::vector<Vec2>, region_count>;
// Per region, the hull of its owned points on the rig: where its map acts.
RegionHulls region_hulls(const FaceRig& rig);
// Blends each region that folds toward identity until it keeps library_min_jacobian
// (model/fit_limits.hpp) over its hull; says which regions kept how much ("" when none had to).
std::string unfold(Fdt& table, const RegionHulls& hulls);

}  // namespace fapkit
