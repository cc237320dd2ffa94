#include "fapkit/operations/track_video_file.hpp"

#include <fmt/core.h>

#include "fapkit/core/error.hpp"
#include "fapkit/core/output_path.hpp"

namespace fapkit {

TrackSummary track_video_file(const std::string& video, const std::string& output, const TrackRequest& request,
                              const TrackProgress& progress) {
  check_output_path(output, {".csv"}, "an OpenFace-compatible CSV track");
  if (request.all_faces && request.tracker.face_index != 0)
    throw InvalidRequest({}, "a face index picks the one face a track starts on: it does not go with all faces");
  return request.all_faces ? track_video_faces_to_csv(video, output, request.tracker, progress)
                           : track_video_to_csv(video, output, request.tracker, progress);
}

std::string track_summary_text(const std::string& video, const TrackSummary& summary, bool all_faces) {
  const VideoInfo& info = summary.video;
  const double share = summary.frames > 0 ? 100.0 * double(summary.found) / double(summary.frames) : 0.0;
  std::string text = fmt::format("{}: {} frames, {}x{}, {:.6g} fps ({}, {}); a face in {} frames ({:.1f}%)", video,
                                 summary.frames, info.width, info.height, info.fps, info.container, info.codec,
                                 summary.found, share);
  if (all_faces)
    text += fmt::format(", {} face{} (face_id 0..{})", summary.faces, summary.faces == 1 ? "" : "s", summary.faces - 1);
  return text;
}

}  // namespace fapkit
