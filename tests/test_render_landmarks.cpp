// fapkit/pictures/render_landmarks.hpp: a landmark set drawn as SVG, each landmark in its region's
// colour, feature points ringed, the layout's pupils crossed.
#include <fmt/format.h>

#include <string>

#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/pictures/render_landmarks.hpp"
#include "landmark_faces.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

int count_class(const pugi::xml_document& svg, const char* name) {
  int count = 0;
  for (const pugi::xpath_node& node : svg.select_nodes(fmt::format("//*[@class='{}']", name).c_str())) {
    (void)node;
    ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("the 68 landmarks of the default face: one marker each, feature points ringed, both pupils, regions drawn") {
  const LandmarkLayout layout = builtin_layout("ibug68");
  const LandmarkFrame set = ibug68_on(default_face());
  const std::string text = render_landmarks_svg(set, layout, {"face.pts", {}, {}, "layout ibug68"}, {true});
  const pugi::xml_document svg = parse_xml(text, "svg");
  CHECK(count_class(svg, "landmark") == 68);
  int feature_points = 0;
  for (const LayoutLandmark& landmark : layout.landmarks) feature_points += landmark.feature_point >= 0;
  CHECK(feature_points > 0);
  CHECK(count_class(svg, "fp-landmark") == feature_points);
  CHECK(count_class(svg, "label") == 68);
  CHECK(svg.select_node("//*[@id='pupil-3.6']"));
  CHECK(svg.select_node("//*[@id='pupil-3.5']"));
  CHECK(svg.select_node("//*[@id='landmark-67']"));
  // Each landmark's title names its region, where it has one.
  int in_regions = 0, titled = 0;
  for (std::size_t i = 0; i < 68; ++i) {
    const pugi::xml_node marker = svg.select_node(fmt::format("//*[@id='landmark-{}']", i).c_str()).node();
    const std::string title = marker.child("title").text().get();
    titled += title.starts_with(fmt::format("landmark {}", i));
    in_regions += layout.landmarks[i].region > 0;
    if (layout.landmarks[i].region > 0) CHECK(title.find(fmt::format("region {}", layout.landmarks[i].region)) != std::string::npos);
  }
  CHECK(titled == 68);
  CHECK(in_regions > 40);
  CHECK(text.find("face.pts") != std::string::npos);
}

TEST_CASE("without labels no label is written, a set whose pupils its layout cannot place is refused") {
  const LandmarkLayout layout = builtin_layout("ibug68");
  LandmarkFrame set = ibug68_on(default_face());
  CHECK(count_class(parse_xml(render_landmarks_svg(set, layout, {}), "svg"), "label") == 0);
  for (std::size_t eye = 36; eye < 48; ++eye) set.points[eye].reset();
  CHECK_THROWS_AS(render_landmarks_svg(set, layout, {}), ParseError);
}
