#pragma once
// The --face and --regions options that every command working on a face shares.
#include <CLI/CLI.hpp>
#include <string>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/faces/regions.hpp"
#include "fapkit/streams/fap_writer.hpp"

namespace fapkit::cli {

struct ModelOptions {
  std::string face{default_face_path};
  std::string regions;  // empty: the built-in regions

  void add_to(CLI::App& command, bool with_regions = true);
  // Loads and checks the face (warnings to stderr); throws on a face with problems.
  Face load_face() const;
  RegionSet load_regions() const;
  // The checked face and the regions, prepared for conversion.
  FaceRig load_rig() const;
  // How the face is named in legends and reports: its name and file, or "(built in)".
  std::string describe_face(const Face& loaded) const;
};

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

// --frame N | --apex | --plateau: which frame of a stream a command works on (default apex).
struct FrameOptions {
  std::optional<std::size_t> frame;
  bool apex = false, plateau = false;

  // Adds the three options, mutually exclusive; returns them so that a command can exclude
  // its own options from them too.
  std::vector<CLI::Option*> add_to(CLI::App& command);
  FrameChoice choice() const;
  std::size_t index() const { return frame.value_or(0); }
  // How the chosen frame (of a stream or a track) is described in reports.
  template <class Frame>
  std::string describe(const ChosenOf<Frame>& chosen) const {
    if (!chosen.plateau) return describe_frame(chosen.frame.number);
    return describe_plateau(chosen.plateau->first, chosen.plateau->last, chosen.frame.number, chosen.plateau->cut);
  }
  std::string describe_frame(long long number) const;
  std::string describe_plateau(std::size_t first, std::size_t last, long long number, bool cut) const;
};

// The per-region fit report of one table (points, rank, condition, residual, model), as fap2fdt
// and landmarks2fdt print it on stderr: a title line "input: which", then one row per region.
std::string fit_report(const std::string& input, const std::string& which, const FrameFdt& fdt);

// --dialect mpeg4|greta: how a command that makes a FAP stream writes it.
struct StreamOutputOptions {
  std::string dialect = "mpeg4";

  void add_to(CLI::App& command);
  // The writer's options; its warnings go to stderr.
  WriteOptions write_options() const;
};

// --library DIR: a folder of .fdt files to use instead of the built-in expression library.
void add_library_option(CLI::App& command, std::string& folder);

}  // namespace fapkit::cli
