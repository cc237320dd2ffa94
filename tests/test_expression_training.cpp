// Tables trained on labelled people: pairs from a CSV or CK+'s layout, one mean +- std table per
// label, leave-one-subject-out evaluation, and the synthetic labelled population.
#include <fmt/format.h>

#include <random>
#include <set>

#include "fapkit/expressions/expression_model.hpp"
#include "fapkit/expressions/expression_training.hpp"
#include "fapkit/expressions/pair_evaluation.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "corpus_heads.hpp"
#include "labelled_pair_files.hpp"
#include "labelled_population.hpp"
#include "landmark_files.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// The base faces of the population: the built-in face, the wider one, and those of the
// corpus's Greta heads whose 68 landmarks the layout accepts (check_landmarks; the greta head's
// come out upside down after pupil normalisation, its eye points mirrored, and it is left out).
std::vector<Face> population_faces() {
  std::vector<Face> faces{default_face(), wide_face()};
  for (Face& head : corpus_heads_in_68_landmarks([](const std::string& why) { MESSAGE("left out of the population: " << why); }))
    faces.push_back(std::move(head));
  return faces;
}

}  // namespace

TEST_CASE("read_labelled_pairs: paths relative to the CSV, columns by name, located errors") {
  const TempDir dir;
  fs::create_directories(dir / "a");
  write_text(dir / "a" / "pairs.csv", "label,subject,neutral,expressive\nvery happy,S1,n.pts,sub/e.pts\n\n");
  const std::vector<LabelledPairFiles> pairs = read_labelled_pairs((dir / "a" / "pairs.csv").string());
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].label == "very happy");
  CHECK(pairs[0].subject == "S1");
  CHECK(pairs[0].neutral == (dir / "a" / "n.pts").lexically_normal().string());
  CHECK(pairs[0].expressive == (dir / "a" / "sub" / "e.pts").lexically_normal().string());
  write_text(dir / "bad.csv", "subject,neutral,expressive\nS1,a,b\n");
  CHECK_THROWS_WITH_AS(read_labelled_pairs((dir / "bad.csv").string()), doctest::Contains("no column label"), ParseError);
  write_text(dir / "empty.csv", "subject,neutral,expressive,label\nS1,a,b,\n");
  try {
    read_labelled_pairs((dir / "empty.csv").string());
    FAIL("an empty label was accepted");
  } catch (const ParseError& e) {
    CHECK(e.where().line == 2);
    CHECK(e.where().column == 8);
  }
}

TEST_CASE("ckplus_pairs: CK+'s layout, first frame neutral, last the apex, the emotion's code") {
  const TempDir dir;
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  const Fdt& joy = builtin_expression_library().get("joy");
  const auto sequence = [&](const std::string& subject, const std::string& take, int code, const Fdt& table) {
    const fs::path landmarks = dir / "Landmarks" / subject / take, emotion = dir / "Emotion" / subject / take;
    fs::create_directories(landmarks);
    for (int frame = 1; frame <= 3; ++frame)
      write_text(landmarks / fmt::format("{}_{}_{:08}_landmarks.txt", subject, take, frame),
                 ckplus_text(present(apply_fdt(table, neutral, layout, 0.5 * (frame - 1)))));
    if (code > 0) {
      fs::create_directories(emotion);
      write_text(emotion / fmt::format("{}_{}_{:08}_emotion.txt", subject, take, 3), fmt::format("   {:.7e}\n", double(code)));
    }
  };
  sequence("S005", "001", 5, joy);
  sequence("S010", "002", 6, builtin_expression_library().get("sadness"));
  sequence("S010", "003", 0, joy);  // no emotion file: not labelled, not used
  const std::vector<LabelledPairFiles> pairs = ckplus_pairs(dir.path().string());
  REQUIRE(pairs.size() == 2);
  CHECK(pairs[0].subject == "S005");
  CHECK(pairs[0].label == "happy");
  CHECK(fs::path(pairs[0].neutral).filename() == "S005_001_00000001_landmarks.txt");
  CHECK(fs::path(pairs[0].expressive).filename() == "S005_001_00000003_landmarks.txt");
  CHECK(pairs[1].label == "sadness");
  CHECK(ckplus_emotion(2) == "contempt");
  CHECK_THROWS_AS(ckplus_emotion(8), InvalidArgument);

  // train --ckplus: one table per label, read back as a model for classify.
  const auto trained = run_fapkit({"expressions", "train", "--ckplus", dir.path().string(), "-o", (dir / "model").string()});
  REQUIRE(trained.exit_code == 0);
  CHECK(fs::exists(dir / "model" / "happy.fdt"));
  CHECK(fs::exists(dir / "model" / "sadness.fdt"));
  const Fdt happy = read_fdt((dir / "model" / "happy.fdt").string());
  CHECK(happy.expression == "happy");
  CHECK(has_reference(happy));
  const auto classified = run_fapkit({"classify", "--format", "csv", "--model", (dir / "model").string(), "--pair",
                                      pairs[0].neutral, pairs[0].expressive});
  REQUIRE(classified.exit_code == 0);
  INFO(classified.out);
  CHECK(lines_of(classified.out).at(1).starts_with(pairs[0].expressive + ",happy,"));

  write_text(dir / "Emotion" / "S005" / "001" / "S005_001_00000003_emotion.txt", "9\n");
  CHECK_THROWS_AS(ckplus_pairs(dir.path().string()), ParseError);
}

