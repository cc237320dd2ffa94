#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>
#include <set>

#include "fap_text.hpp"
#include "fapkit/streams/fap_convert.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_validate.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

std::string joy() { return (corpus_dir() / "xface/Faps/joy.fap").string(); }

}  // namespace

TEST_CASE("info: dialect, version, fps, frames, duration, FAP ranges, quirks") {
  FAPKIT_REQUIRE_CORPUS();
  CommandResult r = run_fapkit({"info", joy()});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "dialect: MPEG-4 (68-entry masks)\n"));
  CHECK(contains(r.out, "version: 2.1\n"));
  CHECK(contains(r.out, "fps: 25\n"));
  CHECK(contains(r.out, "frames: 108 (header declares 108)\n"));
  CHECK(contains(r.out, "duration: 4.320 s\n"));
  CHECK(contains(r.out, "masked FAPs: 42\n"));
  CHECK(contains(r.out, "open_jaw"));
  CHECK(contains(r.out, "quirks: CRLF line endings; trailing whitespace"));
  CHECK(contains(r.err, "[W-CRLF]"));

  r = run_fapkit({"info", (corpus_dir() / "greta/bin/faps/AU Interpolation_1111.fap").string()});
  CHECK(contains(r.out, "dialect: Greta (69-entry masks)\n"));
  CHECK(contains(r.out, "name: AU Interpolation_1111.fap\n"));
}

TEST_CASE("validate: one summary line per file, exit 0 valid, --strict") {
  TempDir dir;
  write_text(dir / "good.fap", "2.1 x 25 1\n" + mask_line({3}) + "\n0 5\n");
  write_text(dir / "crlf.fap", "2.1 x 25 1\r\n" + mask_line({3}) + "\r\n0 5\r\n");
  write_text(dir / "rot.fap", "2.1 x 25 1\n" + mask_line({48}) + "\n0 400000\n");
  CommandResult r = run_fapkit({"validate", (dir / "good.fap").string(), (dir / "crlf.fap").string()});
  CHECK(r.exit_code == 0);
  CHECK(count_lines(r.out) == 2);
  r = run_fapkit({"validate", "--strict", (dir / "good.fap").string(), (dir / "crlf.fap").string()});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.out, "crlf.fap: invalid: "));
  r = run_fapkit({"validate", (dir / "rot.fap").string()});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.out, "rot.fap:3: [E-ROTATION]"));
}

TEST_CASE("every corpus file validates and round-trips exactly through convert") {
  FAPKIT_REQUIRE_CORPUS();
  TempDir dir;
  auto files = corpus_files(".fap");
  std::vector<std::string> args{"validate"};
  for (const auto& f : files) args.push_back(f.string());
  CommandResult all = run_fapkit(args);
  CHECK(all.exit_code == 0);
  CHECK(count_lines(all.out) == files.size());

  // Every file through the library's convert (the command's one call), in this process; the
  // command itself on the first file of each of the corpus's folders (a process a file made this
  // case take minutes under the sanitizers).
  std::set<fs::path> folders_run;
  std::size_t renumbered = 0, through_command = 0;
  for (const auto& path : files) {
    INFO(path.string());
    const auto out = (dir / "out.fap").string();
    const bool by_command = folders_run.insert(path.parent_path()).second;
    std::vector<std::string> warned;
    const auto convert = [&](bool keep) {
      if (by_command) {
        std::vector<std::string> command{"convert", path.string(), "-o", out};
        if (keep) command.push_back("--keep-frame-numbers");
        const CommandResult r = run_fapkit(command);
        REQUIRE(r.exit_code == 0);
        if (contains(r.err, "[W-RENUMBERED]")) warned.push_back("W-RENUMBERED");
        return;
      }
      FapConvertOptions options;
      options.write.keep_frame_numbers = keep;
      options.read.warnings = [](const Warning&) {};
      options.write.warnings = [&](const Warning& w) { warned.push_back(w.code); };
      convert_fap_file(path.string(), out, options);
    };
    through_command += by_command;
    convert(false);
    FapStream before = read_fap_file(path.string());
    FapStream after = read_fap_file(out);
    CHECK(after.dialect.mask68);
    CHECK_FALSE(after.dialect.crlf);
    CHECK(read_text(out).rfind("2.1 ", 0) == 0);
    // Frames numbered 0..n-1, with a warning exactly where that changed a number.
    REQUIRE(after.frames.size() == before.frames.size());
    bool changed = false;
    for (std::size_t i = 0; i < after.frames.size(); ++i) {
      changed = changed || before.frames[i].number != static_cast<long long>(i);
      CHECK(after.frames[i].number == static_cast<long long>(i));
      before.frames[i].number = after.frames[i].number;
    }
    CHECK(after.frames == before.frames);
    CHECK((std::count(warned.begin(), warned.end(), "W-RENUMBERED") == 1) == changed);
    renumbered += changed;

    // Kept on request: the same frames, numbers and all.
    warned.clear();
    convert(true);
    CHECK(read_fap_file(out).frames == read_fap_file(path.string()).frames);
    CHECK(std::count(warned.begin(), warned.end(), "W-RENUMBERED") == 0);
  }
  CHECK(through_command >= 3);  // xface, greta, semaine at least
  // The SEMAINE streams with millisecond numbers and the ones numbered from 1 or 65120.
  CHECK(renumbered > 0);
  MESSAGE(renumbered << " of " << files.size() << " corpus streams renumbered");
}

