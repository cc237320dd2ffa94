// The prepared face: one place for each FAP's step, the normalised neutral points and the
// regions' points, and the one function that applies a table to them.
#include <algorithm>
#include <cmath>
#include <fstream>

#include "fapkit/conversion/evaluation.hpp"
#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/model/region_transfer.hpp"
#include "support.hpp"

using namespace fapkit;

TEST_CASE("a FAP's step is its FAPU along its axis and sign, in model and in pupil-normalised units") {
  const FaceRig& rig = default_rig();
  const FapuDistances units = fapu(default_face());
  REQUIRE(rig.steps(53).size() == 1);
  CHECK(rig.steps(53)[0].point == feature_point_index("8.3"));
  CHECK(rig.steps(53)[0].model.x == doctest::Approx(units.mw0 / 1024));  // to the subject's left: +x
  CHECK(rig.steps(3)[0].model.y == doctest::Approx(-units.mns0 / 1024));  // open_jaw: down
  CHECK(rig.steps(14)[0].model.z == doctest::Approx(units.mns0 / 1024));  // thrust_jaw: forward
  CHECK(rig.steps(14)[0].normalised == Vec2{});                          // depth is not in the frontal plane
  for (int none : {1, 2, 23, 29, 47, 48, 50}) CHECK(rig.steps(none).empty());
  CHECK_THROWS_AS(rig.steps(0), InvalidArgument);
  CHECK_THROWS_AS(rig.steps(69), InvalidArgument);

  // The normalised step is what the pupil frame makes of the model step, for every FAP.
  for (int fap : rig.in_plane_faps()) {
    CAPTURE(fap);
    FapFrame one;
    one.set(fap, 1);
    const Face moved = apply_faps(rig, one).face;
    for (const FapStep& step : rig.steps(fap)) {
      const Vec2 expected = rig.pupils().forward(frontal(*moved.points[std::size_t(step.point)])) - rig.neutral(step.point);
      CHECK(step.normalised.x == doctest::Approx(expected.x).epsilon(1e-12).scale(1e-9));
      CHECK(step.normalised.y == doctest::Approx(expected.y).epsilon(1e-12).scale(1e-9));
    }
  }
}

TEST_CASE("the rig lists what conversions need and nothing a face lacks") {
  const FaceRig& rig = default_rig();
  for (int fap : rig.representable_faps()) {
    CAPTURE(fap);
    CHECK(fap_info(fap).in_plane());
    CHECK(rig.regions().owner(rig.steps(fap).front().point) > 0);
  }
  // Every in-plane FAP with an owned point is representable; the others are not.
  for (int fap : rig.in_plane_faps()) {
    const bool owned = rig.regions().owner(rig.steps(fap).front().point) > 0;
    CHECK(owned == std::binary_search(rig.representable_faps().begin(), rig.representable_faps().end(), fap));
  }
  std::size_t owned_points = 0;
  for (int region = 1; region <= region_count; ++region) owned_points += rig.owned(region).size();
  CHECK(owned_points == 60);

  Face partial = default_face();
  partial.at("8.3").reset();
  partial.declared_fapu = fapu(default_face());  // MW0 cannot be measured without 8.3
  const FaceRig without(partial);
  CHECK(without.steps(53).empty());
  CHECK_FALSE(without.has(feature_point_index("8.3")));
  CHECK(without.representable_faps().size() + 2 == rig.representable_faps().size());  // 53 and 59 move 8.3
  const auto& lip = without.owned(default_regions().owner(feature_point_index("8.3")));
  CHECK(std::count(lip.begin(), lip.end(), feature_point_index("8.3")) == 0);
}

