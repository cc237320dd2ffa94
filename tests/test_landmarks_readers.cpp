// Landmark readers: each format, told by its content, flipped to y up (so that a set normalised by
// its pupils is the face it was made from), OpenFace's column sets, skipped rows, frontalisation,
// head rotation and gaze, the streaming sequence reader, and the real files of the corpus.
#include <cmath>
#include <sstream>

#include "fapkit/core/file_kind.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/landmark_writer.hpp"
#include "fapkit/landmarks/track_source.hpp"
#include "landmark_faces.hpp"
#include "landmark_files.hpp"
#include "landmark_malformed.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

std::vector<Warning> warnings_of(const std::string& text, LandmarkReadOptions options = {}) {
  std::vector<Warning> seen;
  options.warnings = [&](const Warning& w) { seen.push_back(w); };
  parse_landmarks(text, "w", options);
  return seen;
}

// The largest distance between the two sets' points once each is normalised by its own pupils.
double normalised_gap(const LandmarkFrame& a, const LandmarkFrame& b, const LandmarkLayout& layout) {
  REQUIRE(a.points.size() == b.points.size());
  const PupilFrame pa = landmark_pupil_frame(a, layout), pb = landmark_pupil_frame(b, layout);
  double gap = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i]) gap = std::max(gap, norm(pa.forward(*a.points[i]) - pb.forward(*b.points[i])));
  return gap;
}

const LandmarkLayout& ibug68() { return builtin_layout("ibug68"); }

}  // namespace

TEST_CASE("formats are told by content") {
  CHECK(detect_landmark_format("version: 1\nn_points: 68\n{\n", "f") == LandmarkFormat::pts);
  CHECK(detect_landmark_format("{\n1 2\n}\n", "f") == LandmarkFormat::pts);
  CHECK(detect_landmark_format("   2.1779878e+02   2.1708728e+02\n", "f") == LandmarkFormat::xy);
  CHECK(detect_landmark_format("fp,x,y\n", "f") == LandmarkFormat::fp_csv);
  CHECK(detect_landmark_format("fp, x, y, z\n", "f") == LandmarkFormat::fp_csv);
  CHECK(detect_landmark_format("frame,fp,x,y\n", "f") == LandmarkFormat::fp_sequence);
  CHECK(detect_landmark_format("frame, timestamp, confidence, success, x_0\n", "f") == LandmarkFormat::openface);
  CHECK(detect_landmark_format("face, confidence, x_0, y_0\n", "f") == LandmarkFormat::openface);
  CHECK(detect_landmark_format("# proto-file: x\n# c\nlandmark {\n", "f") == LandmarkFormat::mediapipe_text);
  CHECK(detect_landmark_format("  {\"landmark\": []}", "f") == LandmarkFormat::mediapipe_json);
  CHECK(detect_landmark_format("\xEF\xBB\xBF" "fp,x,y\n", "f") == LandmarkFormat::fp_csv);
  CHECK_THROWS_WITH_AS(detect_landmark_format("\n\nhello world\n", "f"), doctest::Contains("f:3:1: not a landmark file"),
                       ParseError);
  CHECK_THROWS_WITH_AS(detect_landmark_format("", "f"), doctest::Contains("empty"), ParseError);
  // The one file detector names files of other kinds, both ways.
  CHECK_THROWS_WITH_AS(detect_landmark_format("2.1 joy 25 1\n", "joy.fap"),
                       doctest::Contains("joy.fap: this is a FAP stream, not a landmark file"), ParseError);
  CHECK(detect_file_kind("frame, timestamp, confidence, success, x_0\n").name == "landmarks_openface");
  std::string zeros = "0";
  for (int fap = 2; fap <= 68; ++fap) zeros += " 0";
  // A regression: a damaged FAP header of two numbers is not an "x y" line when a mask line follows.
  CHECK(detect_file_kind("2.1 25\n" + zeros + "\n", "bad.fap").name == "fap_stream");
  CHECK(detect_file_kind("1 2\n3 4\n", "points.txt").name == "landmarks_xy");
  CHECK(file_kind_named("landmarks_openface").family == FileFamily::landmarks);
  const CommandResult r = run_fapkit({"fdt", "show", (source_dir() / "samples/smile-track.csv").string()});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "this is an OpenFace landmark track (CSV), not an FDT; it is read by fapkit landmarks2fdt, track2fap, track2fdt, render"));
}

