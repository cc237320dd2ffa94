// Faces: the default face, the readers, validation, and FAPs to points and back.
#include <cmath>
#include <set>

#include "fapkit/faces/face.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "support.hpp"

using namespace fapkit;
namespace ft = fapkit::test;

namespace {

ft::fs::path greta_heads() { return ft::corpus_dir() / "semaine/c++/src/Greta/Greta/bin/characters/heads/vertices"; }

std::vector<Warning> collected;
void collect(const Warning& warning) { collected.push_back(warning); }

bool has_warning(const std::string& code) {
  return std::any_of(collected.begin(), collected.end(), [&](const Warning& w) { return w.code == code; });
}

template <class Call>
ParseError parse_error_of(Call call) {
  try {
    call();
  } catch (const ParseError& error) {
    return error;
  }
  FAIL("no ParseError");
  return ParseError({}, "");
}

Vec3 point(const Face& face, const char* id) {
  REQUIRE(face.at(id).has_value());
  return *face.at(id);
}

}  // namespace

TEST_CASE("the default face has all 84 points, exactly symmetric, mouth closed") {
  const Face& face = default_face();
  CHECK(face.point_count() == 84);
  for (const auto& info : feature_point_table()) {
    Vec3 p = point(face, info.id.c_str());
    if (info.mirror.empty()) {
      CHECK_MESSAGE(p.x == 0, info.id);
      continue;
    }
    Vec3 twin = point(face, info.mirror.c_str());
    CHECK_MESSAGE(p.x == -twin.x, info.id);
    CHECK_MESSAGE(p.y == twin.y, info.id);
    CHECK_MESSAGE(p.z == twin.z, info.id);
    CHECK_MESSAGE((info.side == Side::left) == (p.x > 0), info.id);
  }
  CHECK(point(face, "2.2") == point(face, "2.3"));
  CHECK(point(face, "2.6") == point(face, "2.8"));
  CHECK(point(face, "2.7") == point(face, "2.9"));
  CHECK(face_problems(face).empty());
  CHECK_NOTHROW(check_face(face));
}

TEST_CASE("the default face's FAPU follow the standard's definitions and adult proportions") {
  FapuDistances d = fapu(default_face());
  CHECK(d == FapuDistances{10.5, 63, 43, 21, 50});
  CHECK(d == measure_fapu(default_face()));
  CHECK(d.unit(Fapu::ES) == doctest::Approx(63.0 / 1024));
  CHECK(d.unit(Fapu::MW) == doctest::Approx(50.0 / 1024));
  CHECK(d.unit(Fapu::AU) == 1e-5);
  CHECK_THROWS_AS(d.unit(Fapu::none), InvalidArgument);
  CHECK_THROWS_AS(default_face().at("9.16"), InvalidArgument);
}

TEST_CASE("validation names missing pupils, unmeasurable FAPU and swapped sides") {
  Face face = default_face();
  face.at("3.5").reset();
  face.at("9.15").reset();
  std::swap(face.at("8.3"), face.at("8.4"));
  std::vector<FaceProblem> problems = face_problems(face);
  REQUIRE(problems.size() == 6);  // pupil, ES0, ENS0, MNS0, MW0 not positive, sides
  CHECK(problems[0].message.find("pupil 3.5") != std::string::npos);
  CHECK(problems[1].message.find("ES0 cannot be measured: 3.5 missing") != std::string::npos);
  CHECK(problems[2].message.find("ENS0 cannot be measured: 3.5 and 9.15 missing") != std::string::npos);
  CHECK(problems[3].message.find("MNS0 cannot be measured: 9.15") != std::string::npos);
  CHECK(problems[4].message.find("MW0 = 8.3.x - 8.4.x = -50 is not positive") != std::string::npos);
  CHECK(problems[5].message.find("swapped in 1 pair (left/right): 8.3/8.4") != std::string::npos);
  CHECK_THROWS_AS(check_face(face), InvalidArgument);
  CHECK_THROWS_AS(measure_fapu(face), InvalidArgument);

  Face swapped = default_face();
  std::swap(swapped.at("4.1"), swapped.at("4.2"));
  problems = face_problems(swapped);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].message.find("swapped in 1 pair (left/right): 4.1/4.2") != std::string::npos);
  CHECK(problems[0].points == std::vector<std::string>{"4.1", "4.2"});

  Face declared = default_face();
  declared.declared_fapu = FapuDistances{10, 60, 0, 20, 50};
  problems = face_problems(declared);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].message == "declared ENS0 = 0 is not positive");
}

