// fapkit/streams/fap_frame_store.hpp: every frame of a stream held compactly and given back exactly.
#include "fap_text.hpp"
#include "fapkit/streams/fap_frame_store.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_resample.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

TEST_CASE("the compact store gives back every corpus frame exactly, resampling from it, or from the reader, is the same") {
  FAPKIT_REQUIRE_CORPUS();
  for (const auto& path : fapkit::test::corpus_files(".fap")) {
    INFO(path.string());
    const FapStream stream = read_fap_file(path.string());
    const StoredFapStream stored = read_fap_store(path.string());
    REQUIRE(stored.frames.size() == stream.frames.size());
    for (std::size_t i = 0; i < stream.frames.size(); ++i) CHECK(stored.frames[i] == stream.frames[i]);
    CHECK(stored.dialect.millisecond_frames == stream.dialect.millisecond_frames);
    CHECK(millisecond_frames_of(path.string()) == stream.dialect.millisecond_frames);
    for (double fps : {10.0, 50.0}) {
      const std::vector<FapFrame> whole = resample(stream, fps).frames;
      std::vector<FapFrame> streamed;
      resample(stored, fps, [&](const FapFrame& frame) { streamed.push_back(frame); });
      CHECK(streamed == whole);
      // A frame at a time from the reader, as fapkit convert --fps reads a file.
      std::vector<FapFrame> read;
      FapHeader header;
      resample_file(
          path.string(), fps, {}, [&](const FapHeader& h) { header = h; },
          [&](const FapFrame& frame) { read.push_back(frame); });
      CHECK(read == whole);
      CHECK(header.fps == fps);
    }
  }
}

TEST_CASE("the compact store keeps decimals, records and empty frames") {
  FapStream s = read_fap_text(mask_line({1, 2, 3}) + "\n0 3 7 40 1 1 63 4 20 0 1 250\n" + mask_line({3, 4}) +
                                  "\n1 12.5 -3\n" + mask_line({}) + "\n2\n",
                              "r");
  FapFrameStore store;
  for (const FapFrame& frame : s.frames) store.push_back(frame);
  REQUIRE(store.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) CHECK(store[i] == s.frames[i]);
  CHECK(store[1].value(3) == 12.5);
  CHECK(store[0].viseme == Viseme{3, 7, 40, 1});
  CHECK_FALSE(store[1].viseme);
}
