#include "fapkit/conversion/face_rig.hpp"

#include <fmt/format.h>

#include <bitset>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>

#include "fapkit/model/fold.hpp"

namespace fapkit {
namespace {

std::size_t at(int index) { return static_cast<std::size_t>(index); }

// The unit vector a positive value of a translation FAP moves its points along.
Vec3 direction_of(const FapInfo& fap) {
  const double sign = fap.sign;
  switch (fap.axis) {
    case Axis::x: return {sign, 0, 0};
    case Axis::y: return {0, sign, 0};
    case Axis::z: return {0, 0, sign};
    case Axis::none: break;
  }
  throw InvalidArgument({}, fmt::format("FAP {} ({}) is a translation without an axis", fap.number, fap.name));
}

FapuDistances checked_units(const Face& face) {
  const FapuDistances units = fapu(face);
  for (double distance : {units.irisd0, units.es0, units.ens0, units.mns0, units.mw0})
    if (!(distance > 0) || !std::isfinite(distance))
      throw InvalidArgument({face.source}, fmt::format("the face '{}' has a FAPU distance that is not a positive "
                                                       "length (IRISD0 {:g}, ES0 {:g}, ENS0 {:g}, MNS0 {:g}, MW0 {:g})",
                                                       face.name, units.irisd0, units.es0, units.ens0, units.mns0,
                                                       units.mw0));
  return units;
}

}  // namespace

FaceRig::Data::Data(const Face& face, const RegionSet& regions)
    : face(face), regions(regions), pupils(pupil_frame(face)), units(checked_units(face)) {}

FaceRig::FaceRig(const Face& face, const RegionSet& regions) {
  auto data = std::make_shared<Data>(face, regions);
  for (int point = 0; point < feature_point_count; ++point) {
    if (const auto& position = face.points[at(point)]) {
      data->present[at(point)] = true;
      data->neutral[at(point)] = data->pupils.forward(frontal(*position));
    }
  }
  for (int n = 1; n <= fap_count; ++n) {
    data->first_step[at(n)] = data->steps.size();
    const FapInfo& fap = fap_info(n);
    if (fap.motion != Motion::translation) continue;
    const Vec3 step = data->units.unit(fap.unit) * direction_of(fap);
    for (const std::string& id : fap.feature_points) {
      const int point = feature_point_index(id);
      if (!data->present[at(point)]) continue;
      const Vec2 model = frontal(*face.points[at(point)]);
      const Vec2 normalised = data->pupils.forward(model + frontal(step)) - data->pupils.forward(model);
      data->steps.push_back({point, step, normalised});
    }
    const bool moves_a_point = data->steps.size() > data->first_step[at(n)];
    if (moves_a_point && fap.in_plane()) {
      data->in_plane_faps.push_back(n);
      if (regions.owner(data->steps[data->first_step[at(n)]].point) > 0) data->representable_faps.push_back(n);
    }
  }
  data->first_step[at(fap_count + 1)] = data->steps.size();
  for (const Region& region : regions.regions) {
    for (int point : region.owned)
      if (data->present[at(point)]) data->owned[at(region.number - 1)].push_back(point);
    for (int point : region.shared)
      if (data->present[at(point)]) data->shared[at(region.number - 1)].push_back(point);
    auto& named = data->named[at(region.number - 1)];
    for (const auto* points : {&data->owned[at(region.number - 1)], &data->shared[at(region.number - 1)]})
      for (int point : *points) named.push_back({feature_point_table()[at(point)].id, data->neutral[at(point)]});
  }
  data_ = std::move(data);
}

void FaceRig::throw_fap_out_of_range(int fap) {
  throw InvalidArgument({}, fmt::format("FAP {} is outside 1..{}", fap, fap_count));
}

const FaceRig& default_rig() {
  static const FaceRig rig(default_face(), default_regions());
  return rig;
}

namespace {

using PointSet = std::bitset<feature_point_count>;

// The owned points of region k + 1 that the placement puts within the region's hull.
PointSet points_within(const FaceRig& rig, std::size_t k, std::shared_ptr<const RegionPlacement> placement) {
  const RegionTransfer placed(QuadraticMap{}, std::move(placement));
  PointSet within;
  for (int point : rig.owned(static_cast<int>(k + 1))) within[at(point)] = placed.within(rig.neutral(point));
  return within;
}

// Feature point names are a few characters: compared in place, without a call to memcmp.
bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return false;
  return true;
}

// A table fitted on the rig's own face (a FAP frame's or a stream's, on this rig) has reference
// points that are the rig's points of the same names, exactly where they are: its regions need
// no alignment, only the hull of the points each saw. That hull depends on which of the region's
// points they were, so it is remembered per thread by region and that set (a stream's tables
// have a few masks between them). Empty for any other table.
std::optional<TablePlacement> placement_on_own_face(const FaceRig& rig, const Fdt& table, PointSet& within) {
  const auto& named = rig.named_points();
  std::array<std::uint64_t, region_count> seen{};
  for (std::size_t k = 0; k < seen.size(); ++k) {
    const std::vector<NamedPoint>& points = named[k];
    if (table.reference[k].size() > points.size() || points.size() > 64) return std::nullopt;
    std::size_t next = 0;
    for (const ReferencePoint& reference : table.reference[k]) {
      // The reference lists its points in the rig's order, as the converter fits them; any
      // other order is looked up from the start. Positions first: they rarely match by chance.
      std::size_t j = next;
      while (j < points.size() && !(points[j].position == reference.position && same_name(points[j].name, reference.name))) ++j;
      if (j == points.size())
        for (j = 0; j < points.size() && points[j].name != reference.name;) ++j;
      if (j == points.size() || !(points[j].position == reference.position)) return std::nullopt;
      seen[k] |= std::uint64_t{1} << j;
      next = j + 1;
    }
  }
  struct Hull {
    std::shared_ptr<const RegionPlacement> placement;
    PointSet within;
  };
  struct Hulls {
    FaceRig rig;
    std::array<std::unordered_map<std::uint64_t, Hull>, region_count> by_points;
    // Per region the last set seen and its hull: consecutive tables mostly share their masks,
    // and that costs no hashing.
    std::array<std::pair<std::uint64_t, const Hull*>, region_count> last{};
  };
  thread_local std::optional<Hulls> hulls;
  if (!hulls || !hulls->rig.same_as(rig)) hulls = Hulls{rig, {}, {}};
  constexpr std::size_t most_remembered = 4096;  // per region; a stream has far fewer masks
  TablePlacement placement;
  for (std::size_t k = 0; k < placement.size(); ++k) {
    if (table.reference[k].empty()) continue;
    auto& [last_seen, last_hull] = hulls->last[k];
    if (last_hull && last_seen == seen[k]) {
      placement[k] = last_hull->placement;
      within |= last_hull->within;
      continue;
    }
    auto& remembered = hulls->by_points[k];
    if (remembered.size() >= most_remembered) remembered.clear();
    Hull& region = remembered[seen[k]];
    last_seen = seen[k], last_hull = &region;
    if (!region.placement) {
      std::vector<Vec2> positions;
      for (const ReferencePoint& reference : table.reference[k]) positions.push_back(reference.position);
      RegionPlacement own;
      own.hull = convex_hull(positions);
      region.placement = std::make_shared<const RegionPlacement>(std::move(own));
      region.within = points_within(rig, k, region.placement);
    }
    placement[k] = region.placement;
    within |= region.within;
  }
  return placement;
}

// The placement of a table's reference on a rig, remembered per thread for the last reference
// seen: the tables of one track or one stream's mask share their reference, so a stream of them
// pays for the alignment once.
const TablePlacement& placement_on(const FaceRig& rig, const Fdt& table, PointSet& within) {
  struct Last {
    FaceRig rig;
    std::array<RegionReference, region_count> reference;
    TablePlacement placement;
    PointSet within;
  };
  thread_local std::optional<Last> last;
  if (!last || !last->rig.same_as(rig) || last->reference != table.reference) {
    last = Last{rig, table.reference, place_table(table.reference, rig.named_points()), {}};
    for (std::size_t k = 0; k < last->placement.size(); ++k)
      if (last->placement[k]) last->within |= points_within(rig, k, last->placement[k]);
  }
  within = last->within;
  return last->placement;
}

}  // namespace

