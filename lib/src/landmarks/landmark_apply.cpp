#include "fapkit/landmarks/landmark_apply.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/model/intensity.hpp"
#include "fapkit/model/region_transfer.hpp"

namespace fapkit {

std::vector<std::optional<Vec2>> fdt_landmark_displacements(const Fdt& table, const LandmarkFrame& set,
                                                            const LandmarkLayout& layout) {
  check_landmarks(set, layout);
  const PupilFrame pupils = landmark_pupil_frame(set, layout);
  std::vector<Vec2> normalised(set.points.size());
  // A person's own landmarks are aligned with the table's reference by their pupil frames alone:
  // no region is matched by name. Measured on the synthetic labelled population
  // (test_expression_training), aligning each region's landmarks onto the reference by name cut
  // leave-one-subject-out accuracy (nearest table, noise-free) from 62% to 28%; beyond the
  // reference's hull the maps still hold their hull's motion.
  std::array<std::vector<NamedPoint>, region_count> regions;
  const auto region_of = [&](std::size_t i) { return i < layout.landmarks.size() ? layout.landmarks[i].region : 0; };
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    if (!set.points[i] || region_of(i) <= 0) continue;
    normalised[i] = pupils.forward(*set.points[i]);
    regions[std::size_t(region_of(i) - 1)].push_back({std::string_view{}, normalised[i]});
  }
  const TableTransfer transfer = transfer_table(table, regions);
  std::vector<std::optional<Vec2>> displacements(set.points.size());
  for (std::size_t i = 0; i < set.points.size(); ++i)
    if (set.points[i] && region_of(i) > 0)
      displacements[i] = transfer.regions[std::size_t(region_of(i) - 1)].displacement(normalised[i]);
  return displacements;
}

LandmarkFrame apply_fdt(const Fdt& table, const LandmarkFrame& set, const LandmarkLayout& layout, double intensity) {
  check_intensity(intensity);
  const std::vector<std::optional<Vec2>> displacements = fdt_landmark_displacements(table, set, layout);
  const PupilFrame pupils = landmark_pupil_frame(set, layout);
  LandmarkFrame moved = set;
  for (std::size_t i = 0; i < set.points.size(); ++i)
    if (displacements[i]) moved.points[i] = pupils.inverse(pupils.forward(*set.points[i]) + intensity * *displacements[i]);
  return moved;
}

}  // namespace fapkit
