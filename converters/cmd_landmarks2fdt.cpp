// fapkit landmarks2fdt NEUTRAL EXPRESSIVE [NEUTRAL EXPRESSIVE ...] -o OUT.fdt: the paper's
// procedure on landmark files. Each pair gives one table fitted on every landmark of each region;
// several pairs give the mean +- std table. A fit report per region goes to stderr.
#include <fmt/core.h>


#include "command.hpp"
#include "number_checks.hpp"
#include "fapkit/operations/landmark_pairs_table.hpp"
#include "fapkit/model/fdt.hpp"
#include "landmark_options.hpp"
#include "fit_options.hpp"

namespace fapkit::cli {
namespace {

struct Options {
  std::vector<std::string> inputs;
  std::string output, expression, regions;
  std::optional<std::size_t> frame;
  LandmarkOptions landmarks;
  bool quiet = false;
};

int run(const Options& options) {
  if (options.inputs.size() % 2 != 0)
    throw UsageError(fmt::format("the inputs are pairs NEUTRAL EXPRESSIVE; {} file{} given", options.inputs.size(),
                                 options.inputs.size() == 1 ? "" : "s"));
  check_fdt_output_path(options.output);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i < options.inputs.size(); i += 2) pairs.emplace_back(options.inputs[i], options.inputs[i + 1]);
  LandmarkPairsRequest request{options.landmarks.request(), options.frame, options.expression, std::nullopt};
  if (!options.regions.empty()) request.regions = options.regions;
  const LandmarkPairsTable result = landmark_pairs_table(pairs, request, print_warning);
  if (!options.quiet)
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const LandmarkPair& pair = result.pairs[i];
      fmt::print(stderr, "{}", fit_report(pair.describe(),
                                          fmt::format("against {} (set {}), layout {}", pairs[i].first,
                                                      pair.neutral.index, pair.neutral.layout.name),
                                          pair.fdt));
    }
  write_fdt(result.table, options.output);
  return 0;
}

Action setup(CLI::App& command) {
  auto options = std::make_shared<Options>();
  command.add_option("inputs", options->inputs, "Pairs of landmark files: NEUTRAL EXPRESSIVE (several pairs: the mean +- std table)")
      ->required();
  command.add_option("-o,--output", options->output, "Output table (.fdt, .csv, .txt; - for stdout)")->required();
  command.add_option("--expression", options->expression, "Expression name (default: the first expressive file's name)");
  command.add_option("--frame", options->frame,
                     "Which set of an expressive sequence file (0-based over its usable sets; default: its apex)")
      ->check(whole_number_from(0));
  command.add_option("--regions", options->regions, "Regions file (default: the built-in regions)");
  command.add_flag("-q,--quiet", options->quiet, "No fit report on stderr");
  options->landmarks.add_to(command);
  return [options] { return run(*options); };
}

const Registration registration{"landmarks2fdt", "Fit a Facial Deformation Table to neutral and expressive landmark files",
                                setup};

}  // namespace
}  // namespace fapkit::cli
