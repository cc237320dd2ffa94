#include "fapkit/pictures/portrait.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fapkit/core/error.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {
namespace {

constexpr double pi = 3.14159265358979323846;

struct Colour {
  double r = 0, g = 0, b = 0;
};
Colour operator*(double s, Colour c) { return {s * c.r, s * c.g, s * c.b}; }
Colour mix(Colour a, Colour b, double t) { return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t}; }

// The points the drawing is built from, looked up once; missing ones are collected for one message.
class Points {
 public:
  explicit Points(const Face& face) : face_(face) {}
  Vec2 operator()(const char* id) {
    if (const auto& p = face_.at(id)) return frontal(*p);
    missing_.push_back(id);
    return {};
  }
  void check() const {
    if (!missing_.empty())
      throw InvalidArgument({face_.source}, fmt::format("a portrait needs the feature points {}", fmt::join(missing_, ", ")));
  }

 private:
  const Face& face_;
  std::vector<std::string> missing_;
};

// Catmull-Rom curve through the points, `steps` pieces per span.
std::vector<Vec2> smooth(const std::vector<Vec2>& points, bool closed, int steps = 10) {
  std::vector<Vec2> out;
  const std::size_t n = points.size();
  if (n < 3) return points;
  auto at = [&](long i) {
    if (closed) return points[std::size_t((i % long(n) + long(n)) % long(n))];
    return points[std::size_t(std::clamp(i, 0L, long(n) - 1))];
  };
  const long spans = closed ? long(n) : long(n) - 1;
  for (long i = 0; i < spans; ++i) {
    const Vec2 p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
    for (int s = 0; s < steps; ++s) {
      const double t = double(s) / steps, t2 = t * t, t3 = t2 * t;
      out.push_back(0.5 * ((2 * p1) + t * (p2 - p0) + t2 * (2 * p0 - 5 * p1 + 4 * p2 - p3) + t3 * (3 * p1 - 3 * p2 + p3 - p0)));
    }
  }
  if (!closed) out.push_back(points.back());
  return out;
}

// Signed distance to a closed polygon: negative inside.
double polygon_distance(Vec2 p, const std::vector<Vec2>& polygon) {
  double best = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    best = std::min(best, distance_to_segment(p, a, b));
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside ? -best : best;
}

double polyline_distance(Vec2 p, const std::vector<Vec2>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) best = std::min(best, distance_to_segment(p, line[i], line[i + 1]));
  return best;
}

// Approximate signed distance to an ellipse (exact on its axes, good enough for shading edges).
double ellipse_distance(Vec2 p, Vec2 centre, Vec2 radii) {
  const Vec2 d = p - centre;
  const double k = std::hypot(d.x / radii.x, d.y / radii.y);
  return (k - 1) * std::min(radii.x, radii.y);
}

struct Box {
  Vec2 low, high;
};
Box bounds(const std::vector<Vec2>& points, double pad) {
  Box box{points.front(), points.front()};
  for (Vec2 p : points)
    box.low = {std::min(box.low.x, p.x), std::min(box.low.y, p.y)}, box.high = {std::max(box.high.x, p.x), std::max(box.high.y, p.y)};
  box.low = box.low - Vec2{pad, pad}, box.high = box.high + Vec2{pad, pad};
  return box;
}

// The picture in model units (y up) over an RGB image; pixel (x, y) is sampled at its centre.
class Canvas {
 public:
  Canvas(int size, Vec2 centre, double pixels_per_unit)
      : image(blank_image(size, size, 3)), centre_(centre), k_(pixels_per_unit) {}

  Vec2 to_pixel(Vec2 model) const { return {image.width / 2.0 + (model.x - centre_.x) * k_, image.height / 2.0 - (model.y - centre_.y) * k_}; }
  Vec2 to_model(double x, double y) const { return {centre_.x + (x - image.width / 2.0) / k_, centre_.y - (y - image.height / 2.0) / k_}; }
  // Coverage of an edge at signed distance sd (model units), softened over `blur` units.
  double cover(double sd, double blur = 0) const { return std::clamp(0.5 - sd / std::max(blur, 1 / k_), 0.0, 1.0); }

