// fapkit warp, portrait and render --field from the command line: what they write, and every bad
// input refused with exit 1, one clear message and no output file.
#include <fmt/format.h>

#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/landmarks/pts_writer.hpp"
#include "fapkit/pictures/image.hpp"
#include "gif_frames.hpp"
#include "image_samples.hpp"
#include "refused_command.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

std::string smile_path() { return (source_dir() / "samples/smile.fdt").string(); }

// A portrait and its landmarks in a scratch folder.
struct Sample {
  TempDir dir;
  std::string image = (dir / "face.png").string(), landmarks = (dir / "face.pts").string();
  explicit Sample(int size = 256) {
    const auto made = run_fapkit({"portrait", "-o", image, "--size", std::to_string(size)});
    REQUIRE_MESSAGE(made.exit_code == 0, made.err);
  }
  std::vector<std::string> warp(const std::vector<std::string>& more, const std::string& input = {}) const {
    std::vector<std::string> args{"warp", input.empty() ? image : input, "--landmarks", landmarks, "--layout", "fp",
                                  smile_path()};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  }
};

}  // namespace

TEST_CASE("portrait: a PNG and its 84 landmarks") {
  Sample sample(200);
  const Image image = read_image(sample.image);
  CHECK(image.width == 200);
  CHECK(image.height == 200);
  CHECK(image.channels == 3);
  const auto sets = parse_landmarks(read_text(sample.landmarks), "face.pts");
  REQUIRE(sets.size() == 1);
  CHECK(sets[0].count() == 84);
  for (const auto& p : sets[0].points) {
    CHECK(p->x > 0);
    CHECK(p->x < 200);
    CHECK(-p->y > 0);
    CHECK(-p->y < 200);
  }
}

TEST_CASE("format_pts: what the .pts reader reads back, absent or infinite points refused") {
  const std::vector<std::optional<Vec2>> points{Vec2{12.5, 7.25}, Vec2{0.1, 1e-3}, Vec2{300, 200.125}};
  const auto sets = parse_landmarks(format_pts(points), "written.pts");
  REQUIRE(sets.size() == 1);
  REQUIRE(sets[0].points.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) CHECK(*sets[0].points[i] == Vec2{points[i]->x, -points[i]->y});  // y flipped up
  CHECK_THROWS_AS(format_pts({Vec2{1, 2}, std::nullopt}), InvalidArgument);
  CHECK_THROWS_AS(format_pts({Vec2{1, std::numeric_limits<double>::infinity()}}), InvalidArgument);
}

TEST_CASE("samples/face.png and face.pts are the default face's portrait, as fapkit portrait draws it") {
  // FAPKIT_UPDATE_SAMPLES=1 rewrites them. Pixels may differ by a grey level where another libm
  // rounds a shading term the other way; the landmarks are exact.
  const fs::path image = source_dir() / "samples/face.png", landmarks = source_dir() / "samples/face.pts";
  const char* update = std::getenv("FAPKIT_UPDATE_SAMPLES");
  if (update && std::string(update) == "1") {
    REQUIRE(run_fapkit({"portrait", "-o", image.string(), "--landmarks", landmarks.string()}).exit_code == 0);
    return;
  }
  Sample drawn(512);
  CHECK(read_text(landmarks) == read_text(drawn.landmarks));
  const Image shipped = read_image(image.string()), made = read_image(drawn.image);
  REQUIRE(shipped.pixels.size() == made.pixels.size());
  std::size_t different = 0;
  for (std::size_t i = 0; i < made.pixels.size(); ++i) {
    CHECK(std::abs(int(shipped.pixels[i]) - int(made.pixels[i])) <= 1);
    different += shipped.pixels[i] != made.pixels[i];
  }
  CHECK(different * 1000 < made.pixels.size());
}

