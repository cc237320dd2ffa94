#include "fit_options.hpp"

#include <fmt/core.h>

#include <iterator>

#include "number_checks.hpp"

namespace fapkit::cli {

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

}  // namespace fapkit::cli
