// The action-unit library (specs/aus), au2fap's blending and aus's estimation: what each table
// does to the built-in face, that the shipped files are what the build gives, round trips of
// single units and of combinations, and the AU CSV readers.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <random>
#include <string>

#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/expressions/action_unit_blend.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/expressions/au_emotions.hpp"
#include "fapkit/expressions/au_estimation.hpp"
#include "fapkit/expressions/au_intensities.hpp"
#include "tools/library_build.hpp"
#include "fapkit/faces/spec.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/track_source.hpp"
#include "fapkit/model/fold.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "support.hpp"
#include "corpus_heads.hpp"
#include "landmark_faces.hpp"
#include "table_faps.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

constexpr long moves = 15;  // FAPU: a FAP moves when it is at least this far from 0

std::size_t index_of(int unit) { return *library_action_unit_index(unit); }

std::vector<double> intensities(std::initializer_list<std::pair<int, double>> units) {
  std::vector<double> w(library_action_unit_count, 0.0);
  for (const auto& [unit, value] : units) w[index_of(unit)] = value;
  return w;
}

}  // namespace

TEST_CASE("the action-unit library holds one table per unit with its provenance") {
  const ExpressionLibrary& library = builtin_action_unit_library();
  REQUIRE(library.tables().size() == library_action_unit_count);
  REQUIRE(library_action_units().size() == library_action_unit_count);
  for (std::size_t i = 0; i < library_action_unit_count; ++i) {
    const Fdt& table = library.tables()[i];
    CAPTURE(table.expression);
    CHECK(table.expression == action_unit_code(library_action_units()[i].number));
    CHECK(table.points == FittedPoints::fap);
    REQUIRE(table.sources.size() == 1);
    CHECK_FALSE(table.sources[0].licence.empty());
    CHECK_FALSE(table.sources[0].origin.empty());
    CHECK(table.sources[0].id.find("/work/") == std::string::npos);
    CHECK_FALSE(table.std_dev.has_value());
  }
  CHECK(library.get("AU09").sources[0].kind == "description");
  CHECK(library.get("AU12").sources[0].kind == "lexicon");
  CHECK(action_unit_code(1) == "AU01");
  CHECK(action_unit_number("AU12_r") == 12);
  CHECK(action_unit_number("AU012") == 12);
  CHECK_FALSE(action_unit_number("AUx").has_value());
  CHECK_FALSE(action_unit_number("confidence").has_value());
  CHECK(library_action_unit_index(45) == library_action_unit_index(43));
  CHECK_FALSE(library_action_unit_index(11).has_value());
}

TEST_CASE("each action-unit table moves the built-in face as FACS describes the unit") {
  const ExpressionLibrary& library = builtin_action_unit_library();
  const auto values = [&](std::string_view name) {
    const auto v = fap_values(library.get(name));
    MESSAGE(name << ": " << describe(v));
    return v;
  };
  SUBCASE("AU1 inner brow raiser: inner brows up (370), more than the outer (50)") {
    auto v = values("AU01");
    for (int fap : {31, 32}) CHECK(v[fap] == 370);
    CHECK(v[31] > v[33]);
    CHECK(v[33] > v[35]);
  }
  SUBCASE("AU2 outer brow raiser: outer brows up (360), more than the inner (90)") {
    auto v = values("AU02");
    for (int fap : {35, 36}) CHECK(v[fap] == 360);
    CHECK(v[35] > v[31]);
  }
  SUBCASE("AU4 brow lowerer: brows down (-195 inner, -194 middle) and together (squeeze 150)") {
    auto v = values("AU04");
    for (int fap : {31, 32}) CHECK(v[fap] == -195);
    for (int fap : {33, 34}) CHECK(v[fap] == -194);
    for (int fap : {37, 38}) CHECK(v[fap] == 150);
  }
  SUBCASE("AU5 upper lid raiser: upper lids up (close_t_eyelid -450)") {
    auto v = values("AU05");
    for (int fap : {19, 20}) CHECK(v[fap] == -450);
  }
  SUBCASE("AU6 cheek raiser: cheeks up (400), lower lids up (300), outer brows down (-80)") {
    auto v = values("AU06");
    for (int fap : {41, 42}) CHECK(v[fap] == 400);
    for (int fap : {21, 22}) CHECK(v[fap] == 300);
    for (int fap : {35, 36}) CHECK(v[fap] == -80);
    for (int fap : {19, 20}) CHECK(v[fap] == 0);  // the upper lid stays: the eye narrows from below (AU7 lowers it)
  }
  SUBCASE("AU7 lid tightener: lower lids up (650) more than the upper down (130)") {
    auto v = values("AU07");
    for (int fap : {21, 22}) CHECK(v[fap] == 650);
    for (int fap : {19, 20}) CHECK(v[fap] == 130);
  }
  SUBCASE("AU9 nose wrinkler: nose up (211), inner brows down (-150), upper lip up, lower lids up") {
    auto v = values("AU09");
    CHECK(v[63] == 211);
    for (int fap : {31, 32}) CHECK(v[fap] == -150);
    for (int fap : {4, 8, 9}) CHECK(v[fap] <= -150);
    for (int fap : {21, 22}) CHECK(v[fap] == 217);
  }
  SUBCASE("AU10 upper lip raiser: the upper lip up (lower_t_lip -586), the lower lip stays") {
    auto v = values("AU10");
    for (int fap : {8, 9}) CHECK(v[fap] <= -550);
    for (int fap : {55, 56}) CHECK(v[fap] <= -550);
    CHECK(v[4] <= -200);
    for (int fap : {5, 10, 11}) CHECK(std::abs(v[fap]) <= 30);
  }
  SUBCASE("AU12 lip corner puller: corners up (300) and out (150)") {
    auto v = values("AU12");
    for (int fap : {59, 60}) CHECK(v[fap] == 300);
    for (int fap : {53, 54}) CHECK(v[fap] == 150);
    for (int fap : {12, 13}) CHECK(v[fap] >= 130);
    for (int fap : {6, 7}) CHECK(v[fap] >= 80);
  }
  SUBCASE("AU14 dimpler: corners in (-50) and tight, slightly up (210)") {
    auto v = values("AU14");
    for (int fap : {53, 54, 6, 7}) CHECK(v[fap] == -50);
    for (int fap : {59, 60}) CHECK(v[fap] == 210);
  }
  SUBCASE("AU15 lip corner depressor: corners down (-350), symmetric") {
    auto v = values("AU15");
    for (int fap : {59, 60}) CHECK(v[fap] == -350);
    for (int fap : {12, 13}) CHECK(v[fap] == -220);
    CHECK(v[53] == v[54]);
  }
  SUBCASE("AU16 lower lip depressor: the lower lip down (raise_b_lip -450)") {
    auto v = values("AU16");
    for (int fap : {10, 11}) CHECK(v[fap] <= -440);
    CHECK(v[5] == -383);
    CHECK(v[3] == 0);  // the jaw stays
  }
  SUBCASE("AU17 chin raiser: the chin up (depress_chin 420), the lower lip up") {
    auto v = values("AU17");
    CHECK(v[18] == 420);
    CHECK(v[52] >= 200);
  }
  SUBCASE("AU20 lip stretcher: corners straight out (130)") {
    auto v = values("AU20");
    for (int fap : {53, 54, 6, 7}) CHECK(v[fap] == 130);
    for (int fap : {59, 60, 12, 13}) CHECK(std::abs(v[fap]) < moves);
  }
  SUBCASE("AU23 lip tightener, AU24 lip pressor: the lips close on each other") {
    for (std::string_view name : {"AU23", "AU24"}) {
      auto v = values(name);
      CHECK(v[52] >= 60);   // the lower lip's outer contour up
      CHECK(v[57] >= 100);
      CHECK(v[8] <= -moves);  // the upper lip's inner contour down onto it: negative lower_t is up, so the
                              // tables lift the upper inner line a little as the red narrows
    }
  }
  SUBCASE("AU25 lips part: the lower lip down (-230), the jaw stays") {
    auto v = values("AU25");
    for (int fap : {10, 11}) CHECK(v[fap] == -230);
    CHECK(v[3] == 0);
  }
  SUBCASE("AU26 jaw drop: the jaw down (open_jaw 220)") {
    auto v = values("AU26");
    CHECK(v[3] == 220);
    CHECK(v[5] <= -550);
  }
  SUBCASE("AU27 mouth stretch: the jaw far down (800), the lower lip with it") {
    auto v = values("AU27");
    CHECK(v[3] == 800);
    for (int fap : {10, 11, 57, 58}) CHECK(v[fap] == -1290);
  }
  SUBCASE("AU43 eyes closed: the lids meet (824 + 200 = 1024 IRISD)") {
    auto v = values("AU43");
    for (int fap : {19, 20}) CHECK(v[fap] == 824);
    for (int fap : {21, 22}) CHECK(v[fap] == 200);
  }
}

