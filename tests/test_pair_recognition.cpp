// classify --pair the follow-up's way: the subject's own neutral deformed by each table at a
// fitted intensity, compared with the expressive set; unknown above the limit; ties as ties.
#include <fmt/format.h>

#include <cmath>
#include <random>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/pair_recognition.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "landmark_faces.hpp"
#include "landmark_files.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// The motion a table gives the set at intensity 1, reversed: no table with s >= 0 explains it
// (made by hand: apply_fdt refuses negative intensities).
LandmarkFrame against(const Fdt& table, const LandmarkFrame& set, const LandmarkLayout& layout) {
  const LandmarkFrame moved = apply_fdt(table, set, layout, 1);
  LandmarkFrame reversed = set;
  for (std::size_t i = 0; i < set.points.size(); ++i)
    if (set.points[i] && moved.points[i]) reversed.points[i] = *set.points[i] - (*moved.points[i] - *set.points[i]);
  return reversed;
}

}  // namespace

TEST_CASE("pair recognition: a neutral deformed by a library table is that table, at its intensity") {
  const LandmarkLayout& layout = builtin_layout("ibug68");
  // apply_fdt leaves the set in the neutral's frame: the expressive set's own pupils (from its
  // eye landmarks, which the tables move) would add a motion of their own.
  const PairClassifier classifier(builtin_expression_library(), {.classify = {}, .pupils = PupilSource::neutral});
  for (const Face& face : {default_face(), wide_face()}) {
    const LandmarkFrame neutral = ibug68_on(face);
    for (const Fdt& table : builtin_expression_library().tables()) {
      CAPTURE(face.name);
      CAPTURE(table.expression);
      const Classification result = classifier.classify(neutral, apply_fdt(table, neutral, layout, 0.7), layout);
      CHECK(result.verdict() == table.expression);
      CHECK(result.ranking.front().intensity == doctest::Approx(0.7).epsilon(1e-6));
      CHECK(result.ranking.front().distance < 1e-6);
      CHECK(result.tied() == 1);
      CHECK(!result.unknown);
    }
  }
}

TEST_CASE("pair recognition: a shipped table is compared on the feature points FAPs move, not where its maps extrapolate") {
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  // The neutral's pupils: apply_fdt moves every landmark by the table's maps, the rigid ones too.
  const PairClassifier classifier(builtin_expression_library(), {.classify = {}, .pupils = PupilSource::neutral});
  const Fdt& joy = builtin_expression_library().get("joy");
  REQUIRE(joy.points == FittedPoints::fap);
  const LandmarkFrame smile = apply_fdt(joy, neutral, layout, 0.6);
  // The jaw line between the jaw's corners and the chin, the brows between their three points
  // and the outer lips between corner and middle: no FAP moves them, so moving them further
  // changes nothing; the lids' and lips' derived points (means of two landmarks) count.
  LandmarkFrame moved = smile;
  for (int i : {2, 3, 4, 6, 10, 12, 13, 14, 18, 20, 23, 25})
    *moved.points[std::size_t(i)] = *moved.points[std::size_t(i)] + Vec2{2.5, -1.5};
  const Classification before = classifier.classify(neutral, smile, layout), after = classifier.classify(neutral, moved, layout);
  REQUIRE(before.ranking.size() == after.ranking.size());
  for (std::size_t k = 0; k < before.ranking.size(); ++k) {
    CAPTURE(before.ranking[k].expression);
    CHECK(after.ranking[k].expression == before.ranking[k].expression);
    CHECK(after.ranking[k].distance == doctest::Approx(before.ranking[k].distance).epsilon(1e-12));
  }
  CHECK(before.verdict() == "joy");
  LandmarkFrame lids = smile;
  *lids.points[37] = *lids.points[37] + Vec2{0, 3};
  CHECK(classifier.classify(neutral, lids, layout).ranking.front().distance != doctest::Approx(before.ranking.front().distance));
}

