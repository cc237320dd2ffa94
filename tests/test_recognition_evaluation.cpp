// Leave-one-source-out recognition over the library's own sources, and the numbers that
// docs/recognition.md shows.
#include <algorithm>
#include <optional>
#include <string>

#include "tools/library_build.hpp"
#include "tools/recognition_evaluation.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

const std::vector<LibrarySample>& samples() {
  static const std::vector<LibrarySample> loaded = load_library_samples(
      {corpus_dir().string(), (source_dir() / "samples" / "smile.fdt").string()}, default_rig());
  return loaded;
}

}  // namespace

TEST_CASE("a held-out source is in no table it is classified by") {
  FAPKIT_REQUIRE_CORPUS();
  // The evaluation rebuilds only the held-out source's own expression (a build checks each
  // table's warp field, so the whole library per source would cost a second each).
  for (const LibrarySample& sample : samples()) {
    if (sample.expression.empty()) continue;
    CAPTURE(sample.source.id);
    const std::optional<Fdt> own = build_library_table(samples(), default_rig(), sample.expression, sample.source.id);
    if (!own) continue;  // its expression's only source
    CHECK(own->expression == sample.expression);
    for (const FdtSource& source : own->sources) CHECK(source.id != sample.source.id);
  }
  // That is all a source left out changes: the other expressions' tables are the whole library's.
  const std::vector<Fdt> whole = build_library_tables(samples(), default_rig());
  const LibrarySample& first = *std::find_if(samples().begin(), samples().end(),
                                             [](const LibrarySample& s) { return !s.expression.empty(); });
  const std::vector<Fdt> without = build_library_tables(samples(), default_rig(), first.source.id);
  REQUIRE(without.size() + 1 >= whole.size());
  for (const Fdt& table : without)
    if (table.expression != first.expression)
      CHECK(table == *std::find_if(whole.begin(), whole.end(), [&](const Fdt& t) { return t.expression == table.expression; }));
}

TEST_CASE("leave-one-source-out: the confusion matrix and accuracy that docs/recognition.md shows") {
  FAPKIT_REQUIRE_CORPUS();
  const RecognitionEvaluation evaluation = evaluate_recognition(samples(), default_rig());
  const RecognitionEvaluation per_point = evaluate_recognition(samples(), default_rig(), {.weights = PointWeights::per_point});
  CHECK(evaluation.total() == 18);  // 11 corpus sources and 7 FACS prototypes
  CHECK(evaluation.outside.size() == 7);
  int counted = 0;
  for (int e = 1; e < int(library_expressions.size()); ++e) counted += evaluation.count(e);
  CHECK(counted == 18);
  // The expressions with one source cannot be recognised once it is held out.
  for (const HeldOutResult& row : evaluation.held_out)
    if (!row.truth_has_table) CHECK(row.predicted != row.truth);
  MESSAGE("recognised: " << evaluation.total_correct() << " of " << evaluation.total() << " (per point: "
                         << per_point.total_correct() << ")");
  // The figures as measured (see the test's doc); a change to the library or the distance
  // that moves them must update docs/recognition.md (scripts/build-expressions).
  CHECK(evaluation.correct(1) == 4);  // joy: all four sources
  CHECK(evaluation.total_correct() == 13);
  CHECK(per_point.total_correct() == 11);
  // Of the corpus's 11 sources (before the FACS prototypes: 4), 7.
  int corpus = 0;
  for (const HeldOutResult& row : evaluation.held_out) corpus += !row.source.starts_with("facs#") && row.predicted == row.truth;
  CHECK(corpus == 7);

  const fs::path doc = source_dir() / "docs" / "recognition.md";
  const std::string text = read_text(doc);
  const std::string section = format_recognition_evaluation(evaluation, &per_point);
  CHECK(with_generated_section(text, section, doc.string()) == text);
  CHECK(text.find("Leave-one-source-out: 13 of 18 sources recognised (72%)") != std::string::npos);
  CHECK_THROWS_AS(with_generated_section("no markers", section, "x.md"), InvalidArgument);
}
