// The expression library: what it ships, what each table does to the built-in face, and that
// the shipped files are what the build gives.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "landmark_faces.hpp"
#include "tools/library_build.hpp"
#include "fapkit/model/fold.hpp"
#include "support.hpp"
#include "table_faps.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// A FAP moves in a direction when its value is at least this far from 0 (FAPU units; the
// largest values of the tables are 200-600).
constexpr long moves = 15;

}  // namespace

TEST_CASE("the built-in library holds the six basic expressions and contempt with their provenance") {
  const ExpressionLibrary& library = builtin_expression_library();
  REQUIRE(library.tables().size() == 7);
  CHECK(library.names() == "anger, contempt, disgust, fear, joy, sadness, surprise");
  for (const Fdt& table : library.tables()) {
    CAPTURE(table.expression);
    CHECK(table.points == FittedPoints::fap);  // every table has FAP-fitted sources
    CHECK(table.subjects == static_cast<int>(table.sources.size()));
    CHECK(table.std_dev.has_value() == (table.sources.size() > 1));  // no std from one source
    CHECK_FALSE(table.licence.empty());
    // Every table has its FACS prototype among its sources, and says how far each lies from it.
    CHECK(std::any_of(table.sources.begin(), table.sources.end(), [](const FdtSource& s) { return s.kind == "prototype"; }));
    for (const FdtSource& source : table.sources) {
      CHECK_FALSE(source.licence.empty());
      CHECK_FALSE(source.origin.empty());
      CHECK(source.id.find("/work/") == std::string::npos);  // no machine paths
      REQUIRE(source.distance.has_value());
      CHECK(*source.distance >= 0);
      CHECK(*source.distance <= 1);  // 1: a source FACS overrode nearly everywhere (Greta's disgust, without AU9)
    }
  }
  CHECK(library.get("joy").sources.size() == 4);
  CHECK(library.get("joy").sources.front().id == "samples/smile.fdt");
  CHECK(library.get("sadness").sources.size() == 2);
  CHECK(library.get("surprise").sources.size() == 2);
  CHECK(library.get("contempt").sources.size() == 1);
  CHECK_THROWS_WITH_AS(library.get("pride"), doctest::Contains("no expression \"pride\" in the library (it has anger,"),
                       InvalidArgument);
  // MPEG-4 numbering of FAP 2.
  CHECK(mpeg4_expressions[1] == "joy");
  CHECK(mpeg4_expressions[6] == "surprise");
}

TEST_CASE("each library table gives the built-in face its expression's FACS signature") {
  const ExpressionLibrary& library = builtin_expression_library();
  const auto values = [&](std::string_view name) {
    auto v = fap_values(library.get(name));
    MESSAGE(name << ": " << describe(v));
    return v;
  };
  SUBCASE("joy: lip corners up and out (AU12), cheeks up (AU6)") {
    auto v = values("joy");
    for (int fap : {12, 13, 59, 60}) CHECK(v[fap] >= moves);   // raise corner lips
    for (int fap : {6, 7, 53, 54}) CHECK(v[fap] >= moves);     // stretch corner lips: outward
    for (int fap : {41, 42}) CHECK(v[fap] >= moves);           // lift cheeks
  }
  SUBCASE("sadness: inner brows up (AU1) and together (AU4), lip corners down (AU15)") {
    auto v = values("sadness");
    for (int fap : {31, 32}) CHECK(v[fap] >= moves);           // raise inner eyebrows
    CHECK(v[31] > v[35]);                                      // more than the outer brows
    for (int fap : {37, 38}) CHECK(v[fap] >= moves);           // squeeze: toward each other
    for (int fap : {12, 13, 59, 60}) CHECK(v[fap] <= -moves);  // corners down
  }
  SUBCASE("anger: brows down (AU4) and together, lids tightened (AU7), lips pressed (AU23/24)") {
    auto v = values("anger");
    for (int fap : {31, 32, 33, 34}) CHECK(v[fap] <= -moves);  // lower the brows
    for (int fap : {37, 38}) CHECK(v[fap] >= moves);           // squeeze: toward each other
    for (int fap : {21, 22}) CHECK(v[fap] >= moves);           // lower lids up
    CHECK(v[3] < moves);                                       // no jaw drop (the streams' speech track is out)
  }
  SUBCASE("fear: brows up (AU1 + AU2) and together (AU4), lips stretched (AU20), jaw less than surprise's") {
    auto v = values("fear");
    for (int fap : {31, 32, 33, 34, 35, 36}) CHECK(v[fap] >= moves);
    for (int fap : {37, 38}) CHECK(v[fap] >= moves);
    for (int fap : {6, 7, 53, 54}) CHECK(v[fap] >= moves);
    auto surprise = values("surprise");
    CHECK(v[3] < surprise[3]);
    CHECK(v[31] < surprise[31]);  // AU4 holds the inner brows down against AU1
  }
  SUBCASE("disgust: nose wrinkled (AU9), upper lip up (AU10)") {
    auto v = values("disgust");
    for (int fap : {4, 8, 9, 51, 55, 56}) CHECK(v[fap] <= -moves);  // "lower" the top lip by a negative value: up
    CHECK(v[63] >= moves);                                          // raise the nose
    for (int fap : {31, 32}) CHECK(v[fap] <= -moves);               // AU9 pulls the inner brows down
  }
  SUBCASE("surprise: brows up (AU1 + AU2) and not together (no AU4), jaw down (AU26), upper lids open (AU5)") {
    auto v = values("surprise");
    for (int fap : {31, 32, 33, 34, 35, 36}) CHECK(v[fap] >= moves);
    for (int fap : {37, 38}) CHECK(std::abs(v[fap]) < moves);
    CHECK(v[3] >= moves);                                     // open jaw
    for (int fap : {19, 20}) CHECK(v[fap] <= -moves);        // close upper lids by a negative value: open
  }
  SUBCASE("contempt: one lip corner tightened and drawn in (R14), a little up (R12); the other still") {
    auto v = values("contempt");
    CHECK(v[60] >= moves);              // the right corner up
    CHECK(v[7] < 0);                    // the right corner in, not out
    CHECK(v[54] <= 0);
    for (int fap : {6, 12, 53, 59}) CHECK(std::abs(v[fap]) < moves);  // the left corner still
  }
}

