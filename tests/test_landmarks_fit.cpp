// The paper's procedure on landmarks: synthetic truth (the default face's 68 landmarks moved by
// Table I region by region), its sensitivity to noise and to the pupil estimate, transfer between
// faces of different proportions, whose pupils normalise, several pairs.
#include <cmath>
#include <random>

#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "landmark_faces.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// ibug68 with the true pupils as landmarks 68 (3.6) and 69 (3.5): a user's layout, as a file
// could give it.
LandmarkLayout ibug68_with_pupils() {
  LandmarkLayout layout = builtin_layout("ibug68");
  layout.name = "ibug68+pupils";
  layout.counts = {70};
  layout.landmarks.resize(70);
  layout.pupils = {{feature_point_index("3.6"), {68}}, {feature_point_index("3.5"), {69}}};
  return layout;
}

LandmarkFrame with_pupils(LandmarkFrame frame, const Face& face) {
  frame.points.emplace_back(frontal(*face.at("3.6")));
  frame.points.emplace_back(frontal(*face.at("3.5")));
  return frame;
}

std::vector<int> members(const LandmarkLayout& layout, int region) {
  std::vector<int> found;
  for (std::size_t i = 0; i < layout.landmarks.size(); ++i)
    if (layout.landmarks[i].region == region) found.push_back(int(i));
  return found;
}

// RMS over a region's neutral landmarks of the distance between where two maps put them.
double region_gap(const LandmarkFdtFitter& fitter, int region, const QuadraticMap& a, const QuadraticMap& b) {
  double sum = 0;
  int n = 0;
  for (int i : members(fitter.layout(), region)) {
    const Vec2 p = *fitter.neutral()[std::size_t(i)];
    const Vec2 d = a.apply(p) - b.apply(p);
    sum += d.x * d.x + d.y * d.y, ++n;
  }
  return n ? std::sqrt(sum / n) : 0;
}

struct Pair {
  LandmarkFrame neutral, smile;
};
Pair smile_pair(const Face& face, const LandmarkLayout& layout) {
  const LandmarkFrame neutral = with_pupils(ibug68_on(face), face);
  return {neutral, deformed(neutral, layout, table_one(), pupil_frame(face))};
}

constexpr int dense_regions[] = {10, 11, 12, 13};  // six or more 68-point landmarks each

}  // namespace

// The paper's plain least squares (--exact).
const LandmarkFitOptions exact_fit{.fit = LandmarkFitOptions{}.fit.exact()};

TEST_CASE("synthetic truth: Table I comes back to 1e-6 on every region with six or more landmarks") {
  const LandmarkLayout layout = ibug68_with_pupils();
  const Pair pair = smile_pair(default_face(), layout);
  const FrameFdt fitted = fit_landmark_fdt(pair.neutral, pair.smile, layout, exact_fit);
  for (int region = 1; region <= 16; ++region) {
    const RegionFitReport& report = fitted.report[std::size_t(region - 1)];
    CHECK(report.points == members(layout, region).size());
    const double error = parameter_error(fitted.table.region(region), table_one().region(region));
    MESSAGE("region " << region << ": " << report.points << " points, rank " << report.rank << ", condition "
                      << report.condition << ", " << to_string(report.model) << ", parameter error " << error);
    if (report.points >= 6) {
      CHECK(report.rank == 6);
      CHECK(report.model == FitModel::quadratic);
      CHECK(!report.bounded);
      CHECK(error < 1e-6);
      CHECK(report.rms_residual < 1e-9);
    }
  }
  for (int region : dense_regions) CHECK(fitted.report[std::size_t(region - 1)].points >= 6);
  // With the default fits the lips, exact quadratic motion, keep a zero ridge and come back as
  // well; the jaw-line cheeks are lines, of which only the motion along them is kept.
  const FrameFdt stable = fit_landmark_fdt(pair.neutral, pair.smile, layout);
  for (int region : {12, 13}) {
    const RegionFitReport& report = stable.report[std::size_t(region - 1)];
    CHECK(report.model == FitModel::quadratic);
    CHECK(report.ridge == 0);
    CHECK(parameter_error(stable.table.region(region), table_one().region(region)) < 1e-6);
  }
  for (int region : {10, 11}) CHECK(stable.report[std::size_t(region - 1)].model == FitModel::line);
}