TEST_CASE(".pts, CK+ text and MediaPipe lists: image coordinates flipped to y up") {
  const LandmarkFrame face = ibug68_on(default_face());
  const std::vector<Vec2> points = present(face);
  for (const std::string& text : {pts_text(points), ckplus_text(points)}) {
    const auto sets = parse_landmarks(text, "face");
    REQUIRE(sets.size() == 1);
    REQUIRE(sets[0].points.size() == 68);
    // Pixel u = 320 + 2.5 x, v = 240 - 2.5 y; read as (u, -v).
    CHECK(sets[0].points[8]->x == doctest::Approx(320 + 2.5 * face.points[8]->x).epsilon(1e-6));
    CHECK(sets[0].points[8]->y == doctest::Approx(-(240 - 2.5 * face.points[8]->y)).epsilon(1e-6));
    check_landmarks(sets[0], ibug68());
    CHECK(normalised_gap(sets[0], face, ibug68()) < 1e-6);
  }
  // MediaPipe: fractions of the width and height. A 468-point set is a mesh of our own making:
  // the 68 landmarks repeated, which is enough for the reader.
  std::vector<Vec2> mesh;
  for (int i = 0; i < 7; ++i) mesh.insert(mesh.end(), points.begin(), points.end());
  mesh.resize(468);
  const ImageSize size{640, 480};
  for (const std::string& text : {mediapipe_text(mesh, 640, 480), mediapipe_json(mesh, 640, 480)}) {
    LandmarkReadOptions options;
    options.image_size = size;
    const auto sets = parse_landmarks(text, "mesh", options);
    REQUIRE(sets.size() == 1);
    REQUIRE(sets[0].points.size() == 468);
    CHECK(sets[0].points[8]->x == doctest::Approx(320 + 2.5 * face.points[8]->x));
    CHECK(sets[0].points[8]->y == doctest::Approx(-(240 - 2.5 * face.points[8]->y)));
    const auto warned = warnings_of(text);
    REQUIRE(warned.size() == 1);
    CHECK(warned[0].code == "W-MEDIAPIPE-ASPECT");
    CHECK(warned[0].message.find("--") == std::string::npos);  // no command line option in the library
  }
}

TEST_CASE("feature-point CSVs: a face file is a landmark set, sequences a frame at a time") {
  const auto sets = parse_landmarks(fp_csv_text(default_face()), "face.csv");
  REQUIRE(sets.size() == 1);
  REQUIRE(sets[0].points.size() == feature_point_count);
  CHECK(sets[0].count() == 84);
  CHECK(*sets[0].points[std::size_t(feature_point_index("8.3"))] == Vec2{25, -64});
  check_landmarks(sets[0], load_layout("fp"));

  std::istringstream in("frame,fp,x,y\n0,3.5,31.5,0\n0,3.6,-31.5,0\n0,8.3,25,-64\n\n2,3.5,31.5,0\n2,3.6,-31.5,0\n"
                        "2,8.3,27,-62\n7,3.5,31.5,0\n7,3.6,-31.5,0\n");
  LandmarkReader reader(in, "seq.csv");
  CHECK(reader.format() == LandmarkFormat::fp_sequence);
  LandmarkFrame frame;
  std::vector<long long> numbers;
  std::vector<std::size_t> counts;
  while (reader.next(frame)) numbers.push_back(frame.number), counts.push_back(frame.count());
  CHECK(numbers == std::vector<long long>{0, 2, 7});
  CHECK(counts == std::vector<std::size_t>{3, 3, 2});
  CHECK(reader.frames_read() == 3);

  CHECK_THROWS_WITH_AS(parse_landmarks("frame,fp,x,y\n3,3.5,1,0\n2,3.6,-1,0\n", "seq.csv"),
                       doctest::Contains("seq.csv:3:1: frame 2 after frame 3"), ParseError);
  CHECK_THROWS_WITH_AS(parse_landmarks("frame,fp,x,y\n3,3.5,1,0\n3,3.5,-1,0\n", "seq.csv"),
                       doctest::Contains("seq.csv:3:3: feature point 3.5 is given twice in one set (first at line 2)"),
                       ParseError);
}

