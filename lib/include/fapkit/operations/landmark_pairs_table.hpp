#pragma once
// `fapkit landmarks2fdt` as one operation: the paper's procedure on pairs of landmark files (or
// images), each pair's table fitted on every landmark of each region; several pairs give the
// mean +- std table. The command and Python's fapkit.landmarks_to_fdt (given files) call it; the
// pairs' reading, the set chosen, the mean and the table's name are decided here.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/operations/landmark_request.hpp"

namespace fapkit {

struct LandmarkPairsRequest {
  LandmarkRequest landmarks;
  // The set of an expressive sequence (0-based over its usable sets); none: its apex.
  std::optional<std::size_t> frame;
  // The table's expression; empty: the first expressive file's name (model/expression_name.hpp).
  std::string expression;
  std::optional<std::string> regions;  // a regions file; none: the built-in regions
};

struct LandmarkPairsTable {
  Fdt table;                       // named; with several pairs their mean +- std
  std::vector<LandmarkPair> pairs; // each pair's own fit, in the order given (for its report)
};

// pairs: (neutral, expressive) files. Throws InvalidRequest for no pair, and what
// fit_landmark_pair throws.
LandmarkPairsTable landmark_pairs_table(std::span<const std::pair<std::string, std::string>> pairs,
                                        const LandmarkPairsRequest& request, const WarningSink& warnings = {});

}  // namespace fapkit