TEST_CASE("the same with the 68-point pupil estimate, and with the neutral's pupils") {
  // Corner-midpoint pupils sit 1 mm medial and 0.75 mm above the default face's pupils, and the
  // smile moves the corners: the tables are those of a slightly shifted frame.
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  const LandmarkFrame smiling = deformed(neutral, layout, table_one(), pupil_frame(default_face()));
  for (PupilSource source : {PupilSource::own, PupilSource::neutral}) {
    const LandmarkFdtFitter fitter(neutral, layout, {.pupils = source});
    const FrameFdt fitted = fitter.fit(smiling);
    double worst = 0;
    for (int region : dense_regions)
      worst = std::max(worst, region_gap(fitter, region, fitted.table.region(region), table_one().region(region)));
    MESSAGE(std::string(source == PupilSource::own ? "own" : "neutral's")
            << " estimated pupils: regions 10-13 move their landmarks within " << worst
            << " normalised units of Table I (RMS per region, worst)");
    CHECK(worst < 0.05);
  }
  // A head that moved between the photos: own pupils undo it, the neutral's cannot.
  LandmarkFrame moved = smiling;
  for (auto& p : moved.points) p = Vec2{0.97 * p->x - 0.24 * p->y + 12, 0.24 * p->x + 0.97 * p->y - 5};
  const LandmarkFdtFitter own(neutral, layout), fixed(neutral, layout, {.pupils = PupilSource::neutral});
  const FrameFdt a = own.fit(moved), b = own.fit(smiling), c = fixed.fit(moved);
  for (int region = 1; region <= 16; ++region)
    CHECK(parameter_error(a.table.region(region), b.table.region(region)) < 1e-9);
  CHECK(parameter_error(c.table.region(12), b.table.region(12)) > 0.1);
}

TEST_CASE("noise of 1% of the pupil distance: the error grows smoothly with it") {
  const LandmarkLayout layout = ibug68_with_pupils();
  const Pair pair = smile_pair(default_face(), layout);
  const double pupil_distance = 63;  // mm, the default face
  std::mt19937 random(20240611);
  std::normal_distribution<double> gauss;
  auto noisy = [&](LandmarkFrame frame, double sigma) {
    for (auto& p : frame.points) p = *p + Vec2{sigma * gauss(random), sigma * gauss(random)};
    return frame;
  };
  const std::vector<double> levels = {0.0025, 0.005, 0.01, 0.02};
  std::vector<double> errors;
  for (double level : levels) {
    double sum = 0;
    int n = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const LandmarkFrame neutral = noisy(pair.neutral, level * pupil_distance);
      const LandmarkFdtFitter fitter(neutral, layout);
      const Fdt fitted = fitter.fit_table(noisy(pair.smile, level * pupil_distance));
      for (int region : dense_regions) {
        const double gap = region_gap(fitter, region, fitted.region(region), table_one().region(region));
        sum += gap * gap, ++n;
      }
    }
    errors.push_back(std::sqrt(sum / n));
    MESSAGE("noise " << 100 * level << "% of the pupil distance (on every landmark of both sets, 200 trials): "
                     "regions 10-13 move their landmarks " << errors.back() << " normalised units (RMS) from Table I");
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    CHECK(errors[i] > errors[i - 1]);
    CHECK(errors[i] / errors[i - 1] == doctest::Approx(2).epsilon(0.2));  // linear in the noise
  }
  // 1% noise is 0.02 normalised units per coordinate of every landmark, the pupils included.
  CHECK(errors[2] < 0.1);
}

TEST_CASE("transfer: the same expression on a face of other proportions gives the same table") {
  const LandmarkLayout layout = ibug68_with_pupils();
  const Pair a = smile_pair(default_face(), layout), b = smile_pair(wide_face(), layout);
  FrameFdt fa = fit_landmark_fdt(a.neutral, a.smile, layout, exact_fit), fb = fit_landmark_fdt(b.neutral, b.smile, layout, exact_fit);
  for (int region : dense_regions) CHECK(parameter_error(fa.table.region(region), fb.table.region(region)) < 1e-6);
  // Two subjects: the mean table, with the std of its parameters.
  fa.table.expression = fb.table.expression = "smile";
  const Fdt mean = mean_fdt({fa.table, fb.table});
  CHECK(mean.subjects == 2);
  REQUIRE(mean.std_dev);
  for (int region : dense_regions) {
    CHECK(parameter_error(mean.region(region), table_one().region(region)) < 1e-6);
    for (double s : (*mean.std_dev)[std::size_t(region - 1)]) CHECK(s < 1e-6);
  }
}

TEST_CASE("a set fitted against itself gives identity maps, bad sets are refused where they are") {
  const LandmarkLayout& layout = builtin_layout("ibug68");
  LandmarkFrame neutral = ibug68_on(default_face());
  const FrameFdt same = fit_landmark_fdt(neutral, neutral, layout);
  for (int region = 1; region <= 16; ++region) CHECK(same.table.region(region).distance_from_identity() < 1e-9);
  LandmarkFrame short_set = neutral;
  short_set.points.pop_back();
  short_set.where = {"short.pts", 70, 0};
  CHECK_THROWS_WITH_AS(fit_landmark_fdt(neutral, short_set, layout),
                       doctest::Contains("short.pts:70: layout ibug68 expects 68 points, the set has 67"), ParseError);
}