TEST_CASE("convert renumbers millisecond frames 0..n-1 and keeps them on request") {
  TempDir dir;
  const std::string m = mask_line({3});
  write_text(dir / "ms.fap", "2.1 ms 25 3\n" + m + "\n65120 1\n" + m + "\n65160 2\n" + m + "\n65200 3\n");
  CommandResult r = run_fapkit({"convert", (dir / "ms.fap").string(), "-o", (dir / "out.fap").string()});
  CHECK(r.exit_code == 0);
  CHECK(read_text(dir / "out.fap") == "2.1 ms 25 3\n" + m + "\n0 1\n" + m + "\n1 2\n" + m + "\n2 3\n");
  CHECK(count_occurrences(r.err, "[W-RENUMBERED]") == 1);
  CHECK(contains(r.err, "frame 65120 written as 0"));
  r = run_fapkit({"convert", (dir / "ms.fap").string(), "-o", (dir / "kept.fap").string(), "--keep-frame-numbers"});
  CHECK(r.exit_code == 0);
  CHECK_FALSE(contains(r.err, "W-RENUMBERED"));
  CHECK(contains(read_text(dir / "kept.fap"), "\n65200 3\n"));
  CHECK(run_fapkit({"convert", (dir / "ms.fap").string(), "-o", (dir / "x.fap"), "--keep-frame-numbers", "--fps", "50"})
            .exit_code == 2);
}

// Greta's FAPFileReader reads every `--dialect greta` output of the corpus with every value
// identical; this pins that format byte for byte: header, 69-entry masks (the 69th 0), each
// token followed by one space, frames 0..n-1, FAP 1 / FAP 2 as single values only.
TEST_CASE("convert --dialect greta writes exactly the format Greta's reader takes") {
  TempDir dir;
  write_text(dir / "in.fap", "2.1 C:\\a b\\joy 25 2 \r\n" + mask_line({1, 3, 48}) + " \r\n1 3 7 40 1 -12 3000 \r\n" +
                                 mask_line({2, 4}) + " \r\n2 5 9 \r\n");
  CommandResult r =
      run_fapkit({"convert", (dir / "in.fap").string(), "-o", (dir / "g.fap").string(), "--dialect", "greta"});
  CHECK(r.exit_code == 0);
  const std::string expected = "2.1 C:\\a_b\\joy 25 2\n" + mask_line({3, 48}, 69) + " \n0 -12 3000 \n" +
                               mask_line({2, 4}, 69) + " \n1 5 9 \n";
  CHECK(read_text(dir / "g.fap") == expected);
  CHECK(contains(r.err, "[W-GRETA-RECORD]"));
  CHECK(contains(r.err, "[W-RENUMBERED]"));
}

TEST_CASE("convert --dialect greta and --fps") {
  FAPKIT_REQUIRE_CORPUS();
  TempDir dir;
  auto greta = (dir / "g.fap").string();
  CHECK(run_fapkit({"convert", joy(), "-o", greta, "--dialect", "greta"}).exit_code == 0);
  FapStream g = read_fap_file(greta);
  CHECK(g.dialect.mask69);
  CHECK(g.frames == read_fap_file(joy()).frames);

  auto fifty = (dir / "50.fap").string();
  CHECK(run_fapkit({"convert", joy(), "-o", fifty, "--fps", "50"}).exit_code == 0);
  FapStream f = read_fap_file(fifty);
  CHECK(f.header.fps == 50);
  CHECK(f.frames.size() == 2 * 107 + 1);
  CHECK(run_fapkit({"convert", joy(), "-o", fifty, "--dialect", "xface"}).exit_code == 2);
}