TEST_CASE("a mirrored face trades left and right") {
  Face face = default_face();
  face.at("8.3") = Vec3{30, -60, 2};
  Face mirror = mirrored(face);
  CHECK(point(mirror, "8.4") == Vec3{-30, -60, 2});
  CHECK(point(mirror, "8.3") == Vec3{25, -64, 2});
  CHECK(mirrored(default_face()).points == default_face().points);
}

TEST_CASE("the project's XML face format") {
  const char* text = R"(<?xml version="1.0"?>
<face name="tiny">
  <fapu irisd0="1" es0="6" ens0="4" mns0="2" mw0="5"/>
  <point id="3.5" x="3" y="0" z="0" vertex="0.90"/>
  <point id="3.6" x="-3" y="0" z="0.5"/>
</face>)";
  Face face = parse_face_xml(text, "tiny.xml");
  CHECK(face.name == "tiny");
  CHECK(face.point_count() == 2);
  CHECK(point(face, "3.6") == Vec3{-3, 0, 0.5});
  CHECK(face.vertices[std::size_t(feature_point_index("3.5"))] == "0.90");
  REQUIRE(face.declared_fapu);
  CHECK(fapu(face) == FapuDistances{1, 6, 4, 2, 5});

  ParseError unknown = parse_error_of(
      [] { parse_face_xml("<face>\n  <point id=\"2.15\" x=\"0\" y=\"0\" z=\"0\"/>\n</face>", "f.xml"); });
  CHECK(unknown.where().file == "f.xml");
  CHECK(unknown.where().line == 2);
  CHECK(unknown.where().column == 3);
  CHECK(unknown.message().find("\"2.15\" is not a feature point") != std::string::npos);
  ParseError twice = parse_error_of([] {
    parse_face_xml(
        "<face><point id=\"2.1\" x=\"0\" y=\"0\" z=\"0\"/><point id=\"2.1\" x=\"0\" y=\"0\" z=\"0\"/></face>");
  });
  CHECK(twice.message().find("given twice") != std::string::npos);
  ParseError number =
      parse_error_of([] { parse_face_xml("<face><point id=\"2.1\" x=\"1,5\" y=\"0\" z=\"0\"/></face>"); });
  CHECK(number.message().find("x=\"1,5\" is not a number") != std::string::npos);
  ParseError missing = parse_error_of([] { parse_face_xml("<face><point id=\"2.1\" x=\"1\" z=\"0\"/></face>"); });
  CHECK(missing.message().find("attribute y is missing") != std::string::npos);
  CHECK(parse_error_of([] { parse_face_xml("<head/>"); }).message().find("root element must be <face>") !=
        std::string::npos);
  ParseError malformed = parse_error_of([] { parse_face_xml("<face>\n<point id=\"2.1\"\n</face>", "m.xml"); });
  CHECK(malformed.where().line >= 2);
  CHECK(malformed.message().find("malformed XML") != std::string::npos);
}

TEST_CASE("the default face file parses as the project's XML format") {
  Face face = parse_face_xml(ft::read_text(ft::source_dir() / "specs/neutral_face.xml"), "neutral_face.xml");
  CHECK(face.points == default_face().points);
  CHECK(face.name == "fapkit neutral");
}

