#include "fap_text.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

namespace {

FapStream small_stream() {
  FapStream s;
  s.header.name = "my face";
  s.header.fps = 25;
  FapFrame a;
  a.number = 0;
  a.set(3, 120);
  a.set(48, -3000);
  FapFrame b;
  b.number = 1;
  b.set(4, 7);
  s.frames = {a, b};
  return s;
}

}  // namespace

TEST_CASE("canonical MPEG-4 2.1: 68-entry masks, LF, name without spaces, count written") {
  std::string text = format_fap(small_stream());
  std::string expected = "2.1 my_face 25 2\n" + mask_line({3, 48}) + "\n0 120 -3000\n" + mask_line({4}) + "\n1 7\n";
  CHECK(text == expected);
}

TEST_CASE("Greta dialect: 69-entry masks, each token followed by a space") {
  WriteOptions options;
  options.dialect = FapOutputDialect::greta;
  std::string text = format_fap(small_stream(), options);
  std::string expected =
      "2.1 my_face 25 2\n" + mask_line({3, 48}, 69) + " \n0 120 -3000 \n" + mask_line({4}, 69) + " \n1 7 \n";
  CHECK(text == expected);
  FapStream back = read_fap_text(text, "greta");
  CHECK(back.frames == small_stream().frames);
  CHECK(back.dialect.mask69);
}

TEST_CASE("FAP 1 / FAP 2 records written as records, Greta leaves them out with a warning") {
  FapStream s;
  FapFrame f;
  f.set(1, 0);
  f.viseme = Viseme{3, 7, 40, 1};
  f.set(2, 0);
  f.expression = Expression{1, 63, 4, 20, 0, 1};
  f.set(3, 5);
  s.frames = {f};
  std::string text = format_fap(s);
  CHECK(text.substr(text.rfind('\n', text.size() - 2) + 1) == "0 3 7 40 1 1 63 4 20 0 1 5\n");
  CHECK(read_fap_text(text, "r").frames == s.frames);

  std::vector<Warning> warnings;
  WriteOptions greta;
  greta.dialect = FapOutputDialect::greta;
  greta.warnings = [&](const Warning& w) { warnings.push_back(w); };
  FapStream back = read_fap_text(format_fap(s, greta), "g");
  CHECK_FALSE(back.frames[0].has(1));
  CHECK_FALSE(back.frames[0].has(2));
  CHECK(back.frames[0].value(3) == 5);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].code == "W-GRETA-RECORD");
}

TEST_CASE("decimal values are rounded, with one warning") {
  FapStream s;
  FapFrame f;
  f.set(3, 12.5);
  f.set(4, -7.4);
  s.frames = {f, f};
  s.frames[1].number = 1;
  std::vector<Warning> warnings;
  WriteOptions options;
  options.warnings = [&](const Warning& w) { warnings.push_back(w); };
  FapStream back = read_fap_text(format_fap(s, options), "r");
  CHECK(back.frames[0].value(3) == 12);  // to even, as nearbyint does
  CHECK(back.frames[0].value(4) == -7);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].code == "W-ROUNDED");
}

TEST_CASE("frames are written 0..n-1, with one warning where that changes a number") {
  FapStream s = small_stream();
  s.frames[0].number = 1720;
  s.frames[1].number = 1760;
  std::vector<Warning> warnings;
  WriteOptions options;
  options.warnings = [&](const Warning& w) { warnings.push_back(w); };
  FapStream back = read_fap_text(format_fap(s, options), "r");
  CHECK(back.frames[0].number == 0);
  CHECK(back.frames[1].number == 1);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].code == "W-RENUMBERED");
  CHECK(warnings[0].message.ends_with(": frame 1720 written as 0"));

  warnings.clear();
  options.keep_frame_numbers = true;
  back = read_fap_text(format_fap(s, options), "r");
  CHECK(back.frames == s.frames);
  CHECK(warnings.empty());
  // Already 0..n-1: nothing to say.
  format_fap(small_stream(), options);
  options.keep_frame_numbers = false;
  format_fap(small_stream(), options);
  CHECK(warnings.empty());

  // A stream numbered from 1 changes from its second frame on, the streaming writer too.
  fapkit::test::TempDir dir;
  FapWriter writer((dir / "w.fap").string(), s.header, options);
  FapFrame frame = s.frames[0];
  frame.number = 0;
  writer.write(frame);
  frame.number = 2;
  writer.write(frame);
  writer.finish();
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].message.ends_with(": frame 2 written as 1"));
  CHECK(read_fap_file((dir / "w.fap").string()).frames.back().number == 1);
}

