// What a new user meets first: one output rule, numbers checked with readable messages, files
// named for what they are, output names that say what is written, one error prefix. Each
// case is a finding of issue 20 ("first impressions") and fails where it comes back.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "fap_text.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/intensity.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

std::string wave() { return (test_data() / "wave.fap").string(); }
std::string smile() { return (source_dir() / "samples/smile.fdt").string(); }
std::string face_png() { return (source_dir() / "samples/face.png").string(); }
std::string face_pts() { return (source_dir() / "samples/face.pts").string(); }

// A copy of the wave stream at another frame rate (its header's fps field).
void write_wave_at(const fs::path& path, int fps) {
  std::string text = read_text(wave());
  const std::string header = "2.1 wave 25 100";
  REQUIRE(text.starts_with(header));
  text.replace(0, header.size(), fmt::format("2.1 wave {} 100", fps));
  write_text(path, text);
}

}  // namespace

TEST_CASE("render and player need -o like every command that writes a file, nothing appears beside the input") {
  const TempDir dir;
  write_text(dir / "copy.fap", read_text(wave()));
  for (const char* command : {"render", "player"}) {
    CAPTURE(command);
    const CommandResult r = run_fapkit({command, (dir / "copy.fap").string()});
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, "fapkit: error: --output is required"));
  }
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);
}

TEST_CASE("portrait -o - needs --landmarks and writes no file named -.pts") {
  const TempDir dir;
  const fs::path stray = fs::current_path() / "-.pts";
  fs::remove(stray);
  CommandResult r = run_fapkit({"portrait", "-o", "-", "--size", "64"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "fapkit: error: -o - writes the PNG to standard output: give --landmarks FILE.pts"));
  CHECK(r.out.empty());
  CHECK_FALSE(fs::exists(stray));

  r = run_fapkit({"portrait", "-o", "-", "--size", "64", "--landmarks", (dir / "face.pts").string()});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.starts_with("\x89PNG\r\n\x1a\n"));
  CHECK(contains(read_text(dir / "face.pts"), "n_points: 84"));
  CHECK_FALSE(fs::exists(stray));
}

TEST_CASE("a numeric option says 'not a number' for a word and names its range as a reader writes it") {
  const TempDir dir;
  const std::string out = (dir / "x.fap").string();
  CommandResult r = run_fapkit({"fdt2fap", smile(), "-o", out, "--fps", "0"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "fapkit: error: --fps: 0 is not above 0"));
  CHECK(r.err.size() < 200);  // not the 300 digits of the largest double
  r = run_fapkit({"fdt2fap", smile(), "-o", out, "--fps", "abc"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "--fps: abc is not a number"));
  r = run_fapkit({"fdt2fap", smile(), "-o", out, "--intensity", "much"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "--intensity: much is not a number"));
  r = run_fapkit({"warp", face_png(), smile(), "-o", (dir / "a.gif").string(), "--animate", "3", "--fps", "100"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "--fps: 100 is not 1 to 50"));
  r = run_fapkit({"render", wave(), "-o", "-", "--frame", "1.5"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "--frame: 1.5 is not a whole number"));
  r = run_fapkit({"compare", wave(), wave(), "--tolerance", "-1"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "--tolerance: -1 is not 0 or more"));
  r = run_fapkit({"info", wave(), "-j", "two"});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "--jobs: two is not a whole number"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("--decimals takes 0 to max_fdt_decimals in fdt show and fap2fdt --all alike") {
  const TempDir dir;
  const std::string too_many = std::to_string(max_fdt_decimals + 1), most = std::to_string(max_fdt_decimals);
  const std::string range = fmt::format("is not 0 to {}", max_fdt_decimals);
  CommandResult r = run_fapkit({"fdt", "show", smile(), "--decimals", too_many});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, too_many + " " + range));
  r = run_fapkit({"fap2fdt", wave(), "--all", "-q", "--decimals", too_many, "-o", (dir / "a.csv").string()});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, too_many + " " + range));
  CHECK(run_fapkit({"fdt", "show", smile(), "--decimals", most}).exit_code == 0);
  CHECK(run_fapkit({"fap2fdt", wave(), "--all", "-q", "--decimals", most, "-o", (dir / "a.csv").string()}).exit_code == 0);
}

TEST_CASE("help shows the defaults of compare --tolerance and convert --dialect") {
  CHECK(contains(run_fapkit({"compare", "--help"}).out, "--tolerance FLOAT:NUMBER 0 or more=0"));
  CHECK(contains(run_fapkit({"convert", "--help"}).out, "--dialect TEXT:{mpeg4,greta}=mpeg4"));
  CHECK(contains(run_fapkit({"fdt", "compare", "--help"}).out, "default: report only"));
}

