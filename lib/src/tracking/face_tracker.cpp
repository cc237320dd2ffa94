#include "fapkit/tracking/face_tracker.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fapkit/core/error.hpp"
#include "fapkit/tracking/face_shape.hpp"

namespace fapkit {
namespace {

// The width a tracked face is resampled to for the search around its previous box: above the
// detector's 80-pixel window with room for the face to shrink between two frames.
constexpr double search_face_width = 110;
// The margin a tracked face may have and still be followed; a face searched in the whole frame
// needs the detector's own threshold, 0.
constexpr double tracking_threshold = -0.5;

// How far (in face widths) a new box may be from the previous one and still be taken for the
// same, steady place of the face.
constexpr double box_steadiness = 0.05;

// A detection at least this confident is taken without following the face from its landmarks too.
constexpr double sure_confidence = 0.9;

// Whether a face the whole-frame search placed may start a track: sure of its landmarks, or a
// detection at the detector's own threshold whose landmarks pass the floor (a real face whose
// shape is unusual, a moustache over the mouth or the mouth open, is no false face). A false
// face, once tracked, would be followed.
bool may_start(double confidence, std::optional<double> margin) {
  return confidence >= sure_confidence || (margin && *margin >= 0 && confidence >= face_confidence_floor);
}

bool steady(const FaceBox& box, const FaceBox& previous) {
  const double w = previous.width();
  return norm(box.centre() - previous.centre()) < box_steadiness * w && std::abs(box.width() - w) < box_steadiness * w;
}

FaceBox grown(const FaceBox& box, double factor) {
  const Vec2 c = box.centre();
  const double half_w = box.width() * factor / 2, half_h = box.height() * factor / 2;
  return {c.x - half_w, c.y - half_h, c.x + half_w, c.y + half_h};
}

// The nearest detection to `box` whose centre is within a box width of it.
std::optional<FaceDetection> nearest(const std::vector<FaceDetection>& faces, const FaceBox& box) {
  const auto best = std::min_element(faces.begin(), faces.end(), [&](const FaceDetection& a, const FaceDetection& b) {
    return norm(a.box.centre() - box.centre()) < norm(b.box.centre() - box.centre());
  });
  if (best == faces.end() || norm(best->box.centre() - box.centre()) > box.width()) return std::nullopt;
  return *best;
}

// Whether a box is centred in one of the others' boxes: that face is theirs.
bool elsewhere(const FaceBox& box, std::span<const FaceBox> others) {
  return std::any_of(others.begin(), others.end(), [&](const FaceBox& other) { return other.contains(box.centre()); });
}

}  // namespace

FaceTracker::FaceTracker(const FaceTrackerOptions& options)
    : FaceTracker(options, std::make_shared<const FaceDetector>(options.model)) {}

FaceTracker::FaceTracker(const FaceTrackerOptions& options, std::shared_ptr<const FaceDetector> detector)
    : options_(options), detector_(std::move(detector)) {
  if (options.detect_every < 0)
    throw InvalidArgument({}, fmt::format("detection every {} frames", options.detect_every));
  if (!(options.min_face >= 8) || !std::isfinite(options.min_face))
    throw InvalidArgument({}, fmt::format("a smallest face of {} pixels (8 at least)", options.min_face));
  if (options.follow < 0) throw InvalidArgument({}, fmt::format("following a missed face for {} frames", options.follow));
  if (options.face_index < 0) throw InvalidArgument({}, fmt::format("a face index of {}", options.face_index));
}

std::vector<FaceTracker::Placed> FaceTracker::search_whole(const Image& frame) const {
  DetectOptions search;
  search.scale = detector_window / options_.min_face;
  // A looser threshold than the detector's own finds faces it barely sees; the confidence's shape
  // checks reject the false ones.
  search.threshold = tracking_threshold;
  std::vector<Placed> faces;
  for (const FaceDetection& found : detector_->find(frame, search)) {
    const FaceDetection refined = search_near(frame, found.box).value_or(found);
    // The face was seen at two scales: the detector's margin is the clearer of the two looks (a
    // small face's detail, or a compressed video's blocks, can lower either).
    Placed placed = place(frame, {refined.box, std::max(found.score, refined.score)});
    if (placed.confidence >= face_confidence_floor) faces.push_back(std::move(placed));
  }
  std::stable_sort(faces.begin(), faces.end(),
                   [](const Placed& a, const Placed& b) { return a.candidate.box.area() > b.candidate.box.area(); });
  return faces;
}

std::optional<FaceDetection> FaceTracker::search_near(const Image& frame, const FaceBox& previous) const {
  DetectOptions search;
  search.region = grown(previous, 2);
  search.scale = std::clamp(search_face_width / previous.width(), 0.02, 16.0);
  search.threshold = tracking_threshold;
  return nearest(detector_->find(frame, search), previous);
}

FaceTracker::Placed FaceTracker::place(const Image& frame, const Candidate& candidate, const Followed* previous) const {
  Placed placed{candidate, detector_->landmarks(frame, candidate.box), 0};
  const std::vector<Vec2>& mean = detector_->mean_shape();
  const std::vector<Vec2> again = detector_->landmarks(frame, box_of_shape(placed.points, mean));
  ConfidenceEvidence evidence{candidate.margin, std::nullopt, std::nullopt, shape_difference(placed.points, again),
                              shape_residual(placed.points, mean)};
  if (previous) {
    evidence.motion = shape_motion(previous->points, placed.points, previous->box.width());
    if (!candidate.margin) evidence.likeness = patch_likeness(face_patch(frame, placed.points, mean), previous->look);
  }
  placed.confidence = track_confidence(evidence);
  return placed;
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

std::vector<FaceDetection> FaceTracker::sure_faces(const Image& frame) const {
  std::vector<FaceDetection> faces;
  for (const Placed& placed : search_whole(frame))
    if (may_start(placed.confidence, placed.candidate.margin))
      faces.push_back({placed.candidate.box, placed.candidate.margin.value_or(0)});
  return faces;
}

TrackedFace FaceTracker::track(const Image& picture, long long index, double time, const TrackingContext& context) {
  Image converted;
  const Image& frame = picture.channels == 1 ? picture : (converted = to_grey(picture));
  TrackedFace face;
  face.frame = index;
  face.time = time;
  std::optional<Placed> placed;
  const auto usable = [](const std::optional<Placed>& p) { return p && p->confidence >= face_confidence_floor; };
  // The detector saw the face near its previous box (if only at a margin that leaves the
  // confidence low): following it from its landmarks then is no miss.
  bool seen = false;
  const auto near = [&](const FaceBox& box) {
    const std::optional<FaceDetection> found = search_near(frame, box);
    if (!found || elsewhere(found->box, context.elsewhere)) return;
    seen = true;
    // The detector's boxes step by its feature cells from frame to frame even on a still face,
    // and the landmarks follow the box they start from: a box that moved less than that keeps
    // its place.
    placed = place(frame, {steady(found->box, face_->box) ? face_->box : found->box, found->score}, &*face_);
  };
  if (face_) {
    // The face being tracked keeps its identity: a scheduled search takes the face nearest its
    // box, and falls back on the search around it.
    if (options_.detect_every > 0 && index % options_.detect_every == 0) {
      face.detected = true;
      const std::vector<Placed> found = search_whole(frame);
      const auto distance = [&](const Placed& p) { return norm(p.candidate.box.centre() - face_->box.centre()); };
      const auto nearest = std::min_element(found.begin(), found.end(),
                                            [&](const Placed& a, const Placed& b) { return distance(a) < distance(b); });
      if (nearest != found.end() && distance(*nearest) < face_->box.width()) near(nearest->candidate.box);
    }
    if (!usable(placed)) near(face_->box);
    // Where the detector is unsure (or missed the face), the face is also followed from its
    // landmarks, and the surer of the two taken.
    if ((!placed || placed->confidence < sure_confidence) && (seen || face_->misses < options_.follow)) {
      Placed followed = place(frame, {box_of_shape(face_->points, detector_->mean_shape()), std::nullopt}, &*face_);
      if (!placed || followed.confidence > placed->confidence) {
        placed = std::move(followed);
        face.followed = usable(placed);
      }
    }
  }
  if (!usable(placed)) {
    const bool was_tracking = face_.has_value();
    face_.reset();
    face.followed = false;
    placed.reset();
    // A face starts a track only where it may (may_start).
    if (context.start && !was_tracking) {
      face.detected = true;
      // The whole frame was searched for it (sure_faces), and it is placed as that search placed it.
      if (Placed started = place(frame, {context.start->box, context.start->score});
          may_start(started.confidence, started.candidate.margin))
        placed = std::move(started);
    } else if (context.restart || !was_tracking) {
      face.detected = true;
      std::vector<Placed> found = search_whole(frame);
      std::erase_if(found, [&](const Placed& p) {
        return !may_start(p.confidence, p.candidate.margin) || elsewhere(p.candidate.box, context.elsewhere);
      });
      if (std::size_t(options_.face_index) < found.size()) placed = std::move(found[std::size_t(options_.face_index)]);
    }
  }
  if (!usable(placed)) {
    filters_.clear();
    flow_.reset();
    return face;
  }
  // A face found anew starts its filters afresh; one found again where it was keeps them.
  const FaceBox& box = placed->candidate.box;
  const bool same_face = face_ && norm(box.centre() - face_->box.centre()) < face_->box.width() / 2;
  const int misses = face.followed && !seen ? face_->misses + 1 : 0;
  // The appearance a followed face is compared with is that of the last frame the detector saw.
  std::vector<double> look = face.followed ? std::move(face_->look) : face_patch(frame, placed->points, detector_->mean_shape());
  face_ = Followed{box, placed->points, misses, std::move(look)};
  face.success = true;
  face.confidence = placed->confidence;
  face.box = box;
  face.points = std::move(placed->points);
  if (options_.flow) {
    if (!same_face) flow_.reset();
    face.points = flow_.refine(frame, face.points);
  }
  if (options_.smooth) smooth(face, !same_face);
  face.pose = estimate_head_pose(face.points);
  return face;
}

double track_confidence(const ConfidenceEvidence& evidence) {
  // 1 up to `sure`, 0 from `none`, a half cosine between.
  const auto factor = [](double value, double sure, double none) {
    const double t = std::clamp((value - sure) / (none - sure), 0.0, 1.0);
    return 0.5 + 0.5 * std::cos(std::numbers::pi * t);
  };
  double confidence = factor(evidence.restart, 0.06, 0.16) * factor(evidence.residual, 0.15, 0.3);
  if (evidence.margin) confidence *= factor(*evidence.margin, -0.25, -0.6);
  if (evidence.likeness) confidence *= factor(1 - *evidence.likeness, 0.3, 0.6);
  if (evidence.motion) confidence *= factor(*evidence.motion, 1, 2);
  return confidence;
}

}  // namespace fapkit
