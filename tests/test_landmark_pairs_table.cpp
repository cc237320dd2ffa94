// landmarks2fdt as one operation (operations/landmark_pairs_table.hpp): one pair's table as
// fit_landmark_pair fits it, several pairs' mean +- std, the name from the first expressive file
// or as asked, the set of a sequence chosen, no pair refused.
#include <doctest/doctest.h>

#include "fapkit/core/error.hpp"
#include "fapkit/operations/landmark_pairs_table.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

TEST_CASE("landmark pairs table: one pair's fit, several pairs' mean, named") {
  const std::pair<std::string, std::string> points{landmark_data_path("default68.pts"), landmark_data_path("smile68.pts")};
  const std::pair<std::string, std::string> text{landmark_data_path("default68.txt"), landmark_data_path("smile68.txt")};
  LandmarkPairsRequest request;
  const LandmarkPairsTable one = landmark_pairs_table(std::vector{points}, request);
  const LandmarkPair direct = fit_landmark_pair(points.first, points.second, {});
  CHECK(one.table.expression == "smile68");
  REQUIRE(one.pairs.size() == 1);
  for (int region = 1; region <= region_count; ++region)
    CHECK(one.table.region(region).parameters() == direct.fdt.table.region(region).parameters());
  CHECK_FALSE(one.table.std_dev);

  request.expression = "grin";
  const LandmarkPairsTable two = landmark_pairs_table(std::vector{points, text}, request);
  CHECK(two.table.expression == "grin");
  CHECK(two.pairs.size() == 2);
  CHECK(two.table.std_dev);
  CHECK(two.table.subjects == 2);
  const Fdt mean = mean_fdt({two.pairs[0].fdt.table, two.pairs[1].fdt.table});
  CHECK(two.table.region(4).parameters() == mean.region(4).parameters());
}

TEST_CASE("landmark pairs table: a sequence's set, past its last refused, and no pair refused") {
  const std::pair<std::string, std::string> sequence{landmark_data_path("default-fp.csv"),
                                                     landmark_data_path("smile-fp-sequence.csv")};
  LandmarkPairsRequest request;
  CHECK(landmark_pairs_table(std::vector{sequence}, request).pairs.front().apex);
  request.frame = 1;
  const LandmarkPairsTable chosen = landmark_pairs_table(std::vector{sequence}, request);
  CHECK_FALSE(chosen.pairs.front().apex);
  CHECK(chosen.pairs.front().expressive.index == 1);
  request.frame = 99;
  CHECK_THROWS_AS(landmark_pairs_table(std::vector{sequence}, request), InvalidArgument);
  CHECK_THROWS_AS(landmark_pairs_table(std::vector<std::pair<std::string, std::string>>{}, LandmarkPairsRequest{}),
                  InvalidRequest);
}
