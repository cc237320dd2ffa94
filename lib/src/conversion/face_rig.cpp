#include "fapkit/conversion/face_rig.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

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

// The placement of a table's reference on a rig, remembered per thread for the last reference
// seen: the tables of one track or one stream's mask share their reference, so a stream of them
// pays for the alignment once.
const TablePlacement& placement_on(const FaceRig& rig, const Fdt& table) {
  struct Last {
    FaceRig rig;
    std::array<RegionReference, region_count> reference;
    TablePlacement placement;
  };
  thread_local std::optional<Last> last;
  if (!last || !last->rig.same_as(rig) || last->reference != table.reference)
    last = Last{rig, table.reference, place_table(table.reference, rig.named_points())};
  return last->placement;
}

}  // namespace

RigMotion::RigMotion(const FaceRig& rig, const Fdt& table)
    : rig_(rig), transfer_(has_reference(table) ? transfer_table(table, placement_on(rig, table)) : transfer_table(table, TablePlacement{})) {}

Vec2 RigMotion::operator()(int point) const {
  const int region = rig_.regions().owner(point);
  return region > 0 ? displacement(region, rig_.neutral(point)) : Vec2{};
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
