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
  // A person's own landmarks are aligned onto the table's reference region by region, by the
  // names they share with it (region_transfer.hpp), so that each map is read at the same point
  // of the face, not where the pupil frame alone puts it on a face of other proportions. Read by
  // the pupil frame alone, the chin of a face 20% wider and 10% shorter than the built-in one
  // sat where the built-in face's lower lip is, and the shipped disgust table lifted it: its own
  // display there lay 0.84 from the table (0.15 by name), and 60 of the synthetic population's
  // 210 noise-free displays were unknown (none by name; test_expression_training).
  std::vector<std::string> names(set.points.size());
  std::array<std::vector<NamedPoint>, region_count> regions;
  const auto region_of = [&](std::size_t i) { return i < layout.landmarks.size() ? layout.landmarks[i].region : 0; };
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    if (!set.points[i] || region_of(i) <= 0) continue;
    normalised[i] = pupils.forward(*set.points[i]);
    names[i] = landmark_name(layout, i);
    regions[std::size_t(region_of(i) - 1)].push_back({names[i], normalised[i]});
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
