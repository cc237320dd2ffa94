// fapkit/streams/fap_resample.hpp: a stream at another frame rate, whole or a frame at a time.
#include "fap_text.hpp"
#include "fapkit/streams/fap_frame_store.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_resample.hpp"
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

TEST_CASE("the resampler: frames in, frames out as their time passes, nothing after finish") {
  std::vector<FapFrame> out;
  Resampler resampler(10, false, 20, [&](const FapFrame& frame) { out.push_back(frame); });
  FapFrame a, b;
  a.number = 0, a.set(3, 0);
  b.number = 1, b.set(3, 100);
  resampler.add(a);
  CHECK(out.empty());  // its time is known only when the next frame comes, or at the end
  resampler.add(b);
  REQUIRE(out.size() == 2);  // 0 s and 0.05 s lie before the second frame (0.1 s)
  CHECK(out[1].value(3) == 50);
  resampler.finish();
  REQUIRE(out.size() == 3);
  CHECK(out[2].value(3) == 100);
  CHECK_THROWS_AS(resampler.add(a), InvalidArgument);
  CHECK_THROWS_AS(Resampler(10, false, 0, [](const FapFrame&) {}), InvalidArgument);
}
