// The face tracker on faces as people film them, in frames made in memory from the corpus
// photograph (tracking_photo.hpp, tracking_frames.hpp): a small face smiling, at full and half
// size; a head that turns, rolls and comes closer; a face that leaves the frame and returns;
// a pan across a group photograph. On each, the share of rightly tracked frames (landmarks
// within 10% of the outer-eye-corner distance of the truth) whose confidence passes the
// landmark readers' default minimum.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/tracking/face_shape.hpp"
#include "fapkit/tracking/face_tracker.hpp"
#include "fapkit/tracking/multi_face_tracker.hpp"
#include "support.hpp"
#include "tracking_frames.hpp"
#include "tracking_photo.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {


constexpr double right_error = 0.1;

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = double(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) * (a[i] - ma);
    bb += (b[i] - mb) * (b[i] - mb);
  }
  return ab / std::sqrt(aa * bb);
}
const double default_minimum = LandmarkReadOptions{}.min_confidence;

// Right frames and those of them whose confidence passes the default minimum.
struct Scores {
  int frames = 0, tracked = 0, right = 0, right_kept = 0;
  double worst_right_confidence = 1, mean_right_confidence = 0;
  void add(const TrackedFace& face, const std::vector<Vec2>& truth) {
    ++frames;
    if (!face.success) return;
    ++tracked;
    if (landmark_error(face.points, truth) > right_error) return;
    ++right;
    right_kept += face.confidence >= default_minimum;
    worst_right_confidence = std::min(worst_right_confidence, face.confidence);
    mean_right_confidence += face.confidence;
  }
  void report(const std::string& what) {
    MESSAGE(fmt::format("{}: {} of {} frames tracked, {} right, {} of them ({:.0f}%) at confidence >= {:g}; their "
                        "confidence {:.3f} on average, {:.3f} at least",
                        what, tracked, frames, right, right_kept, 100.0 * right_kept / std::max(right, 1), default_minimum,
                        mean_right_confidence / std::max(right, 1), worst_right_confidence));
    CHECK(right_kept >= 0.98 * right);
  }
};

// Einstein's face and its neighbourhood (the photograph is 817x1024; the face is about 90
// pixels wide near (400, 320)): frames of this size keep the tests quick.
const Projective photo_crop = shift({-240, -180});
constexpr int crop_width = 320, crop_height = 280;

}  // namespace

TEST_CASE("tracker: the corpus photograph smiling, at its size and at half: every frame, the right ones confident") {
  FAPKIT_REQUIRE_CORPUS();
  FAPKIT_REQUIRE_SHAPE_MODEL();
  const SmilingPhoto photo = smiling_photo();
  const std::vector<double> smile = smile_fractions(4, 5, 3, 3);
  for (const double size : {1.0, 0.5}) {
    CAPTURE(size);
    const Projective map = photo_crop.then(zoom(size));
    FaceTracker tracker;
    Scores scores;
    for (std::size_t i = 0; i < smile.size(); ++i) {
      const Image frame = project(photo.picture(smile[i]), map, int(crop_width * size), int(crop_height * size));
      const TrackedFace face = tracker.track(frame, (long long)i, double(i) / 25);
      CHECK(face.success);
      scores.add(face, project(photo.truth(smile[i]), map));
    }
    CHECK(scores.tracked == scores.frames);
    scores.report(fmt::format("the photograph at {:g} of its size", size));
  }
}

TEST_CASE("tracker: the whole frame searched on every frame finds the face wherever the default does") {
  FAPKIT_REQUIRE_CORPUS();
  FAPKIT_REQUIRE_SHAPE_MODEL();
  const SmilingPhoto photo = smiling_photo();
  const Projective map = photo_crop.then(zoom(0.5));
  FaceTrackerOptions every;
  every.detect_every = 1;
  FaceTracker tracker(every);
  for (const double k : {0.0, 0.5, 1.0, 0.5}) {
    const Image frame = project(photo.picture(k), map, crop_width / 2, crop_height / 2);
    const TrackedFace face = tracker.track(frame, 0, 0);
    CHECK(face.success);
    CHECK(face.detected);
    CHECK(landmark_error(face.points, project(photo.truth(k), map)) < 0.15);
  }
}

TEST_CASE("tracker: a head that turns, rolls and comes twice as close stays tracked") {
  FAPKIT_REQUIRE_CORPUS();
  FAPKIT_REQUIRE_SHAPE_MODEL();
  const SmilingPhoto photo = smiling_photo();
  const Image picture = photo.picture(0);
  const std::vector<Vec2> truth = photo.truth(0);
  const Vec2 centre = 0.5 * (truth[36] + truth[45]);
  FaceTracker tracker;
  Scores scores;
  constexpr int frames = 30;
  std::vector<double> rolls, yaws, roll_found, yaw_found;
  for (int i = 0; i < frames; ++i) {
    const double t = double(i) / (frames - 1);
    // Over 1.2 s: closer by a factor of 2, turned to 30 degrees and back, rolled +-15 degrees.
    const double turn = 30 * std::sin(M_PI * t) * M_PI / 180, tilt = 15 * std::sin(2 * M_PI * t) * M_PI / 180;
    const Projective map = shift(-1.0 * centre).then(yaw(turn, 400)).then(roll(tilt)).then(zoom(0.6 * (1 + t))).then(
        shift({crop_width / 2.0, crop_height / 2.0}));
    const TrackedFace face = tracker.track(project(picture, map, crop_width, crop_height), i, i / 25.0);
    CAPTURE(i);
    REQUIRE(face.success);
    REQUIRE(face.pose);
    scores.add(face, project(truth, map));
    // Clockwise on the screen is the top of the head toward the subject's left: a negative roll.
    rolls.push_back(-tilt);
    yaws.push_back(turn);
    roll_found.push_back(face.pose->rotation.roll);
    yaw_found.push_back(face.pose->rotation.yaw);
  }
  CHECK(scores.tracked == frames);
  scores.report("the turning, rolling, closer photograph");
  const double roll_r = correlation(roll_found, rolls), yaw_r = std::abs(correlation(yaw_found, yaws));
  MESSAGE(fmt::format("head pose: roll correlates {:.3f} with the picture's, yaw {:.3f} (in size) with the turn", roll_r,
                      yaw_r));
  CHECK(roll_r >= 0.9);
}

