// fapkit/landmarks/landmark_pairs.hpp: a subject's neutral and expressive landmark files to one
// table: the expressive set chosen by index or as the apex of a sequence, both layouts the same.
#include <algorithm>

#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "landmark_faces.hpp"
#include "landmark_files.hpp"
#include "landmark_track.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// The largest distance between where two tables put the neutral's landmarks of a region.
double region_gap(const LandmarkFdtFitter& fitter, int region, const Fdt& a, const Fdt& b) {
  double worst = 0;
  for (std::size_t i = 0; i < fitter.layout().landmarks.size(); ++i)
    if (fitter.layout().landmarks[i].region == region) {
      const Vec2 p = *fitter.neutral()[i];
      worst = std::max(worst, norm(a.region(region).apply(p) - b.region(region).apply(p)));
    }
  return worst;
}

}  // namespace

TEST_CASE("two single sets: the table the in-memory fit gives, described by the expressive file's name") {
  TempDir dir;
  const LandmarkFrame neutral = ibug68_on(default_face());
  const LandmarkFrame smile = deformed(neutral, builtin_layout("ibug68"), table_one(), pupil_frame(default_face()));
  write_text(dir / "neutral.pts", pts_text(present(neutral)));
  write_text(dir / "smile.pts", pts_text(present(smile)));
  const LandmarkPair pair = fit_landmark_pair((dir / "neutral.pts").string(), (dir / "smile.pts").string(), {});
  CHECK_FALSE(pair.apex);
  CHECK(pair.neutral.layout.name == "ibug68");
  CHECK(pair.expressive.frames == 1);
  CHECK(pair.describe() == (dir / "smile.pts").string());
  const FrameFdt direct = fit_landmark_fdt(pair.neutral.frame, pair.expressive.frame, pair.neutral.layout);
  for (int region = 1; region <= region_count; ++region) {
    CAPTURE(region);
    CHECK(parameter_error(pair.fdt.table.region(region), direct.table.region(region)) == 0);
  }
  // The set index counts a file's usable sets: a single set has only set 0.
  CHECK_THROWS_AS(fit_landmark_pair((dir / "neutral.pts").string(), (dir / "smile.pts").string(), {{}, {}, 1}),
                  InvalidArgument);
}

TEST_CASE("a sequence as the expressive file: its apex, in the hold of the smile, gives Table I on the lips") {
  SyntheticTrack track;
  track.table = &table_one();
  track.jitter = 0;
  TempDir dir;
  write_text(dir / "smile.csv", synthetic_track_csv(track, 3));
  const std::string file = (dir / "smile.csv").string();
  const LandmarkPair pair = fit_landmark_pair(file, file, {});
  CHECK(pair.apex);
  CHECK(pair.expressive.frames == 121);
  CHECK(pair.neutral.index < 45);     // the rest before the onset
  CHECK(pair.expressive.index >= 60);  // the hold
  CHECK(pair.expressive.index <= 90);
  CHECK(pair.describe().starts_with(file + ": apex, set " + std::to_string(pair.expressive.index)));
  const LandmarkFdtFitter fitter(pair.neutral.frame, pair.neutral.layout);
  for (int region : {12, 13}) CHECK(region_gap(fitter, region, pair.fdt.table, table_one()) < 0.06);
  // A set chosen by index is that set, not the apex.
  const LandmarkPair first = fit_landmark_pair(file, file, {{}, {}, 0});
  CHECK_FALSE(first.apex);
  CHECK(first.expressive.index == 0);
}

TEST_CASE("files of two layouts are refused at the expressive file, naming both layouts") {
  TempDir dir;
  const LandmarkFrame neutral = ibug68_on(default_face());
  write_text(dir / "neutral.pts", pts_text(present(neutral)));
  std::vector<Vec2> every_point;
  for (const auto& p : default_face().points)
    if (p) every_point.push_back(frontal(*p));
  REQUIRE(every_point.size() == std::size_t(feature_point_count));
  write_text(dir / "fp.pts", pts_text(every_point));
  for (const std::optional<std::size_t> frame : {std::optional<std::size_t>{}, std::optional<std::size_t>{0}}) {
    try {
      fit_landmark_pair((dir / "neutral.pts").string(), (dir / "fp.pts").string(), {{}, {}, frame});
      FAIL("a pair of two layouts was fitted");
    } catch (const ParseError& error) {
      const std::string message = error.what();
      CHECK(message.find("fp.pts") != std::string::npos);
      CHECK(message.find("layout fp") != std::string::npos);
      CHECK(message.find("ibug68") != std::string::npos);
    }
  }
}
