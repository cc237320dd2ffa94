// The commands answer alike where they do alike: every output's name says its format and its
// folder must exist, refused before any work and with nothing written (issue: one operation,
// one place). One table of cases, so that a new command is added to it.
#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"

using namespace fapkit::test;

namespace {

std::string sample(const std::string& name) { return (source_dir() / "samples" / name).string(); }
std::string wave() { return (test_data() / "wave.fap").string(); }

struct OutputCase {
  std::vector<std::string> args;  // the command and its inputs; "-o OUT" is appended
  std::string right_name;         // an output name the command takes
  std::string wrong_name;         // one whose extension says another format
};

std::vector<OutputCase> output_cases() {
  return {
      {{"convert", wave()}, "o.fap", "o.csv"},
      {{"fdt2fap", sample("smile.fdt")}, "o.fap", "o.txt"},
      {{"fap2fdt", wave(), "--apex"}, "o.fdt", "o.json"},
      {{"fap2fdt", wave(), "--all"}, "o.csv", "o.fdt"},
      {{"landmarks2fdt", sample("face.pts"), sample("face.pts")}, "o.fdt", "o.png"},
      {{"fdt", "mean", sample("smile.fdt"), sample("smile.fdt")}, "o.fdt", "o.fap"},
      {{"fdt", "apply", sample("smile.fdt"), sample("face.pts")}, "o.pts", "o.png"},
      {{"track2fap", sample("smile-track.csv")}, "o.fap", "o.csv"},
      {{"track2fdt", sample("smile-track.csv"), "--apex"}, "o.fdt", "o.fap"},
      {{"player", wave()}, "o.html", "o.svg"},
      {{"render", sample("smile.fdt")}, "o.svg", "o.png"},
      {{"animate", sample("greeting.anim")}, "o.fap", "o.gif"},
      {{"portrait"}, "o.png", "o.jpg"},
      {{"warp", sample("face.png"), "--landmarks", sample("face.pts"), "--layout", "fp", sample("smile.fdt")}, "o.png", "o.jpg"},
      {{"landmarks", sample("face.png")}, "o.pts", "o.json"},
      {{"track", (test_data() / "video" / "tiny.mp4").string()}, "o.csv", "o.fap"},
  };
}

std::string joined(const std::vector<std::string>& args) {
  std::string text;
  for (const std::string& arg : args) text += arg + " ";
  return text;
}

}  // namespace

TEST_CASE("every command refuses an output name of another format, and one in a folder that does not exist") {
  const TempDir dir;
  for (const OutputCase& c : output_cases()) {
    CAPTURE(joined(c.args));
    std::vector<std::string> wrong = c.args;
    wrong.insert(wrong.end(), {"-o", (dir / c.wrong_name).string()});
    const CommandResult named = run_fapkit(wrong);
    CHECK(named.exit_code == 1);
    CHECK(contains(named.err, "would say another format"));
    CHECK_FALSE(fs::exists(dir / c.wrong_name));

    std::vector<std::string> missing = c.args;
    missing.insert(missing.end(), {"-o", (dir / "absent" / c.right_name).string()});
    const CommandResult folder = run_fapkit(missing);
    CHECK(folder.exit_code == 1);
    CHECK(contains(folder.err, "does not exist (make it first)"));
    CHECK_FALSE(fs::exists(dir / "absent"));
  }
}

TEST_CASE("fdt apply writes the format it read, and the format an output named .csv or .pts asks for is checked against it") {
  const TempDir dir;
  const CommandResult as_read = run_fapkit({"fdt", "apply", sample("smile.fdt"), sample("face.pts"), "-o", (dir / "a.pts").string()});
  CHECK(as_read.exit_code == 0);
  CHECK(read_text(dir / "a.pts").starts_with("version: 1"));
  const CommandResult other = run_fapkit({"fdt", "apply", sample("smile.fdt"), sample("face.pts"), "-o", (dir / "a.csv").string()});
  CHECK(other.exit_code == 1);
  CHECK(contains(other.err, "the landmark format it read (pts)"));
}

TEST_CASE("expressions build and train make their folder but not its parent, and refuse a file in its place") {
  const TempDir dir;
  write_text(dir / "plain", "x");
  const CommandResult on_file = run_fapkit({"expressions", "train", "--pairs", (dir / "none.csv").string(), "-o", (dir / "plain").string()});
  CHECK(on_file.exit_code == 1);
  CHECK(contains(on_file.err, "this is a file, not a folder to write the tables into"));
  const CommandResult nested = run_fapkit({"expressions", "build", (dir / "corpus").string(), "-o", (dir / "a" / "b").string()});
  CHECK(nested.exit_code == 1);
  CHECK(contains(nested.err, "does not exist (make it first)"));
  CHECK_FALSE(fs::exists(dir / "a"));
}

TEST_CASE("the shape predictor's model is --shape-model in every command, and landmarks and track also take --model") {
  for (const std::string command : {"landmarks", "track", "track2fap", "track2fdt", "landmarks2fdt", "warp", "classify", "aus"}) {
    CAPTURE(command);
    const CommandResult help = run_fapkit({command, "--help"});
    REQUIRE(help.exit_code == 0);
    CHECK(contains(help.out, "--shape-model"));
  }
  CHECK(contains(run_fapkit({"landmarks", "--help"}).out, "--shape-model,--model"));
}
