// Tables applied to faces they were not fitted on (model/region_transfer.hpp, RigMotion,
// apply_fdt): the alignment onto the reference neutral, the motion held beyond the fitted
// hull, and transfer between faces of other proportions against each face's own
// motion.
#include <cmath>
#include <memory>
#include <random>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/model/region_transfer.hpp"
#include "landmark_faces.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

QuadraticMap bending_map() {
  QuadraticMap map;
  map.a = {0.08, -0.05, 0.04, 1.05, 0.02, 0.01};
  map.b = {-0.06, 0.07, 0.05, -0.03, 0.96, -0.02};
  return map;
}

RegionReference square_reference() {
  return {{"a", {-1, -1}}, {"b", {1, -1}}, {"c", {1, 1}}, {"d", {-1, 1}}, {"e", {0, 0}}};
}

std::vector<NamedPoint> named(const RegionReference& reference) {
  std::vector<NamedPoint> points;
  for (const ReferencePoint& p : reference) points.push_back({p.name, p.position});
  return points;
}

// The region alone on the target: its transfer as transfer_table makes it.
RegionTransfer transfer_of(const QuadraticMap& map, const RegionReference& reference, const std::vector<NamedPoint>& target) {
  Fdt table;
  table.regions[0] = map;
  table.reference[0] = reference;
  std::array<std::vector<NamedPoint>, region_count> points;
  points[0] = target;
  return transfer_table(table, points).regions[0];
}

// The FAP frame an expression of the built-in library gives on the default face: an
// expression in face-relative units, the same expression on any face.
FapFrame library_frame(const std::string& name) {
  FapFrame frame = FdtToFapConverter(default_rig()).convert(builtin_expression_library().get(name));
  round_for_stream(frame);
  return frame;
}

double rms_difference(const FapFrame& a, const FapFrame& b, double& rms_b) {
  double sum = 0, sum_b = 0;
  int count = 0;
  for (int fap = 3; fap <= fap_count; ++fap) {
    if (!b.has(fap)) continue;
    const double d = (a.has(fap) ? a.value(fap) : 0.0) - b.value(fap);
    sum += d * d, sum_b += b.value(fap) * b.value(fap), ++count;
  }
  rms_b = std::sqrt(sum_b / count);
  return std::sqrt(sum / count);
}

Fdt without_reference(Fdt table) {
  for (auto& region : table.reference) region.clear();
  return table;
}

}  // namespace

TEST_CASE("a region without a reference applies its map as it is, anywhere") {
  const QuadraticMap map = bending_map();
  const RegionTransfer plain(map, nullptr);
  CHECK_FALSE(plain.has_reference());
  for (Vec2 p : {Vec2{0.3, -0.2}, Vec2{5, 7}}) {
    CHECK(plain.displacement(p).x == doctest::Approx(map.displacement(p).x).epsilon(1e-15));
    CHECK(plain.displacement(p).y == doctest::Approx(map.displacement(p).y).epsilon(1e-15));
  }
}

TEST_CASE("on the face it was fitted on, the map applies as it is inside its hull") {
  const RegionReference reference = square_reference();
  const RegionTransfer same = transfer_of(bending_map(), reference, named(reference));
  CHECK(same.alignment() == RegionAlignment::affine);
  for (Vec2 p : {Vec2{0.3, -0.2}, Vec2{-0.9, 0.9}, Vec2{0, 0}}) {
    const Vec2 d = same.displacement(p), expected = bending_map().displacement(p);
    CHECK(d.x == doctest::Approx(expected.x).epsilon(1e-12));
    CHECK(d.y == doctest::Approx(expected.y).epsilon(1e-12));
  }
}

TEST_CASE("beyond the hull the motion is held: each point moves as the nearest hull point does") {
  const RegionReference reference = square_reference();
  const RegionTransfer transfer = transfer_of(bending_map(), reference, named(reference));
  // Along a ray leaving the hull square to its edge at (1, 0.2), every point moves as (1, 0.2).
  const Vec2 start{1, 0.2}, step{1.5, 0};
  const Vec2 at_edge = bending_map().displacement(start);
  for (int k = 1; k <= 3; ++k) {
    const Vec2 d = transfer.displacement(start + double(k) * step);
    CHECK(d.x == doctest::Approx(at_edge.x).epsilon(1e-12));
    CHECK(d.y == doctest::Approx(at_edge.y).epsilon(1e-12));
  }
  // The plain map keeps growing there: its motion three steps out is far from the edge's.
  CHECK(norm(bending_map().displacement(start + 3 * step) - at_edge) > 0.3);
  // Continuous at the hull: just inside and just outside agree.
  const Vec2 inside = transfer.displacement({0.999999, 0.2}), outside = transfer.displacement({1.000001, 0.2});
  CHECK(norm(inside - outside) < 1e-5);
}