TEST_CASE("the OpenFace CSV writer: its rows read back, in 2D or with pose and 3D, the time exact") {
  OpenFaceCsvRow row;
  row.frame = 250001;
  row.time = 10000.04;  // a frame of a video three hours long
  row.confidence = 0.875;
  row.points = {{10.5, 20.25}, {30, 40}, {50.125, 60}};
  std::string text = openface_csv_header(3, false) + openface_csv_row(row, false);
  CHECK(lines_of(text)[0] == "frame, face_id, timestamp, confidence, success, x_0, x_1, x_2, y_0, y_1, y_2");
  LandmarkReadOptions flat;
  flat.frontalise = false;
  std::vector<LandmarkFrame> sets = parse_landmarks(text, "row.csv", flat);
  REQUIRE(sets.size() == 1);
  CHECK(sets[0].number == 250001);
  CHECK(sets[0].time == 10000.04);
  CHECK(sets[0].confidence == 0.875);
  CHECK(*sets[0].points[2] == Vec2{50.125, -60});  // y up in fapkit's frame
  // With pose and 3D columns, at fixed decimals: the landmarks rounded, the time still exact.
  row.pose = std::array<double, 6>{1, 2, 0, 0.1, -0.2, 0.3};
  row.points_3d = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  text = openface_csv_header(3, true) + openface_csv_row(row, true, 1);
  CHECK(lines_of(text)[0].find(", pose_Rz, x_0,") != std::string::npos);
  CHECK(lines_of(text)[0].ends_with(", Z_0, Z_1, Z_2"));
  CHECK(lines_of(text)[1].starts_with("250001, 0, 10000.04, 0.9, 1, 1.0, 2.0, 0.0, 0.1, -0.2, 0.3, 10.5, 30.0, 50.1,"));
  sets = parse_landmarks(text, "row.csv", flat);
  REQUIRE(sets.size() == 1);
  CHECK(sets[0].time == 10000.04);
  CHECK(sets[0].points[1]->x == 30);
  row.points_3d.pop_back();
  CHECK_THROWS_AS(openface_csv_row(row, true), InvalidArgument);
}

TEST_CASE("OpenFace 2.x, every block, 3D under a head pose: frontalised back to the face") {
  OpenFaceRow row;
  row.model = ibug68_model(default_face());
  row.rotation = {0.2, -0.3, 0.1};
  row.translation = {10, -20, 650};
  const OpenFaceColumns columns;  // 2.x, 714 columns
  const std::string header = openface_header(columns);
  CHECK(std::count(header.begin(), header.end(), ',') + 1 == 714);
  const auto sets = parse_landmarks(header + openface_line(row, columns), "of2.csv");
  REQUIRE(sets.size() == 1);
  const LandmarkFrame& frame = sets[0];
  CHECK(frame.number == 1);
  REQUIRE(frame.time);
  REQUIRE(frame.points.size() == 68);
  // The file has three decimals (0.0005 mm of rounding per coordinate).
  for (std::size_t i = 0; i < 68; ++i) CHECK(norm(*frame.points[i] - frontal(row.model[i])) < 2e-3);
  // OpenFace's pitch, yaw, roll as FAPs count them: pitch kept, yaw and roll flipped.
  REQUIRE(frame.head);
  CHECK(frame.head->pitch == doctest::Approx(0.2));
  CHECK(frame.head->yaw == doctest::Approx(0.3));
  CHECK(frame.head->roll == doctest::Approx(-0.1));
  CHECK(!frame.left_eye);  // gaze 0 0 0: none

  // The 2D landmarks instead, on request: pixels, flipped.
  LandmarkReadOptions flat;
  flat.frontalise = false;
  const auto pixels = parse_landmarks(header + openface_line(row, columns), "of2.csv", flat);
  const Vec2 expected = openface_pixel(openface_camera(row, row.model[30]));
  CHECK(pixels[0].points[30]->x == doctest::Approx(expected.x).epsilon(1e-5));
  CHECK(pixels[0].points[30]->y == doctest::Approx(-expected.y).epsilon(1e-5));
}

