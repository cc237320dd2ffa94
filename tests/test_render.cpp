#include <fmt/format.h>
#include <pugixml.hpp>

#include <cstdio>
#include <set>
#include <sstream>

#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/model/normalize.hpp"
#include "fapkit/faces/face_label.hpp"
#include "fapkit/operations/render_file.hpp"
#include "fapkit/pictures/render.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

pugi::xml_document parse_svg(const std::string& svg) { return parse_xml(svg, "svg"); }

int count_class(const pugi::xml_document& document, const char* cls) {
  return int(document.select_nodes(fmt::format("//*[@class='{}']", cls).c_str()).size());
}

pugi::xml_node by_id(const pugi::xml_document& document, const std::string& id) {
  return document.select_node(fmt::format("//*[@id='{}']", id).c_str()).node();
}

std::string legend_text(const pugi::xml_document& document) {
  std::string text;
  for (const auto& node : by_id(document, "legend").select_nodes(".//text()")) text += std::string(node.node().value()) + "\n";
  return text;
}

struct Segment {
  double x0, y0, x1, y1;
};
// The shaft of an arrow: its path starts "M x0 y0 L x1 y1".
Segment shaft(pugi::xml_node arrow) {
  Segment s{};
  REQUIRE(std::sscanf(arrow.attribute("d").value(), "M%lf %lf L%lf %lf", &s.x0, &s.y0, &s.x1, &s.y1) == 4);
  return s;
}

int moved_points(const Face& a, const Face& b) {
  int moved = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i] && b.points[i] && norm(frontal(*a.points[i]) - frontal(*b.points[i])) > 1e-9) ++moved;
  return moved;
}

}  // namespace

TEST_CASE("a face: one marker per point present, 16 regions, no arrows, the legend") {
  const Face& face = default_face();
  const auto document = parse_svg(render_svg(face_scene(face), {"neutral.xml", "", "", "the face"}));
  CHECK(count_class(document, "fp") == face.point_count());
  CHECK(count_class(document, "region") == region_count);
  CHECK(count_class(document, "region-number") == region_count);
  CHECK(count_class(document, "arrow") == 0);
  CHECK(count_class(document, "grid") == 0);
  CHECK(count_class(document, "fp-deformed") == 0);
  CHECK(count_class(document, "label") == 0);
  // Self-contained: no links, images, scripts or fonts to fetch.
  CHECK(document.select_nodes("//*[@href or @xlink:href]").empty());
  CHECK(document.select_nodes("//image | //script | //style").empty());
  const std::string legend = legend_text(document);
  CHECK(legend.find("neutral.xml") != std::string::npos);
  CHECK(legend.find("the face") != std::string::npos);
  CHECK(legend.find("expression:") != std::string::npos);
  CHECK(legend.find("frame:") != std::string::npos);
}

TEST_CASE("labels name every point present, and absent points get no marker") {
  Face face = default_face();
  for (const char* id : {"10.1", "10.2", "10.3", "11.4", "11.5"}) face.at(id).reset();
  const auto document = parse_svg(render_svg(face_scene(face), {}, {.labels = true}));
  CHECK(count_class(document, "fp") == face.point_count());
  CHECK(count_class(document, "label") == face.point_count());
  CHECK(!by_id(document, "fp-10.1"));
  CHECK(by_id(document, "fp-10.4"));
  std::set<std::string> labels;
  for (const auto& node : document.select_nodes("//*[@class='label']")) labels.insert(node.node().child_value());
  CHECK(labels.count("3.5") == 1);
  CHECK(labels.count("10.1") == 0);
}

TEST_CASE("the picture is the frontal view: up is up, the subject's right is the image's left") {
  const auto document = parse_svg(render_svg(face_scene(default_face()), {}));
  auto cx = [&](const char* id) { return by_id(document, fmt::format("fp-{}", id)).attribute("cx").as_double(); };
  auto cy = [&](const char* id) { return by_id(document, fmt::format("fp-{}", id)).attribute("cy").as_double(); };
  CHECK(cy("11.1") < cy("9.3"));  // forehead above the nose tip (SVG y points down)
  CHECK(cy("9.3") < cy("2.1"));
  CHECK(cx("3.6") < cx("3.5"));  // right pupil on the left
  CHECK(cx("8.4") < cx("8.3"));
  // Region 1 (right brow) is numbered left of region 2 (left brow).
  auto number_x = [&](int region) {
    for (const auto& node : document.select_nodes("//*[@class='region-number']"))
      if (node.node().child_value() == std::to_string(region)) return node.node().attribute("x").as_double();
    FAIL("no number for region " << region);
    return 0.0;
  };
  CHECK(number_x(1) < number_x(2));
  CHECK(number_x(14) < number_x(15));
}

