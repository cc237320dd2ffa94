// fapkit track2fdt TRACK -o OUT [--all | --frame N | --apex | --plateau]: Facial Deformation
// Tables of a tracked landmark sequence, as fap2fdt makes them of FAP streams.
#include <fmt/core.h>

#include "command.hpp"
#include "batch_run.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/operations/track_table.hpp"
#include "landmark_options.hpp"
#include "fit_options.hpp"
#include "frame_options.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::string track, output, expression, regions;
  LandmarkOptions landmarks;
  TrackOptions tracking;
  FrameOptions which;
  bool all = false, quiet = false;
  unsigned jobs = 0;

  TrackTableRequest request() const {
    TrackTableRequest request;
    request.landmarks = landmarks.request();
    request.source = tracking.source({});
    request.choice = which.choice();
    request.index = which.index();
    request.expression = expression;
    if (!regions.empty()) request.regions = regions;
    request.jobs = jobs;
    return request;
  }
};

int run(const Options& o) {
  if (!o.all) check_fdt_output_path(o.output);
  if (o.all) {
    FdtSequenceWriter writer(o.output, {fdt_sequence_format_for_path(o.output), std::nullopt});
    const TrackInfo info = track_tables(o.track, writer, o.request(), print_warning);
    writer.finish();
    if (!o.quiet) print_track(o.track, info, o.tracking.fps.has_value());
    return 0;
  }
  const TrackFdt result = track_table(o.track, o.request(), print_warning);
  if (!o.quiet) {
    print_track(o.track, result.track, o.tracking.fps.has_value());
    fmt::print(stderr, "{}", fit_report(o.track, o.which.describe(result.chosen), result.fdt));
  }
  write_fdt(result.fdt.table, o.output);
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("TRACK", options->track, "A landmark track (OpenFace CSV, frame,fp CSV)")->required();
  command.add_option("-o,--output", options->output, "Output table (.fdt, .csv, .txt), or with --all a CSV; - for stdout")
      ->required();
  auto* all = command.add_flag("--all", options->all, "Every frame: a CSV of frame,region,a1..b6 rows, or .npy");
  add_jobs_option(command, options->jobs)->needs(all);
  for (CLI::Option* choice : options->which.add_to(command)) all->excludes(choice);
  command.add_option("--expression", options->expression, "Expression name (default: the track's file name)");
  command.add_option("--regions", options->regions, "Regions file (default: the built-in regions)");
  command.add_flag("-q,--quiet", options->quiet, "No report on stderr");
  options->landmarks.add_to(command);
  options->tracking.add_to(command);
  add_tracker_options(command, options->landmarks.tracker);
  return [options] { return run(*options); };
}

const Registration registration{"track2fdt", "Fit Facial Deformation Tables to a tracked landmark sequence", setup};

}  // namespace
}  // namespace fapkit::cli