  // Blends colour(q) with weight coverage(q) over the box's pixels.
  template <class Coverage, class Paint>
  void paint(Box box, Coverage&& coverage, Paint&& colour) {
    const Vec2 a = to_pixel({box.low.x, box.high.y}), b = to_pixel({box.high.x, box.low.y});
    const int x0 = std::max(0, int(std::floor(a.x))), x1 = std::min(image.width - 1, int(std::ceil(b.x)));
    const int y0 = std::max(0, int(std::floor(a.y))), y1 = std::min(image.height - 1, int(std::ceil(b.y)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Vec2 q = to_model(x, y);
        const double c = coverage(q);
        if (c <= 0) continue;
        const Colour value = colour(q);
        std::uint8_t* pixel = image.at(x, y);
        const double channel[3] = {value.r, value.g, value.b};
        for (int i = 0; i < 3; ++i) pixel[i] = std::uint8_t(std::clamp(std::lround(pixel[i] + (channel[i] - pixel[i]) * c), 0L, 255L));
      }
  }
  void fill(const std::vector<Vec2>& polygon, Colour colour, double opacity = 1, double blur = 0) {
    paint(bounds(polygon, blur + 2 / k_), [&](Vec2 q) { return opacity * cover(polygon_distance(q, polygon), blur); },
          [&](Vec2) { return colour; });
  }
  void stroke(const std::vector<Vec2>& line, double width, Colour colour, double opacity = 1, double blur = 0) {
    paint(bounds(line, width + blur + 2 / k_),
          [&](Vec2 q) { return opacity * cover(polyline_distance(q, line) - width / 2, blur); }, [&](Vec2) { return colour; });
  }
  void ellipse(Vec2 centre, Vec2 radii, Colour colour, double opacity = 1, double blur = 0) {
    const Vec2 pad{radii.x + blur + 2 / k_, radii.y + blur + 2 / k_};
    paint({centre - pad, centre + pad}, [&](Vec2 q) { return opacity * cover(ellipse_distance(q, centre, radii), blur); },
          [&](Vec2) { return colour; });
  }

  Image image;

 private:
  Vec2 centre_;
  double k_;
};

// Light on a head-sized ellipsoid: 1 facing the light, darker toward the edges.
double shading(Vec2 q, Vec2 centre, Vec2 radii) {
  const double nx = (q.x - centre.x) / radii.x, ny = (q.y - centre.y) / radii.y;
  const double nz = std::sqrt(std::max(0.0, 1 - nx * nx - ny * ny));
  const double lx = -0.35, ly = 0.45, lz = 0.82;  // from the upper left, in front
  return 0.72 + 0.28 * std::max(0.0, nx * lx + ny * ly + nz * lz);
}

}  // namespace