TEST_CASE("a FAP frame: one arrow per moved point, along the FAP's direction") {
  const Face& face = default_face();
  FapFrame frame;
  frame.set(53, 200);  // stretch_l_cornerlip_o: 8.3 to the subject's left
  frame.set(3, 300);   // open_jaw: 2.1 down
  const Scene scene = frame_scene(default_rig(), frame);
  REQUIRE(scene.deformed);
  std::set<std::string> moved_ids;
  for (int fap : {53, 3})
    for (const auto& id : fap_info(fap).feature_points)
      if (face.at(id)) moved_ids.insert(id);
  REQUIRE(moved_ids == std::set<std::string>{"8.3", "2.1"});

  const auto document = parse_svg(render_svg(scene, {"f.fap", "7 of 10", "", "default"}));
  CHECK(count_class(document, "arrow") == int(moved_ids.size()));
  CHECK(count_class(document, "fp") == face.point_count());
  CHECK(count_class(document, "fp-deformed") == face.point_count());
  CHECK(count_class(document, "region") == region_count);

  const Segment corner = shaft(by_id(document, "arrow-8.3"));
  CHECK(corner.x1 > corner.x0 + 1);  // the subject's left is the image's right
  CHECK(corner.y1 == doctest::Approx(corner.y0).epsilon(1e-9));
  const Segment chin = shaft(by_id(document, "arrow-2.1"));
  CHECK(chin.y1 > chin.y0 + 1);  // down the page
  CHECK(chin.x1 == doctest::Approx(chin.x0).epsilon(1e-9));
  // Displacement in pixels over model units is one scale for both arrows.
  const double corner_model = 200 * fapu(face).unit(Fapu::MW), chin_model = 300 * fapu(face).unit(Fapu::MNS);
  CHECK((corner.x1 - corner.x0) / corner_model == doctest::Approx((chin.y1 - chin.y0) / chin_model).epsilon(0.02));

  // Grids only over regions whose owned points moved: 15 (8.3) and 16 (2.1).
  CHECK(count_class(document, "grid") == 2);
  CHECK(by_id(document, "grid-15"));
  CHECK(by_id(document, "grid-16"));
  CHECK(legend_text(document).find("7 of 10") != std::string::npos);
}

TEST_CASE("an FDT: each region's map moves its owned points in the pupil frame") {
  const Face& face = default_face();
  const Fdt smile = read_fdt((source_dir() / "samples" / "smile.fdt").string());
  const Face deformed = deformed_face(default_rig(), smile);
  const PupilFrame pupils = pupil_frame(face);
  const Vec2 corner = pupils.inverse(smile.region(15).apply(pupils.forward(frontal(*face.at("8.3")))));
  CHECK(deformed.at("8.3")->x == doctest::Approx(corner.x));
  CHECK(deformed.at("8.3")->y == doctest::Approx(corner.y));
  CHECK(deformed.at("8.3")->z == face.at("8.3")->z);
  CHECK(deformed.at("8.3")->y > face.at("8.3")->y);  // a smile lifts the corner
  CHECK(*deformed.at("3.5") == *face.at("3.5"));      // unowned points stay
  CHECK(*deformed.at("10.1") == *face.at("10.1"));
  CHECK(moved_points(face, deformed_face(default_rig(), Fdt{})) == 0);

  const auto document = parse_svg(render_svg(fdt_scene(default_rig(), smile), {"smile.fdt", "", smile.expression, "default"}));
  CHECK(count_class(document, "arrow") == moved_points(face, deformed));
  CHECK(count_class(document, "arrow") > 40);
  CHECK(count_class(document, "grid") == region_count);
  CHECK(count_class(document, "region") == region_count);
  CHECK(legend_text(document).find("smile") != std::string::npos);
}

TEST_CASE("an FDT needs the pupils") {
  Face face = default_face();
  face.at("3.5").reset();
  CHECK_THROWS_AS(FaceRig{face}, InvalidArgument);
}

TEST_CASE("legend text is escaped") {
  const auto document = parse_svg(render_svg(face_scene(default_face()), {"a<b>&\"c\".fap", "", "", ""}));
  CHECK(legend_text(document).find("a<b>&\"c\".fap") != std::string::npos);
}