TEST_CASE("compare: identical within 0, a changed value exceeds") {
  TempDir dir;
  write_text(dir / "a.fap", "2.1 a 25 2\n" + mask_line({3}) + "\n0 10\n" + mask_line({3}) + "\n1 20\n");
  write_text(dir / "b.fap", "2.1 b 25 2\n" + mask_line({3}) + "\n0 10\n" + mask_line({3}) + "\n1 25\n");
  CommandResult same = run_fapkit({"compare", (dir / "a.fap").string(), (dir / "a.fap").string()});
  CHECK(same.exit_code == 0);
  CommandResult differ = run_fapkit({"compare", (dir / "a.fap").string(), (dir / "b.fap").string()});
  CHECK(differ.exit_code == 1);
  CHECK(contains(differ.out, "frames: 2 in A, 2 in B, 2 in common"));
  CHECK(contains(differ.out, "frame 1: FAP 3 (open_jaw) differs by 5"));
  CHECK(run_fapkit({"compare", (dir / "a.fap").string(), (dir / "b.fap").string(), "--tolerance", "5"}).exit_code == 0);
}

TEST_CASE("a file of another kind given as a stream is named for what it is") {
  const TempDir out;
  const std::string smile = (source_dir() / "samples" / "smile.fdt").string();
  const std::string face = (source_dir() / "samples" / "face.pts").string();
  for (const auto& [path, what] : {std::pair{smile, "this is an FDT (XML), not a FAP stream"},
                                   std::pair{face, "this is a landmark set (.pts), not a FAP stream"}}) {
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"info", path}, {"validate", path}, {"convert", path, "-o", (out / "x.fap").string()},
          {"fap2fdt", path, "-o", (out / "x.fdt").string()}, {"compare", path, path},
          {"expand", path, "-o", (out / "x.fap").string()}}) {
      INFO(fmt::format("{}", fmt::join(command, " ")));
      const CommandResult r = run_fapkit(command);
      CHECK(r.exit_code == 1);
      CHECK(contains(r.out + r.err, path + ": " + (command[0] == "validate" ? "[E-PARSE] " : "") + what));
      CHECK(std::filesystem::is_empty(out.path()));
    }
  }
  CHECK(contains(run_fapkit({"validate", smile}).out, "(1 error, 0 warnings)"));
}

TEST_CASE("validate FOLDER: warnings summarised by code, --verbose lists them per file") {
  TempDir dir;
  write_text(dir / "a_crlf.fap", "2.1 x 25 1\r\n" + mask_line({3}) + "\r\n0 5\r\n");
  write_text(dir / "b_crlf.fap", "2.1 x 25 2\r\n" + mask_line({3}) + "\r\n0 -5\r\n" + mask_line({3}) + "\r\n1 -6\r\n");
  write_text(dir / "c_rot.fap", "2.1 x 25 1\n" + mask_line({48}) + "\n0 400000\n");
  CommandResult r = run_fapkit({"validate", dir.path().string()});
  CHECK(r.exit_code == 1);
  CHECK(count_lines(r.out) == 3);
  const std::string a = (dir / "a_crlf.fap").string(), b = (dir / "b_crlf.fap").string();
  const std::string c = (dir / "c_rot.fap").string();
  CHECK(r.err == "W-CRLF: 2 files, 2 occurrences; first " + a + ":1:11: CRLF line endings\n"
                 "W-UNIDIRECTIONAL: 1 file, 2 occurrences; first " + b +
                     ":3: a unidirectional FAP below 0 (real files do this, e.g. Xface's lift_cheek): "
                     "frame 0: open_jaw (FAP 3) = -5\n"
                 "E-ROTATION: 1 file, 1 occurrence; first " + c +
                     ":3: a rotation FAP beyond +-pi (314159 AU): frame 0: head_pitch (FAP 48) = 400000 AU\n"
                 "3 files: 2 valid, 1 invalid\n");

  CommandResult verbose = run_fapkit({"validate", "--verbose", dir.path().string()});
  CHECK(verbose.out == r.out);
  CHECK(count_occurrences(verbose.err, "warning [W-CRLF]") == 2);
  CHECK(contains(verbose.err, b + ":3: warning [W-UNIDIRECTIONAL]: "));
  CHECK(contains(verbose.err, "(2 times)\n"));
  CHECK(contains(verbose.err, c + ":3: error [E-ROTATION]: "));
  CHECK_FALSE(contains(verbose.err, "occurrences; first"));
}

