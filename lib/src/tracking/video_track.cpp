#include "fapkit/tracking/video_track.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <ostream>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"

namespace fapkit {
namespace {

constexpr std::size_t tracked_landmarks = 68;

// A point of the head's frame (fapkit's axes: y up, z toward the camera) as the camera sees it
// in OpenFace's axes (y down, z away): R_openface (x, -y, -z) with R_openface =
// Rx(pitch) Ry(-yaw) Rz(-roll).
Vec3 camera_point(Vec3 head, const HeadRotation& r) {
  const double cx = std::cos(r.pitch), sx = std::sin(r.pitch), cy = std::cos(-r.yaw), sy = std::sin(-r.yaw),
               cz = std::cos(-r.roll), sz = std::sin(-r.roll);
  Vec3 p{head.x, -head.y, -head.z};
  p = {cz * p.x - sz * p.y, sz * p.x + cz * p.y, p.z};   // Rz
  p = {cy * p.x + sy * p.z, p.y, -sy * p.x + cy * p.z};  // Ry
  return {p.x, cx * p.y - sx * p.z, sx * p.y + cx * p.z};  // Rx
}

}  // namespace

VideoTrack::VideoTrack(const std::string& path, const FaceTrackerOptions& options) : reader_(path), tracker_(options) {}

bool VideoTrack::next(TrackedFace& face) {
  if (!reader_.next(frame_)) return false;
  face = tracker_.track(frame_.image, frame_.index, frame_.time);
  if (face.success) ++found_;
  return true;
}

std::string track_csv_header() {
  std::string header = "frame, face_id, timestamp, confidence, success, pose_Tx, pose_Ty, pose_Tz, pose_Rx, pose_Ry, pose_Rz";
  for (const char axis : {'x', 'y', 'X', 'Y', 'Z'})
    for (std::size_t i = 0; i < tracked_landmarks; ++i) header += fmt::format(", {}_{}", axis, i);
  return header + '\n';
}

std::string track_csv_row(const TrackedFace& face) {
  const int success = face.success ? (face.followed ? followed_success : 1) : 0;
  std::string row = fmt::format("{}, 0, {:.6g}, {:.3f}, {}", face.frame + 1, face.time, face.confidence, success);
  // OpenFace's camera frame: x right, y down, z away from the camera; R = Rx(pitch) Ry(yaw)
  // Rz(roll) in it, whose yaw and roll are the negatives of fapkit's (landmark_frame.hpp). The
  // 3D points are the frontal ones turned by the pose about its centre: R^T (P - T) gives them
  // back. Units are pixels, not OpenFace's millimetres.
  const HeadPose* pose = face.success && face.pose ? &*face.pose : nullptr;
  const HeadRotation r = pose ? pose->rotation : HeadRotation{};
  const Vec2 centre = pose ? pose->centre : Vec2{};
  row += fmt::format(", {:.3f}, {:.3f}, 0, {:.4f}, {:.4f}, {:.4f}", centre.x, centre.y, r.pitch, -r.yaw, -r.roll);
  std::array<std::vector<double>, 5> columns;
  for (auto& column : columns) column.assign(tracked_landmarks, 0.0);
  if (face.success)
    for (std::size_t i = 0; i < tracked_landmarks && i < face.points.size(); ++i) {
      columns[0][i] = face.points[i].x;
      columns[1][i] = face.points[i].y;
      if (!pose) continue;
      const Vec3 p = camera_point(pose->frontal[i], r);
      columns[2][i] = p.x + centre.x;
      columns[3][i] = p.y + centre.y;
      columns[4][i] = p.z;
    }
  for (const auto& column : columns)
    for (const double value : column) row += fmt::format(", {:.3f}", value);
  return row + '\n';
}

TrackSummary track_video_to_csv(const std::string& video, const std::string& output, const FaceTrackerOptions& options,
                                const TrackProgress& progress) {
  VideoTrack track(video, options);
  AtomicOutput out(output);
  out.stream() << track_csv_header();
  TrackedFace face;
  while (track.next(face)) {
    out.stream() << track_csv_row(face);
    if (progress) progress(track.frames_read(), track.info().frames);
  }
  if (track.faces_found() == 0)
    throw ParseError({video}, fmt::format("no face found in any of its {} frames", track.frames_read()));
  if (!out.stream()) throw IoError({output}, "cannot write the track");
  out.commit();
  return {track.frames_read(), track.faces_found(), track.info()};
}

}  // namespace fapkit