TEST_CASE("train: one mean +- std table per label, named by it, with its reference neutral") {
  const std::vector<LabelledPair> pairs = labelled_population({default_face(), wide_face()}, {.variants = 1});
  const std::vector<Fdt> tables = labelled_pair_tables(pairs);
  const ExpressionLibrary library = train_expression_library(pairs, tables, "population");
  REQUIRE(library.tables().size() == builtin_expression_library().tables().size());
  for (const Fdt& table : library.tables()) {
    CAPTURE(table.expression);
    CHECK(table.subjects == 8);  // 4 faces, 2 intensities each
    CHECK(table.std_dev.has_value());
    CHECK(has_reference(table));
  }
  const TempDir dir;
  Fdt odd = library.tables().front();
  odd.expression = "a/b c";
  const std::vector<std::string> written = write_expression_library(ExpressionLibrary({odd}, "odd"), (dir / "m").string());
  REQUIRE(written.size() == 1);
  CHECK(fs::path(written[0]).filename() == "a_b_c.fdt");
  CHECK(load_expression_library((dir / "m").string()).tables().front().expression == "a/b c");
}

TEST_CASE("the synthetic labelled population: leave-one-subject-out, as docs/recognition.md reports") {
  const std::vector<Face> faces = population_faces();
  std::string report = fmt::format("{} base faces, {} subjects\n", faces.size(), faces.size() * 5);
  // Without noise (what the tables, the transfer and the discriminant lose by themselves), then
  // with the noise the population is specified with (0.5-2% of the pupil distance); each with
  // the default unknown limit and with none.
  for (const bool noisy : {false, true}) {
    PopulationOptions population;
    if (!noisy) population.min_noise = population.max_noise = 0;
    const std::vector<LabelledPair> pairs = labelled_population(faces, population);
    const std::vector<Fdt> tables = labelled_pair_tables(pairs);
    for (const std::optional<double> limit : {std::optional<double>(), std::optional<double>(10.0)}) {
      PairClassifyOptions options;
      options.classify.unknown_above = limit;
      const PairEvaluation nearest = evaluate_leave_one_subject_out(pairs, tables, options);
      const PairEvaluation model = evaluate_model_leave_one_subject_out(pairs, tables, options);
      report += fmt::format("noise {}, unknown above {}:\nnearest table:\n{}\nmodel (discriminant):\n{}\n",
                            noisy ? "0.5-2%" : "none", limit ? fmt::format("{}", *limit) : "each table's limit",
                            format_pair_evaluation_markdown(nearest), format_pair_evaluation_markdown(model));
      CHECK(nearest.total == faces.size() * 5 * builtin_expression_library().tables().size() * 2);
      std::size_t sum = 0;
      for (const auto& row : model.confusion)
        for (std::size_t count : row) sum += count;
      CHECK(sum + model.neutral + model.unknown + model.tied == model.total);
      // Chance is 1 in 6. The discriminant, on each pair's table where it was fitted, names
      // nearly every unseen subject's expression, noise or not (its unknown limit adapts to the
      // noise its training pairs show); the nearest table, carried to each face, far fewer. The
      // figures are in docs/recognition.md.
      CHECK(model.accuracy() > 0.9);
      CHECK(nearest.accuracy() > (noisy ? 0.3 : 0.6));
    }
  }
  MESSAGE(report);
}

