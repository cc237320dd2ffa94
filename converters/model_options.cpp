#include "model_options.hpp"

#include <fmt/core.h>

#include <iterator>

#include "command.hpp"
#include "fapkit/faces/face_label.hpp"
#include "number_checks.hpp"

namespace fapkit::cli {

void ModelOptions::add_to(CLI::App& command, bool with_regions) {
  command.add_option("--face", face, "Neutral face: a face file, or 'default' for the built-in one")
      ->capture_default_str();
  if (with_regions) command.add_option("--regions", regions, "Regions file (default: the built-in regions)");
}

Face ModelOptions::load_face() const {
  Face loaded = fapkit::load_face(face, print_warning);
  check_face(loaded);
  return loaded;
}

RegionSet ModelOptions::load_regions() const {
  return regions.empty() ? default_regions() : fapkit::load_regions(regions);
}

FaceRig ModelOptions::load_rig() const { return FaceRig(load_face(), load_regions()); }

std::string ModelOptions::describe_face(const Face& loaded) const {
  return face_label(loaded.name, face);
}

void FitCommandOptions::add_to(CLI::App& command) {
  command.add_flag("--shared-points", shared_points,
                   "Also fit each region's observed shared points (neighbours owned by other regions)");
  fit.add_to(command);
}

ConvertOptions FitCommandOptions::convert_options() const {
  ConvertOptions options;
  options.use_shared_points = shared_points;
  options.fit = fit.apply(options.fit);
  return options;
}

void FitRegularisationOptions::add_to(CLI::App& command) {
  auto* bound =
      command
          .add_option("--min-jacobian", min_jacobian,
                      fmt::format("Keep each region's map from folding between its points: its Jacobian determinant "
                                  "stays at or above this over the points' hull (default {})",
                                  default_min_jacobian))
          ->check(number_in(0, 0.999));
  command
      .add_flag("--exact", exact,
                "The paper's plain least squares: no cross-validated ridge, no line model, no fold bound")
      ->excludes(bound);
}

FitOptions FitRegularisationOptions::apply(FitOptions options) const {
  if (exact) return options.exact();
  if (min_jacobian) options.min_jacobian = *min_jacobian;
  return options;
}

std::vector<CLI::Option*> FrameOptions::add_to(CLI::App& command) {
  auto* index = command.add_option("--frame", frame, "Use this frame (0-based index)")->check(whole_number_from(0));
  auto* at_apex = command.add_flag("--apex", apex, "Use the apex: the frame of largest in-plane motion (default)");
  auto* median = command.add_flag("--plateau", plateau, "Use the median of the frames near the apex (per FAP; per landmark of a track)");
  index->excludes(at_apex, median);
  at_apex->excludes(median);
  return {index, at_apex, median};
}

FrameChoice FrameOptions::choice() const {
  return frame ? FrameChoice::index : plateau ? FrameChoice::plateau : FrameChoice::apex;
}

std::string FrameOptions::describe_frame(long long number) const {
  if (frame) return fmt::format("frame index {}", *frame);
  return fmt::format("apex, frame {}", number);
}

std::string FrameOptions::describe_plateau(std::size_t first, std::size_t last, long long number, bool cut) const {
  return fmt::format("plateau median of frames {}..{} around frame {}{}", first, last, number,
                     cut ? " (cut at the search window)" : "");
}

std::string fit_report(const std::string& input, const std::string& which, const FrameFdt& fdt) {
  std::string text;
  auto out = std::back_inserter(text);
  fmt::format_to(out, "{}: {}\n", input, which);
  fmt::format_to(out, "  region points rank  condition  rms residual  min det J      ridge  model{}\n", "");
  for (const RegionFitReport& region : fdt.report) {
    fmt::format_to(out, "  {:>6} {:>6} {:>4} {:>10.3g} {:>13.3g} {:>10.3g} {:>10.3g}  {}{}{}\n", region.region,
                   region.points, region.rank, region.condition, region.rms_residual, region.min_jacobian, region.ridge,
                   to_string(region.model),
                   region.bounded ? " (bounded: badly conditioned, small singular values dropped)" : "",
                   region.damping > 0     ? " (damped: it folded between its points)"
                   : region.unfolding > 0 ? " (unfolded: its points turn over; linear part eased toward a similarity)"
                                          : "");
  }
  if (const auto warning = fold_warning(fdt, {input})) fmt::format_to(out, "{}\n", to_string(*warning));
  return text;
}

void StreamOutputOptions::add_to(CLI::App& command) {
  command.add_option("--dialect", dialect, "mpeg4 or greta")->capture_default_str()->check(CLI::IsMember(output_dialect_names()));
}

WriteOptions StreamOutputOptions::write_options() const {
  WriteOptions write;
  write.dialect = parse_output_dialect(dialect);
  write.warnings = print_warning;
  return write;
}

void add_library_option(CLI::App& command, std::string& folder) {
  command.add_option("--library", folder, "A folder of .fdt expression tables (default: the built-in library)");
}

}  // namespace fapkit::cli
