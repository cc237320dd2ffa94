#include "fapkit/landmarks/landmark_set.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "fapkit/model/point_alignment.hpp"

namespace fapkit {
namespace {

[[noreturn]] void fail(const LandmarkFrame& frame, const std::string& message) { throw ParseError(frame.where, message); }

const PupilRule* usable_rule(const LandmarkFrame& frame, const LandmarkLayout& layout, int pupil) {
  for (const PupilRule& rule : layout.pupils)
    if (rule.feature_point == pupil && std::all_of(rule.from.begin(), rule.from.end(), [&](int index) {
          return std::size_t(index) < frame.points.size() && frame.points[std::size_t(index)].has_value();
        }))
      return &rule;
  return nullptr;
}

Vec2 mean_of(const LandmarkFrame& frame, const std::vector<int>& indices) {
  Vec2 sum;
  for (int index : indices) sum = sum + *frame.points[std::size_t(index)];
  return (1.0 / double(indices.size())) * sum;
}

std::string describe(const PupilRule& rule) {
  return rule.from.size() == 1 ? fmt::format("landmark {}", rule.from.front())
                               : fmt::format("the midpoint of landmarks {}", fmt::join(rule.from, " and "));
}

// Mean normalised height of the feature points among `ids` that the set gives; nullopt for none.
std::optional<double> mean_height(const Face& face, const PupilFrame& pupils, std::initializer_list<const char*> ids) {
  double sum = 0;
  int count = 0;
  for (const char* id : ids)
    if (const auto& p = face.at(id)) sum += pupils.forward(frontal(*p)).y, ++count;
  return count ? std::optional<double>(sum / count) : std::nullopt;
}

}  // namespace

LandmarkLayout resolve_layout(const std::optional<std::string>& requested, LandmarkFormat format,
                              const LandmarkFrame& first, const RegionSet& regions) {
  if (requested) return load_layout(*requested, regions);
  if (format == LandmarkFormat::fp_csv || format == LandmarkFormat::fp_sequence) return feature_point_layout(regions);
  if (const LandmarkLayout* layout = layout_for_count(first.points.size())) return *layout;
  // Every feature point in the table's order (what `fapkit portrait` writes as .pts).
  if (first.points.size() == std::size_t(feature_point_count)) return feature_point_layout(regions);
  throw UnknownLayout(first.where, fmt::format("{} landmarks: no layout has that many (known: {}); another layout "
                                               "needs its layout file",
                                               first.points.size(), known_layout_counts()));
}

std::array<Vec2, 2> landmark_pupils(const LandmarkFrame& frame, const LandmarkLayout& layout) {
  std::array<Vec2, 2> pupils;
  const std::array<int, 2> ids{feature_point_index("3.6"), feature_point_index("3.5")};
  for (std::size_t eye = 0; eye < 2; ++eye) {
    const PupilRule* rule = usable_rule(frame, layout, ids[eye]);
    if (!rule)
      fail(frame, fmt::format("the set has no landmarks for pupil {} (layout {})", eye == 0 ? "3.6" : "3.5", layout.name));
    pupils[eye] = mean_of(frame, rule->from);
  }
  return pupils;
}

PupilFrame landmark_pupil_frame(const LandmarkFrame& frame, const LandmarkLayout& layout) {
  const auto pupils = landmark_pupils(frame, layout);
  if (norm(pupils[1] - pupils[0]) > 0) return PupilFrame(pupils[0], pupils[1]);
  const int right = feature_point_index("3.6"), left = feature_point_index("3.5");
  fail(frame, fmt::format("the pupils coincide (3.6 at {} and 3.5 at {}, layout {}): the set cannot be normalised",
                          describe(*usable_rule(frame, layout, right)), describe(*usable_rule(frame, layout, left)),
                          layout.name));
}

void check_landmarks(const LandmarkFrame& frame, const LandmarkLayout& layout) {
  const std::size_t count = layout.by_feature_point() ? frame.count() : frame.points.size();
  if (!layout.accepts(count) || frame.points.size() > layout.landmarks.size())
    fail(frame, fmt::format("layout {} expects {} points, the set has {}", layout.name, layout.count_text(), count));
  if (!layout.by_feature_point())
    for (std::size_t i = 0; i < frame.points.size(); ++i)
      if (!frame.points[i]) fail(frame, fmt::format("landmark {} is missing (layout {})", i, layout.name));
  double spread = 0;
  std::optional<Vec2> first;
  for (const auto& p : frame.points)
    if (p) {
      if (!first) first = *p;
      spread = std::max(spread, norm(*p - *first));
    }
  if (!(spread > 0)) fail(frame, fmt::format("all {} points are at one place", frame.count()));
  const PupilFrame pupils = landmark_pupil_frame(frame, layout);
  const Face face = landmark_face(frame, layout);
  const auto mouth = mean_height(face, pupils, {"2.1", "8.1", "8.2", "2.2", "2.3"});
  const auto brows = mean_height(face, pupils, {"4.1", "4.2", "4.3", "4.4", "4.5", "4.6"});
  if ((mouth && *mouth > 0) || (brows && *brows < 0))
    fail(frame, "the face is upside down after pupil normalisation (mouth and chin above the eyes): image "
                "coordinates (y down) read as y up, or the other way round?");
}

namespace {

// The least-squares similarity from the neutral set's rigid landmarks to the expressive set's,
// over those both have, and what it leaves of them.
struct RigidFit {
  Vec2 from_centre, to_centre;
  std::array<double, 4> matrix{};
  std::size_t points = 0;
  double residual = 0;  // sum of squares, in the expressive set's units
  double spread = 0;    // the neutral's rigid landmarks' squared distances from their centre, summed