TEST_CASE("fapkit render: faces, FDTs and frames of streams") {
  TempDir dir;
  const std::string smile = (source_dir() / "samples" / "smile.fdt").string();
  const std::string wave = (test_data() / "wave.fap").string();

  auto result = run_fapkit({"render", smile, "-o", (dir / "smile.svg").string()});
  REQUIRE(result.exit_code == 0);
  CHECK(count_class(parse_svg(read_text(dir / "smile.svg")), "grid") == region_count);

  result = run_fapkit({"render", "default", "--labels", "-o", "-"});
  REQUIRE(result.exit_code == 0);
  CHECK(count_class(parse_svg(result.out), "label") == default_face().point_count());

  result = run_fapkit({"render", wave, "--frame", "0", "-o", "-"});
  REQUIRE(result.exit_code == 0);
  CHECK(count_class(parse_svg(result.out), "arrow") == 0);  // frame 0 of the wave is neutral

  result = run_fapkit({"render", wave, "--apex", "-o", "-"});
  REQUIRE(result.exit_code == 0);
  const auto apex = parse_svg(result.out);
  CHECK(count_class(apex, "arrow") > 5);
  CHECK(legend_text(apex).find("apex") != std::string::npos);

  // Without -o: refused, as by every command that writes a file (nothing is written beside the input).
  write_text(dir / "copy.fap", read_text(wave));
  CHECK(run_fapkit({"render", (dir / "copy.fap").string(), "--frame", "40"}).exit_code == 2);
  CHECK_FALSE(fs::exists(dir / "copy.svg"));
  REQUIRE(run_fapkit({"render", (dir / "copy.fap").string(), "--frame", "40", "-o", (dir / "copy.svg").string()}).exit_code == 0);
  CHECK(count_class(parse_svg(read_text(dir / "copy.svg")), "arrow") > 5);

  // .csv and .txt hold faces or FDTs: the content decides.
  write_fdt(read_fdt(smile), (dir / "smile.csv").string());
  result = run_fapkit({"render", (dir / "smile.csv").string(), "-o", "-"});
  REQUIRE(result.exit_code == 0);
  CHECK(count_class(parse_svg(result.out), "grid") == region_count);
  write_text(dir / "face.csv", "fp,x,y,z\n3.5,30,0,0\n3.6,-30,0,0\n2.1,0,-100,0\n");
  result = run_fapkit({"render", (dir / "face.csv").string(), "-o", "-"});
  REQUIRE(result.exit_code == 0);
  const auto small = parse_svg(result.out);
  CHECK(count_class(small, "fp") == 3);
  CHECK(count_class(small, "region") == 1);  // only region 16 (2.1) has points; the pupils are unowned

  CHECK(run_fapkit({"render", wave, "--frame", "100", "-o", "-"}).exit_code == 1);
  CHECK(run_fapkit({"render", wave, "--frame", "3", "--apex", "-o", "-"}).exit_code == 2);
}

TEST_CASE("fapkit render --plateau draws the plateau's median frame, as fap2fdt --plateau chooses it") {
  const std::string wave = (test_data() / "wave.fap").string();
  const CommandResult result = run_fapkit({"render", wave, "--plateau", "-o", "-"});
  REQUIRE(result.exit_code == 0);
  const auto plateau = parse_svg(result.out);
  CHECK(count_class(plateau, "arrow") > 5);
  const ChosenFrame chosen = choose_frame(read_fap_file(wave), FapToFdtConverter(default_rig()), FrameChoice::plateau);
  REQUIRE(chosen.plateau);
  CHECK(legend_text(plateau).find(fmt::format("plateau median of frames {}..{}", chosen.plateau->first,
                                              chosen.plateau->last)) != std::string::npos);
  CHECK(run_fapkit({"render", wave, "--plateau", "--apex"}).exit_code == 2);
  CHECK(run_fapkit({"render", wave, "--plateau", "--frame", "2"}).exit_code == 2);
}

TEST_CASE("render_file_svg: fapkit render's picture of a file, on a face loaded or prepared, refusals") {
  const std::string smile = smile_table_path(), wave = wave_stream_path();
  RenderRequest request;
  const std::string table = render_file_svg(smile, request);
  CHECK(table.find("smile.fdt") != std::string::npos);
  CHECK(table.find("(built in)") != std::string::npos);
  // The same face prepared already, labelled as the command labels the built-in one.
  CHECK(render_file_svg(smile, request, default_rig(), face_label(default_face().name, std::string(default_face_path))) == table);
  // A stream's apex names its frame; a landmark set its layout.
  request.choice = FrameChoice::apex;
  CHECK(render_file_svg(wave, request).find(", apex") != std::string::npos);
  CHECK_THROWS_WITH_AS(render_file_svg(landmark_data_path("smile68.pts"), request), doctest::Contains("--apex"),
                       InvalidRequest);
  request.choice = FrameChoice::index;
  CHECK(render_file_svg(landmark_data_path("smile68.pts"), request).find("layout ibug68 (68 points)") != std::string::npos);
  request.field = true;
  CHECK_THROWS_WITH_AS(render_file_svg(wave, request), doctest::Contains("--field draws an FDT"), InvalidRequest);
  CHECK(render_file_svg(smile, request) != table);
  // A face that does not load is not loaded for a picture that needs none.
  request.field = false;
  request.face = "no-such-face.xml";
  CHECK_NOTHROW(render_file_svg(landmark_data_path("smile68.pts"), request));
  CHECK_THROWS_AS(render_file_svg(smile, request), IoError);
}
