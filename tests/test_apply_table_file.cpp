// fdt apply as one operation (operations/apply_table_file.hpp): the set moved as apply_fdt moves
// it, written back in the format read, a name of another format refused before anything is
// written, the set read as the file holds it.
#include <doctest/doctest.h>

#include "fapkit/core/error.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/landmarks/landmark_writer.hpp"
#include "fapkit/operations/apply_table_file.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

TEST_CASE("apply table file: apply_fdt's set, written in the format read") {
  const Fdt table = read_fdt(smile_table_path());
  const std::string points = landmark_data_path("default68.pts");
  ApplyTableRequest request;
  request.intensity = 0.5;
  const AppliedTable applied = apply_table_to_landmarks(table, points, request);
  CHECK(applied.set.format == LandmarkFormat::pts);
  const LandmarkFileSet set = read_landmark_set(points, {});
  const LandmarkFrame direct = apply_fdt(table, set.frame, set.layout, 0.5);
  REQUIRE(applied.moved.points.size() == direct.points.size());
  for (std::size_t i = 0; i < direct.points.size(); ++i) {
    REQUIRE(applied.moved.points[i]);
    CHECK(applied.moved.points[i]->x == direct.points[i]->x);
    CHECK(applied.moved.points[i]->y == direct.points[i]->y);
  }

  const TempDir dir;
  apply_table_file(table, points, (dir / "out.pts").string(), request);
  CHECK(read_text(dir / "out.pts") == format_landmarks(direct, LandmarkFormat::pts));
  CHECK_THROWS_WITH_AS(apply_table_file(table, points, (dir / "out.png").string(), request),
                       doctest::Contains("landmark format it read (pts)"), InvalidArgument);
  CHECK_FALSE(fs::exists(dir / "out.png"));
  CHECK_THROWS_AS(apply_table_file(table, points, (dir / "no-folder" / "out.pts").string(), request), InvalidArgument);
  request.intensity = -1;
  CHECK_THROWS_AS(apply_table_file(table, points, (dir / "back.pts").string(), request), InvalidArgument);
  CHECK_FALSE(fs::exists(dir / "back.pts"));
}