TEST_CASE("warp: the picture, side by side, an animation, the check on stderr") {
  Sample sample;
  const std::string out = (sample.dir / "smile.png").string();
  const auto result = run_fapkit(sample.warp({"-o", out, "--intensity", "0.8", "--grid"}));
  REQUIRE_MESSAGE(result.exit_code == 0, result.err);
  CHECK(result.err.find("smile at intensity 0.8: largest displacement") != std::string::npos);
  CHECK(result.err.find("fold-free up to intensity 0.954") != std::string::npos);
  const Image warped = read_image(out);
  CHECK(warped.width == 256);
  CHECK(warped.height == 256);

  const std::string pair = (sample.dir / "pair.png").string();
  REQUIRE(run_fapkit(sample.warp({"-o", pair, "--intensity", "0.8", "--side-by-side", "-q"})).exit_code == 0);
  const Image both = read_image(pair);
  CHECK(both.width == 2 * 256 + 8);
  CHECK(both.height == 256);

  const auto clip = run_fapkit(sample.warp({"-o", (sample.dir / "clip.png").string(), "--intensity", "0.8", "--animate", "3", "-q"}));
  REQUIRE_MESSAGE(clip.exit_code == 0, clip.err);
  // The first frame is the neutral image, the last the full warp.
  CHECK(read_image((sample.dir / "clip-000.png").string()) == read_image(sample.image));
  CHECK(fs::exists(sample.dir / "clip-001.png"));
  const std::string full = (sample.dir / "full.png").string();
  REQUIRE(run_fapkit(sample.warp({"-o", full, "--intensity", "0.8", "-q"})).exit_code == 0);
  CHECK(read_image((sample.dir / "clip-002.png").string()) == read_image(full));
  CHECK_FALSE(fs::exists(sample.dir / "clip-003.png"));
  CHECK(run_fapkit(sample.warp({"-o", "-", "--animate", "3"})).exit_code == 2);
}

TEST_CASE("warp: --animate N -o OUT.gif loops neutral, full and back in one GIF") {
  Sample sample;
  const fs::path gif_path = sample.dir / "clip.gif";
  const auto clip = run_fapkit(sample.warp({"-o", gif_path.string(), "--intensity", "0.8", "--animate", "4", "-q"}));
  REQUIRE_MESSAGE(clip.exit_code == 0, clip.err);
  const DecodedGif gif = decode_gif(read_text(gif_path));
  REQUIRE(gif.frames.size() == 6);  // 2N - 2
  CHECK(gif.delays_ms == std::vector<int>(6, 80));  // 12.5 frames a second
  CHECK(read_text(gif_path).find("NETSCAPE2.0") != std::string::npos);
  // The way back repeats the way out, frame for frame.
  CHECK(gif.frames[1] == gif.frames[5]);
  CHECK(gif.frames[2] == gif.frames[4]);
  // Frame 0 is the neutral image, frame N - 1 the full warp, through a 256-colour palette.
  const std::string full = (sample.dir / "full.png").string();
  REQUIRE(run_fapkit(sample.warp({"-o", full, "--intensity", "0.8", "-q"})).exit_code == 0);
  CHECK(largest_difference(gif.frames[0], to_colour(read_image(sample.image))) <= 16);
  CHECK(largest_difference(gif.frames[3], to_colour(read_image(full))) <= 20);  // 18 at the last measure
  CHECK(gif.frames[0] != gif.frames[3]);

  // The rate, a name in capitals; no GIF to standard output, no --fps without a GIF.
  const fs::path fast = sample.dir / "FAST.GIF";
  REQUIRE(run_fapkit(sample.warp({"-o", fast.string(), "--animate", "2", "--intensity", "0.5", "--fps", "25", "-q"})).exit_code == 0);
  CHECK(decode_gif(read_text(fast)).delays_ms == std::vector<int>{40, 40});
  CHECK(run_fapkit(sample.warp({"-o", "-", "--animate", "3", "--fps", "25"})).exit_code == 2);
  CHECK(run_fapkit(sample.warp({"-o", (sample.dir / "x.png").string(), "--animate", "3", "--fps", "25"})).exit_code == 2);
  CHECK(run_fapkit(sample.warp({"-o", (sample.dir / "x.gif").string(), "--fps", "25"})).exit_code == 2);

  // A folder that does not exist: exit 1, nothing written.
  const fs::path missing = sample.dir / "missing" / "clip.gif";
  const auto failed = run_fapkit(sample.warp({"-o", missing.string(), "--intensity", "0.5", "--animate", "3", "-q"}));
  CAPTURE(failed.err);
  CHECK(failed.exit_code == 1);
  CHECK(failed.err.find(missing.string()) != std::string::npos);
  CHECK_FALSE(fs::exists(missing.parent_path()));
}

TEST_CASE("warp: the sample face as a GIF clip") {
  const fs::path samples = source_dir() / "samples";
  TempDir dir;
  const fs::path out = dir / "smile.gif";
  const auto result = run_fapkit({"warp", (samples / "face.png").string(), "--landmarks", (samples / "face.pts").string(),
                                  "--layout", "fp", (samples / "smile.fdt").string(), "--intensity", "0.5", "--animate",
                                  "5", "-o", out.string(), "-q"});
  REQUIRE_MESSAGE(result.exit_code == 0, result.err);
  const DecodedGif gif = decode_gif(read_text(out));
  REQUIRE(gif.frames.size() == 8);
  CHECK(gif.frames[0].width == 512);
  CHECK(gif.frames[0].height == 512);
}

