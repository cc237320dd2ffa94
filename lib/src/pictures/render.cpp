#include "fapkit/pictures/render.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fapkit/core/error.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "pictures/svg_text.hpp"

namespace fapkit {
namespace {

using detail::svg_escape;

constexpr double pi = 3.14159265358979323846;

// Page layout, in pixels.
constexpr double face_width = 720, face_height_max = 900, margin = 28, panel_width = 300;
constexpr double region_padding = 11;  // outline distance around a region's points
constexpr double small_region = 24;    // extent of points below which a number goes outside
constexpr double marker_radius = 3.2;
constexpr int grid_lines = 6, grid_samples = 24;

// Displacements below this fraction of the pupil distance are rounding, not motion.
constexpr double moved_tolerance = 1e-9;

std::vector<Vec2> present_frontal(const Face& face, const std::vector<int>& points) {
  std::vector<Vec2> out;
  for (int index : points)
    if (const auto& p = face.points[std::size_t(index)]) out.push_back(frontal(*p));
  return out;
}

// Model coordinates (y up) to page pixels (y down).
class Page {
 public:
  explicit Page(const std::vector<Vec2>& points) {
    double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x, min_y = min_x, max_y = -min_x;
    for (Vec2 p : points) {
      min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    if (points.empty()) min_x = max_x = min_y = max_y = 0;
    const double w = std::max(max_x - min_x, 1e-9), h = std::max(max_y - min_y, 1e-9);
    scale_ = std::min(face_width / w, face_height_max / h);
    left_ = min_x, top_ = max_y;
    width_ = w * scale_, height_ = h * scale_;
  }
  Vec2 operator()(Vec2 model) const {
    return {margin + (model.x - left_) * scale_, margin + (top_ - model.y) * scale_};
  }
  double scale() const { return scale_; }   // pixels per model unit
  double width() const { return width_; }   // of the drawn face, without margins
  double height() const { return height_; }

 private:
  double scale_ = 1, left_ = 0, top_ = 0, width_ = 0, height_ = 0;
};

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

// The hull of discs around the points: an outline that also surrounds one or two points.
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

const std::string& point_id(std::size_t index) { return feature_point_table()[index].id; }

bool moved(Vec3 from, Vec3 to, double tolerance) { return norm(frontal(to) - frontal(from)) > tolerance; }

class SvgWriter {
 public:
  std::string text;
  template <typename... Args>
  void line(fmt::format_string<Args...> format, Args&&... args) {
    text += fmt::format(format, std::forward<Args>(args)...);
    text += '\n';
  }
};

void draw_regions(SvgWriter& svg, const Face& face, const RegionSet& regions, const Page& page) {
  svg.line("<g id=\"regions\">");
  for (const Region& region : regions.regions) {
    std::vector<Vec2> pixels;
    for (Vec2 p : present_frontal(face, region.owned)) pixels.push_back(page(p));
    if (pixels.empty()) continue;
    const std::string colour = colour_of_region(region.number);
    svg.line("<path class=\"region\" id=\"region-{}\" d=\"{}\" fill=\"{}\" fill-opacity=\"0.10\" stroke=\"{}\" "
             "stroke-width=\"1.6\" stroke-linejoin=\"round\"><title>{} {}</title></path>",
             region.number, path_data(padded_outline(pixels, region_padding), true), colour, colour, region.number,
             svg_escape(region.name));
  }
  svg.line("</g>");
}

void draw_region_numbers(SvgWriter& svg, const Face& face, const RegionSet& regions, const Page& page) {
  svg.line("<g id=\"region-numbers\" font-family=\"sans-serif\" font-size=\"15\" font-weight=\"bold\" "
           "text-anchor=\"middle\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\">");
  for (const Region& region : regions.regions) {
    std::vector<Vec2> pixels;
    for (Vec2 p : present_frontal(face, region.owned)) pixels.push_back(page(p));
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

// The region's bounding box in the pupil frame, padded, as grid lines bent by its map.
void draw_grids(SvgWriter& svg, const Scene& scene, const RegionSet& regions, const Page& page) {
  if (!scene.pupils || std::none_of(scene.maps.begin(), scene.maps.end(), [](const auto& map) { return map.has_value(); }))
    return;
  const PupilFrame& frame = *scene.pupils;
  const double pad = region_padding / page.scale() / frame.scale();
  svg.line("<g id=\"grids\" fill=\"none\" stroke-width=\"0.9\" stroke-opacity=\"0.85\">");
  for (const Region& region : regions.regions) {
    const auto& map = scene.maps[std::size_t(region.number - 1)];
    std::vector<Vec2> points = present_frontal(scene.neutral, region.owned);
    if (!map || points.empty()) continue;
    Vec2 low{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}, high = -1.0 * low;
    for (Vec2 p : points) {
      const Vec2 n = frame.forward(p);
      low = {std::min(low.x, n.x), std::min(low.y, n.y)}, high = {std::max(high.x, n.x), std::max(high.y, n.y)};
    }
    low = low - Vec2{pad, pad}, high = high + Vec2{pad, pad};
    auto warped = [&](double u, double v) {
      return page(frame.inverse(map->apply({low.x + u * (high.x - low.x), low.y + v * (high.y - low.y)})));
    };
    std::string d;
    for (int line = 0; line < grid_lines; ++line) {
      const double fixed = double(line) / (grid_lines - 1);
      std::vector<Vec2> across, down;
      for (int s = 0; s <= grid_samples; ++s) {
        const double t = double(s) / grid_samples;
        across.push_back(warped(t, fixed));
        down.push_back(warped(fixed, t));
      }
      d += path_data(across, false) + " " + path_data(down, false) + " ";
    }
    d.pop_back();
    svg.line("<path class=\"grid\" id=\"grid-{}\" stroke=\"{}\" d=\"{}\"/>", region.number,
             colour_of_region(region.number), d);
  }
  svg.line("</g>");
}

void draw_contours(SvgWriter& svg, const Face& face, const Page& page, const char* id, const char* colour,
                   const char* dash) {
  svg.line("<g id=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.3\" stroke-linejoin=\"round\"{}>", id, colour,
           dash);
  for (const auto& contour : face_contours()) {
    // A missing point breaks the polyline; the pieces on either side are still drawn.
    std::vector<Vec2> piece;
    auto flush = [&] {
      if (piece.size() >= 2) svg.line("<path class=\"contour\" d=\"{}\"/>", path_data(piece, false));
      piece.clear();
    };
    for (const auto& id_of_point : contour) {
      if (const auto& p = face.at(id_of_point))
        piece.push_back(page(frontal(*p)));
      else
        flush();
    }
    flush();
  }
  svg.line("</g>");
}

void draw_markers(SvgWriter& svg, const Face& face, const Page& page, const char* cls, const char* fill,
                  const char* stroke) {
  svg.line("<g id=\"{}-markers\" fill=\"{}\" stroke=\"{}\" stroke-width=\"1\">", cls, fill, stroke);
  for (std::size_t i = 0; i < face.points.size(); ++i)
    if (const auto& p = face.points[i]) {
      const Vec2 at = page(frontal(*p));
      svg.line("<circle class=\"{}\" id=\"{}-{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\"><title>{}</title></circle>", cls,
               cls, point_id(i), at.x, at.y, marker_radius, point_id(i));
    }
  svg.line("</g>");
}

void draw_labels(SvgWriter& svg, const Face& face, const Page& page) {
  svg.line("<g id=\"labels\" font-family=\"sans-serif\" font-size=\"10\" fill=\"#202020\" stroke=\"#ffffff\" "
           "stroke-width=\"2.5\" paint-order=\"stroke\">");
  std::vector<Vec2> placed;
  for (std::size_t i = 0; i < face.points.size(); ++i)
    if (const auto& p = face.points[i]) {
      const Vec2 at = page(frontal(*p));
      // Points that coincide (a closed mouth's inner lips) stack their labels downwards.
      const auto same_place = std::count_if(placed.begin(), placed.end(), [&](Vec2 q) { return norm(q - at) < 0.5; });
      placed.push_back(at);
      svg.line("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\">{}</text>", at.x + 4.5,
               at.y - 4.5 + 10.0 * double(same_place), point_id(i));
    }
  svg.line("</g>");
}

// One path per moved point: the shaft and a head whose size follows the arrow's length.
void draw_arrows(SvgWriter& svg, const Face& neutral, const Face& deformed, const Page& page, double tolerance) {
  svg.line("<g id=\"arrows\" fill=\"none\" stroke=\"#1c4fa0\" stroke-width=\"1.6\" stroke-linecap=\"round\">");
  for (std::size_t i = 0; i < neutral.points.size(); ++i) {
    const auto& from = neutral.points[i];
    const auto& to = deformed.points[i];
    if (!from || !to || !moved(*from, *to, tolerance)) continue;
    const Vec2 a = page(frontal(*from)), b = page(frontal(*to)), along = b - a;
    const double length = norm(along);
    std::string d = fmt::format("M{:.1f} {:.1f} L{:.1f} {:.1f}", a.x, a.y, b.x, b.y);
    if (length > 1e-6) {
      const double head = std::min(7.0, 0.45 * length);
      const Vec2 unit = (1.0 / length) * along, normal{-unit.y, unit.x};
      const Vec2 left = b - head * unit + 0.5 * head * normal, right = b - head * unit - 0.5 * head * normal;
      d += fmt::format(" M{:.1f} {:.1f} L{:.1f} {:.1f} L{:.1f} {:.1f}", left.x, left.y, b.x, b.y, right.x, right.y);
    }
    svg.line("<path class=\"arrow\" id=\"arrow-{}\" d=\"{}\"/>", point_id(i), d);
  }
  svg.line("</g>");
}

void draw_legend(SvgWriter& svg, const Scene& scene, const Legend& legend, const RegionSet& regions, double x) {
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
  y += 30;
  svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\"><tspan fill=\"#505050\">&#9679;</tspan> {}</text>", x, y,
           scene.deformed ? "neutral feature point" : "feature point");
  if (scene.deformed) {
    svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\"><tspan fill=\"#c0182a\">&#9679;</tspan> deformed feature point</text>",
             x, y + 17);
    svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\"><tspan fill=\"#1c4fa0\">&#8594;</tspan> displacement</text>", x,
             y + 34);
    svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\">grid: the region's map</text>", x, y + 51);
  }
  svg.line("</g>");
}

}  // namespace

