#include "fapkit/tracking/video_track.hpp"

#include <fmt/format.h>

#include <ostream>

#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"

namespace fapkit {
namespace {

constexpr std::size_t tracked_landmarks = 68;

}  // namespace

VideoTrack::VideoTrack(const std::string& path, const FaceTrackerOptions& options) : reader_(path), tracker_(options) {}

bool VideoTrack::next(TrackedFace& face) {
  if (!reader_.next(frame_)) return false;
  face = tracker_.track(frame_.image, frame_.index, frame_.time);
  if (face.success) ++found_;
  return true;
}

std::string track_csv_header() {
  std::string header = "frame, face_id, timestamp, confidence, success";
  for (const char axis : {'x', 'y'})
    for (std::size_t i = 0; i < tracked_landmarks; ++i) header += fmt::format(", {}_{}", axis, i);
  return header + '\n';
}

std::string track_csv_row(const TrackedFace& face) {
  const int success = face.success ? (face.followed ? followed_success : 1) : 0;
  std::string row = fmt::format("{}, 0, {:.6g}, {:.3f}, {}", face.frame + 1, face.time, face.confidence, success);
  for (int axis = 0; axis < 2; ++axis)
    for (std::size_t i = 0; i < tracked_landmarks; ++i) {
      const double value = i < face.points.size() ? (axis == 0 ? face.points[i].x : face.points[i].y) : 0.0;
      row += fmt::format(", {:.3f}", value);
    }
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
