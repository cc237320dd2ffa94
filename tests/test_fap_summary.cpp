// fapkit/streams/fap_summary.hpp: frames, duration and per-FAP ranges, built a frame at a time.
#include "fap_text.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_summary.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

TEST_CASE("summary: viseme and expression records are counted apart from the low-level FAPs") {
  FapStream s = read_fap_text(mask_line({1, 2, 3}) + "\n0 3 7 40 1 1 63 4 20 0 1 250\n" + mask_line({3}) + "\n1 -8\n",
                              "r");
  const FapSummary sum = summarize(s);
  CHECK(sum.frames == 2);
  CHECK(sum.viseme_records == 1);
  CHECK(sum.expression_records == 1);
  REQUIRE(sum.faps.size() == 1);  // FAPs 1 and 2 as records have no single value
  CHECK(sum.faps[0].fap == 3);
  CHECK(sum.faps[0].min == -8);
  CHECK(sum.faps[0].max == 250);
  CHECK(sum.first_number == 0);
  CHECK(sum.last_number == 1);
}

TEST_CASE("summary of a stream without frames: nothing set, no frame numbers") {
  const FapSummary sum = summarize(FapStream{});
  CHECK(sum.frames == 0);
  CHECK(sum.faps.empty());
  CHECK_FALSE(sum.first_number);
  CHECK(sum.duration_seconds == 0);
}

TEST_CASE("summary: frames, duration, per-FAP min and max") {
  FapStream s = read_fap_text("2.1 x 25 3\n" + mask_line({3}) + "\n0 -4\n" + mask_line({3, 5}) + "\n1 9 2\n" +
                                  mask_line({}) + "\n2\n",
                              "s");
  FapSummary sum = summarize(s);
  CHECK(sum.frames == 3);
  CHECK(sum.duration_seconds == doctest::Approx(0.12));
  REQUIRE(sum.faps.size() == 2);
  CHECK(sum.faps[0].fap == 3);
  CHECK(sum.faps[0].frames == 2);
  CHECK(sum.faps[0].min == -4);
  CHECK(sum.faps[0].max == 9);
  CHECK(sum.faps[1].fap == 5);
}