TEST_CASE("validate --format json: one record per file with its errors and warnings") {
  TempDir dir;
  write_text(dir / "a_crlf.fap", "2.1 x 25 1\r\n" + mask_line({3}) + "\r\n0 5\r\n");
  write_text(dir / "b_bad.fap", "2.1 x 25 1\n" + mask_line({3}) + "\n0 \"quoted\"\n");
  CommandResult r = run_fapkit({"validate", "--format", "json", dir.path().string()});
  CHECK(r.exit_code == 1);
  const std::string a = (dir / "a_crlf.fap").string(), b = (dir / "b_bad.fap").string();
  CHECK(r.out == "[\n"
                 "{\"path\": \"" + a + "\", \"valid\": true, \"frames\": 1, \"errors\": [], \"warnings\": "
                 "[{\"code\": \"W-CRLF\", \"line\": 1, \"column\": 11, \"message\": \"CRLF line endings\", "
                 "\"occurrences\": 1}]},\n"
                 "{\"path\": \"" + b + "\", \"valid\": false, \"frames\": 0, \"errors\": [{\"code\": \"E-PARSE\", "
                 "\"line\": 3, \"column\": 3, \"message\": \"expected a number, found '\\\"quoted\\\"'\", "
                 "\"occurrences\": 1}], \"warnings\": []}\n"
                 "]\n");
  CHECK(r.err == "2 files: 1 valid, 1 invalid\n");
  CommandResult strict = run_fapkit({"validate", "--format", "json", "--strict", (dir / "a_crlf.fap").string()});
  CHECK(strict.exit_code == 1);
  CHECK(contains(strict.out, "\"valid\": false"));
  CHECK(strict.err.empty());
}

TEST_CASE("validate on the corpus: one line per code with its files, parseable JSON") {
  FAPKIT_REQUIRE_CORPUS();
  const auto files = corpus_files(".fap");
  // The expected tally, from the library's reports of each file.
  std::map<std::string, std::set<std::string>> files_with;
  std::size_t findings = 0;
  for (const auto& path : files)
    for (const Finding& f : validate_fap_file(path.string()).findings) {
      files_with[std::string(f.id())].insert(path.string());
      ++findings;
    }
  CommandResult r = run_fapkit({"validate", corpus_dir().string()});
  CHECK(r.exit_code == 0);
  CHECK(count_lines(r.out) == files.size());
  CHECK(count_lines(r.err) == files_with.size() + 1);
  CHECK_FALSE(contains(r.err, "warning ["));
  for (const auto& entry : files_with) {  // not a structured binding: INFO captures it, which clang 14 refuses
    const std::string& code = entry.first;
    const std::set<std::string>& with = entry.second;
    INFO(code);
    CHECK(contains(r.err, fmt::format("{}: {} file{}, ", code, with.size(), with.size() == 1 ? "" : "s")));
  }
  CHECK(contains(r.err, fmt::format("{} files: {} valid, 0 invalid\n", files.size(), files.size())));

  CommandResult verbose = run_fapkit({"validate", "-v", corpus_dir().string()});
  CHECK(count_occurrences(verbose.err, ": warning [") == findings);

  CommandResult json = run_fapkit({"validate", "--format", "json", corpus_dir().string()});
  CHECK(json.exit_code == 0);
  CHECK(count_occurrences(json.out, "{\"path\": ") == files.size());
  TempDir dir;
  write_text(dir / "out.json", json.out);
  const std::string check = "python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); "
                            "sys.exit(0 if len(d) == int(sys.argv[2]) and all(r[\"valid\"] for r in d) else 1)' " +
                            (dir / "out.json").string() + " " + std::to_string(files.size());
  if (std::system("python3 -c '' 2>/dev/null") == 0) CHECK(std::system(check.c_str()) == 0);
}
