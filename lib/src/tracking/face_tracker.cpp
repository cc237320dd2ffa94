#include "fapkit/tracking/face_tracker.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "fapkit/core/error.hpp"

namespace fapkit {
namespace {

// The width a tracked face is resampled to for the search around its previous box: above the
// detector's 80-pixel window with room for the face to shrink between two frames.
constexpr double search_face_width = 110;
// The margin a tracked face may have and still be followed (confidence 0.5); a face searched in
// the whole frame needs the detector's own threshold, 0.
constexpr double tracking_threshold = -0.5;

// How far (in face widths) a new box may be from the previous one and still be taken for the
// same, steady place of the face.
constexpr double box_steadiness = 0.05;

bool steady(const FaceBox& box, const FaceBox& previous) {
  const double w = previous.width();
  return norm(box.centre() - previous.centre()) < box_steadiness * w && std::abs(box.width() - w) < box_steadiness * w;
}

FaceBox grown(const FaceBox& box, double factor) {
  const Vec2 c = box.centre();
  const double half_w = box.width() * factor / 2, half_h = box.height() * factor / 2;
  return {c.x - half_w, c.y - half_h, c.x + half_w, c.y + half_h};
}

}  // namespace

FaceTracker::FaceTracker(const FaceTrackerOptions& options) : options_(options), detector_(options.model) {
  if (options.detect_every < 0)
    throw InvalidArgument({}, fmt::format("detection every {} frames", options.detect_every));
  if (options.search_width < 80)
    throw InvalidArgument({}, fmt::format("a search width of {} pixels is below the detector's window", options.search_width));
}

std::optional<FaceDetection> FaceTracker::search_whole(const Image& frame) const {
  DetectOptions search;
  search.scale = std::min(1.0, double(options_.search_width) / frame.width);
  const std::vector<FaceDetection> faces = detector_.find(frame, search);
  if (faces.empty()) return std::nullopt;
  return faces.front();
}

std::optional<FaceDetection> FaceTracker::search_near(const Image& frame, const FaceBox& previous) const {
  DetectOptions search;
  search.region = grown(previous, 2);
  search.scale = std::clamp(search_face_width / previous.width(), 0.05, 2.0);
  search.threshold = tracking_threshold;
  const std::vector<FaceDetection> faces = detector_.find(frame, search);
  const auto nearest = std::min_element(faces.begin(), faces.end(), [&](const FaceDetection& a, const FaceDetection& b) {
    return norm(a.box.centre() - previous.centre()) < norm(b.box.centre() - previous.centre());
  });
  if (nearest == faces.end() || norm(nearest->box.centre() - previous.centre()) > previous.width()) return std::nullopt;
  return *nearest;
}

void FaceTracker::smooth(TrackedFace& face, bool restart) {
  if (restart || filters_.empty()) {
    filters_.assign(2 * face.points.size(), OneEuroFilter(options_.smoothing));
    unit_ = face.box.width();
  }
  for (std::size_t i = 0; i < face.points.size(); ++i) {
    face.points[i].x = filters_[2 * i](face.points[i].x / unit_, face.time) * unit_;
    face.points[i].y = filters_[2 * i + 1](face.points[i].y / unit_, face.time) * unit_;
  }
}

TrackedFace FaceTracker::track(const Image& frame, long long index, double time) {
  TrackedFace face;
  face.frame = index;
  face.time = time;
  std::optional<FaceDetection> found;
  const bool scheduled = options_.detect_every > 0 && index % options_.detect_every == 0;
  if (previous_ && !scheduled) found = search_near(frame, *previous_);
  if (!found) {
    // A face found in the whole frame is searched again around its box, at the scale tracking
    // searches at, so that its box is of the same kind as those of the next frames.
    found = search_whole(frame);
    if (found)
      if (const std::optional<FaceDetection> refined = search_near(frame, found->box)) found = refined;
    face.detected = true;
  }
  if (!found) {
    previous_.reset();
    filters_.clear();
    return face;
  }
  face.success = true;
  face.confidence = detection_confidence(found->score);
  // The detector's boxes step by its feature cells from frame to frame even on a still face, and
  // the landmarks follow the box they start from: a box that moved less than that keeps its place.
  if (previous_ && steady(found->box, *previous_)) found->box = *previous_;
  face.box = found->box;
  face.points = detector_.landmarks(frame, found->box);
  // A face found anew starts its filters afresh; a scheduled search that finds the same face
  // keeps them.
  const bool same_face = previous_ && norm(found->box.centre() - previous_->centre()) < previous_->width() / 2;
  if (options_.smooth) smooth(face, !same_face);
  previous_ = found->box;
  return face;
}

}  // namespace fapkit
