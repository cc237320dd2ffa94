#pragma once
// How the commands that fit tables are told to fit them, and how they report each fit.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "fapkit/conversion/fap_to_fdt.hpp"

namespace fapkit::cli {

// --min-jacobian X | --exact: the fold bound, or the paper's plain least squares, for the
// commands that fit tables.
struct FitRegularisationOptions {
  std::optional<double> min_jacobian;
  bool exact = false;

  void add_to(CLI::App& command);
  // The options with these applied.
  FitOptions apply(FitOptions options) const;
};

// --shared-points, --min-jacobian, --exact: how FAP -> FDT fits (fap2fdt, roundtrip).
struct FitCommandOptions {
  bool shared_points = false;
  FitRegularisationOptions fit;

  void add_to(CLI::App& command);
  ConvertOptions convert_options() const;
};

// The per-region fit report of one table (points, rank, condition, residual, model), as fap2fdt
// and landmarks2fdt print it on stderr: a title line "input: which", then one row per region.
std::string fit_report(const std::string& input, const std::string& which, const FrameFdt& fdt);

}  // namespace fapkit::cli