TEST_CASE("within the hull, displacement_within gives displacement's numbers without the hull test") {
  const RegionReference reference = square_reference();
  std::vector<NamedPoint> stretched;
  for (const ReferencePoint& p : reference) stretched.push_back({p.name, {0.4 + 1.5 * p.position.x, 0.8 * p.position.y}});
  auto unaligned = std::make_shared<RegionPlacement>();
  unaligned->hull = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const RegionTransfer aligned = transfer_of(bending_map(), reference, stretched), own(bending_map(), unaligned);
  REQUIRE(aligned.alignment() == RegionAlignment::affine);
  REQUIRE(own.alignment() == RegionAlignment::none);
  for (const RegionTransfer* transfer : {&aligned, &own}) {
    const bool stretched_target = transfer == &aligned;
    const auto on_target = [&](Vec2 p) { return stretched_target ? Vec2{0.4 + 1.5 * p.x, 0.8 * p.y} : p; };
    // Inside and on a corner (a hull vertex: a rig point the reference was made of).
    for (Vec2 p : {Vec2{0.3, -0.2}, Vec2{1, 1}, Vec2{-1, -1}}) {
      CAPTURE(p.x);
      CAPTURE(p.y);
      CAPTURE(stretched_target);
      CHECK(transfer->within(on_target(p)));
      const Vec2 fast = transfer->displacement_within(on_target(p)), full = transfer->displacement(on_target(p));
      CHECK(fast.x == full.x);
      CHECK(fast.y == full.y);
    }
    CHECK_FALSE(transfer->within(on_target({1.5, 0.2})));
    CHECK_FALSE(transfer->within(on_target({0, -1.01})));
  }
  CHECK(RegionTransfer(bending_map(), nullptr).within({40, 40}));  // no reference: the map anywhere
}

TEST_CASE("the target is aligned onto the reference: a scaled copy of the region moves as the scaled motion") {
  // Target = reference scaled by 1.4 in x and 0.8 in y about (0.4, -0.3): an affine alignment
  // undoes it, and the displacement comes back scaled the same way.
  const RegionReference reference = square_reference();
  std::vector<NamedPoint> target;
  const auto stretch = [](Vec2 p) { return Vec2{0.4 + 1.4 * p.x, -0.3 + 0.8 * p.y}; };
  for (const ReferencePoint& p : reference) target.push_back({p.name, stretch(p.position)});
  const RegionTransfer transfer = transfer_of(bending_map(), reference, target);
  REQUIRE(transfer.alignment() == RegionAlignment::affine);
  for (Vec2 p : {Vec2{0.5, 0.5}, Vec2{-0.7, 0.1}}) {
    const Vec2 d = transfer.displacement(stretch(p)), at_reference = bending_map().displacement(p);
    CHECK(d.x == doctest::Approx(1.4 * at_reference.x).epsilon(1e-12));
    CHECK(d.y == doctest::Approx(0.8 * at_reference.y).epsilon(1e-12));
  }
}

TEST_CASE("alignment by what is matched: two names a similarity, one a translation, none nothing") {
  const RegionReference reference = square_reference();
  const std::vector<NamedPoint> two{{"a", {-1.2, -1.2}}, {"c", {1.2, 1.2}}}, one{{"e", {0.5, 0}}}, none{{"x", {9, 9}}};
  CHECK(transfer_of(bending_map(), reference, two).alignment() == RegionAlignment::similarity);
  CHECK(transfer_of(bending_map(), reference, one).alignment() == RegionAlignment::translation);
  CHECK(transfer_of(bending_map(), reference, none).alignment() == RegionAlignment::none);
  // Translation: the target's e is the reference's e.
  const Vec2 d = transfer_of(bending_map(), reference, one).displacement({0.5, 0});
  CHECK(d.x == doctest::Approx(bending_map().displacement({0, 0}).x));
  // An implausible alignment (a region seen 10 times larger) falls back to a translation; so does
  // one seen 1.6 times larger, a few points fitted badly rather than the same region.
  const std::vector<NamedPoint> huge{{"a", {-10, -10}}, {"b", {10, -10}}, {"c", {10, 10}}, {"d", {-10, 10}}};
  CHECK(transfer_of(bending_map(), reference, huge).alignment() == RegionAlignment::translation);
  std::vector<NamedPoint> larger;
  for (const ReferencePoint& p : reference) larger.push_back({p.name, 1.6 * p.position});
  CHECK(transfer_of(bending_map(), reference, larger).alignment() != RegionAlignment::affine);
}