TEST_CASE("pair recognition: in noise alone a table's significance is standard normal, the alignment's error counted") {
  // Two noisy copies of one neutral set (1.5% of the pupil distance on every landmark of each):
  // the pair's motion is noise, aligned on the rigid landmarks. How many deviations each shipped
  // table's motion stands out of it is then standard normal if the test knows the noise: every
  // point's own (a derived point the mean of two landmarks) and the alignment's error, which moves
  // the mouth and brows together, far from the rigid landmarks' centre.
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  const auto fap_carried = fap_carried_points(default_rig());
  std::mt19937 random(5);
  std::normal_distribution<double> gauss(0, 0.015 * 63);
  const auto noisy = [&] {
    LandmarkFrame set = neutral;
    for (auto& p : set.points) *p = *p + Vec2{gauss(random), gauss(random)};
    return set;
  };
  for (const Fdt& table : builtin_expression_library().tables()) {
    CAPTURE(table.expression);
    double sum = 0, squares = 0, plain_squares = 0;
    constexpr int draws = 300;
    for (int draw = 0; draw < draws; ++draw) {
      const LandmarkFrame a = noisy(), b = noisy();
      const auto motion = feature_point_values(landmark_pair_motion(a, b, layout, PupilSource::aligned), layout);
      const auto moves = feature_point_values(fdt_landmark_displacements(table, a, layout), layout);
      const auto noise = pair_motion_noise(a, b, layout);
      REQUIRE(noise);
      const auto deviations = [&](const MotionNoise& of) {
        return fit_feature_point_intensity(motion, moves, fap_carried, PointWeights::per_region, &of).deviations;
      };
      const double z = deviations(noise->by_point);
      // The same noise at every point, each on its own: the test as it was.
      const MotionNoise plain{{noise->by_point.noise.variance, 0, {}, 0}, {}, {}};
      const double plain_z = deviations(plain);
      sum += z, squares += z * z, plain_squares += plain_z * plain_z;
    }
    const double mean = sum / draws, deviation = std::sqrt(squares / draws - mean * mean);
    MESSAGE(fmt::format("{}: mean {:.3f}, deviation {:.3f}; without the alignment's error {:.3f}", table.expression, mean,
                        deviation, std::sqrt(plain_squares / draws)));
    CHECK(std::abs(mean) < 0.2);
    CHECK(deviation == doctest::Approx(1).epsilon(0.15));
    CHECK(std::sqrt(plain_squares / draws) > 1.25);
  }
}

TEST_CASE("pair recognition: a motion no table explains is unknown, and no name order breaks a tie") {
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  Fdt sadness = builtin_expression_library().get("sadness");
  // One table: its reversed motion has s = 0, distance 1.
  const PairClassifier one(ExpressionLibrary({sadness}, "test"));
  const Classification reversed = one.classify(neutral, against(sadness, neutral, layout), layout);
  CHECK(reversed.unknown);
  CHECK(reversed.verdict() == "unknown");
  CHECK(reversed.ranking.front().distance == doctest::Approx(1));
  CHECK(reversed.ranking.front().intensity == 0);
  // Two names for one table: a tie, whatever the names' order.
  Fdt zeta = sadness, alpha = sadness;
  zeta.expression = "zeta", alpha.expression = "alpha";
  const PairClassifier twins(ExpressionLibrary({zeta, alpha}, "test"));
  const Classification tie = twins.classify(neutral, apply_fdt(sadness, neutral, layout, 0.5), layout);
  CHECK(tie.tied() == 2);
  CHECK(tie.verdict() == "alpha|zeta");
  // Still: the motion is below the neutral threshold.
  const Classification still = twins.classify(neutral, neutral, layout);
  CHECK(still.neutral);
  CHECK(!still.unknown);
  CHECK(still.verdict() == "neutral");
  // Only the jaw line moves, sideways: no table of the library explains that, though the tables
  // that drop the jaw move some of its points.
  LandmarkFrame jaw = neutral;
  const double eyes = norm(*jaw.points[45] - *jaw.points[36]);
  for (std::size_t i = 0; i <= 16; ++i) *jaw.points[i] = *jaw.points[i] + Vec2{0.1 * eyes, 0};
  const Classification sideways = PairClassifier(builtin_expression_library()).classify(neutral, jaw, layout);
  CHECK(sideways.unknown);
  // Only the jaw drops (the chin and the jaw line down): surprise's and fear's jaw without their brows.
  LandmarkFrame dropped = neutral;
  for (std::size_t i = 3; i <= 13; ++i) *dropped.points[i] = *dropped.points[i] + Vec2{0, -0.15 * eyes * (1 - std::abs(double(i) - 8) / 6)};
  for (std::size_t i = 55; i <= 59; ++i) *dropped.points[i] = *dropped.points[i] + Vec2{0, -0.1 * eyes};
  for (std::size_t i = 65; i <= 67; ++i) *dropped.points[i] = *dropped.points[i] + Vec2{0, -0.1 * eyes};
  const Classification jaw_only = PairClassifier(builtin_expression_library()).classify(neutral, dropped, layout);
  MESSAGE("jaw only: " << jaw_only.ranking.front().expression << " at " << jaw_only.ranking.front().distance << ", limit "
                       << jaw_only.ranking.front().limit);
  CHECK(jaw_only.unknown);
  // The limit is the option's: at 1.5 the reversed motion is named (distance 1).
  PairClassifyOptions lenient;
  lenient.classify.unknown_above = 1.5;
  CHECK(PairClassifier(ExpressionLibrary({sadness}, "test"), lenient)
            .classify(neutral, against(sadness, neutral, layout), layout)
            .verdict() == "sadness");
}

