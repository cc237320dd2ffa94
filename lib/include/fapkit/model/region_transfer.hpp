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
//   2. the map is evaluated at the aligned point; beyond the reference's convex hull, at the
//      nearest hull point (its motion held): nothing grows outside the points it was fitted on;
//   3. the displacement is brought back into the target's frame (the alignment's inverse
//      linear part).
//
// Where a region has no reference (tables of format versions 1 and 2, CSV, Table I), its map is
// taken to be fitted on the target's own points and applies as it is. On the face a table was
// fitted on, the alignment is the identity and inside the hull nothing changes.
#include <array>
#include <memory>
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

// Where one region of a table is evaluated on a target: the alignment of the target onto the
// reference (q = linear p + offset, row-major, its scales within 1.5 of one; back = linear^-1)
// and the reference's convex hull (empty: the region has no reference). It depends on the reference and the target's points,
// not on the map, so tables that share a reference (the frames of one track, the frames of one
// stream's mask) share it.
struct RegionPlacement {
  RegionAlignment alignment = RegionAlignment::none;
  std::array<double, 4> linear{1, 0, 0, 1}, back{1, 0, 0, 1};
  Vec2 offset;
  std::vector<Vec2> hull;
};
using TablePlacement = std::array<std::shared_ptr<const RegionPlacement>, region_count>;

// `points[k - 1]`: the target's points of region k. A region's own matches are its reference
// points named among its target points; where they do not fix an affine alignment, the other
// regions' reference points named anywhere on the target join, nearest to the region's
// reference centroid first.
TablePlacement place_table(const std::array<RegionReference, region_count>& reference,
                           const std::array<std::vector<NamedPoint>, region_count>& points);

class RegionTransfer {
 public:
  // The identity motion.
  RegionTransfer() = default;
  // A null placement: the map applies as it is.
  RegionTransfer(const QuadraticMap& map, std::shared_ptr<const RegionPlacement> placement);

  // The displacement of a target point, in the target's pupil frame.
  Vec2 displacement(Vec2 point) const;
  // Whether the point, aligned, lies in the reference's hull (or the region has no reference):
  // there the displacement is the map's own at the aligned point. A target's fixed points
  // (a rig's) are tested once per placement, then moved by displacement_within.
  bool within(Vec2 point) const;
  // displacement(point) for a point that is within(): the same numbers without the hull test.
  Vec2 displacement_within(Vec2 point) const;

  RegionAlignment alignment() const { return placement_ ? placement_->alignment : RegionAlignment::none; }
  bool has_reference() const { return placement_ && !placement_->hull.empty(); }

 private:
  QuadraticMap map_;
  std::shared_ptr<const RegionPlacement> placement_;
};

// Every region of a table on one target face: regions[k - 1] is region k.
struct TableTransfer {
  std::array<RegionTransfer, region_count> regions;
};
TableTransfer transfer_table(const Fdt& table, TablePlacement placement);
// place_table, then transfer_table.
TableTransfer transfer_table(const Fdt& table, const std::array<std::vector<NamedPoint>, region_count>& points);

}  // namespace fapkit
