#include "fapkit/landmarks/neutral_frame.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/median.hpp"
#include "fapkit/landmarks/landmark_set.hpp"

namespace fapkit {
namespace {

// A frame's region landmarks, normalised by its pupils; empty where absent.
using Shape = std::vector<std::optional<Vec2>>;

double rms_distance(const Shape& a, const Shape& b) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k] && b[k]) {
      const Vec2 d = *a[k] - *b[k];
      sum += dot(d, d), ++n;
    }
  return n ? std::sqrt(sum / n) : 0;
}

// Per landmark, the median of the shapes' positions.
Shape median_shape(std::span<const Shape> shapes, std::size_t landmarks) {
  Shape median(landmarks);
  std::vector<double> xs, ys;
  for (std::size_t k = 0; k < landmarks; ++k) {
    xs.clear(), ys.clear();
    for (const Shape& shape : shapes)
      if (shape[k]) xs.push_back(shape[k]->x), ys.push_back(shape[k]->y);
    if (!xs.empty()) median[k] = Vec2{detail::median(xs), detail::median(ys)};
  }
  return median;
}

// The rest's frames stay near the opening shape: within this many times the track's typical
// frame-to-frame step (a tracker's jitter is a fraction of that), or within this share of the way
// to the candidate farthest from it (a face settling by a few jitters while at rest, as the
// corpus video's first frames do, is not yet an expression, which moves several times as far).
constexpr double rest_steps = 3;
constexpr double rest_share = 0.25;
// Where the frames do not move at all (a synthetic track), the rest is the frames that equal it.
constexpr double least_rest_distance = 1e-9;
// The opening shape is the median of this many first frames, so that one frame tracked badly does
// not decide it.
constexpr std::size_t opening_frames = 3;

}  // namespace

NeutralChoice choose_neutral(std::span<const LandmarkFrame> candidates, const LandmarkLayout& layout) {
  if (candidates.empty()) throw InvalidArgument({}, "no frame to choose a neutral from");
  std::vector<int> landmarks;
  for (std::size_t i = 0; i < layout.landmarks.size(); ++i)
    if (layout.landmarks[i].region > 0) landmarks.push_back(int(i));
  std::vector<Shape> shapes;
  for (const LandmarkFrame& frame : candidates) {
    check_landmarks(frame, layout);
    const PupilFrame pupils = landmark_pupil_frame(frame, layout);
    Shape& shape = shapes.emplace_back(landmarks.size());
    for (std::size_t k = 0; k < landmarks.size(); ++k)
      if (std::size_t(landmarks[k]) < frame.points.size())
        if (const auto& p = frame.points[std::size_t(landmarks[k])]) shape[k] = pupils.forward(*p);
  }
  // The typical step is the median one: a track is still far more often than it changes.
  std::vector<double> steps;
  for (std::size_t c = 1; c < shapes.size(); ++c) steps.push_back(rms_distance(shapes[c], shapes[c - 1]));
  const double step = steps.empty() ? 0 : detail::median(steps);
  const Shape opening = median_shape(std::span(shapes).first(std::min(opening_frames, shapes.size())), landmarks.size());
  double farthest = 0;
  for (const Shape& shape : shapes) farthest = std::max(farthest, rms_distance(shape, opening));
  const double limit = std::max({rest_steps * step, rest_share * farthest, least_rest_distance});
  std::size_t resting = 0;
  while (resting < shapes.size() && rms_distance(shapes[resting], opening) <= limit) ++resting;
  // The first frame itself far from the opening shape (tracked badly): the opening frames are
  // the rest, and the neutral the one of them nearest their median.
  const std::span<const Shape> rest =
      std::span(shapes).first(resting > 0 ? resting : std::min(opening_frames, shapes.size()));
  const Shape median = median_shape(rest, landmarks.size());
  NeutralChoice best{0, INFINITY, rest.size()};
  for (std::size_t c = 0; c < rest.size(); ++c)
    if (const double deformation = rms_distance(rest[c], median); deformation < best.deformation)
      best.index = c, best.deformation = deformation;
  return best;
}

}  // namespace fapkit
