// `fapkit classify` as one operation (operations/classify_inputs.hpp; its landmark options,
// operations/landmark_request.hpp): each input's kind told once, the classifier chosen once, and
// the report lines the command prints. python/tests/test_parity.py runs the same cases through
// the command and the Python module.
#include <string>

#include "fapkit/core/error.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/operations/classify_inputs.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

TEST_CASE("classify_inputs tells a table from a stream and names the smile joy") {
  ClassifyRequest request;
  request.inputs = {smile_table_path(), wave_stream_path()};
  const std::vector<ClassifiedInput> rows = classify_inputs(request, default_rig());
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].part == ClassifiedInput::Part::table);
  CHECK(rows[0].result.verdict() == "joy");
  CHECK(rows[0].what == "table, fitted on all points");
  CHECK(rows[1].part == ClassifiedInput::Part::plateau);
  REQUIRE(rows[1].plateau);
  CHECK((*rows[1].plateau)[0] <= (*rows[1].plateau)[1]);
  CHECK(classification_report(rows[0], request.classify_options()).starts_with(smile_table_path() + ": joy; table"));
}

TEST_CASE("classify_inputs classifies the pairs first, each against its own neutral") {
  ClassifyRequest request;
  request.inputs = {smile_table_path()};
  request.pairs = {{landmark_data_path("default68.pts"), landmark_data_path("smile68.pts")}};
  const std::vector<ClassifiedInput> rows = classify_inputs(request, default_rig());
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].part == ClassifiedInput::Part::pair);
  CHECK(rows[0].input == landmark_data_path("smile68.pts"));
  CHECK(rows[0].result.verdict() == "joy");
  CHECK(rows[1].part == ClassifiedInput::Part::table);
}

TEST_CASE("classify_inputs by action units names the smile joy through the same report") {
  ClassifyRequest request;
  request.inputs = {smile_table_path()};
  request.by = ClassifyBy::aus;
  const std::vector<ClassifiedInput> rows = classify_inputs(request, default_rig());
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].result.verdict() == "joy");
  const std::string row = classification_csv_row(rows[0]);
  CHECK(row.starts_with(smile_table_path() + ",joy,"));
}

TEST_CASE("classify_inputs segments a stream with --all and refuses a segment of no frames") {
  ClassifyRequest request;
  request.inputs = {wave_stream_path()};
  request.all = true;
  const std::vector<ClassifiedInput> rows = classify_inputs(request, default_rig());
  REQUIRE_FALSE(rows.empty());
  for (const ClassifiedInput& row : rows)
    CHECK((row.part == ClassifiedInput::Part::segment || row.part == ClassifiedInput::Part::no_segment));
  request.min_frames = 0;
  CHECK_THROWS_AS(classify_inputs(request, default_rig()), InvalidArgument);
}

TEST_CASE("classify_inputs refuses what does not go together as a request, before any work") {
  ClassifyRequest landmarks_as_input;
  landmarks_as_input.inputs = {(source_dir() / "samples" / "face.pts").string()};
  CHECK_THROWS_WITH_AS(classify_inputs(landmarks_as_input, default_rig()),
                       doctest::Contains("classify takes landmarks as pairs, --pair NEUTRAL"), InvalidRequest);
  ClassifyRequest aus_with_library;
  aus_with_library.inputs = {smile_table_path()};
  aus_with_library.by = ClassifyBy::aus;
  aus_with_library.library = (source_dir() / "specs").string();
  CHECK_THROWS_AS(classify_inputs(aus_with_library, default_rig()), InvalidRequest);
  ClassifyRequest both;
  both.inputs = {smile_table_path()};
  both.library = both.model = (source_dir() / "specs").string();
  CHECK_THROWS_AS(classify_inputs(both, default_rig()), InvalidRequest);
  ClassifyRequest no_threshold;
  no_threshold.inputs = {smile_table_path()};
  no_threshold.threshold = 0;
  CHECK_THROWS_AS(classify_inputs(no_threshold, default_rig()), InvalidArgument);
}

TEST_CASE("a CSV row quotes an input name that holds a comma or a quote") {
  ClassifiedInput row;
  row.input = "a,\"b\".fdt";
  row.result.ranking = {{"joy", 0.1, 0.5, 3}, {"fear", 0.4, 0.2, 3}};
  CHECK(classification_csv_row(row) == "\"a,\"\"b\"\".fdt\",joy,0.1000,0.500,fear,0.4000\n");
}

TEST_CASE("a landmark request sets the face tracker for images and keeps its reader options") {
  LandmarkRequest request;
  request.layout = "ibug68";
  request.read.min_confidence = 0.3;
  const LandmarkInput input = request.input(default_regions(), {});
  CHECK(input.layout == std::optional<std::string>("ibug68"));
  CHECK(input.read.min_confidence == 0.3);
  CHECK(static_cast<bool>(input.read.detector));
}
