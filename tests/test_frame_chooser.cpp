// frame_chooser.hpp: one chooser of the index, the apex and the plateau, generic over what a
// frame is (here a number that is its own displacement).
#include <vector>

#include "fapkit/core/frame_chooser.hpp"
#include "support.hpp"

using namespace fapkit;

namespace {

ChosenOf<double> chosen(const std::vector<double>& frames, FrameChoice choice, std::size_t index = 0,
                        PlateauOptions plateau = {}) {
  FrameChooser<double> chooser([](const double& x) { return x; },
                               [](const std::vector<const double*>& run, const double& apex) {
                                 double sum = 0;
                                 for (const double* x : run) sum += *x;
                                 return sum / double(run.size()) + 0 * apex;
                               },
                               choice, index, plateau);
  for (double frame : frames) chooser.add(frame);
  return chooser.result("numbers");
}

}  // namespace

TEST_CASE("the chooser over numbers: the first largest is the apex, the run above 0.8 of it the plateau") {
  const std::vector<double> frames{0, 1, 5, 9, 8, 9, 2, 0};
  const ChosenOf<double> apex = chosen(frames, FrameChoice::apex);
  CHECK(apex.index == 3);
  CHECK(apex.frame == 9);
  CHECK(apex.stream_frames == 8);
  CHECK(!apex.plateau);
  const ChosenOf<double> plateau = chosen(frames, FrameChoice::plateau);
  REQUIRE(plateau.plateau);
  CHECK(plateau.plateau->apex == 3);
  CHECK(plateau.plateau->first == 3);
  CHECK(plateau.plateau->last == 5);
  CHECK(!plateau.plateau->cut);
  CHECK(plateau.frame == doctest::Approx(26.0 / 3));  // the median callback's value: here the mean
  CHECK(chosen(frames, FrameChoice::index, 6).frame == 2);
  CHECK_THROWS_WITH_AS(chosen(frames, FrameChoice::index, 8), doctest::Contains("frame 8 is past the last frame (7)"), InvalidArgument);
  CHECK_THROWS_WITH_AS(chosen({}, FrameChoice::apex), doctest::Contains("no frames"), InvalidArgument);
}

TEST_CASE("a plateau that reaches the search window is cut there and says so") {
  const std::vector<double> frames{9, 9, 9, 10, 9, 9, 9, 9};
  const ChosenOf<double> plateau = chosen(frames, FrameChoice::plateau, 0, {0.8, 2});
  REQUIRE(plateau.plateau);
  CHECK(plateau.plateau->first == 1);
  CHECK(plateau.plateau->last == 5);
  CHECK(plateau.plateau->cut);
  CHECK(!chosen(frames, FrameChoice::plateau, 0, {0.8, 10}).plateau->cut);
}