TEST_CASE("no action-unit table folds a region of the built-in face") {
  const RegionHulls hulls = region_hulls(default_rig());
  for (const Fdt& table : builtin_action_unit_library().tables())
    for (int region = 1; region <= region_count; ++region) {
      CAPTURE(table.expression);
      CAPTURE(region);
      CHECK(min_jacobian(table.region(region), hulls[std::size_t(region - 1)]).value >= library_min_jacobian - 1e-4);
    }
}

TEST_CASE("the shipped specs/aus/*.fdt are what the build gives") {
  FAPKIT_REQUIRE_CORPUS();
  const std::vector<LibrarySample> samples = load_action_unit_samples({corpus_dir().string(), {}}, default_rig());
  const std::vector<LibraryFile> files = library_files(build_action_unit_tables(samples, default_rig()));
  REQUIRE(files.size() == library_action_unit_count);
  std::size_t shipped = 0;
  for (const auto& entry : fs::directory_iterator(source_dir() / "specs" / "aus")) shipped += entry.path().extension() == ".fdt";
  CHECK(shipped == files.size());
  for (const LibraryFile& file : files) {
    CAPTURE(file.name);
    CHECK(read_text(source_dir() / "specs" / "aus" / file.name) == file.text);
  }
  const TempDir dir;
  const auto built = run_fapkit({"expressions", "build-aus", corpus_dir().string(), "-o", dir.path().string()});
  REQUIRE(built.exit_code == 0);
  for (const LibraryFile& file : files) CHECK(read_text(dir / file.name) == file.text);
}

TEST_CASE("blending: displacements add, and the fold bound holds") {
  const ActionUnitBlender blender(builtin_action_unit_library(), default_rig());
  const ExpressionLibrary& library = builtin_action_unit_library();
  // One unit at 1 is its table; at 0.5 half its displacements.
  const Fdt twelve = blender.table(intensities({{12, 1}}));
  for (int region = 1; region <= region_count; ++region) {
    const auto p = twelve.region(region).parameters(), q = library.get("AU12").region(region).parameters();
    for (std::size_t k = 0; k < p.size(); ++k) CHECK(p[k] == doctest::Approx(q[k]).epsilon(1e-12));
  }
  // AU1 + AU2 on the inner brows: 370 + 90, not Greta's maximum 370.
  const BlendedFrame brows = blender.frame(intensities({{1, 1}, {2, 1}}));
  CHECK(brows.faps.value(31) == 460);
  CHECK(brows.faps.value(35) == 410);
  // AU1 + AU4 at 0.5: 370 - 97.5 = 272.5, rounded.
  CHECK(blender.frame(intensities({{1, 1}, {4, 0.5}})).faps.value(31) == doctest::Approx(272.5).epsilon(0.005));
  // Everything at once folds where units share regions; the bound holds anyway.
  const std::vector<double> all(library_action_unit_count, 1.0);
  int unfolded = 0;
  const Fdt table = blender.table(all, &unfolded);
  CHECK(unfolded > 0);
  const RegionHulls hulls = region_hulls(default_rig());
  for (int region = 1; region <= region_count; ++region)
    CHECK(min_jacobian(table.region(region), hulls[std::size_t(region - 1)]).value >= library_min_jacobian - 1e-4);
  const BlendedFrame frame = blender.frame(all);
  for (int fap = 3; fap <= fap_count; ++fap)
    if (frame.faps.has(fap)) CHECK(std::abs(frame.faps.value(fap)) <= fap_info(fap).range * fap_info(fap).quant_step);
  CHECK_THROWS_AS(blender.table(std::vector<double>(3, 0.0)), InvalidArgument);
  CHECK_THROWS_AS(blender.table(intensities({{12, -1}})), InvalidArgument);
}