TEST_CASE("each library table shows its FACS cues on the 68 points a tracker sees") {
  // The cues of the reference table of what 68 landmarks see of each action unit, on the built-in
  // face's landmarks, in its pupil frame (+y up; the subject's right at -x): each table applied at
  // intensity 1 as classify --pair applies it.
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  const PupilFrame frame = landmark_pupil_frame(neutral, layout);
  const auto at = [&](const LandmarkFrame& set, std::size_t i) { return frame.forward(*set.points[i]); };
  struct Cues {
    double inner_brows, outer_brows, brow_gap, lids, mouth_width, chin, corners, upper_lip, nose_base;  // rises, gaps
  };
  const auto cues = [&](std::string_view name) {
    const LandmarkFrame e = apply_fdt(builtin_expression_library().get(name), neutral, layout);
    const auto rise = [&](std::initializer_list<std::size_t> points) {
      double sum = 0;
      for (std::size_t i : points) sum += at(e, i).y - at(neutral, i).y;
      return sum / double(points.size());
    };
    const auto gap = [&](const LandmarkFrame& set, std::size_t a, std::size_t b) { return norm(at(set, a) - at(set, b)); };
    Cues c{rise({21, 22}) - rise({39, 42}),
           rise({17, 26}) - rise({36, 45}),
           gap(e, 21, 22) - gap(neutral, 21, 22),
           gap(e, 37, 41) + gap(e, 44, 46) - gap(neutral, 37, 41) - gap(neutral, 44, 46),
           gap(e, 48, 54) - gap(neutral, 48, 54),
           rise({8}),
           rise({48, 54}) - rise({51, 57}) / 2,
           rise({50, 51, 52}),
           rise({31, 32, 33, 34, 35})};
    MESSAGE(name << ": inner brows " << c.inner_brows << ", outer brows " << c.outer_brows << ", brow gap " << c.brow_gap
                 << ", lids " << c.lids << ", mouth width " << c.mouth_width << ", chin " << c.chin << ", corners "
                 << c.corners << ", upper lip " << c.upper_lip << ", nose base " << c.nose_base);
    return c;
  };
  constexpr double seen = 0.01;  // normalised units (0.3 mm on the built-in face): a tracker's motion, not rounding
  const Cues joy = cues("joy"), sadness = cues("sadness"), anger = cues("anger"), fear = cues("fear"),
             disgust = cues("disgust"), surprise = cues("surprise");
  CHECK(joy.corners > seen);          // AU12
  CHECK(joy.mouth_width > seen);
  CHECK(sadness.inner_brows > seen);  // AU1
  CHECK(sadness.brow_gap < -seen);    // AU4
  CHECK(sadness.corners < -seen);     // AU15
  CHECK(anger.inner_brows < -seen);   // AU4
  CHECK(anger.brow_gap < -seen);
  CHECK(fear.inner_brows > seen);     // AU1 + AU2 + AU4
  CHECK(fear.outer_brows > seen);
  CHECK(fear.brow_gap < -seen);
  CHECK(fear.mouth_width > seen);     // AU20
  CHECK(surprise.inner_brows > seen); // AU1 + AU2
  CHECK(surprise.outer_brows > seen);
  CHECK(surprise.brow_gap > -seen);   // no AU4
  CHECK(surprise.chin < fear.chin);   // AU26/27: the jaw dropped further
  CHECK(surprise.chin < -seen);
  CHECK(disgust.upper_lip > seen);    // AU10: the upper lip up
  CHECK(disgust.nose_base > seen);    // AU9: the nostrils up
  CHECK(disgust.inner_brows < -seen);
}

