#include "fapkit/pictures/render_landmarks.hpp"

#include "fapkit/landmarks/landmark_set.hpp"
#include "pictures/svg_drawing.hpp"
#include "core/xml_text.hpp"

namespace fapkit {

using namespace detail;

namespace {

constexpr double landmark_radius = 2.8, pupil_arm = 6;
constexpr const char* no_region_colour = "#9a9a9a";

std::string landmark_title(std::size_t index, const LayoutLandmark& landmark) {
  std::string title = fmt::format("landmark {}", index);
  if (landmark.feature_point >= 0) title += fmt::format(", feature point {}", feature_point_table()[std::size_t(landmark.feature_point)].id);
  if (landmark.region > 0) title += fmt::format(", region {}", landmark.region);
  return title;
}

}  // namespace

std::string render_landmarks_svg(const LandmarkFrame& frame, const LandmarkLayout& layout, const Legend& legend,
                                 const RenderOptions& options, const RegionSet& regions) {
  const auto pupils = landmark_pupils(frame, layout);
  std::vector<Vec2> extent(pupils.begin(), pupils.end());
  for (const auto& p : frame.points)
    if (p) extent.push_back(*p);
  const Page page(extent);
  const double panel_x = margin + page.width() + 2 * margin;
  const double width = panel_x + panel_width, height = std::max(page.height() + 2 * margin, 560.0);
  auto landmark = [&](std::size_t i) { return i < layout.landmarks.size() ? layout.landmarks[i] : LayoutLandmark{}; };

  SvgWriter svg;
  start_document(svg, width, height, legend.input);
  RegionPixels members;
  for (std::size_t i = 0; i < frame.points.size(); ++i)
    if (frame.points[i] && landmark(i).region > 0) members[std::size_t(landmark(i).region - 1)].push_back(page(*frame.points[i]));
  draw_regions(svg, regions, members);

  svg.line("<g id=\"landmarks\" stroke=\"#ffffff\" stroke-width=\"0.8\">");
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    if (!frame.points[i]) continue;
    const Vec2 at = page(*frame.points[i]);
    const LayoutLandmark info = landmark(i);
    const std::string colour = info.region > 0 ? colour_of_region(info.region) : no_region_colour;
    svg.line("<circle class=\"landmark\" id=\"landmark-{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\" fill=\"{}\"><title>{}</title></circle>",
             i, at.x, at.y, landmark_radius, colour, landmark_title(i, info));
    if (info.feature_point >= 0)
      svg.line("<circle class=\"fp-landmark\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\" fill=\"none\" stroke=\"#202020\" "
               "stroke-width=\"1.2\"/>",
               at.x, at.y, landmark_radius + 2.2);
  }
  svg.line("</g>");

  svg.line("<g id=\"pupils\" stroke=\"#202020\" stroke-width=\"1.8\" stroke-linecap=\"round\">");
  for (std::size_t eye = 0; eye < 2; ++eye) {
    const Vec2 at = page(pupils[eye]);
    svg.line("<path class=\"pupil\" id=\"pupil-{}\" d=\"M{:.1f} {:.1f} L{:.1f} {:.1f} M{:.1f} {:.1f} L{:.1f} {:.1f}\"><title>pupil "
             "{} ({})</title></path>",
             eye == 0 ? "3.6" : "3.5", at.x - pupil_arm, at.y - pupil_arm, at.x + pupil_arm, at.y + pupil_arm,
             at.x - pupil_arm, at.y + pupil_arm, at.x + pupil_arm, at.y - pupil_arm, eye == 0 ? "3.6" : "3.5", layout.name);
  }
  svg.line("</g>");

  if (options.labels) {
    svg.line("<g id=\"labels\" font-family=\"sans-serif\" font-size=\"9\" fill=\"#202020\" stroke=\"#ffffff\" "
             "stroke-width=\"2.5\" paint-order=\"stroke\">");
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
      if (!frame.points[i]) continue;
      const Vec2 at = page(*frame.points[i]);
      const LayoutLandmark info = landmark(i);
      svg.line("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\">{}{}</text>", at.x + 4, at.y - 4, i,
               info.feature_point >= 0 ? " " + feature_point_table()[std::size_t(info.feature_point)].id : "");
    }
    svg.line("</g>");
  }
  draw_region_numbers(svg, regions, members);

  double y = draw_legend_start(svg, legend, regions, panel_x) + 30;
  svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\"><tspan fill=\"{}\">&#9679;</tspan> landmark, in its region's colour "
           "(grey: none)</text>",
           panel_x, y, colour_of_region(12));
  svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\">&#9711; a landmark that is a feature point</text>", panel_x, y + 17);
  svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\">&#10005; pupil, as layout {} gives it</text>", panel_x, y + 34,
           xml_escape(layout.name));
  svg.line("</g>");
  svg.line("</svg>");
  return std::move(svg.text);
}

}  // namespace fapkit
