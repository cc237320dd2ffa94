#include <cmath>

#include "fap_text.hpp"
#include "fapkit/streams/fap_compare.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_resample.hpp"
#include "fapkit/streams/fap_summary.hpp"
#include "fapkit/streams/fap_timing.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

TEST_CASE("resample: linear interpolation of low-level FAPs, events held") {
  FapStream s = read_fap_text("2.1 x 10 3\n" + mask_line({1, 3}) + "\n0 4 0\n" + mask_line({3, 4}) + "\n1 100 50\n" +
                                  mask_line({3}) + "\n2 200\n",
                              "s");
  FapStream r = resample(s, 20);
  CHECK(r.header.fps == 20);
  REQUIRE(r.frames.size() == 5);  // t = 0, 0.05, ..., 0.2
  CHECK(r.frames[1].number == 1);
  CHECK(r.frames[1].value(3) == 50);
  CHECK(r.frames[3].value(3) == 150);
  CHECK(r.frames[4].value(3) == 200);
  CHECK_FALSE(r.frames[1].has(4));  // FAP 4 is set from t = 0.1 on
  CHECK(r.frames[2].value(4) == 50);
  CHECK(r.frames[3].value(4) == 50);  // held in the frame that leaves it out
  CHECK(r.frames[1].has(1));
  CHECK(r.frames[1].value(1) == 4);
  CHECK_FALSE(r.frames[2].has(1));
  CHECK_THROWS_AS(resample(s, 0), InvalidArgument);
  CHECK_THROWS_AS(resample(s, -5), InvalidArgument);
}

TEST_CASE("resample millisecond streams by their timestamps") {
  FapStream s = read_fap_text(mask_line({3}) + "\n1000 0\n" + mask_line({3}) + "\n1040 40\n", "ms");
  REQUIRE(s.dialect.millisecond_frames);
  CHECK(time_base(s).seconds(1040) == doctest::Approx(0.04));
  FapStream r = resample(s, 50);
  REQUIRE(r.frames.size() == 3);
  CHECK(r.frames[1].value(3) == 20);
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

TEST_CASE("compare: per-FAP RMS and max over common frames, worst frames first") {
  FapStream a = read_fap_text(mask_line({3, 4}) + "\n0 10 0\n" + mask_line({3, 4}) + "\n1 10 0\n" + mask_line({3}) +
                                  "\n2 10\n",
                              "a");
  FapStream b = read_fap_text(mask_line({3, 4}) + "\n1 13 0\n" + mask_line({3, 4}) + "\n2 10 4\n" + mask_line({3}) +
                                  "\n3 0\n",
                              "b");
  FapComparison c = compare_fap_streams(a, b);
  CHECK(c.common_frames == 2);
  REQUIRE(c.faps.size() == 2);
  CHECK(c.faps[0].fap == 3);
  CHECK(c.faps[0].max == 3);
  CHECK(c.faps[0].worst_frame == 1);
  CHECK(c.faps[0].rms == doctest::Approx(std::sqrt(9.0 / 2)));
  CHECK(c.faps[1].max == 4);  // a holds 0 for FAP 4 in frame 2
  CHECK(c.max_difference == 4);
  REQUIRE(c.worst_frames.size() == 2);
  CHECK(c.worst_frames[0].number == 2);
  CHECK(c.worst_frames[0].fap == 4);
  CHECK_FALSE(c.within(3.5));
  CHECK(c.within(4));
  CHECK(compare_fap_streams(a, a).within(0));
}