TEST_CASE("errors without a file name carry no <input> placeholder") {
  const CommandResult r = run_fapkit({"fap2fdt", wave(), "--all", "-q", "--format", "npy", "-o", "-"});
  CHECK(r.exit_code == 1);
  CHECK(r.err == "fapkit: error: npy output needs a file, not standard output: its header, written last, holds the "
                 "frame count\n");
  CHECK(to_string(SourceLocation{}).empty());
  CHECK(to_string(SourceLocation{"", 3, 4}) == "line 3:4");
  CHECK(std::string(InvalidArgument({}, "plain").what()) == "plain");
}

TEST_CASE("an output name whose extension says another format is refused, and nothing is written") {
  const TempDir dir;
  struct Case {
    std::vector<std::string> args;
    std::string name, says;
  };
  const std::vector<Case> cases{
      {{"warp", face_png(), "--landmarks", face_pts(), smile(), "-q"}, "out.jpg", "writes a PNG image (.png)"},
      {{"render", smile()}, "x.png", "writes an SVG picture (.svg)"},
      {{"player", wave()}, "x.svg", "writes an HTML page (.html or .htm)"},
      {{"fdt2fap", smile()}, "x.json", "writes a FAP stream (.fap)"},
      {{"convert", wave()}, "x.txt", "writes a FAP stream (.fap)"},
      {{"fdt", "mean", smile()}, "x.json", "a .json name would say another format"},
      {{"fdt", "mean", smile(), "--format", "csv"}, "x.fdt", "a table written as csv would be named .fdt"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.push_back("-o");
    args.push_back((dir / c.name).string());
    CAPTURE(fmt::format("{}", args.front()));
    const CommandResult r = run_fapkit(args);
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, "fapkit: error: " + (dir / c.name).string()));
    CHECK(contains(r.err, c.says));
    CHECK_FALSE(fs::exists(dir / c.name));
  }
  // What the name says is written: -o x.csv of fdt mean is CSV.
  REQUIRE(run_fapkit({"fdt", "mean", smile(), "-o", (dir / "m.csv").string()}).exit_code == 0);
  CHECK(read_text(dir / "m.csv").starts_with("region,"));
}

TEST_CASE("compare of a 25 fps and a 50 fps stream warns W-FPS-MISMATCH, the same rates do not") {
  const TempDir dir;
  write_wave_at(dir / "fast.fap", 50);
  CommandResult r = run_fapkit({"compare", wave(), (dir / "fast.fap").string()});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.err, "fast.fap: warning [W-FPS-MISMATCH]: the two streams have different frame rates"));
  CHECK(contains(r.err, "25 fps in "));
  CHECK(contains(r.err, "50 fps here"));
  r = run_fapkit({"compare", wave(), wave()});
  CHECK_FALSE(contains(r.err, "W-FPS-MISMATCH"));
}

TEST_CASE("expressions evaluate reads Table I from the library by default, from any folder") {
  FAPKIT_REQUIRE_CORPUS();
  REQUIRE_FALSE(fs::exists(fs::current_path() / "samples/smile.fdt"));  // not run from the checkout
  const CommandResult r = run_fapkit({"expressions", "evaluate", corpus_dir().string()});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "smile"));
  CHECK_FALSE(contains(r.err, "error"));
}

TEST_CASE("a negative intensity is refused by one library rule, in fdt2fap, warp and fdt apply alike") {
  CHECK_NOTHROW(check_intensity(0));
  CHECK_NOTHROW(check_intensity(2.5));
  CHECK_THROWS_WITH_AS(check_intensity(-1), doctest::Contains("intensity -1 is below 0"), InvalidArgument);
  CHECK_THROWS_AS(check_intensity(std::numeric_limits<double>::quiet_NaN()), InvalidArgument);

  const TempDir dir;
  const std::vector<std::vector<std::string>> commands{
      {"fdt2fap", smile(), "-o", (dir / "x.fap").string(), "--intensity", "-1"},
      {"warp", face_png(), "--landmarks", face_pts(), smile(), "-o", (dir / "x.png").string(), "--intensity", "-1"},
      {"fdt", "apply", smile(), face_pts(), "-o", (dir / "x.pts").string(), "--intensity", "-1"},
  };
  for (const auto& args : commands) {
    CAPTURE(args.front());
    const CommandResult r = run_fapkit(args);
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, "fapkit: error: intensity -1 is below 0: 0 is neutral, 1 the table"));
    CHECK_FALSE(contains(r.err, "lower --intensity"));
  }
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 0);
}