TEST_CASE("no library table folds a region of the built-in face") {
  const FaceRig& rig = default_rig();
  for (const Fdt& table : builtin_expression_library().tables())
    for (int region = 1; region <= region_count; ++region) {
      CAPTURE(table.expression);
      CAPTURE(region);
      std::vector<Vec2> points;
      for (int point : rig.owned(region)) points.push_back(rig.neutral(point));
      // The shipped parameters are rounded to 6 decimals: the bound holds to that.
      CHECK(min_jacobian(table.region(region), convex_hull(points)).value >= library_min_jacobian - 1e-4);
    }
}

TEST_CASE("the shipped specs/expressions/*.fdt are what the build gives") {
  FAPKIT_REQUIRE_CORPUS();
  const LibraryInputs inputs{corpus_dir().string(), (source_dir() / "samples" / "smile.fdt").string()};
  const std::vector<LibrarySample> samples = load_library_samples(inputs, default_rig());
  const std::vector<Fdt> tables = build_library_tables(samples, default_rig());
  const std::vector<LibraryFile> files = library_files(tables);
  REQUIRE(files.size() == 7);
  std::size_t shipped = 0;
  for (const auto& entry : fs::directory_iterator(source_dir() / "specs" / "expressions")) shipped += entry.path().extension() == ".fdt";
  CHECK(shipped == files.size());
  for (const LibraryFile& file : files) {
    CAPTURE(file.name);
    CHECK(read_text(source_dir() / "specs" / "expressions" / file.name) == file.text);
  }
  // The command the script runs writes the same files.
  const TempDir dir;
  const auto built = run_fapkit({"expressions", "build", corpus_dir().string(), "--table-i", inputs.table_i, "-o", dir.path().string()});
  REQUIRE(built.exit_code == 0);
  for (const LibraryFile& file : files) CHECK(read_text(dir / file.name) == file.text);
  // Left-out sources are in the samples but in no table.
  for (const LibrarySample& sample : samples) {
    CAPTURE(sample.source.id);
    CHECK_FALSE(sample.reason.empty());
    const bool listed = std::any_of(tables.begin(), tables.end(), [&](const Fdt& t) {
      return std::any_of(t.sources.begin(), t.sources.end(), [&](const FdtSource& s) { return s.id == sample.source.id; });
    });
    CHECK(listed == !sample.expression.empty());
  }
}

TEST_CASE("--library DIR: a folder of .fdt files, a table without a name takes its file's stem") {
  const TempDir dir;
  Fdt wink;
  wink.region(4).b[5] = -0.05;
  write_fdt(wink, (dir / "wink.fdt").string());
  write_text(dir / "notes.txt", "not a table");
  const ExpressionLibrary library = load_expression_library(dir.path().string());
  CHECK(library.names() == "wink");
  CHECK(library.get("wink").region(4).b[5] == -0.05);

  write_fdt(wink, (dir / "blink.fdt").string());
  Fdt named = wink;
  named.expression = "wink";
  write_fdt(named, (dir / "other.fdt").string());
  CHECK_THROWS_WITH_AS(load_expression_library(dir.path().string()), doctest::Contains("two tables of the library are named \"wink\""),
                       InvalidArgument);
  const TempDir empty;
  CHECK_THROWS_WITH_AS(load_expression_library(empty.path().string()), doctest::Contains("holds no .fdt file"), InvalidArgument);
  CHECK_THROWS_AS(load_expression_library((empty / "missing").string()), IoError);
  CHECK(expression_library("").get("joy") == builtin_expression_library().get("joy"));

  const auto listed = run_fapkit({"expressions", "list"});
  REQUIRE(listed.exit_code == 0);
  CHECK(listed.out.find("  joy        4 sources, fitted on fap points, with std\n      samples/smile.fdt (table;") != std::string::npos);
  const auto missing = run_fapkit({"expressions", "list", "--library", (empty / "missing").string()});
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("cannot read the library folder") != std::string::npos);
}