TEST_CASE("CSV faces") {
  Face face =
      parse_face_csv("# a comment\nFP, x, y, z\n3.5, 31.5, 0, 0\r\n3.6,-31.5,0,0\n\n9.10,0,-1e1,2.5\n", "f.csv");
  CHECK(face.name == "f");
  CHECK(face.point_count() == 3);
  CHECK(point(face, "9.10") == Vec3{0, -10, 2.5});
  CHECK_FALSE(face.at("9.1"));

  ParseError header = parse_error_of([] { parse_face_csv("id,x,y,z\n", "f.csv"); });
  CHECK(header.where().line == 1);
  CHECK(header.message().find("fp,x,y,z") != std::string::npos);
  ParseError fields = parse_error_of([] { parse_face_csv("fp,x,y,z\n2.1,0,0\n"); });
  CHECK(fields.where().line == 2);
  CHECK(fields.message().find("found 3") != std::string::npos);
  ParseError value = parse_error_of([] { parse_face_csv("fp,x,y,z\n2.1,0,abc,0\n"); });
  CHECK(value.where().column == 7);
  CHECK(value.message().find("y \"abc\" is not a number") != std::string::npos);
  ParseError id = parse_error_of([] { parse_face_csv("fp,x,y,z\n12.1,0,0,0\n"); });
  CHECK(id.where().column == 1);
  CHECK_THROWS_AS(parse_face_csv(""), ParseError);
}

TEST_CASE("CSV faces: an empty field is a field, so values never shift left") {
  // Split as CSV ("a,,b" has 3 fields), not as words: "2.1,0,,0,0" is 5 fields, and was taken
  // for (0, 0, 0) when runs of commas counted as one.
  ParseError extra = parse_error_of([] { parse_face_csv("fp,x,y,z\n2.1,0,,0,0\n"); });
  CHECK(extra.where().line == 2);
  CHECK(extra.message() == "expected 4 fields (fp,x,y,z), found 5");
  ParseError empty = parse_error_of([] { parse_face_csv("fp,x,y,z\n2.1,0,,0\n"); });
  CHECK(empty.where().column == 7);
  CHECK(empty.message() == "y \"\" is not a number");
  CHECK_THROWS_AS(parse_face_csv("fp,,x,y,z\n2.1,0,0,0\n"), ParseError);
}

namespace {
// Group 3 with both eyelids of each eye, no pupils; 4.1 off the mesh; 4.2 on vertex 2.
constexpr const char* small_greta =
    "#START\r\nGROUP 3 4\r\nGROUP 4 3\r\nGROUP 7 0\r\nEND\r\n#GROUP 3\r\n"
    "7.5 1.0 16 #10\r\n-7.5 1.0 16 #11\r\n7.5 -1.0 16 #12\r\n-7.5 -1 16 #13\r\n"
    "#GROUP 4\r\n3.4, 4.8, 19.1 #-1\r\n0 0 0 #2\r\n1 2 3 #0\r\n#GROUP 7\r\n";
}  // namespace

TEST_CASE("Greta heads: written coordinates, placeholders, pupils from the eyelids") {
  collected.clear();
  Face face = parse_greta_fdps(small_greta, "dir/tiny_FDPs.txt", collect);
  CHECK(face.name == "tiny");
  CHECK(point(face, "3.1") == Vec3{7.5, 1, 16});
  CHECK(point(face, "4.1") == Vec3{3.4, 4.8, 19.1});
  CHECK_FALSE(face.at("4.2"));  // 0 0 0 without a mesh
  CHECK_FALSE(face.at("4.3"));  // vertex #0: the placeholder
  CHECK(point(face, "3.5") == Vec3{7.5, 0, 16});
  CHECK(point(face, "3.6") == Vec3{-7.5, 0, 16});
  CHECK(face.vertices[std::size_t(feature_point_index("3.1"))] == "10");
  CHECK(face.vertices[std::size_t(feature_point_index("4.1"))].empty());
  CHECK(has_warning("W-GRETA-PUPIL"));

  std::vector<Vec3> mesh(14, Vec3{9, 9, 9});
  mesh[2] = {0.5, 4.5, 19};
  mesh[10] = {7.4, 1.1, 15};
  Face meshed = parse_greta_fdps(small_greta, "tiny_FDPs.txt", {}, &mesh);
  CHECK(point(meshed, "4.2") == Vec3{0.5, 4.5, 19});
  CHECK(point(meshed, "3.1") == Vec3{7.4, 1.1, 15});    // the mesh wins over the written position
  CHECK(point(meshed, "4.1") == Vec3{3.4, 4.8, 19.1});  // #-1: the written position
  std::vector<Vec3> short_mesh(5);
  CHECK(parse_error_of([&] { parse_greta_fdps(small_greta, "t", {}, &short_mesh); })
            .message()
            .find("vertex #10 is not in the mesh") != std::string::npos);

  ParseError count = parse_error_of([] { parse_greta_fdps("#START\nGROUP 4 3\nEND\n#GROUP 4\n1 2 3 #-1\n", "t"); });
  CHECK(count.message().find("declares 3 points; only 1 given") != std::string::npos);
  CHECK_THROWS_AS(parse_greta_fdps("GROUP 4 3\nEND\n", "t"), ParseError);
  ParseError size = parse_error_of([] { parse_greta_fdps("#START\nGROUP 7 2\nEND\n", "t"); });
  CHECK(size.where().line == 2);
  CHECK(size.where().column == 9);
  ParseError vertex = parse_error_of([] { parse_greta_fdps("#START\nGROUP 7 1\nEND\n#GROUP 7\n1 2 3 #x\n", "t"); });
  CHECK(vertex.where().line == 5);
  CHECK(vertex.where().column == 8);

  std::vector<Vec3> vertices = parse_greta_vertices(
      "mesh tri 1 co 2\r\r\n  coord 0 (-0.5,  1.25, 2)\r\n  tmcoord 0 (0.1, 0.2)\n  coord 1 ( 3, 4, 5)\n");
  REQUIRE(vertices.size() == 2);
  CHECK(vertices[0] == Vec3{-0.5, 1.25, 2});
  CHECK_THROWS_AS(parse_greta_vertices("  coord 1 (0, 0, 0)\n"), ParseError);
}