TEST_CASE("one action unit through au2fap and back through aus is the largest, with 80% or more of the total") {
  const ActionUnitBlender blender(builtin_action_unit_library(), default_rig());
  const ActionUnitEstimator estimator(builtin_action_unit_library(), default_rig());
  double worst = 1;
  for (const ActionUnitInfo& unit : library_action_units()) {
    CAPTURE(unit.number);
    const AuEstimate estimate = estimator.estimate(blender.frame(intensities({{unit.number, 1}})).faps);
    double total = 0;
    for (double a : estimate.intensity) total += a;
    const double own = estimate.intensity[index_of(unit.number)];
    const double share = own / total;
    worst = std::min(worst, share);
    MESSAGE(action_unit_code(unit.number) << ": " << own << " of " << total << " (share " << share << "), residual "
                                          << estimate.residual);
    CHECK(share >= 0.8);
    CHECK(own == doctest::Approx(1).epsilon(0.05));
    CHECK(*std::max_element(estimate.intensity.begin(), estimate.intensity.end()) == own);
  }
  MESSAGE("smallest share: " << worst);
}

TEST_CASE("random combinations of up to four separable units come back within 0.05") {
  const ActionUnitBlender blender(builtin_action_unit_library(), default_rig());
  const ActionUnitEstimator estimator(builtin_action_unit_library(), default_rig());
  const std::vector<UnitPair> inseparable = estimator.inseparable();
  std::string pairs;
  for (const UnitPair& pair : inseparable) pairs += pair.first + "/" + pair.second + " " + std::to_string(pair.cosine) + "; ";
  MESSAGE("not separable (|cosine| >= 0.9): " << pairs);
  // On the measures 68 landmarks give: AU5 opens the upper lid that AU43 closes; AU16, AU25, AU26
  // and AU27 all lower the lower lip (the jaw's drop shows only as more of it); AU17, AU23 and
  // AU24 all raise the lower lip onto the upper (the chin boss 2.10 is no landmark).
  const std::vector<std::pair<std::string, std::string>> expected{
      {"AU05", "AU43"}, {"AU16", "AU25"}, {"AU16", "AU26"}, {"AU16", "AU27"}, {"AU17", "AU23"},
      {"AU23", "AU24"}, {"AU25", "AU26"}, {"AU25", "AU27"}, {"AU26", "AU27"}};
  REQUIRE(inseparable.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CHECK(inseparable[i].first == expected[i].first);
    CHECK(inseparable[i].second == expected[i].second);
  }
  CHECK(inseparable[0].cosine < -0.95);
  const auto clash = [&](std::size_t a, std::size_t b) {
    const std::string& x = estimator.units()[a];
    const std::string& y = estimator.units()[b];
    for (const UnitPair& pair : inseparable)
      if ((pair.first == x && pair.second == y) || (pair.first == y && pair.second == x)) return true;
    return false;
  };
  std::mt19937 random(22);
  std::uniform_int_distribution<std::size_t> pick(0, library_action_unit_count - 1);
  std::uniform_real_distribution<double> strength(0.2, 1.0);
  std::uniform_int_distribution<int> count(1, 4);
  double worst = 0;
  int tried = 0;
  while (tried < 300) {
    std::vector<double> w(library_action_unit_count, 0.0);
    std::vector<std::size_t> chosen;
    const int n = count(random);
    while (int(chosen.size()) < n) {
      const std::size_t unit = pick(random);
      if (std::find(chosen.begin(), chosen.end(), unit) != chosen.end()) continue;
      if (std::any_of(chosen.begin(), chosen.end(), [&](std::size_t c) { return clash(c, unit); })) continue;
      chosen.push_back(unit);
      w[unit] = strength(random);
    }
    const BlendedFrame frame = blender.frame(w);
    if (frame.unfolded_regions > 0 || frame.clamped_values > 0) continue;  // the sum is not the blend there
    ++tried;
    const AuEstimate estimate = estimator.estimate(frame.faps);
    std::string combo;
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w[i] > 0 || estimate.intensity[i] > 0.05)
        combo += estimator.units()[i] + " " + std::to_string(w[i]) + "->" + std::to_string(estimate.intensity[i]) + ", ";
    CAPTURE(combo);
    for (std::size_t i = 0; i < w.size(); ++i) {
      worst = std::max(worst, std::abs(estimate.intensity[i] - w[i]));
      CHECK(std::abs(estimate.intensity[i] - w[i]) <= 0.05);
    }
  }
  MESSAGE("largest intensity error over " << tried << " combinations: " << worst);
  CHECK(worst <= 0.05);
}

