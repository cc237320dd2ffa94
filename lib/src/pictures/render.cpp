#include "fapkit/pictures/render.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fapkit/core/error.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "pictures/field_lines.hpp"
#include "pictures/svg_drawing.hpp"
#include "core/xml_text.hpp"

namespace fapkit {
namespace {

using namespace detail;

constexpr int grid_lines = 6, grid_samples = 24;

// Displacements below this fraction of the pupil distance are rounding, not motion.
constexpr double moved_tolerance = 1e-9;

std::vector<Vec2> present_frontal(const Face& face, const std::vector<int>& points) {
  std::vector<Vec2> out;
  for (int index : points)
    if (const auto& p = face.points[std::size_t(index)]) out.push_back(frontal(*p));
  return out;
}

const std::string& point_id(std::size_t index) { return feature_point_table()[index].id; }

bool moved(Vec3 from, Vec3 to, double tolerance) { return norm(frontal(to) - frontal(from)) > tolerance; }

// Each region's owned points that the face has, in pixels.
RegionPixels owned_pixels(const Face& face, const RegionSet& regions, const Page& page) {
  RegionPixels pixels;
  for (const Region& region : regions.regions)
    for (Vec2 p : present_frontal(face, region.owned)) pixels[std::size_t(region.number - 1)].push_back(page(p));
  return pixels;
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
      const Vec2 at{low.x + u * (high.x - low.x), low.y + v * (high.y - low.y)};
      return page(frame.inverse(at + map->displacement(at)));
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

// Each contour's runs of present points, in model coordinates: a missing point breaks a contour,
// the pieces on either side are still drawn.
std::vector<std::vector<Vec2>> contour_pieces(const Face& face) {
  std::vector<std::vector<Vec2>> pieces;
  for (const auto& contour : face_contours()) {
    std::vector<Vec2> piece;
    auto flush = [&] {
      if (piece.size() >= 2) pieces.push_back(piece);
      piece.clear();
    };
    for (const auto& id_of_point : contour) {
      if (const auto& p = face.at(id_of_point))
        piece.push_back(frontal(*p));
      else
        flush();
    }
    flush();
  }
  return pieces;
}

// The neutral contours carried by the scene's field, cut finely so that they bend with it.
std::vector<std::vector<Vec2>> carried_contours(const Scene& scene) {
  const PupilFrame& frame = *scene.pupils;
  std::vector<std::vector<Vec2>> pieces = contour_pieces(scene.neutral);
  for (auto& piece : pieces) {
    for (Vec2& p : piece) p = frame.forward(p);
    piece = carried_path(*scene.field, piece, false, line_piece);
    for (Vec2& p : piece) p = frame.inverse(p);
  }
  return pieces;
}

void draw_contours(SvgWriter& svg, const std::vector<std::vector<Vec2>>& pieces, const Page& page, const char* id,
                   const char* colour, const char* dash) {
  svg.line("<g id=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.3\" stroke-linejoin=\"round\"{}>", id, colour,
           dash);
  for (const auto& piece : pieces) {
    std::vector<Vec2> pixels;
    for (Vec2 p : piece) pixels.push_back(page(p));
    svg.line("<path class=\"contour\" d=\"{}\"/>", path_data(pixels, false));
  }
  svg.line("</g>");
}

// A scene with a field: one grid over the face, carried by the field.
void draw_field_grid(SvgWriter& svg, const Scene& scene, const Page& page) {
  std::string d;
  for (const auto& line : face_grid(*scene.field)) {
    std::vector<Vec2> pixels;
    for (Vec2 p : line) pixels.push_back(page(scene.pupils->inverse(p)));
    d += path_data(pixels, false) + " ";
  }
  if (d.empty()) return;
  d.pop_back();
  svg.line("<g id=\"grids\" fill=\"none\" stroke-width=\"0.8\" stroke-opacity=\"0.7\">");
  svg.line("<path class=\"grid\" id=\"field-grid\" stroke=\"#3f6fb0\" d=\"{}\"/>", d);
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
  double y = draw_legend_start(svg, legend, regions, x);
  y += 30;
  svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\"><tspan fill=\"#505050\">&#9679;</tspan> {}</text>", x, y,
           scene.deformed ? "neutral feature point" : "feature point");
  if (scene.deformed) {
    svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\"><tspan fill=\"#c0182a\">&#9679;</tspan> deformed feature point</text>",
             x, y + 17);
    svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\"><tspan fill=\"#1c4fa0\">&#8594;</tspan> displacement</text>", x,
             y + 34);
    svg.line("<text x=\"{}\" y=\"{}\" font-size=\"12\">grid: {}</text>", x, y + 51,
             scene.field ? "the table's dense field" : "the region's map");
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

Scene face_scene(const Face& face) { return {face, std::nullopt, std::nullopt, {}, std::nullopt}; }

Scene fdt_scene(const FaceRig& rig, const Fdt& table) {
  Scene scene{rig.face(), deformed_face(rig, table), rig.pupils(), {}, std::nullopt};
  const RigMotion motion(rig, table);
  for (std::size_t k = 0; k < scene.maps.size(); ++k) scene.maps[k] = motion.transfer().regions[k];
  return scene;
}

Scene fdt_field_scene(const FaceRig& rig, const Fdt& table) {
  Scene scene = fdt_scene(rig, table);
  std::vector<FieldAnchor> anchors;
  const auto known = known_points(rig, table);
  for (int region = 1; region <= region_count; ++region)
    for (int point : rig.owned(region))
      anchors.push_back(
          {rig.neutral(point), region, feature_point_table()[std::size_t(point)].id, known[std::size_t(point)]});
  scene.field = DeformationField(std::move(anchors), table);
  return scene;
}

Scene frame_scene(const FaceRig& rig, const FapFrame& frame) {
  Scene scene{rig.face(), apply_faps(rig, frame).face, rig.pupils(), {}, std::nullopt};
  const FrameFdt fitted = FapToFdtConverter(rig).convert(frame);
  const double tolerance = moved_tolerance * rig.pupils().scale();
  const RigMotion motion(rig, fitted.table);
  for (int region = 1; region <= region_count; ++region) {
    const auto& owned = rig.owned(region);
    const bool any_moved = std::any_of(owned.begin(), owned.end(), [&](int index) {
      return moved(*rig.face().points[std::size_t(index)], *scene.deformed->points[std::size_t(index)], tolerance);
    });
    if (any_moved) {
      const std::size_t k = std::size_t(region - 1);
      scene.maps[k] = motion.transfer().regions[k];
    }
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
  start_document(svg, width, height, legend.input);
  const RegionPixels owned = owned_pixels(scene.neutral, regions, page);
  draw_regions(svg, regions, owned);
  if (scene.field && scene.pupils)
    draw_field_grid(svg, scene, page);
  else
    draw_grids(svg, scene, regions, page);
  if (scene.deformed) {
    // A scene built by hand without its pupil frame draws every move.
    const double tolerance = scene.pupils ? moved_tolerance * scene.pupils->scale() : 0;
    draw_contours(svg, contour_pieces(scene.neutral), page, "neutral-contours", "#9a9a9a", " stroke-dasharray=\"4 3\"");
    draw_contours(svg, scene.field && scene.pupils ? carried_contours(scene) : contour_pieces(*scene.deformed), page,
                  "deformed-contours", "#c0182a", "");
    draw_arrows(svg, scene.neutral, *scene.deformed, page, tolerance);
    draw_markers(svg, scene.neutral, page, "fp", "#ffffff", "#505050");
    draw_markers(svg, *scene.deformed, page, "fp-deformed", "#c0182a", "#ffffff");
  } else {
    draw_contours(svg, contour_pieces(scene.neutral), page, "neutral-contours", "#505050", "");
    draw_markers(svg, scene.neutral, page, "fp", "#505050", "#ffffff");
  }
  if (options.labels) draw_labels(svg, scene.deformed ? *scene.deformed : scene.neutral, page);
  draw_region_numbers(svg, regions, owned);
  draw_legend(svg, scene, legend, regions, panel_x);
  svg.line("</svg>");
  return std::move(svg.text);
}

}  // namespace fapkit
