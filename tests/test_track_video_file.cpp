// fapkit track as one operation (operations/track_video_file.hpp): the output refused before any
// frame is read, the options that do not go together, one face and every face, the summary line.
#include <doctest/doctest.h>

#include "fapkit/core/error.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/operations/track_video_file.hpp"
#include "support.hpp"
#include "tracking_video.hpp"

using namespace fapkit;
using namespace fapkit::test;

TEST_CASE("track: an output of another kind or in no folder is refused before the video is opened") {
  const TempDir dir;
  // The video does not exist: the refusal is the output's, so no frame was read.
  const std::string video = (dir / "absent.mp4").string();
  CHECK_THROWS_WITH_AS(track_video_file(video, (dir / "track.fap").string(), {}),
                       doctest::Contains("an OpenFace-compatible CSV track"), InvalidArgument);
  CHECK_THROWS_WITH_AS(track_video_file(video, (dir / "no" / "track.csv").string(), {}),
                       doctest::Contains("does not exist"), InvalidArgument);
  TrackRequest both;
  both.all_faces = true;
  both.tracker.face_index = 1;
  CHECK_THROWS_AS(track_video_file(video, (dir / "track.csv").string(), both), InvalidRequest);
  CHECK_THROWS_AS(track_video_file(video, (dir / "track.csv").string(), {}), IoError);
  CHECK(fs::is_empty(dir.path()));
}

TEST_CASE("track: one face and every face of the smile video, the summary as the command prints it") {
  if (!have_ffmpeg()) skip_test("ffmpeg is not installed");
  const TempDir dir;
  const std::vector<int> curve = {0, 0, 4, 8, 8, 4};
  const std::string video = make_smile_video(dir, curve);
  const std::string one = (dir / "one.csv").string(), all = (dir / "all.csv").string();
  const TrackSummary single = track_video_file(video, one, {});
  CHECK(single.frames == 6);
  CHECK(single.found == 6);
  CHECK(single.faces == 1);
  CHECK(track_summary_text("v.mp4", single, false).starts_with("v.mp4: 6 frames, "));
  CHECK(track_summary_text("v.mp4", single, false).ends_with("; a face in 6 frames (100.0%)"));

  TrackRequest request;
  request.all_faces = true;
  const TrackSummary every = track_video_file(video, all, request);
  CHECK(every.found == 6);
  CHECK(every.faces == 1);
  CHECK(track_summary_text("v.mp4", every, true).ends_with("(100.0%), 1 face (face_id 0..0)"));
  // A video of one face tracked as every face is the same track, byte for byte: a new face
  // starts as the tracker of one face starts it (this once differed in the first frames).
  CHECK(read_text(all) == read_text(one));
  LandmarkReadOptions face0;
  face0.face_id = 0;
  CHECK(parse_landmarks(read_text(all), "all.csv", face0).size() == 6);
}
