#pragma once
// How well conversions keep what they are given: FAP -> FDT -> FAP round trips, the distance
// between two tables by what they do to a face, and FAP frames seen in a mirror.
#include <array>
#include <optional>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"

namespace fapkit {

struct RoundTripRow {
  int fap = 0;
  double original = 0;
  double result = 0;  // rounded, as a .fap file would carry it
  double error() const { return result - original; }
};

struct RoundTrip {
  FrameFdt fdt;
  std::vector<RoundTripRow> rows;  // the representable FAPs the frame sets
  double rms_error = 0;
  double rms_original = 0;
  double relative_error() const { return rms_original > 0 ? rms_error / rms_original : 0; }
  // The same per region (over the FAPs of its owned points); none where the frame moves none
  // of them (a 0 there would read as a perfect fit).
  std::array<std::optional<double>, region_count> region_relative_error{};
};

// FAP -> FDT -> FAP for one frame, on the face both converters were built from. Throws
// InvalidArgument when they were built from different rigs.
RoundTrip round_trip(const FapFrame& frame, const FapToFdtConverter& to_fdt, const FdtToFapConverter& to_fap);

// How far apart two tables are by what they do: per region, the RMS distance between the
// positions each gives to the region's owned points of the face (normalised units).
// fap_points_only: only points that an in-plane FAP moves, the ones a FAP stream carries.
struct FdtDifference {
  std::array<double, region_count> region_rms{};
  double rms = 0;  // over all compared points of all regions
  std::size_t points = 0;
};
FdtDifference compare_fdt(const Fdt& a, const Fdt& b, const FaceRig& rig, bool fap_points_only = false);

// The frame seen in a mirror (x -> -x): every FAP's value moves to its left/right twin, with
// the sign that the twin's direction needs (shift_jaw, head yaw and roll change sign).
FapFrame mirrored(const FapFrame& frame);

}  // namespace fapkit
