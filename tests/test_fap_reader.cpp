#include <sstream>

#include "fap_text.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

namespace {

struct Read {
  FapStream stream;
  std::vector<Warning> warnings;
};

Read read(const std::string& text, ReadOptions options = {}) {
  Read result;
  options.warnings = [&](const Warning& w) { result.warnings.push_back(w); };
  result.stream = read_fap_text(text, "t.fap", options);
  return result;
}

bool has_warning(const Read& r, const std::string& code) {
  for (const auto& w : r.warnings)
    if (w.code == code) return true;
  return false;
}

const Warning* warning(const Read& r, const std::string& code) {
  for (const auto& w : r.warnings)
    if (w.code == code) return &w;
  return nullptr;
}

ParseError parse_error(const std::string& text) {
  try {
    read_fap_text(text, "bad.fap");
  } catch (const ParseError& error) {
    return error;
  }
  FAIL("no ParseError");
  return ParseError({}, "");
}

}  // namespace

TEST_CASE("canonical file: header, masks, values in FAP order") {
  Read r = read("2.1 joy 25 2\n" + mask_line({3, 4, 48}) + "\n0 10 -20 3000\n" + mask_line({5}) + "\n1 7\n");
  const FapStream& s = r.stream;
  CHECK(s.header.present);
  CHECK(s.header.version == "2.1");
  CHECK(s.header.name == "joy");
  CHECK(s.header.fps == 25);
  CHECK(s.header.declared_frames == 2);
  REQUIRE(s.frames.size() == 2);
  CHECK(s.frames[0].number == 0);
  CHECK(s.frames[0].mask.count() == 3);
  CHECK(s.frames[0].value(3) == 10);
  CHECK(s.frames[0].value(4) == -20);
  CHECK(s.frames[0].value(48) == 3000);
  CHECK(s.frames[1].number == 1);
  CHECK(s.frames[1].has(5));
  CHECK_FALSE(s.frames[1].has(3));
  CHECK(s.frames[1].value(3) == 0);
  CHECK(s.dialect.mask68);
  CHECK_FALSE(s.dialect.mask69);
  CHECK(s.dialect.mask_changes);
  CHECK(s.dialect.lf);
  CHECK(r.warnings.empty());
}

TEST_CASE("a data line of zeros after a mask is data, not a mask") {
  std::string all = mask_line({3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25,
                               26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47,
                               48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67});
  // 66 FAPs set: the data line is frame 0 and 66 zeros, 67 tokens of 0 like a 67-entry mask;
  // with FAP 68 also set it would be 68 zeros, exactly a mask line.
  std::string all68 = all.substr(0, all.size() - 1) + "1";
  std::string zeros(67 * 2 - 1, '0');
  for (std::size_t i = 1; i < zeros.size(); i += 2) zeros[i] = ' ';
  Read r = read(all68 + "\n" + zeros + "\n" + all68 + "\n1" + std::string(zeros.substr(1)) + "\n");
  REQUIRE(r.stream.frames.size() == 2);
  CHECK(r.stream.frames[0].number == 0);
  CHECK(r.stream.frames[0].mask.count() == 66);
  CHECK(r.stream.frames[1].number == 1);
  CHECK(r.stream.dialect.headerless());
}

TEST_CASE("Xface dialect: CRLF, trailing spaces, Windows path as name") {
  std::string crlf = "2.1 C:\\Users\\x\\TempFile 25 1 \r\n" + mask_line({3}) + " \r\n0 12 \r\n";
  Read r = read(crlf);
  CHECK(r.stream.header.name == "C:\\Users\\x\\TempFile");
  CHECK(r.stream.frames.at(0).value(3) == 12);
  CHECK(r.stream.dialect.crlf);
  CHECK_FALSE(r.stream.dialect.lf);
  CHECK(r.stream.dialect.trailing_whitespace);
  const Warning* w = warning(r, "W-CRLF");
  REQUIRE(w);
  CHECK(w->where.line == 1);
  CHECK(has_warning(r, "W-TRAILING-SPACE"));
  CHECK(std::count_if(r.warnings.begin(), r.warnings.end(), [](auto& x) { return x.code == "W-CRLF"; }) == 1);
}

