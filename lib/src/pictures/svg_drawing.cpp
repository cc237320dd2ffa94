#include "pictures/svg_drawing.hpp"

#include "core/xml_text.hpp"

namespace fapkit::detail {

std::string colour_of_region(int number) { return hex(region_colour(number)); }

std::string path_data(const std::vector<Vec2>& pixels, bool closed) {
  std::string d;
  for (std::size_t i = 0; i < pixels.size(); ++i)
    d += fmt::format("{}{:.1f} {:.1f}", i == 0 ? "M" : " L", pixels[i].x, pixels[i].y);
  if (closed && !pixels.empty()) d += " Z";
  return d;
}

void draw_regions(SvgWriter& svg, const RegionSet& regions, const RegionPixels& points) {
  svg.line("<g id=\"regions\">");
  for (const Region& region : regions.regions) {
    const std::vector<Vec2>& pixels = points[std::size_t(region.number - 1)];
    if (pixels.empty()) continue;
    const std::string colour = colour_of_region(region.number);
    svg.line("<path class=\"region\" id=\"region-{}\" d=\"{}\" fill=\"{}\" fill-opacity=\"0.10\" stroke=\"{}\" "
             "stroke-width=\"1.6\" stroke-linejoin=\"round\"><title>{} {}</title></path>",
             region.number, path_data(padded_outline(pixels, region_padding), true), colour, colour, region.number,
             xml_escape(region.name));
  }
  svg.line("</g>");
}

void draw_region_numbers(SvgWriter& svg, const RegionSet& regions, const RegionPixels& points) {
  svg.line("<g id=\"region-numbers\" font-family=\"sans-serif\" font-size=\"15\" font-weight=\"bold\" "
           "text-anchor=\"middle\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\">");
  for (const Region& region : regions.regions) {
    const std::vector<Vec2>& pixels = points[std::size_t(region.number - 1)];
    if (pixels.empty()) continue;
    Vec2 at = centroid(pixels);
    // A small region's number would hide its points: it goes below the outline.
    const auto [top, bottom] =
        std::minmax_element(pixels.begin(), pixels.end(), [](Vec2 a, Vec2 b) { return a.y < b.y; });
    const auto [left, right] =
        std::minmax_element(pixels.begin(), pixels.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; });
    if (right->x - left->x < small_region && bottom->y - top->y < small_region)
      at.y = bottom->y + region_padding + 9;
    svg.line("<text class=\"region-number\" x=\"{:.1f}\" y=\"{:.1f}\" fill=\"{}\">{}</text>", at.x, at.y + 5,
             colour_of_region(region.number), region.number);
  }
  svg.line("</g>");
}

void start_document(SvgWriter& svg, double width, double height, const std::string& title) {
  svg.line("<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
  svg.line("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\">",
           width, height, width, height);
  svg.line("<title>{}</title>", xml_escape(title.empty() ? std::string("fapkit render") : title));
  svg.line("<rect id=\"background\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>");
}

double draw_legend_start(SvgWriter& svg, const Legend& legend, const RegionSet& regions, double x) {
  auto or_dash = [](const std::string& s) { return s.empty() ? std::string("-") : xml_escape(s); };
  svg.line("<g id=\"legend\" font-family=\"sans-serif\" font-size=\"13\" fill=\"#202020\">");
  double y = margin + 6;
  svg.line("<text class=\"legend-title\" x=\"{}\" y=\"{}\" font-size=\"17\" font-weight=\"bold\">fapkit render</text>", x, y);
  const std::pair<const char*, const std::string*> rows[] = {
      {"input", &legend.input}, {"frame", &legend.frame}, {"expression", &legend.expression}, {"face", &legend.face}};
  for (const auto& [name, value] : rows) {
    y += 20;
    svg.line("<text class=\"legend-entry\" x=\"{}\" y=\"{}\"><tspan font-weight=\"bold\">{}:</tspan> {}</text>", x, y,
             name, or_dash(*value));
  }
  y += 30;
  svg.line("<text x=\"{}\" y=\"{}\" font-weight=\"bold\">regions</text>", x, y);
  for (const Region& region : regions.regions) {
    y += 17;
    const std::string colour = colour_of_region(region.number);
    svg.line("<rect x=\"{}\" y=\"{}\" width=\"12\" height=\"12\" fill=\"{}\" fill-opacity=\"0.35\" stroke=\"{}\"/>", x,
             y - 10, colour, colour);
    svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\">{} {}</text>", x + 18, y, region.number, xml_escape(region.name));
  }
  return y;
}

}  // namespace fapkit::detail
