#pragma once
// `fapkit track` as one operation: a video's face, or every face under its face_id, tracked into
// an OpenFace-compatible CSV. The command, Python's fapkit.track and the cluster's track call it:
// the output's name is checked before any frame is read, and the summary line is made here.
#include <string>

#include "fapkit/tracking/face_tracker.hpp"
#include "fapkit/tracking/video_track.hpp"

namespace fapkit {

struct TrackRequest {
  FaceTrackerOptions tracker;
  // Every face, a row per face and frame under its face_id (from 0, in the order found); new faces
  // are looked for every tracker.detect_every frames (default_new_face_search when 0).
  bool all_faces = false;
};

// Tracks `video` into `output` (.csv, or "-" for standard output), whole or not at all. Throws
// InvalidArgument for an output name or folder that cannot be written (before any work),
// InvalidRequest for all_faces with a face_index (one face to start on means one track), and
// what track_video_to_csv throws.
TrackSummary track_video_file(const std::string& video, const std::string& output, const TrackRequest& request,
                              const TrackProgress& progress = {});

// "VIDEO: N frames, WxH, F fps (container, codec); a face in K frames (P%)", and with all_faces
// ", n faces (face_id 0..n-1)".
std::string track_summary_text(const std::string& video, const TrackSummary& summary, bool all_faces);

}  // namespace fapkit
