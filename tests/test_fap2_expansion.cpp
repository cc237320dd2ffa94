// FAP 2 (expression) expansion: the library's tables at the record's intensities, combined with
// the frame's own FAPs; fapkit expand.
#include <cmath>
#include <string>

#include "fap_text.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/expressions/fap2_expansion.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

FapFrame apex(std::string_view name) { return default_to_fap().convert(builtin_expression_library().get(name)); }

FapFrame with_expression(Expression record) {
  FapFrame frame;
  frame.set(2, 0);
  frame.expression = record;
  return frame;
}

// A stream of one frame: FAP 2 as written in `fap2`, and open_jaw 30.
std::string stream_text(const std::string& fap2) {
  return "2.1 e 25 1\n" + mask_line({2, 3}) + "\n0 " + fap2 + " 30\n";
}

}  // namespace

TEST_CASE("FAP 2 gives the library table at intensity / 63 on the built-in face, and FAP 2 is dropped") {
  const Fap2Expander expander(builtin_expression_library(), default_to_fap());
  const FapFrame out = expander.expand(with_expression({.select1 = 1, .intensity1 = 40}), {"x.fap", 3});
  CHECK_FALSE(out.has(2));
  CHECK_FALSE(out.expression.has_value());
  const FapFrame joy = apex("joy");
  int compared = 0;
  for (int fap : default_rig().representable_faps()) {
    CAPTURE(fap);
    REQUIRE(out.has(fap));
    double expected = std::round(40.0 / 63.0 * joy.value(fap));
    if (!fap_info(fap).bidirectional && expected < 0) expected = 0;
    CHECK(out.value(fap) == expected + 0.0);
    ++compared;
  }
  CHECK(compared == 43);
  CHECK(out.value(59) == std::round(40.0 / 63.0 * joy.value(59)));
  CHECK(out.value(59) > 100);  // the corners rise

  // One value: that expression at full intensity.
  FapFrame single;
  single.set(2, 6);
  const FapFrame surprise = expander.expand(single, {"x.fap", 3});
  for (int fap : default_rig().representable_faps()) {
    double expected = std::round(apex("surprise").value(fap));
    if (!fap_info(fap).bidirectional && expected < 0) expected = 0;
    CHECK(surprise.value(fap) == expected + 0.0);
  }

  // Two expressions add, each at its own intensity; neutral (select 0) adds nothing and still
  // sets every FAP, at 0.
  const FapFrame both = expander.expand(with_expression({.select1 = 1, .intensity1 = 63, .select2 = 6, .intensity2 = 21}), {});
  for (int fap : default_rig().representable_faps()) {
    double expected = std::round(apex("joy").value(fap) + apex("surprise").value(fap) / 3.0);
    if (!fap_info(fap).bidirectional && expected < 0) expected = 0;
    CHECK(both.value(fap) == expected + 0.0);
  }
  const FapFrame neutral = expander.expand(with_expression({}), {});
  for (int fap : default_rig().representable_faps()) CHECK((neutral.has(fap) && neutral.value(fap) == 0));

  // A frame without FAP 2 comes back as it is.
  FapFrame plain;
  plain.set(3, -7);
  plain.set(1, 3);
  CHECK(expander.expand(plain, {}) == plain);
}

TEST_CASE("where the frame sets a FAP the expression sets: add (default), the frame wins, or the expression") {
  FapFrame frame = with_expression({.select1 = 1, .intensity1 = 63});
  frame.set(59, 100);  // raise_l_cornerlip_o
  frame.set(48, 2000);  // head pitch: no table gives it
  frame.set(3, -400);  // open_jaw below 0 (unidirectional): as written where the frame wins
  const double joy = std::round(apex("joy").value(59));
  const auto expand = [&](ExpressionCombine combine) {
    return Fap2Expander(builtin_expression_library(), default_to_fap(), combine).expand(frame, {});
  };
  CHECK(expand(ExpressionCombine::add).value(59) == std::round(apex("joy").value(59) + 100));
  CHECK(expand(ExpressionCombine::add).value(3) == 0);  // 114 - 400, clamped: open_jaw is unidirectional
  CHECK(expand(ExpressionCombine::frame).value(59) == 100);
  CHECK(expand(ExpressionCombine::frame).value(3) == -400);
  CHECK(expand(ExpressionCombine::expression).value(59) == joy);
  for (auto combine : {ExpressionCombine::add, ExpressionCombine::frame, ExpressionCombine::expression})
    CHECK(expand(combine).value(48) == 2000);
}