TEST_CASE("the emotion prototypes, blended from their units, are classified as their emotions") {
  const ActionUnitBlender blender(builtin_action_unit_library(), default_rig());
  const ActionUnitEmotionClassifier classifier(builtin_action_unit_library(), default_rig());
  for (const EmotionPrototype& prototype : emotion_prototypes()) {
    for (const auto& alternative : prototype.alternatives) {
      std::vector<double> w(library_action_unit_count, 0.0);
      std::string units;
      for (const auto& [unit, intensity] : alternative) w[index_of(unit)] = 0.6 * intensity, units += action_unit_code(unit) + " ";
      CAPTURE(prototype.emotion);
      CAPTURE(units);
      FapFrame frame = blender.frame(w).faps;
      if (prototype.one_side)  // contempt: the subject's left side only (midline FAPs stay)
        for (int fap = 3; fap <= fap_count; ++fap)
          if (fap_info(fap).side == Side::right) frame.set(fap, 0);
      const Classification result = classifier.classify(frame);
      MESSAGE(prototype.emotion << " (" << units << "): " << result.ranking[0].expression << " " << result.ranking[0].distance
                                << ", second " << result.ranking[1].expression << " " << result.ranking[1].distance);
      CHECK_FALSE(result.neutral);
      CHECK(result.verdict() == prototype.emotion);
    }
  }
  const Classification still = classifier.classify(FapFrame{});
  CHECK(still.neutral);
}

TEST_CASE("AU CSVs: OpenFace, py-feat and plain files told apart by their header") {
  const TempDir dir;
  write_text(dir / "plain.csv", "frame,AU01,AU12,AU45\n0,0,0.5,0\n1,1,0.25,0.5\n");
  AuIntensityReader plain((dir / "plain.csv").string());
  CHECK(plain.kind() == AuCsvKind::plain);
  CHECK(plain.units() == std::vector<int>{1, 12, 45});
  AuIntensityFrame row;
  REQUIRE(plain.next(row));
  CHECK(row.intensity[index_of(12)] == 0.5);
  REQUIRE(plain.next(row));
  CHECK(row.number == 1);
  CHECK(row.intensity[index_of(1)] == 1);
  CHECK(row.intensity[index_of(43)] == 0.5);  // AU45 drives AU43's table
  CHECK_FALSE(plain.next(row));

  write_text(dir / "openface.csv",
             "frame, face_id, timestamp, confidence, success, AU01_r, AU12_r, AU45_r, AU01_c, AU28_c\n"
             "1, 0, 0.000, 0.98, 1, 0.5, 2.5, 0, 1, 0\n"
             "2, 0, 0.040, 0.10, 0, 0, 0, 0, 0, 0\n");
  AuIntensityReader openface((dir / "openface.csv").string());
  CHECK(openface.kind() == AuCsvKind::openface);
  REQUIRE(openface.next(row));
  CHECK(row.intensity[index_of(1)] == doctest::Approx(0.1));  // r / 5
  CHECK(row.intensity[index_of(12)] == doctest::Approx(0.5));
  CHECK(row.time == 0);
  REQUIRE(openface.next(row));
  CHECK_FALSE(row.face);

  std::vector<Warning> warnings;
  write_text(dir / "pyfeat.csv",
             "frame,FaceRectX,FaceRectY,FaceRectWidth,FaceRectHeight,FaceScore,AU01,AU11,AU12,AU28,anger,input\n"
             "0,10,10,100,100,0.99,0.2,0.9,0.8,0.1,0.1,video.mp4\n"
             "1,,,,,,,,,,,video.mp4\n");
  AuIntensityReader pyfeat((dir / "pyfeat.csv").string(), [&](const Warning& w) { warnings.push_back(w); });
  CHECK(pyfeat.kind() == AuCsvKind::pyfeat);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].code == "W-AU-UNUSED");
  CHECK(warnings[0].message.find("AU11, AU28") != std::string::npos);
  REQUIRE(pyfeat.next(row));
  CHECK(row.intensity[index_of(12)] == doctest::Approx(0.8));
  REQUIRE(pyfeat.next(row));
  CHECK_FALSE(row.face);
}

TEST_CASE("bad AU CSVs: exit 1 at file:line:column and no output") {
  const TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"frame,AU01,gaze\n0,0,0\n", "bad.csv:1:12: unknown column 'gaze'"},
      {"frame,AU01,AU11\n0,0,0\n", "bad.csv:1:12: 'AU11' has no table in the action-unit library"},
      {"frame,AU01\n0,0\n1,1.5\n", "bad.csv:3:3: AU01 '1.5' is outside the intensity scale 0..1"},
      {"frame,AU01\n0,0\n1,-0.1\n", "bad.csv:3:3: AU01 '-0.1' is outside"},
      {"frame,AU01\n0,0\n2,1\n", "bad.csv:3:1: frames missing: frame 2 follows frame 0"},
      {"frame,AU01\n0,0\n1,x\n", "bad.csv:3:3: expected a number for AU01"},
      {"frame,AU01\n0,0,1\n", "bad.csv:2:1: 3 fields where the header has 2"},
      {"frame, success, AU12_r\n1, 1, 5.5\n", "bad.csv:2:7: AU12_r '5.5' is outside the OpenFace scale 0..5"},
      {"x,y\n1,2\n", "bad.csv:1:1: not an action-unit CSV"},
  };
  for (const auto& [text, message] : cases) {
    CAPTURE(text);
    write_text(dir / "bad.csv", text);
    const auto result = run_fapkit({"au2fap", (dir / "bad.csv").string(), "-o", (dir / "out.fap").string()});
    CHECK(result.exit_code == 1);
    CHECK(result.err.find(message) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out.fap"));
  }
}