TEST_CASE("Greta dialect: 69-entry masks, name with spaces, FAP 1 as one value") {
  Read r = read("2.1 AU Interpolation_1111.fap 25 1\n" + mask_line({1, 19, 20}, 69) + " \n0 5 940 940 \n");
  CHECK(r.stream.header.name == "AU Interpolation_1111.fap");
  CHECK(r.stream.header.fps == 25);
  CHECK(r.stream.dialect.mask69);
  CHECK(r.stream.dialect.name_with_spaces);
  CHECK(r.stream.dialect.viseme_single);
  const FapFrame& f = r.stream.frames.at(0);
  CHECK(f.value(1) == 5);
  CHECK_FALSE(f.viseme);
  CHECK(f.value(19) == 940);
  CHECK(has_warning(r, "W-MASK-69"));
  CHECK(has_warning(r, "W-NAME-SPACES"));
  CHECK(has_warning(r, "W-VISEME-SINGLE"));
}

TEST_CASE("a set 69th mask entry: its value is read and dropped") {
  Read r = read(mask_line({3, 69}, 69) + "\n0 4 99\n");
  CHECK(r.stream.frames.at(0).value(3) == 4);
  CHECK(r.stream.frames.at(0).mask.count() == 1);
  CHECK(r.stream.dialect.slot69_set);
  CHECK(has_warning(r, "W-MASK-69-SET"));
}

TEST_CASE("FAP 1 and FAP 2 as the standard's records, told apart by token count") {
  SUBCASE("viseme record") {
    Read r = read(mask_line({1, 3}) + "\n0 3 7 40 1 250\n");
    const FapFrame& f = r.stream.frames.at(0);
    REQUIRE(f.viseme);
    CHECK(*f.viseme == Viseme{3, 7, 40, 1});
    CHECK(f.has(1));
    CHECK(f.value(3) == 250);
    CHECK(r.stream.dialect.viseme_records);
    CHECK_FALSE(r.stream.dialect.viseme_single);
  }
  SUBCASE("expression record") {
    Read r = read(mask_line({2, 3}) + "\n0 1 63 4 20 0 1 250\n");
    const FapFrame& f = r.stream.frames.at(0);
    REQUIRE(f.expression);
    CHECK(*f.expression == Expression{1, 63, 4, 20, 0, 1});
    CHECK(f.value(3) == 250);
    CHECK(r.stream.dialect.expression_records);
  }
  SUBCASE("both records") {
    Read r = read(mask_line({1, 2, 3}) + "\n0 3 7 40 1 1 63 4 20 0 1 250\n");
    const FapFrame& f = r.stream.frames.at(0);
    CHECK(*f.viseme == Viseme{3, 7, 40, 1});
    CHECK(*f.expression == Expression{1, 63, 4, 20, 0, 1});
    CHECK(f.value(3) == 250);
  }
  SUBCASE("both single values") {
    Read r = read(mask_line({1, 2, 3}) + "\n0 3 5 250\n");
    const FapFrame& f = r.stream.frames.at(0);
    CHECK_FALSE(f.viseme);
    CHECK_FALSE(f.expression);
    CHECK(f.value(1) == 3);
    CHECK(f.value(2) == 5);
    CHECK(r.stream.dialect.viseme_single);
    CHECK(r.stream.dialect.expression_single);
  }
  SUBCASE("a count fitting no form is an error") {
    ParseError e = parse_error(mask_line({1, 3}) + "\n0 3 7 250\n");
    CHECK(e.where().line == 2);
    CHECK(e.message().find("4-field viseme") != std::string::npos);
  }
}

TEST_CASE("SEMAINE dialect: lone integer, millisecond frames, no final newline, mask changes") {
  std::string all = mask_line({3, 4});
  Read r = read("960\r\n" + all + "\r\n1720 1 2\r\n" + all + "\r\n1760 3 4\r\n" + mask_line({3}) + "\r\n1800 5");
  CHECK_FALSE(r.stream.header.present);
  CHECK(r.stream.dialect.headerless());
  CHECK(r.stream.dialect.lone_integer_line);
  CHECK(warning(r, "W-LONE-INTEGER")->message.find(": 960") != std::string::npos);
  CHECK(r.stream.dialect.millisecond_frames);
  CHECK(r.stream.dialect.no_final_newline);
  CHECK(r.stream.dialect.mask_changes);
  CHECK(r.stream.dialect.first_frame == 1720);
  REQUIRE(r.stream.frames.size() == 3);
  CHECK(r.stream.frames[2].value(3) == 5);
  CHECK(has_warning(r, "W-LONE-INTEGER"));
  CHECK(has_warning(r, "W-MS-FRAMES"));
  const Warning* w = warning(r, "W-NO-FINAL-NEWLINE");
  REQUIRE(w);
  CHECK(w->where.line == 7);
}