TEST_CASE("a region of two points borrows its neighbours' points for an affine alignment") {
  // Region 1 has two points on a line; region 2 three more around it. On a target stretched by
  // (1.4, 0.8), region 1 aligns affinely with the borrowed points, and its motion comes back
  // scaled per axis.
  Fdt table;
  table.regions[0] = bending_map();
  table.reference[0] = {{"a", {-0.2, 0}}, {"b", {0.2, 0}}};
  table.reference[1] = {{"c", {0, 0.5}}, {"d", {0.6, -0.4}}, {"e", {-0.6, -0.4}}};
  const auto stretch = [](Vec2 p) { return Vec2{1.4 * p.x, 0.8 * p.y}; };
  std::array<std::vector<NamedPoint>, region_count> points;
  for (int k = 0; k < 2; ++k)
    for (const ReferencePoint& p : table.reference[std::size_t(k)]) points[std::size_t(k)].push_back({p.name, stretch(p.position)});
  const TableTransfer transfer = transfer_table(table, points);
  REQUIRE(transfer.regions[0].alignment() == RegionAlignment::affine);
  const Vec2 d = transfer.regions[0].displacement(stretch({0.1, 0})), at_reference = bending_map().displacement({0.1, 0});
  CHECK(d.x == doctest::Approx(1.4 * at_reference.x).epsilon(1e-12));
  CHECK(d.y == doctest::Approx(0.8 * at_reference.y).epsilon(1e-12));
}

TEST_CASE("FAP -> FDT -> FAP on one face is unchanged by the reference the table now carries") {
  const FapFrame frame = library_frame("joy");
  const FrameFdt fitted = FapToFdtConverter(default_rig()).convert(frame);
  CHECK(has_reference(fitted.table));
  const FapFrame with = FdtToFapConverter(default_rig()).convert(fitted.table);
  const FapFrame without = FdtToFapConverter(default_rig()).convert(without_reference(fitted.table));
  for (int fap : default_rig().representable_faps()) {
    INFO("FAP ", fap);
    CHECK(with.value(fap) == doctest::Approx(without.value(fap)).epsilon(1e-9).scale(1));
  }
}

// The same expression (a FAP frame: face-relative units) on two faces of other proportions:
// the frame is each face's own motion. A table fitted on the default face's 68 landmarks is off
// the frame on its own face by what 68 landmarks cannot carry (the cheeks lie on the jaw line,
// lower models for regions of two points); carried to the wide face it must add nothing to
// that, while the map applied as it is (no reference) extrapolates.
TEST_CASE("transfer to a face 20% wider and 10% shorter adds under 5% to the table's error on its own face") {
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const FaceRig wide(wide_face());
  for (const std::string name : {"joy", "sadness", "surprise", "anger", "fear", "disgust"}) {
    INFO(name);
    const FapFrame frame = library_frame(name);
    const Fdt table = LandmarkFdtFitter(ibug68_on(default_face()), layout)
                          .fit(ibug68_on(apply_faps(default_rig(), frame).face))
                          .table;
    double rms = 0;
    const double on_own_face = rms_difference(FdtToFapConverter(default_rig()).convert(table), frame, rms);
    const double carried = rms_difference(FdtToFapConverter(wide).convert(table), frame, rms);
    const double plain = rms_difference(FdtToFapConverter(wide).convert(without_reference(table)), frame, rms);
    MESSAGE(name, ": relative RMS error on its own face ", on_own_face / rms, ", carried to the wide face ", carried / rms,
            ", carried without the reference ", plain / rms);
    CHECK(carried <= 1.05 * on_own_face);
    CHECK(carried / rms < 0.45);
    CHECK(plain / rms > 0.9);
  }
}

TEST_CASE("apply_fdt: a set deformed by a table fitted on it gives back its expressive set") {
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  const LandmarkFrame expressive = ibug68_on(apply_faps(default_rig(), library_frame("joy")).face);
  const FrameFdt fitted = LandmarkFdtFitter(neutral, layout, {.fit = FitOptions{}.exact(), .pupils = PupilSource::neutral})
                              .fit(expressive);
  const LandmarkFrame moved = apply_fdt(fitted.table, neutral, layout);
  const PupilFrame pupils = landmark_pupil_frame(neutral, layout);
  double worst = 0;
  for (std::size_t i = 0; i < moved.points.size(); ++i)
    if (layout.landmarks[i].region > 0)
      worst = std::max(worst, norm(pupils.forward(*moved.points[i]) - pupils.forward(*expressive.points[i])));
  // Exact where the region's model reproduces its points; residuals of the lower models elsewhere.
  CHECK(worst < 0.05);
  const LandmarkFrame half = apply_fdt(fitted.table, neutral, layout, 0.5);
  const Vec2 full = *moved.points[48] - *neutral.points[48], halfway = *half.points[48] - *neutral.points[48];
  CHECK(halfway.x == doctest::Approx(0.5 * full.x).epsilon(1e-9));
  CHECK_THROWS_AS(apply_fdt(fitted.table, neutral, layout, std::nan("")), InvalidArgument);
}