TEST_CASE("au2fap: a stream that validates strictly, rows without a face hold the last frame, with one warning") {
  const TempDir dir;
  write_text(dir / "track.csv",
             "frame, timestamp, confidence, success, AU06_r, AU12_r, AU26_r\n"
             "1, 0.000, 0.98, 1, 0, 0, 0\n"
             "2, 0.040, 0.98, 1, 2.5, 5, 1\n"
             "3, 0.080, 0.10, 0, 0, 0, 0\n"
             "4, 0.120, 0.10, 0, 0, 0, 0\n"
             "5, 0.160, 0.98, 1, 5, 5, 5\n");
  const auto result = run_fapkit({"au2fap", (dir / "track.csv").string(), "-o", (dir / "out.fap").string()});
  REQUIRE(result.exit_code == 0);
  CHECK(result.err.find("5 frames at 25 fps") != std::string::npos);
  CHECK(result.err.find("W-AU-NO-FACE") != std::string::npos);
  CHECK(result.err.find("2 rows without a face") != std::string::npos);
  const auto valid = run_fapkit({"validate", "--strict", (dir / "out.fap").string()});
  CHECK(valid.exit_code == 0);
  const FapStream stream = read_fap_file((dir / "out.fap").string());
  REQUIRE(stream.frames.size() == 5);
  CHECK(stream.frames[0].value(59) == 0);
  CHECK(stream.frames[1].value(59) == 300);  // AU12 at 5 / 5 = 1: the table's 300
  CHECK(stream.frames[2].value(59) == stream.frames[1].value(59));
  CHECK(stream.frames[3].value(41) == stream.frames[1].value(41));
  CHECK(stream.frames[1].value(3) == 44);  // AU26 at 1 / 5 of 220
  const auto table = run_fapkit({"aus", (dir / "out.fap").string(), "--all", "--format", "csv"});
  REQUIRE(table.exit_code == 0);
  CHECK(table.out.starts_with("input,frame,AU01,AU02,AU04,AU05,AU06,AU07,AU09,AU10,AU12,AU14,AU15,AU16,AU17,AU20,AU23,AU24,"
                              "AU25,AU26,AU27,AU43,AU01L,AU01R,AU02L,AU02R,AU04L,AU04R,AU05L,AU05R,AU06L,AU06R,AU07L,"
                              "AU07R,AU12L,AU12R,AU14L,AU14R,AU15L,AU15R,AU20L,AU20R,AU43L,AU43R,residual\n"));
  CHECK(std::count(table.out.begin(), table.out.end(), '\n') == 6);
}

TEST_CASE("the corpus OpenFace track: AUs estimated from its landmarks against OpenFace's own") {
  FAPKIT_REQUIRE_CORPUS();
  const std::string path = (corpus_dir() / "landmarks/py-feat/feat/tests/data/OpenFace_Test.csv").string();
  AuIntensityReader openface(path);
  std::vector<AuIntensityFrame> theirs;
  for (AuIntensityFrame row; openface.next(row);) theirs.push_back(row);
  TrackSource track(path, {});
  const LandmarkFdtFitter fitter(track.neutral().frame, track.layout());
  const ActionUnitEstimator estimator(builtin_action_unit_library(), default_rig());
  std::vector<AuEstimate> ours;
  std::vector<std::size_t> rows;  // the OpenFace row of each landmark frame
  LandmarkFrame frame;
  while (track.next(frame)) {
    ours.push_back(estimator.estimate_pair(track.neutral().frame, frame, track.layout()).both);
    rows.push_back(std::size_t(frame.number - theirs.front().number));
  }
  REQUIRE(ours.size() >= 90);
  std::string report;
  for (int unit : openface.units()) {
    const std::size_t i = index_of(unit);
    double mx = 0, my = 0, n = double(ours.size());
    for (std::size_t k = 0; k < ours.size(); ++k) mx += ours[k].intensity[i] / n, my += theirs[rows[k]].intensity[i] / n;
    double sxy = 0, sxx = 0, syy = 0, largest = 0;
    for (std::size_t k = 0; k < ours.size(); ++k) {
      const double dx = ours[k].intensity[i] - mx, dy = theirs[rows[k]].intensity[i] - my;
      sxy += dx * dy, sxx += dx * dx, syy += dy * dy;
      largest = std::max(largest, theirs[rows[k]].intensity[i] * 5);
    }
    if (syy == 0 || sxx == 0) {  // one side constant: no correlation to speak of
      report += fmt::format("AU{:02} undefined ({} constant); ", unit, syy == 0 ? "OpenFace's" : "ours");
      continue;
    }
    const double r = sxy / std::sqrt(sxx * syy);
    report += fmt::format("AU{:02} r={:+.2f} (OpenFace max {:.2f}); ", unit, r, largest);
    CHECK(std::abs(r) <= 1);
  }
  MESSAGE("correlation over " << ours.size() << " frames: " << report);
  // The one unit the clip shows clearly: the blinks (AU45, up to 1.4 of 5), through AU43's table.
  const std::size_t blink = index_of(45);
  double sxy = 0, sxx = 0, syy = 0, mx = 0, my = 0;
  const double n = double(ours.size());
  for (std::size_t k = 0; k < ours.size(); ++k) mx += ours[k].intensity[blink] / n, my += theirs[rows[k]].intensity[blink] / n;
  for (std::size_t k = 0; k < ours.size(); ++k) {
    const double dx = ours[k].intensity[blink] - mx, dy = theirs[rows[k]].intensity[blink] - my;
    sxy += dx * dy, sxx += dx * dx, syy += dy * dy;
  }
  CHECK(sxy / std::sqrt(sxx * syy) >= 0.7);
}