TEST_CASE("fapkit classify --pair: own neutral deformed by each table, unknown and ties in table and csv") {
  const TempDir dir;
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  const Fdt& sadness = builtin_expression_library().get("sadness");
  const auto write_set = [&](const LandmarkFrame& set, const std::string& name) {
    write_text(dir / name, pts_text(present(set)));
    return (dir / name).string();
  };
  const std::string n = write_set(neutral, "neutral.pts");
  const std::string sad = write_set(apply_fdt(sadness, neutral, layout, 0.6), "sad.pts");
  const std::string odd = write_set(against(sadness, neutral, layout), "odd.pts");

  const auto csv = run_fapkit({"classify", "--format", "csv", "--pair", n, sad});
  REQUIRE(csv.exit_code == 0);
  INFO(csv.out);
  CHECK(lines_of(csv.out).at(1).starts_with(sad + ",sadness,0.0000,0.600,"));

  // A library of sadness alone, twice under two names: the reversed motion is unknown, the
  // sad set a tie.
  const fs::path library = dir / "library";
  fs::create_directories(library);
  for (const char* name : {"zeta", "alpha"}) {
    Fdt table = sadness;
    table.expression = name;
    write_fdt(table, (library / fmt::format("{}.fdt", name)).string());
  }
  const auto lib = run_fapkit({"classify", "--format", "csv", "--library", library.string(), "--pair", n, odd, "--pair", n, sad});
  REQUIRE(lib.exit_code == 0);
  INFO(lib.out);
  CHECK(lines_of(lib.out).at(1).starts_with(odd + ",unknown,1.0000,0.000,"));
  CHECK(lines_of(lib.out).at(2).starts_with(sad + ",alpha|zeta,0.0000,0.600,"));
  const auto table = run_fapkit({"classify", "--library", library.string(), "--pair", n, odd, "--pair", n, sad});
  REQUIRE(table.exit_code == 0);
  CHECK(table.out.find(odd + ": unknown (no table explains the motion: the nearest table's part of it does not stand out of its noise)") !=
        std::string::npos);
  CHECK(table.out.find(sad + ": tie between alpha|zeta") != std::string::npos);
  // The limit is an option.
  const auto lenient = run_fapkit({"classify", "--format", "csv", "--unknown-above", "1.5", "--library", library.string(), "--pair", n, odd});
  CHECK(lines_of(lenient.out).at(1).starts_with(odd + ",alpha|zeta,1.0000,"));
}

TEST_CASE("a table's display on a face of other proportions lies near the table: each map read at the same point") {
  // The shipped tables' FAP frames on the built-in face, applied to the wider face (20% wider,
  // 10% shorter) in its own FAPU, without noise. Read where the pupil frame alone put them, the
  // wider face's chin was the built-in face's lower lip, and disgust's map lifted the chin its
  // display lowers: 0.84 from its table at intensity 0.33, surprise 0.65 at 0.60.
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const FdtToFapConverter to_fap(default_rig());
  const Face face = wide_face();
  const FaceRig rig(face);
  const PairClassifier classifier(builtin_expression_library());
  const LandmarkFrame neutral = ibug68_on(face);
  for (const Fdt& table : builtin_expression_library().tables()) {
    CAPTURE(table.expression);
    const LandmarkFrame expressive = ibug68_on(apply_faps(rig, to_fap.convert(table)).face);
    const Classification result = classifier.classify(neutral, expressive, layout);
    REQUIRE(!result.ranking.empty());
    CHECK(result.verdict() == table.expression);
    const ExpressionMatch& own = result.ranking.front();
    CHECK(own.distance < 0.4);
    CHECK(own.intensity == doctest::Approx(1).epsilon(0.25));
    // The chin (landmark 8) moves the way the display moves it.
    const auto predicted = fdt_landmark_displacements(table, neutral, layout);
    const auto observed = landmark_pair_motion(neutral, expressive, layout, PupilSource::aligned);
    if (std::abs(observed[8]->y) > 0.02) CHECK(predicted[8]->y * observed[8]->y > 0);
  }
}
