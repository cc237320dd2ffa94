#include "fapkit/tracking/video_track.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/landmarks/landmark_writer.hpp"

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

std::string track_csv_header() { return openface_csv_header(tracked_landmarks, true); }

std::string track_csv_row(const TrackedFace& face, int face_id) {
  OpenFaceCsvRow row;
  row.frame = face.frame + 1;
  row.face_id = face_id;
  row.time = face.time;
  row.confidence = face.confidence;
  row.success = face.success ? (face.followed ? followed_success : 1) : 0;
  // OpenFace's camera frame: x right, y down, z away from the camera; R = Rx(pitch) Ry(yaw)
  // Rz(roll) in it, whose yaw and roll are the negatives of fapkit's (landmark_frame.hpp). The
  // 3D points are the frontal ones turned by the pose about its centre: R^T (P - T) gives them
  // back. Units are pixels, not OpenFace's millimetres. A frame without a face has zeros.
  const HeadPose* pose = face.success && face.pose ? &*face.pose : nullptr;
  const HeadRotation r = pose ? pose->rotation : HeadRotation{};
  const Vec2 centre = pose ? pose->centre : Vec2{};
  row.pose = std::array<double, 6>{centre.x, centre.y, 0, r.pitch, -r.yaw, -r.roll};
  row.points.assign(tracked_landmarks, Vec2{});
  if (pose) row.points_3d.assign(tracked_landmarks, Vec3{});
  if (face.success)
    for (std::size_t i = 0; i < tracked_landmarks && i < face.points.size(); ++i) {
      row.points[i] = face.points[i];
      if (pose) row.points_3d[i] = camera_point(pose->frontal[i], r) + Vec3{centre.x, centre.y, 0};
    }
  return openface_csv_row(row, true, 4);
}

namespace {

// Every frame of the open video into `output`, whole or not at all: `rows` writes a frame's rows
// and says whether the frame had a face.
template <class Rows>
TrackSummary write_track(VideoReader& reader, const std::string& video, const std::string& output,
                         const TrackProgress& progress, Rows rows) {
  AtomicOutput out(output);
  out.stream() << track_csv_header();
  TrackSummary summary;
  for (VideoFrame frame; reader.next(frame);) {
    if (rows(frame, out.stream())) ++summary.found;
    if (progress) progress(reader.frames_read(), reader.info().frames);
  }
  summary.frames = reader.frames_read();
  summary.video = reader.info();
  if (summary.found == 0) throw ParseError({video}, fmt::format("no face found in any of its {} frames", summary.frames));
  if (!out.stream()) throw IoError({output}, "cannot write the track");
  out.commit();
  return summary;
}

}  // namespace

TrackSummary track_video_to_csv(const std::string& video, const std::string& output, const FaceTrackerOptions& options,
                                const TrackProgress& progress) {
  VideoReader reader(video);
  FaceTracker tracker(options);
  TrackSummary summary = write_track(reader, video, output, progress, [&](const VideoFrame& frame, std::ostream& out) {
    const TrackedFace face = tracker.track(frame.image, frame.index, frame.time);
    out << track_csv_row(face);
    return face.success;
  });
  summary.faces = 1;
  return summary;
}

TrackSummary track_video_faces_to_csv(const std::string& video, const std::string& output,
                                      const FaceTrackerOptions& options, const TrackProgress& progress) {
  VideoReader reader(video);
  MultiFaceTracker tracker(options);
  int most = -1;
  TrackSummary summary = write_track(reader, video, output, progress, [&](const VideoFrame& frame, std::ostream& out) {
    const std::vector<IdentifiedFace> faces = tracker.track(frame.image, frame.index, frame.time);
    for (const IdentifiedFace& face : faces) {
      out << track_csv_row(face.face, face.id);
      most = std::max(most, face.id);
    }
    return !faces.empty();
  });
  summary.faces = most + 1;
  return summary;
}

}  // namespace fapkit
