#pragma once
// Action-unit intensities to one table and FAP values per frame (fapkit au2fap;
// docs/action-units.md). The combination rule: displacements add. Each unit's table, blended
// toward identity by its intensity, contributes its displacement from the neutral face,
//   P = P_identity + sum_i w_i (P_i - P_identity),
// which stays a quadratic map per region (a sum of quadratic maps is quadratic), so a FAP of the
// sum is the sum of the units' FAPs. Units that push the same point the same way add up (AU1 +
// AU2 raise the inner brows by both), unlike Greta's per-FAP maximum. Two bounds follow:
//   - the fold bound: a region whose sum turns part of it over on the target face (its Jacobian
//     determinant below library_min_jacobian over the hull of its points) is blended toward
//     identity until it holds, as the library's own tables are (unfold);
//   - the FAP range: each value is kept within the FAP's plausible range (specs/faps.xml range x
//     quantisation step), which is what validate checks.
#include <cstddef>
#include <span>
#include <vector>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/expressions/au_intensities.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/table_unfold.hpp"

namespace fapkit {

struct BlendedFrame {
  FapFrame faps;                 // every FAP the tables give the face, rounded for a stream
  int unfolded_regions = 0;      // regions the fold bound blended toward identity
  int clamped_values = 0;        // FAP values held at their plausible range
};

// Prepares the units' displacements and the target face once. Thread-safe.
class ActionUnitBlender {
 public:
  // units: one table per action unit (builtin_action_unit_library()); target: the face to animate.
  ActionUnitBlender(const ExpressionLibrary& units, FaceRig target);

  // The summed table of intensities (one per table of the library, in its order; 1 = the table
  // as it is), with the fold bound applied. Throws InvalidArgument for a wrong count or a
  // negative or non-finite intensity.
  Fdt table(std::span<const double> intensities, int* unfolded_regions = nullptr) const;
  // That table's FAP values on the target face, each within its plausible range and rounded.
  BlendedFrame frame(std::span<const double> intensities) const;

  std::size_t units() const { return deltas_.size(); }
  const FaceRig& rig() const { return converter_.rig(); }

 private:
  std::vector<std::array<FdtParameters, region_count>> deltas_;  // P_i - P_identity per region
  RegionHulls hulls_;
  FdtToFapConverter converter_;
};

struct AuFileOptions {
  // Frames per second of the output; empty: the rate of the file's timestamps as track_rate
  // reads a landmark track's (OpenFace), else default_track_fps (30); W-AU-RATE says why an
  // OpenFace file's timestamps were not used.
  std::optional<double> fps;
  WarningSink warnings;
};

struct AuFileReport {
  AuCsvKind kind = AuCsvKind::plain;
  double fps = 30;
  long long frames = 0;          // written, one per row of the file's face
  long long held = 0;            // rows without a face, which hold the frame before (neutral at the start)
  long long unfolded_frames = 0; // frames where the fold bound blended a region
  long long clamped_values = 0;  // FAP values held at their range
};

// An AU intensity file (au_intensities.hpp) to a FAP stream on the blender's face
// (fapkit au2fap): one frame per row, numbered from 0. A row without a face (OpenFace success
// 0) holds the frame before, with one warning that counts them (W-AU-NO-FACE). Written whole or
// not at all: a bad row leaves `output` untouched. Throws what the reader throws.
// Throws InvalidArgument, before reading, for an output whose extension says another format
// (check_fap_output_path).
AuFileReport au_file_to_fap(const std::string& input, const std::string& output, const ActionUnitBlender& blender,
                            const AuFileOptions& options = {});

// au2fap's report line: "OUT: N frames at F fps from KIND action units (IN)", then the frames
// the fold bound blended and the values held at their range where there are any.
std::string au_file_summary(const AuFileReport& report, const std::string& input, const std::string& output);

}  // namespace fapkit
