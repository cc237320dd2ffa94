#include "fapkit/expressions/expression_training.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>

#include "fapkit/core/io.hpp"
#include "fapkit/core/output_path.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "core/median.hpp"

namespace fapkit {
namespace fs = std::filesystem;

namespace {

std::string file_stem_for(const std::string& label) {
  std::string stem = label;
  for (char& c : stem)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
  return stem.empty() ? "_" : stem;
}

}  // namespace

ExpressionLibrary train_expression_library(std::span<const LabelledPair> pairs, std::span<const Fdt> tables,
                                           const std::string& origin, const LandmarkFitOptions& fit, bool with_std) {
  if (pairs.size() != tables.size())
    throw InvalidArgument({}, fmt::format("{} pairs but {} tables", pairs.size(), tables.size()));
  const LandmarkFrame neutral = mean_neutral(pairs);
  const LandmarkLayout& layout = pairs.front().layout;
  // The mean neutral is in its pupil frame already: its own pupils are the frame's.
  LandmarkFitOptions at_mean = fit;
  at_mean.pupils = PupilSource::neutral;
  const LandmarkFdtFitter fitter(neutral, layout, at_mean);
  const auto moved_by = [&](const std::vector<std::optional<Vec2>>& displacement) {
    LandmarkFrame moved = neutral;
    moved.where = {"mean neutral, moved", 0, 0};
    for (std::size_t i = 0; i < moved.points.size(); ++i)
      if (moved.points[i] && displacement[i]) moved.points[i] = *moved.points[i] + *displacement[i];
    return moved;
  };
  std::map<std::string, std::vector<std::size_t>> by_label;
  for (std::size_t i = 0; i < tables.size(); ++i) by_label[tables[i].expression].push_back(i);
  std::vector<Fdt> means;
  for (const auto& [label, members] : by_label) {
    std::vector<std::vector<double>> xs(neutral.points.size()), ys(neutral.points.size());
    std::vector<Fdt> refitted;
    for (std::size_t i : members) {
      const std::vector<std::optional<Vec2>> d = fdt_landmark_displacements(tables[i], neutral, layout);
      for (std::size_t k = 0; k < d.size(); ++k)
        if (d[k]) xs[k].push_back(d[k]->x), ys[k].push_back(d[k]->y);
      if (with_std && members.size() > 1) refitted.push_back(fitter.fit_table(moved_by(d)));
    }
    std::vector<std::optional<Vec2>> typical(neutral.points.size());
    for (std::size_t k = 0; k < typical.size(); ++k)
      if (!xs[k].empty()) typical[k] = Vec2{detail::median(xs[k]), detail::median(ys[k])};
    Fdt table = fitter.fit(moved_by(typical)).table;
    if (!refitted.empty()) table.std_dev = mean_fdt(refitted).std_dev;
    table.expression = label;
    table.subjects = int(members.size());
    table.points = FittedPoints::dense;
    table.note = fmt::format("fitted on the mean neutral of {} labelled landmark pairs against their tables' mean motion there",
                             pairs.size());
    means.push_back(std::move(table));
  }
  return ExpressionLibrary(std::move(means), origin);
}

std::vector<std::string> write_expression_library(const ExpressionLibrary& library, const std::string& folder) {
  prepare_output_folder(folder);
  std::set<std::string> taken;
  std::vector<std::string> paths;
  for (const Fdt& table : library.tables()) {
    const std::string stem = file_stem_for(table.expression);
    std::string name = stem;
    for (int n = 2; taken.count(name); ++n) name = fmt::format("{}-{}", stem, n);
    taken.insert(name);
    paths.push_back((fs::path(folder) / (name + ".fdt")).string());
    write_file_atomic(paths.back(), format_fdt(table, FdtFormat::xml));
  }
  return paths;
}

}  // namespace fapkit
