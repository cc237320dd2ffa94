// An FDT per frame (fap2fdt --all): the csv form reads back exactly, --decimals rounds, and
// the .npy form follows NPY 1.0 (header, shape, little-endian float64 in C order).
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "fap_text.hpp"
#include "fapkit/conversion/stream_to_fdt_sequence.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/model/fdt_sequence.hpp"
#include "src/core/shortest_decimal.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// Tables whose parameters need all 17 significant digits, with exact zeros and a -0.
std::vector<FdtSequenceFrame> random_frames(int count) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> value(-2, 2);
  std::vector<FdtSequenceFrame> frames;
  for (int f = 0; f < count; ++f) {
    FdtSequenceFrame frame{40LL * f + 65120, {}};
    for (QuadraticMap& map : frame.table.regions) {
      std::array<double, quadratic_parameter_count> p{};
      for (double& x : p) x = value(random) / 3;
      p[0] = 0;
      map = QuadraticMap::from_parameters(p);
    }
    frames.push_back(std::move(frame));
  }
  frames[0].table.regions[0].a[1] = -0.0;
  return frames;
}

std::string write_all(const std::vector<FdtSequenceFrame>& frames, const fs::path& path, FdtSequenceOptions options = {}) {
  FdtSequenceWriter writer(path.string(), options);
  for (const auto& f : frames) writer.write(f.frame, f.table);
  CHECK(writer.frames_written() == static_cast<long long>(frames.size()));
  writer.finish();
  return read_text(path);
}

}  // namespace

TEST_CASE("csv: header, 16 rows per frame, the shortest decimals that read back exactly") {
  TempDir dir;
  const auto frames = random_frames(5);
  const std::string text = write_all(frames, dir / "s.csv");
  CHECK(text.starts_with("frame,region,a1,a2,a3,a4,a5,a6,b1,b2,b3,b4,b5,b6\n65120,1,0,0,"));
  CHECK(std::count(text.begin(), text.end(), '\n') == 1 + 5 * 16);
  CHECK(text.find("-0,") == std::string::npos);
  auto back = parse_fdt_sequence_csv(text, "s.csv");
  CHECK(back == frames);
  CHECK(read_fdt_sequence_csv((dir / "s.csv").string()) == frames);
}

TEST_CASE("the csv's shortest decimals: std::to_chars's characters") {
  // The writer's own formatting (core/shortest_decimal.hpp) against the standard library's, on
  // the values that take each of its paths: integers, powers of ten and two and their
  // neighbours, both forms' lengths on either side of each other, random bit patterns.
  long long mismatches = 0;
  const auto check = [&](double value) {
    char expected[64], got[64];
    const char* expected_end = std::to_chars(expected, expected + sizeof expected, value).ptr;
    const char* got_end = fapkit::detail::to_chars_shortest(got, got + sizeof got, value);
    if (std::string_view(expected, expected_end) != std::string_view(got, got_end) && ++mismatches <= 10)
      FAIL_CHECK(fmt::format("{:a}: {} from std::to_chars, {} from to_chars_shortest", value,
                             std::string_view(expected, expected_end), std::string_view(got, got_end)));
  };
  for (double value : {0.0, -0.0, 1.0, 0.1, 1e21, 1e22, 1e23, 123456789012345678.0, 9007199254740993.0, 1e100,
                       std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                       std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::quiet_NaN()})
    check(value), check(-value);
  for (int exponent = -325; exponent <= 309; ++exponent)
    for (int digits : {1, 2, 9, 10, 99, 123, 1000, 4567, 99999}) {
      const double value = digits * std::pow(10.0, exponent);
      check(value), check(-value), check(std::nextafter(value, 0.0)), check(std::nextafter(value, 2 * value + 1));
    }
  for (int exponent = -1074; exponent <= 1023; ++exponent) {
    const double value = std::ldexp(1.0, exponent);
    check(value), check(std::nextafter(value, 0.0)), check(std::nextafter(value, 4 * value + 1)), check(3 * value);
  }
  for (int i = 0; i < 100000; ++i) check(i), check(i / 1024.0), check(i * 1e-6), check(i * 1e12);
  std::mt19937_64 random(31);
  std::uniform_real_distribution<double> near_one(-2, 2);
  for (int i = 0; i < 300000; ++i) {
    check(std::bit_cast<double>(random()));
    const double value = near_one(random);
    check(value), check(value * 1e-3), check(value * 1e5), check(value * 1e17);
  }
  CHECK(mismatches == 0);
}