Portrait draw_portrait(const Face& face, int size) {
  if (size < 64 || size > 8192) throw InvalidArgument({}, fmt::format("a portrait of {} pixels: 64 to 8192 allowed", size));
  Points p(face);
  const Vec2 r_pupil = p("3.6"), l_pupil = p("3.5"), chin = p("2.1"), top = p("11.4"), r_temple = p("10.10"),
             l_temple = p("10.9");
  const std::vector<Vec2> jaw = {l_temple, p("10.7"), p("2.13"), p("2.11"), chin, p("2.12"), p("2.14"), p("10.8"), r_temple};
  const std::vector<Vec2> hairline = {p("11.2"), p("11.1"), p("11.3")};
  const std::vector<Vec2> r_ear = {p("10.2"), p("10.4"), p("10.6")}, l_ear = {p("10.1"), p("10.3"), p("10.5")};
  const std::vector<Vec2> r_brow = {p("4.6"), p("4.4"), p("4.2")}, l_brow = {p("4.1"), p("4.3"), p("4.5")};
  const std::vector<Vec2> r_eye = {p("3.12"), p("3.2"), p("3.8"), p("3.4")}, l_eye = {p("3.11"), p("3.1"), p("3.7"), p("3.3")};
  const std::vector<Vec2> lips = {p("8.4"), p("8.6"), p("8.9"), p("8.1"), p("8.10"), p("8.5"),
                                  p("8.3"), p("8.7"), p("8.2"), p("8.8")};
  const std::vector<Vec2> mouth = {p("8.4"), p("2.5"), p("2.7"), p("2.2"), p("2.6"), p("2.4"), p("8.3")};
  const std::vector<Vec2> r_nose = {p("9.6"), p("9.14"), p("9.2"), p("9.4"), p("9.15")},
                          l_nose = {p("9.7"), p("9.13"), p("9.1"), p("9.5"), p("9.15")};
  const Vec2 nose_tip = p("9.3"), r_cheek = p("5.4"), l_cheek = p("5.3"), mouth_middle = p("2.2");
  p.check();
  const double iris = 0.5 * measure_fapu(face).irisd0;

  // Page: the head from chin to crown, with room for hair, shoulders and a margin.
  const double head_height = top.y - chin.y, span = 1.3 * head_height;
  Canvas canvas(size, {0.5 * (l_temple.x + r_temple.x), chin.y + 0.42 * head_height}, size / span);

  const Colour skin{236, 196, 168}, skin_dark{196, 146, 122}, hair{64, 44, 32}, lip{186, 86, 88}, white{246, 244, 238};
  const Vec2 head_centre{0.5 * (l_temple.x + r_temple.x), 0.5 * (top.y + chin.y)};
  const Vec2 head_radii{0.5 * (l_temple.x - r_temple.x) * 1.08, 0.5 * head_height};

  // Background: a vertical gradient.
  canvas.paint({canvas.to_model(0, size), canvas.to_model(size, 0)}, [](Vec2) { return 1.0; }, [&](Vec2 q) {
    const double t = std::clamp((q.y - chin.y) / span + 0.3, 0.0, 1.0);
    return mix(Colour{150, 166, 188}, Colour{206, 218, 230}, t);
  });
  // Neck and shoulders.
  const double width = l_temple.x - r_temple.x;
  const std::vector<Vec2> neck = {{r_temple.x + 0.2 * width, chin.y + 0.15 * head_height}, {l_temple.x - 0.2 * width, chin.y + 0.15 * head_height},
                                  {l_temple.x - 0.16 * width, chin.y - 0.5 * head_height}, {r_temple.x + 0.16 * width, chin.y - 0.5 * head_height}};
  canvas.fill(neck, skin_dark);
  canvas.ellipse({head_centre.x, chin.y - 0.32 * head_height}, {1.3 * width, 0.36 * width}, Colour{58, 86, 132});
  // Hair behind the head; the hair over the forehead (below) is shaded the same way.
  const auto hair_colour = [&](Vec2 q) { return (0.5 + 0.4 * shading(q, head_centre, head_radii)) * hair; };
  const Vec2 hair_centre{head_centre.x, head_centre.y + 0.12 * head_height}, hair_radii{1.14 * head_radii.x, 0.98 * head_radii.y};
  canvas.paint({hair_centre - hair_radii - Vec2{2, 2}, hair_centre + hair_radii + Vec2{2, 2}},
               [&](Vec2 q) { return canvas.cover(ellipse_distance(q, hair_centre, hair_radii)); }, hair_colour);
  // Ears.
  for (const auto* ear : {&r_ear, &l_ear}) {
    const Box box = bounds(*ear, 0);
    const Vec2 centre = 0.5 * (box.low + box.high), radii{0.08 * width, 0.5 * (box.high.y - box.low.y) + 0.01 * head_height};
    canvas.paint({centre - radii - Vec2{2, 2}, centre + radii + Vec2{2, 2}},
                 [&](Vec2 q) { return canvas.cover(ellipse_distance(q, centre, radii)); },
                 [&](Vec2 q) { return shading(q, centre, radii) * skin; });
  }
  // Head: the crown as half an ellipse over the temples, the jaw as a curve through its points.
  std::vector<Vec2> head;
  const Vec2 crown_centre{0.5 * (l_temple.x + r_temple.x), 0.5 * (l_temple.y + r_temple.y)};
  const Vec2 crown_radii{0.5 * (l_temple.x - r_temple.x), top.y - crown_centre.y};
  for (int i = 0; i <= 48; ++i) {
    const double t = pi * i / 48;
    head.push_back({crown_centre.x - crown_radii.x * std::cos(t), crown_centre.y + crown_radii.y * std::sin(t)});
  }
  const std::vector<Vec2> jaw_curve = smooth(jaw, false);
  head.insert(head.end(), jaw_curve.begin() + 1, jaw_curve.end() - 1);
  canvas.paint(bounds(head, 2), [&](Vec2 q) { return canvas.cover(polygon_distance(q, head)); },
               [&](Vec2 q) { return shading(q, head_centre, head_radii) * skin; });
  // Hair over the forehead: inside the head, above a curve through the hairline that runs out
  // to the temples.
  std::vector<Vec2> hair_shape = smooth({{r_temple.x - 0.02 * width, r_temple.y + 0.1 * head_height}, hairline[0], hairline[1],
                                         hairline[2], {l_temple.x + 0.02 * width, l_temple.y + 0.1 * head_height}},
                                        false);
  hair_shape.push_back({l_temple.x + 0.1 * width, top.y + 0.2 * head_height});
  hair_shape.push_back({r_temple.x - 0.1 * width, top.y + 0.2 * head_height});
  canvas.paint(bounds(hair_shape, 2),
               [&](Vec2 q) {
                 return std::min(canvas.cover(polygon_distance(q, hair_shape)),
                                 canvas.cover(ellipse_distance(q, hair_centre, hair_radii)));
               },
               hair_colour);
  // Cheeks, a soft blush; the nose's sides and tip, shading and light.
  for (Vec2 cheek : {r_cheek, l_cheek})
    canvas.ellipse(cheek - Vec2{0, 0.04 * head_height}, {0.11 * width, 0.08 * head_height}, Colour{226, 150, 140}, 0.35, 0.08 * width);
  const double stroke = 0.012 * width;
  for (const auto* side : {&r_nose, &l_nose}) canvas.stroke(smooth(*side, false), 1.5 * stroke, skin_dark, 0.55, 2 * stroke);
  canvas.ellipse(nose_tip, {0.045 * width, 0.03 * width}, Colour{250, 222, 204}, 0.6, 0.03 * width);
  for (const auto* side : {&r_nose, &l_nose}) {
    const Vec2 nostril = 0.5 * ((*side)[3] + (*side)[4]) + Vec2{0, 0.012 * width};
    canvas.ellipse(nostril, {0.028 * width, 0.013 * width}, Colour{110, 64, 58}, 0.9, 0.008 * width);
  }
  // Brows.
  for (const auto* brow : {&r_brow, &l_brow}) canvas.stroke(smooth(*brow, false), 3.2 * stroke, hair, 1, stroke);
  // Eyes: the white, the iris around the pupil, the pupil, a highlight, the lids' lines.
  for (const auto& eye_and_pupil : {std::pair{&r_eye, r_pupil}, std::pair{&l_eye, l_pupil}}) {
    const Vec2 pupil = eye_and_pupil.second;  // a plain variable: lambdas capture it (clang 14)
    const std::vector<Vec2> almond = smooth(*eye_and_pupil.first, true);
    canvas.fill(almond, white);
    const auto in_eye = [&](Vec2 q) { return canvas.cover(polygon_distance(q, almond)); };
    canvas.paint(bounds(almond, 1), [&](Vec2 q) { return std::min(in_eye(q), canvas.cover(norm(q - pupil) - iris)); },
                 [&](Vec2 q) { return mix(Colour{96, 136, 168}, Colour{40, 66, 96}, std::clamp(norm(q - pupil) / iris, 0.0, 1.0)); });
    canvas.paint(bounds(almond, 1), [&](Vec2 q) { return std::min(in_eye(q), canvas.cover(norm(q - pupil) - 0.42 * iris)); },
                 [](Vec2) { return Colour{16, 16, 20}; });
    canvas.ellipse(pupil + Vec2{-0.3 * iris, 0.35 * iris}, {0.16 * iris, 0.16 * iris}, white, 0.9);
    const std::vector<Vec2> upper(almond.begin(), almond.begin() + long(almond.size() / 2) + 1);
    canvas.stroke(upper, 1.3 * stroke, Colour{60, 38, 34});
    canvas.stroke(std::vector<Vec2>(almond.begin() + long(almond.size() / 2), almond.end()), 0.6 * stroke, skin_dark, 0.8);
  }
  // Lips and the line between them.
  const std::vector<Vec2> lip_shape = smooth(lips, true);
  canvas.fill(lip_shape, lip);
  canvas.paint(bounds(lip_shape, 1),
               [&](Vec2 q) { return q.y > mouth_middle.y ? 0.35 * canvas.cover(polygon_distance(q, lip_shape)) : 0.0; },
               [](Vec2) { return Colour{140, 56, 64}; });
  canvas.stroke(smooth(mouth, false), 1.1 * stroke, Colour{96, 34, 42});

  Portrait portrait{std::move(canvas.image), {}};
  for (const auto& point : face.points)
    portrait.landmarks.push_back(point ? std::optional<Vec2>(canvas.to_pixel(frontal(*point))) : std::nullopt);
  return portrait;
}

ImageFace portrait_face(const Portrait& portrait) {
  LandmarkFrame frame;
  frame.where = {"portrait"};
  for (const auto& p : portrait.landmarks) frame.points.push_back(p ? std::optional<Vec2>(Vec2{p->x, -p->y}) : std::nullopt);
  return locate_face(frame, feature_point_layout(), portrait.image.width, portrait.image.height);
}

}  // namespace fapkit
