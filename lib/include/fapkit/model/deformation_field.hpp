#pragma once
// A table as a deformation of the whole plane, not only of its regions' points: the dense field
// that warps a photograph or a drawing of a face. In the pupil frame (normalize.hpp), from the 16
// region maps and the points ("anchors") each region owns on one face:
//
//   q -> q + d(q),   d(q) = sum_k w_k(q) (M_k(q) - q),   w_0(q) + w_1(q) + ... + w_16(q) = 1
//
// a partition of unity between the identity (w_0) and the regions' maps, so there are no seams.
// Each region's known anchors are joined by the minimum spanning tree's segments of at most two reaches
// (its bones). Region k's raw weight is phi(r) = (s / r)^1.75 exp(-r^2 / (2 s^2)), r the distance
// to its nearest bone and s the reach, damped inside other regions' anchor hulls by
// exp(-depth / (s / 4)), depth the distance to the hull's edge; the identity's raw weight is 1,
// damped alike inside every region's hull (skin between a region's landmarks is the region's: a
// lip whose rows move apart is not thinned in its middle by skin no landmark holds); all are
// divided by their sum. Near a bone its region's weight tends to 1, so every known anchor
// moves exactly as its region's map moves it and the field agrees with the point path (point_motion);
// between two regions the maps blend smoothly, the turn midway between their nearest bones and
// spread over the gap (the power below 2: with the inverse square, neighbours moving against
// each other by half their gap fold the field); a region's reach stops at its neighbour's
// landmarks (the damping: an opening mouth's upper lip stays out of the lower lip); far from the
// anchors (a few reaches) the Gaussian window leaves only the identity. Anchors that coincide
// share their place equally. Terms beyond 6 reaches (phi < 1e-9) are left out.
//
// M_k(q) - q is region k's motion through RegionTransfer (region_transfer.hpp) with the anchors
// of region k as the target's points: a table fitted on another face is evaluated where it was
// fitted. Intensity scales every region's motion, which is blending its map toward the identity.
#include <array>
#include <string>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/quadratic_map.hpp"
#include "fapkit/model/region_transfer.hpp"

namespace fapkit {

struct FieldAnchor {
  Vec2 position;     // in the pupil frame
  int region = 0;    // 1..16
  std::string name;  // the point it is, as the table's reference names points (region_transfer.hpp)
  // Whether the table's fit saw the point. An unknown anchor places its region's map on the
  // face (the transfer) but does not hold the map there: the map only extrapolates to it (a table
  // fitted from FAP streams knows only the points FAPs move, not the hairline's 11.2 and 11.3
  // that regions 1 and 2 own), so it is no bone and no corner of its region's hull, unless it
  // lies within a quarter reach of the known anchors' hull (the upper lip's 8.9 and 8.10), where
  // the map barely extrapolates.
  bool known = true;
};

// The anchors of each region as a transfer's target points ([k - 1] is region k); the views
// name the anchors' strings.
std::array<std::vector<NamedPoint>, region_count> anchor_points(const std::vector<FieldAnchor>& anchors);

struct FieldOptions {
  // The kernels' Gaussian window, in normalised units (half pupil distances). Larger: the field
  // reaches further outside the face and the identity creeps less into its sparse parts.
  double reach = 0.6;
};

class DeformationField {
 public:
  // Throws InvalidArgument for a region outside 1..16, a position that is not finite, an
  // intensity check_intensity refuses (intensity.hpp), or a reach that is not positive. With no anchors the field is the identity.
  DeformationField(std::vector<FieldAnchor> anchors, const Fdt& table, double intensity = 1, FieldOptions options = {});

  Vec2 displacement(Vec2 q) const;
  Vec2 apply(Vec2 q) const { return q + displacement(q); }
  // w_0 (identity), w_1 .. w_16 at q; they sum to 1.
  std::array<double, region_count + 1> weights(Vec2 q) const;

  // The field is the identity outside this box (anchors' bounds widened by the kernels' cut-off).
  Vec2 low() const { return low_; }
  Vec2 high() const { return high_; }

  const std::vector<FieldAnchor>& anchors() const { return anchors_; }
  double intensity() const { return intensity_; }
  const FieldOptions& options() const { return options_; }

 private:
  struct Bone {
    Vec2 a, b;
    int region = 0;
  };
  void build_skeleton();
  template <class Visit>
  void visit_weights(Vec2 q, Visit&& visit) const;

  std::vector<Bone> skeleton_;
  std::array<std::vector<Vec2>, region_count> hulls_;  // each region's held anchors' convex hull

  std::vector<FieldAnchor> anchors_;
  TableTransfer transfer_;
  double intensity_ = 1;
  FieldOptions options_;
  Vec2 low_, high_;
};

}  // namespace fapkit
