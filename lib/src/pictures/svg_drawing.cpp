#include "pictures/svg_drawing.hpp"

#include "pictures/svg_text.hpp"

namespace fapkit::detail {

constexpr double pi = 3.14159265358979323846;

std::string colour_of_region(int number) {
  // Hues stepped by 7/16 of the circle, so that neighbouring numbers differ clearly.
  const double hue = std::fmod((number - 1) * 7.0 / 16.0, 1.0) * 6.0, s = 0.72, l = 0.40;
  const double c = (1 - std::abs(2 * l - 1)) * s, x = c * (1 - std::abs(std::fmod(hue, 2.0) - 1)), m = l - c / 2;
  double r = 0, g = 0, b = 0;
  switch (int(hue)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  auto byte = [&](double v) { return int(std::lround((v + m) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(r), byte(g), byte(b));
}

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Monotone-chain convex hull, counter-clockwise.
std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (Vec2 p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

std::vector<Vec2> padded_outline(const std::vector<Vec2>& pixels, double radius) {
  constexpr int steps = 16;
  std::vector<Vec2> discs;
  for (Vec2 p : pixels)
    for (int i = 0; i < steps; ++i) {
      const double t = 2 * pi * i / steps;
      discs.push_back({p.x + radius * std::cos(t), p.y + radius * std::sin(t)});
    }
  return convex_hull(std::move(discs));
}

std::string path_data(const std::vector<Vec2>& pixels, bool closed) {
  std::string d;
  for (std::size_t i = 0; i < pixels.size(); ++i)
    d += fmt::format("{}{:.1f} {:.1f}", i == 0 ? "M" : " L", pixels[i].x, pixels[i].y);
  if (closed && !pixels.empty()) d += " Z";
  return d;
}

Vec2 centroid(const std::vector<Vec2>& points) {
  Vec2 sum;
  for (Vec2 p : points) sum = sum + p;
  return (1.0 / double(points.size())) * sum;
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
             svg_escape(region.name));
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
  svg.line("<title>{}</title>", svg_escape(title.empty() ? std::string("fapkit render") : title));
  svg.line("<rect id=\"background\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>");
}

double draw_legend_start(SvgWriter& svg, const Legend& legend, const RegionSet& regions, double x) {
  auto or_dash = [](const std::string& s) { return s.empty() ? std::string("-") : svg_escape(s); };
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
    svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\">{} {}</text>", x + 18, y, region.number, svg_escape(region.name));
  }
  return y;
}

}  // namespace fapkit::detail
