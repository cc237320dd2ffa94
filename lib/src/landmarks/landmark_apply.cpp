#include "fapkit/landmarks/landmark_apply.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/model/region_transfer.hpp"

namespace fapkit {

LandmarkFrame apply_fdt(const Fdt& table, const LandmarkFrame& set, const LandmarkLayout& layout, double intensity) {
  if (!std::isfinite(intensity)) throw InvalidArgument({}, fmt::format("intensity {} is not finite", intensity));
  check_landmarks(set, layout);
  const PupilFrame pupils = landmark_pupil_frame(set, layout);
  std::vector<std::string> names(set.points.size());
  std::vector<Vec2> normalised(set.points.size());
  std::array<std::vector<NamedPoint>, fdt_region_count> regions;
  const auto region_of = [&](std::size_t i) { return i < layout.landmarks.size() ? layout.landmarks[i].region : 0; };
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    if (!set.points[i] || region_of(i) <= 0) continue;
    names[i] = landmark_name(layout, i);
    normalised[i] = pupils.forward(*set.points[i]);
  }
  for (std::size_t i = 0; i < set.points.size(); ++i)
    if (set.points[i] && region_of(i) > 0) regions[std::size_t(region_of(i) - 1)].push_back({names[i], normalised[i]});
  const TableTransfer transfer = transfer_table(table, regions);
  LandmarkFrame moved = set;
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    if (!set.points[i] || region_of(i) <= 0) continue;
    const Vec2 d = transfer.regions[std::size_t(region_of(i) - 1)].displacement(normalised[i]);
    moved.points[i] = pupils.inverse(normalised[i] + intensity * d);
  }
  return moved;
}

}  // namespace fapkit
