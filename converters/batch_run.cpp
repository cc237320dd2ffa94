#include "batch_run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "command.hpp"
#include "fapkit/core/error.hpp"
#include "number_checks.hpp"
#include "progress.hpp"

namespace fapkit::cli {

CLI::Option* add_jobs_option(CLI::App& command, unsigned& jobs) {
  return command.add_option("-j,--jobs", jobs, "Worker threads: files at once, or the frames of --all (0: one per core)")
      ->capture_default_str()
      ->check(whole_number_from(0));
}

std::vector<BatchResult> run_files(const std::vector<std::string>& files, const FileJob& job, unsigned jobs,
                                   const std::string& separator) {
  std::vector<FileOutput> outputs(files.size());
  ProgressBar bar(files.size());
  bool printed_any = false;
  BatchOptions options;
  options.threads = jobs;
  options.completed = [&](std::size_t item, const BatchResult& result) {
    bar.clear();
    FileOutput& output = outputs[item];
    std::fputs(output.err.c_str(), stderr);
    if (result.ok) {
      if (printed_any) std::fputs(separator.c_str(), stdout);
      std::fputs(output.out.c_str(), stdout);
      printed_any = true;
    } else {
      fmt::print(stderr, "{}{}\n", error_prefix, result.error);
    }
    std::fflush(stdout);
    output = {};  // printed: free the text of long batches as they go
  };
  options.progress = [&](std::size_t done, std::size_t) { bar.show(done); };
  return run_batch(
      files.size(),
      [&](std::size_t item, unsigned worker) {
        // The library's message with the command line's advice, as a single command prints it.
        try {
          job(item, outputs[item], worker);
        } catch (const Error& error) {
          throw std::runtime_error(error_text(error));
        }
      },
      options);
}

std::size_t count_failed(const std::vector<BatchResult>& results) {
  return static_cast<std::size_t>(std::count_if(results.begin(), results.end(), [](auto& r) { return !r.ok; }));
}

}  // namespace fapkit::cli