TEST_CASE("face info counts the warnings it printed instead of a bare 'problems: none'") {
  FAPKIT_REQUIRE_CORPUS();
  const fs::path greta = corpus_dir() / "semaine/c++/src/Greta/Greta/bin/characters/heads/vertices/greta_FDPs.txt";
  const CommandResult r = run_fapkit({"face", "info", greta.string()});
  CHECK(r.exit_code == 0);
  const auto warnings = static_cast<std::size_t>(std::count(r.err.begin(), r.err.end(), '\n'));
  REQUIRE(warnings > 0);
  CHECK(contains(r.out, fmt::format("warnings: {} (on stderr; the face is usable with them)\nproblems: none\n", warnings)));
  const CommandResult built_in = run_fapkit({"face", "info"});
  CHECK_FALSE(contains(built_in.out, "warnings:"));
}

TEST_CASE("a file of another kind is named for what it is, not parsed as the asked kind") {
  const TempDir dir;
  write_text(dir / "x.anim", "0.0 joy intensity 0.9 onset 0.4 hold 0.8 offset 0.5\n");
  write_text(dir / "x.fap", read_text(wave()));
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases{
      {{"animate", (dir / "x.fap").string(), "-o", (dir / "o.fap").string()}, "this is a FAP stream, not an animation script"},
      {{"animate", face_png(), "-o", (dir / "o.fap").string()}, "this is an image (PNG or JPEG), not an animation script"},
      {{"info", (dir / "x.anim").string()}, "this is an animation script, not a FAP stream; it is read by fapkit animate"},
      {{"fdt2fap", face_png(), "-o", (dir / "o.fap").string()}, "this is an image (PNG or JPEG), not an FDT"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args.front());
    const CommandResult r = run_fapkit(c.args);
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, c.says));
    CHECK_FALSE(contains(r.err, "PNG\r\n"));  // no bytes of the file in the message
    CHECK(r.err.size() < 400);
  }
  CHECK_FALSE(fs::exists(dir / "o.fap"));

  const CommandResult classify = run_fapkit({"classify", face_pts()});
  CHECK(classify.exit_code == 2);
  CHECK(contains(classify.err, "classify takes landmarks as pairs, --pair NEUTRAL " + face_pts()));
}

TEST_CASE("the 84-point .pts that portrait writes is read as layout fp without --layout") {
  const CommandResult r = run_fapkit({"render", face_pts(), "-o", "-"});
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "layout fp (84 points)"));
  const TempDir dir;
  write_text(dir / "70.pts", "version: 1\nn_points: 70\n{\n" + [] {
    std::string rows;
    for (int i = 0; i < 70; ++i) rows += fmt::format("{} {}\n", i, i % 7);
    return rows;
  }() + "}\n");
  const CommandResult unknown = run_fapkit({"render", (dir / "70.pts").string(), "-o", "-"});
  CHECK(unknown.exit_code == 1);
  CHECK(contains(unknown.err, "84 (fp)"));
}