TEST_CASE("the Greta heads of the corpus: girl and greta usable, sinkman's eyes swapped") {
  FAPKIT_REQUIRE_CORPUS();
  collected.clear();
  Face girl = load_face((greta_heads() / "girl_FDPs.txt").string(), collect);
  CHECK(girl.name == "girl");
  CHECK(girl.point_count() == 70);
  CHECK_FALSE(girl.at("6.1"));  // the placeholder vertex #0
  CHECK(face_problems(girl).empty());
  CHECK_FALSE(has_warning("W-GRETA-NO-MESH"));
  // Positions come from the mesh, in its own units (the written ones are 50 times larger).
  CHECK(point(girl, "2.1").y == doctest::Approx(32.709 / 50).epsilon(1e-4));

  collected.clear();
  Face greta = load_face((greta_heads() / "greta_FDPs.txt").string(), collect);
  CHECK(face_problems(greta).empty());
  CHECK(has_warning("W-GRETA-PUPIL"));
  // greta_FDPs.txt writes group 8 two lines out of step with its vertices; the mesh decides.
  CHECK(point(greta, "8.1").x == doctest::Approx(0));
  CHECK(point(greta, "8.3").x == doctest::Approx(6.18281));
  FapuDistances d = fapu(greta);
  CHECK(d.mw0 == doctest::Approx(2 * 6.18281));
  CHECK(d.es0 == doctest::Approx(2 * (7.53322 + 7.5463) / 2));

  Face sinkman = load_face((greta_heads() / "sinkman_FDPs.txt").string());
  std::vector<FaceProblem> problems = face_problems(sinkman);
  REQUIRE(problems.size() == 2);
  CHECK(problems[0].message.find("ES0 = 3.5.x - 3.6.x") != std::string::npos);
  CHECK(problems[1].message.find("3.1/3.2 3.3/3.4 3.5/3.6") != std::string::npos);
  std::set<std::string> suspects(problems[1].points.begin(), problems[1].points.end());
  CHECK(suspects.count("3.5") == 1);
  CHECK(suspects.count("3.6") == 1);
  CHECK(suspects.count("4.1") == 0);
  try {
    check_face(sinkman);
    FAIL("check_face accepted the sinkman head");
  } catch (const InvalidArgument& error) {
    CHECK(error.message().find("left and right look swapped") != std::string::npos);
    CHECK(error.where().file.ends_with("sinkman_FDPs.txt"));
  }
}