TEST_CASE("tracker: a face that leaves is marked absent, and tracked again when it returns") {
  FAPKIT_REQUIRE_CORPUS();
  FAPKIT_REQUIRE_SHAPE_MODEL();
  const SmilingPhoto photo = smiling_photo();
  const Image picture = photo.picture(0);
  FaceTracker tracker;
  // Five frames of the face, then the camera on the lectern (no face) for 15, then the face.
  const Projective lectern = shift({-480, -640});
  std::vector<bool> present;
  for (int i = 0; i < 26; ++i) {
    const bool face_shown = i < 5 || i >= 20;
    const TrackedFace face =
        tracker.track(project(picture, face_shown ? photo_crop : lectern, crop_width, crop_height), i, i / 25.0);
    CAPTURE(i);
    if (face_shown) CHECK(face.success);
    if (!face_shown) CHECK(!face.success);
  }
}

TEST_CASE("tracker: a pan across a group keeps the face it started on, the largest") {
  FAPKIT_REQUIRE_CORPUS();
  FAPKIT_REQUIRE_SHAPE_MODEL();
  const Image group = read_image((corpus_dir() / "video/multi_face.jpg").string());
  FaceTracker tracker;
  std::optional<Vec2> start;
  constexpr int frames = 20;
  for (int i = 0; i < frames; ++i) {
    // The window slides 190 pixels right: the faces on the left leave, the tracked one stays.
    const Vec2 origin{330 + 10.0 * i, 150};
    const TrackedFace face = tracker.track(project(group, shift(-1.0 * origin), 480, 360), i, i / 25.0);
    CAPTURE(i);
    REQUIRE(face.success);
    const Vec2 centre = face.box.centre() + origin;  // in the photograph
    if (!start) start = centre;
    CHECK(norm(centre - *start) < 0.25 * face.box.width());
  }
  // The largest face of the group (dlib's box about 117 pixels wide at (681, 307)).
  CHECK(start->x > 681);
  CHECK(start->x < 681 + 117);
  // --face-index 1: another person, the next largest.
  FaceTrackerOptions second;
  second.face_index = 1;
  const TrackedFace other = FaceTracker(second).track(project(group, shift({-330, -150}), 480, 360), 0, 0);
  REQUIRE(other.success);
  CHECK(norm(other.box.centre() + Vec2{330, 150} - *start) > other.box.width());
}

TEST_CASE("all faces: a pan across a group keeps each person under one identity, never two on one") {
  FAPKIT_REQUIRE_CORPUS();
  FAPKIT_REQUIRE_SHAPE_MODEL();
  const Image group = read_image((corpus_dir() / "video/multi_face.jpg").string());
  FaceTrackerOptions options;
  options.detect_every = 5;
  MultiFaceTracker tracker(options);
  std::map<int, Vec2> start;  // each identity's first centre in the photograph
  std::map<int, int> frames_of;
  constexpr int frames = 12;
  std::size_t first_frame_faces = 0;
  for (int i = 0; i < frames; ++i) {
    // The window slides 110 pixels right across the group.
    const Vec2 origin{150 + 10.0 * i, 100};
    const std::vector<IdentifiedFace> faces = tracker.track(project(group, shift(-1.0 * origin), 720, 480), i, i / 25.0);
    CAPTURE(i);
    if (i == 0) first_frame_faces = faces.size();
    for (std::size_t a = 0; a < faces.size(); ++a) {
      const IdentifiedFace& face = faces[a];
      REQUIRE(face.face.success);
      const Vec2 centre = face.face.box.centre() + origin;
      if (!start.count(face.id)) start[face.id] = centre;
      ++frames_of[face.id];
      // An identity stays on its person: never more than a quarter face width from where it began.
      CHECK(norm(centre - start[face.id]) < 0.25 * face.face.box.width());
      // Two identities are never on one person.
      for (std::size_t b = 0; b < a; ++b) CHECK(norm(faces[b].face.box.centre() - face.face.box.centre()) > 0.5 * face.face.box.width());
    }
  }
  MESSAGE(fmt::format("{} faces on the first frame, {} identities in all", first_frame_faces, start.size()));
  CHECK(first_frame_faces >= 3);
  // The faces that stay in the window keep their identity throughout: no person gets a second one.
  CHECK(start.size() <= first_frame_faces + 1);
  int throughout = 0;
  for (const auto& [id, count] : frames_of) throughout += count == frames;
  CHECK(throughout >= 3);
}