TEST_CASE("unknown from each table's spread and the pair's noise: expressive pairs rarely, neutral pairs always") {
  // The population with its specified noise (0.5-2% of the pupil distance), classified by the
  // library it shows and by a model trained on it; and for every pair a neutral pair: its neutral
  // set against a copy with fresh noise of the same size.
  const std::vector<LabelledPair> pairs = labelled_population(population_faces());
  const PairClassifier library(builtin_expression_library());
  PairClassifyOptions fixed;  // the one limit for every table that the spread replaced
  fixed.classify.unknown_above = default_spread;
  const PairClassifier library_fixed(builtin_expression_library(), fixed);
  PairClassifyOptions own_pupils;  // each set normalised by its own pupils, as before the alignment
  own_pupils.pupils = PupilSource::own;
  const PairClassifier library_own(builtin_expression_library(), own_pupils);
  const ExpressionModelClassifier model(train_expression_model(pairs, labelled_pair_tables(pairs), "population", {}, false));
  std::mt19937 random(23);
  std::uniform_real_distribution<double> noise(0.005, 0.02);
  std::normal_distribution<double> gauss(0, 1);
  std::size_t library_unknown = 0, library_right = 0, model_unknown = 0, neutral_named = 0, model_neutral_named = 0;
  std::size_t fixed_unknown = 0, fixed_right = 0, fixed_neutral_named = 0, own_right = 0, own_unknown = 0,
              own_neutral_named = 0;
  for (const LabelledPair& pair : pairs) {
    const Classification by_library = library.classify(pair.neutral, pair.expressive, pair.layout);
    library_unknown += by_library.unknown;
    library_right += by_library.verdict() == pair.label;
    const Classification by_fixed = library_fixed.classify(pair.neutral, pair.expressive, pair.layout);
    fixed_unknown += by_fixed.unknown;
    fixed_right += by_fixed.verdict() == pair.label;
    const Classification by_own = library_own.classify(pair.neutral, pair.expressive, pair.layout);
    own_unknown += by_own.unknown;
    own_right += by_own.verdict() == pair.label;
    model_unknown += model.classify(pair.neutral, pair.expressive, pair.layout).unknown;
    LandmarkFrame still = pair.neutral;
    Vec2 right, left;  // the eyes' centres: their six landmarks' means
    for (std::size_t i = 0; i < 6; ++i) right = right + (1.0 / 6) * *still.points[36 + i], left = left + (1.0 / 6) * *still.points[42 + i];
    const double sigma = noise(random) * norm(left - right);
    for (auto& p : still.points) *p = *p + Vec2{sigma * gauss(random), sigma * gauss(random)};
    const Classification neutral = library.classify(pair.neutral, still, pair.layout);
    neutral_named += !(neutral.unknown || neutral.neutral);
    const Classification neutral_fixed = library_fixed.classify(pair.neutral, still, pair.layout);
    fixed_neutral_named += !(neutral_fixed.unknown || neutral_fixed.neutral);
    const Classification neutral_own = library_own.classify(pair.neutral, still, pair.layout);
    own_neutral_named += !(neutral_own.unknown || neutral_own.neutral);
    const Classification by_model = model.classify(pair.neutral, still, pair.layout);
    model_neutral_named += !(by_model.unknown || by_model.neutral);
  }
  MESSAGE(fmt::format("{} expressive pairs: the library names {} right, {} unknown (with one limit of {} for every table: "
                      "{} right, {} unknown; with each set's own pupils: {} right, {} unknown); the model {} unknown; "
                      "neutral pairs named an expression: {} by the library ({} with the one limit, {} with own pupils), "
                      "{} by the model",
                      pairs.size(), library_right, library_unknown, default_spread, fixed_right, fixed_unknown, own_right,
                      own_unknown, model_unknown, neutral_named, fixed_neutral_named, own_neutral_named,
                      model_neutral_named));
  // The goal of at most 5% of the expressive pairs unknown is not met yet: docs/recognition.md
  // says by how much and why. What the spread and noise rule holds to, with the tables compared on
  // the points they know and the noise the rigid landmarks show, their alignment's error counted:
  // most displays named, no neutral pair. One limit of 0.9 for every table names about
  // as many here, but names any motion a table explains a tenth of (a jaw alone:
  // test_pair_recognition). The model's limit is its labels' spread (their worst training pair),
  // which noise reaches: it calls no neutral pair unknown.
  CHECK(double(library_right) >= 0.8 * double(pairs.size()));  // 178 of 210 with the corpus's heads, 118 of 140 without
  CHECK(double(library_unknown) <= 0.2 * double(pairs.size()));  // 32, 22
  // Aligned pupils (the default) take the noise of the expressive set's own four eye corners out
  // of every point: more displays named, fewer neutral pairs (docs/recognition.md).
  CHECK(library_right > own_right);
  CHECK(library_unknown < own_unknown);
  CHECK(neutral_named <= own_neutral_named);
  // Noise alone passes the significance test about once in 2,400 tests of a table (the rigid
  // landmarks' t-distribution of 18 degrees of freedom at significant_z): about 0.6 of these
  // 1,470 tests (210 neutral pairs, 7 tables). 1 with the corpus's heads and 1 without.
  CHECK(neutral_named <= 1);
  CHECK(double(model_unknown) <= 0.05 * double(pairs.size()));
}

