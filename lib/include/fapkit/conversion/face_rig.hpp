#pragma once
// A face prepared for conversion: the neutral face with everything every conversion needs
// from it, computed and checked once. Its pupil frame (the paper's normalisation), its FAPU,
// each translation FAP's step on each of its feature points (in model units and in the pupil
// frame), the normalised frontal neutral points, and per region the owned and shared points
// the face has. FAP -> FDT, FDT -> FAP, the round trip, table comparison, render and the
// player all take a rig, so that the geometry exists in one place.
//
// A rig is immutable and cheap to copy (copies share their data): converters keep one.
#include <array>
#include <bitset>
#include <memory>
#include <span>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/faces/regions.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/normalize.hpp"
#include "fapkit/model/region_transfer.hpp"

namespace fapkit {

// What a FAP value of 1 does to one of the FAP's feature points.
struct FapStep {
  int point = -1;   // dense feature-point index
  Vec3 model;       // displacement in model units: FAPU step along the FAP's axis and sign
  Vec2 normalised;  // its frontal part in the pupil frame; zero for depth FAPs
};

// Positions by dense feature-point index in the rig's pupil frame (absent points: unused).
using RigPoints = std::array<Vec2, feature_point_count>;

class FaceRig {
 public:
  // Throws InvalidArgument (located at the face's source) when the face lacks a pupil, its
  // pupils coincide, or a FAPU distance is missing or not positive: without them no FAP
  // value has a length. Other face problems (swapped twins) are the caller's to check.
  explicit FaceRig(const Face& face, const RegionSet& regions = default_regions());

  const Face& face() const { return data_->face; }
  const RegionSet& regions() const { return data_->regions; }
  const PupilFrame& pupils() const { return data_->pupils; }
  const FapuDistances& units() const { return data_->units; }

  bool has(int point) const { return data_->present[std::size_t(point)]; }
  // The frontal neutral points, normalised by the pupils.
  const RigPoints& neutral() const { return data_->neutral; }
  Vec2 neutral(int point) const { return data_->neutral[std::size_t(point)]; }

  // The steps of a translation FAP on the points of it that the face has; empty for the
  // other FAPs (rotations, high-level FAPs, pupil dilation) and for FAPs whose points are absent.
  std::span<const FapStep> steps(int fap) const {
    if (fap < 1 || fap > fap_count) throw_fap_out_of_range(fap);
    const std::size_t first = data_->first_step[std::size_t(fap)], last = data_->first_step[std::size_t(fap) + 1];
    return {data_->steps.data() + first, last - first};
  }
  // Translation FAPs within the frontal plane (axis x or y) that move a point of this face, ascending.
  const std::vector<int>& in_plane_faps() const { return data_->in_plane_faps; }
  // Those of them whose point a region owns: the FAPs an FDT gives on this face, ascending.
  const std::vector<int>& representable_faps() const { return data_->representable_faps; }

  // A region's owned and shared points that the face has, in the regions file's order.
  const std::vector<int>& owned(int region) const { return data_->owned[std::size_t(region - 1)]; }
  const std::vector<int>& shared(int region) const { return data_->shared[std::size_t(region - 1)]; }
  // Per region (k - 1 for region k), its owned and shared points named by their feature point,
  // in the pupil frame: what a table's reference neutral is aligned with (region_transfer.hpp).
  const std::array<std::vector<NamedPoint>, region_count>& named_points() const { return data_->named; }

  // True when both rigs are the same preparation (copies of one rig).
  bool same_as(const FaceRig& other) const { return data_ == other.data_; }

 private:
  [[noreturn]] static void throw_fap_out_of_range(int fap);
  struct Data {
    Data(const Face& face, const RegionSet& regions);
    Face face;
    RegionSet regions;
    PupilFrame pupils;
    FapuDistances units;
    std::array<bool, feature_point_count> present{};
    RigPoints neutral{};
    std::vector<FapStep> steps;                   // all FAPs' steps, grouped by FAP
    std::array<std::size_t, fap_count + 2> first_step{};  // steps of FAP n: [first_step[n], first_step[n + 1])
    std::vector<int> in_plane_faps, representable_faps;
    std::array<std::vector<int>, region_count> owned, shared;
    std::array<std::vector<NamedPoint>, region_count> named;
  };
  std::shared_ptr<const Data> data_;
};

// The built-in face and regions, prepared once.
const FaceRig& default_rig();

// A table applied to the rig's face: the one place where a table moves a face's points. Each
// region's map goes through RegionTransfer with the rig's named region points, so a table
// fitted on another face is evaluated where it was fitted (its reference neutral) and does not
// extrapolate; a table without a reference applies as it is. Made once per table and rig.
class RigMotion {
 public:
  RigMotion(const FaceRig& rig, const Fdt& table);
  // How far the table moves one point of the rig, in the pupil frame: its owning region's
  // motion at the point's neutral position; zero for points no region owns.
  Vec2 operator()(int point) const;
  // The same for any position in the pupil frame, by the motion of region 1..16.
  Vec2 displacement(int region, Vec2 position) const;
  const TableTransfer& transfer() const { return transfer_; }

 private:
  FaceRig rig_;
  // The rig's owned points that the table's placement puts within their region's hull, where
  // operator() skips the hull test (RegionTransfer::within). Filled while transfer_ is made.
  std::bitset<feature_point_count> within_;
  TableTransfer transfer_;
};

// RigMotion(rig, table)(point), for a single point.
Vec2 point_motion(const FaceRig& rig, const Fdt& table, int point);
// Where a table puts the rig's points: each neutral point plus its point_motion.
RigPoints deformed_points(const FaceRig& rig, const Fdt& table);
// The same as a face in model coordinates: the owned points moved in the frontal plane, z kept.
Face deformed_face(const FaceRig& rig, const Fdt& table);

}  // namespace fapkit
