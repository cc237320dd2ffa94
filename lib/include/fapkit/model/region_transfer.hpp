#pragma once
// One region's map applied to a face it was not fitted on. A map fitted on one face's points
// says how that face moved there; evaluated as it is at another face's points, its quadratic
// terms extrapolate wherever the faces differ (an expression carried to a face with a longer
// chin grows quadratically with the difference). So, where a table carries the reference
// neutral of the region (Fdt::reference):
//
//   1. the target's region points are aligned onto the reference by least squares over the
//      points both name: affine where the region's own matched points span the plane well;
//      where they do not (a mouth corner or a lid of two points, a jaw line), the nearest matched
//      points of the table's other regions join them, nearest first, until they do (at most
//      eight in all), since faces differ in proportions (wider, shorter) that a similarity
//      cannot follow; failing that a similarity with two points, a translation with one, and
//      no alignment with none (the pupil frames are then the alignment);
//   2. the map is evaluated at the aligned point; beyond the reference's convex hull it
//      continues with its first-order part at the nearest hull point, so nothing grows
//      quadratically outside the points it was fitted on;
//   3. the displacement is brought back into the target's frame (the alignment's inverse
//      linear part).
//
// Where a region has no reference (tables of format versions 1 and 2, CSV, Table I), its map is
// taken to be fitted on the target's own points and applies as it is. On the face a table was
// fitted on, the alignment is the identity and inside the hull nothing changes.
#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/quadratic_map.hpp"

namespace fapkit {

// A point of the face a table is applied to, named as the table's reference points are.
struct NamedPoint {
  std::string_view name;
  Vec2 position;  // in the target's pupil frame
};

enum class RegionAlignment { none, translation, similarity, affine };
std::string_view to_string(RegionAlignment alignment);

// A point of the target and the reference point of the same name.
struct MatchedPoint {
  Vec2 target, reference;
};

class RegionTransfer {
 public:
  // The identity motion.
  RegionTransfer() = default;
  // `own`: the region's reference points matched on the target; `neighbours`: other regions'
  // matched points, nearest to the region first (transfer_table finds both).
  RegionTransfer(const QuadraticMap& map, std::span<const ReferencePoint> reference, std::span<const MatchedPoint> own,
                 std::span<const MatchedPoint> neighbours = {});

  // The displacement of a target point, in the target's pupil frame.
  Vec2 displacement(Vec2 point) const;

  RegionAlignment alignment() const { return alignment_; }
  bool has_reference() const { return !hull_.empty(); }

 private:
  void adopt(const std::array<double, 4>& linear, Vec2 offset, RegionAlignment kind);

  QuadraticMap map_;
  RegionAlignment alignment_ = RegionAlignment::none;
  // Target -> reference: q = linear_ p + offset_ (row-major 2x2); back_ = linear_^-1.
  std::array<double, 4> linear_{1, 0, 0, 1}, back_{1, 0, 0, 1};
  Vec2 offset_;
  std::vector<Vec2> hull_;  // the reference's convex hull (empty: no reference)
};

// Every region of a table on one target face: regions[k - 1] is region k.
struct TableTransfer {
  std::array<RegionTransfer, fdt_region_count> regions;
};
// `points[k - 1]`: the target's points of region k. A region's own matches are its reference
// points named among its target points; its neighbours, the other regions' reference points
// named among any of the target's points, nearest to the region's reference centroid first.
TableTransfer transfer_table(const Fdt& table, const std::array<std::vector<NamedPoint>, fdt_region_count>& points);

}  // namespace fapkit