TEST_CASE("visage text .fdp: vertex names kept as written") {
  const char* text =
      "# visage feature points\n"
      "1.0 head.wrl 0 0 0 0 0 0\n"
      "3.5 31.5 0 0 0.9\n"
      "3.6 -31.5 0 0 0.90\n"
      "2.1 -10000 -10000 -10000 0.1\n"
      "NUL 2\nUL 1 2 3 0.5\nUL 1 2 3 0.6\n"
      "12.1 1 1 1 0.7\n"
      "9.10 0 -65 6 1.12 # commented out, so skipped\n"
      "NLL 0\n";
  collected.clear();
  Face face = parse_visage_fdp(text, "head.fdp", collect);
  CHECK(face.point_count() == 2);
  CHECK_FALSE(face.at("2.1"));
  CHECK_FALSE(face.at("9.10"));
  CHECK(face.vertices[std::size_t(feature_point_index("3.5"))] == "0.9");
  CHECK(face.vertices[std::size_t(feature_point_index("3.6"))] == "0.90");
  CHECK(face.vertices[std::size_t(feature_point_index("3.5"))] !=
        face.vertices[std::size_t(feature_point_index("3.6"))]);
  CHECK(has_warning("W-FDP-GROUP"));

  ParseError version = parse_error_of([] { parse_visage_fdp("3.5 1 2 3 0.1\n", "v.fdp"); });
  CHECK(version.where().line == 1);
  CHECK(version.message().find("version line") != std::string::npos);
  ParseError value = parse_error_of([] { parse_visage_fdp("1.0 f 0 0 0 0 0 0\n3.5 1 two 3 0.1\n", "v.fdp"); });
  CHECK(value.where().line == 2);
  CHECK(value.where().column == 7);
  ParseError lips = parse_error_of([] { parse_visage_fdp("1.0 f\nNUL 2\nUL 1 2 3 0.5\n3.5 1 2 3 0.1\n", "v.fdp"); });
  CHECK(lips.where().line == 4);
  CHECK_THROWS_AS(parse_visage_fdp("1.0 f\n3.5 1 2 3\n"), ParseError);
  CHECK_THROWS_AS(parse_visage_fdp("1.0 f\n2.15 1 2 3 0.1\n"), ParseError);
}

TEST_CASE("Xface XML .fdp: refused, because it has no coordinates") {
  ParseError inline_error =
      parse_error_of([] { parse_face_xml("<?xml version=\"1.0\"?>\n<xfdp><head/></xfdp>", "a.fdp"); });
  CHECK(inline_error.where().line == 2);
  CHECK(inline_error.message().find("holds no coordinates") != std::string::npos);

  FAPKIT_REQUIRE_CORPUS();
  ParseError alice = parse_error_of([] { load_face((ft::corpus_dir() / "xface/Faces/alice/alice.fdp").string()); });
  CHECK(alice.message().find("Xface XML .fdp") != std::string::npos);
  CHECK(alice.message().find("no coordinates") != std::string::npos);
}

TEST_CASE("load_face dispatches on extension and content") {
  ft::TempDir dir;
  ft::write_text(dir / "a.csv", "fp,x,y,z\n2.1,0,-1,0\n");
  ft::write_text(dir / "b.xml", "<face name=\"b\"><point id=\"2.1\" x=\"0\" y=\"-2\" z=\"0\"/></face>");
  ft::write_text(dir / "c.fdp", "1.0 c.wrl 0 0 0 0 0 0\n2.1 0 -3 0 0.1\n");
  ft::write_text(dir / "d.txt", "fp,x,y,z\n2.1,0,-4,0\n");
  ft::write_text(dir / "e_FDPs.txt", "#START\nGROUP 2 1\nEND\n#GROUP 2\n0 -5 0 #-1\n");
  ft::write_text(dir / "f.dat", "hello\n");
  collected.clear();
  CHECK(point(load_face((dir / "a.csv").string()), "2.1").y == -1);
  CHECK(point(load_face((dir / "b.xml").string()), "2.1").y == -2);
  CHECK(point(load_face((dir / "c.fdp").string()), "2.1").y == -3);
  CHECK(point(load_face((dir / "d.txt").string()), "2.1").y == -4);
  CHECK(point(load_face((dir / "e_FDPs.txt").string(), collect), "2.1").y == -5);
  CHECK(has_warning("W-GRETA-NO-MESH"));
  CHECK(parse_error_of([&] { load_face((dir / "f.dat").string()); }).message().find("not a face file") !=
        std::string::npos);
  CHECK_THROWS_AS(load_face((dir / "none.xml").string()), IoError);
  CHECK(load_face("default").points == default_face().points);
}

