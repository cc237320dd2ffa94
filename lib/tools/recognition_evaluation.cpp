#include "tools/recognition_evaluation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "fapkit/expressions/library.hpp"

namespace fapkit {

namespace {

int expression_number(std::string_view name) {
  const auto found = std::find(library_expressions.begin(), library_expressions.end(), name);
  return found == library_expressions.end() ? -1 : static_cast<int>(found - library_expressions.begin());
}

HeldOutResult classified(const LibrarySample& sample, const std::vector<Fdt>& tables, const FaceRig& rig,
                         const ClassifyOptions& options) {
  const ExpressionClassifier classifier(ExpressionLibrary(tables, "the rebuilt library"), rig, options);
  const Classification result = classifier.classify(sample.motion);
  HeldOutResult row;
  row.source = sample.source.id;
  row.label = sample.source.label;
  row.truth = sample.expression;
  row.truth_has_table = sample.expression.empty() ||
                        std::any_of(tables.begin(), tables.end(), [&](const Fdt& t) { return t.expression == sample.expression; });
  const ExpressionMatch& best = result.ranking.front();
  row.predicted = result.neutral ? "neutral" : best.expression;
  row.distance = best.distance, row.intensity = best.intensity;
  if (result.ranking.size() > 1) row.second = result.ranking[1].expression, row.second_distance = result.ranking[1].distance;
  return row;
}

std::string_view to_words(PointWeights weights) {
  return weights == PointWeights::per_region ? "every region counting once" : "every point counting once";
}

std::string percent(int part, int whole) { return whole == 0 ? "-" : fmt::format("{:.0f}%", 100.0 * part / whole); }

}  // namespace

int RecognitionEvaluation::count(int expression) const {
  int n = 0;
  for (std::size_t column = 0; column < library_expressions.size(); ++column) n += confusion[std::size_t(expression)][column];
  return n;
}

int RecognitionEvaluation::correct(int expression) const { return confusion[std::size_t(expression)][std::size_t(expression)]; }

int RecognitionEvaluation::total_correct() const {
  int n = 0;
  for (int e = 1; e < int(library_expressions.size()); ++e) n += correct(e);
  return n;
}

RecognitionEvaluation evaluate_recognition(std::span<const LibrarySample> samples, const FaceRig& rig,
                                           const ClassifyOptions& options) {
  RecognitionEvaluation evaluation;
  evaluation.options = options;
  const std::vector<Fdt> whole = build_library_tables(samples, rig);
  for (const LibrarySample& sample : samples) {
    if (sample.expression.empty()) {
      evaluation.outside.push_back(classified(sample, whole, rig, options));
      continue;
    }
    std::vector<Fdt> without = whole;
    const auto own = std::find_if(without.begin(), without.end(), [&](const Fdt& t) { return t.expression == sample.expression; });
    if (std::optional<Fdt> rebuilt = build_library_table(samples, rig, sample.expression, sample.source.id))
      *own = std::move(*rebuilt);
    else
      without.erase(own);
    const HeldOutResult row = classified(sample, without, rig, options);
    evaluation.confusion[std::size_t(expression_number(row.truth))][std::size_t(std::max(0, expression_number(row.predicted)))]++;
    evaluation.held_out.push_back(row);
  }
  return evaluation;
}

std::string format_recognition_evaluation(const RecognitionEvaluation& evaluation, const RecognitionEvaluation* other) {
  std::string out;
  auto text = std::back_inserter(out);
  const auto rows = [&](const std::vector<HeldOutResult>& results, bool with_truth) {
    fmt::format_to(text, "| source | label |{} recognised as | distance | intensity | second | distance |\n",
                   with_truth ? " expression |" : "");
    fmt::format_to(text, "|---|---|{}---|---:|---:|---|---:|\n", with_truth ? "---|" : "");
    for (const HeldOutResult& r : results)
      fmt::format_to(text, "| `{}` | {} |{} {}{} | {:.3f} | {:.2f} | {} | {:.3f} |\n", r.source, r.label,
                     with_truth ? fmt::format(" {} |", r.truth) : "", r.predicted,
                     r.truth_has_table ? "" : " (no table left)", r.distance, r.intensity, r.second, r.second_distance);
  };
  fmt::format_to(text, "### Leave-one-source-out: {} of {} sources recognised ({})\n\n", evaluation.total_correct(),
                 evaluation.total(), percent(evaluation.total_correct(), evaluation.total()));
  int testable = 0, testable_correct = 0;
  for (const HeldOutResult& r : evaluation.held_out)
    if (r.truth_has_table) ++testable, testable_correct += r.predicted == r.truth;
  fmt::format_to(text,
                 "{} of them are their expression's only source, so that the rebuilt library has no table of "
                 "their expression; over the other {}: {} recognised ({}).\n\n",
                 evaluation.total() - testable, testable, testable_correct, percent(testable_correct, testable));
  if (other)
    fmt::format_to(text, "With {} instead of {}: {} of {} recognised ({}).\n\n", to_words(other->options.weights),
                   to_words(evaluation.options.weights), other->total_correct(), other->total(),
                   percent(other->total_correct(), other->total()));
  rows(evaluation.held_out, true);
  fmt::format_to(text, "\n### Confusion matrix (rows: the source's expression; columns: recognised as)\n\n|  |");
  const int last = int(library_expressions.size()) - 1;
  for (int e = 1; e <= last; ++e) fmt::format_to(text, " {} |", library_expressions[std::size_t(e)]);
  fmt::format_to(text, " neutral | accuracy |\n|---|");
  for (int e = 0; e <= last + 1; ++e) fmt::format_to(text, "---:|");
  fmt::format_to(text, "\n");
  for (int truth = 1; truth <= last; ++truth) {
    fmt::format_to(text, "| {} |", library_expressions[std::size_t(truth)]);
    for (int predicted = 1; predicted <= last; ++predicted)
      fmt::format_to(text, " {} |", evaluation.confusion[std::size_t(truth)][std::size_t(predicted)]);
    fmt::format_to(text, " {} | {} of {} ({}) |\n", evaluation.confusion[std::size_t(truth)][0], evaluation.correct(truth),
                   evaluation.count(truth), percent(evaluation.correct(truth), evaluation.count(truth)));
  }
  fmt::format_to(text, "\n### Sources left out of the library, classified by the whole library\n\n");
  rows(evaluation.outside, false);
  return out;
}

std::string with_generated_section(std::string_view text, std::string_view section, const std::string& file) {
  const std::size_t begin = text.find(generated_begin), end = text.find(generated_end);
  if (begin == std::string_view::npos || end == std::string_view::npos || end < begin)
    throw InvalidArgument({file}, fmt::format("no section between \"{}\" and \"{}\"", generated_begin, generated_end));
  const std::size_t after_begin = begin + generated_begin.size();
  return fmt::format("{}\n\n{}\n{}", text.substr(0, after_begin), section, text.substr(end));
}

}  // namespace fapkit