TEST_CASE("fapkit expressions train and evaluate --pairs: the json of evaluate is pinned") {
  const TempDir dir;
  const std::vector<LabelledPair> pairs = labelled_population({default_face()}, {.variants = 2, .intensities = 1});
  const fs::path csv = write_pairs_csv(dir.path(), pairs);
  const auto json = run_fapkit({"expressions", "evaluate", "--pairs", csv.string(), "--leave-one-subject-out", "--format", "json"});
  REQUIRE(json.exit_code == 0);
  // Recomputed in the library, the same pairs read from their files.
  const std::vector<LabelledPair> read = read_labelled_pair_sets(read_labelled_pairs(csv.string()), {});
  const PairEvaluation evaluation = evaluate_model_leave_one_subject_out(read, labelled_pair_tables(read));
  CHECK(json.out == format_pair_evaluation_json(evaluation));
  const auto nearest = run_fapkit(
      {"expressions", "evaluate", "--pairs", csv.string(), "--leave-one-subject-out", "--nearest-table", "--format", "json"});
  REQUIRE(nearest.exit_code == 0);
  CHECK(nearest.out == format_pair_evaluation_json(evaluate_leave_one_subject_out(read, labelled_pair_tables(read))));
  CHECK(json.out.starts_with(fmt::format("{{\"recognised\": {}, \"total\": 21, \"accuracy\": ", evaluation.recognised)));
  CHECK(json.out.find("\"labels\": [\"anger\", \"contempt\", \"disgust\", \"fear\", \"joy\", \"sadness\", \"surprise\"], \"confusion\": [[") !=
        std::string::npos);
  const auto markdown = run_fapkit({"expressions", "evaluate", "--pairs", csv.string(), "--leave-one-subject-out"});
  REQUIRE(markdown.exit_code == 0);
  CHECK(markdown.out.starts_with("### Leave-one-subject-out: "));
  // --pairs implies --leave-one-subject-out (it was refused without it).
  CHECK(run_fapkit({"expressions", "evaluate", "--pairs", csv.string()}).out == markdown.out);
  CHECK(run_fapkit({"expressions", "evaluate", "--leave-one-subject-out"}).exit_code == 2);

  // Over an older model: its tables that this one lacks go (they were read back with it).
  fs::create_directory(dir / "model");
  write_text(dir / "model" / "stale-label.fdt", "an older model's table");
  write_text(dir / "model" / "notes.txt", "not the model's");
  const auto trained = run_fapkit({"expressions", "train", "--pairs", csv.string(), "-o", (dir / "model").string()});
  REQUIRE(trained.exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "model" / "stale-label.fdt"));
  CHECK(fs::exists(dir / "model" / "notes.txt"));
  CHECK(load_expression_library((dir / "model").string()).tables().size() == builtin_expression_library().tables().size());
  const ExpressionModel model = load_expression_model((dir / "model").string());
  REQUIRE(model.discriminant.has_value());
  CHECK(model.discriminant->labels.size() == builtin_expression_library().tables().size());
  CHECK(model.discriminant->pairs == 21);
  const auto classified = run_fapkit({"classify", "--format", "csv", "--model", (dir / "model").string(), "--pair",
                                      (dir / "sets" / "0_n.pts").string(), (dir / "sets" / "0_e.pts").string()});
  REQUIRE(classified.exit_code == 0);
  INFO(classified.out);
  CHECK(lines_of(classified.out).at(1).find("," + pairs[0].label + ",") != std::string::npos);
  // The pair's table, fitted by landmarks2fdt, is ranked by the discriminant as the pair is.
  const fs::path table = dir / "pair0.fdt";
  REQUIRE(run_fapkit({"landmarks2fdt", (dir / "sets" / "0_n.pts").string(), (dir / "sets" / "0_e.pts").string(), "-o",
                      table.string(), "-q"})
              .exit_code == 0);
  const auto by_table = run_fapkit({"classify", "--format", "csv", "--model", (dir / "model").string(), table.string()});
  REQUIRE(by_table.exit_code == 0);
  INFO(by_table.out);
  // input,expression,distance,...: the same expression at the same distance (log posterior ratio); the
  // intensity is the tables' on the face for a table, on the subject's neutral for a pair.
  const auto verdict = [](const std::string& row) {
    const std::size_t expression = row.find(',') + 1, distance = row.find(',', expression) + 1;
    return row.substr(expression, row.find(',', distance) - expression);
  };
  CHECK(verdict(lines_of(by_table.out).at(1)) == verdict(lines_of(classified.out).at(1)));
  // A stream is ranked by it too: its frame's table on the face, read through the mean neutral.
  const fs::path stream = dir / "pair0.fap";
  REQUIRE(run_fapkit({"fdt2fap", table.string(), "-o", stream.string()}).exit_code == 0);
  const auto by_stream = run_fapkit({"classify", "--format", "csv", "--model", (dir / "model").string(), stream.string()});
  REQUIRE(by_stream.exit_code == 0);
  CHECK(lines_of(by_stream.out).size() == 2);
  CHECK(run_fapkit({"expressions", "train", "-o", (dir / "x").string()}).exit_code == 2);
}

