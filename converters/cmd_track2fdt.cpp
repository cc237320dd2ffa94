// fapkit track2fdt TRACK -o OUT [--all | --frame N | --apex | --plateau]: Facial Deformation
// Tables of a tracked landmark sequence, as fap2fdt makes them of FAP streams.
#include <fmt/core.h>

#include "command.hpp"
#include "batch_run.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/landmarks/track_to_fdt.hpp"
#include "fapkit/model/expression_name.hpp"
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
};

int run(const Options& o) {
  if (!o.all) check_fdt_output_path(o.output);
  const RegionSet regions = o.regions.empty() ? default_regions() : load_regions(o.regions);
  TrackFdtOptions options;
  options.source = o.tracking.source(o.landmarks.input(regions));
  options.fit = o.landmarks.fit();
  options.threads = o.jobs;
  if (o.all) {
    FdtSequenceWriter writer(o.output, {fdt_sequence_format_for_path(o.output), std::nullopt});
    const TrackInfo info = track_to_fdt_frames(o.track, writer, options);
    writer.finish();
    if (!o.quiet) print_track(o.track, info, o.tracking.fps.has_value());
    return 0;
  }
  options.choice = o.which.choice();
  options.index = o.which.index();
  TrackFdt result = track_to_fdt(o.track, options);
  if (!o.quiet) {
    print_track(o.track, result.track, o.tracking.fps.has_value());
    fmt::print(stderr, "{}", fit_report(o.track, o.which.describe(result.chosen), result.fdt));
  }
  result.fdt.table.expression = o.expression.empty() ? expression_from_file(o.track) : o.expression;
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
