// The expression library: what it ships, what each table does to the built-in face, and that
// the shipped files are what the build gives.
#include <cmath>
#include <map>
#include <string>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/expressions/library.hpp"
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

TEST_CASE("the built-in library holds the six basic expressions with their provenance") {
  const ExpressionLibrary& library = builtin_expression_library();
  REQUIRE(library.tables().size() == 6);
  CHECK(library.names() == "anger, disgust, fear, joy, sadness, surprise");
  for (std::string_view name : {"joy", "sadness", "anger", "fear", "disgust", "surprise"}) {
    CAPTURE(name);
    const Fdt& table = library.get(name);
    CHECK(table.points == FittedPoints::fap);  // every table has FAP-fitted sources
    CHECK(table.subjects == static_cast<int>(table.sources.size()));
    CHECK(table.std_dev.has_value() == (table.sources.size() > 1));  // no std from one source
    CHECK_FALSE(table.licence.empty());
    for (const FdtSource& source : table.sources) {
      CHECK_FALSE(source.licence.empty());
      CHECK_FALSE(source.origin.empty());
      CHECK(source.id.find("/work/") == std::string::npos);  // no machine paths
    }
  }
  CHECK(library.get("joy").sources.size() == 3);
  CHECK(library.get("joy").sources.front().id == "samples/smile.fdt");
  CHECK(library.get("sadness").sources.size() == 1);
  CHECK(library.get("surprise").sources.size() == 1);
  CHECK_THROWS_WITH_AS(library.get("contempt"), doctest::Contains("no expression \"contempt\" in the library (it has anger,"),
                       InvalidArgument);
  // MPEG-4 numbering of FAP 2.
  CHECK(mpeg4_expressions[1] == "joy");
  CHECK(mpeg4_expressions[6] == "surprise");
}

TEST_CASE("each library table gives the built-in face its expression's FACS signature") {
  const ExpressionLibrary& library = builtin_expression_library();
  const auto values = [&](std::string_view name) {
    const auto v = fap_values(library.get(name));
    MESSAGE(name << ": " << describe(v));
    return v;
  };
  SUBCASE("joy: lip corners up and out (AU12), cheeks up (AU6)") {
    auto v = values("joy");
    for (int fap : {12, 13, 59, 60}) CHECK(v[fap] >= moves);   // raise corner lips
    for (int fap : {6, 7, 53, 54}) CHECK(v[fap] >= moves);     // stretch corner lips: outward
    for (int fap : {41, 42}) CHECK(v[fap] >= moves);           // lift cheeks
  }
  SUBCASE("sadness: inner brows up (AU1), lip corners down (AU15)") {
    auto v = values("sadness");
    for (int fap : {31, 32}) CHECK(v[fap] >= moves);           // raise inner eyebrows
    CHECK(v[31] > v[35]);                                      // more than the outer brows
    for (int fap : {12, 13, 59, 60}) CHECK(v[fap] <= -moves);  // corners down
  }
  SUBCASE("anger: brows down (AU4) and together") {
    auto v = values("anger");
    for (int fap : {31, 32, 33, 34}) CHECK(v[fap] <= -moves);  // lower the brows
    for (int fap : {37, 38}) CHECK(v[fap] >= moves);           // squeeze: toward each other
  }
  SUBCASE("fear: brows up (AU1 + AU2) and together (AU4), lips stretched (AU20)") {
    auto v = values("fear");
    for (int fap : {31, 32, 33, 34, 35, 36}) CHECK(v[fap] >= moves);
    for (int fap : {37, 38}) CHECK(v[fap] >= moves);
    for (int fap : {6, 7, 53, 54}) CHECK(v[fap] >= moves);
  }
  SUBCASE("disgust: upper lip up (AU10)") {
    auto v = values("disgust");
    for (int fap : {4, 8, 9, 51, 55, 56}) CHECK(v[fap] <= -moves);  // "lower" the top lip by a negative value: up
  }
  SUBCASE("surprise: brows up (AU1 + AU2), jaw down (AU26), upper lids open (AU5)") {
    auto v = values("surprise");
    for (int fap : {31, 32, 33, 34, 35, 36}) CHECK(v[fap] >= moves);
    CHECK(v[3] >= moves);                                     // open jaw
    for (int fap : {19, 20}) CHECK(v[fap] <= -moves);        // close upper lids by a negative value: open
  }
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
  REQUIRE(files.size() == 6);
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
  CHECK(listed.out.find("  joy        3 sources, fitted on fap points, with std\n      samples/smile.fdt (table;") != std::string::npos);
  const auto missing = run_fapkit({"expressions", "list", "--library", (empty / "missing").string()});
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("cannot read the library folder") != std::string::npos);
}
