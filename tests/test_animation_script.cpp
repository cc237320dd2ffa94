// Animation scripts: the grammar, its errors, and the frames (linear for one event, smooth for
// overlapping ones); fapkit animate.
#include <cmath>
#include <string>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/expressions/animation_script.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

std::vector<FapFrame> frames_of(const std::string& text, double fps = 25, const std::string& file = "s.anim") {
  ScriptAnimator animator(parse_animation_script(text, file), builtin_expression_library(), default_to_fap(), fps);
  std::vector<FapFrame> frames;
  FapFrame frame;
  while (animator.next(frame)) frames.push_back(frame);
  CHECK(static_cast<long long>(frames.size()) == animator.frame_count());
  return frames;
}

const std::string issue_example =
    "# the example of the issue\n"
    "0.0 joy intensity 0.8 onset 0.4 hold 1.0 offset 0.6\n"
    "1.5 surprise intensity 0.5 onset 0.3 hold 0.5 offset 0.3   # overlaps the smile's offset\n";

}  // namespace

TEST_CASE("the grammar: start, expression or path, keyword values in any order, defaults from fdt2fap") {
  const AnimationScript script = parse_animation_script(
      issue_example + "\n   \t\n2 tables/wink.fdt hold 0.2 intensity 1.5\r\n3.5 anger\n", "s.anim");
  REQUIRE(script.events.size() == 4);
  CHECK(script.events[0].timing.intensity == 0.8);
  CHECK(script.events[0].timing.onset == 0.4);
  CHECK(script.events[1].start == 1.5);
  CHECK(script.events[1].end() == doctest::Approx(2.6));
  CHECK(script.events[2].is_path);
  CHECK(script.events[2].target == "tables/wink.fdt");
  CHECK(script.events[2].timing.hold == 0.2);
  CHECK(script.events[2].timing.onset == AnimationOptions{}.onset);
  CHECK(script.events[2].timing.intensity == 1.5);
  CHECK_FALSE(script.events[3].is_path);
  CHECK(to_string(script.events[3].where) == "s.anim:7:5");
  CHECK(script.duration() == doctest::Approx(3.5 + 2.0));
  // The issue's example: 2.6 s, 66 frames at 25 fps.
  CHECK(frames_of(issue_example).size() == 66);
}

TEST_CASE("one event is exactly fdt2fap's animation: linear in the envelope") {
  const Fdt& fear = builtin_expression_library().get("fear");
  const AnimationOptions options{.fps = 30, .onset = 0.3, .hold = 0.4, .offset = 0.5, .intensity = 0.7};
  const FapStream expected = animate_fdt(fear, default_to_fap(), options);
  const std::vector<FapFrame> frames = frames_of("0 fear intensity 0.7 onset 0.3 hold 0.4 offset 0.5\n", 30);
  REQUIRE(frames.size() == expected.frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) CHECK(frames[i] == expected.frames[i]);
  // Each value is round(weight x apex value), the weight the envelope x intensity.
  const FapFrame apex = default_to_fap().convert(fear);
  ScriptAnimator animator(parse_animation_script("0 fear intensity 0.7 onset 0.3 hold 0.4 offset 0.5\n", "s"),
                          builtin_expression_library(), default_to_fap(), 30);
  for (std::size_t i = 0; i < frames.size(); i += 3) {
    const double w = animator.weights(double(i) / 30).at(0);
    CHECK(w == doctest::Approx(envelope(options, double(i) / 30) * 0.7));
    CHECK(frames[i].value(31) == std::round(w * apex.value(31)) + 0.0);
  }
}