TEST_CASE("no progress bar where stderr is not a terminal, animate -o - streams under an exact frame count") {
  const TempDir dir;
  write_text(dir / "long.anim", "0 joy intensity 0.5 onset 1 hold 100 offset 1\n");
  const CommandResult r = run_fapkit({"animate", (dir / "long.anim").string(), "-o", "-"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.starts_with("2.1 long 25 2551\n"));

  // A writer told the count writes the header and full blocks to standard output before
  // finish(); one that is not holds everything until then (the count goes in the header).
  FapHeader header;
  header.present = true, header.name = "s", header.fps = 25, header.declared_frames = 20000;
  FapFrame frame;
  for (int fap = 3; fap <= 68; ++fap) frame.set(fap, 100);
  std::ostringstream captured;
  std::streambuf* const saved = std::cout.rdbuf(captured.rdbuf());
  std::size_t before_finish = 0, held = 0;
  try {
    {
      WriteOptions exact;
      exact.exact_frame_count = true;
      FapWriter writer("-", header, exact);
      for (long long k = 0; k < 20000; ++k) frame.number = k, writer.write(frame);
      before_finish = captured.str().size();
      writer.finish();
    }
    captured.str("");
    {
      FapWriter writer("-", header);
      for (long long k = 0; k < 20000; ++k) frame.number = k, writer.write(frame);
      held = captured.str().size();
      writer.finish();
    }
    WriteOptions exact;
    exact.exact_frame_count = true;
    FapWriter short_writer("-", header, exact);
    frame.number = 0, short_writer.write(frame);
    CHECK_THROWS_WITH_AS(short_writer.finish(), doctest::Contains("1 frame written under a header declaring 20000"),
                         IoError);
  } catch (...) {
    std::cout.rdbuf(saved);
    throw;
  }
  std::cout.rdbuf(saved);
  CHECK(before_finish > 1000000);  // at least one 1 MiB block went out
  CHECK(held == 0);
}

TEST_CASE("fdt2fap writes a frame at a time: -o - gives the bytes of -o FILE, the header counting every frame") {
  const TempDir dir;
  const fs::path file = dir / "smile.fap";
  const CommandResult to_file = run_fapkit({"fdt2fap", smile(), "--hold", "2", "-o", file.string()});
  REQUIRE(to_file.exit_code == 0);
  const CommandResult to_stdout = run_fapkit({"fdt2fap", smile(), "--hold", "2", "-o", "-"});
  REQUIRE(to_stdout.exit_code == 0);
  CHECK(to_stdout.err.empty());
  CHECK(to_stdout.out == read_text(file));
  CHECK(to_stdout.out.starts_with("2.1 smile 25 76\n"));  // (0.5 + 2 + 0.5) s x 25 + 1
  const FapStream stream = read_fap_text(to_stdout.out, "smile.fap");
  REQUIRE(stream.frames.size() == 76);
  CHECK(stream.frames == animate_fdt(read_fdt(smile()), default_to_fap(), {.hold = 2}).frames);
}

TEST_CASE("one error prefix, '1 file given', fap2fdt names a stream from standard input by its header") {
  CommandResult r = run_fapkit({"render", smile(), "-o", "-", "--frame", "0", "--apex"});
  CHECK(r.err.starts_with("fapkit: error: "));
  r = run_fapkit({"render", (source_dir() / "specs/neutral_face.xml").string(), "--field", "-o", "-"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.starts_with("fapkit: error: --field draws an FDT; "));
  r = run_fapkit({"landmarks2fdt", face_pts(), "-o", "-"});
  CHECK(r.exit_code == 2);
  CHECK(r.err == "fapkit: error: the inputs are pairs NEUTRAL EXPRESSIVE; 1 file given\n");

  r = run_fapkit({"fap2fdt", "-", "-q", "--frame", "50", "-o", "-"}, wave());
  REQUIRE(r.exit_code == 0);
  CHECK(parse_fdt(r.out, "out.fdt").expression == "wave");
}

TEST_CASE("roundtrip shows '-' for a region whose FAPs the frame does not move, not 0.00%") {
  const CommandResult r = run_fapkit({"roundtrip", wave(), "--frame", "50"});
  REQUIRE(r.exit_code == 0);
  const auto at = r.out.find("per region relative RMS error");
  REQUIRE(at != std::string::npos);
  const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
  CHECK(contains(line, ":-"));
  CHECK(contains(line, "%"));
}

TEST_CASE("the README's tour transcript: animate samples/greeting.anim, then classify --all --format csv") {
  const TempDir dir;
  const std::string stream = (dir / "greeting.fap").string();
  REQUIRE(run_fapkit({"animate", (source_dir() / "samples/greeting.anim").string(), "-o", stream}).exit_code == 0);
  const CommandResult r = run_fapkit({"classify", "--all", "--format", "csv", stream});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out == fmt::format("input,expression,distance,intensity,second,second_distance\n"
                             "{0}[3..58],surprise,0.0032,0.700,fear,0.9113\n"
                             "{0}[73..95],anger,0.0195,0.601,fear,0.9414\n"
                             "{0}[109..140],joy,0.0518,0.598,fear,0.9575\n",
                             stream));
}

TEST_CASE("fap2fdt --all counts its frame column from 0 whatever the file's own numbers") {
  const TempDir dir;
  // Frames numbered 10, 11, 12 in the file.
  write_text(dir / "late.fap", "2.1 late 25 3\n" + mask_line({3}) + "\n10 50\n" + mask_line({3}) + "\n11 100\n" +
                                   mask_line({3}) + "\n12 150\n");
  const CommandResult r =
      run_fapkit({"fap2fdt", (dir / "late.fap").string(), "--all", "-q", "-o", (dir / "all.csv").string()});
  REQUIRE(r.exit_code == 0);
  const std::string all = read_text(dir / "all.csv");
  CHECK(all.find("\n0,1,") != std::string::npos);
  CHECK(all.find("\n2,16,") != std::string::npos);
  CHECK(all.find("\n10,") == std::string::npos);
}