TEST_CASE("OpenFace gaze: eye rotations relative to the head") {
  OpenFaceRow row;
  row.model = ibug68_model(default_face());
  row.rotation = {0.1, 0.25, -0.05};
  // In the head's frame (x image right, y down, z away): looking 0.2 rad to the subject's left and
  // 0.1 rad down with the left eye, 0.05 rad up with the right.
  auto direction = [](double yaw, double pitch) {
    return Vec3{std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
  };
  row.gaze = {openface_rotate(row.rotation, direction(0.15, -0.05)), openface_rotate(row.rotation, direction(0.2, 0.1))};
  OpenFaceColumns columns;
  columns.version = 1;
  columns.decimals = 8;
  const auto frame = parse_landmarks(openface_header(columns) + openface_line(row, columns), "of1.csv").front();
  REQUIRE(frame.left_eye);
  REQUIRE(frame.right_eye);
  CHECK(frame.left_eye->yaw == doctest::Approx(0.2));
  CHECK(frame.left_eye->pitch == doctest::Approx(0.1));
  CHECK(frame.right_eye->yaw == doctest::Approx(0.15));
  CHECK(frame.right_eye->pitch == doctest::Approx(-0.05));
}

TEST_CASE("OpenFace rows: failed, unsure and other faces skipped with one warning, separators as written") {
  OpenFaceColumns columns;
  columns.every_block = false;
  OpenFaceRow row;
  row.model = ibug68_model(default_face());
  std::string text = openface_header(columns);
  for (int frame = 1; frame <= 6; ++frame) {
    row.frame = frame;
    row.timestamp = (frame - 1) / 30.0;
    row.success = frame == 2 ? 0 : 1;
    row.confidence = frame == 4 ? 0.5 : 0.98;
    std::string line = openface_line(row, columns);
    if (frame == 5) line.replace(line.find(", 0,"), 4, ", 3,");  // another face_id
    if (frame == 6) {  // bare commas and CRLF, as re-saved files have
      for (auto at = line.find(", "); at != std::string::npos; at = line.find(", ")) line.erase(at + 1, 1);
      line.pop_back();  // the LF; insert() before it trips GCC 12's -Wrestrict false positive
      line += "\r\n";
    }
    text += line;
  }
  std::vector<Warning> seen;
  LandmarkReadOptions options;
  options.warnings = [&](const Warning& w) { seen.push_back(w); };
  std::istringstream in(text);
  LandmarkReader reader(in, "rows.csv", options);
  std::vector<long long> numbers;
  LandmarkFrame frame;
  while (reader.next(frame)) numbers.push_back(frame.number);
  CHECK(numbers == std::vector<long long>{1, 3, 6});
  CHECK(reader.skipped() == 3);
  REQUIRE(seen.size() == 1);
  CHECK(seen[0].code == "W-LANDMARKS-SKIPPED");
  CHECK(seen[0].where.line == 3);
  CHECK(contains(seen[0].message, "3 of 6 rows skipped (1 with success 0, 1 with confidence below 0.7, 1 of another face_id)"));

  // The misspelt gaze header of some writers.
  std::string misspelt = openface_header(columns);
  misspelt.replace(misspelt.find("gaze_1_z"), 8, "gaze_2_z");
  const auto warned = warnings_of(misspelt + openface_line(row, columns));
  REQUIRE(warned.size() == 1);
  CHECK(warned[0].code == "W-OPENFACE-GAZE-2-Z");
}

TEST_CASE("a track of several faces: the face_id asked for, or the first row's, and a missing one named") {
  OpenFaceCsvRow row;
  row.points = {{10, 20}, {30, 40}, {50, 60}};
  std::string text = openface_csv_header(3, false);
  for (int frame = 0; frame < 4; ++frame)
    for (int face : {2, 5}) {
      row.frame = frame;
      row.face_id = face;
      row.time = frame / 25.0;
      row.points[0].x = 100 * face + frame;  // which face and frame a set came from
      text += openface_csv_row(row, false);
    }
  auto firsts = [&](std::optional<long long> face_id) {
    LandmarkReadOptions options;
    options.frontalise = false;
    options.face_id = face_id;
    std::vector<double> xs;
    for (const LandmarkFrame& set : parse_landmarks(text, "faces.csv", options)) xs.push_back(set.points[0]->x);
    return xs;
  };
  CHECK(firsts(std::nullopt) == std::vector<double>{200, 201, 202, 203});
  CHECK(firsts(5) == std::vector<double>{500, 501, 502, 503});
  CHECK(firsts(2) == firsts(std::nullopt));
  try {
    firsts(1);
    FAIL("face_id 1 is in no row");
  } catch (const ParseError& error) {
    CHECK(std::string(error.what()) == "faces.csv: no usable row has face_id 1; the face_ids of its usable rows: 2, 5");
  }
  // A file without the column is one face, 0.
  const std::string one = "frame, timestamp, x_0, x_1, x_2, y_0, y_1, y_2\n1, 0, 1, 2, 3, 4, 5, 6\n";
  LandmarkReadOptions zero;
  zero.face_id = 0;
  CHECK(parse_landmarks(one, "one.csv", zero).size() == 1);
  zero.face_id = 1;
  CHECK_THROWS_WITH_AS(parse_landmarks(one, "one.csv", zero), doctest::Contains("the face_ids of its usable rows: 0"),
                       ParseError);
}

TEST_CASE("malformed landmark files: ParseError at the line, before any use") {
  REQUIRE(malformed_landmark_files().size() >= 15);
  for (const MalformedLandmarks& bad : malformed_landmark_files()) {
    INFO(bad.name);
    try {
      for (const LandmarkFrame& frame : parse_landmarks(bad.text, bad.name)) {
        const LandmarkLayout layout = resolve_layout(std::nullopt, detect_landmark_format(bad.text, bad.name), frame);
        check_landmarks(frame, layout);
      }
      FAIL("accepted");
    } catch (const ParseError& error) {
      CHECK(contains(error.what(), bad.expected));
      CHECK(error.where().file == bad.name);
      CHECK(error.where().line == bad.line);
    }
  }
}

TEST_CASE("the corpus: OpenFace 1.x sequence, einstein.pts, the MediaPipe portrait") {
  FAPKIT_REQUIRE_CORPUS();
  const fs::path dir = corpus_dir() / "landmarks";
  LandmarkReader reader((dir / "py-feat/feat/tests/data/OpenFace_Test.csv").string());
  CHECK(reader.format() == LandmarkFormat::openface);
  LandmarkFrame frame, first;
  while (reader.next(frame)) {
    if (reader.frames_read() == 1) first = frame;
    check_landmarks(frame, ibug68());
  }
  CHECK(reader.frames_read() == 100);
  CHECK(reader.skipped() == 0);
  CHECK(first.number == 1);
  CHECK(*first.time == 0);
  // Frontalised with R = Rx Ry Rz undone: the eye corners come out level and the face symmetric
  // (the project's landmark notes derive the same on this frame).
  const auto& p = first.points;
  for (int corner : {39, 42, 45}) CHECK(std::abs(p[std::size_t(corner)]->y - p[36]->y) < 1.0);
  for (auto [right, left] : {std::pair{36, 45}, {39, 42}, {48, 54}}) {
    INFO(right << " " << left);
    CHECK(std::abs(p[std::size_t(right)]->x + p[std::size_t(left)]->x - 2 * p[27]->x) < 1.5);
  }
  // Signs, against the 2D image: the nose tip lies right of the eyes in the picture, so the head
  // is turned to the subject's left (yaw > 0); the image-left eye is lower, so the head is rolled
  // with its top toward the subject's right (roll > 0); pose_Rx 0.30: looking down (pitch > 0).
  REQUIRE(first.head);
  CHECK(first.head->yaw > 0);
  CHECK(first.head->roll > 0);
  CHECK(first.head->pitch == doctest::Approx(0.29759));
  REQUIRE(first.right_eye);
  REQUIRE(first.left_eye);
  // The eyes converge on the camera, which is close: the right eye turns more to the subject's
  // left than the left eye does.
  CHECK(first.right_eye->yaw > first.left_eye->yaw);
}

TEST_CASE("a file's set by index and its neutral, with the layout its first set tells") {
  const std::string fixture = (test_data() / "landmarks/smile-fp-sequence.csv").string();
  const LandmarkInput input;
  const LandmarkFileSet second = read_landmark_set(fixture, input, 1);  // a regression: the set was moved before use
  CHECK(second.index == 1);
  CHECK(second.frame.number == 1);
  CHECK(second.frame.count() == 84);
  CHECK(second.layout.name == "fp");
  CHECK(second.format == LandmarkFormat::fp_sequence);
  CHECK_THROWS_WITH_AS(read_landmark_set(fixture, input, 3), doctest::Contains("set 3 is past the file's last usable set (2)"),
                       InvalidArgument);
  const LandmarkFileSet pts = read_landmark_set((test_data() / "landmarks/default68.pts").string(), input);
  CHECK(pts.frame.points.size() == 68);
  CHECK(pts.layout.name == "ibug68");
  const LandmarkFileSet neutral = read_neutral_set(fixture, input);
  CHECK(neutral.layout.name == "fp");
  CHECK(neutral.frames == 3);
}

TEST_CASE("an OpenFace row's confidence is kept with its set and written back, 1 for a set without one") {
  // fapkit wrote every OpenFace-style set with a made-up confidence of 0.98.
  const LandmarkInput input;
  const LandmarkFileSet tracked = read_landmark_set((test_data() / "landmarks/smile68-openface1.csv").string(), input);
  REQUIRE(tracked.frame.confidence);
  CHECK(*tracked.frame.confidence == doctest::Approx(0.98));
  LandmarkFrame moved = tracked.frame;
  moved.confidence = 0.875;
  CHECK(format_landmarks(moved, LandmarkFormat::openface).find("\n1, 0, 0, 0.875, 1, ") != std::string::npos);
  const LandmarkFileSet given = read_landmark_set((test_data() / "landmarks/default68.pts").string(), input);
  CHECK_FALSE(given.frame.confidence);
  CHECK(format_landmarks(given.frame, LandmarkFormat::openface).find("\n0, 0, 0, 1, 1, ") != std::string::npos);
}
