#pragma once
// The 16 face regions of the quadratic deformation model: which feature points each region
// owns (its map moves them when an FDT is applied) and which neighbours it may share into a
// fit. specs/regions.xml is the default; --regions FILE takes a user's own.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/faces/spec.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

struct Region {
  int number = 0;  // 1..16
  std::string name;
  std::vector<std::string> muscles;
  std::vector<int> owned;   // dense feature-point indices, in file order
  std::vector<int> shared;  // neighbours owned by other regions (or by none), fitted too
};

struct RegionSet {
  std::array<Region, region_count> regions;       // regions[k] is region k + 1
  std::array<int, feature_point_count> owners{};  // owning region number, -1 for none

  int owner(int point) const { return owners[std::size_t(point)]; }
  const Region& region(int number) const;  // throws InvalidArgument outside 1..16
};

// The project's assignment (specs/regions.xml), parsed once.
const RegionSet& default_regions();
// A regions file of the same schema. Checks: 16 regions numbered 1..16, known feature points,
// each point owned by at most one region, no point listed twice in a region, none both owned
// and shared by one region. Throws ParseError (file:line:column) or IoError.
RegionSet load_regions(const std::string& path);
RegionSet parse_regions(std::string_view text, const std::string& source = {});

// The left/right twin of a region: 1<->2, 4<->5, 6<->7, 8<->9, 10<->11, 14<->15; the
// midline regions 3, 12, 13, 16 map to themselves. Throws InvalidArgument outside 1..16.
int mirror_region(int number);
// The dense index of a feature point's left/right twin; a midline point maps to itself.
int mirror_point(int index);

}  // namespace fapkit