TEST_CASE("a model's margin says how sure it is: right answers by more than wrong ones") {
  // The wider face's subjects of the noisy population, classified by a model trained on the
  // built-in face's: each pair's margin (the second label's log posterior ratio to the named
  // one) when the named label is right and when it is wrong.
  const std::vector<LabelledPair> pairs = labelled_population({default_face(), wide_face()}, {.variants = 2});
  const std::vector<Fdt> tables = labelled_pair_tables(pairs);
  double right = 0, wrong = 0;
  std::size_t rights = 0, wrongs = 0;
  std::set<long> distinct;
  for (const std::string& subject : {std::string("wide")}) {
    std::vector<LabelledPair> fold;
    std::vector<Fdt> fold_tables;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (!pairs[i].subject.starts_with(subject)) fold.push_back(pairs[i]), fold_tables.push_back(tables[i]);
    const ExpressionModelClassifier classifier(train_expression_model(fold, fold_tables, "fold", {}, false));
    for (const LabelledPair& pair : pairs) {
      if (!pair.subject.starts_with(subject)) continue;
      const Classification result = classifier.classify(pair.neutral, pair.expressive, pair.layout);
      distinct.insert(std::lround(result.margin() * 1000));
      if (result.ranking.front().expression == pair.label) right += result.margin(), ++rights;
      else wrong += result.margin(), ++wrongs;
    }
  }
  MESSAGE(fmt::format("mean margin {:.2f} nats over {} right answers, {:.2f} over {} wrong", right / double(rights), rights,
                      wrongs ? wrong / double(wrongs) : 0.0, wrongs));
  REQUIRE(rights > 0);
  REQUIRE(wrongs > 0);
  CHECK(right / double(rights) > 2 * wrong / double(wrongs));
  CHECK(distinct.size() > 10);  // not one saturated number for every pair
}

