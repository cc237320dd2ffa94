#include "fapkit/conversion/fap_geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fapkit {
namespace {

constexpr int yaw_l_eyeball = 23, yaw_r_eyeball = 24, pitch_l_eyeball = 25, pitch_r_eyeball = 26;
constexpr int head_pitch = 48, head_yaw = 49, head_roll = 50;

// The unit vector a positive value of a translation FAP moves its points along.
Vec3 direction_of(const FapInfo& fap) {
  double s = fap.sign;
  switch (fap.axis) {
    case Axis::x:
      return {s, 0, 0};
    case Axis::y:
      return {0, s, 0};
    case Axis::z:
      return {0, 0, s};
    case Axis::none:
      break;
  }
  throw InvalidArgument({}, fmt::format("FAP {} ({}) has no axis", fap.number, fap.name));
}

double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

RigidMotion rigid_motion_of(const FapFrame& frame) {
  // A FAP absent from the frame has value 0.
  auto angle = [&](int fap) { return frame.value(fap) * FapuDistances{}.unit(Fapu::AU); };
  RigidMotion rigid;
  rigid.head_pitch = angle(head_pitch);
  rigid.head_yaw = angle(head_yaw);
  rigid.head_roll = angle(head_roll);
  rigid.left_eye = {angle(pitch_l_eyeball), angle(yaw_l_eyeball)};
  rigid.right_eye = {angle(pitch_r_eyeball), angle(yaw_r_eyeball)};
  return rigid;
}

}  // namespace

bool is_in_plane(int fap) {
  const FapInfo& info = fap_info(fap);
  return info.motion == Motion::translation && (info.axis == Axis::x || info.axis == Axis::y);
}

DisplacedFace apply_faps(const Face& neutral, const FapFrame& frame) {
  FapuDistances units = fapu(neutral);
  DisplacedFace result{neutral, rigid_motion_of(frame)};
  for (int n = 1; n <= fap_count; ++n) {
    const FapInfo& fap = fap_info(n);
    if (!frame.has(n) || fap.motion != Motion::translation) continue;
    Vec3 step = (frame.value(n) * units.unit(fap.unit)) * direction_of(fap);
    for (const auto& id : fap.feature_points)
      if (auto& point = result.face.at(id)) *point = *point + step;
  }
  return result;
}

std::vector<int> in_plane_faps(const Face& face) {
  std::vector<int> faps;
  for (int n = 1; n <= fap_count; ++n) {
    if (!is_in_plane(n)) continue;
    const auto& points = fap_info(n).feature_points;
    if (std::any_of(points.begin(), points.end(), [&](const std::string& id) { return face.at(id).has_value(); }))
      faps.push_back(n);
  }
  return faps;
}

RecoveredFaps recover_faps(const Face& neutral, const Face& displaced, std::span<const int> faps) {
  FapuDistances units = fapu(neutral);
  RecoveredFaps result;
  for (int n : faps) {
    const FapInfo& fap = fap_info(n);
    if (fap.motion != Motion::translation)
      throw InvalidArgument(
          {}, fmt::format("FAP {} ({}) is no translation: it cannot be read from point positions", n, fap.name));
    Vec3 direction = direction_of(fap);
    double sum = 0;
    int count = 0;
    for (const auto& id : fap.feature_points) {
      const auto& before = neutral.at(id);
      const auto& after = displaced.at(id);
      if (!before || !after) continue;
      sum += dot(*after - *before, direction);
      ++count;
    }
    if (count == 0) continue;
    double value = sum / count / units.unit(fap.unit);
    result.exact.set(n, value);
    result.rounded.set(n, std::round(value));
  }
  return result;
}

RecoveredFaps recover_faps(const Face& neutral, const Face& displaced) {
  std::vector<int> faps = in_plane_faps(neutral);
  return recover_faps(neutral, displaced, faps);
}

std::bitset<feature_point_count> observable_points(const FapFrame& frame) {
  std::bitset<feature_point_count> observable;
  for (int n = 1; n <= fap_count; ++n) {
    if (!frame.has(n) || !is_in_plane(n)) continue;
    for (const auto& id : fap_info(n).feature_points) observable.set(std::size_t(feature_point_index(id)));
  }
  return observable;
}

}  // namespace fapkit
