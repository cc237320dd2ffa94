// fapkit track VIDEO -o TRACK.csv [--min-face PX] [--every N] [--follow N] [--no-smooth]
// [--all-faces] [--shape-model FILE]: a video's face (or every face, each under its face_id)
// tracked a frame at a time into an OpenFace-compatible CSV (fapkit/tracking/video_track.hpp),
// which track2fap, track2fdt and other tools read. A progress bar on stderr when it is a terminal.
#include <fmt/core.h>

#include <memory>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "fapkit/tracking/video_track.hpp"
#include "landmark_options.hpp"
#include "progress.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string video, output;
  FaceTrackerOptions tracker;
  bool all_faces = false;
};

int run(const Options& o) {
  check_output_path(o.output, {".csv"}, "an OpenFace-compatible CSV track");
  std::unique_ptr<ProgressBar> bar;
  const auto progress = [&](long long done, std::optional<long long> total) {
    if (!bar) bar = std::make_unique<ProgressBar>(std::size_t(total.value_or(0)), "frames");
    bar->show(std::size_t(done));
  };
  const TrackSummary summary = o.all_faces ? track_video_faces_to_csv(o.video, o.output, o.tracker, progress)
                                           : track_video_to_csv(o.video, o.output, o.tracker, progress);
  bar.reset();
  const VideoInfo& video = summary.video;
  fmt::print(stderr, "{}: {} frames, {}x{}, {:.6g} fps ({}, {}); a face in {} frames ({:.1f}%){}\n", o.video,
             summary.frames, video.width, video.height, video.fps, video.container, video.codec, summary.found,
             100.0 * double(summary.found) / double(summary.frames),
             o.all_faces ? fmt::format(", {} face{} (face_id 0..{})", summary.faces, summary.faces == 1 ? "" : "s",
                                       summary.faces - 1)
                         : "");
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("VIDEO", options->video, "A video file (any container and codec FFmpeg reads)")->required();
  command.add_option("-o,--output", options->output, "The track: an OpenFace-compatible CSV (- = stdout)")->required();
  auto* all = command.add_flag("--all-faces", options->all_faces,
                               "Every face, a row per face and frame under its face_id (from 0, in the order found); "
                               "new faces are looked for every --every frames (default 25)");
  add_tracker_options(command, options->tracker);
  command.get_option("--face-index")->excludes(all);
  add_model_option(command, options->tracker.model, true);
  return [options] { return run(*options); };
}

const Registration registration{"track", "Track a video's face into an OpenFace-compatible landmark CSV", setup};

}  // namespace
}  // namespace fapkit::cli