TEST_CASE("Greta C++ dialect: comments anywhere, a frame that sets no FAP") {
  Read r = read("# Empty FAP\n2.1 empty 25 2\n#\n" + mask_line({}) + "\n0\n# between\n" + mask_line({3}) +
                "\n# inside a frame\n1 5\n#end\n");
  REQUIRE(r.stream.frames.size() == 2);
  CHECK(r.stream.frames[0].mask.none());
  CHECK(r.stream.frames[1].value(3) == 5);
  CHECK(r.stream.dialect.comments);
  CHECK(r.stream.dialect.empty_frames);
  const Warning* w = warning(r, "W-COMMENT");
  REQUIRE(w);
  CHECK(w->where.line == 1);
}

TEST_CASE("more quirks: TABs, blank lines, version 2.0, decimals, frames from 1, short count") {
  Read r = read("2.0 x 30 1\n\n" + mask_line({3, 4}) + "\n1\t12.5 -3\n" + mask_line({3}) + "\n2 1\n");
  CHECK(r.stream.header.version == "2.0");
  CHECK(r.stream.header.fps == 30);
  CHECK(r.stream.dialect.version_2_0);
  CHECK(r.stream.dialect.tabs);
  CHECK(r.stream.dialect.blank_lines);
  CHECK(r.stream.dialect.decimals);
  CHECK(r.stream.dialect.first_frame == 1);
  CHECK(r.stream.dialect.fewer_frames_declared);
  CHECK(r.stream.frames.at(0).value(3) == 12.5);
  for (const char* code : {"W-VERSION-2.0", "W-TAB", "W-BLANK-LINE", "W-DECIMAL", "W-FRAME-COUNT"})
    CHECK_MESSAGE(has_warning(r, code), code);
  const Warning* w = warning(r, "W-DECIMAL");
  REQUIRE(w);
  CHECK(w->where.line == 4);
  CHECK(w->where.column == 3);
  CHECK_FALSE(quirks(r.stream.dialect).empty());
}

TEST_CASE("errors name line, column and what was expected") {
  std::string head = "2.1 x 25 1\n";
  ParseError e = parse_error(head + mask_line({3, 4}) + "\n0 12 x7\n");
  CHECK(e.where().file == "bad.fap");
  CHECK(e.where().line == 3);
  CHECK(e.where().column == 6);
  CHECK(e.message() == "expected a number, found 'x7'");

  e = parse_error(head + mask_line({3, 4}).substr(2) + "\n0 1 2\n");
  CHECK(e.where().line == 2);
  CHECK(e.message() == "mask line has 67 entries, expected 68 (one 0/1 per FAP)");

  e = parse_error("2.1 x 25 5\n" + mask_line({3}) + "\n0 1\n");
  CHECK(e.where().line == 1);
  CHECK(e.where().column == 10);
  CHECK(e.message().find("declares 5 frames, the file has 1") != std::string::npos);
}

TEST_CASE("numbers follow the one grammar of the readers: a sign once, then digits") {
  const std::string head = "2.1 x 25 1\n" + mask_line({3, 4}) + "\n";
  // "+-5" was read as -5 by a grammar of the FAP reader's own.
  ParseError e = parse_error(head + "0 +-5 1\n");
  CHECK(e.where().column == 3);
  CHECK(e.message() == "expected a number, found '+-5'");
  e = parse_error(head + "+-0 5 1\n");
  CHECK(e.message() == "expected the frame number (an integer), found '+-0'");
  Read r = read(head + "+0 +5 -2.5\n");
  CHECK(r.stream.frames.at(0).value(3) == 5);
  CHECK(r.stream.frames.at(0).value(4) == -2.5);
  CHECK_THROWS_AS(read("2.1 x +-25 1\n" + mask_line({3}) + "\n0 1\n"), ParseError);
}

TEST_CASE("plain data lines, read without tokenising, keep that grammar at the edges of 32 bits and of signs") {
  const std::string head = "2.1 x 25 1\n" + mask_line({3, 4}) + "\n";
  Read r = read(head + "007 -0 2147483647\n");
  CHECK(r.stream.frames.at(0).number == 7);
  CHECK(r.stream.frames.at(0).value(3) == 0);
  CHECK(r.stream.frames.at(0).value(4) == 2147483647);
  r = read(head + "0 -2147483648  00000000012\n");
  CHECK(r.stream.frames.at(0).value(3) == -2147483648.0);
  CHECK(r.stream.frames.at(0).value(4) == 12);
  ParseError e = parse_error(head + "0 2147483648 1\n");
  CHECK(e.message() == "value '2147483648' does not fit a 32-bit integer");
  e = parse_error(head + "0 --5 1\n");
  CHECK(e.message() == "expected a number, found '--5'");
  e = parse_error(head + "0 - 1\n");
  CHECK(e.message() == "expected a number, found '-'");
  e = parse_error(head + "-1 5 1\n");
  CHECK(e.message() == "frame number -1 is negative");
}

