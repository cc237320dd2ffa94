#pragma once
// FAP frames to Facial Deformation Tables on a prepared face.
//
// The frame's in-plane FAPs displace the face's feature points; neutral and displaced points
// are taken in the frontal plane and normalised by the neutral face's pupils (in-plane FAPs
// never move the pupils); each region's quadratic map is fitted on its points that the frame
// observes. A point is observed when one of its in-plane FAPs is present in the frame, even
// with value 0 (it stays put and counts); a point no present FAP can move is unknown and stays
// out of the fit.
#include <array>
#include <bitset>
#include <optional>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/quadratic_map.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

struct ConvertOptions {
  // Lip and eyelid points lie in thin bands far from the origin; dropping singular values
  // below largest / max_condition keeps their parameters bounded (reported per region).
  FitOptions fit{.rank_tolerance = 1e-10, .max_condition = 1e8};
  // Also fit each region's observed shared points (neighbours owned elsewhere). Off by
  // default: they pull a region's map toward its neighbour's motion, and the owned points
  // are what the map moves.
  bool use_shared_points = false;
};

struct RegionFitReport {
  int region = 0;
  std::size_t points = 0;  // observed points that entered the fit
  int rank = 0;
  double condition = 1;
  double rms_residual = 0;  // normalised units
  FitModel model = FitModel::identity;
  bool bounded = false;
  double min_jacobian = 1;  // over the hull of the fitted points (FitResult::min_jacobian)
  double ridge = 0;         // the cross-validated ridge (FitResult::ridge)
  double damping = 0;       // FitOptions::min_jacobian's damping (0: none)
  double unfolding = 0;     // FitOptions::min_jacobian's unfolding (0: none)
  bool fold_limited() const { return damping > 0 || unfolding > 0; }
};
// The report row of one region's fit.
RegionFitReport region_report(int region, const FitResult& fit);

struct FrameFdt {
  Fdt table;
  std::array<RegionFitReport, region_count> report;
};

// W-FIT-FOLD, naming the regions whose fit the fold bound changed (FitOptions::min_jacobian:
// damped or unfolded so as not to turn the region inside out), at `where`; nullopt when none was.
std::optional<Warning> fold_warning(const FrameFdt& fdt, const SourceLocation& where);

// Everything that does not change between frames comes from the rig or is computed once
// and cached (each region's factorisation for a given set of observed points), so a frame
// costs a few small matrix-vector products. Not thread-safe: use one converter per thread.
class FapToFdtConverter {
 public:
  // Throws InvalidArgument for fit options out of range (check_fit_options).
  explicit FapToFdtConverter(FaceRig rig, ConvertOptions options = {});

  // table.expression stays empty: the caller names the expression; table.points is fap; the
  // reference is the observed points of each region, named by feature point.
  FrameFdt convert(const FapFrame& frame) const;
  // The maps alone, without the fit report or reference: the bulk path (fap2fdt --all, whose
  // sequence formats hold maps only).
  Fdt convert_table(const FapFrame& frame) const;

  // In-plane displacement of the frame in normalised units: the root of the sum of squared
  // point displacements. Rotations (head, eyeballs) do not count.
  double displacement(const FapFrame& frame) const;

  const FaceRig& rig() const { return rig_; }

 private:
  // A region's fitter for one set of observed points, and those points as a reference.
  struct ObservedFit {
    QuadraticFitter fitter;
    RegionReference reference;
  };
  // Calls visit(region, fit, targets) for each region with the fit of its observed points
  // and where the frame moves them.
  template <class Visit>
  void fit_regions(const FapFrame& frame, Visit&& visit) const;
  const ObservedFit& fitter(int region, std::uint64_t observed_key, std::span<const int> points) const;
  // Where the frame's in-plane FAPs move the points, and which points it observes.
  void targets(const FapFrame& frame, RigPoints& moved) const;
  std::array<bool, feature_point_count> observed(const FapFrame& frame) const;

  FaceRig rig_;
  ConvertOptions options_;
  std::array<int, 2> pupil_points_;
  // Per region: the candidate points in fit order, and a fitter per set of observed ones.
  std::array<std::vector<int>, region_count> candidates_;
  mutable std::array<std::unordered_map<std::uint64_t, ObservedFit>, region_count> fitters_;
  // The last fitter used per region: a stream's mask rarely changes between frames.
  mutable std::array<std::pair<std::uint64_t, const ObservedFit*>, region_count> last_{};
  // Each region's observed candidates (the key of the subset, the points) for the last mask.
  struct ObservedPoints {
    std::uint64_t key = 0;
    std::size_t count = 0;
    std::array<int, 64> points;
  };
  mutable std::optional<std::bitset<fap_count + 1>> observed_mask_;
  mutable std::array<ObservedPoints, region_count> observed_points_;
};

}  // namespace fapkit
