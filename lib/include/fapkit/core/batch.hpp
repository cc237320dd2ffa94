#pragma once
// Batch work: the files that a list of paths names (folders stand for the files below them),
// and running one job per item over several threads. One item's failure never stops the
// others; results come back in input order whatever order the threads finish in.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace fapkit {

// The paths in order, each folder replaced by every regular file below it (recursively)
// whose name ends in `extension` (e.g. ".fap"), sorted. Other paths, "-" included, are kept
// as given, so that a missing file is reported by whoever opens it. Throws IoError when a
// folder cannot be listed.
std::vector<std::string> expand_paths(const std::vector<std::string>& paths, const std::string& extension);

struct BatchResult {
  bool ok = true;
  std::string error;  // the exception's what() when !ok
};

struct BatchOptions {
  // 0: std::thread::hardware_concurrency(). Never more threads than items.
  unsigned threads = 0;
  // Both callbacks run on the calling thread, never concurrently: `completed` once per item in
  // input order as soon as that item and all before it are done (so a caller can print
  // buffered output deterministically while later items still run), then `progress`.
  std::function<void(std::size_t item, const BatchResult& result)> completed;
  std::function<void(std::size_t done, std::size_t total)> progress;
};

// The number of worker threads run_batch uses for `items` items with options.threads =
// threads (at least 1), so that a caller can prepare per-thread state (e.g. a converter).
unsigned batch_workers(unsigned threads, std::size_t items);

// Runs work(item, worker) for every item in 0..items-1; worker is in 0..batch_workers()-1
// and no two calls with the same worker overlap. An exception from an item is caught and
// becomes that item's error.
std::vector<BatchResult> run_batch(std::size_t items, const std::function<void(std::size_t item, unsigned worker)>& work,
                                   const BatchOptions& options = {});

}  // namespace fapkit
