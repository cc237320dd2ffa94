// `fapkit aus` as one operation (operations/estimate_aus.hpp): each input's kind told once, its
// frames chosen once, the rows handed on as they are made and the report the command prints.
// python/tests/test_parity.py runs the same cases through the command and the Python module.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/pts_writer.hpp"
#include "fapkit/operations/estimate_aus.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

std::vector<AuRow> rows_of(const AusRequest& request, std::vector<Warning>* warnings = nullptr) {
  std::vector<AuRow> rows;
  estimate_aus_inputs(request, default_rig(), [&](const AuRow& row) { rows.push_back(row); },
                      [&](const Warning& warning) { if (warnings) warnings->push_back(warning); });
  return rows;
}

double intensity_of(const AuRow& row, const std::string& code) {
  const std::vector<std::string> codes = library_action_unit_codes();
  for (std::size_t i = 0; i < codes.size(); ++i)
    if (codes[i] == code) return row.estimate.both.intensity[i];
  FAIL("no unit " << code);
  return 0;
}

}  // namespace

TEST_CASE("the estimator's units are the library's codes in order") {
  const ActionUnitEstimator estimator(builtin_action_unit_library(), default_rig());
  CHECK(estimator.units() == library_action_unit_codes());
}

TEST_CASE("estimate_aus_inputs shows the lip corner puller in the smile, a table and a pair alike") {
  AusRequest request;
  request.inputs = {smile_table_path()};
  request.pairs = {{landmark_data_path("default68.pts"), landmark_data_path("smile68.pts")}};
  const std::vector<AuRow> rows = rows_of(request);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].input == landmark_data_path("smile68.pts"));  // the pairs first
  CHECK(rows[0].frame.empty());
  CHECK(rows[1].what == "table, fitted on all points");
  for (const AuRow& row : rows) CHECK(intensity_of(row, "AU12") > 0.3);
  const std::string report = au_report(rows[1], library_action_unit_codes(), AuScale::unit);
  CHECK(report.starts_with(smile_table_path() + ": table, fitted on all points\n"));
  CHECK(report.find("AU12") != std::string::npos);
  CHECK(au_report(rows[1], library_action_unit_codes(), AuScale::facs).find("  AU12 ") != std::string::npos);
}

TEST_CASE("estimate_aus_inputs reads a pair's sets with the pupils asked for") {
  // The built-in face's 68 landmarks turned by 0.15 rad in the picture and 1.2 times nearer: the
  // same face. Its own pupils and aligned ones see no unit; the neutral's pupils (for sets in one
  // frame) read the turn as motion. The option was once taken and not used.
  const TempDir dir;
  std::istringstream in(read_text(landmark_data_path("default68.pts")));
  std::vector<std::optional<Vec2>> turned;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.starts_with("{")) inside = true;
    else if (line.starts_with("}")) inside = false;
    else if (inside) {
      std::istringstream xy(line);
      double x = 0, y = 0;
      xy >> x >> y;
      turned.emplace_back(Vec2{1.2 * (std::cos(0.15) * x - std::sin(0.15) * y) + 30, 1.2 * (std::sin(0.15) * x + std::cos(0.15) * y) - 10});
    }
  }
  REQUIRE(turned.size() == 68);
  write_text(dir / "turned.pts", format_pts(turned));
  const auto largest = [&](std::optional<PupilSource> pupils) {
    AusRequest request;
    request.pairs = {{landmark_data_path("default68.pts"), (dir / "turned.pts").string()}};
    request.landmarks.fit.pupils = pupils;
    const std::vector<AuRow> rows = rows_of(request);
    REQUIRE(rows.size() == 1);
    double most = 0;
    for (const double value : rows[0].estimate.both.intensity) most = std::max(most, value);
    return most;
  };
  CHECK(largest(std::nullopt) < 0.01);
  CHECK(largest(PupilSource::own) < 0.01);
  CHECK(largest(PupilSource::aligned) < 0.01);
  CHECK(largest(PupilSource::neutral) > 0.2);
}

TEST_CASE("estimate_aus_inputs gives a stream's plateau once, or every frame") {
  AusRequest request;
  request.inputs = {wave_stream_path()};
  CHECK(rows_of(request).size() == 1);
  request.all = true;
  const std::vector<AuRow> every = rows_of(request);
  CHECK(every.size() > 1);
  CHECK(every.front().what == "frame " + every.front().frame);
}

TEST_CASE("estimate_aus_inputs refuses every frame of a pair and a picture, before any work") {
  AusRequest pair_frames;
  pair_frames.all = true;
  pair_frames.pairs = {{landmark_data_path("default68.pts"), landmark_data_path("smile68.pts")}};
  CHECK_THROWS_AS(rows_of(pair_frames), InvalidRequest);
  AusRequest picture;
  picture.inputs = {smile_table_path(), (source_dir() / "samples" / "face.png").string()};
  std::size_t seen = 0;
  CHECK_THROWS_AS(estimate_aus_inputs(picture, default_rig(), [&](const AuRow&) { ++seen; }), Error);
  CHECK(seen == 0);
}