TEST_CASE("a model answers unknown for a motion no label's explains, and names its own pairs") {
  const std::vector<LabelledPair> pairs = labelled_population({default_face(), wide_face()}, {.variants = 2});
  const std::vector<Fdt> tables = labelled_pair_tables(pairs);
  const ExpressionModelClassifier classifier(train_expression_model(pairs, tables, "population", {}, false));
  const Classification joy = classifier.classify(pairs[8].neutral, pairs[8].expressive, pairs[8].layout);
  REQUIRE(pairs[8].label == "joy");
  CHECK_FALSE(joy.unknown);
  CHECK(joy.ranking.front().expression == "joy");
  // Only the jaw line moves, sideways: no expression of the population does that.
  LandmarkFrame odd = pairs[8].neutral;
  const double eyes = norm(*odd.points[45] - *odd.points[36]);
  for (std::size_t i = 0; i <= 16; ++i) *odd.points[i] = *odd.points[i] + Vec2{0.2 * eyes, 0};
  const Classification unexplained = classifier.classify(pairs[8].neutral, odd, pairs[8].layout);
  CHECK(unexplained.unknown);
  CHECK_FALSE(unexplained.neutral);
}

TEST_CASE("format_pair_evaluation_json: exactly the documented object") {
  PairEvaluation evaluation;
  evaluation.labels = {"anger", "say \"hi\""};
  evaluation.confusion = {{3, 1}, {0, 2}};
  evaluation.pairs = {4, 3};
  evaluation.recognised = 5, evaluation.total = 7, evaluation.unknown = 1;
  CHECK(format_pair_evaluation_json(evaluation) ==
        "{\"recognised\": 5, \"total\": 7, \"accuracy\": 0.7143, \"labels\": [\"anger\", \"say \\\"hi\\\"\"], "
        "\"confusion\": [[3, 1], [0, 2]]}\n");
}

