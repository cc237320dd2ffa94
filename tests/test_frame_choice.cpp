// Frame choice while reading: the apex and the plateau found in one streaming pass, in
// bounded memory, and the same as choosing over the whole stream in memory.
#include <algorithm>
#include <sstream>

#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "support.hpp"

using namespace fapkit;

namespace {

const FapToFdtConverter& converter() {
  static const FapToFdtConverter instance(default_rig());
  return instance;
}

// The plateau as defined, over the whole stream at once: the reference the bounded finder
// must agree with.
Plateau whole_stream_plateau(const FapStream& stream, double fraction) {
  std::vector<double> sizes;
  for (const FapFrame& frame : stream.frames) sizes.push_back(converter().displacement(frame));
  const auto apex = std::size_t(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  Plateau plateau{apex, apex, apex, {}, false};
  while (plateau.first > 0 && sizes[plateau.first - 1] >= fraction * sizes[apex]) --plateau.first;
  while (plateau.last + 1 < sizes.size() && sizes[plateau.last + 1] >= fraction * sizes[apex]) ++plateau.last;
  plateau.median.number = stream.frames[apex].number;
  for (int fap = 3; fap <= fap_count; ++fap) {
    std::vector<double> values;
    for (std::size_t k = plateau.first; k <= plateau.last; ++k)
      if (stream.frames[k].has(fap)) values.push_back(stream.frames[k].value(fap));
    if (values.empty()) continue;
    std::sort(values.begin(), values.end());
    const std::size_t middle = values.size() / 2;
    plateau.median.set(fap, values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]));
  }
  return plateau;
}

// A stream whose in-plane motion follows `size` (FAP 59, the left lip corner, plus a speech track).
FapStream shaped_stream(const std::vector<double>& size) {
  FapStream stream;
  for (std::size_t k = 0; k < size.size(); ++k) {
    FapFrame frame;
    frame.number = static_cast<long long>(k);
    frame.set(59, size[k]);
    frame.set(51, double(k % 7));
    stream.frames.push_back(frame);
  }
  return stream;
}

void check_same(const Plateau& got, const Plateau& expected) {
  CHECK(got.apex == expected.apex);
  CHECK(got.first == expected.first);
  CHECK(got.last == expected.last);
  CHECK(got.median == expected.median);
}

}  // namespace

TEST_CASE("the plateau of one pass is the plateau of the whole stream") {
  std::vector<double> size(3000, 5);
  for (std::size_t k = 400; k < 470; ++k) size[k] = 80 + double(k % 5);  // a first, lower peak
  for (std::size_t k = 2000; k < 2100; ++k) size[k] = 100 + double(k % 3);  // the apex, later
  const FapStream stream = shaped_stream(size);
  const Plateau expected = whole_stream_plateau(stream, 0.8);
  REQUIRE(expected.first == 2000);
  REQUIRE(expected.last == 2099);
  for (std::size_t half_window : {std::size_t(100), std::size_t(150), std::size_t(1500), std::size_t(5000)}) {
    CAPTURE(half_window);
    const Plateau got = *choose_frame(stream, converter(), FrameChoice::plateau, 0, {0.8, half_window}).plateau;
    check_same(got, expected);
    CHECK_FALSE(got.cut);
  }
}

TEST_CASE("a run longer than the window is cut there, and says so") {
  std::vector<double> size(1000, 100);
  size[600] = 120;
  const FapStream stream = shaped_stream(size);
  const Plateau got = *choose_frame(stream, converter(), FrameChoice::plateau, 0, {0.8, 50}).plateau;
  CHECK(got.apex == 600);
  CHECK(got.first == 550);
  CHECK(got.last == 650);
  CHECK(got.cut);
  const Plateau whole = *choose_frame(stream, converter(), FrameChoice::plateau, 0, {0.8, 1000}).plateau;
  CHECK(whole.first == 0);
  CHECK(whole.last == 999);
  CHECK_FALSE(whole.cut);
}

TEST_CASE("apex, plateau and index: streamed from a reader as chosen in memory, on every corpus stream") {
  std::size_t streams = 0;
  for (const auto& path : test::corpus_files(".fap")) {
    CAPTURE(path.string());
    const FapStream stream = read_fap_file(path.string());
    if (stream.frames.empty()) continue;
    for (FrameChoice choice : {FrameChoice::apex, FrameChoice::plateau, FrameChoice::index}) {
      FapReader reader(path.string());
      const std::size_t index = stream.frames.size() / 2;
      const ChosenFrame streamed = choose_frame(reader, converter(), choice, index);
      const ChosenFrame held = choose_frame(stream, converter(), choice, index);
      CHECK(streamed.frame == held.frame);
      CHECK(streamed.index == held.index);
      CHECK(streamed.stream_frames == stream.frames.size());
    }
    check_same(*choose_frame(stream, converter(), FrameChoice::plateau).plateau, whole_stream_plateau(stream, 0.8));
    ++streams;
  }
  CHECK(streams > 150);
}

TEST_CASE("an empty stream or an index past the end is an error that names the stream") {
  FapStream empty;
  empty.header.name = "empty.fap";
  for (FrameChoice choice : {FrameChoice::apex, FrameChoice::plateau, FrameChoice::index})
    CHECK_THROWS_WITH_AS(choose_frame(empty, converter(), choice), doctest::Contains("no frames"), InvalidArgument);
  const FapStream three = shaped_stream({1, 2, 3});
  CHECK_THROWS_WITH_AS(choose_frame(three, converter(), FrameChoice::index, 3), doctest::Contains("frame 3 is past the last frame (2)"),
                       InvalidArgument);
  CHECK(choose_frame(three, converter(), FrameChoice::index, 2).frame.value(59) == 3);
  CHECK(choose_frame(three, converter(), FrameChoice::apex).index == 2);
}

TEST_CASE("fap2fdt --plateau reads standard input in one pass") {
  test::TempDir dir;
  std::vector<double> size(200, 0);
  for (std::size_t k = 80; k < 120; ++k) size[k] = 90;
  const std::string fap = (dir / "peak.fap").string();
  write_fap_file(fap, shaped_stream(size));
  const std::string from_file = (dir / "file.fdt").string(), from_stdin = (dir / "stdin.fdt").string();
  REQUIRE(test::run_fapkit({"fap2fdt", fap, "--plateau", "-q", "-o", from_file}).exit_code == 0);
  const int code = std::system(("cat '" + fap + "' | '" FAPKIT_BIN "' fap2fdt - --plateau -q --expression peak -o '" +
                                from_stdin + "'").c_str());
  REQUIRE(code == 0);
  CHECK(read_fdt(from_stdin).regions == read_fdt(from_file).regions);
}