TEST_CASE("a rig refuses faces that no FAP value can be measured on") {
  Face no_pupil = default_face();
  no_pupil.at(left_pupil_id).reset();
  CHECK_THROWS_AS(FaceRig{no_pupil}, InvalidArgument);
  Face same_pupils = default_face();
  same_pupils.at(left_pupil_id) = same_pupils.at(right_pupil_id);
  CHECK_THROWS_AS(FaceRig{same_pupils}, InvalidArgument);
  Face flat = default_face();
  flat.declared_fapu = FapuDistances{10, 60, 40, 0, 50};  // MNS0 = 0: a FAP step of no length
  CHECK_THROWS_WITH_AS(FaceRig{flat}, doctest::Contains("MNS0 0"), InvalidArgument);
}

TEST_CASE("copies of a rig are the same preparation, round trips need one") {
  const FaceRig rig(default_face());
  const FaceRig copy = rig;
  CHECK(copy.same_as(rig));
  CHECK_FALSE(FaceRig(default_face()).same_as(rig));
  FapFrame frame;
  frame.set(53, 100);
  CHECK_NOTHROW(round_trip(frame, FapToFdtConverter(rig), FdtToFapConverter(copy)));
  CHECK_THROWS_AS(round_trip(frame, FapToFdtConverter(rig), FdtToFapConverter(FaceRig(default_face()))),
                  InvalidArgument);
}

TEST_CASE("a table moves each region's owned points by that region's map, and only those") {
  const FaceRig& rig = default_rig();
  Fdt shift;
  shift.region(15).a[5] = 0.1;  // a6: region 15 (left lip corner) moves right by 0.1
  const RigPoints moved = deformed_points(rig, shift);
  for (int point = 0; point < feature_point_count; ++point) {
    if (!rig.has(point)) continue;
    CAPTURE(feature_point_table()[std::size_t(point)].id);
    const bool in_15 = rig.regions().owner(point) == 15;
    CHECK(moved[std::size_t(point)].x == doctest::Approx(rig.neutral(point).x + (in_15 ? 0.1 : 0)));
    CHECK(moved[std::size_t(point)].y == rig.neutral(point).y);
  }
  const Face face = deformed_face(rig, shift);
  const int corner = feature_point_index("8.3");
  CHECK(face.points[std::size_t(corner)]->x == doctest::Approx(default_face().points[std::size_t(corner)]->x +
                                                                0.1 * rig.pupils().scale()));
  CHECK(face.points[std::size_t(corner)]->z == default_face().points[std::size_t(corner)]->z);
  CHECK(deformed_face(rig, Fdt{}).points == default_face().points);
}

TEST_CASE("a table fitted on the rig's own face moves its points as the general alignment does") {
  // Tables of FAP frames on this rig carry the rig's own points as their reference; RigMotion
  // places them without aligning anything, remembering each region's hull by the points seen.
  const FaceRig& rig = default_rig();
  const FapToFdtConverter to_fdt(rig);
  FapFrame partial;  // some regions see only some of their points
  partial.set(4, 120), partial.set(8, -80), partial.set(12, 60), partial.set(19, 300), partial.set(31, 150);
  FapFrame full;
  for (int fap = 3; fap <= fap_count; ++fap) full.set(fap, 40.0 * ((fap * 7) % 11 - 5));
  for (const FapFrame& frame : {partial, full}) {
    const Fdt table = to_fdt.convert(frame).table;
    REQUIRE(has_reference(table));
    const TableTransfer general = transfer_table(table, place_table(table.reference, rig.named_points()));
    const RigMotion motion(rig, table);
    for (int region = 1; region <= region_count; ++region)
      for (int point : rig.owned(region)) {
        CAPTURE(point);
        const Vec2 expected = general.regions[std::size_t(region - 1)].displacement(rig.neutral(point));
        CHECK(norm(motion(point) - expected) < 1e-9);
      }
    // Twice: the second time from the remembered hulls.
    const RigMotion again(rig, table);
    for (int point : rig.owned(8)) CHECK(again(point) == motion(point));
  }
  // A table whose reference is not the rig's points (moved a little) takes the general path.
  Fdt moved = to_fdt.convert(full).table;
  for (auto& region : moved.reference)
    for (ReferencePoint& point : region) point.position = point.position + Vec2{0.01, 0};
  const TableTransfer general = transfer_table(moved, place_table(moved.reference, rig.named_points()));
  const RigMotion motion(rig, moved);
  for (int point : rig.owned(8))
    CHECK(norm(motion(point) - general.regions[7].displacement(rig.neutral(point))) < 1e-12);
}

