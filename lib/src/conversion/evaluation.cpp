#include "fapkit/conversion/evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace fapkit {
namespace {
std::size_t at(int index) { return static_cast<std::size_t>(index); }

double rms(double sum_of_squares, std::size_t count) {
  return count ? std::sqrt(sum_of_squares / static_cast<double>(count)) : 0;
}
}  // namespace

RoundTrip round_trip(const FapFrame& frame, const FapToFdtConverter& to_fdt, const FdtToFapConverter& to_fap) {
  if (!to_fdt.rig().same_as(to_fap.rig()))
    throw InvalidArgument({}, "a round trip needs both converters built from the same face rig");
  const FaceRig& rig = to_fdt.rig();
  RoundTrip trip;
  trip.fdt = to_fdt.convert(frame);
  const FapFrame result = to_fap.convert(trip.fdt.table);
  std::array<double, region_count> error_sum{}, original_sum{};
  double error_total = 0, original_total = 0;
  for (int fap : rig.representable_faps()) {
    if (!frame.has(fap)) continue;
    const RoundTripRow row{fap, frame.value(fap), std::round(result.value(fap)) + 0.0};
    trip.rows.push_back(row);
    const int region = rig.regions().owner(rig.steps(fap).front().point);
    error_sum[at(region - 1)] += row.error() * row.error();
    original_sum[at(region - 1)] += row.original * row.original;
    error_total += row.error() * row.error();
    original_total += row.original * row.original;
  }
  trip.rms_error = rms(error_total, trip.rows.size());
  trip.rms_original = rms(original_total, trip.rows.size());
  for (std::size_t k = 0; k < region_count; ++k)
    if (original_sum[k] > 0) trip.region_relative_error[k] = std::sqrt(error_sum[k] / original_sum[k]);
  return trip;
}

FdtDifference compare_fdt(const Fdt& a, const Fdt& b, const FaceRig& rig, bool fap_points_only) {
  const RigPoints from_a = deformed_points(rig, a), from_b = deformed_points(rig, b);
  FdtDifference difference;
  double total = 0;
  for (int region = 1; region <= region_count; ++region) {
    double sum = 0;
    std::size_t points = 0;
    for (int point : rig.owned(region)) {
      const auto& faps = feature_point_table()[at(point)].faps;
      if (fap_points_only && std::none_of(faps.begin(), faps.end(), [](int n) { return fap_info(n).in_plane(); }))
        continue;
      const Vec2 gap = from_a[at(point)] - from_b[at(point)];
      sum += dot(gap, gap);
      ++points;
    }
    difference.region_rms[at(region - 1)] = rms(sum, points);
    total += sum;
    difference.points += points;
  }
  difference.rms = rms(total, difference.points);
  return difference;
}

FapFrame mirrored(const FapFrame& frame) {
  FapFrame mirror;
  mirror.number = frame.number;
  mirror.viseme = frame.viseme;
  mirror.expression = frame.expression;
  for (int fap = 1; fap <= fap_count; ++fap) {
    if (!frame.has(fap)) continue;
    const FapInfo& info = fap_info(fap);
    const int twin = info.mirror ? info.mirror : fap;
    const FapInfo& twin_info = fap_info(twin);
    // x -> -x flips a displacement's x component; a rotation's axial vector keeps its x
    // component and flips y and z. Each FAP's sign then says how its twin reads that.
    double factor = 1;
    if (info.sign != 0 && twin_info.sign != 0) {
      const bool flips = info.motion == Motion::rotation ? info.axis != Axis::x : info.axis == Axis::x;
      factor = info.sign * twin_info.sign * (flips ? -1 : 1);
    }
    mirror.set(twin, factor * frame.value(fap) + 0.0);
  }
  return mirror;
}

}  // namespace fapkit