TEST_CASE("overlapping events blend smoothly: no step larger than the envelopes allow") {
  const std::string text = "0 joy onset 0.5 hold 0.5 offset 0.8\n0.9 surprise onset 0.3 hold 0.4 offset 0.6\n1.0 anger intensity 0.5\n";
  const std::vector<FapFrame> frames = frames_of(text);
  ScriptAnimator animator(parse_animation_script(text, "s"), builtin_expression_library(), default_to_fap(), 25);
  const std::vector<FapFrame> apexes{default_to_fap().convert(builtin_expression_library().get("joy")),
                                     default_to_fap().convert(builtin_expression_library().get("surprise")),
                                     default_to_fap().convert(builtin_expression_library().get("anger"))};
  double largest_step = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const auto before = animator.weights(double(i - 1) / 25), after = animator.weights(double(i) / 25);
    for (int fap : default_rig().representable_faps()) {
      // The value changes by the weights' changes times the tables' values, plus rounding.
      double allowed = 1;
      double exact = 0;
      for (std::size_t e = 0; e < apexes.size(); ++e) {
        allowed += std::abs(after[e] - before[e]) * std::abs(apexes[e].value(fap));
        exact += after[e] * apexes[e].value(fap);
      }
      const double step = std::abs(frames[i].value(fap) - frames[i - 1].value(fap));
      CHECK(step <= allowed);
      largest_step = std::max(largest_step, step);
      // And each frame is the rounded sum of the weighted tables (clamped where unidirectional).
      double expected = std::round(exact);
      if (!fap_info(fap).bidirectional && expected < 0) expected = 0;
      CHECK(frames[i].value(fap) == expected + 0.0);
    }
  }
  MESSAGE("largest step between frames: " << largest_step << " FAPU");
  CHECK(largest_step > 0);
  // Frames after every event has ended are neutral, with every FAP still set.
  const std::vector<FapFrame> tail = frames_of("0 joy hold 0.1 onset 0.1 offset 0.1\n0 anger onset 0 hold 1 offset 0 intensity 0\n");
  for (int fap : default_rig().representable_faps()) CHECK((tail.back().has(fap) && tail.back().value(fap) == 0));
}

TEST_CASE("malformed scripts: exit 1 with file:line:column, no output") {
  struct Case {
    std::string text, where, message;
  };
  const std::vector<Case> cases{
      {"x joy\n", ":1:1:", "the start time (seconds): \"x\" is not a number"},
      {"-1 joy\n", ":1:1:", "the start time (seconds): -1 is below 0"},
      {"0\n", ":1:2:", "expected an expression name or an FDT path after the start time"},
      {"0 joy\n0 jo+y\n", ":2:3:", "\"jo+y\" is neither an expression name"},
      {"0 joy speed 2\n", ":1:7:", "unknown keyword \"speed\" (expected intensity, onset, hold or offset)"},
      {"0 joy onset\n", ":1:12:", "expected a number after onset"},
      {"0 joy hold 1 hold 2\n", ":1:14:", "hold is given twice"},
      {"0 joy offset -0.5\n", ":1:14:", "offset: -0.5 is below 0"},
      {"0 joy intensity nan\n", ":1:17:", "intensity: \"nan\" is not a number"},
      {"# nothing\n\n", "s.anim:", "the script has no event"},
      {"0 joy\n1 pride\n", ":2:3:", "no expression \"pride\" in the library"},
      {"0 missing/table.fdt\n", ":1:3:", "cannot read the table: "},
      {"0 joy hold 1e9\n", "s.anim:", "longer than 10^8 frames"},
  };
  const TempDir dir;
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const fs::path script = dir / "s.anim", out = dir / "out.fap";
    write_text(script, c.text);
    const auto result = run_fapkit({"animate", script.string(), "-o", out.string()});
    CHECK(result.exit_code == 1);
    CHECK(result.err.find(c.where) != std::string::npos);
    CHECK(result.err.find(c.message) != std::string::npos);
    CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
  }
  CHECK(run_fapkit({"animate", (dir / "s.anim").string()}).exit_code == 2);  // -o is required
}

TEST_CASE("fapkit animate: a strictly valid stream, FDT paths are relative to the script") {
  const TempDir dir;
  fs::create_directories(dir / "tables");
  Fdt wink;
  wink.region(4).b[5] = -0.08;  // the right upper lid down
  write_fdt(wink, (dir / "tables" / "wink.fdt").string());
  write_text(dir / "show.anim", issue_example + "2.2 tables/wink.fdt onset 0.1 hold 0.1 offset 0.1\n");
  const auto result = run_fapkit({"animate", (dir / "show.anim").string(), "-o", (dir / "show.fap").string(), "--fps", "30"});
  REQUIRE(result.exit_code == 0);
  const FapStream stream = read_fap_file((dir / "show.fap").string());
  CHECK(stream.header.name == "show");
  CHECK(stream.header.fps == 30);
  CHECK(stream.frames.size() == 79);  // 2.6 s at 30 fps
  CHECK(run_fapkit({"validate", "--strict", (dir / "show.fap").string()}).exit_code == 0);
  // The wink closes the right upper lid (close_t_r_eyelid, FAP 20) at 2.4 s, frame 72.
  CHECK(stream.frames[72].value(20) > stream.frames[64].value(20) + 50);
}