TEST_CASE("applying FAPs moves points by value x FAPU along the FAP's direction") {
  const Face& neutral = default_face();
  FapFrame frame;
  frame.set(53, 256);   // stretch_l_cornerlip_o: 8.3 to the left (+x) by a quarter of MW0
  frame.set(3, 1024);   // open_jaw: 2.1 down by MNS0
  frame.set(6, 100);    // stretch_l_cornerlip: 2.4 +x
  frame.set(12, -200);  // raise_l_cornerlip: 2.4 down
  frame.set(14, 512);   // thrust_jaw: 2.1 forward by MNS0 / 2
  DisplacedFace out = apply_faps(FaceRig(neutral), frame);
  CHECK(point(out.face, "8.3").x == doctest::Approx(25 + 12.5));
  CHECK(point(out.face, "2.1").y == doctest::Approx(-110 - 21));
  CHECK(point(out.face, "2.1").z == doctest::Approx(6 + 10.5));
  CHECK(point(out.face, "2.4").x == doctest::Approx(22 + 100 * 50.0 / 1024));
  CHECK(point(out.face, "2.4").y == doctest::Approx(-64 - 200 * 21.0 / 1024));
  CHECK(point(out.face, "8.4") == point(neutral, "8.4"));
  CHECK(out.rigid == RigidMotion{});
}

TEST_CASE("head and eyeball rotations are rigid channels, not applied to the points") {
  FapFrame frame;
  frame.set(48, 10000);   // head pitch
  frame.set(49, -20000);  // head yaw
  frame.set(50, 5000);    // head roll
  frame.set(23, 3000);    // left eyeball yaw
  frame.set(26, -4000);   // right eyeball pitch
  frame.set(29, 300);     // pupil dilation: no point moves either
  DisplacedFace out = apply_faps(FaceRig(default_face()), frame);
  CHECK(out.face.points == default_face().points);
  CHECK(out.rigid.head_pitch == doctest::Approx(0.1));
  CHECK(out.rigid.head_yaw == doctest::Approx(-0.2));
  CHECK(out.rigid.head_roll == doctest::Approx(0.05));
  CHECK(out.rigid.left_eye.yaw == doctest::Approx(0.03));
  CHECK(out.rigid.left_eye.pitch == 0);
  CHECK(out.rigid.right_eye.pitch == doctest::Approx(-0.04));
}

TEST_CASE("apply then recover gives back the FAP values") {
  const Face& neutral = default_face();
  const std::vector<int> faps = FaceRig(neutral).in_plane_faps();
  CHECK(std::count(faps.begin(), faps.end(), 3) == 1);
  CHECK(std::count(faps.begin(), faps.end(), 60) == 1);
  for (int out_of_plane : {14, 16, 17, 23, 27, 29, 47, 48})
    CHECK(std::count(faps.begin(), faps.end(), out_of_plane) == 0);

  FapFrame frame;
  int k = 0;
  for (int n : faps) frame.set(n, (k++ % 2 ? -1 : 1) * (37 * n % 500 + 1));
  frame.set(48, 9000);
  frame.set(14, 300);
  DisplacedFace displaced = apply_faps(FaceRig(neutral), frame);
  RecoveredFaps recovered = recover_faps(FaceRig(neutral), displaced.face);
  for (int n = 1; n <= fap_count; ++n) {
    bool expected = std::count(faps.begin(), faps.end(), n) == 1;
    CHECK_MESSAGE(recovered.rounded.has(n) == expected, n);
    if (!expected) continue;
    CHECK_MESSAGE(recovered.rounded.value(n) == frame.value(n), n);
    CHECK_MESSAGE(recovered.exact.value(n) == doctest::Approx(frame.value(n)).epsilon(1e-9), n);
  }

  std::vector<int> depth = {14};
  RecoveredFaps jaw = recover_faps(FaceRig(neutral), displaced.face, depth);
  CHECK(jaw.exact.value(14) == doctest::Approx(300));
  std::vector<int> rotation = {48};
  CHECK_THROWS_AS(recover_faps(FaceRig(neutral), displaced.face, rotation), InvalidArgument);

  Face partial = neutral;
  partial.at("8.3").reset();
  partial.declared_fapu = fapu(neutral);  // MW0 cannot be measured without 8.3
  CHECK_FALSE(recover_faps(FaceRig(partial), displaced.face).exact.has(53));

  Face moved = neutral;
  moved.at("2.4") = point(neutral, "2.4") + Vec3{50.0 / 1024 * 10.4, 0, 0};
  RecoveredFaps fraction = recover_faps(FaceRig(neutral), moved);
  CHECK(fraction.exact.value(6) == doctest::Approx(10.4));
  CHECK(fraction.rounded.value(6) == 10);
}