TEST_CASE("streaming: one frame at a time, unmasked FAPs resolved on request") {
  std::istringstream in("2.1 x 25 3\n" + mask_line({3, 4}) + "\n0 10 20\n" + mask_line({3}) + "\n1 11\n" +
                        mask_line({}) + "\n2\n");
  SUBCASE("hold") {
    ReadOptions options;
    options.unmasked = UnmaskedPolicy::hold;
    FapReader reader(in, "s.fap", options);
    CHECK(reader.header().name == "x");
    FapFrame f;
    REQUIRE(reader.next(f));
    REQUIRE(reader.next(f));
    CHECK(f.value(3) == 11);
    CHECK(f.value(4) == 20);
    CHECK(f.has(60));
    CHECK(f.value(60) == 0);
    REQUIRE(reader.next(f));
    CHECK(f.value(3) == 11);
    CHECK(f.value(4) == 20);
    CHECK_FALSE(reader.next(f));
    CHECK(reader.frames_read() == 3);
    CHECK(reader.line() == 7);
  }
  SUBCASE("zero") {
    ReadOptions options;
    options.unmasked = UnmaskedPolicy::zero;
    FapReader reader(in, "s.fap", options);
    FapFrame f;
    reader.next(f);
    reader.next(f);
    CHECK(f.value(3) == 11);
    CHECK(f.value(4) == 0);
    CHECK(f.has(4));
  }
  SUBCASE("as written") {
    FapReader reader(in, "s.fap");
    FapFrame f;
    reader.next(f);
    reader.next(f);
    CHECK_FALSE(f.has(4));
  }
}

TEST_CASE("every corpus file reads, and its dialect is recognised") {
  FAPKIT_REQUIRE_CORPUS();
  auto files = fapkit::test::corpus_files(".fap");
  CHECK(files.size() >= 186);
  for (const auto& path : files) {
    INFO(path.string());
    FapStream s;
    CHECK_NOTHROW(s = read_fap_file(path.string()));
    CHECK_FALSE(s.frames.empty());
    if (s.header.declared_frames) CHECK(*s.header.declared_frames == static_cast<long long>(s.frames.size()));
  }
  auto dir = fapkit::test::corpus_dir();
  FapStream joy = read_fap_file((dir / "xface/Faps/joy.fap").string());
  CHECK(joy.dialect.crlf);
  CHECK(joy.dialect.trailing_whitespace);
  CHECK(joy.frames.size() == 108);
  CHECK(joy.frames[0].value(3) == 0);
  CHECK(joy.frames[0].value(4) == 10);

  FapStream greta = read_fap_file((dir / "greta/bin/faps/AU Interpolation_1111.fap").string());
  CHECK(greta.dialect.mask69);
  CHECK(greta.dialect.name_with_spaces);
  CHECK(greta.frames.at(0).has(19));
  CHECK(greta.frames.at(0).mask.count() == 4);

  FapStream ms = read_fap_file((dir / "semaine/java/src/eu/semaine/components/dummy/example3.fap").string());
  CHECK(ms.dialect.millisecond_frames);
  CHECK(ms.dialect.lone_integer_line);
  CHECK(ms.frames.at(0).number == 1720);

  FapStream zeros = read_fap_file((dir / "semaine/java/src/eu/semaine/components/dummy/example2.fap").string());
  CHECK(zeros.dialect.headerless());
  CHECK(zeros.dialect.mask_changes);
  CHECK(zeros.frames.size() == 50);
  CHECK(zeros.frames[0].mask.count() == 66);
  CHECK(zeros.frames[1].value(3) == 125);
}

TEST_CASE("a read failure names the file") {
  // Reading /proc/self/mem at offset 0 fails: the reader must say which input failed.
  if (!std::filesystem::exists("/proc/self/mem")) return;
  try {
    fapkit::read_fap_file("/proc/self/mem");
    FAIL("reading /proc/self/mem should fail");
  } catch (const fapkit::IoError& error) {
    CHECK(error.where().file == "/proc/self/mem");
    CHECK(std::string(error.what()) == "/proc/self/mem: read failed");
  }
}
