// Expression tables trained on labelled pairs (issue 19's targets): training on 1,000 pairs
// (< 2 s), leave-one-subject-out evaluation of 1,000 pairs (< 30 s), classifying one pair by a
// trained library (< 1 ms). The pairs are the tests' synthetic labelled population
// (tests/labelled_population.hpp): the built-in face and the 20%-wider one, 41 randomly
// proportioned variants of each (84 subjects), the library's six expressions at two random
// intensities each, landmark noise 0.5-2% of the pupil distance, 68 landmarks; the first
// 1,000 pairs.
#include <benchmark/benchmark.h>

#include "fapkit/expressions/expression_model.hpp"
#include "fapkit/expressions/pair_recognition.hpp"
#include "labelled_population.hpp"

using namespace fapkit;

namespace {

const std::vector<LabelledPair>& thousand_pairs() {
  static const std::vector<LabelledPair> pairs = [] {
    std::vector<LabelledPair> all = test::labelled_population({default_face(), test::wide_face()}, {.variants = 41});
    all.resize(1000);
    return all;
  }();
  return pairs;
}

void BM_train_1000_pairs(benchmark::State& state) {
  const std::vector<LabelledPair>& pairs = thousand_pairs();
  for (auto _ : state) {
    const std::vector<Fdt> tables = labelled_pair_tables(pairs);
    benchmark::DoNotOptimize(train_expression_model(pairs, tables, "bench").tables.tables().size());
  }
  state.counters["pairs"] = double(pairs.size());
}
BENCHMARK(BM_train_1000_pairs)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_evaluate_loso_1000_pairs(benchmark::State& state) {
  const std::vector<LabelledPair>& pairs = thousand_pairs();
  double accuracy = 0;
  for (auto _ : state) {
    const std::vector<Fdt> tables = labelled_pair_tables(pairs);
    accuracy = evaluate_model_leave_one_subject_out(pairs, tables).accuracy();
  }
  state.counters["accuracy"] = accuracy;
}
BENCHMARK(BM_evaluate_loso_1000_pairs)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_classify_pair(benchmark::State& state) {
  const std::vector<LabelledPair>& pairs = thousand_pairs();
  const ExpressionModelClassifier classifier(train_expression_model(pairs, labelled_pair_tables(pairs), "bench"));
  std::size_t i = 0;
  for (auto _ : state) {
    const LabelledPair& pair = pairs[i++ % pairs.size()];
    benchmark::DoNotOptimize(classifier.classify(pair.neutral, pair.expressive, pair.layout).ranking.size());
  }
}
BENCHMARK(BM_classify_pair)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