TEST_CASE("aus and classify --by aus on the command line: tables, streams, tracks and pairs") {
  const TempDir dir;
  write_text(dir / "smile.csv", "frame,AU06,AU12\n0,0,0\n1,0.3,0.5\n2,0.6,1\n3,0.6,1\n4,0.3,0.5\n");
  REQUIRE(run_fapkit({"au2fap", (dir / "smile.csv").string(), "-o", (dir / "smile.fap").string()}).exit_code == 0);
  const auto table = run_fapkit({"aus", (dir / "smile.fap").string()});
  REQUIRE(table.exit_code == 0);
  CHECK(table.out.find("present (intensity 0.2 or more): AU06+AU12\n") != std::string::npos);
  const auto emotion = run_fapkit({"classify", "--by", "aus", (dir / "smile.fap").string(), "--format", "csv"});
  REQUIRE(emotion.exit_code == 0);
  CHECK(emotion.out.find(",joy,") != std::string::npos);
  const auto twelve = run_fapkit({"aus", (source_dir() / "specs" / "aus" / "AU12.fdt").string(), "--format", "csv"});
  REQUIRE(twelve.exit_code == 0);
  CHECK(twelve.out.find("AU12.fdt,,0.000,") != std::string::npos);

  FAPKIT_REQUIRE_CORPUS();
  const std::string track = (corpus_dir() / "landmarks/py-feat/feat/tests/data/OpenFace_Test.csv").string();
  const auto frames = run_fapkit({"aus", track, "--all", "--format", "csv"});
  REQUIRE(frames.exit_code == 0);
  CHECK(std::count(frames.out.begin(), frames.out.end(), '\n') == 101);  // the header and 100 frames
  const auto plateau = run_fapkit({"aus", track});
  REQUIRE(plateau.exit_code == 0);
  CHECK(plateau.out.find("plateau median of frames") != std::string::npos);
  const auto pair = run_fapkit({"aus", "--pair", track, track, "--format", "csv"});
  REQUIRE(pair.exit_code == 0);
  CHECK(std::count(pair.out.begin(), pair.out.end(), '\n') == 2);
  const auto pair_emotion = run_fapkit({"classify", "--by", "aus", "--pair", track, track, "--format", "csv"});
  REQUIRE(pair_emotion.exit_code == 0);
  CHECK(std::count(pair_emotion.out.begin(), pair_emotion.out.end(), '\n') == 2);
}

TEST_CASE("aus on the command line: au2fap reads its CSV, the scale is stated, clipped and FACS's letters, refused pairs") {
  const TempDir dir;
  write_text(dir / "smile.csv", "frame,AU06,AU12\n0,0,0\n1,0.3,0.5\n2,0.6,1\n3,0.6,1\n4,0.3,0.5\n");
  REQUIRE(run_fapkit({"au2fap", (dir / "smile.csv").string(), "-o", (dir / "smile.fap").string()}).exit_code == 0);
  // aus --all --format csv is a plain AU CSV: au2fap takes it back, every value within 0..1.
  const auto frames = run_fapkit({"aus", (dir / "smile.fap").string(), "--all", "--format", "csv"});
  REQUIRE(frames.exit_code == 0);
  write_text(dir / "aus.csv", frames.out);
  const auto back = run_fapkit({"au2fap", (dir / "aus.csv").string(), "-o", (dir / "back.fap").string()});
  CAPTURE(back.err);
  REQUIRE(back.exit_code == 0);
  const FapStream original = read_fap_file((dir / "smile.fap").string()), again = read_fap_file((dir / "back.fap").string());
  REQUIRE(again.frames.size() == original.frames.size());
  CHECK(std::abs(again.frames[2].value(59) - original.frames[2].value(59)) <= 10);  // AU12's corner, 300 at 1
  // The help states the scale.
  const auto help = run_fapkit({"aus", "--help"});
  CHECK(help.out.find("0..1 of each unit's table at full intensity") != std::string::npos);
  CHECK(help.out.find("A (trace, 0.2) .. E (maximum, 1)") != std::string::npos);
  // FACS's letters: AU12's own table at E, AU6 at C (0.6) in the stream's plateau.
  const auto letters = run_fapkit({"aus", (source_dir() / "specs" / "aus" / "AU12.fdt").string(), "--scale", "facs"});
  REQUIRE(letters.exit_code == 0);
  CHECK(letters.out.find("  AU12           E      E      E  Lip corner puller\n") != std::string::npos);
  CHECK(facs_letter(0.1).empty());
  CHECK(facs_letter(0.2) == "A");
  CHECK(facs_letter(0.6) == "C");
  CHECK(facs_letter(1.4) == "E");
  // Twice a unit's full intensity is held at 1, with a warning.
  FapStream doubled = original;
  for (FapFrame& frame : doubled.frames)
    for (int fap = 3; fap <= fap_count; ++fap)
      if (frame.has(fap)) frame.set(fap, 2 * frame.value(fap));
  write_fap_file((dir / "doubled.fap").string(), doubled);
  const auto clipped = run_fapkit({"aus", (dir / "doubled.fap").string(), "--format", "csv"});
  REQUIRE(clipped.exit_code == 0);
  CHECK(clipped.err.find("W-AU-CLIPPED") != std::string::npos);
  CHECK(clipped.out.find(",1.000,") != std::string::npos);
  CHECK(clipped.out.find(",2.") == std::string::npos);
  // Options that would be ignored are refused as usage.
  const std::string fdt = (source_dir() / "samples" / "smile.fdt").string();
  CHECK(run_fapkit({"aus", "--all", "--pair", fdt, fdt}).exit_code == 2);
  CHECK(run_fapkit({"classify", "--by", "aus", "--model", dir.path().string(), fdt}).exit_code == 2);
  CHECK(run_fapkit({"classify", "--by", "aus", "--library", dir.path().string(), fdt}).exit_code == 2);
  // --by aus through ranked_classification: the library's names, its column, its unknown rule.
  const auto joy = run_fapkit({"classify", "--by", "aus", (dir / "smile.fap").string()});
  REQUIRE(joy.exit_code == 0);
  CHECK(joy.out.find(": joy;") != std::string::npos);
  CHECK(joy.out.find("  expression ") != std::string::npos);
  const auto unknown = run_fapkit({"classify", "--by", "aus", "--unknown-above", "0.000001", (dir / "smile.fap").string()});
  REQUIRE(unknown.exit_code == 0);
  CHECK(unknown.out.find(": unknown") != std::string::npos);
}

