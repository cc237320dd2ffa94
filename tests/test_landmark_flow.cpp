// Landmarks refined by optical flow (tracking/landmark_flow.hpp): a patch's sub-pixel motion
// measured, flat patches and edges refused, the detector's noise replaced by the skin's motion,
// a flow gone astray left out, and the anchor moved on when the face grows.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "fapkit/core/error.hpp"
#include "fapkit/tracking/landmark_flow.hpp"

using namespace fapkit;

namespace {

// A smooth texture of blobs at several scales, seen moved by `shift` and scaled by `scale` about
// `centre`: the pixel at p shows the texture at centre + (p - shift - centre) / scale.
double texture(double x, double y) {
  return 0.5 + 0.18 * std::sin(0.31 * x + 0.7 * std::cos(0.13 * y)) * std::cos(0.27 * y - 0.4 * std::sin(0.11 * x)) +
         0.12 * std::sin(0.83 * x + 0.61 * y) * std::cos(0.57 * x - 0.79 * y);
}

Image picture(int width, int height, Vec2 shift, double scale = 1, Vec2 centre = {}) {
  Image image;
  image.width = width, image.height = height, image.channels = 1;
  image.pixels.resize(std::size_t(width) * std::size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Vec2 p = centre + (1 / scale) * (Vec2{double(x), double(y)} - shift - centre);
      image.pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)] =
          std::uint8_t(std::lround(255 * std::clamp(texture(p.x, p.y), 0.0, 1.0)));
    }
  return image;
}

// 68 points spread over a face-sized box (the outer eye corners 36 and 45 80 pixels apart).
std::vector<Vec2> face_points(Vec2 centre) {
  std::vector<Vec2> points;
  for (int i = 0; i < 68; ++i) points.push_back(centre + Vec2{-60 + 120.0 * (i % 9) / 8, -60 + 120.0 * (i / 9) / 7});
  points[36] = centre + Vec2{-40, -20};
  points[45] = centre + Vec2{40, -20};
  return points;
}

}  // namespace

TEST_CASE("follow_patch: a textured patch's sub-pixel motion, none for a flat patch or an edge") {
  const Image before = picture(160, 160, {}), after = picture(160, 160, {1.3, -0.7});
  const GreyPyramid a = grey_pyramid(before, 3), b = grey_pyramid(after, 3);
  REQUIRE(a.levels.size() == 3);
  CHECK(a.levels[1].width == 80);
  for (const Vec2 from : {Vec2{50, 60}, Vec2{80.5, 80.25}, Vec2{110, 95}}) {
    CAPTURE(from.x);
    const std::optional<Vec2> found = follow_patch(a, b, from, from);
    REQUIRE(found);
    CHECK(norm(*found - (from + Vec2{1.3, -0.7})) < 0.05);
  }
  // From a guess 6 pixels off, the pyramid brings it back.
  const std::optional<Vec2> far = follow_patch(a, b, {80, 80}, {86, 76});
  REQUIRE(far);
  CHECK(norm(*far - Vec2{81.3, 79.3}) < 0.05);
  // Flat, and an edge (texture in one direction only): the motion is not measured.
  Image flat = before, edge = before;
  std::fill(flat.pixels.begin(), flat.pixels.end(), std::uint8_t(128));
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) edge.pixels[std::size_t(y) * 160 + std::size_t(x)] = x < 80 ? 60 : 200;
  CHECK_FALSE(follow_patch(grey_pyramid(flat, 3), b, {80, 80}, {80, 80}));
  CHECK_FALSE(follow_patch(grey_pyramid(edge, 3), grey_pyramid(edge, 3), {80, 80}, {80, 80}));
  // Too near the border for its patch.
  CHECK_FALSE(follow_patch(a, b, {2, 80}, {2, 80}));
  CHECK_THROWS_AS(grey_pyramid(Image{4, 4, 3, std::vector<std::uint8_t>(48)}, 2), InvalidArgument);
}

TEST_CASE("landmark flow: the detector's noise replaced by the motion, astray points kept as detected") {
  const Vec2 centre{200, 200};
  const std::vector<Vec2> truth = face_points(centre);
  std::mt19937 random(7);
  std::normal_distribution<double> jitter(0, 1.5);
  const auto detected = [&](Vec2 shift) {
    std::vector<Vec2> points;
    for (const Vec2& p : truth) points.push_back(p + shift + Vec2{jitter(random), jitter(random)});
    return points;
  };
  LandmarkFlow flow;
  // The first frame anchors: its points are the detector's.
  const std::vector<Vec2> first = detected({});
  CHECK(flow.refine(picture(400, 400, {}), first) == first);
  double before = 0, after = 0;
  for (int frame = 1; frame <= 4; ++frame) {
    const Vec2 shift{0.8 * frame, -0.5 * frame};
    std::vector<Vec2> seen = detected(shift);
    seen[10] = seen[10] + Vec2{40, 0};  // a detection far off: the flow is not near it
    const std::vector<Vec2> out = flow.refine(picture(400, 400, shift), seen);
    CHECK(flow.followed() >= 60);
    CHECK(out[10] == seen[10]);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (i == 10) continue;
      // The anchor's error stays; the motion is the picture's.
      const Vec2 moved = out[i] - first[i], true_motion = shift;
      after += norm(moved - true_motion);
      before += norm((seen[i] - first[i]) - true_motion);
    }
  }
  CAPTURE(before);
  CHECK(after < 0.05 * before);
  CHECK_THROWS_AS(flow.refine(Image{4, 4, 3, std::vector<std::uint8_t>(48)}, first), InvalidArgument);
}

TEST_CASE("landmark flow: a face that grows past the bound moves the anchor on") {
  const Vec2 centre{200, 200};
  const std::vector<Vec2> truth = face_points(centre);
  LandmarkFlow flow;
  flow.refine(picture(400, 400, {}), truth);
  const auto grown = [&](double scale) {
    std::vector<Vec2> points;
    for (const Vec2& p : truth) points.push_back(centre + scale * (p - centre));
    return points;
  };
  // 5% larger: still the anchor's patches; 25%: the anchor moves to this frame, so the next
  // frame, like it, is followed from there.
  flow.refine(picture(400, 400, {}, 1.05, centre), grown(1.05));
  CHECK(flow.followed() > 30);
  flow.refine(picture(400, 400, {}, 1.25, centre), grown(1.25));
  const std::vector<Vec2> same = grown(1.25);
  const std::vector<Vec2> out = flow.refine(picture(400, 400, {}, 1.25, centre), same);
  CHECK(flow.followed() >= 60);
  double largest = 0;
  for (std::size_t i = 0; i < out.size(); ++i) largest = std::max(largest, norm(out[i] - same[i]));
  CHECK(largest < 0.05);
  flow.reset();
  CHECK(flow.refine(picture(400, 400, {}), truth) == truth);
}
