#pragma once
// Synthetic 68-point landmark sets for tests: the iBUG 300-W layout placed on a face that has
// only MPEG-4 feature points. A landmark that is a feature point sits on it; the others sit at a
// fixed affine combination of feature points (weights summing to 1), chosen so that each lies
// where the 68-point definition puts it, the derived points of specs/layouts/ibug68.xml (lid and
// lip middles) fall on the face's own feature points, and the points of a region are in general
// position (not on one conic), so that a region with six or more points determines its quadratic
// map. An affine change of the face moves the landmarks with it.
#include <initializer_list>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/normalize.hpp"

namespace fapkit::test {

using Placement = std::vector<std::pair<const char*, double>>;

// Index i of the layout is placements()[i].
inline const std::vector<Placement>& ibug68_placements() {
  static const std::vector<Placement> table = {
      {{"10.10", 0.85}, {"5.4", 0.15}},                   // 0 outline at eye level
      {{"10.10", 0.5}, {"10.8", 0.4}, {"5.4", 0.1}},      // 1
      {{"10.10", 0.1}, {"10.8", 0.8}, {"2.14", 0.1}},     // 2
      {{"10.8", 0.6}, {"2.14", 0.4}},                     // 3
      {{"10.8", 0.25}, {"2.14", 0.75}},                   // 4
      {{"2.14", 1}},                                      // 5
      {{"2.14", 0.5}, {"2.12", 0.5}},                     // 6
      {{"2.12", 1}},                                      // 7
      {{"2.1", 1}},                                       // 8
      {{"2.11", 1}},                                      // 9
      {{"2.13", 0.5}, {"2.11", 0.5}},                     // 10
      {{"2.13", 1}},                                      // 11
      {{"10.7", 0.25}, {"2.13", 0.75}},                   // 12
      {{"10.7", 0.6}, {"2.13", 0.4}},                     // 13
      {{"10.9", 0.1}, {"10.7", 0.8}, {"2.13", 0.1}},      // 14
      {{"10.9", 0.5}, {"10.7", 0.4}, {"5.3", 0.1}},       // 15
      {{"10.9", 0.85}, {"5.3", 0.15}},                    // 16
      {{"4.6", 1}},                                       // 17 right brow
      {{"4.6", 0.45}, {"4.4", 0.45}, {"11.2", 0.1}},      // 18
      {{"4.4", 1}},                                       // 19
      {{"4.4", 0.45}, {"4.2", 0.45}, {"11.2", 0.1}},      // 20
      {{"4.2", 1}},                                       // 21
      {{"4.1", 1}},                                       // 22 left brow
      {{"4.3", 0.45}, {"4.1", 0.45}, {"11.3", 0.1}},      // 23
      {{"4.3", 1}},                                       // 24
      {{"4.5", 0.45}, {"4.3", 0.45}, {"11.3", 0.1}},      // 25
      {{"4.5", 1}},                                       // 26
      {{"9.6", 0.5}, {"9.7", 0.5}},                       // 27 bridge
      {{"9.6", 0.3}, {"9.7", 0.3}, {"9.12", 0.4}},        // 28
      {{"9.12", 0.4}, {"9.3", 0.6}},                      // 29
      {{"9.3", 1}},                                       // 30 tip
      {{"9.4", 1}},                                       // 31
      {{"9.4", 0.5}, {"9.15", 0.5}},                      // 32
      {{"9.15", 1}},                                      // 33
      {{"9.5", 0.5}, {"9.15", 0.5}},                      // 34
      {{"9.5", 1}},                                       // 35
      {{"3.12", 1}},                                      // 36 right eye
      {{"3.2", 1}, {"3.12", 0.19}, {"3.8", -0.19}},       // 37
      {{"3.2", 1}, {"3.12", -0.19}, {"3.8", 0.19}},       // 38
      {{"3.8", 1}},                                       // 39
      {{"3.4", 1}, {"3.12", -0.19}, {"3.8", 0.19}},       // 40
      {{"3.4", 1}, {"3.12", 0.19}, {"3.8", -0.19}},       // 41
      {{"3.11", 1}},                                      // 42 left eye
      {{"3.1", 1}, {"3.7", -0.19}, {"3.11", 0.19}},       // 43
      {{"3.1", 1}, {"3.7", 0.19}, {"3.11", -0.19}},       // 44
      {{"3.7", 1}},                                       // 45
      {{"3.3", 1}, {"3.7", 0.19}, {"3.11", -0.19}},       // 46
      {{"3.3", 1}, {"3.7", -0.19}, {"3.11", 0.19}},       // 47
      {{"8.4", 1}},                                       // 48 outer lips
      {{"8.6", 2}, {"8.9", -1}},                          // 49
      {{"8.9", 1}},                                       // 50
      {{"8.1", 1}},                                       // 51
      {{"8.10", 1}},                                      // 52
      {{"8.5", 2}, {"8.10", -1}},                         // 53
      {{"8.3", 1}},                                       // 54
      {{"8.7", 1}, {"8.3", 0.25}, {"8.2", -0.25}},        // 55
      {{"8.7", 1}, {"8.3", -0.25}, {"8.2", 0.25}},        // 56
      {{"8.2", 1}},                                       // 57
      {{"8.8", 1}, {"8.4", -0.25}, {"8.2", 0.25}},        // 58
      {{"8.8", 1}, {"8.4", 0.25}, {"8.2", -0.25}},        // 59
      {{"2.5", 1}},                                       // 60 inner lips
      {{"2.7", 1}},                                       // 61
      {{"2.2", 1}},                                       // 62
      {{"2.6", 1}},                                       // 63
      {{"2.4", 1}},                                       // 64
      {{"2.8", 1}},                                       // 65
      {{"2.3", 1}},                                       // 66
      {{"2.9", 1}},                                       // 67
  };
  return table;
}

// The 68 landmarks of a face in 3D, in the face's own frame.
inline std::vector<Vec3> ibug68_model(const Face& face) {
  std::vector<Vec3> points;
  for (const Placement& placement : ibug68_placements()) {
    Vec3 at;
    for (const auto& [id, weight] : placement) at = at + weight * *face.at(id);
    points.push_back(at);
  }
  return points;
}

// The same, frontal (y up), as a landmark set.
inline LandmarkFrame ibug68_on(const Face& face) {
  LandmarkFrame frame;
  for (const Vec3& p : ibug68_model(face)) frame.points.emplace_back(frontal(p));
  frame.where = {face.name, 0, 0};
  return frame;
}

// Table I of the paper (samples/smile.fdt), read once.
inline const Fdt& table_one() {
  static const Fdt table = read_fdt(std::string(FAPKIT_SOURCE_DIR) + "/samples/smile.fdt");
  return table;
}

// A face of other proportions than the default one: 20% wider, 10% shorter, the mouth (groups 2
// and 8) 10% wider again.
inline Face wide_face() {
  Face face = default_face();
  face.name = "wide";
  for (std::size_t i = 0; i < face.points.size(); ++i)
    if (auto& p = face.points[i]) {
      const int group = feature_point_table()[i].group;
      p->x *= (group == 2 || group == 8) ? 1.32 : 1.2;
      p->y *= 0.9;
    }
  return face;
}

// The largest difference between two maps' parameters.
inline double parameter_error(const QuadraticMap& a, const QuadraticMap& b) {
  double worst = 0;
  const auto pa = a.parameters(), pb = b.parameters();
  for (std::size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, std::abs(pa[i] - pb[i]));
  return worst;
}

inline std::vector<Vec2> present(const LandmarkFrame& frame) {
  std::vector<Vec2> points;
  for (const auto& p : frame.points) points.push_back(*p);
  return points;
}

// The landmarks after each region's map of `table` moved those in that region (in the pupil
// frame `pupils`); landmarks in no region stay.
inline LandmarkFrame deformed(const LandmarkFrame& neutral, const LandmarkLayout& layout, const Fdt& table,
                              const PupilFrame& pupils) {
  LandmarkFrame moved = neutral;
  for (std::size_t i = 0; i < moved.points.size(); ++i) {
    const int region = layout.landmarks[i].region;
    if (region > 0 && moved.points[i]) moved.points[i] = pupils.inverse(table.region(region).apply(pupils.forward(*moved.points[i])));
  }
  return moved;
}

}  // namespace fapkit::test