TEST_CASE("records out of range, and expressions the library lacks, are errors at the frame's line") {
  const Fap2Expander expander(builtin_expression_library(), default_to_fap());
  for (Expression bad : {Expression{.select1 = 7, .intensity1 = 10}, Expression{.select1 = 1, .intensity1 = 64},
                         Expression{.select2 = -1}, Expression{.select1 = 1, .intensity1 = 1, .def = 2}}) {
    CHECK_THROWS_WITH_AS(expander.expand(with_expression(bad), {"x.fap", 9}), doctest::Contains("x.fap:9: frame 0: FAP 2 record"),
                         ParseError);
  }
  FapFrame single;
  single.set(2, 2.5);
  CHECK_THROWS_WITH_AS(expander.expand(single, {"x.fap", 4}), doctest::Contains("FAP 2 as one value 2.5 is no expression 0..6"),
                       ParseError);
  const TempDir dir;
  write_fdt(builtin_expression_library().get("joy"), (dir / "joy.fdt").string());
  const ExpressionLibrary only_joy = load_expression_library(dir.path().string());
  const Fap2Expander partial(only_joy, default_to_fap());
  CHECK_NOTHROW(partial.expand(with_expression({.select1 = 1, .intensity1 = 63}), {}));
  CHECK_THROWS_WITH_AS(partial.expand(with_expression({.select1 = 4, .intensity1 = 63}), {"x.fap", 2}),
                       doctest::Contains("FAP 2 selects expression 4 (fear), which"), InvalidArgument);
}

TEST_CASE("fapkit expand: a strictly valid stream, no FAP 2: copied byte for byte, bad records: exit 1, no output") {
  const TempDir dir;
  write_text(dir / "in.fap", stream_text("1 40 6 20 0 0"));
  const auto expanded = run_fapkit({"expand", (dir / "in.fap").string(), "-o", (dir / "out.fap").string()});
  REQUIRE(expanded.exit_code == 0);
  CHECK(expanded.err.find("FAP 2 expanded in 1 of 1 frames") != std::string::npos);
  const FapStream out = read_fap_file((dir / "out.fap").string());
  REQUIRE(out.frames.size() == 1);
  CHECK_FALSE(out.frames[0].has(2));
  CHECK(out.frames[0].value(59) ==
        std::round(40.0 / 63 * apex("joy").value(59) + 20.0 / 63 * apex("surprise").value(59)));
  CHECK(out.frames[0].value(3) == std::round(40.0 / 63 * apex("joy").value(3) + 20.0 / 63 * apex("surprise").value(3) + 30));
  CHECK(run_fapkit({"validate", "--strict", (dir / "out.fap").string()}).exit_code == 0);

  // A stream without FAP 2, in a dialect the writer would change (CRLF, a comment): unchanged.
  const std::string plain = "2.1 plain 25 2\r\n# a comment\r\n" + mask_line({1, 3}) + "\r\n0 5 40\r\n" + mask_line({3}) + "\r\n1 20\r\n";
  write_text(dir / "plain.fap", plain);
  const auto copied = run_fapkit({"expand", (dir / "plain.fap").string(), "-o", (dir / "plain-out.fap").string()});
  REQUIRE(copied.exit_code == 0);
  CHECK(read_text(dir / "plain-out.fap") == plain);
  CHECK(copied.err.find("no frame carries FAP 2") != std::string::npos);
  CHECK(copied.err.find("FAP 1 (viseme) kept in 1 frame: there is no viseme table") != std::string::npos);

  struct Case {
    std::string name, fap2, message;
  };
  // The reader refuses records out of range itself (E-EXPRESSION, docs/stream-codes.md); a
  // single value is the expander's to check.
  for (const Case& c : {Case{"select.fap", "7 63 0 0 0 0", "FAP 2 expression field out of range"},
                        Case{"intensity.fap", "1 64 0 0 0 0", "FAP 2 expression field out of range"},
                        Case{"second.fap", "1 63 9 10 0 0", "out of range"},
                        Case{"single.fap", "9", "frame 0: FAP 2 as one value 9 is no expression 0..6"}}) {
    CAPTURE(c.name);
    write_text(dir / c.name, stream_text(c.fap2));
    const fs::path output = dir / ("out-" + c.name);
    const auto failed = run_fapkit({"expand", (dir / c.name).string(), "-o", output.string()});
    CHECK(failed.exit_code == 1);
    CHECK(failed.err.find(c.name + ":3: ") != std::string::npos);
    CHECK(failed.err.find(c.message) != std::string::npos);
    CHECK_FALSE(fs::exists(output));
  }
}
