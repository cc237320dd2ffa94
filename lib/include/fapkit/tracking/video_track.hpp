#pragma once
// A video tracked a frame at a time (VideoReader and FaceTracker), and the track written as an
// OpenFace-compatible CSV: "frame, face_id, timestamp, confidence, success, x_0, ..., x_67, y_0,
// ..., y_67" (frames from 1 as OpenFace counts them, timestamps in seconds from the container,
// pixels; a frame without a face has success 0 and zeros, a face the detector missed and the
// tracker followed from its landmarks success 2), which fapkit's OpenFace reader and other
// tools read. Memory stays constant whatever the video's length.
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "fapkit/tracking/face_tracker.hpp"
#include "fapkit/tracking/multi_face_tracker.hpp"
#include "fapkit/tracking/video_reader.hpp"

namespace fapkit {

class VideoTrack {
 public:
  // Opens the video and loads the model (VideoReader's and FaceDetector's errors).
  VideoTrack(const std::string& path, const FaceTrackerOptions& options = {});

  const VideoInfo& info() const { return reader_.info(); }
  const std::string& name() const { return reader_.name(); }
  // The next frame's face (success false where none was found); false at the end. Throws
  // ParseError at damaged data.
  bool next(TrackedFace& face);
  long long frames_read() const { return reader_.frames_read(); }
  long long faces_found() const { return found_; }

 private:
  VideoReader reader_;
  FaceTracker tracker_;
  VideoFrame frame_;
  long long found_ = 0;
};

// The success column of a frame whose face was followed from its landmarks (1: detected).
inline constexpr int followed_success = 2;

std::string track_csv_header();
std::string track_csv_row(const TrackedFace& face, int face_id = 0);

struct TrackSummary {
  long long frames = 0, found = 0;  // frames read, frames with a face
  int faces = 0;                    // identities (track_video_faces_to_csv; 1 otherwise)
  VideoInfo video;
};

// Called after each frame with the frames done and the container's count (if it declares one).
using TrackProgress = std::function<void(long long done, std::optional<long long> total)>;

// Tracks a video into `output` (core/io.hpp's whole-or-nothing file; "-" = standard output).
// Throws what VideoTrack throws, and ParseError ("no face found") when no frame had a face; the
// output is then left untouched.
TrackSummary track_video_to_csv(const std::string& video, const std::string& output, const FaceTrackerOptions& options = {},
                                const TrackProgress& progress = {});
// Every face of the video (MultiFaceTracker): a row per tracked face and frame, under its
// face_id; a frame without a face has no row, as OpenFace's multi-face tools write it. The same
// errors, and the file whole or not at all.
TrackSummary track_video_faces_to_csv(const std::string& video, const std::string& output,
                                      const FaceTrackerOptions& options = {}, const TrackProgress& progress = {});

}  // namespace fapkit