namespace {

// The table's transfer on the rig; `within` gets the owned points its placement puts within
// their region's hull.
TableTransfer rig_transfer(const FaceRig& rig, const Fdt& table, PointSet& within) {
  if (!has_reference(table)) return transfer_table(table, TablePlacement{});
  if (std::optional<TablePlacement> own = placement_on_own_face(rig, table, within))
    return transfer_table(table, std::move(*own));
  return transfer_table(table, placement_on(rig, table, within));
}

}  // namespace

RigMotion::RigMotion(const FaceRig& rig, const Fdt& table) : rig_(rig), transfer_(rig_transfer(rig, table, within_)) {}

Vec2 RigMotion::operator()(int point) const {
  const int region = rig_.regions().owner(point);
  if (region <= 0) return {};
  const RegionTransfer& transfer = transfer_.regions[at(region - 1)];
  return within_[at(point)] ? transfer.displacement_within(rig_.neutral(point)) : transfer.displacement(rig_.neutral(point));
}

Vec2 RigMotion::displacement(int region, Vec2 position) const {
  return transfer_.regions[at(region - 1)].displacement(position);
}

Vec2 point_motion(const FaceRig& rig, const Fdt& table, int point) { return RigMotion(rig, table)(point); }

RigPoints deformed_points(const FaceRig& rig, const Fdt& table) {
  const RigMotion motion(rig, table);
  RigPoints moved = rig.neutral();
  for (int region = 1; region <= region_count; ++region)
    for (int point : rig.owned(region)) moved[at(point)] = moved[at(point)] + motion(point);
  return moved;
}

Face deformed_face(const FaceRig& rig, const Fdt& table) {
  const RigPoints moved = deformed_points(rig, table);
  Face deformed = rig.face();
  for (int region = 1; region <= region_count; ++region)
    for (int point : rig.owned(region)) {
      Vec3& position = *deformed.points[at(point)];
      const Vec2 model = rig.pupils().inverse(moved[at(point)]);
      position = {model.x, model.y, position.z};
    }
  return deformed;
}

}  // namespace fapkit
