#pragma once
// The drawing pieces that the pictures of faces and of landmark sets share: the page (model
// coordinates, y up, to pixels, y down), the SVG text being written, region colours and outlines,
// and the legend's common part.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/faces/regions.hpp"
#include "fapkit/model/point_alignment.hpp"
#include "fapkit/pictures/render.hpp"
#include "pictures/outline.hpp"

namespace fapkit::detail {

// Page layout, in pixels.
inline constexpr double face_width = 720, face_height_max = 900, margin = 28, panel_width = 300;
inline constexpr double region_padding = 11;  // outline distance around a region's points
inline constexpr double small_region = 24;    // extent of points below which a number goes outside
inline constexpr double marker_radius = 3.2;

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

class SvgWriter {
 public:
  std::string text;
  template <typename... Args>
  void line(fmt::format_string<Args...> format, Args&&... args) {
    text += fmt::format(format, std::forward<Args>(args)...);
    text += '\n';
  }
};

// A region's colour, "#rrggbb".
std::string colour_of_region(int number);
// SVG path data through the pixels.
std::string path_data(const std::vector<Vec2>& pixels, bool closed);

// The XML declaration, the <svg> element of that size, its title and a white background.
void start_document(SvgWriter& svg, double width, double height, const std::string& title);

// Per region ([k - 1] is region k), the points it is drawn around, in pixels.
using RegionPixels = std::array<std::vector<Vec2>, region_count>;
// Each region with points as a padded, numbered outline in its colour ("region", id "region-<n>").
void draw_regions(SvgWriter& svg, const RegionSet& regions, const RegionPixels& points);
void draw_region_numbers(SvgWriter& svg, const RegionSet& regions, const RegionPixels& points);

// Opens the legend group at x and writes its title, the legend's entries and the region list;
// returns the height below them where a picture's marker key goes. The caller closes the group.
double draw_legend_start(SvgWriter& svg, const Legend& legend, const RegionSet& regions, double x);

}  // namespace fapkit::detail