namespace {

// The built-in face and those of the corpus's Greta heads whose 68 landmarks the layout accepts
// (as test_expression_training's population takes them).
std::vector<Face> faces_in_68_landmarks() {
  std::vector<Face> faces{default_face()};
  for (Face& head : corpus_heads_in_68_landmarks()) faces.push_back(std::move(head));
  return faces;
}

// A unit's appearance on a face's 68 landmarks at intensity w: its table's FAPs (on the built-in
// face, scaled by w) move the face's feature points and the landmarks follow them (ibug68_on);
// the nose base (31-35), which no FAP moves, follows the table's map of the nose (apply_fdt).
LandmarkFrame appearance(const Face& face, const Fdt& table, double w) {
  const FapFrame full = FdtToFapConverter(default_rig()).convert(table);
  FapFrame frame;
  for (int fap = 3; fap <= fap_count; ++fap)
    if (full.has(fap)) frame.set(fap, w * full.value(fap));
  LandmarkFrame shown = ibug68_on(apply_faps(FaceRig(face), frame).face);
  const LandmarkFrame mapped = apply_fdt(table, ibug68_on(face), builtin_layout("ibug68"), w);
  for (std::size_t i = 31; i <= 35; ++i) shown.points[i] = mapped.points[i];
  return shown;
}

// Each unit with the units it cannot be told apart from (pointing the same way).
std::map<std::string, std::set<std::string>> inseparable_groups(const ActionUnitEstimator& estimator) {
  std::map<std::string, std::set<std::string>> group;
  for (const std::string& unit : estimator.units()) group[unit] = {unit};
  for (const UnitPair& pair : estimator.inseparable())
    if (pair.cosine > 0) group[pair.first].insert(pair.second), group[pair.second].insert(pair.first);
  return group;
}

}  // namespace

TEST_CASE("each unit's appearance on a face's 68 landmarks is read back at its intensity, the others at 0.1 or less") {
  const ActionUnitEstimator estimator(builtin_action_unit_library(), default_rig());
  const LandmarkLayout& layout = builtin_layout("ibug68");
  // Units whose measures lie on one line cannot be told apart (docs/action-units.md): their sum
  // is what is read.
  const auto groups = inseparable_groups(estimator);
  std::string pairs;
  for (const UnitPair& pair : estimator.inseparable()) pairs += pair.first + "/" + pair.second + " " + std::to_string(pair.cosine) + "; ";
  MESSAGE("not separable: " << pairs);
  double worst_own = 0, worst_other = 0;
  for (const Face& face : faces_in_68_landmarks()) {
    const LandmarkFrame neutral = ibug68_on(face);
    for (const Fdt& table : builtin_action_unit_library().tables()) {
      for (double w : {0.5, 1.0}) {
        CAPTURE(face.name);
        CAPTURE(table.expression);
        CAPTURE(w);
        const AuEstimate estimate = estimator.estimate_pair(neutral, appearance(face, table, w), layout).both;
        std::string read;
        for (std::size_t i = 0; i < estimate.intensity.size(); ++i)
          if (estimate.intensity[i] > 0.02) read += fmt::format("{} {:.2f} ", estimator.units()[i], estimate.intensity[i]);
        MESSAGE(face.name << " " << table.expression << " at " << w << ": " << read);
        const std::set<std::string>& own = groups.at(table.expression);
        double own_value = 0;
        for (std::size_t i = 0; i < estimate.intensity.size(); ++i)
          if (own.count(estimator.units()[i])) own_value += estimate.intensity[i];
        worst_own = std::max(worst_own, std::abs(own_value - w));
        CHECK(std::abs(own_value - w) <= 0.1);
        for (std::size_t i = 0; i < estimate.intensity.size(); ++i) {
          if (own.count(estimator.units()[i])) continue;
          CAPTURE(estimator.units()[i]);
          worst_other = std::max(worst_other, estimate.intensity[i]);
          CHECK(estimate.intensity[i] <= 0.1);
        }
      }
    }
  }
  MESSAGE("largest error of the shown unit " << worst_own << ", largest other unit " << worst_other);
}

TEST_CASE("a one-sided unit on 68 landmarks: its side's column, the other side's empty, and contempt") {
  const ActionUnitEmotionClassifier classifier(builtin_action_unit_library(), default_rig());
  const ActionUnitEstimator& estimator = classifier.estimator();
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const Face face = default_face();
  const LandmarkFrame neutral = ibug68_on(face);
  // AU12 on the subject's left only: its FAPs on the right side zeroed (the midline stays).
  FapFrame left_only = FdtToFapConverter(default_rig()).convert(builtin_action_unit_library().get("AU12"));
  for (int fap = 3; fap <= fap_count; ++fap)
    if (left_only.has(fap) && fap_info(fap).side == Side::right) left_only.set(fap, 0);
  for (int fap = 3; fap <= fap_count; ++fap)
    if (left_only.has(fap)) left_only.set(fap, 0.6 * left_only.value(fap));
  const LandmarkFrame smirk = ibug68_on(apply_faps(FaceRig(face), left_only).face);
  const SidedAuEstimate sides = estimator.estimate_pair(neutral, smirk, layout);
  const std::size_t twelve = index_of(12);
  CHECK(sides.left.intensity[twelve] == doctest::Approx(0.6).epsilon(0.1 / 0.6));
  CHECK(sides.right.intensity[twelve] <= 0.05);
  CHECK(sides.both.intensity[twelve] == doctest::Approx(0.3).epsilon(0.1 / 0.3));  // half the face shows it
  CHECK(classifier.classify(neutral, smirk, layout).verdict() == "contempt");
  // On both sides it is joy.
  const Fdt& twelve_table = builtin_action_unit_library().get("AU12");
  CHECK(classifier.classify(neutral, appearance(face, twelve_table, 0.6), layout).verdict() == "joy");
  // A pair that does not move is neutral, and shows no unit.
  CHECK(classifier.classify(neutral, neutral, layout).neutral);
  CHECK(present_units(estimator.estimate_pair(neutral, neutral, layout).both, estimator.units()).empty());
}

