// expressions train and evaluate over labelled pairs as operations
// (operations/labelled_pairs_model.hpp): the pairs read as the request's landmark options read
// them, the model and the evaluation the library's own, the model's folder refused before any
// pair is read.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include "fapkit/core/error.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/operations/labelled_pairs_model.hpp"
#include "labelled_population.hpp"
#include "labelled_pair_files.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// A small population as files: 7 expressions on 3 faces (the base and 2 variants).
fs::path population_csv(const fs::path& dir) {
  return write_pairs_csv(dir, labelled_population({default_face()}, {.variants = 2, .intensities = 1}));
}

}  // namespace

TEST_CASE("labelled pairs: the library's model and evaluation on the request's reading") {
  const TempDir dir;
  LabelledPairsRequest request;
  request.source = population_csv(dir.path()).string();
  const LabelledPairsRead read = read_labelled_pairs_of(request);
  REQUIRE(read.pairs.size() == 21);
  CHECK(read.tables.size() == read.pairs.size());
  CHECK(read.tables.front().expression == read.pairs.front().label);

  const ExpressionModel model = train_labelled_model(request, "model");
  const ExpressionModel direct = train_expression_model(read.pairs, read.tables, "model");
  REQUIRE(model.tables.tables().size() == direct.tables.tables().size());
  for (std::size_t i = 0; i < direct.tables.tables().size(); ++i)
    for (int region = 1; region <= region_count; ++region)
      CHECK(model.tables.tables()[i].region(region).parameters() == direct.tables.tables()[i].region(region).parameters());

  const PairEvaluation by_model = evaluate_labelled_pairs(request);
  CHECK(format_pair_evaluation_json(by_model) ==
        format_pair_evaluation_json(evaluate_model_leave_one_subject_out(read.pairs, read.tables)));
  request.nearest_table = true;
  CHECK(format_pair_evaluation_json(evaluate_labelled_pairs(request)) ==
        format_pair_evaluation_json(evaluate_leave_one_subject_out(read.pairs, read.tables)));

  // The neutral's pupils, asked for, reach the fit and the classifier.
  request.landmarks.fit.pupils = PupilSource::neutral;
  CHECK(evaluate_labelled_pairs(request).total == 21);

  // A CSV read as CK+'s folder is refused.
  request.kind = LabelledSource::ckplus;
  CHECK_THROWS_AS(read_labelled_pairs_of(request), Error);
}

TEST_CASE("labelled pairs: the model written whole, its folder refused before any pair is read") {
  const TempDir dir;
  LabelledPairsRequest request;
  request.source = population_csv(dir.path()).string();
  const WrittenModel written = write_labelled_model(request, (dir / "model").string());
  CHECK(written.files.size() == written.model.tables.tables().size() + 1);
  for (const std::string& file : written.files) CHECK(fs::is_regular_file(file));
  CHECK(load_expression_model((dir / "model").string()).discriminant.has_value());

  write_text(dir / "taken", "a file\n");
  request.source = (dir / "missing.csv").string();
  CHECK_THROWS_WITH_AS(write_labelled_model(request, (dir / "taken").string()), doctest::Contains("taken"),
                       InvalidArgument);
  CHECK_THROWS_AS(write_labelled_model(request, (dir / "model2").string()), IoError);
  CHECK_FALSE(fs::exists(dir / "model2"));
}