TEST_CASE("csv: a similarity's repeated numbers, as std::to_chars writes them") {
  // b5 = a4 and b4 = -a5, -0 among them: each number written as std::to_chars writes it.
  TempDir dir;
  FdtSequenceFrame frame{7, {}};
  frame.table.region(10).a = {0, 0, 0, 1.0123456789, -0.1234567891, 3.5};
  frame.table.region(10).b = {0, 0, 0, 0.1234567891, 1.0123456789, -2.25};
  frame.table.region(11).a = {0, 0, 0, 0.987654321, 2.5e-7, 1e-30};
  frame.table.region(11).b = {0, 0, 0, -2.5e-7, 0.987654321, 0};
  frame.table.region(12).a = {0, 0, 0, 1, -0.0, 0};
  frame.table.region(12).b = {0, 0, 0, 0.0, 1, 0};
  const std::string text = write_all({frame}, dir / "s.csv");
  for (int region : {10, 11, 12}) {
    std::string row = fmt::format("\n7,{}", region);
    for (double value : frame.table.region(region).parameters()) {
      char number[64];
      row += ',';
      row.append(number, std::to_chars(number, number + sizeof number, value + 0.0).ptr);
    }
    CHECK(text.find(row + "\n") != std::string::npos);
  }
  CHECK(parse_fdt_sequence_csv(text, "s.csv") == std::vector<FdtSequenceFrame>{frame});
}

TEST_CASE("csv --decimals: every number with that many decimals") {
  TempDir dir;
  FdtSequenceFrame frame{0, {}};
  frame.table.region(3).a[0] = 0.123456;
  FdtSequenceOptions options;
  options.decimals = 3;
  const std::string text = write_all({frame}, dir / "d.csv", options);
  CHECK(text.find("\n0,1,0.000,0.000,0.000,1.000,0.000,0.000,0.000,0.000,0.000,0.000,1.000,0.000\n") !=
        std::string::npos);
  CHECK(text.find("\n0,3,0.123,") != std::string::npos);
  options.decimals = 18;
  CHECK_THROWS_AS(FdtSequenceWriter((dir / "x.csv").string(), options), InvalidArgument);
}

TEST_CASE("npy: NPY 1.0 header with the shape, float64 little-endian in C order") {
  TempDir dir;
  const auto frames = random_frames(3);
  FdtSequenceOptions options;
  options.format = fdt_sequence_format_for_path("t.npy");
  REQUIRE(options.format == FdtSequenceFormat::npy);
  const std::string bytes = write_all(frames, dir / "t.npy", options);
  REQUIRE(bytes.size() == 128 + 3 * 16 * 12 * 8);
  CHECK(bytes.substr(0, 8) == std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t header_length = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
  CHECK(header_length == 118);
  const std::string header = bytes.substr(10, header_length);
  CHECK(header.starts_with("{'descr': '<f8', 'fortran_order': False, 'shape': (3, 16, 12), }"));
  CHECK(header.back() == '\n');
  for (std::size_t f = 0; f < 3; ++f)
    for (int k = 1; k <= 16; ++k)
      for (std::size_t j = 0; j < 12; ++j) {
        const std::size_t at = 128 + 8 * ((f * 16 + static_cast<std::size_t>(k - 1)) * 12 + j);
        std::uint64_t bits = 0;
        for (int b = 7; b >= 0; --b) bits = bits << 8 | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(b)]);
        CHECK(std::bit_cast<double>(bits) == frames[f].table.region(k).parameters()[j]);
      }
  CHECK_THROWS_AS(FdtSequenceWriter("-", options), InvalidArgument);
}

TEST_CASE("a writer that is not finished leaves nothing, formats by name") {
  TempDir dir;
  {
    FdtSequenceWriter writer((dir / "gone.csv").string());
    writer.write(0, Fdt{});
  }
  CHECK(fs::is_empty(dir.path()));
  CHECK(parse_enum<FdtSequenceFormat>("npy") == FdtSequenceFormat::npy);
  CHECK(enum_name_list<FdtSequenceFormat>() == std::vector<std::string>{"csv", "npy"});
  CHECK_FALSE(parse_enum<FdtSequenceFormat>("xls").has_value());
}

TEST_CASE("csv errors name line and column") {
  const std::string header = "frame,region,a1,a2,a3,a4,a5,a6,b1,b2,b3,b4,b5,b6\n";
  std::string one_row = "0,1,0,0,0,1,0,0,0,0,0,0,1,0\n";
  auto error_at = [](const std::string& text) -> SourceLocation {
    try {
      parse_fdt_sequence_csv(text, "e.csv");
    } catch (const ParseError& e) {
      return e.where();
    }
    FAIL("no ParseError");
    return {};
  };
  CHECK(error_at("frame,region\n").line == 1);
  SourceLocation where = error_at(header + one_row);  // 15 regions missing
  CHECK(where.line == 3);
  where = error_at(header + "0,2,0,0,0,1,0,0,0,0,0,0,1,0\n");
  CHECK(where.line == 2);
  CHECK(where.column == 3);
  where = error_at(header + "0,1,0,0,x,1,0,0,0,0,0,0,1,0\n");
  CHECK(where.column == 9);
  CHECK(error_at(header + "0,1,0\n").line == 2);
}