TEST_CASE("the discriminant: posteriors that sum to 1, its XML read back exactly") {
  const std::vector<LabelledPair> pairs = labelled_population({default_face(), wide_face()}, {.variants = 2});
  const std::vector<Fdt> tables = labelled_pair_tables(pairs);
  const ExpressionDiscriminant discriminant = train_expression_discriminant(pairs, tables);
  CHECK(discriminant.labels.size() == builtin_expression_library().tables().size());
  CHECK(discriminant.shrinkage > 0);
  CHECK(discriminant.shrinkage <= 1);
  CHECK(discriminant.landmarks.size() == discriminant.weights.size());
  const std::vector<double> posteriors = discriminant_posteriors(discriminant, pairs[0].layout, tables[0]);
  double sum = 0;
  for (double p : posteriors) sum += p;
  CHECK(sum == doctest::Approx(1));
  const std::string xml = format_discriminant_xml(discriminant);
  const ExpressionDiscriminant back = parse_discriminant_xml(xml, "d.xml");
  CHECK(back.coefficients == discriminant.coefficients);
  CHECK(back.offsets == discriminant.offsets);
  CHECK(back.labels == discriminant.labels);
  CHECK(back.landmarks == discriminant.landmarks);
  CHECK(back.shrinkage == discriminant.shrinkage);
  CHECK(discriminant_posteriors(back, pairs[0].layout, tables[0]) == posteriors);
  REQUIRE(back.means.size() == builtin_expression_library().tables().size());
  CHECK(back.means == discriminant.means);
  CHECK(back.worst_unexplained == discriminant.worst_unexplained);
  CHECK(discriminant_unexplained(back, pairs[0].layout, tables[0]) == discriminant_unexplained(discriminant, pairs[0].layout, tables[0]));
  for (double worst : discriminant.worst_unexplained) {
    CHECK(worst > 0);
    CHECK(worst <= 1);  // 1: a pair that moves against its label's mean (noise over a faint display)
  }
  // Version 1 held the coefficients as the label's text and no means: read, with no unexplained share.
  std::string numbers;
  for (double c : discriminant.coefficients[0]) numbers += fmt::format("{} ", c);
  std::string landmarks;
  for (std::size_t k = 0; k < discriminant.landmarks.size(); ++k)
    landmarks += fmt::format("<landmark index=\"{}\" x=\"0\" y=\"0\" weight=\"1\"/>", discriminant.landmarks[k]);
  const ExpressionDiscriminant old = parse_discriminant_xml(
      fmt::format("<discriminant version=\"1\" layout=\"ibug68\" pairs=\"2\" shrinkage=\"0.5\">{}<label name=\"a\" pairs=\"2\" offset=\"0\">{}</label></discriminant>",
                  landmarks, numbers),
      "d.xml");
  CHECK(old.coefficients.front() == discriminant.coefficients[0]);
  CHECK(old.means.empty());
  CHECK(discriminant_unexplained(old, pairs[0].layout, tables[0]).empty());
  CHECK_THROWS_AS(parse_discriminant_xml("<discriminant layout=\"ibug68\" pairs=\"1\" shrinkage=\"0\"/>", "d.xml"), ParseError);
  // Found by fuzzing: a negative count wrapped to a huge one, and a landmark given twice was
  // written once, so neither read back from its own text.
  const auto one_label = [](std::string_view root_pairs, std::string_view label_pairs, std::string_view second_landmark) {
    return fmt::format("<discriminant layout=\"a&amp;b\" pairs=\"{}\" shrinkage=\"0\">"
                       "<landmark index=\"0\" x=\"0\" y=\"0\" weight=\"1\"/>{}"
                       "<label name=\"a\" pairs=\"{}\" offset=\"0\"><coefficients>{}</coefficients></label></discriminant>",
                       root_pairs, second_landmark, label_pairs, second_landmark.empty() ? "1 2" : "1 2 3 4");
  };
  CHECK_THROWS_WITH_AS(parse_discriminant_xml(one_label("-1", "1", ""), "d.xml"), doctest::Contains("pairs must not be negative"), ParseError);
  CHECK_THROWS_WITH_AS(parse_discriminant_xml(one_label("1", "-2", ""), "d.xml"), doctest::Contains("pairs must not be negative"), ParseError);
  CHECK_THROWS_WITH_AS(parse_discriminant_xml(one_label("1", "1", "<landmark index=\"0\" x=\"1\" y=\"0\" weight=\"1\"/>"), "d.xml"),
                       doctest::Contains("landmark 0 is given twice"), ParseError);
  const ExpressionDiscriminant escaped = parse_discriminant_xml(one_label("1", "1", ""), "d.xml");
  CHECK(escaped.layout == "a&b");
  CHECK(parse_discriminant_xml(format_discriminant_xml(escaped), "again.xml").layout == "a&b");
  CHECK_THROWS_AS(train_expression_discriminant(std::span(pairs).first(1), std::span(tables).first(1)), InvalidArgument);
}


