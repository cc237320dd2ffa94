#include "fapkit/expressions/table_unfold.hpp"

#include <fmt/format.h>

#include "fapkit/model/fold.hpp"

namespace fapkit {

RegionHulls region_hulls(const FaceRig& rig) {
  RegionHulls hulls;
  for (int region = 1; region <= region_count; ++region) {
    std::vector<Vec2> points;
    for (int point : rig.owned(region)) points.push_back(rig.neutral(point));
    hulls[std::size_t(region - 1)] = convex_hull(points);
  }
  return hulls;
}

std::string unfold(Fdt& table, const RegionHulls& hulls) {
  std::string said;
  for (int region = 1; region <= region_count; ++region) {
    QuadraticMap& map = table.region(region);
    const double kept = fold_free_intensity(map, hulls[std::size_t(region - 1)], library_min_jacobian);
    if (kept == 1) continue;
    map = map.blend(kept);
    said += fmt::format("; region {} blended to {:.3f} of its motion, the most that does not fold", region, kept);
  }
  return said;
}

}  // namespace fapkit
