// The landmark commands: landmarks2fdt, track2fap, track2fdt on the fixtures and the sample
// track, and a user's layout file (malformed landmark files: tests/cli/test_malformed_cli.cpp).
#include <fmt/format.h>

#include <algorithm>

#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/landmarks/landmark_writer.hpp"
#include "fapkit/model/fdt.hpp"
#include "landmark_faces.hpp"
#include "landmark_track.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

std::string fixture(const std::string& name) { return landmark_data_path(name); }
std::string sample_track() { return (source_dir() / "samples/smile-track.csv").string(); }

// ibug68 with two more landmarks, 68 and 69, that are the pupils: a user's layout file, made from
// the built-in one.
std::string layout_with_pupils() {
  std::string text = read_text(source_dir() / "specs/layouts/ibug68.xml");
  text.replace(text.find("name=\"ibug68\" points=\"68\""), 25, "name=\"pupils70\" points=\"70\"");
  text.replace(text.find("from=\"36 39\""), 12, "from=\"68\"");
  text.replace(text.find("from=\"42 45\""), 12, "from=\"69\"");
  return text;
}

std::vector<Vec2> with_pupils(std::vector<Vec2> points, const Face& face) {
  points.push_back(frontal(*face.at("3.6")));
  points.push_back(frontal(*face.at("3.5")));
  return points;
}

}  // namespace

TEST_CASE("landmarks2fdt: a pair of files in two formats, a fit report, a table") {
  TempDir dir;
  const CommandResult r = run_fapkit({"landmarks2fdt", fixture("default68.pts"), fixture("smile68.txt"), "-o",
                                      (dir / "smile.fdt").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.err, "region points rank  condition  rms residual  min det J      ridge  model"));
  CHECK(contains(r.err, "layout ibug68"));
  const Fdt table = read_fdt((dir / "smile.fdt").string());
  CHECK(table.expression == "smile68");
  // The 68-point pupils are the eye corners' midpoints: close to Table I, not equal.
  for (int region : {12, 13}) CHECK(parameter_error(table.region(region), table_one().region(region)) < 0.2);

  CHECK(run_fapkit({"landmarks2fdt", fixture("default68.pts"), "-o", (dir / "x.fdt").string()}).exit_code == 2);
  CHECK(!fs::exists(dir / "x.fdt"));
}

TEST_CASE("landmarks2fdt --layout FILE --exact: a user's layout with true pupils recovers Table I") {
  TempDir dir;
  write_text(dir / "pupils70.xml", layout_with_pupils());
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  const LandmarkFrame smiling = deformed(neutral, layout, table_one(), pupil_frame(default_face()));
  write_text(dir / "n.pts", pts_text(with_pupils(present(neutral), default_face()), {}, 12));
  write_text(dir / "s.pts", pts_text(with_pupils(present(smiling), default_face()), {}, 12));
  const CommandResult r = run_fapkit({"landmarks2fdt", (dir / "n.pts").string(), (dir / "s.pts").string(), "--layout",
                                      (dir / "pupils70.xml").string(), "-o", (dir / "t.fdt").string(), "-q", "--exact"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Fdt table = read_fdt((dir / "t.fdt").string());
  for (int region : {10, 11, 12, 13}) CHECK(parameter_error(table.region(region), table_one().region(region)) < 1e-6);
  // Without the layout the 70 points are no known layout.
  const CommandResult unknown =
      run_fapkit({"landmarks2fdt", (dir / "n.pts").string(), (dir / "s.pts").string(), "-o", (dir / "u.fdt").string()});
  CHECK(unknown.exit_code == 1);
  CHECK(contains(unknown.err, "n.pts:74: 70 landmarks: no layout has that many"));
  // The option is the command's advice, added to the library's message (which names none).
  CHECK(contains(unknown.err, "needs its layout file: give --layout FILE"));
  CHECK(!fs::exists(dir / "u.fdt"));
}

TEST_CASE("landmarks2fdt: feature-point files, a sequence's frame, two subjects' mean +- std") {
  TempDir dir;
  CommandResult r = run_fapkit({"landmarks2fdt", fixture("default-fp.csv"), fixture("smile-fp-sequence.csv"), "--frame", "2",
                                "-o", (dir / "fp.fdt").string(), "--expression", "smile"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.err, "set 2 (frame 2"));
  const Fdt fp = read_fdt((dir / "fp.fdt").string());
  CHECK(fp.expression == "smile");
  for (int region : {12, 13}) CHECK(parameter_error(fp.region(region), table_one().region(region)) < 1e-6);
  // Without --frame: the apex of the sequence, its last frame.
  r = run_fapkit({"landmarks2fdt", fixture("default-fp.csv"), fixture("smile-fp-sequence.csv"), "-o", (dir / "apex.fdt").string()});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.err, "apex, set 2"));
  // Two subjects (here: two layouts of one face): the mean and the std over their tables.
  r = run_fapkit({"landmarks2fdt", fixture("default-fp.csv"), fixture("smile-fp.csv"), fixture("default68.pts"),
                  fixture("smile68.pts"), "-o", (dir / "mean.fdt").string(), "-q"});
  REQUIRE(r.exit_code == 0);
  const Fdt mean = read_fdt((dir / "mean.fdt").string());
  CHECK(mean.subjects == 2);
  REQUIRE(mean.std_dev);
  CHECK((*mean.std_dev)[11][3] > 0);
}

