#include "fapkit/operations/landmark_pairs_table.hpp"

#include "fapkit/faces/regions.hpp"
#include "fapkit/model/expression_name.hpp"

namespace fapkit {

LandmarkPairsTable landmark_pairs_table(std::span<const std::pair<std::string, std::string>> pairs,
                                        const LandmarkPairsRequest& request, const WarningSink& warnings) {
  if (pairs.empty()) throw InvalidRequest({}, "no pair of landmark files to fit");
  const RegionSet regions = request.regions ? load_regions(*request.regions) : default_regions();
  LandmarkPairOptions options = request.landmarks.pair_options(regions, warnings);
  options.frame = request.frame;
  LandmarkPairsTable result;
  std::vector<Fdt> tables;
  for (const auto& [neutral, expressive] : pairs) {
    result.pairs.push_back(fit_landmark_pair(neutral, expressive, options));
    tables.push_back(result.pairs.back().fdt.table);
  }
  result.table = tables.size() == 1 ? tables.front() : mean_fdt(tables);
  result.table.expression = request.expression.empty() ? expression_from_file(pairs.front().second) : request.expression;
  return result;
}

}  // namespace fapkit