TEST_CASE("a point is observable when an in-plane FAP of it is present, even at 0") {
  FapFrame frame;
  frame.set(3, 0);     // open_jaw at 0: 2.1 stays put, and that is known
  frame.set(14, 200);  // thrust_jaw is depth: it alone would not make 2.1 observable
  frame.set(16, 100);  // push_b_lip, depth only: 2.3 stays unknown
  frame.set(48, 5000);
  frame.set(59, 12);
  auto observable = observable_points(frame);
  CHECK(observable.count() == 2);
  CHECK(observable.test(std::size_t(feature_point_index("2.1"))));
  CHECK(observable.test(std::size_t(feature_point_index("8.3"))));
  CHECK_FALSE(observable.test(std::size_t(feature_point_index("2.3"))));
  CHECK_FALSE(observable.test(std::size_t(feature_point_index("7.1"))));

  FapFrame all;
  for (int n = 1; n <= fap_count; ++n) all.set(n, 0);
  auto every = observable_points(all);
  CHECK_FALSE(every.test(std::size_t(feature_point_index("8.9"))));
  CHECK_FALSE(every.test(std::size_t(feature_point_index("3.7"))));
  CHECK(every.test(std::size_t(feature_point_index("3.1"))));
}

TEST_CASE("fapkit face info") {
  ft::CommandResult built_in = ft::run_fapkit({"face", "info"});
  CHECK(built_in.exit_code == 0);
  CHECK(built_in.out.find("points: 84 of 84") != std::string::npos);
  CHECK(built_in.out.find("missing: none") != std::string::npos);
  CHECK(built_in.out.find("ES0") != std::string::npos);
  CHECK(built_in.out.find("problems: none") != std::string::npos);

  ft::TempDir dir;
  ft::write_text(dir / "half.csv", "fp,x,y,z\n3.5,31.5,0,0\n3.6,-31.5,0,0\n");
  ft::CommandResult half = ft::run_fapkit({"face", "info", (dir / "half.csv").string()});
  CHECK(half.exit_code == 1);
  CHECK(half.out.find("points: 2 of 84") != std::string::npos);
  CHECK(half.out.find("missing (82): 2.1 2.2") != std::string::npos);
  CHECK(half.out.find("MW0 cannot be measured") != std::string::npos);

  ft::write_text(dir / "bad.csv", "fp,x,y,z\n3.5,1,2\n");
  ft::CommandResult bad = ft::run_fapkit({"face", "info", (dir / "bad.csv").string()});
  CHECK(bad.exit_code == 1);
  CHECK(bad.err.find("bad.csv:2:1: expected 4 fields") != std::string::npos);

  FAPKIT_REQUIRE_CORPUS();
  ft::CommandResult sinkman = ft::run_fapkit({"face", "info", (greta_heads() / "sinkman_FDPs.txt").string()});
  CHECK(sinkman.exit_code == 1);
  CHECK(sinkman.out.find("left and right look swapped") != std::string::npos);
  ft::CommandResult girl = ft::run_fapkit({"face", "info", (greta_heads() / "girl_FDPs.txt").string()});
  CHECK(girl.exit_code == 0);
  CHECK(girl.out.find("points: 70 of 84") != std::string::npos);
}