TEST_CASE("track2fap: the sample track to a strictly valid stream, both routes, the player plays it") {
  TempDir dir;
  CommandResult r = run_fapkit({"track2fap", sample_track(), "-o", (dir / "smile.fap").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.err, "121 frames (0 rows skipped), layout ibug68, 30 fps from the timestamps"));
  CHECK(contains(r.err, "the track opens at rest for "));
  CHECK(contains(r.err, " of the first 60 frames; of them the least deformed"));
  CHECK(contains(r.err, "head rotation (FAPs 48-50), eye rotations (FAPs 23-26)"));
  CHECK(run_fapkit({"validate", "--strict", (dir / "smile.fap").string()}).exit_code == 0);
  r = run_fapkit({"player", (dir / "smile.fap").string(), "-o", (dir / "smile.html").string()});
  CHECK(r.exit_code == 0);
  CHECK(fs::exists(dir / "smile.html"));

  r = run_fapkit({"track2fap", sample_track(), "-o", (dir / "direct.fap").string(), "--direct", "--neutral-frame", "0",
                  "--fps", "25"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.err, "25 fps"));
  CHECK(contains(r.err, "neutral: frame 0 (number 1, line 2)"));
  CHECK(contains(r.err, "in its own FAPU"));
  CHECK(run_fapkit({"validate", "--strict", (dir / "direct.fap").string()}).exit_code == 0);

  // A neutral file of another layout is refused.
  r = run_fapkit({"track2fap", sample_track(), "-o", (dir / "other.fap").string(), "--neutral", fixture("default-fp.csv")});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "the neutral has layout fp"));
  CHECK(!fs::exists(dir / "other.fap"));
}

