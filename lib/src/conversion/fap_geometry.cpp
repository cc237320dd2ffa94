#include "fapkit/conversion/fap_geometry.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fapkit {
namespace {

constexpr int yaw_l_eyeball = 23, yaw_r_eyeball = 24, pitch_l_eyeball = 25, pitch_r_eyeball = 26;
constexpr int head_pitch = 48, head_yaw = 49, head_roll = 50;

}  // namespace

RigidMotion rigid_motion(const FapFrame& frame) {
  auto angle = [&](int fap) { return frame.value(fap) * FapuDistances{}.unit(Fapu::AU); };
  RigidMotion rigid;
  rigid.head_pitch = angle(head_pitch);
  rigid.head_yaw = angle(head_yaw);
  rigid.head_roll = angle(head_roll);
  rigid.left_eye = {angle(pitch_l_eyeball), angle(yaw_l_eyeball)};
  rigid.right_eye = {angle(pitch_r_eyeball), angle(yaw_r_eyeball)};
  return rigid;
}

DisplacedFace apply_faps(const FaceRig& rig, const FapFrame& frame) {
  DisplacedFace result{rig.face(), rigid_motion(frame)};
  for (int n = 1; n <= fap_count; ++n) {
    if (!frame.has(n)) continue;
    for (const FapStep& step : rig.steps(n)) {
      Vec3& point = *result.face.points[std::size_t(step.point)];
      point = point + frame.value(n) * step.model;
    }
  }
  return result;
}

RecoveredFaps recover_faps(const FaceRig& rig, const Face& displaced, std::span<const int> faps) {
  RecoveredFaps result;
  for (int n : faps) {
    const FapInfo& fap = fap_info(n);
    if (fap.motion != Motion::translation)
      throw InvalidArgument(
          {}, fmt::format("FAP {} ({}) is no translation: it cannot be read from point positions", n, fap.name));
    double sum = 0;
    int count = 0;
    for (const FapStep& step : rig.steps(n)) {
      const auto& after = displaced.points[std::size_t(step.point)];
      if (!after) continue;
      const Vec3 moved = *after - *rig.face().points[std::size_t(step.point)];
      sum += dot(moved, step.model) / dot(step.model, step.model);
      ++count;
    }
    if (count == 0) continue;
    const double value = sum / count;
    result.exact.set(n, value);
    result.rounded.set(n, std::round(value));
  }
  return result;
}

RecoveredFaps recover_faps(const FaceRig& rig, const Face& displaced) {
  return recover_faps(rig, displaced, rig.in_plane_faps());
}

std::bitset<feature_point_count> observable_points(const FapFrame& frame) {
  std::bitset<feature_point_count> observable;
  for (int n = 1; n <= fap_count; ++n) {
    if (!frame.has(n) || !fap_info(n).in_plane()) continue;
    for (const auto& id : fap_info(n).feature_points) observable.set(std::size_t(feature_point_index(id)));
  }
  return observable;
}

}  // namespace fapkit
