#pragma once
// FAP streams to Facial Deformation Tables and back, on a given neutral face.
//
// FAP -> FDT: the frame's in-plane FAPs displace the face's feature points; neutral and
// displaced points are taken in the frontal plane and normalised by their own pupils (in-plane
// FAPs never move the pupils, so both share the neutral face's PupilFrame); each region's
// quadratic map is fitted on its points that the frame observes. A point is observed when one
// of its in-plane FAPs is present in the frame, even with value 0 (it stays put and counts); a
// point no present FAP can move is unknown and stays out of the fit.
//
// FDT -> FAP: each region's map moves the region's owned points of the normalised neutral
// face; the displacements, de-normalised, become the in-plane FAP values of those points.
// FAPs a 2D model cannot give (depth, rotations) stay unmasked.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "fapkit/faces/face.hpp"
#include "fapkit/streams/fap_stream.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/normalize.hpp"
#include "fapkit/model/quadratic_map.hpp"
#include "fapkit/faces/regions.hpp"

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
};

struct FrameFdt {
  Fdt table;
  std::array<RegionFitReport, region_count> report;
};

// The in-plane translation FAPs that an FDT can give on this face: those of points that a
// region owns and that the face has. Ascending.
std::vector<int> representable_faps(const Face& face, const RegionSet& regions = default_regions());

// Converts FAP frames to FDTs on one face. Everything that does not change between frames
// (the normalised neutral points, each FAP's step in normalised units, each region's
// factorisation for a given set of observed points) is computed once and cached, so a frame
// costs a few small matrix-vector products. Not thread-safe: use one converter per thread.
class FapToFdtConverter {
 public:
  FapToFdtConverter(const Face& face, const RegionSet& regions = default_regions(), ConvertOptions options = {});

  // table.expression stays empty: the caller names the expression.
  FrameFdt convert(const FapFrame& frame) const;
  // The maps alone, without the fit report: the bulk path (fap2fdt --all).
  Fdt convert_table(const FapFrame& frame) const;

  // In-plane displacement of the frame in normalised units: the root of the sum of squared
  // point displacements. Rotations (head, eyeballs) do not count.
  double displacement(const FapFrame& frame) const;

  const PupilFrame& pupils() const { return pupils_; }
  // Normalised frontal neutral positions by dense feature-point index (absent points unused).
  const std::array<Vec2, feature_point_count>& neutral() const { return neutral_; }

 private:
  struct Step {
    int point = -1;  // dense feature-point index
    Vec2 per_unit;   // normalised displacement for a FAP value of 1
  };
  // Calls visit(region, fitter, targets) for each region with the fitter of its observed
  // points and where the frame moves them.
  template <class Visit>
  void fit_regions(const FapFrame& frame, Visit&& visit) const;
  const QuadraticFitter& fitter(int region, std::uint64_t observed_key, std::span<const int> points) const;
  // The feature points this frame's mask observes.
  std::array<bool, feature_point_count> observed(const FapFrame& frame) const;
  void targets(const FapFrame& frame, std::array<Vec2, feature_point_count>& moved) const;

  RegionSet regions_;
  ConvertOptions options_;
  PupilFrame pupils_;
  std::array<int, 2> pupil_points_;
  std::array<Vec2, feature_point_count> neutral_{};
  std::array<bool, feature_point_count> present_{};
  std::array<Step, fap_count + 1> steps_{};  // by FAP number; point -1 for FAPs that are not in-plane
  // Per region: the candidate points in fit order, and a fitter per set of observed ones.
  std::array<std::vector<int>, region_count> candidates_;
  mutable std::array<std::unordered_map<std::uint64_t, QuadraticFitter>, region_count> fitters_;
  // The last fitter used per region: a stream's mask rarely changes between frames.
  mutable std::array<std::pair<std::uint64_t, const QuadraticFitter*>, region_count> last_{};
};

// Which frame of a stream to convert.
enum class FrameChoice { index, apex, plateau };

// The index of the frame of largest in-plane displacement (first of equals); nullopt for an
// empty stream.
std::optional<std::size_t> apex_frame(const FapStream& stream, const FapToFdtConverter& converter);

