// fapkit track2fdt as one operation (operations/track_table.hpp): the table of the library's
// track_to_fdt on the request's reading, named after the track or as asked, the neutral's two
// sources refused together, every frame's tables as the sequence writer takes them.
#include <doctest/doctest.h>

#include "fapkit/core/error.hpp"
#include "fapkit/model/fdt_sequence.hpp"
#include "fapkit/operations/track_table.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

TEST_CASE("track table: the library's table of the chosen frame, named after the track or as asked") {
  const std::string track = (source_dir() / "samples/smile-track.csv").string();
  TrackTableRequest request;
  const TrackFdt table = track_table(track, request);
  CHECK(table.fdt.table.expression == "smile-track");
  CHECK(table.track.frames == 121);
  TrackFdtOptions direct;
  const TrackFdt library = track_to_fdt(track, direct);
  for (int region = 1; region <= region_count; ++region)
    CHECK(table.fdt.table.region(region).parameters() == library.fdt.table.region(region).parameters());
  CHECK(table.chosen.index == library.chosen.index);

  request.expression = "grin";
  request.choice = FrameChoice::index;
  request.index = 7;
  request.source.neutral_frame = 2;
  const TrackFdt seventh = track_table(track, request);
  CHECK(seventh.fdt.table.expression == "grin");
  CHECK(seventh.chosen.index == 7);
  CHECK(seventh.track.neutral.index == 2);

  request.source.neutral_file = (source_dir() / "tests/data/landmarks/default68.pts").string();
  CHECK_THROWS_WITH_AS(track_table(track, request), doctest::Contains("not both"), InvalidRequest);
  request.source.neutral_frame.reset();
  CHECK(track_table(track, request).track.neutral.file == *request.source.neutral_file);
}

TEST_CASE("track tables: every frame's table, the track's warnings to the sink") {
  const std::string track = (source_dir() / "samples/smile-track.csv").string();
  const TempDir dir;
  const std::string out = (dir / "all.csv").string();
  TrackTableRequest request;
  request.landmarks.read.min_confidence = 0.99;  // above every row: none left
  std::vector<Warning> seen;
  {
    FdtSequenceWriter writer(out, {FdtSequenceFormat::csv, std::nullopt});
    CHECK_THROWS_AS(track_tables(track, writer, request, [&](const Warning& w) { seen.push_back(w); }), ParseError);
  }
  request.landmarks.read.min_confidence = 0.7;
  FdtSequenceWriter writer(out, {FdtSequenceFormat::csv, std::nullopt});
  const TrackInfo info = track_tables(track, writer, request);
  writer.finish();
  CHECK(info.frames == 121);
  CHECK(lines_of(read_text(out)).size() == 1 + 121 * 16);
}