TEST_CASE("warp: a field that folds is refused unless allowed") {
  Sample sample;
  const fs::path out = sample.dir / "folded.png";
  check_command_refused(run_fapkit(sample.warp({"-o", out.string()})),
                "the field folds the image (Jacobian determinant -0.0", out);
  const auto allowed = run_fapkit(sample.warp({"-o", out.string(), "--allow-folds"}));
  CHECK(allowed.exit_code == 0);
  CHECK(allowed.err.find("warning [W-WARP-FOLD]") != std::string::npos);
  CHECK(fs::exists(out));
}

TEST_CASE("warp: bad images give exit 1, a clear message, no output") {
  Sample sample;
  const fs::path out = sample.dir / "out.png";
  const std::string png = read_text(sample.image);
  const std::vector<std::pair<std::string, std::string>> cases{
      {png.substr(0, png.size() / 2), "truncated PNG: the data ends before the IEND chunk"},
      {"version: 1\nn_points: 84\n", "not a PNG or JPEG image"},
      {with_png_size(png, 60000, 60000), "PNG image of 60000x60000 pixels: more than the 67108864 pixels allowed"},
      {with_png_size(png, 0, 256), "PNG image of zero size (0x256)"},
      {"", "empty file"},
      {std::string("\xFF\xD8\xFF\xE0\x00\x10JFIF", 10), "truncated JPEG"},
  };
  for (const auto& [bytes, message] : cases) {
    CAPTURE(message);
    const fs::path bad = sample.dir / "bad.png";
    write_text(bad, bytes);
    const auto result = run_fapkit(sample.warp({"-o", out.string(), "--intensity", "0.5"}, bad.string()));
    check_command_refused(result, message, out);
    CHECK(result.err.find("bad.png") != std::string::npos);
  }
}

TEST_CASE("warp: landmarks outside the image or of another size, and landmarks not in pixels") {
  Sample sample;
  const fs::path out = sample.dir / "out.png";
  // The same landmarks on a smaller image: they reach outside it.
  const fs::path small = sample.dir / "small.png";
  write_png(gradient_image(128, 128, 3), small.string());
  check_command_refused(run_fapkit(sample.warp({"-o", out.string(), "--intensity", "0.5"}, small.string())),
                "landmarks lie outside the 128x128 image", out);
  // One landmark moved far outside.
  std::string pts = read_text(sample.landmarks);
  const auto first = pts.find("{\n") + 2;
  pts.replace(first, pts.find('\n', first) - first, "2400.5 130.25");
  write_text(sample.dir / "far.pts", pts);
  check_command_refused(run_fapkit({"warp", sample.image, "--landmarks", (sample.dir / "far.pts").string(), "--layout", "fp",
                            smile_path(), "-o", out.string(), "--intensity", "0.5"}),
                "1 of 84 landmarks lie outside the 256x256 image (landmark 0 at (2400.5, 130.2))", out);
  // A feature-point CSV is in fapkit's frame, not in pixels.
  write_text(sample.dir / "face.csv", "fp,x,y\n3.5,10,0\n3.6,-10,0\n2.1,0,-30\n4.1,3,8\n4.2,-3,8\n");
  check_command_refused(run_fapkit({"warp", sample.image, "--landmarks", (sample.dir / "face.csv").string(), smile_path(), "-o",
                            out.string()}),
                "fp-csv file holds points in fapkit's frame, not in image pixels", out);
}

TEST_CASE("render --field: one grid over the face and the contours carried by the field") {
  TempDir dir;
  const std::string svg = (dir / "field.svg").string();
  REQUIRE(run_fapkit({"render", smile_path(), "--field", "-o", svg}).exit_code == 0);
  const auto document = parse_xml(read_text(svg), "svg");
  CHECK(document.select_nodes("//*[@id='field-grid']").size() == 1);
  CHECK(document.select_nodes("//*[starts-with(@id, 'grid-')]").size() == 0);
  // Carried contours are cut finely: many more vertices than the points they pass through.
  const std::string d = document.select_node("//*[@id='deformed-contours']/*[1]").node().attribute("d").value();
  CHECK(std::count(d.begin(), d.end(), 'L') > 20);
  const auto plain = parse_xml(run_fapkit({"render", smile_path(), "-o", "-"}).out, "svg");
  CHECK(plain.select_nodes("//*[starts-with(@id, 'grid-')]").size() == 16);
  CHECK(run_fapkit({"render", "default", "--field", "-o", (dir / "face.svg").string()}).exit_code == 2);
}
