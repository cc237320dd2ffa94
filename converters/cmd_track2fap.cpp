// fapkit track2fap TRACK -o OUT.fap: a tracked landmark sequence to a FAP stream on a target
// face, by expression transfer (the default) or straight from the feature points (--direct).
#include <fmt/core.h>
#include <fmt/ranges.h>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "fapkit/landmarks/track_to_fap.hpp"
#include "landmark_options.hpp"
#include "model_options.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string track, output, name;
  ModelOptions model;
  LandmarkOptions landmarks;
  TrackOptions tracking;
  bool direct = false;
};

int run(const Options& o) {
  const FaceRig target = o.model.load_rig();
  TrackFapOptions options;
  options.source = o.tracking.source(o.landmarks.input(target.regions()));
  options.fit = o.landmarks.fit();
  options.route = o.direct ? TrackRoute::direct : TrackRoute::transfer;
  options.name = o.name;
  check_fap_output_path(o.output);
  const TrackFapSummary summary = track_to_fap(o.track, o.output, target, options);
  print_track(o.track, summary.track, o.tracking.fps.has_value());
  std::vector<std::string> rigid;
  if (summary.head) rigid.emplace_back("head rotation (FAPs 48-50)");
  if (summary.eyes) rigid.emplace_back("eye rotations (FAPs 23-26)");
  fmt::print(stderr, "{}: {} in-plane FAPs {}{}{}; {} negative values of unidirectional FAPs set to 0\n", o.output,
             summary.in_plane_faps.size(),
             o.direct ? "straight from the subject's feature points, in its own FAPU"
                      : "by transfer onto " + o.model.describe_face(target.face()),
             rigid.empty() ? "" : ", ", fmt::join(rigid, ", "), summary.negative);
  if (summary.beyond > 0)
    print_warning({"W-TRACK-RANGE", {o.output},
                   fmt::format("{} values beyond their FAP's coding range clamped to it", summary.beyond)});
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("TRACK", options->track, "A landmark track (OpenFace CSV, frame,fp CSV) or a single landmark file")
      ->required();
  command.add_option("-o,--output", options->output, "FAP stream to write (- = stdout)")->required();
  command.add_flag("--direct", options->direct,
                   "FAP values straight from the subject's feature points in its own FAPU, not by transfer");
  command.add_option("--name", options->name, "The stream's header name (default: the track's file name)");
  options->model.add_to(command);
  options->landmarks.add_to(command);
  options->tracking.add_to(command);
  add_tracker_options(command, options->landmarks.tracker);
  return [options] { return run(*options); };
}

const Registration registration{"track2fap", "Turn a tracked landmark sequence into a FAP stream on a face", setup};

}  // namespace
}  // namespace fapkit::cli