TEST_CASE("a value that is not a 32-bit integer is refused") {
  FapStream s;
  FapFrame f;
  f.set(3, 1e12);
  s.frames = {f};
  CHECK_THROWS_AS(format_fap(s), InvalidArgument);
}

TEST_CASE("output dialects by name: mpeg4 and greta, nothing else") {
  CHECK(parse_enum<FapOutputDialect>("mpeg4") == FapOutputDialect::mpeg4);
  CHECK(parse_enum<FapOutputDialect>("greta") == FapOutputDialect::greta);
  CHECK_THROWS_AS(parse_enum_or_throw<FapOutputDialect>("xface", "dialect"), InvalidArgument);
}

TEST_CASE("streaming writer: the header counts what was written, no finish, no file") {
  fapkit::test::TempDir dir;
  auto path = (dir / "out.fap").string();
  {
    FapWriter writer(path, small_stream().header);
    for (const FapFrame& f : small_stream().frames) writer.write(f);
    CHECK(writer.frames_written() == 2);
    CHECK_FALSE(std::filesystem::exists(path));
    writer.finish();
  }
  CHECK(fapkit::test::read_text(path) == format_fap(small_stream()));

  auto abandoned = (dir / "abandoned.fap").string();
  {
    FapWriter writer(abandoned, small_stream().header);
    writer.write(small_stream().frames[0]);
  }
  CHECK_FALSE(std::filesystem::exists(abandoned));
  std::size_t left = 0;
  for (auto& entry : std::filesystem::directory_iterator(dir.path())) left += entry.path().filename() != "out.fap";
  CHECK(left == 0);
}

TEST_CASE("streaming writer with the header's count: right or wrong, the file counts what was written") {
  fapkit::test::TempDir dir;
  for (long long declared : {2LL, 1LL, 10LL}) {
    INFO(declared);
    auto path = (dir / "counted.fap").string();
    FapHeader header = small_stream().header;
    header.declared_frames = declared;
    {
      FapWriter writer(path, header);
      for (const FapFrame& f : small_stream().frames) writer.write(f);
      writer.finish();
    }
    CHECK(fapkit::test::read_text(path) == format_fap(small_stream()));
    std::size_t files = 0;
    for (auto& entry : std::filesystem::directory_iterator(dir.path())) files += entry.is_regular_file();
    CHECK(files == 1);
  }
}

TEST_CASE("round trip read-write-read gives identical frames for every corpus file") {
  FAPKIT_REQUIRE_CORPUS();
  for (const auto& path : fapkit::test::corpus_files(".fap")) {
    INFO(path.string());
    FapStream first = read_fap_file(path.string());
    for (FapOutputDialect dialect : {FapOutputDialect::mpeg4, FapOutputDialect::greta}) {
      WriteOptions options;
      options.dialect = dialect;
      options.keep_frame_numbers = true;
      FapStream second = read_fap_text(format_fap(first, options), "again");
      CHECK(second.frames == first.frames);
      CHECK(second.header.fps == first.header.fps);
      CHECK(second.header.declared_frames == static_cast<long long>(first.frames.size()));
      CHECK(second.dialect.lf);
      CHECK(second.dialect.trailing_whitespace == (dialect == FapOutputDialect::greta));
    }
  }
}