TEST_CASE("csv: an empty field is a field, so a row cannot shift its values left") {
  const std::string header = "frame,region,a1,a2,a3,a4,a5,a6,b1,b2,b3,b4,b5,b6\n";
  // 15 fields, one of them empty: runs of commas taken as one made it the 14 a row has.
  try {
    parse_fdt_sequence_csv(header + "0,1,0,0,0,1,0,0,0,0,0,0,1,,0\n", "e.csv");
    FAIL("no ParseError");
  } catch (const ParseError& e) {
    CHECK(e.message() == "the row has 15 fields, expected 14 (frame, region, a1..b6)");
  }
  try {
    parse_fdt_sequence_csv(header + "0,1,,0,0,1,0,0,0,0,0,0,1,0\n", "e.csv");
    FAIL("no ParseError");
  } catch (const ParseError& e) {
    CHECK(e.where().column == 5);
    CHECK(e.message() == "a1: \"\" is not a number");
  }
}

TEST_CASE("fapkit fap2fdt --all: csv that reads back, npy, --decimals") {
  TempDir dir;
  const std::string stream = (test_data() / "wave.fap").string();
  CommandResult r = run_fapkit({"fap2fdt", stream, "--all", "-o", (dir / "all.csv").string()});
  REQUIRE(r.exit_code == 0);
  const auto frames = read_fdt_sequence_csv((dir / "all.csv").string());
  CHECK(frames.size() == 100);
  CHECK(frames[0].frame == 0);
  CHECK(frames.back().frame == 99);

  r = run_fapkit({"fap2fdt", stream, "--all", "-o", (dir / "all.npy").string()});
  REQUIRE(r.exit_code == 0);
  const std::string npy = read_text(dir / "all.npy");
  REQUIRE(npy.size() == 128 + frames.size() * 16 * 12 * 8);
  CHECK(npy.find("'shape': (100, 16, 12)") != std::string::npos);
  double last = 0;
  std::memcpy(&last, npy.data() + npy.size() - 8, 8);
  CHECK(last == frames.back().table.region(16).b[5]);

  // --format for a name without an extension; an extension that says another format, or none
  // that a table per frame has, is refused and nothing is written.
  r = run_fapkit({"fap2fdt", stream, "--all", "--format", "npy", "-o", (dir / "x").string()});
  CHECK(r.exit_code == 0);
  CHECK(read_text(dir / "x") == npy);
  for (const char* name : {"x.bin", "x.fdt", "x.csv"}) {
    CAPTURE(name);
    r = run_fapkit({"fap2fdt", stream, "--all", "--format", "npy", "-o", (dir / name).string()});
    CHECK(r.exit_code == 1);
    CHECK(r.err.find(name) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / name));
  }
  r = run_fapkit({"fap2fdt", stream, "--all", "-o", (dir / "all.fdt").string()});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("this command writes a table per frame (.csv or .npy); a .fdt name would say another format") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "all.fdt"));
  r = run_fapkit({"fap2fdt", stream, "--all", "--decimals", "2", "-o", (dir / "d.csv").string()});
  CHECK(r.exit_code == 0);
  CHECK(read_text(dir / "d.csv").find("\n0,1,") != std::string::npos);
  CHECK(run_fapkit({"fap2fdt", stream, "--decimals", "2", "-o", (dir / "e.fdt").string()}).exit_code == 2);
}

TEST_CASE("every frame of a stream on several threads: the file of the one-thread loop, errors stop it") {
  const TempDir dir;
  const std::string stream = (test_data() / "wave.fap").string();
  const FaceRig& rig = default_rig();
  // What a frame-at-a-time loop writes.
  std::string expected;
  {
    const FapToFdtConverter converter(rig);
    FapReader reader(stream);
    FdtSequenceWriter writer((dir / "loop.csv").string());
    FapFrame frame;
    while (reader.next(frame)) writer.write(frame.number, converter.convert_table(frame));
    writer.finish();
    expected = read_text(dir / "loop.csv");
  }
  for (unsigned threads : {1u, 2u, 3u})
    for (std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{2048}}) {
      CAPTURE(threads);
      CAPTURE(chunk);
      FapReader reader(stream);
      const std::string path = (dir / fmt::format("t{}-{}.csv", threads, chunk)).string();
      FdtSequenceWriter writer(path);
      CHECK(convert_stream_to_sequence(reader, rig, writer, {.convert = {}, .threads = threads, .chunk_frames = chunk}) ==
            100);
      writer.finish();
      CHECK(read_text(path) == expected);
    }

  // A stream that breaks at its third frame: the reader's error, and nothing written.
  write_text(dir / "broken.fap", "2.1 x 25 3\n" + mask_line({3}) + "\n0 10\n" + mask_line({3}) + "\n1 11\n" +
                                     mask_line({3}) + "\n2 x\n");
  FapReader reader((dir / "broken.fap").string());
  {
    FdtSequenceWriter writer((dir / "broken.csv").string());
    CHECK_THROWS_AS(convert_stream_to_sequence(reader, rig, writer, {.convert = {}, .threads = 2, .chunk_frames = 1}),
                    ParseError);
  }
  CHECK_FALSE(fs::exists(dir / "broken.csv"));
  FapReader again(stream);
  FdtSequenceWriter writer((dir / "bad.csv").string());
  CHECK_THROWS_AS(convert_stream_to_sequence(again, rig, writer, {.convert = {}, .threads = 1, .chunk_frames = 0}),
                  InvalidArgument);
}