namespace {

// The face of the default rig drawn wider and shorter, with a curve: the default rig's tables
// go through the general alignment on it, and its own tables through the own-face path.
Face stretched_face() {
  Face face = default_face();
  face.name = "stretched";
  face.declared_fapu.reset();
  for (auto& point : face.points)
    if (point) *point = {1.1 * point->x + 0.02 * point->y, 0.93 * point->y + 0.0004 * point->x * point->x, point->z};
  return face;
}

// Maps of every kind of region, made from their numbers (no fitter: the pin concerns applying).
Fdt pinned_maps() {
  Fdt table;
  for (int region = 1; region <= region_count; ++region) {
    QuadraticMap& map = table.region(region);
    for (int k = 0; k < 6; ++k) {
      map.a[std::size_t(k)] += 0.03 * std::sin(region * 7.0 + k);
      map.b[std::size_t(k)] += 0.03 * std::cos(region * 5.0 + k);
    }
  }
  return table;
}

// The reference of each region: the rig's named points that `keep` accepts (by region and
// position in the region), moved by `shift`.
template <class Keep>
Fdt with_reference(Fdt table, const FaceRig& rig, Keep keep, Vec2 shift = {}) {
  for (std::size_t k = 0; k < table.reference.size(); ++k) {
    const auto& named = rig.named_points()[k];
    for (std::size_t j = 0; j < named.size(); ++j)
      if (keep(k, j)) table.reference[k].push_back({std::string(named[j].name), named[j].position + shift});
  }
  return table;
}

// Every owned point's motion and each region's motion at its owned points pushed outward
// (beyond the hull), for tables on the default and the stretched face, in a fixed order.
std::vector<Vec2> pinned_motions() {
  const FaceRig stretched(stretched_face());
  std::vector<Vec2> motions;
  for (const FaceRig* rig : {&default_rig(), &stretched}) {
    const auto all = [](std::size_t, std::size_t) { return true; };
    const auto some = [](std::size_t k, std::size_t j) { return (k + j) % 3 != 0; };
    const Fdt maps = pinned_maps();
    const std::vector<Fdt> tables{maps,
                                  with_reference(maps, *rig, all),
                                  with_reference(maps, *rig, some),
                                  with_reference(maps, default_rig(), all),
                                  with_reference(maps, default_rig(), some, {0.01, -0.02})};
    for (const Fdt& table : tables) {
      const RigMotion motion(*rig, table);
      for (int region = 1; region <= region_count; ++region)
        for (int point : rig->owned(region)) {
          motions.push_back(motion(point));
          motions.push_back(motion.displacement(region, 1.3 * rig->neutral(point)));
        }
    }
  }
  return motions;
}

}  // namespace

TEST_CASE("applying a table moves the points as it did before the placement was made faster") {
  // tests/data/rig_motions.txt: pinned_motions() as the reference path gave them before the
  // own-face path and the hull test were sped up (issue 18), one "dx dy" per line; recorded again
  // when regions came to hold their hull's motion beyond it and alignments to stay within 1.5x
  // (issue 19: 487 of the 1200 changed, 398 of them points pushed beyond their hull).
  std::ifstream pinned(test::test_data() / "rig_motions.txt");
  REQUIRE(pinned);
  std::vector<Vec2> expected;
  for (Vec2 motion; pinned >> motion.x >> motion.y;) expected.push_back(motion);
  const std::vector<Vec2> motions = pinned_motions();
  REQUIRE(motions.size() == expected.size());
  for (std::size_t i = 0; i < motions.size(); ++i) {
    CAPTURE(i);
    CHECK(norm(motions[i] - expected[i]) <= 1e-12);
  }
}