TEST_CASE("track2fdt: every frame, the apex, the plateau") {
  TempDir dir;
  CommandResult r = run_fapkit({"track2fdt", sample_track(), "--all", "-o", (dir / "all.csv").string()});
  REQUIRE(r.exit_code == 0);
  const std::string all = read_text(dir / "all.csv");
  CHECK(std::count(all.begin(), all.end(), '\n') == 1 + 16 * 121);
  // The frame column counts from 0, as fap2fdt --all's and --frame N do (OpenFace numbers from 1).
  CHECK(all.starts_with("frame,region,a1,a2,a3,a4,a5,a6,b1,b2,b3,b4,b5,b6\n0,1,"));
  CHECK(all.find("\n120,16,") != std::string::npos);
  CHECK(all.find("\n121,") == std::string::npos);
  // Fitted on one thread or three, in chunks: the same file, and the frames the apex gives.
  for (const char* jobs : {"1", "3"}) {
    REQUIRE(run_fapkit({"track2fdt", sample_track(), "--all", "-j", jobs, "-o", (dir / "j.csv").string()}).exit_code == 0);
    CHECK(read_text(dir / "j.csv") == all);
  }
  CHECK(run_fapkit({"track2fdt", sample_track(), "-j", "2", "-o", (dir / "j.fdt").string()}).exit_code == 2);  // --all only
  for (const char* choice : {"--apex", "--plateau"}) {
    r = run_fapkit({"track2fdt", sample_track(), choice, "-o", (dir / "t.fdt").string()});
    INFO(choice << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(contains(r.err, choice == std::string("--apex") ? "apex, frame" : "plateau median of frames"));
    CHECK(read_fdt((dir / "t.fdt").string()).expression == "smile-track");
  }
}

TEST_CASE("track2fdt takes fap2fdt's frame options, the plateau of standard input in one pass") {
  TempDir dir;
  CommandResult r = run_fapkit({"track2fdt", sample_track(), "--frame", "75", "-o", (dir / "f.fdt").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.err, "frame index 75"));
  r = run_fapkit({"track2fdt", sample_track(), "--frame", "121", "-o", (dir / "past.fdt").string()});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "frame 121 is past the last frame (120)"));
  CHECK(!fs::exists(dir / "past.fdt"));
  CHECK(run_fapkit({"track2fdt", sample_track(), "--all", "--frame", "3", "-o", (dir / "x.csv").string()}).exit_code == 2);
  REQUIRE(run_fapkit({"track2fdt", sample_track(), "--plateau", "-q", "-o", (dir / "file.fdt").string()}).exit_code == 0);
  const auto quoted = [](const std::string& path) { return "'" + path + "'"; };  // test paths hold no quote
  const std::string command = quoted(FAPKIT_BIN) + " track2fdt - --plateau -q -o " + quoted((dir / "stdin.fdt").string()) +
                              " < " + quoted(sample_track());
  REQUIRE(std::system(command.c_str()) == 0);
  CHECK(read_fdt((dir / "stdin.fdt").string()).regions == read_fdt((dir / "file.fdt").string()).regions);
}

