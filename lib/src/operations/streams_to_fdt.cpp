#include "fapkit/operations/streams_to_fdt.hpp"

#include "fapkit/core/batch.hpp"
#include "fapkit/model/expression_name.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit {
namespace {

// The table's name: the request's, else the first input's name as given (a folder's, for the
// streams below it); a stream on standard input has none, so its header's name stands for it.
std::string table_name(const StreamsToFdtRequest& request, const FapHeader& first_header) {
  if (!request.expression.empty()) return request.expression;
  const std::string& first = request.inputs.front();
  if (first != "-") return expression_from_file(first);
  if (first_header.name.empty())
    throw InvalidRequest({first}, "a stream on standard input has no name: name the expression");
  return expression_from_file(first_header.name);
}

}  // namespace

StreamsToFdtResult streams_to_fdt(const FaceRig& rig, const StreamsToFdtRequest& request,
                                  const StreamsToFdtProgress& progress) {
  const std::vector<std::string> inputs = fap_stream_paths(request.inputs);
  StreamsToFdtResult result;
  result.fits.resize(inputs.size());
  std::string name;
  // One converter per worker thread, made on first use: a converter is not thread-safe.
  std::vector<std::optional<FapToFdtConverter>> converters(batch_workers(request.jobs, inputs.size()));
  BatchOptions batch;
  batch.threads = request.jobs;
  batch.completed = [&](std::size_t item, const BatchResult&) {
    if (progress.completed) progress.completed(result.fits[item]);
  };
  batch.progress = progress.progress;
  run_batch(
      inputs.size(),
      [&](std::size_t item, unsigned worker) {
        StreamFit& fit = result.fits[item];
        fit.input = inputs[item];
        try {
          if (!converters[worker]) converters[worker].emplace(rig, request.convert);
          FapReader reader(fit.input, {[&fit](const Warning& warning) { fit.warnings.push_back(warning); }, std::nullopt});
          fit.chosen = choose_frame(reader, *converters[worker], request.choice, request.index);
          fit.fdt = converters[worker]->convert(fit.chosen.frame);
          if (item == 0) name = table_name(request, reader.header());
        } catch (...) {
          fit.error = std::current_exception();
        }
      },
      batch);
  for (const StreamFit& fit : result.fits)
    if (fit.error) ++result.failed;
  if (result.failed > 0) return result;
  for (StreamFit& fit : result.fits) fit.fdt.table.expression = name;
  if (result.fits.size() == 1) {
    result.table = result.fits.front().fdt.table;
  } else {
    std::vector<Fdt> tables;
    tables.reserve(result.fits.size());
    for (const StreamFit& fit : result.fits) tables.push_back(fit.fdt.table);
    result.table = mean_fdt(tables);
  }
  return result;
}

}  // namespace fapkit