// Frames around the apex whose displacement is at least `fraction` of the apex's, as a
// contiguous run [first, last], and their per-FAP median as one frame (each FAP over the
// frames of the run that set it). Throws InvalidArgument on an empty stream.
struct Plateau {
  std::size_t apex = 0, first = 0, last = 0;
  FapFrame median;
};
Plateau plateau_frame(const FapStream& stream, const FapToFdtConverter& converter, double fraction = 0.8);

// The frame a choice selects (index: frame_index into stream.frames). Throws InvalidArgument
// when the index is out of range or the stream is empty.
FapFrame select_frame(const FapStream& stream, const FapToFdtConverter& converter, FrameChoice choice,
                      std::size_t frame_index = 0);

// --- FDT -> FAP ---

// Turns tables into FAP values on one face. Each representable FAP's value is linear in its
// point's normalised displacement, so the weights are computed once per face and a table
// costs one map application per point. Thread-safe (no state changes after construction).
class FdtToFapConverter {
 public:
  explicit FdtToFapConverter(const Face& face, const RegionSet& regions = default_regions());

  // The FAP values (unrounded) that the table gives: one per representable FAP.
  // Unidirectional FAPs (open_jaw, lift cheek) are not clamped here.
  FapFrame convert(const Fdt& table) const;

 private:
  struct Target {
    int fap = 0;
    int region = 0;
    Vec2 neutral;  // the FAP's point on the normalised neutral face
    Vec2 weight;   // FAP value per unit of normalised displacement
  };
  std::vector<Target> targets_;
};

// FdtToFapConverter(face, regions).convert(table).
FapFrame fdt_to_faps(const Fdt& table, const Face& face, const RegionSet& regions = default_regions());

struct AnimationOptions {
  double fps = 25;
  double onset = 0.5;   // seconds from neutral to apex
  double hold = 1.0;    // seconds at the apex
  double offset = 0.5;  // seconds back to neutral
  double intensity = 1; // blends the FDT toward identity: 0 neutral, 1 the table as it is
};

// The envelope weight (0..1) at time t seconds: a raised-cosine onset, a hold, a
// raised-cosine offset.
double envelope(const AnimationOptions& options, double t);

// An animation of the table: round((onset + hold + offset) * fps) + 1 frames numbered from 0,
// each FAP value = round(envelope x intensity x apex value), which is exactly the FDT blended
// toward identity by that weight. Negative values of unidirectional FAPs become 0. Throws
// InvalidArgument for fps <= 0, negative durations or a non-finite intensity.
FapStream animate_fdt(const Fdt& table, const Face& face, const RegionSet& regions, const AnimationOptions& options);

// --- Round trips and comparisons ---

struct RoundTripRow {
  int fap = 0;
  double original = 0;
  double result = 0;  // rounded, as a .fap file would carry it
  double error() const { return result - original; }
};

struct RoundTrip {
  std::size_t frame_index = 0;  // the frame used (the apex's index for a plateau)
  FrameFdt fdt;
  std::vector<RoundTripRow> rows;  // the representable FAPs the frame sets
  double rms_error = 0;
  double rms_original = 0;
  double relative_error() const { return rms_original > 0 ? rms_error / rms_original : 0; }
  // The same per region (over the FAPs of its owned points); 0 where it has none.
  std::array<double, region_count> region_relative_error{};
};

// FAP -> FDT -> FAP on the same face for one frame.
RoundTrip round_trip(const FapFrame& frame, const FapToFdtConverter& converter, const Face& face,
                     const RegionSet& regions = default_regions());

// How far apart two tables are by what they do: per region, the RMS distance between the
// positions each gives to the region's owned points of the face (normalised units).
// fap_points_only: only points that an in-plane FAP moves, the ones a FAP stream carries.
struct FdtDifference {
  std::array<double, region_count> region_rms{};
  double rms = 0;  // over all compared points of all regions
  std::size_t points = 0;
};
FdtDifference compare_fdt(const Fdt& a, const Fdt& b, const Face& face, const RegionSet& regions = default_regions(),
                          bool fap_points_only = false);

// The frame seen in a mirror (x -> -x): every FAP's value moves to its left/right twin, with
// the sign that the twin's direction needs (shift_jaw, head yaw and roll change sign).
FapFrame mirrored(const FapFrame& frame);

}  // namespace fapkit
