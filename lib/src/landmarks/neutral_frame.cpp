#include "fapkit/landmarks/neutral_frame.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/median.hpp"
#include "fapkit/landmarks/landmark_set.hpp"

namespace fapkit {

NeutralChoice choose_neutral(std::span<const LandmarkFrame> candidates, const LandmarkLayout& layout) {
  if (candidates.empty()) throw InvalidArgument({}, "no frame to choose a neutral from");
  std::vector<int> landmarks;
  for (std::size_t i = 0; i < layout.landmarks.size(); ++i)
    if (layout.landmarks[i].region > 0) landmarks.push_back(int(i));
  // shapes[c][k]: landmark landmarks[k] of candidate c, normalised; empty where it is absent.
  std::vector<std::vector<std::optional<Vec2>>> shapes;
  for (const LandmarkFrame& frame : candidates) {
    check_landmarks(frame, layout);
    const PupilFrame pupils = landmark_pupil_frame(frame, layout);
    auto& shape = shapes.emplace_back(landmarks.size());
    for (std::size_t k = 0; k < landmarks.size(); ++k)
      if (std::size_t(landmarks[k]) < frame.points.size())
        if (const auto& p = frame.points[std::size_t(landmarks[k])]) shape[k] = pupils.forward(*p);
  }
  std::vector<std::optional<Vec2>> median(landmarks.size());
  std::vector<double> xs, ys;
  for (std::size_t k = 0; k < landmarks.size(); ++k) {
    xs.clear(), ys.clear();
    for (const auto& shape : shapes)
      if (shape[k]) xs.push_back(shape[k]->x), ys.push_back(shape[k]->y);
    if (xs.empty()) continue;
    median[k] = Vec2{detail::median(xs), detail::median(ys)};
  }
  NeutralChoice best{0, INFINITY};
  for (std::size_t c = 0; c < shapes.size(); ++c) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < landmarks.size(); ++k)
      if (shapes[c][k] && median[k]) {
        const Vec2 d = *shapes[c][k] - *median[k];
        sum += dot(d, d), ++n;
      }
    const double deformation = n ? std::sqrt(sum / n) : 0;
    if (deformation < best.deformation) best = {c, deformation};
  }
  return best;
}

}  // namespace fapkit