const std::vector<std::vector<std::string>>& face_contours() {
  static const std::vector<std::vector<std::string>> contours = {
      {"4.6", "4.4", "4.2"},                                                               // right brow
      {"4.1", "4.3", "4.5"},                                                               // left brow
      {"3.12", "3.2", "3.8", "3.4", "3.12"},                                               // right eye
      {"3.11", "3.1", "3.7", "3.3", "3.11"},                                               // left eye
      {"9.6", "9.14", "9.2", "9.4", "9.15", "9.5", "9.1", "9.13", "9.7"},                  // nose
      {"9.12", "9.3"},                                                                     // nose ridge
      {"8.4", "8.6", "8.9", "8.1", "8.10", "8.5", "8.3", "8.7", "8.2", "8.8", "8.4"},      // outer lips
      {"2.5", "2.7", "2.2", "2.6", "2.4", "2.8", "2.3", "2.9", "2.5"},                     // inner lips
      {"10.8", "2.14", "2.12", "2.1", "2.11", "2.13", "10.7"},                             // jaw
      {"11.2", "11.1", "11.3"},                                                            // hairline
  };
  return contours;
}

Scene face_scene(const Face& face) { return {face, std::nullopt, std::nullopt, {}}; }

Scene fdt_scene(const FaceRig& rig, const Fdt& table) {
  Scene scene{rig.face(), deformed_face(rig, table), rig.pupils(), {}};
  for (int k = 1; k <= region_count; ++k) scene.maps[std::size_t(k - 1)] = table.region(k);
  return scene;
}