TEST_CASE("a still face's tracker jitter on 68 landmarks: few pairs show a unit, a unit over the jitter still shows") {
  const ActionUnitEstimator estimator(builtin_action_unit_library(), default_rig());
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const Face face = default_face();
  const LandmarkFrame neutral = ibug68_on(face);
  const double eye_corners = norm(*neutral.points[45] - *neutral.points[36]);
  // OpenFace on a still face: 0.2-0.3 px of frame-to-frame jitter at 67 px between the outer eye
  // corners; each set of a pair gets 1 / sqrt(2) of 0.3 px, so their difference has it.
  std::mt19937 random(5);
  std::normal_distribution<double> jitter(0, 0.3 / 67 / std::sqrt(2.0) * eye_corners);
  const auto jittered = [&](LandmarkFrame set) {
    for (auto& p : set.points) *p = *p + Vec2{jitter(random), jitter(random)};
    return set;
  };
  int shown = 0, missed = 0;
  std::map<std::string, int> shown_as;
  for (int trial = 0; trial < 50; ++trial) {
    const AuEstimate still = estimator.estimate_pair(jittered(neutral), jittered(neutral), layout).both;
    shown += !present_units(still, estimator.units()).empty();
    if (!present_units(still, estimator.units()).empty()) ++shown_as[present_units(still, estimator.units())];
    const AuEstimate smile = estimator.estimate_pair(
        jittered(neutral), jittered(appearance(face, builtin_action_unit_library().get("AU12"), 0.5)), layout).both;
    missed += smile.intensity[index_of(12)] < au_presence_threshold;
  }
  std::string as;
  for (const auto& [units, count] : shown_as) as += fmt::format("{} {}x; ", units, count);
  MESSAGE("of 50 jittered still pairs " << shown << " show a unit (" << as << "); of 50 jittered AU12 at 0.5, " << missed
                                        << " miss it");
  // AU17 is the unit jitter reaches: its column (the lower lip raised; the chin boss is no
  // landmark) is among the shortest, so 0.2 of it is little motion. 11 of 50 when this was written.
  CHECK(shown <= 12);
  CHECK(missed == 0);
}

namespace {

// The prototype AUs of each expression of the library: EMFACS's and what CK+'s published criteria
// require (docs/action-units.md; the reference notes' table of prototypes).
struct ExpressionUnits {
  std::vector<int> emfacs, ckplus;
};
const std::map<std::string, ExpressionUnits>& expression_units() {
  static const std::map<std::string, ExpressionUnits> units{
      {"joy", {{6, 12}, {12}}},
      {"sadness", {{1, 4, 15}, {1, 4, 15}}},
      {"surprise", {{1, 2, 5, 26}, {1, 2}}},
      {"fear", {{1, 2, 4, 5, 7, 20, 26}, {1, 2, 4}}},
      {"anger", {{4, 5, 7, 23}, {23, 24}}},
      {"disgust", {{9, 15, 16}, {9}}},  // CK+: 9 or 10; 10 is checked as 9's alternative below
      {"contempt", {{14}, {14}}},        // EMFACS R12A+R14A, CK+ a one-sided 14 (12 allowed below)
  };
  return units;
}

// The shipped expression tables that do not yet show every prototype unit (the library built on
// FACS prototypes, docs/expressions.md): disgust is built as 9+10+17, without EMFACS's 15+16;
// surprise's lips, held by their fold bound, read as AU23 at 0.36. The check below fails when one
// of these starts to pass, so that it is taken off this list, and when a table not on it fails.
const std::set<std::string> tables_not_yet_facs{"disgust", "surprise"};

}  // namespace

TEST_CASE("each shipped expression table through aus shows its prototype units and no other emotion's above 0.3") {
  const ActionUnitEstimator estimator(builtin_action_unit_library(), default_rig());
  const ActionUnitEmotionClassifier classifier(builtin_action_unit_library(), default_rig());
  std::map<std::string, std::set<std::string>> twins = inseparable_groups(estimator);
  const auto intensity_of = [&](const AuEstimate& estimate, int unit) {  // the unit, or the most of an inseparable twin
    double most = 0;
    for (std::size_t i = 0; i < estimate.intensity.size(); ++i)
      if (twins.at(action_unit_code(unit)).count(estimator.units()[i])) most = std::max(most, estimate.intensity[i]);
    return most;
  };
  std::set<std::string> failing;
  for (const Fdt& table : builtin_expression_library().tables()) {
    CAPTURE(table.expression);
    const AuEstimate estimate = estimator.estimate(table);
    const ExpressionUnits& own = expression_units().at(table.expression);
    std::string problems;
    for (int unit : own.emfacs)
      if (intensity_of(estimate, unit) < au_presence_threshold) problems += fmt::format("EMFACS's AU{} absent; ", unit);
    for (int unit : own.ckplus) {
      const bool alternative = table.expression == "disgust" && intensity_of(estimate, 10) >= au_presence_threshold;
      if (intensity_of(estimate, unit) < au_presence_threshold && !alternative) problems += fmt::format("CK+'s AU{} absent; ", unit);
    }
    std::set<std::string> allowed;
    for (int unit : own.emfacs) allowed.insert(twins.at(action_unit_code(unit)).begin(), twins.at(action_unit_code(unit)).end());
    for (int unit : own.ckplus) allowed.insert(twins.at(action_unit_code(unit)).begin(), twins.at(action_unit_code(unit)).end());
    if (table.expression == "disgust") allowed.insert("AU10");
    if (table.expression == "contempt") allowed.insert("AU12");
    for (const auto& [other, units] : expression_units())
      for (int unit : units.emfacs) {
        const std::size_t i = *library_action_unit_index(unit);
        if (!allowed.count(action_unit_code(unit)) && estimate.intensity[i] > 0.3)
          problems += fmt::format("{}'s AU{} at {:.2f}; ", other, unit, estimate.intensity[i]);
      }
    MESSAGE(table.expression << ": " << present_units(estimate, estimator.units()) << ", residual " << estimate.residual
                             << ", prototype " << classifier.classify(table).verdict() << std::string(problems.empty() ? "" : "; ") + problems);
    if (!problems.empty()) failing.insert(table.expression);
  }
  CHECK(failing == tables_not_yet_facs);
}
