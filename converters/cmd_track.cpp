// fapkit track VIDEO -o TRACK.csv [--min-face PX] [--every N] [--follow N] [--no-smooth]
// [--all-faces] [--shape-model FILE]: a video's face (or every face, each under its face_id)
// tracked a frame at a time into an OpenFace-compatible CSV (fapkit/tracking/video_track.hpp),
// which track2fap, track2fdt and other tools read. A progress bar on stderr when it is a terminal.
#include <fmt/core.h>

#include <memory>

#include "command.hpp"
#include "fapkit/operations/track_video_file.hpp"
#include "landmark_options.hpp"
#include "progress.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string video, output;
  TrackRequest request;
};

int run(const Options& o) {
  std::unique_ptr<ProgressBar> bar;
  const auto progress = [&](long long done, std::optional<long long> total) {
    if (!bar) bar = std::make_unique<ProgressBar>(std::size_t(total.value_or(0)), "frames");
    bar->show(std::size_t(done));
  };
  const TrackSummary summary = track_video_file(o.video, o.output, o.request, progress);
  bar.reset();
  fmt::print(stderr, "{}\n", track_summary_text(o.video, summary, o.request.all_faces));
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("VIDEO", options->video, "A video file (any container and codec FFmpeg reads)")->required();
  command.add_option("-o,--output", options->output, "The track: an OpenFace-compatible CSV (- = stdout)")->required();
  auto* all = command.add_flag("--all-faces", options->request.all_faces,
                               "Every face, a row per face and frame under its face_id (from 0, in the order found); "
                               "new faces are looked for every --every frames (default 25)");
  add_tracker_options(command, options->request.tracker);
  command.get_option("--face-index")->excludes(all);
  add_model_option(command, options->request.tracker.model, true);
  return [options] { return run(*options); };
}

const Registration registration{"track", "Track a video's face into an OpenFace-compatible landmark CSV", setup};

}  // namespace
}  // namespace fapkit::cli