  Vec2 carry(Vec2 p) const {
    const Vec2 d = p - from_centre;
    return to_centre + Vec2{matrix[0] * d.x + matrix[1] * d.y, matrix[2] * d.x + matrix[3] * d.y};
  }
};

std::optional<RigidFit> fit_rigid(const LandmarkFrame& expressive, const LandmarkFrame& neutral, const LandmarkLayout& layout) {
  std::vector<Vec2> from, to;
  for (int index : layout.rigid) {
    const std::size_t i = std::size_t(index);
    if (i < neutral.points.size() && i < expressive.points.size() && neutral.points[i] && expressive.points[i])
      from.push_back(*neutral.points[i]), to.push_back(*expressive.points[i]);
  }
  if (from.size() < 2) return std::nullopt;
  RigidFit fit;
  fit.points = from.size();
  fit.from_centre = centroid(from), fit.to_centre = centroid(to);
  const auto matrix = least_squares_similarity(from, fit.from_centre, to, fit.to_centre);
  if (!matrix) return std::nullopt;
  fit.matrix = *matrix;
  for (std::size_t k = 0; k < from.size(); ++k) {
    const Vec2 r = to[k] - fit.carry(from[k]), d = from[k] - fit.from_centre;
    fit.residual += dot(r, r);
    fit.spread += dot(d, d);
  }
  return fit;
}

}  // namespace

PupilFrame aligned_pupil_frame(const LandmarkFrame& expressive, const LandmarkFrame& neutral, const LandmarkLayout& layout) {
  if (const auto rigid = fit_rigid(expressive, neutral, layout)) {
    const auto pupils = landmark_pupils(neutral, layout);
    const Vec2 right = rigid->carry(pupils[0]), left = rigid->carry(pupils[1]);
    if (norm(left - right) > 0) return PupilFrame(right, left);
  }
  return landmark_pupil_frame(expressive, layout);
}

std::optional<AlignedNoise> rigid_landmark_noise(const LandmarkFrame& expressive, const LandmarkFrame& neutral,
                                                 const LandmarkLayout& layout) {
  const auto rigid = fit_rigid(expressive, neutral, layout);
  if (!rigid || rigid->points < 3) return std::nullopt;
  const auto pupils = landmark_pupils(neutral, layout);
  const double scale = 0.5 * norm(rigid->carry(pupils[1]) - rigid->carry(pupils[0]));  // units per normalised unit
  if (!(scale > 0)) return std::nullopt;
  const PupilFrame frame = landmark_pupil_frame(neutral, layout);
  AlignedNoise noise;
  noise.variance = rigid->residual / (2.0 * double(rigid->points) - 4) / (scale * scale);
  noise.points = rigid->points;
  noise.centre = frame.forward(rigid->from_centre);
  noise.spread = rigid->spread / (frame.scale() * frame.scale());
  return noise;
}

std::vector<std::optional<Vec2>> feature_point_values(const std::vector<std::optional<Vec2>>& by_landmark,
                                                      const LandmarkLayout& layout) {
  std::vector<std::optional<Vec2>> values(static_cast<std::size_t>(feature_point_count));
  for (std::size_t i = 0; i < by_landmark.size() && i < layout.landmarks.size(); ++i)
    if (by_landmark[i] && layout.landmarks[i].feature_point >= 0)
      values[std::size_t(layout.landmarks[i].feature_point)] = by_landmark[i];
  for (const DerivedPoint& derived : layout.derived) {
    if (derived.feature_point < 0 || derived.from.empty()) continue;
    Vec2 sum;
    bool all = true;
    for (int from : derived.from)
      if (std::size_t(from) < by_landmark.size() && by_landmark[std::size_t(from)]) sum = sum + *by_landmark[std::size_t(from)];
      else all = false;
    if (all) values[std::size_t(derived.feature_point)] = (1.0 / double(derived.from.size())) * sum;
  }
  return values;
}

std::vector<std::size_t> feature_point_landmark_counts(const LandmarkLayout& layout) {
  std::vector<std::size_t> counts(static_cast<std::size_t>(feature_point_count));
  for (const LayoutLandmark& landmark : layout.landmarks)
    if (landmark.feature_point >= 0) counts[std::size_t(landmark.feature_point)] = 1;
  for (const DerivedPoint& derived : layout.derived)
    if (derived.feature_point >= 0) counts[std::size_t(derived.feature_point)] = derived.from.size();
  return counts;
}

Face landmark_face(const LandmarkFrame& frame, const LandmarkLayout& layout, const std::string& name) {
  Face face;
  face.name = name;
  face.source = frame.where.file;
  auto place = [&](int point, Vec2 at) { face.points[std::size_t(point)] = Vec3{at.x, at.y, 0}; };
  const std::vector<std::optional<Vec2>> points = feature_point_values(frame.points, layout);
  for (std::size_t point = 0; point < points.size(); ++point)
    if (points[point]) place(int(point), *points[point]);
  const int ids[] = {feature_point_index("3.6"), feature_point_index("3.5")};
  for (int id : ids)
    if (const PupilRule* rule = usable_rule(frame, layout, id)) place(id, mean_of(frame, rule->from));
  return face;
}

}  // namespace fapkit