Scene frame_scene(const FaceRig& rig, const FapFrame& frame) {
  Scene scene{rig.face(), apply_faps(rig, frame).face, rig.pupils(), {}};
  const FrameFdt fitted = FapToFdtConverter(rig).convert(frame);
  const double tolerance = moved_tolerance * rig.pupils().scale();
  for (int region = 1; region <= region_count; ++region) {
    const auto& owned = rig.owned(region);
    const bool any_moved = std::any_of(owned.begin(), owned.end(), [&](int index) {
      return moved(*rig.face().points[std::size_t(index)], *scene.deformed->points[std::size_t(index)], tolerance);
    });
    if (any_moved) scene.maps[std::size_t(region - 1)] = fitted.table.region(region);
  }
  return scene;
}

std::string render_svg(const Scene& scene, const Legend& legend, const RenderOptions& options,
                       const RegionSet& regions) {
  std::vector<Vec2> extent;
  for (const Face* face : {&scene.neutral, scene.deformed ? &*scene.deformed : nullptr})
    if (face)
      for (const auto& p : face->points)
        if (p) extent.push_back(frontal(*p));
  const Page page(extent);
  const double panel_x = margin + page.width() + 2 * margin;
  const double width = panel_x + panel_width, height = std::max(page.height() + 2 * margin, 560.0);

  SvgWriter svg;
  svg.line("<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
  svg.line("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\">",
           width, height, width, height);
  svg.line("<title>{}</title>", svg_escape(legend.input.empty() ? std::string("fapkit render") : legend.input));
  svg.line("<rect id=\"background\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>");
  draw_regions(svg, scene.neutral, regions, page);
  draw_grids(svg, scene, regions, page);
  if (scene.deformed) {
    // A scene built by hand without its pupil frame draws every move.
    const double tolerance = scene.pupils ? moved_tolerance * scene.pupils->scale() : 0;
    draw_contours(svg, scene.neutral, page, "neutral-contours", "#9a9a9a", " stroke-dasharray=\"4 3\"");
    draw_contours(svg, *scene.deformed, page, "deformed-contours", "#c0182a", "");
    draw_arrows(svg, scene.neutral, *scene.deformed, page, tolerance);
    draw_markers(svg, scene.neutral, page, "fp", "#ffffff", "#505050");
    draw_markers(svg, *scene.deformed, page, "fp-deformed", "#c0182a", "#ffffff");
  } else {
    draw_contours(svg, scene.neutral, page, "neutral-contours", "#505050", "");
    draw_markers(svg, scene.neutral, page, "fp", "#505050", "#ffffff");
  }
  if (options.labels) draw_labels(svg, scene.deformed ? *scene.deformed : scene.neutral, page);
  draw_region_numbers(svg, scene.neutral, regions, page);
  draw_legend(svg, scene, legend, regions, panel_x);
  svg.line("</svg>");
  return std::move(svg.text);
}

}  // namespace fapkit