TEST_CASE("render draws landmark files: every point in its region's colour, the regions, the pupils") {
  TempDir dir;
  CommandResult r = run_fapkit({"render", fixture("smile68.pts"), "--labels", "-o", (dir / "set.svg").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto svg = parse_xml(read_text(dir / "set.svg"), "svg");
  auto count = [&](const char* cls) {
    std::size_t n = 0;
    for (const auto& node : svg.select_nodes(fmt::format("//*[@class='{}']", cls).c_str())) (void)node, ++n;
    return n;
  };
  CHECK(count("landmark") == 68);
  CHECK(count("pupil") == 2);
  CHECK(count("region") == 16);
  std::size_t feature_points = 0;
  for (const LayoutLandmark& landmark : builtin_layout("ibug68").landmarks) feature_points += landmark.feature_point >= 0;
  CHECK(count("fp-landmark") == feature_points);
  CHECK(count("label") == 68);
  CHECK(svg.select_node("//*[@id='landmark-48']"));
  CHECK(contains(read_text(dir / "set.svg"), "layout ibug68 (68 points)"));

  // One set of a track; --apex is for FAP streams.
  r = run_fapkit({"render", sample_track(), "--frame", "75", "-o", (dir / "track.svg").string()});
  REQUIRE(r.exit_code == 0);
  CHECK(contains(read_text(dir / "track.svg"), "set 75 (frame 76, line 77)"));
  CHECK(run_fapkit({"render", sample_track(), "--apex", "-o", (dir / "apex.svg").string()}).exit_code == 2);
  CHECK(!fs::exists(dir / "apex.svg"));
}

TEST_CASE("fdt apply: every landmark format is written back in its own format, deformed by the table") {
  const LandmarkLayout& layout = builtin_layout("ibug68");
  // The default face's 68 landmarks in pixels of a 400x400 image.
  LandmarkFrame neutral = ibug68_on(default_face());
  for (auto& p : neutral.points) p = Vec2{200 + 2.5 * p->x, -(260 - 2.5 * p->y)};
  const LandmarkFrame expected = apply_fdt(table_one(), neutral, layout, 0.5);
  const TempDir dir;
  write_text(dir / "smile.fdt", read_text(source_dir() / "samples/smile.fdt"));
  const LandmarkWriteOptions image{ImageSize{400, 400}};
  for (const auto& [format, name] : std::vector<std::pair<LandmarkFormat, std::string>>{
           {LandmarkFormat::pts, "in.pts"},
           {LandmarkFormat::xy, "in_landmarks.txt"},
           {LandmarkFormat::openface, "in.csv"},
           {LandmarkFormat::mediapipe_json, "in.json"},
           {LandmarkFormat::mediapipe_text, "in.pbtxt"}}) {
    INFO(to_string(format));
    write_text(dir / name, format_landmarks(neutral, format, image));
    const std::string out = (dir / ("out-" + name)).string();
    std::vector<std::string> args{"fdt", "apply", (dir / "smile.fdt").string(), (dir / name).string(), "-o", out,
                                  "--intensity", "0.5"};
    if (format == LandmarkFormat::mediapipe_json || format == LandmarkFormat::mediapipe_text)
      args.insert(args.end(), {"--image-size", "400x400"});
    const CommandResult result = run_fapkit(args);
    REQUIRE_MESSAGE(result.exit_code == 0, result.err);
    LandmarkInput input;
    input.read.frontalise = false;
    input.read.image_size = ImageSize{400, 400};
    const LandmarkFileSet back = read_landmark_set(out, input);
    CHECK(back.format == format);
    double worst = 0;
    for (std::size_t i = 0; i < expected.points.size(); ++i) worst = std::max(worst, norm(*back.frame.points[i] - *expected.points[i]));
    CHECK(worst < 1e-6);
  }
  // Feature-point CSVs: in fapkit's frame, present points only.
  const LandmarkFrame fp = [] {
    LandmarkFrame frame;
    frame.points.assign(feature_point_count, std::nullopt);
    for (int i = 0; i < feature_point_count; ++i)
      if (const auto& p = default_face().points[std::size_t(i)]) frame.points[std::size_t(i)] = frontal(*p);
    return frame;
  }();
  write_text(dir / "fp.csv", format_landmarks(fp, LandmarkFormat::fp_csv));
  const CommandResult result = run_fapkit({"fdt", "apply", (dir / "smile.fdt").string(), (dir / "fp.csv").string(), "-o",
                                           (dir / "fp-out.csv").string()});
  REQUIRE_MESSAGE(result.exit_code == 0, result.err);
  CHECK(read_text(dir / "fp-out.csv").rfind("fp,x,y\n", 0) == 0);
  // Bad input: no output file.
  const CommandResult bad = run_fapkit({"fdt", "apply", (dir / "smile.fdt").string(), (dir / "smile.fdt").string(), "-o",
                                        (dir / "never.pts").string()});
  CHECK(bad.exit_code == 1);
  CHECK_FALSE(fs::exists(dir / "never.pts"));
}

TEST_CASE("classify has both a trained --model and a --shape-model for photographs (two --model options crashed it)") {
  const CommandResult r = run_fapkit({"classify", "--help"});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "--model"));
  CHECK(contains(r.out, "--shape-model"));
  CHECK(run_fapkit({"info", "--help"}).exit_code == 0);
}
