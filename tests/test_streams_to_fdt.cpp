// `fapkit fap2fdt` as one operation (operations/streams_to_fdt.hpp): one stream's frame, the mean
// of several, the table's name, and a failing stream that leaves no table and stops no other.
// python/tests/test_parity.py runs the same cases through the command and the Python module.
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/model/expression_name.hpp"
#include "fapkit/operations/streams_to_fdt.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

TEST_CASE("streams_to_fdt: one stream's apex, named after its file, as the converter fits it") {
  StreamsToFdtRequest request;
  request.inputs = {wave_stream_path()};
  const StreamsToFdtResult result = streams_to_fdt(default_rig(), request);
  REQUIRE(result.table);
  CHECK(result.failed == 0);
  CHECK(result.table->expression == "wave");
  REQUIRE(result.fits.size() == 1);
  const FapToFdtConverter converter(default_rig(), request.convert);
  CHECK(result.table->regions == converter.convert(result.fits.front().chosen.frame).table.regions);
  CHECK(result.fits.front().fdt.report.size() == region_count);
  request.choice = FrameChoice::index;
  request.index = 3;
  request.expression = "hello";
  const StreamsToFdtResult third = streams_to_fdt(default_rig(), request);
  CHECK(third.fits.front().chosen.index == 3);
  CHECK(third.table->expression == "hello");
  CHECK(third.table->regions != result.table->regions);
}

TEST_CASE("streams_to_fdt: a folder's streams give their mean, each reported in input order") {
  TempDir folder;
  write_text(folder / "b.fap", read_text(wave_stream_path()));
  write_text(folder / "a.fap", read_text(wave_stream_path()));
  StreamsToFdtRequest request;
  request.inputs = {folder.path().string()};
  request.jobs = 2;
  std::vector<std::string> completed;
  const StreamsToFdtResult result =
      streams_to_fdt(default_rig(), request, {.completed = [&](const StreamFit& fit) { completed.push_back(fit.input); }, .progress = {}});
  CHECK(completed == std::vector<std::string>{(folder / "a.fap").string(), (folder / "b.fap").string()});
  REQUIRE(result.table);
  CHECK(result.table->subjects == 2);
  // Named after the folder given, not after its first stream.
  CHECK(result.table->expression == expression_from_file(folder.path().string()));
  // Two copies of one stream: their mean is that stream's table, with no spread.
  StreamsToFdtRequest one;
  one.inputs = {wave_stream_path()};
  const Fdt single = *streams_to_fdt(default_rig(), one).table;
  for (std::size_t r = 0; r < region_count; ++r)
    for (std::size_t k = 0; k < 6; ++k) CHECK(result.table->regions[r].a[k] == doctest::Approx(single.regions[r].a[k]));
  REQUIRE(result.table->std_dev);
  for (const FdtParameters& spread : *result.table->std_dev)
    for (double value : spread) CHECK(value == doctest::Approx(0));
}

TEST_CASE("streams_to_fdt: a failing stream leaves no table, the others are still fitted") {
  TempDir folder;
  write_text(folder / "broken.fap", "2.1\n");
  StreamsToFdtRequest request;
  request.inputs = {wave_stream_path(), (folder / "broken.fap").string()};
  const StreamsToFdtResult result = streams_to_fdt(default_rig(), request);
  CHECK(result.failed == 1);
  CHECK_FALSE(result.table);
  REQUIRE(result.fits.size() == 2);
  CHECK_FALSE(result.fits[0].error);
  CHECK(result.fits[0].fdt.report.size() == region_count);
  CHECK(result.fits[1].error);
  CHECK_THROWS_AS(std::rethrow_exception(result.fits[1].error), ParseError);
  // A frame past the end fails that stream; a folder without streams is refused outright.
  request.inputs = {wave_stream_path()};
  request.choice = FrameChoice::index;
  request.index = 100000;
  CHECK(streams_to_fdt(default_rig(), request).failed == 1);
  TempDir empty;
  request.inputs = {empty.path().string()};
  CHECK_THROWS_AS(streams_to_fdt(default_rig(), request), InvalidArgument);
}
